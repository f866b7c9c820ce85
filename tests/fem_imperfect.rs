//! `hrg fem --mass-harmonic` (and the thickness, Young's-modulus and rim-tilt options): the
//! keys of the imperfect resonator's pair in `--json`, their agreement with the first-order
//! coefficient of the same run, and bad input (the physics is checked in
//! `crates/fem-imperfect`).

use crate::process::hrg;

#[test]
fn mass_harmonic_adds_the_pair_to_the_json() {
    let (code, out, err) = hrg(&[
        "fem",
        "--json",
        "--tolerance",
        "1e-3",
        "--mass-harmonic",
        "4,0.01,30",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    let f: Vec<f64> = v["frequencies_hz"]
        .as_array()
        .expect("frequencies_hz")
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(f.len(), 2);
    assert!(f[0] < f[1]);
    let split = v["frequency_split_hz"].as_f64().unwrap();
    assert!((split - (f[1] - f[0])).abs() < 1e-9 * f[0]);
    // first order: c eps f of the same run's split coefficient
    let c = v["split_coefficient"].as_f64().unwrap();
    let f0 = v["natural_frequency_hz"].as_f64().unwrap();
    let first = v["first_order_split_hz"].as_f64().unwrap();
    assert!(
        (first - c * 0.01 * f0).abs() < 2e-3 * first,
        "{first} vs {}",
        c * 0.01 * f0
    );
    assert!((split - first).abs() < 1e-3 * first);
    // the low mode on the density maximum
    let axis = v["low_frequency_axis_deg"].as_f64().unwrap();
    assert!((axis - 30.0).abs() < 1e-6, "{axis}");
    for key in [
        "frequencies_error_hz",
        "frequencies_truncation_error_hz",
        "frequency_split_error_hz",
        "frequency_split_truncation_error_hz",
        "low_frequency_axis_error_deg",
        "low_frequency_axis_truncation_error_deg",
        "first_order_split_error_hz",
        "truncation_error_is_bound",
        "split_mesh_error_is_bound",
        "coupled_harmonics",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let low = v["harmonic_content"]["low"].as_array().expect("content");
    let total: f64 = low
        .iter()
        .map(|e| e["energy_fraction"].as_f64().unwrap())
        .sum();
    assert!((total - 1.0).abs() < 1e-9);
    let (code, text, err) = hrg(&["fem", "--tolerance", "1e-3", "--mass-harmonic", "4,0.01,30"]);
    assert_eq!(code, 0, "{err}");
    assert!(text.contains("frequency split Δf"), "{text}");
}

#[test]
fn bad_mass_harmonics_exit_2_naming_the_option() {
    for args in [
        &["fem", "--mass-harmonic", "4,1.2"][..],
        &["fem", "--mass-harmonic", "4.5,0.01"][..],
        &["fem", "--mass-harmonic", "4"][..],
        &["fem", "--mass-harmonic-region", "solid"][..],
        &[
            "fem",
            "--mass-harmonic",
            "4,0.01",
            "--mass-harmonic-region",
            "stem",
        ][..],
    ] {
        let (code, out, err) = hrg(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert!(err.contains("--mass-harmonic"), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    }
}

/// `hrg fem --thickness-harmonic 4,0.01 --youngs-modulus-harmonic 4,0.01,45 --json`: the keys
/// of the density case with the thickness and Young's-modulus harmonics named; a positive
/// thickness harmonic on its own puts the low mode on the thickness maximum (the added
/// outer layer's mass outweighs its stiffness), and the split is resolved.
#[test]
fn thickness_and_youngs_modulus_harmonics_add_the_pair_to_the_json() {
    let (code, out, err) = hrg(&[
        "fem",
        "--json",
        "--tolerance",
        "1e-3",
        "--thickness-harmonic",
        "4,0.01",
        "--youngs-modulus-harmonic",
        "4,0.002,10",
        "--youngs-modulus-harmonic-region",
        "solid",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    assert_eq!(v["thickness_harmonics"][0]["order"], 4);
    assert_eq!(v["youngs_modulus_harmonics"][0]["phase_deg"], 10.0);
    assert_eq!(v["youngs_modulus_harmonic_region"], "solid");
    let split = v["frequency_split_hz"].as_f64().unwrap();
    let first = v["first_order_split_hz"].as_f64().unwrap();
    let errors = v["frequency_split_error_hz"].as_f64().unwrap()
        + v["frequency_split_truncation_error_hz"].as_f64().unwrap();
    assert!(split > 10.0 * errors, "{split} ± {errors}");
    // first order to O(eps): within a few per cent at 1 %
    assert!((split - first).abs() < 0.05 * split, "{split} vs {first}");
    assert!(v["low_frequency_axis_deg"].as_f64().is_some());
}

#[test]
fn bad_thickness_and_youngs_modulus_harmonics_exit_2_naming_the_option() {
    for (args, option) in [
        (
            &[
                "fem",
                "--thickness-harmonic",
                "4,0.6",
                "--thickness-harmonic",
                "2,-0.5",
            ][..],
            "--thickness-harmonic",
        ),
        (
            &["fem", "--thickness-harmonic", "4"][..],
            "--thickness-harmonic",
        ),
        (
            &["fem", "--youngs-modulus-harmonic", "2,-1"][..],
            "--youngs-modulus-harmonic",
        ),
        (
            &["fem", "--youngs-modulus-harmonic-region", "solid"][..],
            "--youngs-modulus-harmonic",
        ),
    ] {
        let (code, out, err) = hrg(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert!(err.contains(option), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    }
    // the Q budget refuses a thickness harmonic (its anchor loss is of density harmonics and
    // point masses only)
    let (code, out, err) = hrg(&["fem", "--q-budget", "--thickness-harmonic", "4,0.01"]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty() && err.contains("--q-budget with --thickness-harmonic"));
}

/// `hrg fem --tolerance 1e-3 --mass-harmonic 3,0.01 --json`: the 3rd harmonic cannot split
/// mode 2 (3 does not divide 4: the body's 3-fold symmetry keeps the pair degenerate on every
/// mesh), so the split is exactly 0 with zero errors, the computed one on the finest mesh is at
/// the rounding level (checked by the analysis, and here against `1e-12 f`), the mesh
/// sequence stops when the frequencies converge (5 meshes, not the 11 it took while it tried to
/// converge a split of rounding), and the pair has no axis: `null` with the reason; the text
/// says so.
#[test]
fn a_pair_degenerate_by_symmetry_has_a_zero_split_and_no_axis() {
    let args = ["fem", "--tolerance", "1e-3", "--mass-harmonic", "3,0.01"];
    let (code, out, err) = hrg(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    assert_eq!(v["split_symmetry_order"], 3);
    for key in [
        "frequency_split_hz",
        "frequency_split_error_hz",
        "frequency_split_truncation_error_hz",
    ] {
        assert_eq!(v[key].as_f64(), Some(0.0), "{key}");
    }
    let f = v["frequencies_hz"][0].as_f64().unwrap();
    let computed = v["frequency_split_finest_mesh_hz"].as_f64().unwrap();
    assert!(computed.abs() < 1e-12 * f, "{computed}");
    assert_eq!(v["split_converged"], true);
    assert_eq!(v["split_meshes"], 5);
    assert!(v["low_frequency_axis_deg"].is_null());
    assert!(
        v["low_frequency_axis_reason"]
            .as_str()
            .is_some_and(|r| r.contains("degenerate by symmetry (3-fold symmetry, by 120°")),
        "{out}"
    );
    let (code, text, err) = hrg(&args);
    assert_eq!(code, 0, "{err}");
    assert!(text.contains("0 Hz exactly  (3-fold symmetry"), "{text}");
    assert!(text.contains("none (degenerate by symmetry)"), "{text}");
}

/// `hrg fem --tolerance 1e-2 --mass-harmonic 1,0.001 --json`: the 1st harmonic splits mode 2
/// only at order `ε⁴` (no symmetry keeps the pair degenerate), far below the errors here: the
/// split is within its errors and the pair has no axis, `null` with the reason computed from
/// the split and its errors.
#[test]
fn an_unresolved_split_has_no_axis() {
    let (code, out, err) = hrg(&[
        "fem",
        "--tolerance",
        "1e-2",
        "--mass-harmonic",
        "1,0.001",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    assert!(v["split_symmetry_order"].is_null());
    let split = v["frequency_split_hz"].as_f64().unwrap();
    let errors = v["frequency_split_error_hz"].as_f64().unwrap()
        + v["frequency_split_truncation_error_hz"].as_f64().unwrap();
    assert!(split.abs() <= errors, "{split} > {errors}");
    assert!(v["low_frequency_axis_deg"].is_null());
    assert!(
        v["low_frequency_axis_reason"]
            .as_str()
            .is_some_and(|r| r.contains("within its errors")),
        "{out}"
    );
}

/// The thickness harmonic of the 3-D model against the shell model's (`hrg gyro
/// --thickness-harmonic`, `hrg-gyro`'s step G.1: `rho h ~ h`, `D ~ h^3`), on the default shell
/// with a 20° pole cut, `η_4 = 1e-3`, first order. The shell model's harmonic is uniform in θ
/// and keeps the mid-surface; the 3-D model's (the issue's form) keeps the inner surface and
/// carries `sin^k θ`. So the comparison is made with the 3-D map in the shell's form
/// (`shell_form`: valid on an open pole), and the issue's form is reported next to it:
/// - the shell's thickness split equals its density split (to `1e-4`): the inextensional
///   mode's bending energy density is uniform in φ (`κ_θθ = -κ_φφ ~ cos nφ`, `κ_θφ ~ sin nφ`
///   of equal size), so `D ~ h^3` does not split the pair, only `rho h` does;
/// - in 3-D (shell form) the Jacobian's mass part is the 3-D density split (to `h/R`), and the
///   stiffness part, which the shell model lacks, is `O(h/R)` of it (the mode's strain energy
///   is not purely inextensional bending: below `1.5 h/R` of the mass part);
/// - so the 3-D and shell thickness splits differ by the models' density difference (2.3 %,
///   `hrg fem`'s first-order coefficient against the shell's) plus that `O(h/R)` part: the
///   test's tolerance, `d_density + 1.5 h/R`.
#[test]
fn thickness_split_agrees_with_the_shell_model() {
    use hrg_fem_imperfect::analysis::{Request, system};
    use hrg_fem_imperfect::coupled::{Region, harmonic_set};
    use hrg_fem_imperfect::first_order::split_parts;
    use hrg_fem_imperfect::mapped::{Harmonic, MappedImperfections};
    use hrg_gyro::equations::GyroModel;
    use hrg_gyro::imperfections::Imperfections;
    use hrg_gyro::thickness::ThicknessHarmonic;
    let r = hrg_model::Resonator {
        pole_angle_deg: 20.0,
        ..Default::default()
    };
    let shape = hrg_fem::analysis::shape(&r, &hrg_fem::Stem::default());
    let mat = hrg_fem::analysis::material(&r);
    let sigma = -0.5 * hrg_fem::solution::reference_omega2(&shape, &mat);
    let eta = 1e-3;
    let model = GyroModel::new(2, r.pole_angle_deg).expect("shell model");
    let shell_split = |imp: &Imperfections| {
        model
            .equations(&r, imp)
            .expect("equations")
            .frequency_split_hz()
    };
    let h4 = Harmonic {
        order: 4,
        amplitude: eta,
        phase_deg: 0.0,
    };
    let parts = |harmonics: Vec<Harmonic>, mapped: MappedImperfections| {
        let req = Request {
            n: 2,
            harmonics,
            region: Region::Shell,
            tolerance: 1e-3,
            mapped,
            point_masses: Vec::new(),
        };
        let c = system(&shape, &mat, &req, &harmonic_set(2, &[4], 6), 3).expect("a system");
        split_parts(&c, 2, sigma).expect("parts")
    };
    let shell_thickness = shell_split(&Imperfections {
        thickness_harmonics: vec![ThicknessHarmonic {
            order: 4,
            amplitude: eta,
            phase_deg: 0.0,
        }],
        ..Default::default()
    });
    let shell_density = shell_split(&Imperfections {
        mass_harmonics: vec![h4],
        ..Default::default()
    });
    let thickness = |shell_form: bool| {
        parts(
            vec![],
            MappedImperfections {
                thickness: vec![h4],
                shell_form,
                ..Default::default()
            },
        )
    };
    let (uniform, sine) = (thickness(true), thickness(false));
    let density = parts(vec![h4], Default::default());
    let shell_form_split = uniform.mass_hz + uniform.stiffness_hz;
    eprintln!(
        "shell: thickness {shell_thickness:.6e} Hz, density {shell_density:.6e} Hz; 3-D density {:.6e} Hz; \
         uniform in θ: mass {:.6e} stiffness {:.6e} Hz; sin^4 θ: mass {:.6e} stiffness {:.6e} Hz",
        density.mass_hz, uniform.mass_hz, uniform.stiffness_hz, sine.mass_hz, sine.stiffness_hz
    );
    assert!((shell_thickness / shell_density - 1.0).abs() < 1e-4);
    assert_eq!(density.stiffness_hz, 0.0);
    let h_over_r = r.thickness / r.radius;
    assert!((uniform.mass_hz / density.mass_hz - 1.0).abs() < h_over_r);
    assert!(uniform.stiffness_hz.abs() < 1.5 * h_over_r * uniform.mass_hz);
    let d_density = (density.mass_hz / shell_density - 1.0).abs();
    assert!(d_density < 0.03, "{d_density}");
    let d_thickness = (shell_form_split / shell_thickness - 1.0).abs();
    assert!(
        d_thickness < d_density + 1.5 * h_over_r,
        "{d_thickness} vs {d_density}"
    );
    // the issue's form splits differently (the moving mid-surface changes the curvature), by a
    // stated, computed amount: more than the shell's here
    let issue_form = sine.mass_hz + sine.stiffness_hz;
    assert!(issue_form > shell_form_split, "{issue_form}");
}

/// `hrg fem --rim-tilt-deg 4,20` on the default resonator with a stem (r_s = 3 mm, 5 mm in and
/// out), `--json`: the tilt and its azimuth are echoed, the split is resolved (above its
/// errors; of order α⁴: 0.156 Hz, about 16 times the 0.0100 Hz of 2°), the low axis lies on
/// the body's mirror plane (the azimuth, or the azimuth + 45°, exactly by symmetry), and the
/// first-order split is `null` with its reason (a harmonic-1 map has no first-order split).
#[test]
fn rim_tilt_adds_the_pair_to_the_json() {
    let (code, out, err) = hrg(&[
        "fem",
        "--json",
        "--tolerance",
        "1e-2",
        "--rim-tilt-deg",
        "4,20",
        "--stem-radius",
        "0.003",
        "--stem-inner-length",
        "0.005",
        "--stem-outer-length",
        "0.005",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    assert_eq!(v["rim_tilt_deg"], 4.0);
    assert_eq!(v["rim_tilt_azimuth_deg"], 20.0);
    let split = v["frequency_split_hz"].as_f64().unwrap();
    let errors = v["frequency_split_error_hz"].as_f64().unwrap()
        + v["frequency_split_truncation_error_hz"].as_f64().unwrap();
    assert!(split > 100.0 * errors, "{split} ± {errors}");
    assert!((0.14..0.17).contains(&split), "{split}");
    let axis = v["low_frequency_axis_deg"].as_f64().expect("an axis");
    let off = (axis - 20.0).rem_euclid(45.0);
    assert!(off.min(45.0 - off) < 1e-3, "{axis}");
    assert!(v["first_order_split_hz"].is_null());
    assert!(
        v["first_order_split_reason"]
            .as_str()
            .is_some_and(|r| r.contains("α^(2n)")),
        "{}",
        v["first_order_split_reason"]
    );
}

/// Bad `--rim-tilt-deg`: exit 2, one message naming the option and the allowed range (on a
/// stemmed body the range of that body), no output; and the Q budget refuses a tilted rim.
#[test]
fn bad_rim_tilts_exit_2_naming_the_option() {
    let stem = [
        "--stem-radius",
        "0.003",
        "--stem-inner-length",
        "0.005",
        "--stem-outer-length",
        "0.005",
    ];
    for (value, range) in [
        ("-1", "0 <= ALPHA < 22.5°"),
        ("nan", "0 <= ALPHA < 22.5°"),
        ("2,inf", "any finite AZIMUTH_DEG"),
        ("1,2,3", "ALPHA[,AZIMUTH_DEG]"),
        ("abc", "not a number"),
        ("20", "0 <= ALPHA < 19.51° = (90° - 11.94°) / 4 on this"),
    ] {
        let args = [&["fem", "--rim-tilt-deg", value][..], &stem[..]].concat();
        let (code, out, err) = hrg(&args);
        assert_eq!(code, 2, "{value}: {err}");
        assert!(out.is_empty(), "{value}");
        let one_line = err.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(one_line.contains("--rim-tilt-deg"), "{value}: {err}");
        assert!(one_line.contains(range), "{value}: {err}");
    }
    let (code, out, err) = hrg(&["fem", "--q-budget", "--rim-tilt-deg", "1"]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty() && err.contains("--q-budget with --rim-tilt-deg"));
}
