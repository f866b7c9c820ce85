//! Identification of the wineglass mode among the modes of harmonic `n`, and its MAC with
//! Rayleigh's inextensional shape.
//!
//! Definition. Along the mid-surface line of the shell block (block parameter `t = 1/2`, the
//! sphere `rho = R` where the block is polar) the FE mode gives the meridional, circumferential
//! and normal displacements `u = U_r cos theta - U_z sin theta`, `v = V`,
//! `w = U_r sin theta + U_z cos theta` (`theta = atan2(r, z)`, normal outward). The wineglass
//! mode is the lowest mode of harmonic `n` whose `w` has no sign change along the meridian
//! (values below `1e-3 |w_rim|` are ignored as noise near the pole) and whose `|w|` is largest
//! at the rim. Its likeness to Rayleigh's shape `U = V = sin theta tan^n(theta/2)`,
//! `W = -(n + cos theta) tan^n(theta/2)` is the modal assurance criterion
//! `MAC = (int a.b dS)^2 / (int a.a dS int b.b dS)` over the mid-surface (`dS ~ sin theta dtheta`,
//! trapezoidal rule on the sample points), `a = (u, v, w)`, `b = (U, V, W)`.
//!
//! Requirements. At least one mode satisfies the criterion (else an error names the
//! harmonic).
//!
//! Reference. Rayleigh, *Theory of Sound* §235; MAC: Allemang & Brown, Proc. 1st IMAC (1982).

use crate::assembly::Dofs;
use crate::mesh::Mesh;
use crate::modal::at;

/// The mid-surface displacements of a mode.
#[derive(Clone, Debug, Default)]
pub struct MidSurface {
    /// `theta` of each sample, rad (pole to rim).
    pub theta: Vec<f64>,
    /// Meridional `u`.
    pub u: Vec<f64>,
    /// Circumferential `v`.
    pub v: Vec<f64>,
    /// Normal `w` (outward).
    pub w: Vec<f64>,
}

/// Samples a mode along the shell block's mid-surface line, `per_element` points per element.
pub fn mid_surface(mesh: &Mesh, dofs: &Dofs, x: &[f64], per_element: usize) -> MidSurface {
    let br = &mesh.blocks[0].s_breaks;
    let mut out = MidSurface::default();
    let mut push = |s: f64| {
        let (uu, p) = at(mesh, dofs, x, 0, s, 0.5);
        let th = p[0].atan2(p[1]);
        let (sn, cs) = th.sin_cos();
        out.theta.push(th);
        out.u.push(uu[0] * cs - uu[2] * sn);
        out.v.push(uu[1]);
        out.w.push(uu[0] * sn + uu[2] * cs);
    };
    for wdw in br.windows(2) {
        for k in 0..per_element {
            push(wdw[0] + (wdw[1] - wdw[0]) * k as f64 / per_element as f64);
        }
    }
    push(1.0);
    out
}

/// `true` when the sampled mode is wineglass-like (module doc criterion).
pub fn is_wineglass(m: &MidSurface) -> bool {
    let Some(&w_rim) = m.w.last() else {
        return false;
    };
    if w_rim == 0.0 || !w_rim.is_finite() {
        return false;
    }
    let noise = 1e-3 * w_rim.abs();
    let no_sign_change = m.w.iter().all(|&w| w * w_rim.signum() >= -noise);
    let largest_at_rim = m.w.iter().all(|&w| w.abs() <= w_rim.abs() * (1.0 + 1e-9));
    no_sign_change && largest_at_rim
}

/// Rayleigh's inextensional shape `(U, V, W)` at `theta` for harmonic `n`.
pub fn rayleigh(n: u32, theta: f64) -> [f64; 3] {
    let t = (0.5 * theta).tan().powi(n as i32);
    let u = theta.sin() * t;
    [u, u, -(n as f64 + theta.cos()) * t]
}

/// The MAC of the sampled mode with Rayleigh's shape (module doc).
pub fn mac(m: &MidSurface, n: u32) -> f64 {
    let k = m.theta.len();
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for i in 0..k {
        let dth = if k == 1 {
            1.0
        } else if i == 0 {
            0.5 * (m.theta[1] - m.theta[0])
        } else if i + 1 == k {
            0.5 * (m.theta[k - 1] - m.theta[k - 2])
        } else {
            0.5 * (m.theta[i + 1] - m.theta[i - 1])
        };
        let wt = m.theta[i].sin() * dth;
        let a = [m.u[i], m.v[i], m.w[i]];
        let b = rayleigh(n, m.theta[i]);
        ab += wt * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
        aa += wt * (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        bb += wt * (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    }
    ab * ab / (aa * bb)
}
