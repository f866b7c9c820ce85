//! Step 4 (the independent route): first- and second-order perturbation theory of the pair,
//! and which density harmonics split mode `n` at which order.
//!
//! Definition. Let `M = M_0 + eps M_1` ([`crate::coupled`], `M_1` of unit amplitudes) and let
//! the perturbation keep each family within itself (phases `phi_k = 0`: `cos k phi` maps the cos
//! family to itself, [`crate::fourier`]), so that each of `v_c, v_s` (`M_0`-unit copies of
//! `phi_n`) is a non-degenerate start. Expanding `K x = lambda M x` in `eps`
//! (`x = v + eps x_1 + ...`, `x_1 _|_ v`, Rayleigh-Schrödinger):
//!
//! ```text
//! lambda = lambda_0 (1 - eps a + eps^2 (a^2 - lambda_0 S)) + O(eps^3)
//! a = v^T M_1 v,   S = g^T (K - lambda_0 M_0)^+ g,   g = M_1 v - a M_0 v
//! ```
//!
//! (`(.)^+`: the inverse on the complement of the pair; `S = sum_j b_j^2 / (lambda_j -
//! lambda_0)` over every other mode `j` of every harmonic, `b_j = phi_j^T M_1 v`). `S` is
//! computed by one solve per harmonic with the shifted axisymmetric factor, not by a modal sum
//! ([`second_order`]).
//!
//! Which harmonics split mode `n`, and at which order: a product of `p` coupling steps
//! `± k_1 ... ± k_p` returns to harmonic `n` of the other family's phase only when the steps add
//! up to `2n` (the cos-sin difference of the pair is the `2n`-th harmonic of `u_r^2`); so a
//! single harmonic `k >= 1` splits the pair first at order `p = 2n / k` if `k` divides `2n`,
//! and never otherwise (`n = 2`: `k = 4` at order 1, `k = 2` at order 2, `k = 1` at order 4;
//! `k = 3, 5, 6, ...` never: the body then has a `k`-fold symmetry under which the pair is an
//! irreducible two-dimensional representation). Two harmonics split it at order 2 through
//! `eps_k eps_{2n - k}`. For the `2n`-th harmonic the split is odd in `eps` (`eps -> -eps` is
//! the rotation by `90°/n`, which swaps the families), so its `eps^2` term vanishes: `a_s =
//! -a_c` and `S_s = S_c` (equal couplings to `3n` and, squared, within `n`); the frequencies
//! themselves shift at order `eps^2` by `f_0 (lambda_2 / (2 lambda_0) - a^2 / 8)`, the same for
//! both, with `lambda_2 = lambda_0 (a^2 - lambda_0 S)`. For `k = n` (`n = 2`: `eps_2`)
//! `a_c = a_s = 0` and the split is `f_0 eps^2 lambda_0 (S_c - S_s) / 2` at second order: the
//! cos family (axis `phi_k`) couples through `m = 0`'s meridional and axial field and the sin
//! family (axis `phi_k + 90°/n`) through its torsion, so the sign of `S_c - S_s` decides which
//! is low; it is even in `eps` (`eps -> -eps` is the rotation by `180°/n`, which keeps each
//! family), so the axes do not depend on the sign of the amplitude.
//!
//! Requirements. Families decoupled (phases 0); `n >= 1` in the harmonic set.
//!
//! Reference. Rayleigh, *Theory of Sound* §90 (second-order perturbation of a vibrating
//! system); Courant & Hilbert, vol. 1, §V.13; group theory of the pair: Hammermesh, *Group
//! theory* (1962), §3-6.

use crate::coupled::Coupled;
use crate::fourier::{Block, Family};
use crate::pair::wineglass;
use hrg_fem::FemError;
use hrg_fem::skyline::{Factor, dot};

/// The expansion coefficients of one family (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SecondOrder {
    /// `lambda_0`.
    pub lambda0: f64,
    /// `a` (per unit amplitude).
    pub a: f64,
    /// `S` (per unit amplitude squared).
    pub s: f64,
}

impl SecondOrder {
    /// `lambda(eps)` to second order.
    pub fn eigenvalue(&self, eps: f64) -> f64 {
        self.lambda0 * (1.0 - eps * self.a + eps * eps * (self.a * self.a - self.lambda0 * self.s))
    }
}

/// The coefficients of the cos and the sin family of the pair of harmonic `n` for the coupled
/// system `c` built with unit amplitudes (module doc); `sigma` the Lanczos shift.
pub fn second_order(c: &Coupled, n: u32, sigma: f64) -> Result<[SecondOrder; 2], FemError> {
    let (lambda0, phi) = wineglass(c, n, sigma)?;
    let start = |f: Family| {
        let b = c
            .find(Block { m: n, family: f })
            .expect("the pair's blocks");
        let p = c.blocks[b];
        let mut x = vec![0.0; c.len];
        let s = c.harmonics[p.harmonic].scale.sqrt();
        x[p.offset..p.offset + p.len]
            .iter_mut()
            .zip(&phi)
            .for_each(|(a, v)| *a = v / s);
        x
    };
    let vs = [start(Family::Cos), start(Family::Sin)];
    let shift = lambda0 * (1.0 + 1e-10);
    let factors: Vec<_> = c
        .harmonics
        .iter()
        .map(|h| Factor::sparse(&h.k, &h.m_sparse, shift))
        .collect::<Result<_, _>>()?;
    let mut out = [SecondOrder {
        lambda0,
        a: 0.0,
        s: 0.0,
    }; 2];
    for (o, v) in out.iter_mut().zip(&vs) {
        let mut g = vec![0.0; c.len];
        c.add_delta_m(v, &mut g);
        let a = dot(v, &g);
        let mut mv = vec![0.0; c.len];
        c.mul_m(v, &mut mv, false);
        g.iter_mut().zip(&mv).for_each(|(x, y)| *x -= a * y);
        let mut z = g.clone();
        for p in &c.blocks {
            let h = &c.harmonics[p.harmonic];
            let part = &mut z[p.offset..p.offset + p.len];
            factors[p.harmonic].solve(part);
            part.iter_mut().for_each(|x| *x /= h.scale);
        }
        // off the pair (the near-singular directions of the shifted factor)
        for w in &vs {
            let mut mw = vec![0.0; c.len];
            c.mul_m(w, &mut mw, false);
            let p = dot(&mw, &z);
            z.iter_mut().zip(w).for_each(|(x, y)| *x -= p * y);
        }
        *o = SecondOrder {
            lambda0,
            a,
            s: dot(&g, &z),
        };
    }
    Ok(out)
}
