//! Issue 12, number lines: one unit style for angles (`°` in text and Markdown, `^\circ` in
//! LaTeX; never ` deg`), computed angles with the digits that are meaningful (a micro-degree:
//! `45.000000°`), and inputs echoed with the digits of the input (`1e-7 kg`, not
//! `1.000000000e-7 kg`), in every command's text output.

use hrg::invocation::invoke;

fn out(args: &[&str]) -> String {
    let mut argv = vec!["hrg"];
    argv.extend_from_slice(args);
    let o = invoke(argv);
    assert_eq!(o.status, 0, "hrg {}: {}", args.join(" "), o.stderr);
    o.stdout
}

/// `true` when `text` writes an angle's unit as the word `deg` (`0 deg`, `deg/h`).
fn has_deg_unit(text: &str) -> bool {
    text.split(|c: char| !c.is_alphanumeric() && c != '_')
        .any(|w| w == "deg")
}

#[test]
fn angles_print_in_degrees_with_meaningful_digits_and_inputs_as_given() {
    let text = out(&[
        "derive",
        "--mass-harmonic",
        "4,0.001",
        "--point-mass",
        "1e-7,30,0",
    ]);
    // §4 step 5: the computed axes with 6 decimals, the given phase as given
    assert!(
        text.contains("    ϑ_high = 45.000000°    (antinode of the higher mode)\n"),
        "{text}"
    );
    assert!(
        text.contains("    ϑ_low = 0°    (antinode of the lower mode"),
        "{text}"
    );
    assert!(text.contains("    φ_4 = 0°    (density maxima"), "{text}");
    // the point mass echoed with the digits it was given
    assert!(
        text.contains("    m_1 = 1e-7 kg    (at θ = 30°, φ = 0°)\n"),
        "{text}"
    );
    assert!(!text.contains("1.000000000e-7"), "{text}");
    assert!(!has_deg_unit(&text), "{text}");
    // a given phase out of [0, 180/n) is reduced, and one in range is echoed as given
    let text = out(&["derive", "--mass-harmonic", "4,0.001,12.5"]);
    assert!(
        text.contains("    φ_4 = 12.5°    (density maxima"),
        "{text}"
    );
    assert!(text.contains("    ϑ_low = 12.500000°"), "{text}");
    // LaTeX: ^\circ; Markdown: the unit column says °
    let tex = out(&["derive", "--mass-harmonic", "4,0.001", "--format", "latex"]);
    assert!(
        tex.contains("\\item $\\vartheta_\\text{high}$ = 45.000000$^\\circ$ (antinode"),
        "{tex}"
    );
    assert!(!has_deg_unit(&tex));
    let md = out(&[
        "derive",
        "--mass-harmonic",
        "4,0.001",
        "--format",
        "markdown",
    ]);
    assert!(
        md.contains("| $\\vartheta_\\text{high}$ | 45.000000 | ° | antinode"),
        "{md}"
    );
    assert!(!has_deg_unit(&md));
}

#[test]
fn no_command_writes_deg_as_a_unit() {
    let h = ["--mass-harmonic", "4,0.001"];
    let runs: Vec<Vec<&str>> = vec![
        vec!["frequency"],
        vec!["split", h[0], h[1], "--point-mass", "1e-7,30,0"],
        vec!["montecarlo", "--samples", "200"],
        vec!["trim", h[0], h[1]],
        vec![
            "gyro",
            h[0],
            h[1],
            "--duration",
            "0.02",
            "--quality-factor",
            "1e6",
            "--damping-anisotropy",
            "0.01,15",
        ],
        vec![
            "gyro",
            "--operation",
            "force-to-rebalance",
            "--duration",
            "0.02",
            "--quality-factor",
            "1e6",
            "--damping-anisotropy",
            "0.01,15",
        ],
    ];
    for (i, args) in runs.iter().enumerate() {
        let text = out(args);
        assert!(!has_deg_unit(&text), "hrg {}:\n{text}", args.join(" "));
        // the whole-angle gyroscope run prints its drift rate in °/h
        if i == 4 {
            assert!(text.contains(" °/h\n"), "{text}");
        }
    }
}

#[test]
fn a_given_bound_is_echoed_as_given_and_a_derived_one_to_6_digits() {
    let text = out(&[
        "trim",
        "--mass-harmonic",
        "4,1e-3,10",
        "--max-removal",
        "2e-8",
    ]);
    assert!(
        text.contains("at most 2e-8 kg removed from each\n"),
        "{text}"
    );
    // the default: a site's share of the shell, derived
    let text = out(&["trim", "--mass-harmonic", "4,1e-3"]);
    assert!(
        text.contains("at most 1.94386e-4 kg removed from each\n"),
        "{text}"
    );
}

#[test]
fn no_step_number_has_the_unit_deg() {
    let r = hrg_model::Resonator::default();
    let imp = crate::fixtures::harmonic_point_mass_and_rate();
    let (gr, gimp, grate) = hrg_derivations::gyro::example();
    let ds = [
        hrg_derivations::section4::imperfect(&r, &imp).unwrap(),
        hrg_derivations::gyro::steps(&gr, &gimp, grate).unwrap(),
        hrg_derivations::balancing::balancing(&r, 20).unwrap(),
    ];
    let mut angles = 0;
    for d in &ds {
        for s in &d.steps {
            for n in &s.numbers {
                assert!(
                    !has_deg_unit(&n.unit),
                    "step {}: {} in {}",
                    s.id,
                    n.label.text,
                    n.unit
                );
                angles += usize::from(n.unit == hrg_derivations::step::DEGREE);
            }
        }
    }
    assert!(angles >= 5, "{angles}");
}

#[test]
fn the_ring_precession_factor_prints_exactly_in_frequency() {
    // K_ring = 2/(n² + 1) is an exact rational: its decimal in full when it terminates, the
    // fixed precision when not, and the fraction beside it
    for (mode, line) in [
        ("2", "ring: K                      0.4 = 2/5"),
        ("3", "ring: K                      0.2 = 1/5"),
        ("4", "ring: K                      0.1176470588 = 2/17"),
    ] {
        let text = out(&["frequency", "--mode", mode]);
        assert!(text.contains(line), "n = {mode}:\n{text}");
    }
}
