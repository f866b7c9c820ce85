//! The main job: the §3 steps and, when imperfections are given, the §4 steps, with the §3
//! model derived once and the §4 model (the slow part) derived in a second thread meanwhile.
//!
//! Requirements: the result is the same as [`crate::section3::ideal`] followed by
//! [`crate::section4::imperfect`] (tested in `tests/provenance.rs`); only faster.

use crate::section4::Imperfections;
use crate::step::Derivation;
use hrg_model::{ModelError, Resonator};

/// `(§3, §4 when imperfections are given)` for a resonator.
pub fn main_job(
    r: &Resonator,
    imp: &Imperfections,
) -> Result<(Derivation, Option<Derivation>), ModelError> {
    r.validate()?;
    if !imp.is_empty() {
        imp.validate(r)?;
    }
    std::thread::scope(|scope| {
        let imperfect = (!imp.is_empty())
            .then(|| scope.spawn(|| hrg_model::derive_imperfect(r.mode, r.pole_angle_deg)));
        let ideal = hrg_model::derive(r.mode, r.pole_angle_deg)?;
        let res = ideal.coefficients().evaluate(r);
        let d3 = crate::section3::steps(&ideal, r, &res);
        let d4 = match imperfect {
            None => None,
            Some(h) => {
                let d = h.join().map_err(|_| {
                    ModelError::Structure("the §4 derivation thread panicked".into())
                })??;
                Some(crate::section4::steps(&ideal, &d, r, imp)?)
            }
        };
        Ok((d3, d4))
    })
}
