//! Step G.6. A gyroscope run: the equations assembled and reduced, the loops closed, the
//! direct simulation and the averaged equations side by side, and the closed forms of the
//! errors.
//!
//! Definition. For whole-angle operation the drift is `d = ϑ̇ + K Ω` (simulated: from the
//! demodulated pattern angle; averaged: from the averaged equations with the same loops; closed
//! form: [`crate::averaged::drift_rate`] at the initial angle with `q = 0`). In
//! force-to-rebalance operation the drift is the one the rebalance force holds,
//! `d = z/n + K Ω` (simulated: from the indicated rate over the last quarter of the run). For
//! force-to-rebalance the indicated rate is `Ω̂ = -z/(n K_0)`; its bias is `Ω̂` at `Ω = 0`
//! (closed form `-d(ϑ_0)/K_0`, `d(ϑ) = (Δ(1/τ)/(2n)) sin 2n(ϑ - θ_τ)`) and its scale factor
//! `(Ω̂(Ω) - Ω̂(0))/Ω` (closed form `K/K_0`, exactly 1 to first order in the imperfections).

use crate::averaged::{Averaged, drift_rate};
use crate::control::{Loops, Operation, Wave};
use crate::equations::{GyroModel, Lynch, first_order};
use crate::imperfections::Imperfections;
use crate::rate::RateInput;
use crate::simulation::{Run, Settings, simulate};
use hrg_model::{ModelError, Resonator};
use std::f64::consts::PI;

/// rad/s to degrees per hour.
pub const DEG_PER_H: f64 = 180.0 / PI * 3600.0;

/// What a run is asked to do.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Input rate.
    pub rate: RateInput,
    /// Operation.
    pub operation: Operation,
    /// Initial (whole-angle) or held (force-to-rebalance) body pattern angle, degrees.
    pub initial_angle_deg: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// RK4 steps per period (the controller updates every `N/4` steps).
    pub steps_per_period: usize,
    /// The integrator.
    pub integrator: crate::simulation::Integrator,
    /// Samples per period recorded for the time series (0: none).
    pub samples_per_period: usize,
    /// `false`: the quadrature loop is open (to watch the quadrature grow).
    pub quadrature_loop: bool,
    /// `false`: the amplitude loop is open (to watch the energy decay).
    pub amplitude_loop: bool,
}

impl Scenario {
    /// Validates the duration, the steps and the rate (`|Ω| <= ω0/10`).
    pub fn validate(&self, omega0: f64) -> Result<(), ModelError> {
        let bad = |field: &str, value: String, allowed: String| ModelError::Parameter {
            field: field.into(),
            value,
            allowed,
        };
        if !(self.duration_s.is_finite() && self.duration_s > 0.0 && self.duration_s <= 3600.0) {
            return Err(bad(
                "duration",
                hrg_model::resonator::show(self.duration_s),
                "0 < duration <= 3600 (s)".into(),
            ));
        }
        if !(8..=4096).contains(&self.steps_per_period) {
            return Err(bad(
                "steps_per_period",
                self.steps_per_period.to_string(),
                "an integer 8 <= steps_per_period <= 4096".into(),
            ));
        }
        if !self.initial_angle_deg.is_finite() {
            return Err(bad(
                "initial_angle_deg",
                self.initial_angle_deg.to_string(),
                "a finite angle in degrees".into(),
            ));
        }
        let field = match self.rate {
            RateInput::Constant(_) => "rate",
            RateInput::Profile(_) => "rate_profile",
        };
        let m = self.rate.max_abs();
        if !(m.is_finite() && m <= omega0 / 10.0) {
            return Err(bad(
                field,
                hrg_model::resonator::show(m),
                format!(
                    "|rate| <= ω₀/10 = {} rad/s (slow rotation)",
                    hrg_model::error::bound(omega0 / 10.0)
                ),
            ));
        }
        Ok(())
    }
}

/// The results of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Mode number.
    pub n: u32,
    /// Lynch's parameters (exact reduction).
    pub lynch: Lynch,
    /// Lynch's parameters to first order in the imperfections (closed forms).
    pub lynch_first_order: Lynch,
    /// `K_0` of the ideal resonator.
    pub precession_factor: f64,
    /// `f_h - f_l`, Hz.
    pub frequency_split_hz: f64,
    /// The direct simulation.
    pub run: Run,
    /// The averaged equations' state `(a, q, ψ, δ, z)` at the centre of the first period.
    pub averaged_start: [f64; 5],
    /// The averaged equations' state at the centre of the last period (`run.t_end`).
    pub averaged_end: [f64; 5],
    /// Simulated drift beyond `-K Ω`, rad/s.
    pub drift_rate: f64,
    /// Averaged drift beyond `-K Ω`, rad/s.
    pub averaged_drift_rate: f64,
    /// Closed-form drift at the initial angle, rad/s.
    pub closed_form_drift_rate: f64,
    /// Force-to-rebalance: simulated bias, rad/s.
    pub bias: Option<f64>,
    /// Force-to-rebalance: closed-form bias, rad/s.
    pub closed_form_bias: Option<f64>,
    /// Force-to-rebalance: simulated scale factor (`None` at zero rate).
    pub scale_factor: Option<f64>,
    /// Closed-form scale factor `K/K_0`.
    pub closed_form_scale_factor: f64,
    /// Indicated rate, rad/s (force-to-rebalance).
    pub indicated_rate: Option<f64>,
    /// The reference amplitude.
    pub amplitude: f64,
}

/// Runs a scenario.
pub fn run(
    model: &GyroModel,
    r: &Resonator,
    imp: &Imperfections,
    sc: &Scenario,
    progress: &mut dyn FnMut(f64),
) -> Result<Report, ModelError> {
    let eqs = model.equations(r, imp)?;
    sc.validate(eqs.omega0)?;
    let red = eqs.reduce();
    let l = red.lynch;
    let n = model.n;
    let nf = n as f64;
    let k0 = model.nominal_gain();
    let amplitude = eqs.mean_mass.sqrt() * 1e-6;
    let psi0 = nf * sc.initial_angle_deg.to_radians();
    let mut loops = Loops::new(sc.operation, amplitude, psi0, l.inv_tau_per_s);
    if !sc.quadrature_loop {
        loops.quadrature_gain = 0.0;
    }
    if !sc.amplitude_loop {
        loops.amplitude_gain = 0.0;
        loops.inv_tau = 0.0;
    }
    let w0 = Wave {
        a: amplitude,
        q: 0.0,
        psi: psi0,
        phase: 0.0,
    };
    let period = 2.0 * PI / l.omega_rad_s;
    let settings = Settings {
        duration_s: sc.duration_s,
        steps_per_period: sc.steps_per_period,
        integrator: sc.integrator,
        sample_every: sc
            .steps_per_period
            .checked_div(sc.samples_per_period)
            .map_or(0, |k| k.max(1)),
    };
    let sim = simulate(&red, &loops, &sc.rate, w0, k0, &settings, progress);
    let avg = Averaged {
        reduced: &red,
        loops,
        rate: &sc.rate,
    };
    // The averaged equations: a step of a tenth of the fastest loop time constant.
    let fastest = loops
        .amplitude_gain
        .max(loops.quadrature_gain)
        .max(loops.rate_proportional * (sc.operation == Operation::ForceToRebalance) as u8 as f64)
        .max(1.0 / period.max(1e-300) * 0.0)
        .max(1e-3);
    let steps_for = |span: f64| ((span * fastest * 10.0).ceil() as usize).max(100);
    let x0 = [amplitude, 0.0, psi0, 0.0, 0.0];
    let averaged_start = avg.integrate(x0, sim.t_start, steps_for(sim.t_start));
    let span = sim.t_end - sim.t_start;
    let averaged_end = avg.integrate_from(sim.t_start, averaged_start, span, steps_for(span));
    let rate_end = sc.rate.at(sim.t_end).0;
    let (drift, averaged_drift) = match sc.operation {
        Operation::WholeAngle => (
            sim.drift_rate(n, l.angular_gain),
            ((averaged_end[2] - averaged_start[2]) / nf + l.angular_gain * sim.rate_integral)
                / span,
        ),
        // the drift that the rebalance force holds: z = n (d - K Ω)
        Operation::ForceToRebalance => (
            l.angular_gain * rate_end - k0 * sim.indicated_rate_rad_s,
            averaged_end[4] / nf + l.angular_gain * rate_end,
        ),
    };
    let closed = drift_rate(&l, n, sc.initial_angle_deg.to_radians(), 1.0, 0.0);
    let closed_sf = l.angular_gain / k0;
    let (bias, closed_bias, sf, indicated) = match sc.operation {
        Operation::WholeAngle => (None, None, None, None),
        Operation::ForceToRebalance => {
            let ind = sim.indicated_rate_rad_s;
            let rate_mean = sc.rate.integral(sim.duration_s) / sim.duration_s;
            let (b, s) = if rate_mean == 0.0 {
                (ind, None)
            } else {
                let zero = RateInput::Constant(0.0);
                let run0 = simulate(
                    &red,
                    &loops,
                    &zero,
                    w0,
                    k0,
                    &Settings {
                        sample_every: 0,
                        ..settings
                    },
                    &mut |_| {},
                );
                let b = run0.indicated_rate_rad_s;
                let last_rate = sc.rate.at(sim.duration_s).0;
                (b, (last_rate != 0.0).then(|| (ind - b) / last_rate))
            };
            (Some(b), Some(-closed / k0), s, Some(ind))
        }
    };
    Ok(Report {
        n,
        lynch: l,
        lynch_first_order: first_order(model, r, imp),
        precession_factor: k0,
        frequency_split_hz: eqs.frequency_split_hz(),
        run: sim,
        averaged_start,
        averaged_end,
        drift_rate: drift,
        averaged_drift_rate: averaged_drift,
        closed_form_drift_rate: closed,
        bias,
        closed_form_bias: closed_bias,
        scale_factor: sf,
        closed_form_scale_factor: closed_sf,
        indicated_rate: indicated,
        amplitude,
    })
}
