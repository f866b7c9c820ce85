//! Step 2: the coupled eigenproblem near the working pair.
//!
//! Definition. The unperturbed wineglass mode `phi_n` of harmonic `n` (eigenvalue `lambda_0`)
//! is found as `hrg-fem` does ([`wineglass`]: shift-invert Lanczos below the spectrum, the
//! lowest mode of harmonic `n` that passes [`hrg_fem::wineglass::is_wineglass`]; `lambda_0`
//! its strain-energy Rayleigh quotient, [`hrg_fem::modal::strain_energy`]). Its copies
//! in the cos and sin blocks of `n` span the degenerate pair. The two eigenpairs of
//! `K x = lambda M x` ([`crate::coupled`]) that continue it are computed by a block Davidson
//! iteration (Rayleigh-Ritz on a growing `M`-orthonormal basis `V`):
//!
//! 1. Rayleigh-Ritz: the eigenpairs `(theta, s)` of `V^T K V` (`K V` from the strains,
//!    [`crate::coupled::Coupled::internal_force`]); the pair is the two Ritz vectors
//!    with the largest weight on the two start vectors (`s_0^2 + s_1^2`);
//! 2. each residual `r = K y - theta M y` (`y = V s`) is preconditioned by the axisymmetric
//!    shifted operator `P = diag(c_m (K_m - sigma M_m))`, `sigma = lambda_0 (1 - 1e-2)`
//!    (one sparse `L D L^T` per harmonic, [`hrg_fem::sparse`]), and
//!    `t = P^{-1} r` is `M`-orthogonalised against `V` (twice) and appended.
//!
//! Why this converges: `P` is the exact shifted operator of the perfect body, so `P^{-1} r`
//! holds the response of every harmonic to the coupling, `(K_m - sigma M_m)^{-1} Delta M y`,
//! with all modes of harmonic `m`, not a truncated modal sum: after `j` steps the basis holds
//! the perturbation series of the pair to order `eps^j`, and the Ritz values (stationary) are
//! correct to order `eps^{2j}`. `r` is orthogonal to `V`, which holds `phi_n`; the shift
//! stays `1 %` off `lambda_0` so that the rounding of the solve with `P` (large along `phi_n`
//! when `sigma -> lambda_0`) does not stall the corrections. The iteration stops when both corrections
//! have `|t|_M < 1e-10` ([`VECTOR_TOLERANCE`]: the Ritz vectors to about that, which the axis
//! needs, the Ritz values to its square), or when they stop shrinking (the rounding level);
//! the last change of the Ritz values, relative to `lambda_0`, is reported
//! (`algebraic_change`).
//!
//! Results: the frequencies `f = sqrt(theta) / (2 pi)`, the split
//! `Delta f = (theta_h - theta_l) / (2 pi (sqrt theta_h + sqrt theta_l))` (no difference of
//! square roots); the low mode's axis: the body azimuth of the antinode of its harmonic-`n`
//! radial rim displacement `u_r(R, 0, phi) = A cos n phi + B sin n phi`, i.e.
//! `atan2(B, A) / n` reduced to `[0, 180/n)` degrees; the harmonic content: the share of each
//! harmonic `m` in the strain energy `y^T K y` (exact, `K` being block-diagonal; `K y` from
//! the basis's internal forces).
//!
//! First order ([`PairSolution::first_order_split_hz`]): with `v_c, v_s` the `M`-unit start
//! vectors, `D_ij = v_i^T (Delta M - Delta K / lambda_0) v_j` (`Delta K` of thickness and
//! Young's-modulus harmonics, [`crate::mapped`]); the pair's eigenvalues are
//! `lambda_0 (1 - mu)` with `mu` the eigenvalues of `D` to first order, so `Delta f_1 = f_0 (mu_max - mu_min) / 2`, and
//! the heavier mode (`mu_max`) is the low one. For a pure `2n`-th harmonic this is
//! `f_0 eps B / (2 A)`, `hrg-fem`'s `split_coefficient` ([`hrg_fem::split`]).
//!
//! Requirements. The harmonic set contains `n`.
//!
//! Reference. Davidson, J. Comput. Phys. 17 (1975); Morgan & Scott, SIAM J. Sci. Stat.
//! Comput. 7 (1986) (preconditioned Davidson for generalised problems); Parlett, *The
//! symmetric eigenvalue problem*, ch. 11 (Rayleigh-Ritz).

use crate::coupled::{Coupled, HarmonicSystem};
use crate::fourier::{Block, Family};
use hrg_fem::FemError;
use hrg_fem::eigen::Lanczos;
use hrg_fem::modal::{at, strain_energy};
use hrg_fem::skyline::{Factor, dot};
use hrg_fem::solution::{GAUSS, SEARCH_MODES};
use hrg_fem::wineglass::{is_wineglass, mid_surface};
use nalgebra::{DMatrix, SymmetricEigen};
use std::f64::consts::PI;

/// The largest number of Davidson steps.
pub const MAX_STEPS: usize = 40;

/// The shift of the preconditioner, `sigma = lambda_0 (1 - SHIFT_OFFSET)` (module doc).
pub const SHIFT_OFFSET: f64 = 1e-2;

/// The `M`-norm of the corrections `P^{-1} r` (of `M`-unit Ritz vectors) at which the
/// iteration stops.
pub const VECTOR_TOLERANCE: f64 = 1e-10;

/// The unperturbed wineglass mode of harmonic `n`: `(lambda_0, phi_n)`, `phi_n` `M_n`-unit
/// (module doc). `sigma` is the (negative) Lanczos shift.
pub fn wineglass(c: &Coupled, n: u32, sigma: f64) -> Result<(f64, Vec<f64>), FemError> {
    let h = c
        .harmonics
        .iter()
        .find(|h| h.m == n)
        .expect("the harmonic set contains n");
    wineglass_of(&c.mesh, &c.material, h, sigma)
}

/// [`wineglass`] of the harmonic system `h` on `mesh`.
pub fn wineglass_of(
    mesh: &hrg_fem::mesh::Mesh,
    mat: &hrg_fem::Material,
    h: &HarmonicSystem,
    sigma: f64,
) -> Result<(f64, Vec<f64>), FemError> {
    let n = h.m;
    let factor = Factor::sparse(&h.k, &h.m_sparse, sigma)?;
    if let Some((column, pivot)) = factor.first_negative_pivot() {
        // sigma is not below the spectrum: the Lanczos shift must be
        return Err(FemError::NotPositiveDefinite { column, pivot });
    }
    let mut lanczos = Lanczos::new(&h.mass);
    let mut wanted = 1;
    loop {
        let eig = lanczos.run(&factor, &h.mass, wanted, wanted, sigma)?;
        for x in &eig.vectors {
            if is_wineglass(&mid_surface(mesh, &h.dofs, x, 4)) {
                return Ok(normalised_mode(mesh, mat, h, x));
            }
        }
        if wanted >= SEARCH_MODES.min(h.dofs.count) {
            return Err(FemError::NoWineglassMode {
                harmonic: n,
                searched: eig.values.len(),
                frequencies_hz: eig
                    .values
                    .iter()
                    .map(|l| l.max(0.0).sqrt() / (2.0 * PI))
                    .collect(),
            });
        }
        wanted = (2 * wanted).min(SEARCH_MODES);
    }
}

/// `(lambda_0, phi)` of a computed mode `x` of harmonic `h`: its strain-energy Rayleigh
/// quotient ([`hrg_fem::modal::strain_energy`]) and `x` made `M_m`-unit (module doc).
pub fn normalised_mode(
    mesh: &hrg_fem::mesh::Mesh,
    mat: &hrg_fem::Material,
    h: &HarmonicSystem,
    x: &[f64],
) -> (f64, Vec<f64>) {
    let mut mx = vec![0.0; x.len()];
    h.mass.mul(x, &mut mx);
    let nm = dot(x, &mx);
    let v: Vec<f64> = x.iter().map(|a| a / nm.sqrt()).collect();
    let e = strain_energy(mesh, &h.dofs, x, mat, h.m, GAUSS);
    (e / nm, v)
}

/// The pair of the imperfect body (module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct PairSolution {
    /// Harmonic `n`.
    pub n: u32,
    /// The unperturbed wineglass frequency `f_0` on this mesh, Hz.
    pub unperturbed_hz: f64,
    /// `[low, high]` eigenvalues `omega^2`.
    pub eigenvalues: [f64; 2],
    /// `[low, high]`, Hz.
    pub frequencies_hz: [f64; 2],
    /// `f_high - f_low`, Hz.
    pub split_hz: f64,
    /// The low mode's axis, degrees in `[0, 180/n)`.
    pub low_axis_deg: f64,
    /// The share of each harmonic `m` in the strain energy of `[low, high]`.
    pub content: [Vec<(u32, f64)>; 2],
    /// First-order split, Hz.
    pub first_order_split_hz: f64,
    /// First-order axis of the low mode, degrees in `[0, 180/n)`.
    pub first_order_low_axis_deg: f64,
    /// Davidson steps.
    pub steps: usize,
    /// The last relative change of the Ritz values (the algebraic error).
    pub algebraic_change: f64,
}

/// `atan2(b, a) / n` in `[0, 180/n)` degrees.
fn axis(a: f64, b: f64, n: u32) -> f64 {
    let period = 180.0 / n as f64;
    let x = (b.atan2(a).to_degrees() / n as f64).rem_euclid(period);
    if x >= period { 0.0 } else { x + 0.0 }
}

struct Basis {
    v: Vec<Vec<f64>>,
    mv: Vec<Vec<f64>>,
    kv: Vec<Vec<f64>>,
    /// The Rayleigh-Ritz matrix `V^T K V`, row `a` up to the diagonal, symmetrised
    /// `(v_a^T K v_b + v_b^T K v_a) / 2`: grown by each new vector's row, not recomputed.
    h: Vec<Vec<f64>>,
}

impl Basis {
    /// `M`-orthogonalises `x` against the basis (twice) and appends it; returns `|x|_M` before
    /// and whether anything was left of it.
    fn push(&mut self, c: &Coupled, mut x: Vec<f64>) -> (f64, bool) {
        let mut mx = vec![0.0; c.len];
        c.mul_m(&x, &mut mx, true);
        let before = dot(&x, &mx).sqrt();
        // M x follows the projections through the stored M v; computed again when most of x
        // was in the basis (the update's rounding, relative to what is left, would grow)
        for _ in 0..2 {
            for (v, mv) in self.v.iter().zip(&self.mv) {
                let p = dot(mv, &x);
                x.iter_mut().zip(v).for_each(|(a, b)| *a -= p * b);
                mx.iter_mut().zip(mv).for_each(|(a, b)| *a -= p * b);
            }
        }
        let mut nrm = dot(&x, &mx).max(0.0).sqrt();
        if nrm < 1e-3 * before {
            c.mul_m(&x, &mut mx, true);
            nrm = dot(&x, &mx).sqrt();
        }
        if nrm.is_nan() || nrm <= 1e-10 * before {
            return (before, false);
        }
        x.iter_mut().for_each(|a| *a /= nrm);
        mx.iter_mut().for_each(|a| *a /= nrm);
        let mut kx = vec![0.0; c.len];
        c.internal_force(&x, &mut kx);
        let mut row: Vec<f64> = self
            .v
            .iter()
            .zip(&self.kv)
            .map(|(v, kv)| 0.5 * (dot(v, &kx) + dot(&x, kv)))
            .collect();
        // the diagonal: (d + d) / 2 = d exactly, the entry the full matrix had
        row.push(dot(&x, &kx));
        self.h.push(row);
        self.v.push(x);
        self.mv.push(mx);
        self.kv.push(kx);
        (before, true)
    }

    fn combine(vs: &[Vec<f64>], s: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; vs[0].len()];
        for (v, &a) in vs.iter().zip(s) {
            y.iter_mut().zip(v).for_each(|(b, x)| *b += a * x);
        }
        y
    }
}

/// `r <- P^{-1} r` for each residual (module doc): per harmonic, the parts of all its blocks
/// in all residuals solved together ([`hrg_fem::skyline::Factor::solve_many`]), the
/// harmonics on the threads of [`crate::threads::share`].
fn precondition(c: &Coupled, factors: &[&Factor], residuals: &mut [Vec<f64>]) {
    let mut jobs: Vec<(usize, Vec<&mut [f64]>)> =
        (0..c.harmonics.len()).map(|i| (i, Vec::new())).collect();
    for r in residuals.iter_mut() {
        let mut rest: &mut [f64] = r;
        for p in &c.blocks {
            let (part, tail) = rest.split_at_mut(p.len);
            jobs[p.harmonic].1.push(part);
            rest = tail;
        }
    }
    crate::threads::share(jobs, |(i, mut parts)| {
        factors[i].solve_many(&mut parts);
        let scale = c.harmonics[i].scale;
        for part in parts {
            part.iter_mut().for_each(|a| *a /= scale);
        }
    });
}

/// The shifted axisymmetric factor `K_m - sigma M_m` of one harmonic (module doc), or, when
/// `sigma` is an eigenvalue of a leading block (a zero pivot), of `sigma (1 - 1e-9)`.
pub fn shifted_factor(h: &HarmonicSystem, sigma: f64) -> Result<Factor, FemError> {
    Factor::sparse(&h.k, &h.m_sparse, sigma)
        .or_else(|_| Factor::sparse(&h.k, &h.m_sparse, sigma * (1.0 - 1e-9)))
}

/// The shifted axisymmetric factors of `P` (module doc), one per harmonic, on the threads of
/// [`crate::threads::share`].
pub fn preconditioner(c: &Coupled, sigma: f64) -> Result<Vec<Factor>, FemError> {
    crate::threads::share(c.harmonics.iter().collect(), |h| shifted_factor(h, sigma))
        .into_iter()
        .collect()
}

/// Solves the pair of harmonic `n` (module doc); `sigma` is the Lanczos shift of
/// [`wineglass`] (negative).
pub fn solve(c: &Coupled, n: u32, sigma: f64) -> Result<PairSolution, FemError> {
    solve_with_vectors(c, n, sigma).map(|(p, _)| p)
}

/// [`solve`], and the pair's `M`-unit Ritz vectors `[low, high]` (the coupled mode shapes,
/// e.g. for the reaction at the clamped faces).
pub fn solve_with_vectors(
    c: &Coupled,
    n: u32,
    sigma: f64,
) -> Result<(PairSolution, [Vec<f64>; 2]), FemError> {
    let (lambda0, phi) = wineglass(c, n, sigma)?;
    let factors = preconditioner(c, lambda0 * (1.0 - SHIFT_OFFSET))?;
    let refs: Vec<&Factor> = factors.iter().collect();
    solve_with_and_vectors(c, n, lambda0, &phi, &refs)
}

/// The Davidson iteration of the pair (module doc) from the unperturbed mode
/// `(lambda_0, phi_n)` of [`wineglass`] and the factors of `P`, one per harmonic of `c` in
/// its order (of `K_m - sigma M_m` for a `sigma` near `lambda_0`, [`preconditioner`]; which
/// `sigma` changes only how fast the iteration converges, not what to).
pub fn solve_with(
    c: &Coupled,
    n: u32,
    lambda0: f64,
    phi: &[f64],
    factors: &[&Factor],
) -> Result<PairSolution, FemError> {
    solve_with_and_vectors(c, n, lambda0, phi, factors).map(|(p, _)| p)
}

/// The first-order split and low axis of the module doc: the eigenpairs of
/// `D = [v_c, v_s]^T (Delta M - Delta K / lambda_0) [v_c, v_s]`, `Delta f_1 = f_0 (mu_max -
/// mu_min) / 2`, the heavier mode (`mu_max`) the low one.
fn first_order(c: &Coupled, n: u32, lambda0: f64, vc: &[f64], vs: &[f64]) -> (f64, f64) {
    let dm = |x: &[f64], y: &[f64]| {
        let mut out = vec![0.0; c.len];
        c.add_first_order(y, &mut out, lambda0);
        dot(x, &out)
    };
    let d = nalgebra::Matrix2::new(dm(vc, vc), dm(vc, vs), dm(vs, vc), dm(vs, vs));
    let d = 0.5 * (d + d.transpose());
    let de = d.symmetric_eigen();
    let (imax, imin) = if de.eigenvalues[0] >= de.eigenvalues[1] {
        (0, 1)
    } else {
        (1, 0)
    };
    let f0 = lambda0.sqrt() / (2.0 * PI);
    let first_order_split_hz = 0.5 * f0 * (de.eigenvalues[imax] - de.eigenvalues[imin]);
    let heavy = de.eigenvectors.column(imax);
    let first_order_low_axis_deg = axis(heavy[0], heavy[1], n);
    (first_order_split_hz, first_order_low_axis_deg)
}

/// [`solve_with`], and the pair's `M`-unit Ritz vectors `[low, high]`.
pub fn solve_with_and_vectors(
    c: &Coupled,
    n: u32,
    lambda0: f64,
    phi: &[f64],
    factors: &[&Factor],
) -> Result<(PairSolution, [Vec<f64>; 2]), FemError> {
    assert_eq!(factors.len(), c.harmonics.len(), "one factor per harmonic");
    let bc = c
        .find(Block {
            m: n,
            family: Family::Cos,
        })
        .expect("block (n, cos)");
    let bs = c
        .find(Block {
            m: n,
            family: Family::Sin,
        })
        .expect("block (n, sin)");
    let start = |b: usize| {
        let p = c.blocks[b];
        let mut x = vec![0.0; c.len];
        let s = c.harmonics[p.harmonic].scale.sqrt();
        x[p.offset..p.offset + p.len]
            .iter_mut()
            .zip(phi)
            .for_each(|(a, v)| *a = v / s);
        x
    };
    let (vc, vs) = (start(bc), start(bs));
    let (first_order_split_hz, first_order_low_axis_deg) = first_order(c, n, lambda0, &vc, &vs);
    let mut basis = Basis {
        v: Vec::new(),
        mv: Vec::new(),
        kv: Vec::new(),
        h: Vec::new(),
    };
    basis.push(c, vc);
    basis.push(c, vs);
    let mut prev: Option<[f64; 2]> = None;
    let mut change = 0.0;
    let mut correction = f64::INFINITY;
    let mut steps = 0;
    let (theta, s_pair) = loop {
        let j = basis.v.len();
        let h = DMatrix::from_fn(j, j, |a, b| basis.h[a.max(b)][a.min(b)]);
        let eig = SymmetricEigen::new(h);
        let mut idx: Vec<usize> = (0..j).collect();
        let weight = |i: usize| eig.eigenvectors[(0, i)].powi(2) + eig.eigenvectors[(1, i)].powi(2);
        idx.sort_by(|&a, &b| weight(b).total_cmp(&weight(a)));
        let mut pair = [idx[0], idx[1]];
        pair.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let theta = [eig.eigenvalues[pair[0]], eig.eigenvalues[pair[1]]];
        let s: Vec<Vec<f64>> = pair
            .iter()
            .map(|&i| eig.eigenvectors.column(i).iter().copied().collect())
            .collect();
        if let Some(p) = prev {
            change = ((theta[0] - p[0]).abs()).max((theta[1] - p[1]).abs()) / lambda0;
            if correction <= VECTOR_TOLERANCE || steps >= MAX_STEPS {
                break (theta, s);
            }
        }
        prev = Some(theta);
        steps += 1;
        let mut added = false;
        let mut largest: f64 = 0.0;
        let mut residuals = Vec::with_capacity(2);
        for (t, si) in theta.iter().zip(&s) {
            let ky = Basis::combine(&basis.kv, si);
            let my = Basis::combine(&basis.mv, si);
            residuals.push(
                ky.iter()
                    .zip(&my)
                    .map(|(a, b)| a - t * b)
                    .collect::<Vec<f64>>(),
            );
        }
        precondition(c, factors, &mut residuals);
        for r in residuals {
            let (size, pushed) = basis.push(c, r);
            largest = largest.max(size);
            added |= pushed;
        }
        // the corrections stopped shrinking: the rounding level of the residual
        let stalled = largest > 0.5 * correction && largest < 1e-6;
        correction = if stalled { 0.0 } else { largest };
        if !added {
            // the basis is invariant: the Ritz pairs are exact
            break (theta, s);
        }
    };
    let ys: Vec<Vec<f64>> = s_pair.iter().map(|s| Basis::combine(&basis.v, s)).collect();
    let rim = |y: &[f64], b: usize| at(&c.mesh, c.dofs(b), c.part(b, y), 0, 1.0, 0.5).0[0];
    let low_axis_deg = axis(rim(&ys[0], bc), rim(&ys[0], bs), n);
    // K y from the basis's internal forces (K V is stored)
    let content = |y: &[f64], s: &[f64]| {
        let ky = Basis::combine(&basis.kv, s);
        let total = dot(y, &ky);
        c.harmonics
            .iter()
            .map(|h| {
                let e: f64 = c
                    .blocks
                    .iter()
                    .filter(|p| p.block.m == h.m)
                    .map(|p| {
                        dot(
                            &y[p.offset..p.offset + p.len],
                            &ky[p.offset..p.offset + p.len],
                        )
                    })
                    .sum();
                (h.m, e / total)
            })
            .collect::<Vec<_>>()
    };
    let f = theta.map(|t| t.max(0.0).sqrt() / (2.0 * PI));
    let pair = PairSolution {
        n,
        unperturbed_hz: lambda0.sqrt() / (2.0 * PI),
        eigenvalues: theta,
        frequencies_hz: f,
        split_hz: (theta[1] - theta[0]) / (4.0 * PI * PI * (f[0] + f[1])),
        low_axis_deg,
        content: [content(&ys[0], &s_pair[0]), content(&ys[1], &s_pair[1])],
        first_order_split_hz,
        first_order_low_axis_deg,
        steps,
        algebraic_change: change,
    };
    let [low, high]: [Vec<f64>; 2] = ys.try_into().expect("two Ritz vectors");
    Ok((pair, [low, high]))
}
