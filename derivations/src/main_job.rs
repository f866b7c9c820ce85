//! The main job: the §3 steps and, when imperfections are given, the §4 steps, with the §3
//! model derived once and the §4 model derived in a second thread meanwhile; the second thread
//! also builds the §4 steps once the §3 model is there, while the first builds the §3 steps.
//!
//! Requirements: the result is the same as [`crate::section3::ideal`] followed by
//! [`crate::section4::imperfect`] (tested in `tests/provenance.rs`); only faster.

use crate::section4::Imperfections;
use crate::step::Derivation;
use hrg_model::{IdealDerivation, ModelError, Resonator};
use std::sync::{Arc, mpsc};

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
        // the §3 model, handed to the §4 thread when it is derived (dropped unsent on an error,
        // which ends the §4 thread)
        let (send_ideal, ideal_rx) = mpsc::channel::<Arc<IdealDerivation>>();
        let imperfect = (!imp.is_empty()).then(|| {
            scope.spawn(move || -> Result<Derivation, ModelError> {
                let d = hrg_model::derive_imperfect(r.mode, r.pole_angle_deg)?;
                let ideal = ideal_rx.recv().map_err(|_| {
                    ModelError::Structure("the §3 derivation ended without a model".into())
                })?;
                crate::section4::steps(&ideal, &d, r, imp)
            })
        });
        let ideal = Arc::new(hrg_model::derive(r.mode, r.pole_angle_deg)?);
        // the receiver is gone only when the §4 thread has already failed; its error is
        // reported below
        let _ = send_ideal.send(Arc::clone(&ideal));
        let res = ideal.coefficients().evaluate(r);
        let d3 = crate::section3::steps(&ideal, r, &res);
        let d4 = match imperfect {
            None => None,
            Some(h) => Some(h.join().map_err(|_| {
                ModelError::Structure("the §4 derivation thread panicked".into())
            })??),
        };
        Ok((d3, d4))
    })
}
