//! Inputs shared by the test modules: the resonator files of `tests/resonators/` and the
//! imperfect case the derivation checks run §4 with.

use hrg_derivations::section4::Imperfections;
use hrg_model::Resonator;
use hrg_model::density::DensityHarmonic;
use hrg_model::point_mass::PointMass;

/// The resonator of `tests/resonators/{file}.toml`.
pub fn resonator(file: &str) -> Resonator {
    let text = std::fs::read_to_string(format!(
        "{}/tests/resonators/{file}.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    Resonator::from_toml(&text).unwrap()
}

/// A 4th density harmonic (ε₄ = 1e-3 at 10°), a point mass of 1e-7 kg at (60°, 20°) and the
/// rate Ω = 10 rad/s: every §4 step has something to show.
pub fn harmonic_point_mass_and_rate() -> Imperfections {
    Imperfections {
        harmonics: vec![DensityHarmonic {
            order: 4,
            amplitude: 1e-3,
            phase_deg: 10.0,
        }],
        point_masses: vec![PointMass {
            mass_kg: 1e-7,
            theta_deg: 60.0,
            phi_deg: 20.0,
        }],
        rate: 10.0,
    }
}

/// The printed lines of equation `number` (e.g. `(8.8)`) in a text output: its first line
/// and its continuation lines (indented further than an equation's number).
pub fn equation_lines(text: &str, number: &str) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.starts_with(&format!("  {number} ")))
        .unwrap_or_else(|| panic!("no equation {number}"));
    let mut out = vec![lines[start].to_string()];
    out.extend(
        lines[start + 1..]
            .iter()
            .take_while(|l| l.starts_with("          "))
            .map(|l| l.to_string()),
    );
    out
}
