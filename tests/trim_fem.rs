//! `hrg trim --model fem` with a stem and from a measurement, as a lab runs it: `hrg fem` gives
//! the split and axis of a resonator with its stem (the "measurement"), the plan from that
//! measurement is the plan of the harmonic behind it, its removals fed back to `hrg fem` leave a
//! split within that command's own errors, the errors of an identified document are propagated
//! (first order, checked by the coupled solve), and bad input gets one line (the physics is
//! checked in `crates/fem-imperfect`: the round trip below `1e-6` on the planning
//! discretisation, the equivalent harmonic of a known one).

use crate::process::{hrg, one_message};
use serde_json::Value;

/// The stem and the 2 mm shell of these runs (quick meshes).
const BODY: [&str; 8] = [
    "--stem-radius",
    "0.002",
    "--stem-inner-length",
    "0.004",
    "--stem-outer-length",
    "0.004",
    "--thickness",
    "0.002",
];

fn json(args: &[&str]) -> Value {
    let mut all: Vec<&str> = args.to_vec();
    all.extend(BODY);
    all.push("--json");
    let (code, out, err) = hrg(&all);
    assert_eq!(code, 0, "{all:?}: {err}");
    serde_json::from_str(&out).expect("one JSON object")
}

fn f(v: &Value, path: &str) -> f64 {
    path.split('.')
        .fold(v, |v, k| &v[k])
        .as_f64()
        .unwrap_or_else(|| panic!("{path}: {v}"))
}

fn removals(v: &Value) -> Vec<(f64, f64, f64)> {
    v["removals"]
        .as_array()
        .expect("removals")
        .iter()
        .map(|x| (f(x, "mass_kg"), f(x, "theta_deg"), f(x, "phi_deg")))
        .collect()
}

/// The lab's loop with the stem: the split and axis that `hrg fem --mass-harmonic 4,1e-5,10`
/// prints (at the trim's tolerance, 1e-4), given as `--measured-split-hz/--measured-axis-deg`,
/// are identified as the 4th density harmonic of amplitude 1e-5 at 10° (to 1e-6),
/// and the plan from them removes the same masses at the same sites as the plan from the
/// harmonic itself (to 1e-6: the secant stops at the rounding of the split, 1e-12 f_0). The
/// removals, fed back to `hrg fem` with the stem and the equivalent harmonic as negative
/// `--point-mass`, leave a split within that analysis' own mesh and truncation errors and
/// below 1e-5 of the split before (its mesh sequence is not the plan's discretisation; on that
/// one the split left is the `split_after_hz` below 1e-6).
#[test]
fn trim_fem_with_a_stem_from_a_measured_split_is_the_plan_of_its_harmonic() {
    let fem = json(&["fem", "--tolerance", "1e-4", "--mass-harmonic", "4,1e-5,10"]);
    let split = f(&fem, "frequency_split_hz");
    let axis = f(&fem, "low_frequency_axis_deg");
    let given = json(&["trim", "--model", "fem", "--mass-harmonic", "4,1e-5,10"]);
    let (s, a) = (split.to_string(), axis.to_string());
    let measured = json(&[
        "trim",
        "--model",
        "fem",
        "--measured-split-hz",
        &s,
        "--measured-axis-deg",
        &a,
    ]);
    assert_eq!(f(&given, "stem.stem_radius"), 0.002);
    let m = &measured["measured"];
    assert!(
        (f(m, "equivalent_harmonic.amplitude") / 1e-5 - 1.0).abs() < 1e-6,
        "{m}"
    );
    assert!(
        (f(m, "equivalent_harmonic.phase_deg") - 10.0).abs() < 1e-6,
        "{m}"
    );
    // the residual is that of the last analysis: the split printed before trimming
    let residual = f(&measured, "split_before_hz") - split;
    assert!(
        (f(m, "split_residual_hz") - residual).abs() <= 1e-15 * split,
        "{m}"
    );
    assert!(residual.abs() < 1e-6 * split, "{residual}");
    let (r0, r1) = (removals(&given), removals(&measured));
    assert_eq!(r0.len(), r1.len());
    for (x, y) in r0.iter().zip(&r1) {
        assert_eq!((x.1, x.2), (y.1, y.2));
        assert!((x.0 / y.0 - 1.0).abs() < 1e-6, "{r0:?} {r1:?}");
    }
    assert!(f(&measured, "split_left_fraction") < 1e-6);
    // the round trip through hrg fem
    let eq = format!("4,{},10", f(m, "equivalent_harmonic.amplitude"));
    let mut back = vec![
        "fem".to_string(),
        "--tolerance".into(),
        "1e-4".into(),
        "--mass-harmonic".into(),
        eq,
    ];
    back.extend(
        r1.iter()
            .map(|(kg, t, p)| format!("--point-mass=-{kg:e},{t},{p}")),
    );
    let back: Vec<&str> = back.iter().map(String::as_str).collect();
    let after = json(&back);
    let left = f(&after, "frequency_split_hz").abs();
    let errors =
        f(&after, "frequency_split_error_hz") + f(&after, "frequency_split_truncation_error_hz");
    assert!(left <= errors, "{left} > {errors}");
    assert!(left < 1e-5 * split, "{left} of {split}");
}

/// `--identified` with the stem: the document's standard errors propagate to the residual split
/// to first order, `sigma_split` from the split's error and `2n split sigma_axis` from the
/// axis', with the bound `predicted + 3 sigma`; the coupled solve of the trimmed body with each
/// error alone at one standard error gives the same parts to 1 % (the first order holds), and
/// the plan is that of the measured split and axis.
#[test]
fn trim_fem_identified_propagates_the_errors_to_the_residual_split() {
    let dir = std::env::temp_dir().join(format!("hrg-trim-fem-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let doc = dir.join("identified.json");
    let (split, axis, sf, sa): (f64, f64, f64, f64) = (0.035, 10.0, 1e-4, 0.05);
    std::fs::write(
        &doc,
        serde_json::json!({
            "schema_version": 1, "mode": 2, "split_resolved": true,
            "frequency_split_hz": split, "low_frequency_axis_deg": axis,
            "standard_errors": {"frequency_split_hz": sf, "low_frequency_axis_deg": sa},
            "lynch": {"omega_rad_s": 61402.0, "delta_omega_rad_s": 0.22, "theta_omega_deg": 10.0,
                      "inv_tau_per_s": 1.0, "delta_inv_tau_per_s": 0.0, "theta_tau_deg": 0.0}
        })
        .to_string(),
    )
    .unwrap();
    let v = json(&[
        "trim",
        "--model",
        "fem",
        "--identified",
        doc.to_str().unwrap(),
    ]);
    let id = &v["identified"];
    let r = &id["residual_split"];
    let from_split = f(r, "from_split_error_hz");
    let from_axis = f(r, "from_axis_error_hz");
    assert_eq!(from_split, sf);
    let expect_axis = 4.0 * split * sa.to_radians();
    assert!((from_axis / expect_axis - 1.0).abs() < 1e-12, "{r}");
    let sigma = f(r, "standard_error_hz");
    assert!((sigma - from_split.hypot(from_axis)).abs() <= 1e-15 * sigma);
    assert_eq!(f(r, "predicted_hz"), f(&v, "split_after_hz"));
    assert!((f(r, "bound_hz") - (f(r, "predicted_hz") + 3.0 * sigma)).abs() <= 1e-15 * sigma);
    let check = id["coupled_check_hz"].as_array().expect("check");
    let c: Vec<f64> = check.iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(
        (c[0] / from_split - 1.0).abs() < 1e-2,
        "{c:?} vs {from_split}"
    );
    assert!(
        (c[1] / from_axis - 1.0).abs() < 1e-2,
        "{c:?} vs {from_axis}"
    );
    assert!(
        id["propagation"]
            .as_str()
            .unwrap()
            .starts_with("first order")
    );
    assert_eq!(f(&v, "measured.split_hz"), split);
}

/// Bad input with `--model fem` (and the stem without it) gets one line naming the option and
/// the range, exit 2, no output, before any FE solve.
#[test]
fn trim_fem_refuses_bad_stem_sites_and_measurements() {
    let h = ["--mass-harmonic", "4,1e-5"];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        // a ring of sites inside the stem (θ > 8.2° for r_s = 2 mm, R - h/2 = 14 mm)
        (
            [&["--site-theta-deg", "5"][..], &h].concat(),
            "--site-theta-deg",
        ),
        (
            vec![
                "--measured-split-hz",
                "0.03",
                "--measured-axis-deg",
                "10",
                "--mass-harmonic",
                "4,1e-5",
            ],
            "not both",
        ),
        (
            vec!["--measured-split-hz", "NaN", "--measured-axis-deg", "10"],
            "--measured-split-hz",
        ),
        (
            vec!["--measured-split-hz", "0.03", "--measured-axis-deg", "inf"],
            "--measured-axis-deg",
        ),
        (vec!["--measured-split-hz", "0.03"], "go together"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["trim", "--model", "fem"];
        args.extend(BODY);
        args.extend(extra);
        refused(&args, needle);
    }
    // a stem wider than the bowl, and a sites file with a site inside the stem
    let dir = std::env::temp_dir().join(format!("hrg-trim-fem-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let sites = dir.join("sites.txt");
    std::fs::write(&sites, "90,0\n90,30\n90,60\n3,10\n").unwrap();
    let file = sites.to_str().unwrap();
    for (args, needle) in [
        (
            vec!["--stem-radius", "0.02", "--stem-inner-length", "0.004"],
            "--stem-radius",
        ),
        (
            [&BODY[..], &["--sites-file", file]].concat(),
            "--sites-file",
        ),
    ] {
        let mut all = vec!["trim", "--model", "fem", "--mass-harmonic", "4,1e-5"];
        all.extend(args);
        refused(&all, needle);
    }
    let (code, _, err) = hrg(&[
        "trim",
        "--stem-radius",
        "0.002",
        "--mass-harmonic",
        "4,1e-5",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--stem-radius") && err.contains("--model fem"),
        "{err}"
    );
}

fn refused(args: &[&str], needle: &str) {
    let (code, out, err) = hrg(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{args:?}");
    assert!(err.contains(needle), "{args:?}: {err}");
    assert!(one_message(&err), "{args:?}: {err}");
}
