//! One snapshot per derivation step: for the default resonator and, through `insta::glob!`,
//! for every resonator file in `tests/resonators/` (mode 3, a 20° stem, a thin damped shell).
//! A reviewer reading a `.snap` diff sees which equation of which step changed.

use hrg_derivations::render::step_text;
use hrg_model::Resonator;

fn snapshot_steps(r: &Resonator) {
    let d = hrg_derivations::section3::ideal(r).unwrap();
    for (i, s) in d.steps.iter().enumerate() {
        insta::assert_snapshot!(format!("ideal_{:02}_{}", i + 1, s.id), step_text(s, i + 1));
    }
}

#[test]
fn ideal_default() {
    snapshot_steps(&Resonator::default());
}

#[test]
fn ideal_resonator_files() {
    insta::glob!("resonators/*.toml", |path| {
        let text = std::fs::read_to_string(path).unwrap();
        let r = Resonator::from_toml(&text).unwrap();
        snapshot_steps(&r);
    });
}
