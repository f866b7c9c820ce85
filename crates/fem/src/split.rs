//! The first-order frequency split per unit amplitude of the `2n`-th density harmonic.
//!
//! Derivation. Let `rho = rho0 (1 + eps cos 2 n phi)`. The stiffness is unchanged; the mass
//! matrix of the degenerate pair `{Phi_c, Phi_s}` becomes, with
//! `int cos 2n phi cos^2 n phi dphi = pi/2`, `int cos 2n phi sin^2 n phi dphi = -pi/2` and
//! `int cos 2n phi sin n phi cos n phi dphi = 0`,
//! `M_cc = pi A + eps (pi/2) B`, `M_ss = pi A - eps (pi/2) B`, `M_cs = 0`, with
//! `B = int rho0 (U^2 + W^2 - V^2) r dr dz` ([`crate::modal`]). The pair stays the principal
//! pair, and `omega_{c,s} = omega0 (1 +- eps B / (2 A))^{-1/2}`, so to first order
//!
//! `Delta f / f0 = (f_s - f_c) / f0 = eps B / (2 A)`, i.e. `c = B / (2 A)`.
//!
//! (`U^2 + W^2` is the meridional plus normal part of the shell, so in the thin limit this is
//! the shell model's `c_n = J / (2 I_m)`, `J = int (U^2 + W^2 - V^2) sin theta dtheta`:
//! `(12 ln 2 - 5) / (2 (60 ln 2 - 37))` for `n = 2`, physics brief §6.) The low-frequency mode
//! is the cos-set, whose antinodes at `phi = 0` lie on the density maxima.
//!
//! Reference. First-order perturbation of a degenerate generalised eigenvalue problem:
//! Courant & Hilbert, vol. 1, §V.13; paper §4.

use crate::modal::ModeIntegrals;

/// `c = B / (2 A)` (module doc).
pub fn split_coefficient(i: &ModeIntegrals) -> f64 {
    i.b / (2.0 * i.a)
}
