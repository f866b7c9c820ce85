//! Step B.4 (continued). The standard errors of a measured split and axis, propagated through
//! the identification of the equivalent `2n`-th harmonic and the plan to the residual split.
//!
//! Definition. A measurement `(Δf, ϑ_l)` with standard errors `(σ_f, σ_ϑ)` (for example
//! identified from a ring-down record by `hrg identify`) is identified as the anisotropic mass
//! `z = d(Δf) e^{i 2n ϑ_l}` (kg, the complex `(M_pp - M_qq)/2 + i M_pq`, [`crate::identify`]),
//! and the plan removes the masses that cancel it, leaving the recomputed residual `r₀`
//! (`0` up to round-off when the plan cancels the split; larger when a bound per site binds).
//! The true resonator differs from the measured one by the errors `(δΔf, δϑ)`; to first order its
//! anisotropy is `z + δz` with
//! `δz = e^{i 2n ϑ_l} (d'(Δf) δΔf + i 2n d δϑ)`, `d' = 1/(∂Δf/∂d)`,
//! `∂Δf/∂d = (ω_h/(2(μ̄ - d)) + ω_l/(2(μ̄ + d)))/(2π)` (the derivative of [`crate::identify::split_of`]), `δϑ` in
//! radians. The removals are those planned, so the true residual is `r₀ + δz`. The two terms
//! of `δz` are orthogonal (radial and tangential), so its mean square is
//! `σ_z² = E|δz|² = (d' σ_f)² + (2n d σ_ϑ)²` whatever the correlation of the two errors (which
//! the identification does not report). The residual split is `s(|r₀ + δz|)` with
//! `s = split_of(μ̄, k, ·)`, increasing; to first order, by the triangle inequality,
//! `s(|r₀ + δz|) <= Δf_after + s'(|r₀|) |δz|` with `Δf_after` the plan's recomputed split. The
//! predicted residual split is `Δf_after` with the standard error `σ_res = s'(|r₀|) σ_z`
//! (the root mean square of the increase), and the bound is `Δf_after + 3 σ_res`: for Gaussian
//! errors `|δz| > 3 σ_z` has the probability `e^{-9} = 1.2·10⁻⁴` when the two parts are equal
//! and at most `P(|N(0,1)| > 3) = 0.27 %` when all of the error lies along one direction (the
//! worst case), so the bound holds with a probability of at least 99.73 %.
//!
//! Requirements. The propagation is first order in `σ/Δf`: the true anisotropy lies on the arc
//! of radius `d + δd`, not on its tangent, which adds at most the fraction `|δd|/(2d)` to the
//! axis part (`1 - cos x <= x²/2`): at three standard errors `3σ_f/(2Δf)`, 1.5 % of it for a
//! split at 100 standard errors, 30 % at the 5 from which `hrg identify` calls a split resolved
//! (where the bound's margin over the 1-D worst case still covers it: a test). The residual is
//! assumed small against `μ̄`. A Monte Carlo over the errors, each draw identified as its
//! equivalent harmonic and recomputed from scratch with the planned removals, checks the
//! standard error and the bound (`crates/balancing/tests/uncertainty.rs`). Model errors (a
//! resonator other than the model's, the mean-mass change of the removals) are not in it.
//!
//! Reference. The delta method (first-order propagation of errors), e.g. Seber & Wild,
//! *Nonlinear Regression* (1989), §5.1; the plan of step B.3.

use crate::identify::{Measurement, anisotropic_mass};
use crate::plan::{Balancer, Plan, with_removals};
use hrg_model::ModelError;
use schemars::JsonSchema;
use serde::Serialize;
use std::f64::consts::PI;

/// How many standard errors the bound is above the predicted residual split.
pub const BOUND_STANDARD_ERRORS: f64 = 3.0;

/// The least probability that the bound holds, for Gaussian errors of any correlation
/// (`1 - P(|N(0,1)| > 3)`).
pub const BOUND_COVERAGE: f64 = 0.9973;

/// The standard errors of a measurement.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
pub struct MeasurementErrors {
    /// `σ_f`, Hz.
    pub split_hz: f64,
    /// `σ_ϑ`, degrees.
    pub axis_deg: f64,
}

/// The measurement's errors propagated to the residual split of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
pub struct ResidualSplit {
    /// The plan's recomputed split for the measured resonator, `Δf_after`, Hz.
    pub predicted_hz: f64,
    /// The part of `σ_res` from the split's error, `s'(|r₀|) d' σ_f`, Hz.
    pub from_split_error_hz: f64,
    /// The part of `σ_res` from the axis' error, `s'(|r₀|) 2n d σ_ϑ`, Hz.
    pub from_axis_error_hz: f64,
    /// `σ_res`, the root sum of squares of the two parts, Hz.
    pub standard_error_hz: f64,
    /// `Δf_after + 3 σ_res`, Hz.
    pub bound_hz: f64,
    /// [`BOUND_STANDARD_ERRORS`].
    pub bound_standard_errors: f64,
    /// [`BOUND_COVERAGE`].
    pub bound_coverage: f64,
}

impl ResidualSplit {
    /// The account of a predicted split and the two parts of its standard error:
    /// `σ_res = hypot(from_split, from_axis)`, the bound `predicted + 3 σ_res`.
    pub fn new(predicted_hz: f64, from_split_error_hz: f64, from_axis_error_hz: f64) -> Self {
        let sigma = from_split_error_hz.hypot(from_axis_error_hz);
        ResidualSplit {
            predicted_hz,
            from_split_error_hz,
            from_axis_error_hz,
            standard_error_hz: sigma,
            bound_hz: predicted_hz + BOUND_STANDARD_ERRORS * sigma,
            bound_standard_errors: BOUND_STANDARD_ERRORS,
            bound_coverage: BOUND_COVERAGE,
        }
    }
}

/// `∂Δf/∂d` of [`crate::identify::split_of`], Hz per kg: `(ω_h/(2(μ̄ - d)) + ω_l/(2(μ̄ + d)))/(2π)`.
pub fn split_derivative(mu: f64, k: f64, d: f64) -> f64 {
    let wl = (k / (mu + d)).sqrt();
    let wh = (k / (mu - d)).sqrt();
    (wh / (2.0 * (mu - d)) + wl / (2.0 * (mu + d))) / (2.0 * PI)
}

impl Balancer {
    /// Propagates the standard errors `e` of the measurement `m` to the residual split of
    /// `plan` (planned for the equivalent harmonic of `m`).
    pub fn residual_split(
        &self,
        m: &Measurement,
        e: &MeasurementErrors,
        plan: &Plan,
    ) -> Result<ResidualSplit, ModelError> {
        for (field, v) in [
            ("split_standard_error_hz", e.split_hz),
            ("axis_standard_error_deg", e.axis_deg),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ModelError::Parameter {
                    field: field.into(),
                    value: hrg_model::resonator::show(v),
                    allowed: "a finite standard error >= 0".into(),
                });
            }
        }
        let s = self.split.system(&self.resonator, &[], &[])?;
        let (mu, k) = (s.mass_isotropic, s.stiffness);
        let d = anisotropic_mass(mu, k, m.split_hz).ok_or_else(|| ModelError::Parameter {
            field: "measured_split_hz".into(),
            value: m.split_hz.to_string(),
            allowed: "a finite split >= 0 Hz that the model can produce".into(),
        })?;
        let h = self.identify(m)?;
        let r0 = self.anisotropy(&[h], &with_removals(&[], &plan.removals))?;
        let slope = split_derivative(mu, k, r0[0].hypot(r0[1]));
        let n = self.n() as f64;
        let from_split = slope * e.split_hz / split_derivative(mu, k, d);
        let from_axis = slope * 2.0 * n * d * e.axis_deg.to_radians();
        Ok(ResidualSplit::new(
            plan.after.split.frequency_split_hz,
            from_split,
            from_axis,
        ))
    }
}
