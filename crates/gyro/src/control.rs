//! The two modes of operation and their control loops, acting on the slow variables of the
//! standing wave.
//!
//! Definition. In `y = M^{1/2} x` the standing wave is
//! `y = a cos φ e + q sin φ e⊥`, `ẏ = ω (-a sin φ e + q cos φ e⊥)`, `e = (cos ψ, sin ψ)`,
//! `e⊥ = (-sin ψ, cos ψ)`, with the amplitude `a`, the quadrature `q`, the electrical pattern
//! angle `ψ = n ϑ` (`ϑ` on the body) and the fast phase `φ`. Given `y` and `ẏ` these follow
//! exactly (Lynch's demodulation): with `u = y`, `v = ẏ/ω`, `uuᵀ + vvᵀ = a² eeᵀ + q² e⊥e⊥ᵀ`,
//! so `2ψ = atan2(2 S_12, S_11 - S_22)`, `a² - q² = √((S_11 - S_22)² + 4 S_12²)`,
//! `a² + q² = tr S`, `a q = u × v`, `φ = atan2(-v·e, u·e)`.
//!
//! The control force is `f_y = 2ω [u_s sin φ e + (v_c cos φ + v_s sin φ) e⊥]`; by the averaged
//! equations ([`crate::averaging`]) it adds `-u_s` to `ȧ`, `v_c` to `q̇` and
//! `-a v_s/(a² - q²)` to `ψ̇`:
//! - whole-angle (rate-integrating): the amplitude loop `u_s = k_a (a - a_ref) - a/τ` (with the
//!   mean damping fed forward) and the quadrature loop `v_c = -k_q q`; the pattern is free;
//! - force-to-rebalance (rate): in addition `v_s = a (k_p e_ψ + z)`, `ż = k_i e_ψ`,
//!   `e_ψ = ψ - ψ_ref`, holds the pattern; at rest `z = n (d - K Ω)` with `d` the drift, so the
//!   rate indicated with the nominal gain `K_0` is `Ω̂ = -z / (n K_0) = (K/K_0) Ω - d/K_0`:
//!   scale factor `K/K_0`, bias `-d/K_0`.
//!
//! Reference. Lynch (1995), §§ "whole angle" and "force to rebalance"; IEEE Std 1431-2004.

use serde::Serialize;

/// The mode of operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Operation {
    /// Rate-integrating: the pattern is free; its angle measures the rotation angle.
    WholeAngle,
    /// Rate: a force holds the pattern; its magnitude measures the rate.
    ForceToRebalance,
}

/// The slow variables of the standing wave.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Wave {
    /// Amplitude `a >= 0`.
    pub a: f64,
    /// Quadrature `q`.
    pub q: f64,
    /// Electrical pattern angle `ψ = n ϑ`, rad (continuous).
    pub psi: f64,
    /// Fast phase `φ`, rad.
    pub phase: f64,
}

/// Demodulates `(y, ẏ)` into the wave, choosing `ψ` nearest to `psi_hint` (mod π).
pub fn demodulate(y: [f64; 2], ydot: [f64; 2], omega: f64, psi_hint: f64) -> Wave {
    let u = y;
    let v = [ydot[0] / omega, ydot[1] / omega];
    let s11 = u[0] * u[0] + v[0] * v[0];
    let s22 = u[1] * u[1] + v[1] * v[1];
    let s12 = u[0] * u[1] + v[0] * v[1];
    let diff = (s11 - s22).hypot(2.0 * s12);
    let tr = s11 + s22;
    let a = (0.5 * (tr + diff)).max(0.0).sqrt();
    let mut psi = 0.5 * (2.0 * s12).atan2(s11 - s22);
    let k = ((psi_hint - psi) / std::f64::consts::PI).round();
    psi += k * std::f64::consts::PI;
    let (c, s) = (psi.cos(), psi.sin());
    let ue = u[0] * c + u[1] * s;
    let ve = v[0] * c + v[1] * s;
    let cross = u[0] * v[1] - u[1] * v[0];
    let q = if a > 0.0 { cross / a } else { 0.0 };
    Wave {
        a,
        q,
        psi,
        phase: (-ve).atan2(ue),
    }
}

/// Loop gains and references.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Loops {
    /// Operation.
    pub operation: Operation,
    /// `a_ref`.
    pub amplitude: f64,
    /// `k_a`, 1/s.
    pub amplitude_gain: f64,
    /// `k_q`, 1/s.
    pub quadrature_gain: f64,
    /// `k_p`, 1/s (force-to-rebalance).
    pub rate_proportional: f64,
    /// `k_i`, 1/s² (force-to-rebalance).
    pub rate_integral: f64,
    /// `ψ_ref`, rad (force-to-rebalance).
    pub psi_ref: f64,
    /// The mean damping fed forward, `1/τ`, 1/s.
    pub inv_tau: f64,
}

impl Loops {
    /// Loops with bandwidths well below the resonance: `k_a = k_q = 2π · 50 Hz`, a rate loop of
    /// natural frequency `2π · 50 Hz` and damping ratio 1.
    pub fn new(operation: Operation, amplitude: f64, psi_ref: f64, inv_tau: f64) -> Self {
        let wn = 2.0 * std::f64::consts::PI * 50.0;
        Loops {
            operation,
            amplitude,
            amplitude_gain: wn,
            quadrature_gain: wn,
            rate_proportional: 2.0 * wn,
            rate_integral: wn * wn,
            psi_ref,
            inv_tau,
        }
    }

    /// `(u_s, v_c, v_s)` for a wave and the rate-loop integrator `z`.
    #[inline]
    pub fn forces(&self, w: &Wave, z: f64) -> (f64, f64, f64) {
        let us = self.amplitude_gain * (w.a - self.amplitude) - w.a * self.inv_tau;
        let vc = -self.quadrature_gain * w.q;
        let vs = match self.operation {
            Operation::WholeAngle => 0.0,
            Operation::ForceToRebalance => {
                w.a * (self.rate_proportional * (w.psi - self.psi_ref) + z)
            }
        };
        (us, vc, vs)
    }

    /// `ż = k_i (ψ - ψ_ref)` (0 in whole-angle operation).
    #[inline]
    pub fn integrator_rate(&self, w: &Wave) -> f64 {
        match self.operation {
            Operation::WholeAngle => 0.0,
            Operation::ForceToRebalance => self.rate_integral * (w.psi - self.psi_ref),
        }
    }
}
