//! Step 1 (continued): a tilted rim plane, as a map of the meridian of harmonic 1 to every
//! order in the tilt.
//!
//! Definition. The perfect bowl is the shell `a <= rho <= b` (`a, b = R ∓ h/2`) on the pole's
//! side of the equator plane `z = 0` (pole on `+z`, [`hrg_fem::mesh`]). The tilted rim cuts it
//! instead by the plane through the centre with the normal `nu = (sin alpha cos psi, sin alpha
//! sin psi, cos alpha)`, the equator plane turned by `alpha` about the horizontal axis at
//! azimuth `psi + 90°`. The sphere stays a sphere; on every sphere `rho` the plane `nu . x = 0`
//! is the curve
//!
//! ```text
//! theta_rim(phi) = 90° + gamma(phi),   tan gamma = tan alpha cos(phi - psi)       (exact)
//! ```
//!
//! (from `sin alpha sin theta cos(phi - psi) + cos alpha cos theta = 0`), the same on every
//! sphere because the plane passes through the centre: the rim is lowest (`theta = 90° +
//! alpha`) at `phi = psi` and highest at `psi + 180°`. A plane through the centre is the natural
//! choice for a hemisphere: every such plane halves each sphere, so the shell's mass stays, and
//! a free hemisphere with that rim is the perfect one turned rigidly by `alpha` (the exact
//! check of [`crate::tilt_checks`]). `gamma` has the odd harmonics `1, 3, 5, ...` of
//! `phi - psi`, the harmonic `2j + 1` of size `O(alpha^{2j+1})`; it is used as it is, not
//! expanded.
//!
//! The map moves material along the meridian of each sphere, in the meridian plane (no
//! `phi`-component, the framework of [`crate::mapped`]): a point of the shell block (block 0 of
//! the mesh) at polar angle `theta0` goes to
//!
//! ```text
//! theta = theta0 + beta,   beta(theta0, phi) = gamma(phi) S(t),   t = (theta0 - theta_s) / (90° - theta_s)
//! S(t) = 1 / (1 + exp(1/t - 1/(1 - t)))  on (0, 1),  S = 0 for t <= 0,  S = 1 for t >= 1
//! ```
//!
//! with `rho` and `phi` kept: `x = Q(beta) x0` in the meridian plane, `Q(beta)` the turn by
//! `beta` from `+z` toward `+r`. At the rim `t = 1` and `theta = theta_rim` exactly, so the
//! rim face is carried onto the tilted plane; `theta_s` is the polar angle where the shell
//! block meets the stem, its fillet or the clamped cut (the larger of its two ends, [`blend_start`]),
//! `0` at a closed free pole. `S` is smooth (`C^inf`), flat at both ends: the map is zero with
//! all its derivatives at `theta_s`, so the stem, its core and a clamped cut stay where they
//! are, and at a closed pole the field is smooth to every harmonic (a meridional field of
//! harmonic `k` must vanish like `sin^{k+1} theta` on the axis to be smooth, `r^{k+1} cos k phi
//! e_r` being the polynomial one; a flat `S` vanishes faster than every power). The other blocks
//! (stem, core, fillets) are not mapped.
//!
//! Derivatives (`nabla theta = (cos theta, -sin theta) / rho` at `x0 = rho (sin theta, cos
//! theta)`, `Q' = dQ/dbeta`):
//!
//! ```text
//! A_T = dx/dx0 = Q(beta) + (Q'(beta) x0) ⊗ nabla beta,   nabla beta = gamma S'(t) / (90° - theta_s) nabla theta
//! dx/dphi = Q'(beta) x0 gamma'(phi) S(t),                det A_T = 1 + gamma S' / (90° - theta_s)
//! ```
//!
//! (`Q^T Q' x0 = (z, -r)`, so `det A_T = 1 + (z, -r) . nabla beta = d theta / d theta0`). With
//! a thickness map `x_S(x0, phi)` ([`crate::mapped`], radial: it keeps `theta`) the two
//! compose, `x = Q(beta(theta0, phi)) x_S`, `A = A_T A_S`, `a = A_T a_S + dx/dphi` (the tilt
//! evaluated at `x_S`, the same `theta0`).
//!
//! Order counting. The map has every harmonic `p >= 1` of `phi - psi` at order `alpha^p` (the
//! harmonics of `gamma` and the products in the strains), so it couples `m` with `m ± p` at
//! order `p`: a harmonic-1 perturbation. The pair of mode `n` splits only through the coupling
//! of `cos n phi` with `sin n phi`, `2n` steps of one harmonic each: the split is
//! `O(alpha^{2n})` (`alpha^4` for `n = 2`), while the mean frequency moves at `O(alpha^2)` (one
//! step out to `n ± 1` and back, and the second order of the map itself). On a free bowl both
//! vanish: the body is turned rigidly.
//!
//! Requirements. `0 <= alpha < (90° - theta_s) / 4` ([`max_angle`]): `|gamma| <= alpha` and
//! `S' <= 2` ([`MAX_BLEND_SLOPE`]) keep `det A_T >= 1/2` (the map one-to-one, the rim on the
//! body, `theta_rim > theta_s`).
//!
//! Reference. The deformation gradient of a map: Marsden & Hughes, *Mathematical foundations of
//! elasticity* (1983), §1.3; the smooth step `exp(-1/t)` (flat, not analytic at `0`): Tu,
//! *An introduction to manifolds* (2011), §13.1 (bump functions).

use std::f64::consts::FRAC_PI_2;

/// The tilted rim plane: `alpha` and `psi` (module doc), degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RimTilt {
    /// The tilt `alpha` of the rim plane, degrees.
    pub angle_deg: f64,
    /// The azimuth `psi` of the rim's lowest point (the plane turned about the axis at
    /// `psi + 90°`), degrees.
    pub azimuth_deg: f64,
}

/// The largest slope `S'` of the blend (at `t = 1/2`: `S (1 - S) (1/t^2 + 1/(1 - t)^2) = 2`).
pub const MAX_BLEND_SLOPE: f64 = 2.0;

/// `gamma(phi) = atan(tan alpha cos(phi - psi))` and `d gamma / d phi` (module doc), `x = phi -
/// psi`, `alpha` in radians.
pub fn rim_offset(alpha: f64, x: f64) -> (f64, f64) {
    let t = alpha.tan();
    let (s, c) = x.sin_cos();
    let g = (t * c).atan();
    (g, -t * s / (1.0 + t * t * c * c))
}

/// The smooth step `S(t)` and `S'(t)` (module doc).
pub fn blend(t: f64) -> (f64, f64) {
    if t <= 0.0 {
        return (0.0, 0.0);
    }
    if t >= 1.0 {
        return (1.0, 0.0);
    }
    let u = 1.0 / t - 1.0 / (1.0 - t);
    if u > 700.0 {
        return (0.0, 0.0);
    }
    if u < -700.0 {
        return (1.0, 0.0);
    }
    let s = 1.0 / (1.0 + u.exp());
    (
        s,
        s * (1.0 - s) * (1.0 / (t * t) + 1.0 / ((1.0 - t) * (1.0 - t))),
    )
}

/// `theta_s`: the larger polar angle of the two ends of the shell block's pole-side edge (the
/// stem, its fillet or the clamped cut; `0` at a closed pole), from the block maps of
/// [`hrg_fem::mesh::blocks`] (block 0 the shell).
pub fn blend_start(blocks: &[hrg_fem::geometry::Block]) -> f64 {
    let edge = &blocks[0].left;
    [0.0, 1.0]
        .map(|s| {
            let p = edge.at(s);
            p[0].max(0.0).atan2(p[1])
        })
        .into_iter()
        .fold(0.0, f64::max)
}

/// The largest tilt allowed on a bowl with `theta_s` (module doc), radians.
pub fn max_angle(theta_s: f64) -> f64 {
    (FRAC_PI_2 - theta_s) / (2.0 * MAX_BLEND_SLOPE)
}

/// The blend at a point of the shell block: `S`, `dS/d theta0 = S' / (90° - theta_s)` and
/// `sin theta0, cos theta0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend {
    /// `S(t)`.
    pub s: f64,
    /// `dS / d theta0`.
    pub ds: f64,
    /// `sin theta0`.
    pub sin: f64,
    /// `cos theta0`.
    pub cos: f64,
}

impl Blend {
    /// The blend at `x0 = (r0, z0)` of the shell block, on a bowl with `theta_s`; `None` where
    /// the map is zero with its gradient (`theta0 <= theta_s`).
    pub fn at(x0: [f64; 2], theta_s: f64) -> Option<Blend> {
        let theta = x0[0].atan2(x0[1]);
        let span = FRAC_PI_2 - theta_s;
        let (s, ds) = blend((theta - theta_s) / span);
        if s == 0.0 && ds == 0.0 {
            return None;
        }
        let (sin, cos) = theta.sin_cos();
        Some(Blend {
            s,
            ds: ds / span,
            sin,
            cos,
        })
    }
}

/// The tilt at the point `x` (a point of the meridian plane at the polar angle of the blend
/// `bl`, after any thickness map) with `(gamma, gamma')` at the sample's `phi`: the mapped
/// point, `A_T = dx'/dx` and `dx'/dphi` at fixed `x` (module doc).
pub fn turn(x: [f64; 2], bl: &Blend, gamma: [f64; 2]) -> ([f64; 2], [[f64; 2]; 2], [f64; 2]) {
    let beta = gamma[0] * bl.s;
    let (sb, cb) = beta.sin_cos();
    let q = [[cb, sb], [-sb, cb]];
    let qx = [
        q[0][0] * x[0] + q[0][1] * x[1],
        q[1][0] * x[0] + q[1][1] * x[1],
    ];
    // Q' x = (-sin b r + cos b z, -cos b r - sin b z)
    let dqx = [-sb * x[0] + cb * x[1], -cb * x[0] - sb * x[1]];
    let rho = x[0].hypot(x[1]);
    let grad = [bl.cos / rho, -bl.sin / rho].map(|g| gamma[0] * bl.ds * g);
    let mut a = q;
    for i in 0..2 {
        for j in 0..2 {
            a[i][j] += dqx[i] * grad[j];
        }
    }
    let dphi = dqx.map(|v| v * gamma[1] * bl.s);
    (qx, a, dphi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// `S` rises from 0 to 1 with the slope at most [`MAX_BLEND_SLOPE`] (reached at `1/2`), and
    /// `S'` is the derivative of `S`.
    #[test]
    fn blend_is_a_smooth_step_of_slope_at_most_two() {
        let mut largest: f64 = 0.0;
        for i in 1..10_000 {
            let t = i as f64 / 10_000.0;
            let (s, ds) = blend(t);
            largest = largest.max(ds);
            let hs = 1e-6;
            let fd = (blend(t + hs).0 - blend(t - hs).0) / (2.0 * hs);
            assert!((fd - ds).abs() < 1e-6, "{t}: {fd} vs {ds}");
            assert!((0.0..=1.0).contains(&s));
        }
        assert!(largest <= MAX_BLEND_SLOPE && largest > MAX_BLEND_SLOPE - 1e-6);
        assert!((blend(0.5).0 - 0.5).abs() < 1e-15);
    }

    /// The rim `theta0 = 90°` goes onto the tilted plane `nu . x = 0` exactly (every sphere,
    /// every azimuth), and the analytic `A_T`, `dx/dphi` and `det A_T = 1 + gamma dS/dtheta0`
    /// agree with central differences of the map.
    #[test]
    fn rim_lands_on_the_plane_and_the_gradient_matches_differences() {
        let (alpha, psi) = (7f64.to_radians(), 25f64.to_radians());
        let nu = [
            alpha.sin() * psi.cos(),
            alpha.sin() * psi.sin(),
            alpha.cos(),
        ];
        let theta_s = 0.2;
        let map = |x0: [f64; 2], phi: f64| {
            let g = rim_offset(alpha, phi - psi);
            Blend::at(x0, theta_s).map_or((x0, [[1.0, 0.0], [0.0, 1.0]], [0.0; 2]), |bl| {
                turn(x0, &bl, [g.0, g.1])
            })
        };
        for rho in [0.0145, 0.015, 0.0155] {
            for i in 0..36 {
                let phi = 2.0 * PI * i as f64 / 36.0;
                let (x, _, _) = map([rho, 0.0], phi);
                let p = [x[0] * phi.cos(), x[0] * phi.sin(), x[1]];
                let d: f64 = (0..3).map(|c| nu[c] * p[c]).sum();
                assert!(d.abs() < 1e-17, "{rho} {phi}: {d}");
                assert!((x[0].hypot(x[1]) - rho).abs() < 1e-17);
            }
        }
        for x0 in [[0.004, 0.0145], [0.011, 0.0105], [0.0153, 0.002]] {
            for phi in [0.3, 2.0, 4.5] {
                let (_, a, dphi) = map(x0, phi);
                let h = 1e-8;
                for j in 0..2 {
                    let (mut xp, mut xm) = (x0, x0);
                    xp[j] += h;
                    xm[j] -= h;
                    let (p, _, _) = map(xp, phi);
                    let (m, _, _) = map(xm, phi);
                    for i in 0..2 {
                        let fd = (p[i] - m[i]) / (2.0 * h);
                        assert!(
                            (fd - a[i][j]).abs() < 1e-6,
                            "{x0:?} {i}{j}: {fd} {}",
                            a[i][j]
                        );
                    }
                }
                let (p, _, _) = map(x0, phi + 1e-7);
                let (m, _, _) = map(x0, phi - 1e-7);
                for i in 0..2 {
                    let fd = (p[i] - m[i]) / 2e-7;
                    assert!((fd - dphi[i]).abs() < 1e-9, "{fd} {}", dphi[i]);
                }
                let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
                let bl = Blend::at(x0, theta_s).expect("in the blend");
                let g = rim_offset(alpha, phi - psi).0;
                assert!((det - (1.0 + g * bl.ds)).abs() < 1e-12, "{det}");
            }
        }
        // below theta_s the map is the identity
        assert!(Blend::at([0.002, 0.0149], theta_s).is_none());
    }
}
