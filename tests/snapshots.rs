//! One snapshot per derivation step: for the default resonator and, through `insta::glob!`,
//! for every resonator file in `tests/resonators/` (mode 3, a 20° stem, a thin damped shell).
//! A reviewer reading a `.snap` diff sees which equation of which step changed.

use hrg_derivations::render::step_text;
use hrg_model::Resonator;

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

fn snapshot_steps(r: &Resonator) {
    let d = hrg_derivations::section3::ideal(r).unwrap();
    insta::with_settings!({ description => description(r, &d.title) }, {
        for (i, s) in d.steps.iter().enumerate() {
            insta::assert_snapshot!(format!("ideal_{:02}_{}", i + 1, s.id), step_text(s, i + 1));
        }
    });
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

fn snapshot_imperfect(tag: &str, r: &Resonator, imp: &hrg_derivations::section4::Imperfections) {
    let d = hrg_derivations::section4::imperfect(r, imp).unwrap();
    insta::with_settings!({ description => description(r, &d.summary) }, {
        for (i, s) in d.steps.iter().enumerate() {
            insta::assert_snapshot!(
                format!("split_{tag}_{:02}_{}", i + 1, s.id),
                step_text(s, i + 1)
            );
        }
    });
}

#[test]
fn split_default_with_a_4th_harmonic() {
    // the case of the docs' §4 page: ε₄ = 10⁻³ with its maxima at 10°, Ω = 10 rad/s
    let imp = hrg_docs::site::example_imperfections();
    snapshot_imperfect("default_eps4", &Resonator::default(), &imp);
}

#[test]
fn split_n3_with_a_6th_harmonic_and_a_point_mass() {
    use hrg_model::density::DensityHarmonic;
    use hrg_model::point_mass::PointMass;
    let imp = hrg_derivations::section4::Imperfections {
        harmonics: vec![DensityHarmonic {
            order: 6,
            amplitude: 1e-3,
            phase_deg: 0.0,
        }],
        point_masses: vec![PointMass {
            mass_kg: 1e-7,
            theta_deg: 90.0,
            phi_deg: 20.0,
        }],
        rate: 0.0,
    };
    let r = Resonator {
        mode: 3,
        ..Resonator::default()
    };
    snapshot_imperfect("n3_eps6", &r, &imp);
}
