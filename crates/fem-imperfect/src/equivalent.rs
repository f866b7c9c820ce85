//! The equivalent `2n`-th density harmonic of a measured split and axis, in the 3-D model.
//!
//! Definition. A measurement gives the split `Delta f_m` and the low mode's axis `theta_m`
//! of the working pair, not the imperfection. Its equivalent in the 3-D model (with the stem,
//! on the body of the request) is the density harmonic
//! `rho = rho_0 [1 + eps cos 2n(phi - phi_e)]` (on the request's region) whose coupled solve
//! reproduces both. By the mirror symmetry of that body about `phi = phi_e` the pair's axes are
//! `phi_e` and `phi_e + 90°/n` exactly, at every order; the first-order mass part of the split
//! ([`crate::first_order::split_parts`], `eps = 1`, phase 0, on the mesh of [`COEFFICIENT_LEVEL`]) is
//! `Delta f_1 = C eps` with the signed `C = c f_0`: `C > 0` puts the low axis at `phi_e`, so
//! `phi_e = theta_m` for `C > 0` and `theta_m + 90°/n` otherwise, and `eps > 0` solves the
//! scalar equation
//!
//! `S(eps) = Delta f_m`,
//!
//! `S` the split of the mesh sequence of [`crate::analysis::analyse`] (every order in `eps`,
//! the truncation and the mesh of `hrg fem`). It is solved by the secant method from the
//! first-order estimate `eps_1 = Delta f_m / |C|`: `eps_2 = eps_1 Delta f_m / S(eps_1)` (the
//! secant through `S(0) = 0`), then the secant through the last two iterates, until
//! `|S - Delta f_m|` is below [`SPLIT_TOLERANCE`] `Delta f_m` or the rounding of the split
//! ([`SPLIT_ROUNDING`] `f_0`: the split is a difference of two frequencies, each with its
//! algebraic error), or after [`MAX_ITERATIONS`] analyses. The
//! residuals of the split and the axis are those of the last analysis, computed after it, not
//! the stopping rule's promise. `S` is smooth in `eps` on one mesh; between analyses the mesh
//! sequence may end on another mesh, which moves `S` by at most its mesh error: then the
//! iteration stops at that level and the residual says so.
//!
//! Requirements. `Delta f_m > 0` finite, `theta_m` finite; `|eps| < 1` (the density positive);
//! the request without other imperfections.
//!
//! Reference. Huo, Ren, Yi & Wang, Chinese J. Aeronautics 2020, §4 (the split of the `2n`-th
//! harmonic); the secant method: Dennis & Schnabel (1983), §2.6.

use crate::analysis::{ImperfectAnalysis, Request, analyse, sigma, system};
use crate::coupled::harmonic_set;
use crate::first_order::split_parts;
use hrg_fem::mesh::Shape;
use hrg_fem::{FemError, Material};
use hrg_model::ModelError;
use hrg_model::density::DensityHarmonic;

/// The secant stops when the split is within this fraction of the measured one.
pub const SPLIT_TOLERANCE: f64 = 1e-10;
/// ... or within this fraction of `f_0`: ten times the rounding of the frequencies
/// ([`crate::analysis::ROUNDING`]), below which the split of the coupled solve moves with the
/// algebraic error of its two frequencies, not with `eps` (observed: `~1e-13 f_0`).
pub const SPLIT_ROUNDING: f64 = 10.0 * crate::analysis::ROUNDING;
/// The mesh level of the first-order coefficient `C`: it gives only the sign of the axis and
/// the secant's start; the secant itself solves on the mesh sequence.
pub const COEFFICIENT_LEVEL: usize = 3;
/// The largest number of analyses of the secant.
pub const MAX_ITERATIONS: usize = 6;

/// A measured split and low axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// `Delta f_m`, Hz.
    pub split_hz: f64,
    /// `theta_m`, degrees (any finite value; reduced modulo `180°/n`).
    pub low_axis_deg: f64,
}

/// The equivalent harmonic (module doc).
#[derive(Clone, Debug)]
pub struct Equivalent {
    /// `eps cos 2n(phi - phi_e)`.
    pub harmonic: DensityHarmonic,
    /// `eps_1 = Delta f_m / |C|`.
    pub first_order_amplitude: f64,
    /// The signed first-order coefficient `C = c f_0`, Hz per unit `eps`.
    pub coefficient_hz: f64,
    /// The amplitudes of the analyses, in order (the last is `harmonic.amplitude`).
    pub amplitudes: Vec<f64>,
    /// The analysis of the last amplitude (mesh sequence and truncation).
    pub analysis: ImperfectAnalysis,
    /// `S(eps) - Delta f_m` of that analysis, Hz.
    pub split_residual_hz: f64,
    /// Its low axis minus `theta_m`, degrees in `(-90°/n, 90°/n]`.
    pub axis_residual_deg: f64,
}

fn bad(field: &str, value: f64, allowed: &str) -> FemError {
    FemError::Model(ModelError::parameter(
        field,
        hrg_model::resonator::show(value),
        allowed,
    ))
}

/// The signed first-order coefficient `C` (module doc) of the body of `base`, Hz per unit `eps`.
pub fn coefficient(shape: &Shape, mat: &Material, base: &Request) -> Result<f64, FemError> {
    let n = base.n;
    let unit = Request {
        harmonics: vec![DensityHarmonic {
            order: 2 * n,
            amplitude: 1.0,
            phase_deg: 0.0,
        }],
        ..base.clone()
    };
    let set = harmonic_set(n, &[2 * n], n);
    let c = system(shape, mat, &unit, &set, COEFFICIENT_LEVEL)?;
    Ok(split_parts(&c, n, sigma(shape, mat))?.mass_hz)
}

/// The equivalent harmonic of `m` on the body of `base` (module doc).
pub fn equivalent(
    shape: &Shape,
    mat: &Material,
    base: &Request,
    m: &Measured,
) -> Result<Equivalent, FemError> {
    let target = m.split_hz;
    if !(target.is_finite() && target > 0.0) {
        return Err(bad(
            "measured_split_hz",
            target,
            "a finite split > 0 Hz (a split to cancel)",
        ));
    }
    if !m.low_axis_deg.is_finite() {
        return Err(bad(
            "measured_axis_deg",
            m.low_axis_deg,
            "a finite azimuth in degrees",
        ));
    }
    let n = base.n;
    let period = 180.0 / n as f64;
    let axis = m.low_axis_deg.rem_euclid(period);
    let c = coefficient(shape, mat, base)?;
    let phase = if c > 0.0 { axis } else { axis + 0.5 * period };
    let reach = |eps: f64| {
        bad(
            "measured_split_hz",
            target,
            &format!(
                "a split whose equivalent {}th density harmonic has 0 < ε < 1 (ε = {} needed)",
                2 * n,
                hrg_model::resonator::show(eps)
            ),
        )
    };
    let run = |eps: f64| {
        if !(eps.is_finite() && eps > 0.0 && eps < 1.0) {
            return Err(reach(eps));
        }
        let req = Request {
            harmonics: vec![DensityHarmonic {
                order: 2 * n,
                amplitude: eps,
                phase_deg: phase,
            }],
            ..base.clone()
        };
        analyse(shape, mat, &req)
    };
    let eps1 = target / c.abs();
    let mut tried: Vec<(f64, ImperfectAnalysis)> = vec![(eps1, run(eps1)?)];
    while tried.len() < MAX_ITERATIONS {
        let (e, a) = tried.last().expect("an analysis");
        let s = a.split_hz.value;
        let f0 = a.finest().unperturbed_hz;
        if (s - target).abs() <= (SPLIT_TOLERANCE * target).max(SPLIT_ROUNDING * f0) {
            break;
        }
        let next = match tried.len() {
            1 => e * target / s,
            k => {
                let (e0, a0) = &tried[k - 2];
                let s0 = a0.split_hz.value;
                if s == s0 {
                    break;
                }
                e + (target - s) * (e - e0) / (s - s0)
            }
        };
        if next == *e {
            break;
        }
        let a = run(next)?;
        tried.push((next, a));
    }
    let (eps, analysis) = tried.pop().expect("an analysis");
    let mut amplitudes: Vec<f64> = tried.iter().map(|t| t.0).collect();
    amplitudes.push(eps);
    let d = (analysis.low_axis_deg.value - axis).rem_euclid(period);
    let axis_residual_deg = if d > 0.5 * period { d - period } else { d };
    Ok(Equivalent {
        harmonic: analysis.request.harmonics[0],
        first_order_amplitude: eps1,
        coefficient_hz: c,
        amplitudes,
        split_residual_hz: analysis.split_hz.value - target,
        axis_residual_deg,
        analysis,
    })
}

/// The splits the planned `removals` leave on the body of `req` (the equivalent harmonic
/// `eps cos 2n(phi - phi_e)` and nothing else) when the true split is `split_hz + sigma_split`
/// (the amplitude scaled to `eps (1 + sigma_split / split_hz)`, first order in `S`) and when
/// the true axis is turned by `sigma_axis_deg` (the phase `phi_e + sigma_axis_deg`), each by
/// the coupled solve on `level` and the harmonic set `set`, Hz: the check of the first-order
/// propagation of the errors to the residual split (the CLI's `--identified`).
#[allow(clippy::too_many_arguments)]
pub fn error_response(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    removals: &[hrg_model::point_mass::PointMass],
    split_hz: f64,
    errors: [f64; 2],
    set: &[u32],
    level: usize,
) -> Result<[f64; 2], FemError> {
    let h = req.harmonics[0];
    let moved = [
        DensityHarmonic {
            amplitude: h.amplitude * (1.0 + errors[0] / split_hz),
            ..h
        },
        DensityHarmonic {
            phase_deg: h.phase_deg + errors[1],
            ..h
        },
    ];
    let mut out = [0.0; 2];
    for (o, m) in out.iter_mut().zip(moved) {
        let mut r = req.clone();
        r.harmonics = vec![m];
        r.point_masses.extend_from_slice(removals);
        *o = crate::analysis::pair_on(shape, mat, &r, set, level)?.split_hz;
    }
    Ok(out)
}
