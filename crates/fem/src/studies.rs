//! Parameter studies for the documentation: the paper's Table 2 (inextensional model against
//! 3-D FE) and the fillet sweeps of its Fig. 7(g)-(h).
//!
//! Definition. Each row is one resonator analysed by [`crate::analysis::analyse`] at a
//! tolerance, beside the inextensional model of the same shell ([`crate::analysis::inextensional`]):
//! the default resonator; `R/h` from 10 to 60 (thickness `R/(R/h)`, `R = 15 mm`); clamped cuts at
//! `theta0 = 5, 10, 15, 20` degrees; a stem (`r_s = 3 mm`, 5 mm inside and outside) with sharp
//! corners and with 1 mm fillets. The sweeps vary one fillet radius of that stem.
//!
//! Requirements. Costly (a refined mesh sequence per row): for the docs generator and
//! benchmarks, not for tests.
//!
//! Reference. Paper §5, Table 2 and Fig. 7(g)-(h).

use crate::analysis::{Analysis, analyse};
use crate::mesh::Stem;
use hrg_model::{ModelError, Resonator};

/// One row of Table 2.
#[derive(Clone, Debug)]
pub struct Row {
    /// What the row is.
    pub label: String,
    /// The analysis.
    pub analysis: Analysis,
}

impl Row {
    /// `f0 / f_FE - 1`, the inextensional model's relative excess.
    pub fn relative_difference(&self) -> f64 {
        self.analysis.inextensional.natural_frequency_hz / self.analysis.natural_frequency_hz.value
            - 1.0
    }
}

/// The stem of the studies: `r_s = 3 mm`, 5 mm inside and outside, sharp corners.
pub fn study_stem() -> Stem {
    Stem {
        radius: 0.003,
        inner_length: 0.005,
        outer_length: 0.005,
        ..Stem::default()
    }
}

/// The rows of Table 2 (module doc) at a tolerance.
pub fn table2(tolerance: f64) -> Result<Vec<Row>, ModelError> {
    let d = Resonator::default();
    let mut cases: Vec<(String, Resonator, Stem)> =
        vec![("default resonator".into(), d.clone(), Stem::default())];
    for rh in [10.0, 20.0, 30.0, 40.0, 50.0, 60.0] {
        cases.push((
            format!("R/h = {rh}"),
            Resonator {
                thickness: d.radius / rh,
                ..d.clone()
            },
            Stem::default(),
        ));
    }
    for cut in [5.0, 10.0, 15.0, 20.0] {
        cases.push((
            format!("clamped cut θ0 = {cut}°"),
            Resonator {
                pole_angle_deg: cut,
                ..d.clone()
            },
            Stem::default(),
        ));
    }
    cases.push(("stem, sharp corners".into(), d.clone(), study_stem()));
    cases.push((
        "stem, 1 mm fillets".into(),
        d.clone(),
        Stem {
            inner_fillet_radius: 0.001,
            outer_fillet_radius: 0.001,
            ..study_stem()
        },
    ));
    cases
        .into_iter()
        .map(|(label, r, st)| {
            Ok(Row {
                label,
                analysis: analyse(&r, &st, tolerance)?,
            })
        })
        .collect()
}

/// FE frequency against one fillet radius of [`study_stem`] (the other corner sharp):
/// `(radius, analysis)` pairs.
pub fn fillet_sweep(
    inner: bool,
    radii: &[f64],
    tolerance: f64,
) -> Result<Vec<(f64, Analysis)>, ModelError> {
    let r = Resonator::default();
    radii
        .iter()
        .map(|&rf| {
            let st = if inner {
                Stem {
                    inner_fillet_radius: rf,
                    ..study_stem()
                }
            } else {
                Stem {
                    outer_fillet_radius: rf,
                    ..study_stem()
                }
            };
            Ok((rf, analyse(&r, &st, tolerance)?))
        })
        .collect()
}
