//! One snapshot per derivation step: every step for the default resonator and, through
//! `insta::glob!`, for every resonator file in `tests/resonators/` (mode 3, a 20° stem, a thin
//! damped shell) only the steps whose text differs from the default's. The steps that do not
//! depend on the resonator at all (geometry, general strains, deformation energy) are
//! snapshotted once, and the test checks that they are indeed the same for every resonator.
//! A reviewer reading a `.snap` diff sees which equation of which step changed.

use hrg_derivations::render::step_text;
use hrg_derivations::section4::Imperfections;
use hrg_model::Resonator;

/// Steps that depend on no input at all (checked below for every resonator file).
const RESONATOR_INDEPENDENT: [&str; 3] = [
    "3.1-geometry",
    "3.3-kirchhoff-love-strains",
    "3.3-deformation-energy",
];

/// The inputs, recorded in each snapshot's header so that a reviewer sees what was derived.
fn description(r: &Resonator, summary: &str) -> String {
    format!(
        "R = {} m, h = {} m, E = {} Pa, ν = {}, ρ = {} kg/m³, θ₀ = {}°, n = {}, Q = {}. {summary}",
        r.radius,
        r.thickness,
        r.youngs_modulus,
        r.poisson_ratio,
        r.density,
        r.pole_angle_deg,
        r.mode,
        r.quality_factor
            .map_or("none".to_string(), |q| q.to_string())
    )
}

fn ideal_texts(r: &Resonator) -> Vec<(String, String)> {
    let d = hrg_derivations::section3::ideal(r).unwrap();
    d.steps
        .iter()
        .enumerate()
        .map(|(i, s)| (s.id.clone(), step_text(s, i + 1)))
        .collect()
}

/// Snapshots the steps of `texts`, skipping those equal to the same step of `reference`.
fn snapshot(
    prefix: &str,
    desc: String,
    texts: &[(String, String)],
    reference: Option<&[(String, String)]>,
) {
    insta::with_settings!({ description => desc }, {
        for (i, (id, text)) in texts.iter().enumerate() {
            if reference.is_some_and(|r| r[i].1 == *text) {
                continue;
            }
            insta::assert_snapshot!(format!("{prefix}_{:02}_{id}", i + 1), text.as_str());
        }
    });
}

#[test]
fn ideal_default() {
    let r = Resonator::default();
    let d = hrg_derivations::section3::ideal(&r).unwrap();
    snapshot("ideal", description(&r, &d.title), &ideal_texts(&r), None);
}

#[test]
fn ideal_resonator_files() {
    let reference = ideal_texts(&Resonator::default());
    insta::glob!("resonators/*.toml", |path| {
        let text = std::fs::read_to_string(path).unwrap();
        let r = Resonator::from_toml(&text).unwrap();
        let texts = ideal_texts(&r);
        for (i, (id, t)) in texts.iter().enumerate() {
            if RESONATOR_INDEPENDENT.contains(&id.as_str()) {
                assert_eq!(
                    *t, reference[i].1,
                    "{id} depends on the resonator ({path:?})"
                );
            }
        }
        let d = hrg_derivations::section3::ideal(&r).unwrap();
        snapshot("ideal", description(&r, &d.title), &texts, Some(&reference));
    });
}

fn imperfect_texts(r: &Resonator, imp: &Imperfections) -> (String, Vec<(String, String)>) {
    let d = hrg_derivations::section4::imperfect(r, imp).unwrap();
    let texts = d
        .steps
        .iter()
        .enumerate()
        .map(|(i, s)| (s.id.clone(), step_text(s, i + 1)))
        .collect();
    (d.summary, texts)
}

fn n3() -> Resonator {
    Resonator {
        mode: 3,
        ..Resonator::default()
    }
}

#[test]
fn split_default_with_a_4th_harmonic() {
    // the case of the docs' §4 page: ε₄ = 10⁻³ with its maxima at 10°, Ω = 10 rad/s
    let r = Resonator::default();
    let (summary, texts) = imperfect_texts(&r, &hrg_docs::site::example_imperfections());
    snapshot(
        "split_default_eps4",
        description(&r, &summary),
        &texts,
        None,
    );
}

#[test]
fn split_n3_with_a_6th_harmonic_and_rotation() {
    use hrg_model::density::DensityHarmonic;
    let imp = Imperfections {
        harmonics: vec![DensityHarmonic {
            order: 6,
            amplitude: 1e-3,
            phase_deg: 0.0,
        }],
        point_masses: vec![],
        rate: 10.0,
    };
    let r = n3();
    let (_, reference) = imperfect_texts(
        &Resonator::default(),
        &hrg_docs::site::example_imperfections(),
    );
    let (summary, texts) = imperfect_texts(&r, &imp);
    snapshot(
        "split_n3_eps6",
        description(&r, &summary),
        &texts,
        Some(&reference),
    );
}

#[test]
fn split_n3_point_mass_step() {
    // a point mass alone: only the step whose heading it is (steps 1-6 and 8 do not show it)
    use hrg_model::point_mass::PointMass;
    let imp = Imperfections {
        harmonics: vec![],
        point_masses: vec![PointMass {
            mass_kg: 1e-7,
            theta_deg: 90.0,
            phi_deg: 20.0,
        }],
        rate: 0.0,
    };
    let r = n3();
    let (summary, texts) = imperfect_texts(&r, &imp);
    let (i, (id, text)) = texts
        .iter()
        .enumerate()
        .find(|(_, (id, _))| id == "4.4-point-masses")
        .unwrap();
    insta::with_settings!({ description => description(&r, &summary) }, {
        insta::assert_snapshot!(format!("split_n3_point_mass_{:02}_{id}", i + 1), text.as_str());
    });
}
