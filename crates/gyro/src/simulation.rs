//! Step G.5. The gyroscope in time: the reduced two-degree-of-freedom equations integrated
//! directly, with the control loops closed on the demodulated wave.
//!
//! Definition. `ÿ = f(t) - (B_0 + Ω B_Ω) ẏ - (S̃ - Ω² C̃ + Ω̇ G̃) y` ([`crate::equations`]),
//! integrated by the classical fourth-order Runge-Kutta method with a fixed step of
//! `1/N` of the period `2π/ω`. At the start of each step the wave is demodulated
//! ([`crate::control::demodulate`]) and the loops compute `(u_s, v_c, v_s)`, held over the step
//! (a digital controller); the carriers `sin φ`, `cos φ` advance with `ω` inside the step.
//! The demodulation uses `ẏ + ½ Ω B_Ω y` (the velocity relative to the precessing wave) in
//! place of `ẏ`, which removes the `O(nKΩ/ω)` fast ripple of the demodulated quadrature. (The
//! averaged equations use `ẏ`; their `-nKΩ̇ a/(2ω)` term in `q̇` is the rate of change of the
//! `O(nKΩ/ω)` offset between the two definitions, so with a changing rate the two quadratures
//! differ by that offset while the pattern angles agree.)
//! The step-size study ([`step_study`]) runs `N`, `2N`, `4N` and reports the observed order.
//!
//! Requirements. The wave is reported as its mean over the first and the last period
//! (centred at `t_0` and `t_1`); the drift is `(ϑ̄(t_1) - ϑ̄(t_0) + K ∫_{t_0}^{t_1} Ω dt)/(t_1 - t_0)`,
//! `ϑ = ψ/n`.
//!
//! Reference. Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.1 (RK4).

use crate::control::{Loops, Operation, Wave, demodulate};
use crate::equations::Reduced;
use crate::rate::RateInput;
use nalgebra::{Matrix2, SMatrix, SVector};
use serde::Serialize;
use std::f64::consts::PI;

/// One sample of the time series.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Body pattern angle `ϑ = ψ/n`, degrees (continuous).
    pub pattern_angle_deg: f64,
    /// Amplitude `a` (y-coordinates, √kg·m).
    pub amplitude: f64,
    /// Quadrature `q` (y-coordinates, √kg·m).
    pub quadrature: f64,
    /// Amplitude-loop force `2ω u_s`, N/√kg.
    pub amplitude_force: f64,
    /// Quadrature-loop force `2ω v_c`, N/√kg.
    pub quadrature_force: f64,
    /// Rebalance force `2ω v_s`, N/√kg (0 in whole-angle operation).
    pub rebalance_force: f64,
    /// Input rate `Ω`, rad/s.
    pub rate_rad_s: f64,
}

/// The time integrator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Integrator {
    /// Classical fourth-order Runge-Kutta, `N` steps per period.
    Rk4,
    /// The exact propagator `exp(M Δ)` over one controller update `Δ = T/4` of the equations
    /// augmented with the carrier oscillator (`ḟ = ω f_q`, `ḟ_q = -ω f`), computed once by
    /// nalgebra's matrix exponential (Padé with scaling and squaring); for a constant rate only
    /// (a rate profile falls back to RK4). Exact up to round-off for the held control force.
    Exponential,
}

/// Settings of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Duration, s.
    pub duration_s: f64,
    /// RK4 steps per period `2π/ω` (also fixes the update interval `N/4` steps; with the
    /// exponential integrator the result does not depend on it beyond that).
    pub steps_per_period: usize,
    /// The integrator.
    pub integrator: Integrator,
    /// Record a sample every this many steps, rounded to whole controller updates (0: none).
    pub sample_every: usize,
}

/// What a run gives.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The wave averaged over the first period (phase: the instantaneous one at the start).
    pub start: Wave,
    /// The wave averaged over the last period (phase: the instantaneous one at the end).
    pub end: Wave,
    /// The centre of the first period, s.
    pub t_start: f64,
    /// The centre of the last period, s.
    pub t_end: f64,
    /// The run's duration (a whole number of steps), s.
    pub duration_s: f64,
    /// The rate-loop integrator at the end.
    pub integrator: f64,
    /// The mean of the indicated rate `-z/(n K_0)` over the last quarter (force-to-rebalance).
    pub indicated_rate_rad_s: f64,
    /// Steps taken (RK4 steps, or controller updates for the exact propagator).
    pub steps: usize,
    /// Step, s (RK4 step, or the update interval for the exact propagator).
    pub step_s: f64,
    /// `∫Ω dt` over `[t_start, t_end]`.
    pub rate_integral: f64,
    /// Samples.
    pub samples: Vec<Sample>,
}

impl Run {
    /// `(ϑ̄(t_1) - ϑ̄(t_0) + K ∫Ω dt)/(t_1 - t_0)`, rad/s, with the angular gain `k`.
    pub fn drift_rate(&self, n: u32, k: f64) -> f64 {
        ((self.end.psi - self.start.psi) / n as f64 + k * self.rate_integral)
            / (self.t_end - self.t_start)
    }
}

/// The initial state `y, ẏ` of a wave.
pub fn initial(w: &Wave, omega: f64) -> ([f64; 2], [f64; 2]) {
    let (c, s) = (w.psi.cos(), w.psi.sin());
    let (cp, sp) = (w.phase.cos(), w.phase.sin());
    let e = [c, s];
    let p = [-s, c];
    let y = [
        w.a * cp * e[0] + w.q * sp * p[0],
        w.a * cp * e[1] + w.q * sp * p[1],
    ];
    let yd = [
        omega * (-w.a * sp * e[0] + w.q * cp * p[0]),
        omega * (-w.a * sp * e[1] + w.q * cp * p[1]),
    ];
    (y, yd)
}

/// Integrates the reduced equations with the loops from the wave `w0`. `progress` is called
/// with the completed fraction about a hundred times.
pub fn simulate(
    r: &Reduced,
    loops: &Loops,
    rate: &RateInput,
    w0: Wave,
    nominal_gain: f64,
    s: &Settings,
    progress: &mut dyn FnMut(f64),
) -> Run {
    let n = r.n;
    let omega = r.lynch.omega_rad_s;
    let period = 2.0 * PI / omega;
    // the controller updates four times per period: the boxcar of the last four updates
    // spans one period and cancels the 2ω ripple of the osculating variables
    let nper = (s.steps_per_period / 4).max(1) * 4;
    let every = nper / 4;
    let h = period / nper as f64;
    let updates = ((s.duration_s / (h * every as f64)) * (1.0 - 1e-12))
        .ceil()
        .max(4.0) as usize;
    let steps = updates * every;
    let (y0, yd0) = initial(&w0, omega);
    let mut y = y0;
    let mut yd = yd0;
    let (ch, sh) = ((0.5 * omega * h).cos(), (0.5 * omega * h).sin());
    let constant = matches!(rate, RateInput::Constant(_));
    // plain scalars: the inner loop must be fast in debug builds too
    let flat = |m: &Matrix2<f64>| [m[(0, 0)], m[(0, 1)], m[(1, 0)], m[(1, 1)]];
    let (b0, bo, s0m, c0m, g0m) = (
        flat(&r.damping),
        flat(&r.coriolis),
        flat(&r.stiffness),
        flat(&r.centrifugal),
        flat(&r.rate_dot),
    );
    let matrices = |t: f64| -> ([f64; 4], [f64; 4]) {
        let (om, omd) = rate.at(t);
        let mut b = [0.0; 4];
        let mut k = [0.0; 4];
        for j in 0..4 {
            b[j] = b0[j] + bo[j] * om;
            k[j] = s0m[j] - c0m[j] * (om * om) + g0m[j] * omd;
        }
        (b, k)
    };
    let (mut bm, mut km) = matrices(0.0);
    let mut z = 0.0;
    let mut psi_hint = w0.psi;
    let mut samples = Vec::new();
    // boxcar over the last period (four updates): running sums of a, q, ψ
    let mut ring = [[0.0f64; 3]; 4];
    let mut sums = [0.0f64; 3];
    let mut first = [0.0f64; 3];
    let mut indicated = 0.0;
    let mut indicated_count = 0usize;
    #[inline(always)]
    fn acc(y: [f64; 2], yd: [f64; 2], f: [f64; 2], b: &[f64; 4], k: &[f64; 4]) -> [f64; 2] {
        [
            f[0] - b[0] * yd[0] - b[1] * yd[1] - k[0] * y[0] - k[1] * y[1],
            f[1] - b[2] * yd[0] - b[3] * yd[1] - k[2] * y[0] - k[3] * y[1],
        ]
    }
    #[inline(always)]
    fn axpy(x: [f64; 2], a: f64, v: [f64; 2]) -> [f64; 2] {
        [x[0] + a * v[0], x[1] + a * v[1]]
    }
    // the exponential integrator: the exact propagator over one update of the linear system
    // augmented with the carrier oscillator (constant rate only)
    let exact = (s.integrator == Integrator::Exponential && constant).then(|| {
        let du = every as f64 * h;
        let mut m = SMatrix::<f64, 8, 8>::zeros();
        m[(0, 2)] = 1.0;
        m[(1, 3)] = 1.0;
        for r_ in 0..2 {
            for c_ in 0..2 {
                m[(2 + r_, c_)] = -km[2 * r_ + c_];
                m[(2 + r_, 2 + c_)] = -bm[2 * r_ + c_];
            }
            m[(2 + r_, 4 + r_)] = 1.0;
            m[(4 + r_, 6 + r_)] = omega;
            m[(6 + r_, 4 + r_)] = -omega;
        }
        (m * du).exp()
    });
    for j in 0..updates {
        let i0 = j * every;
        let t = i0 as f64 * h;
        let w = demodulate(y, momentum(y, yd, &bo, rate.at(t).0), omega, psi_hint);
        psi_hint = w.psi;
        let slot = j % 4;
        let x = [w.a, w.q, w.psi];
        for k in 0..3 {
            sums[k] += x[k] - ring[slot][k];
        }
        ring[slot] = x;
        let count = (j + 1).min(4) as f64;
        if j == 3 {
            first = sums;
        }
        let filtered = Wave {
            a: sums[0] / count,
            q: sums[1] / count,
            psi: sums[2] / count,
            phase: w.phase,
        };
        let (us, vc, vs) = loops.forces(&filtered, z);
        if loops.operation == Operation::ForceToRebalance && 4 * j >= 3 * updates {
            indicated += -z / (n as f64 * nominal_gain);
            indicated_count += 1;
        }
        if s.sample_every > 0 && j % (s.sample_every / every).max(1) == 0 {
            samples.push(sample(t, &w, n, omega, (us, vc, vs), rate.at(t).0));
        }
        z += (every as f64 * h) * loops.integrator_rate(&filtered);
        let (c, sn) = (w.psi.cos(), w.psi.sin());
        let e = [2.0 * omega * c, 2.0 * omega * sn];
        let p = [-2.0 * omega * sn, 2.0 * omega * c];
        let (mut cc, mut ss) = (w.phase.cos(), w.phase.sin());
        if j % (updates / 100).max(1) == 0 {
            progress(j as f64 / updates as f64);
        }
        if let Some(phi) = &exact {
            // f(τ) = P cos ωτ + Q sin ωτ
            let (a1, b1) = (us * ss, vc * cc + vs * ss); // cos ωτ coefficients on e, p
            let (a2, b2) = (us * cc, vs * cc - vc * ss); // sin ωτ coefficients
            let zv = SVector::<f64, 8>::from_column_slice(&[
                y[0],
                y[1],
                yd[0],
                yd[1],
                e[0] * a1 + p[0] * b1,
                e[1] * a1 + p[1] * b1,
                e[0] * a2 + p[0] * b2,
                e[1] * a2 + p[1] * b2,
            ]);
            let zn = phi * zv;
            y = [zn[0], zn[1]];
            yd = [zn[2], zn[3]];
            continue;
        }
        for i in i0..i0 + every {
            let t = i as f64 * h;
            // carriers at τ = 0, h/2, h
            let (c0, s0) = (cc, ss);
            let (c1, s1) = (c0 * ch - s0 * sh, s0 * ch + c0 * sh);
            let (c2, s2) = (c1 * ch - s1 * sh, s1 * ch + c1 * sh);
            (cc, ss) = (c2, s2);
            let force = |cc: f64, ss: f64| {
                let (x, yy) = (us * ss, vc * cc + vs * ss);
                [e[0] * x + p[0] * yy, e[1] * x + p[1] * yy]
            };
            let (f0, f1, f2) = (force(c0, s0), force(c1, s1), force(c2, s2));
            if !constant {
                (bm, km) = matrices(t);
            }
            let k1a = acc(y, yd, f0, &bm, &km);
            let (bh, kh) = if constant {
                (bm, km)
            } else {
                matrices(t + 0.5 * h)
            };
            let y2 = axpy(y, 0.5 * h, yd);
            let v2 = axpy(yd, 0.5 * h, k1a);
            let k2a = acc(y2, v2, f1, &bh, &kh);
            let y3 = axpy(y, 0.5 * h, v2);
            let v3 = axpy(yd, 0.5 * h, k2a);
            let k3a = acc(y3, v3, f1, &bh, &kh);
            let (be, ke) = if constant { (bm, km) } else { matrices(t + h) };
            let y4 = axpy(y, h, v3);
            let v4 = axpy(yd, h, k3a);
            let k4a = acc(y4, v4, f2, &be, &ke);
            for k in 0..2 {
                y[k] += h / 6.0 * (yd[k] + 2.0 * v2[k] + 2.0 * v3[k] + v4[k]);
                yd[k] += h / 6.0 * (k1a[k] + 2.0 * k2a[k] + 2.0 * k3a[k] + k4a[k]);
            }
        }
    }
    let t_final = steps as f64 * h;
    let last = demodulate(y, momentum(y, yd, &bo, rate.at(t_final).0), omega, psi_hint);
    let start = Wave {
        a: first[0] / 4.0,
        q: first[1] / 4.0,
        psi: first[2] / 4.0,
        phase: w0.phase,
    };
    let end = Wave {
        a: sums[0] / 4.0,
        q: sums[1] / 4.0,
        psi: sums[2] / 4.0,
        phase: last.phase,
    };
    // the updates at t_j = j (N/4) h: j = 0 .. 3 and M-4 .. M-1
    let du = every as f64 * h;
    let t_start = 1.5 * du;
    let t_end = (updates as f64 - 2.5) * du;
    let t_end_sample = t_final;
    let (us, vc, vs) = loops.forces(&last, z);
    if s.sample_every > 0 {
        samples.push(sample(
            t_end_sample,
            &last,
            n,
            omega,
            (us, vc, vs),
            rate.at(t_final).0,
        ));
    }
    progress(1.0);
    Run {
        start,
        end,
        t_start,
        t_end,
        duration_s: t_final,
        integrator: z,
        indicated_rate_rad_s: if indicated_count > 0 {
            indicated / indicated_count as f64
        } else {
            0.0
        },
        steps: if exact.is_some() { updates } else { steps },
        step_s: if exact.is_some() { every as f64 * h } else { h },
        rate_integral: rate.integral(t_end) - rate.integral(t_start),
        samples,
    }
}

/// `ẏ + ½ Ω B_Ω y`: the velocity relative to the precessing wave (for the perfect resonator
/// `ẏ = -ω a sin φ e - n K Ω J y`); demodulating with it removes the `O(n K Ω/ω)` ripple that the
/// Coriolis term puts into `ẏ`.
#[inline]
fn momentum(y: [f64; 2], yd: [f64; 2], bo: &[f64; 4], om: f64) -> [f64; 2] {
    [
        yd[0] + 0.5 * om * (bo[0] * y[0] + bo[1] * y[1]),
        yd[1] + 0.5 * om * (bo[2] * y[0] + bo[3] * y[1]),
    ]
}

fn sample(t: f64, w: &Wave, n: u32, omega: f64, f: (f64, f64, f64), rate: f64) -> Sample {
    Sample {
        time_s: t,
        pattern_angle_deg: (w.psi / n as f64).to_degrees(),
        amplitude: w.a,
        quadrature: w.q,
        amplitude_force: 2.0 * omega * f.0,
        quadrature_force: 2.0 * omega * f.1,
        rebalance_force: 2.0 * omega * f.2,
        rate_rad_s: rate,
    }
}

/// The drift rates (rad/s) at `N`, `2N`, `4N` steps per period, and the observed order
/// `log2(|d_N - d_2N| / |d_2N - d_4N|)` (`None` when the differences are at round-off).
pub fn step_study(
    r: &Reduced,
    loops: &Loops,
    rate: &RateInput,
    w0: Wave,
    nominal_gain: f64,
    duration: f64,
    n0: usize,
) -> ([f64; 3], Option<f64>) {
    let mut d = [0.0; 3];
    for (i, m) in [1, 2, 4].iter().enumerate() {
        let s = Settings {
            duration_s: duration,
            steps_per_period: n0 * m,
            integrator: Integrator::Rk4,
            sample_every: 0,
        };
        let run = simulate(r, loops, rate, w0, nominal_gain, &s, &mut |_| {});
        d[i] = run.drift_rate(r.n, r.lynch.angular_gain);
    }
    let (e1, e2) = ((d[0] - d[1]).abs(), (d[1] - d[2]).abs());
    let order =
        (e2 > 0.0 && e1 > 0.0 && e1 > 1e3 * f64::EPSILON * d[2].abs()).then(|| (e1 / e2).log2());
    (d, order)
}
