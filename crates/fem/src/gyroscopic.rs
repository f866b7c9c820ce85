//! The precession (Bryan) factor of a 3-D mode, from the Coriolis coupling of its cos- and
//! sin-sets.
//!
//! Derivation. By axial symmetry the sin-set `u_r = U sin n phi`, `u_phi = -V cos n phi`,
//! `u_z = W sin n phi` is the cos-set turned by `pi/(2n)`, with the same frequency. Write the
//! motion in the case frame (turning at `Omega` about `z`) as `u = p(t) Phi_c + q(t) Phi_s`.
//! The kinetic energy `T = 1/2 int rho |u' + Omega e_z x (x + u)|^2 dV` has, to first order in
//! `Omega`, the Coriolis part `Omega int rho u' . (e_z x u) dV`; since `a . (e_z x a) = 0`,
//! `T_c = Omega g (p' q - q' p)` with
//! `g = int rho Phi_c . (e_z x Phi_s) dV = int rho (Phi_c,phi Phi_s,r - Phi_c,r Phi_s,phi) dV
//!    = int rho (V U sin^2 n phi + U V cos^2 n phi) dV = 2 pi G`, `G = int rho U V r dr dz`.
//! With `m = int rho |Phi_c|^2 dV = pi A` and `k = omega0^2 m`, Lagrange's equations are
//! `m p'' + 2 Omega g q' + k p = 0`, `m q'' - 2 Omega g p' + k q = 0`; for `Z = p + j q`,
//! `m Z'' - 2 j Omega g Z' + k Z = 0`, whose roots `omega = +-omega0 + Omega g / m` (first order)
//! multiply the standing wave by `exp(j Omega g t / m)`. Since
//! `p cos n phi + q sin n phi = Re(Z e^{-j n phi})`, the pattern turns on the body by
//! `Omega g t / (n m)`: with the brief's sign (`d theta_wave/dt = -K Omega`),
//!
//! `K = -2 G / (n A) = -2 int rho U V r dr dz / (n int rho (U^2 + V^2 + W^2) r dr dz)`.
//!
//! Limits. A thin ring (`U = -n`, `V = 1`, `W = 0` at one radius) gives
//! `K = 2 n / (n (n^2 + 1)) = 2 / (n^2 + 1)`; for a thin hemisphere the mode tends to
//! Rayleigh's, whose integrals give the paper's `K = -I_g / (n I_m)` (tested).
//!
//! Reference. Bryan, *On the beats in the vibrations of a revolving cylinder or bell*, Proc.
//! Camb. Phil. Soc. 7 (1890); Lynch, *Vibratory gyro analysis by the method of averaging*
//! (1995); physics brief §4.

use crate::modal::ModeIntegrals;

/// `K = -2 G / (n A)` (module doc).
pub fn precession_factor(i: &ModeIntegrals, n: u32) -> f64 {
    -2.0 * i.g / (n as f64 * i.a)
}

/// `K` of a thin ring in its `n`-th flexural mode, `2 / (n^2 + 1)`, from the same formula with
/// `U = -n`, `V = 1`, `W = 0`.
pub fn ring_precession_factor(n: u32) -> f64 {
    let nf = n as f64;
    let i = ModeIntegrals {
        a: nf * nf + 1.0,
        g: -nf,
        b: nf * nf - 1.0,
    };
    precession_factor(&i, n)
}
