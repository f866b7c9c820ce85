//! Issue 10: the gyroscope. Snapshots of the steps (default resonator, `Q = 10⁶`, one
//! imperfection of each kind) and the command line `hrg gyro`.

use hrg_derivations::render::step_text;

#[test]
fn gyro_steps_snapshots() {
    let (r, imp, rate) = hrg_derivations::gyro::example();
    let d = hrg_derivations::gyro::steps(&r, &imp, rate).unwrap();
    insta::with_settings!({ description => d.summary.clone() }, {
        for (i, s) in d.steps.iter().enumerate() {
            insta::assert_snapshot!(format!("gyro_{:02}_{}", i + 1, s.id), step_text(s, i + 1));
        }
    });
}
