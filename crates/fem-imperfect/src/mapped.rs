//! Step 1 (continued): thickness harmonics by a mapped mesh, and harmonics of Young's modulus,
//! as stiffness (and mass) couplings of the harmonic blocks.
//!
//! Definition. The imperfect body is the image of the axisymmetric one (the mesh of
//! `hrg-fem`, reference coordinates `X0 = (r0, z0)`, azimuth `phi`) under the map
//!
//! ```text
//! x(X0, phi) = X0 + sum_k eta_k D_k(X0) cos k(phi - psi_k),      (in the meridian plane)
//! D_k = h f(rho0) sin^k(theta0) e_rho,   f = clamp((rho0 - a) / h, 0, 1)
//! ```
//!
//! (`rho0, theta0` spherical about the centre, `a = R - h/2`, `e_rho = X0 / rho0`): the inner
//! sphere `rho0 = a` stays, the outer one moves to `rho = R + h/2 + h eta_k sin^k theta
//! cos k(phi - psi_k)`, the wall in between is stretched linearly through the thickness, what is
//! inside the inner sphere (an inner stem) stays and what stands on the outer sphere (an outer
//! stem or fillet) is carried with it (`f = 1`). In spherical coordinates the map is
//! triangular, `rho = rho0 + eta(...)`, `theta = theta0`, so its Jacobian is positive exactly
//! when `1 + sum eta_k sin^k theta cos k(...) > 0`, guaranteed by `sum |eta_k| < 1`
//! ([`validate`]). The factor `sin^k theta` makes the outer surface smooth at a closed pole: a
//! smooth function on the sphere has a `k`-th azimuthal Fourier coefficient that vanishes like
//! `sin^k theta` on the axis (as `r^k cos k phi = Re (x + i y)^k` does), so with a constant
//! amplitude the surface would have a conical point, or tear, at the pole.
//!
//! The unknown field is interpolated on the reference body, `u(X0, phi) = sum_b g^b(phi)
//! (U, V, W)_b(X0)` ([`crate::fourier`]), cylindrical components at the mapped point (the map
//! keeps `phi`, so the basis `e_r, e_phi, e_z` is that of `X0`). With
//! `A = d(r, z)/d(r0, z0)`, `a = d(r, z)/d phi` at fixed `X0` and `r` the mapped radius, the
//! physical derivatives of each component are
//!
//! ```text
//! (f_r, f_z) = A^{-T} (f_r0, f_z0),     f_phi|_(r,z) = f_phi|_X0 - a . (f_r, f_z)
//! ```
//!
//! and the strains the exact cylindrical ones of 3-D elasticity ([`hrg_fem::element`]) with
//! `r`; the volume is `dV = J r0 dr0 dz0 dphi`, `J = (r / r0) det A`. So the stiffness and mass
//! of the mapped solid are, with `g` the 12 reference derivatives `(u_c, u_c,r0, u_c,z0,
//! u_c,phi)` of the three components and `L(phi)` the linear map to the strains,
//!
//! ```text
//! K = int g^T [w_E(phi) J L^T D L] g r0 dr0 dz0 dphi,   M = int rho0 w_rho(phi) J |u|^2 ...
//! ```
//!
//! with the Young's-modulus weight `w_E = 1 + sum eps_k cos k(phi - phi_k)` on its region
//! ([`crate::coupled::Region`]) and the density weight `w_rho` of [`crate::coupled`] (whose
//! `J = 1` part `Delta M` already holds). The blocks `b, b'` couple through
//! `int Q(phi) g^b g^{b'} dphi`, `Q = w_E J L^T D L`: a Young's-modulus harmonic alone gives
//! `Q = w_E Q_0`, a trigonometric polynomial of order `k`, and the coupling has exactly the
//! form of the density's (harmonic `k` couples `m` with `m ± k`, [`crate::fourier::coupling`]
//! with the weight `w_E` on the strains `(eps_r, eps_z, eps_phi, gam_rz)` of the trig of `u_r`
//! and on `(gam_rphi, gam_zphi)` of that of `u_phi`); a thickness harmonic gives a rational `Q`
//! (through `A^{-1}` and `1/r`) whose Fourier series in `phi` has all multiples `p k`, with
//! coefficients `O(eta^p)`: harmonic `k` couples `m` with `m ± k` at first order and with
//! `m ± p k` at order `p`, in the stiffness and the mass (`J`, a cubic in `eta`).
//!
//! How the `phi`-integrals are done: exactly, by the trapezoidal rule on `N` points, which
//! integrates trigonometric polynomials of degree below `N` without error. The integrand of a
//! block pair has degree `m + m' + deg Q`; `N = 2 m_max + q k_max + 1` ([`samples`]) is exact
//! for the Young's-modulus part (`q >= 1`) and drops, for the thickness, the Fourier
//! components of `Q` beyond order `q` in `eta`, of relative size `(2 sum|eta|)^q` (the
//! factor 2 bounds the stretch of the map's gradient), with `q` chosen so that this is below
//! `1e-17`: the couplings are those of the mapped body to every order in `eta`, to rounding.
//! Nothing is linearised; the truncation of the harmonic set and the mesh are the only
//! approximations, and both are estimated by [`crate::analysis`].
//!
//! The products `Delta K x = (K - diag(c_m K_m)) x` and `Delta M_J x` are formed without
//! matrices, Gauss point by Gauss point of `hrg-fem`'s rule and sample by sample in `phi`
//! ([`Mapped::add_delta_k`], [`Mapped::add_delta_m`]): the unperturbed integrand is subtracted
//! pointwise, so `Delta K x` rounds relative to the perturbation. The harmonic content of a
//! mode ([`crate::pair`]) stays the share of each harmonic in the block-diagonal (unperturbed)
//! strain energy.
//!
//! Requirements. `sum |eta_k| < 1` (positive thickness and Jacobian everywhere); Young's
//! modulus positive (`w_E > 0`); the map's `f` has its kinks at `rho0 = a, b`, which are
//! element boundaries of every `hrg-fem` mesh (the spheres are block edges), so the Gauss
//! rule integrates smooth functions on each element.
//!
//! Reference. Mapped (isoparametric) elements and the pull-back of the strain energy:
//! Zienkiewicz & Taylor, vol. 1, ch. 8; Marsden & Hughes, *Mathematical foundations of
//! elasticity* (1983), §1.3 (the deformation gradient of a map); the exactness of the
//! trapezoidal rule for periodic functions: Trefethen & Weideman, SIAM Rev. 56 (2014).

use crate::coupled::Region;
use crate::fourier::{Block, component};
use crate::tilt::{Blend, RimTilt, rim_offset};
use hrg_fem::assembly::Dofs;
use hrg_fem::element::{Material, gauss_points, hooke, sample};
use hrg_fem::mesh::Mesh;
use hrg_fem::{FemError, Shape};
use hrg_model::ModelError;
use hrg_model::density::DensityHarmonic;
use std::f64::consts::PI;

/// A harmonic `amplitude cos order (phi - phase)`: the thickness harmonic `eta_k, psi_k` or the
/// Young's-modulus harmonic `eps_k, phi_k` (the fields of the density harmonic).
pub type Harmonic = DensityHarmonic;

/// The imperfections of this module.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MappedImperfections {
    /// Thickness harmonics `eta_k` (module doc).
    pub thickness: Vec<Harmonic>,
    /// Young's-modulus harmonics `eps_k`.
    pub youngs_modulus: Vec<Harmonic>,
    /// Where the Young's-modulus harmonics act.
    pub youngs_region: Option<Region>,
    /// The shell models' thickness harmonic instead of the one above: uniform in `theta`
    /// (`sin^0` for every `k`) and symmetric about the mid-surface (`f = clamp((rho0 - R) / h,
    /// -1/2, 1/2)`: both surfaces move, the mid-surface stays). Only for an open pole (a clamped
    /// cut, no stem), where no material sits on the axis that the map would tear
    /// ([`validate_shape`]); for the comparison with `hrg-gyro`.
    pub shell_form: bool,
    /// A tilted rim plane ([`crate::tilt`]), composed after the thickness map.
    pub rim_tilt: Option<RimTilt>,
}

impl MappedImperfections {
    /// `true` when there is nothing to map or weight.
    pub fn is_empty(&self) -> bool {
        self.thickness.is_empty() && self.youngs_modulus.is_empty() && self.rim_tilt.is_none()
    }

    /// `true` when the mesh is mapped (thickness harmonics or a tilted rim).
    pub fn is_mapped(&self) -> bool {
        !self.thickness.is_empty() || self.rim_tilt.is_some()
    }

    /// The orders of the harmonics (a tilted rim: 1, whose powers reach every harmonic).
    pub fn orders(&self) -> impl Iterator<Item = u32> + '_ {
        self.thickness
            .iter()
            .chain(&self.youngs_modulus)
            .map(|h| h.order)
            .chain(self.rim_tilt.map(|_| 1))
    }
}

fn cos_of(h: &Harmonic, phi: f64) -> f64 {
    (h.order as f64 * (phi - h.phase_deg.to_radians())).cos()
}

/// Validates the imperfections: finite values; `sum |eta_k| < 1` (module doc); Young's modulus
/// positive everywhere.
pub fn validate(p: &MappedImperfections) -> Result<(), FemError> {
    let bad = |field: &str, value: String, allowed: &str| {
        FemError::Model(ModelError::parameter(field, value, allowed))
    };
    for h in &p.thickness {
        if !(h.amplitude.is_finite() && h.phase_deg.is_finite()) {
            return Err(bad(
                "thickness_harmonic",
                format!("{},{},{}", h.order, h.amplitude, h.phase_deg),
                "finite amplitude and phase",
            ));
        }
    }
    let total: f64 = p.thickness.iter().map(|h| h.amplitude.abs()).sum();
    if total >= 1.0 {
        return Err(bad(
            "thickness_harmonic",
            format!("Σ|η_k| = {total}"),
            "Σ|η_k| < 1 (a positive thickness)",
        ));
    }
    if let Some(t) = &p.rim_tilt {
        let most = crate::tilt::max_angle(0.0).to_degrees();
        if !(t.angle_deg.is_finite()
            && t.azimuth_deg.is_finite()
            && (0.0..most).contains(&t.angle_deg))
        {
            return Err(bad(
                "rim_tilt_deg",
                format!("{},{}", t.angle_deg, t.azimuth_deg),
                &format!(
                    "0 <= ALPHA < {most}° (the map's Jacobian above 1/2), any finite AZIMUTH_DEG"
                ),
            ));
        }
    }
    for h in &p.youngs_modulus {
        if !(h.amplitude.is_finite() && h.phase_deg.is_finite() && h.amplitude.abs() < 1.0) {
            return Err(bad(
                "youngs_modulus_harmonic",
                format!("{},{},{}", h.order, h.amplitude, h.phase_deg),
                "|ε_k| < 1, finite phase",
            ));
        }
    }
    if p.youngs_modulus
        .iter()
        .map(|h| h.amplitude.abs())
        .sum::<f64>()
        >= 1.0
    {
        for i in 0..8192 {
            let phi = 2.0 * PI * i as f64 / 8192.0;
            let w = 1.0
                + p.youngs_modulus
                    .iter()
                    .map(|h| h.amplitude * cos_of(h, phi))
                    .sum::<f64>();
            if w <= 0.0 {
                return Err(bad(
                    "youngs_modulus_harmonic",
                    format!("E/E₀ = {w:.3} at φ = {:.2}°", phi.to_degrees()),
                    "harmonics that keep Young's modulus positive everywhere",
                ));
            }
        }
    }
    Ok(())
}

/// Validates the imperfections on the shape: the shell form of a thickness harmonic
/// ([`MappedImperfections::shell_form`]) needs an open pole (a clamped cut without a stem); a
/// tilted rim `alpha < (90° - theta_s) / 4` ([`crate::tilt::max_angle`], `theta_s` where the
/// shell meets the stem or the cut).
pub fn validate_shape(p: &MappedImperfections, shape: &Shape) -> Result<(), FemError> {
    if let Some(t) = &p.rim_tilt {
        let blocks = hrg_fem::mesh::blocks(shape, &hrg_fem::mesh::Density::for_mode(shape, 2, 1));
        let theta_s = crate::tilt::blend_start(&blocks);
        let most = crate::tilt::max_angle(theta_s).to_degrees();
        if t.angle_deg >= most {
            return Err(FemError::Model(ModelError::parameter(
                "rim_tilt_deg",
                format!("{}", t.angle_deg),
                format!(
                    "0 <= ALPHA < {most:.2}° = (90° - {:.2}°) / 4 on this body (the map's \
                     Jacobian above 1/2; {:.2}° the polar angle where the shell meets the stem \
                     or the cut)",
                    theta_s.to_degrees(),
                    theta_s.to_degrees()
                ),
            )));
        }
    }
    if p.shell_form
        && !p.thickness.is_empty()
        && (shape.pole_angle <= 0.0 || shape.stem.is_present())
    {
        return Err(FemError::Model(ModelError::parameter(
            "thickness_harmonic",
            "the shell form on a closed pole".to_string(),
            "the factor sin^k θ, or the shell form on a shell with a pole cut and no stem",
        )));
    }
    Ok(())
}

/// The map's meridional field of one thickness harmonic per unit amplitude at `X0 = (r0, z0)`:
/// `D_k` and its gradient `dD_k[i][j] = d D_i / d X0_j` (module doc; `a, b` the inner and
/// outer radii, `h = b - a`; `mid`: `f - 1/2`, the shell form's, the mid-surface fixed).
pub fn map_field(k: u32, a: f64, b: f64, x0: [f64; 2], mid: bool) -> ([f64; 2], [[f64; 2]; 2]) {
    let h = b - a;
    let rho = x0[0].hypot(x0[1]);
    let (f, df) = if rho <= a {
        (0.0, 0.0)
    } else if rho >= b {
        (1.0, 0.0)
    } else {
        ((rho - a) / h, 1.0 / h)
    };
    let f = if mid { f - 0.5 } else { f };
    let s = x0[0] / rho;
    let sk = s.powi(k as i32);
    // D = g X0, g = h f s^k / rho
    let g = h * f * sk / rho;
    // dg/dX0_j = d/drho(h f / rho) (X0_j / rho) s^k + (h f / rho) k s^(k-1) ds/dX0_j
    let dfr = h * df / rho - h * f / (rho * rho);
    let ds = [x0[1] * x0[1] / rho.powi(3), -x0[0] * x0[1] / rho.powi(3)];
    let ks = if k == 0 {
        0.0
    } else {
        k as f64 * s.powi(k as i32 - 1)
    };
    let dg = [0, 1].map(|j| dfr * x0[j] / rho * sk + h * f / rho * ks * ds[j]);
    let d = [g * x0[0], g * x0[1]];
    let mut grad = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            grad[i][j] = if i == j { g } else { 0.0 } + x0[i] * dg[j];
        }
    }
    (d, grad)
}

/// The number of `phi` samples (module doc): `2 m_max + q k_max + 1`, `q` the smallest order
/// with `x^q < 1e-17`, `x = 2 (sum |eta| + alpha max(1, S'_max / (90° - theta_s)))` the
/// stretch of the map's gradient (thickness, and the tilt's `|gamma| <= alpha` times the
/// blend's slope, [`crate::tilt`]; at least 1; 1 without a map).
pub fn samples(p: &MappedImperfections, m_max: u32, theta_s: f64) -> usize {
    let kmax = p.orders().max().unwrap_or(0) as usize;
    let tilt = p.rim_tilt.map_or(0.0, |t| {
        let slope = crate::tilt::MAX_BLEND_SLOPE / (std::f64::consts::FRAC_PI_2 - theta_s);
        t.angle_deg.to_radians() * slope.max(1.0)
    });
    let total: f64 = p.thickness.iter().map(|h| h.amplitude.abs()).sum::<f64>() + tilt;
    let q = if total == 0.0 {
        1
    } else {
        let x = (2.0 * total).min(0.9);
        ((-17.0 / x.log10()).ceil() as usize).clamp(1, 400)
    };
    2 * m_max as usize + q * kmax.max(1) + 1
}

/// The number of element runs of [`Mapped::product`] (fixed, so that the sums do not depend
/// on the number of threads).
pub const CHUNKS: usize = 8;

/// One Gauss point of the reference mesh with the map's fields.
#[derive(Clone, Debug)]
struct Point {
    n: [f64; 9],
    dr: [f64; 9],
    dz: [f64; 9],
    r0: f64,
    /// `w det r0`.
    dv: f64,
    /// `(D_k, grad D_k)` of each thickness harmonic.
    map: Vec<([f64; 2], [[f64; 2]; 2])>,
    /// In the Young's-modulus region.
    stiff: bool,
    /// In the density region of [`crate::coupled`].
    dense: bool,
    /// `z0`.
    z0: f64,
    /// The tilt's blend (in the shell block, above `theta_s`).
    tilt: Option<Blend>,
}

/// The mapped body's couplings for one coupled system (module doc).
#[derive(Clone, Debug)]
pub struct Mapped {
    /// The imperfections.
    pub imperfections: MappedImperfections,
    /// `N`.
    pub samples: usize,
    points: Vec<Vec<Point>>,
    /// `[b][s][c] = (g^b_c(phi_s), d g^b_c / d phi (phi_s))`.
    trig: Vec<Vec<[[f64; 2]; 3]>>,
    /// `[s][k] = (eta_k cos k(phi_s - psi_k), -eta_k k sin k(phi_s - psi_k))`.
    eta: Vec<Vec<[f64; 2]>>,
    /// `w_E(phi_s)`, `w_rho(phi_s)`.
    weights: Vec<[f64; 2]>,
    /// `[s] = (gamma, gamma')` of the tilted rim at `phi_s` ([`crate::tilt::rim_offset`]).
    gamma: Vec<[f64; 2]>,
    lame: (f64, f64),
    density: f64,
}

/// The reference derivatives `g[c] = (u_c, u_c,r0, u_c,z0, u_c,phi)` of the three components.
type Gradient = [[f64; 4]; 3];

impl Mapped {
    /// The couplings on `mesh` for the blocks `blocks` (harmonic `m_max` at most), the density
    /// harmonics `density` on `density_region`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        p: &MappedImperfections,
        shape: &Shape,
        mesh: &Mesh,
        mat: &Material,
        blocks: &[Block],
        density: &[DensityHarmonic],
        density_region: Region,
        q: usize,
    ) -> Mapped {
        let a = shape.radius - 0.5 * shape.thickness;
        let b = shape.radius + 0.5 * shape.thickness;
        let m_max = blocks.iter().map(|b| b.m).max().unwrap_or(0);
        let theta_s = crate::tilt::blend_start(&mesh.blocks);
        let ns = samples(p, m_max, theta_s);
        let youngs_region = p.youngs_region.unwrap_or(Region::Shell);
        let pts = gauss_points(q);
        let power = |h: &Harmonic| if p.shell_form { 0 } else { h.order };
        let points = mesh
            .elements
            .iter()
            .map(|el| {
                pts.iter()
                    .map(|&(xi, et, w)| {
                        let sp = sample(&mesh.blocks[el.block], el, xi, et);
                        Point {
                            n: sp.n,
                            dr: sp.dr,
                            dz: sp.dz,
                            r0: sp.x[0],
                            dv: w * sp.det * sp.x[0],
                            map: p
                                .thickness
                                .iter()
                                .map(|h| map_field(power(h), a, b, sp.x, p.shell_form))
                                .collect(),
                            stiff: youngs_region == Region::Solid || el.block == 0,
                            dense: density_region == Region::Solid || el.block == 0,
                            z0: sp.x[1],
                            tilt: p
                                .rim_tilt
                                .filter(|_| el.block == 0)
                                .and_then(|_| Blend::at(sp.x, theta_s)),
                        }
                    })
                    .collect()
            })
            .collect();
        let phis: Vec<f64> = (0..ns).map(|s| 2.0 * PI * s as f64 / ns as f64).collect();
        let trig = blocks
            .iter()
            .map(|&bl| {
                phis.iter()
                    .map(|&phi| {
                        [0, 1, 2].map(|c| {
                            let t = component(bl, c);
                            let (sn, cs) = (t.order as f64 * phi).sin_cos();
                            let o = t.order as f64;
                            if t.cos {
                                [t.sign * cs, -t.sign * o * sn]
                            } else {
                                [t.sign * sn, t.sign * o * cs]
                            }
                        })
                    })
                    .collect()
            })
            .collect();
        let eta = phis
            .iter()
            .map(|&phi| {
                p.thickness
                    .iter()
                    .map(|h| {
                        let x = h.order as f64 * (phi - h.phase_deg.to_radians());
                        [
                            h.amplitude * x.cos(),
                            -h.amplitude * h.order as f64 * x.sin(),
                        ]
                    })
                    .collect()
            })
            .collect();
        let weights = phis
            .iter()
            .map(|&phi| {
                let we = 1.0
                    + p.youngs_modulus
                        .iter()
                        .map(|h| h.amplitude * cos_of(h, phi))
                        .sum::<f64>();
                let wr = 1.0
                    + density
                        .iter()
                        .map(|h| h.amplitude * cos_of(h, phi))
                        .sum::<f64>();
                [we, wr]
            })
            .collect();
        let gamma = phis
            .iter()
            .map(|&phi| {
                p.rim_tilt.map_or([0.0; 2], |t| {
                    let (g, dg) =
                        rim_offset(t.angle_deg.to_radians(), phi - t.azimuth_deg.to_radians());
                    [g, dg]
                })
            })
            .collect();
        Mapped {
            imperfections: p.clone(),
            samples: ns,
            points,
            trig,
            eta,
            weights,
            gamma,
            lame: mat.lame(),
            density: mat.density,
        }
    }

    /// The map at sample `s` of point `pt`: `(A^{-1}, a, r, J)` (module doc): the thickness
    /// map, then the tilt ([`crate::tilt::turn`]: `A = A_T A_S`, `a = A_T a_S + dx/dphi`).
    fn map_at(&self, pt: &Point, s: usize) -> ([[f64; 2]; 2], [f64; 2], f64, f64) {
        let mut am = [[1.0, 0.0], [0.0, 1.0]];
        let mut av = [0.0; 2];
        let mut x = [pt.r0, pt.z0];
        for ((d, g), e) in pt.map.iter().zip(&self.eta[s]) {
            for i in 0..2 {
                for j in 0..2 {
                    am[i][j] += e[0] * g[i][j];
                }
                av[i] += e[1] * d[i];
                x[i] += e[0] * d[i];
            }
        }
        if let Some(bl) = &pt.tilt {
            let (xt, at, dphi) = crate::tilt::turn(x, bl, self.gamma[s]);
            let mut a2 = [[0.0; 2]; 2];
            let mut v2 = dphi;
            for i in 0..2 {
                for j in 0..2 {
                    a2[i][j] = at[i][0] * am[0][j] + at[i][1] * am[1][j];
                }
                v2[i] += at[i][0] * av[0] + at[i][1] * av[1];
            }
            am = a2;
            av = v2;
            x = xt;
        }
        let r = x[0];
        let det = am[0][0] * am[1][1] - am[0][1] * am[1][0];
        let inv = [
            [am[1][1] / det, -am[0][1] / det],
            [-am[1][0] / det, am[0][0] / det],
        ];
        (inv, av, r, r / pt.r0 * det)
    }

    /// The six strains of the reference derivatives `g` through the map `(A^{-1}, a, r)`.
    fn strains(g: &Gradient, inv: &[[f64; 2]; 2], a: &[f64; 2], r: f64) -> [f64; 6] {
        // physical (u, u_r, u_z, u_phi) of each component: (f_r, f_z) = A^{-T} (f_r0, f_z0)
        let p: [[f64; 4]; 3] = g.map(|c| {
            let fr = inv[0][0] * c[1] + inv[1][0] * c[2];
            let fz = inv[0][1] * c[1] + inv[1][1] * c[2];
            [c[0], fr, fz, c[3] - a[0] * fr - a[1] * fz]
        });
        let (ur, up, uz) = (p[0], p[1], p[2]);
        [
            ur[1],
            uz[2],
            (ur[0] + up[3]) / r,
            ur[2] + uz[1],
            up[1] - up[0] / r + ur[3] / r,
            up[2] + uz[3] / r,
        ]
    }

    /// `L^T sigma`: the adjoint of [`Mapped::strains`] (the reference derivatives' work).
    fn adjoint(s: &[f64; 6], inv: &[[f64; 2]; 2], a: &[f64; 2], r: f64) -> Gradient {
        // the physical derivatives' work (u, u_r, u_z, u_phi) of components r, phi, z
        let mut p = [[0.0f64; 4]; 3];
        p[0][1] += s[0];
        p[2][2] += s[1];
        p[0][0] += s[2] / r;
        p[1][3] += s[2] / r;
        p[0][2] += s[3];
        p[2][1] += s[3];
        p[1][1] += s[4];
        p[1][0] -= s[4] / r;
        p[0][3] += s[4] / r;
        p[1][2] += s[5];
        p[2][3] += s[5] / r;
        p.map(|c| {
            let (fr, fz) = (c[1] - a[0] * c[3], c[2] - a[1] * c[3]);
            // (f_r0, f_z0) work = A^{-1} (f_r, f_z) work
            [
                c[0],
                inv[0][0] * fr + inv[0][1] * fz,
                inv[1][0] * fr + inv[1][1] * fz,
                c[3],
            ]
        })
    }

    /// The reference derivatives of every block at point `pt` (no trig factors):
    /// `[b][c] = (U_c, U_c,r0, U_c,z0)`.
    fn fields(pt: &Point, nodal: &[Vec<[f64; 3]>]) -> Vec<[[f64; 3]; 3]> {
        nodal
            .iter()
            .map(|vals| {
                let mut f = [[0.0; 3]; 3];
                for (k, v) in vals.iter().enumerate() {
                    for c in 0..3 {
                        f[c][0] += pt.n[k] * v[c];
                        f[c][1] += pt.dr[k] * v[c];
                        f[c][2] += pt.dz[k] * v[c];
                    }
                }
                f
            })
            .collect()
    }

    /// `y += Delta K x` (`stiffness`) or `y += Delta M_J x` (module doc), for the blocks
    /// `placed` (offset, length, dofs) of the coupled system: the elements in [`CHUNKS`] fixed
    /// runs on the threads of [`crate::threads::share`], each run summed into its own vector
    /// and the runs added in order (the same sums however many threads).
    fn product(
        &self,
        placed: &[(usize, usize, &Dofs)],
        mesh: &Mesh,
        x: &[f64],
        y: &mut [f64],
        stiffness: bool,
    ) {
        let ne = mesh.elements.len();
        let runs: Vec<std::ops::Range<usize>> = (0..CHUNKS)
            .map(|i| i * ne / CHUNKS..(i + 1) * ne / CHUNKS)
            .filter(|r| !r.is_empty())
            .collect();
        let parts = crate::threads::share(runs, |run| {
            let mut part = vec![0.0; y.len()];
            for e in run {
                self.element_product(
                    &mesh.elements[e],
                    &self.points[e],
                    placed,
                    x,
                    &mut part,
                    stiffness,
                );
            }
            part
        });
        for part in parts {
            y.iter_mut().zip(&part).for_each(|(a, b)| *a += b);
        }
    }

    /// One element's share of [`Mapped::product`], added to `y`.
    fn element_product(
        &self,
        el: &hrg_fem::mesh::Element,
        pts: &[Point],
        placed: &[(usize, usize, &Dofs)],
        x: &[f64],
        y: &mut [f64],
        stiffness: bool,
    ) {
        let nb = placed.len();
        let nodal: Vec<Vec<[f64; 3]>> = placed
            .iter()
            .map(|&(off, len, dofs)| {
                el.nodes
                    .iter()
                    .map(|&k| dofs.nodal(&x[off..off + len], k))
                    .collect()
            })
            .collect();
        let mut fe = vec![[[0.0f64; 3]; 9]; nb];
        let mut h = vec![[[0.0f64; 3]; 3]; nb];
        for pt in pts {
            let f = Mapped::fields(pt, &nodal);
            h.iter_mut().for_each(|hb| *hb = [[0.0; 3]; 3]);
            if stiffness {
                self.stiffness_work(pt, &f, &mut h);
            } else {
                self.mass_work(pt, &f, &mut h);
            }
            for (feb, hb) in fe.iter_mut().zip(&h) {
                for (k, fk) in feb.iter_mut().enumerate() {
                    for c in 0..3 {
                        fk[c] += pt.dv
                            * (hb[c][0] * pt.n[k] + hb[c][1] * pt.dr[k] + hb[c][2] * pt.dz[k]);
                    }
                }
            }
        }
        for (feb, &(off, _, dofs)) in fe.iter().zip(placed) {
            for (fk, &node) in feb.iter().zip(&el.nodes) {
                for (c, v) in fk.iter().enumerate() {
                    if let Some((g, sign)) = dofs.slots[3 * node + c] {
                        y[off + g] += sign * v;
                    }
                }
            }
        }
    }

    /// The `Delta K` work at one point on each block's `(U_c, U_c,r0, U_c,z0)`, added to `h`:
    /// the `phi`-samples of the mapped stress work less the unperturbed one (module doc), `f`
    /// the blocks' reference fields at the point ([`Mapped::fields`]).
    fn stiffness_work(&self, pt: &Point, f: &[[[f64; 3]; 3]], h: &mut [[[f64; 3]; 3]]) {
        let (lam, mu) = self.lame;
        let w_s = 2.0 * PI / self.samples as f64;
        let one = [[1.0, 0.0], [0.0, 1.0]];
        for s in 0..self.samples {
            let mut g: Gradient = [[0.0; 4]; 3];
            for (fb, tb) in f.iter().zip(&self.trig) {
                let t = &tb[s];
                for c in 0..3 {
                    g[c][0] += fb[c][0] * t[c][0];
                    g[c][1] += fb[c][1] * t[c][0];
                    g[c][2] += fb[c][2] * t[c][0];
                    g[c][3] += fb[c][0] * t[c][1];
                }
            }
            let (inv, av, r, jac) = self.map_at(pt, s);
            let we = if pt.stiff { self.weights[s][0] } else { 1.0 };
            let sig = hooke(&Mapped::strains(&g, &inv, &av, r), lam, mu).map(|v| v * we * jac);
            let sig0 = hooke(&Mapped::strains(&g, &one, &[0.0; 2], pt.r0), lam, mu);
            let y1 = Mapped::adjoint(&sig, &inv, &av, r);
            let y0 = Mapped::adjoint(&sig0, &one, &[0.0; 2], pt.r0);
            let work: Gradient =
                std::array::from_fn(|c| std::array::from_fn(|q| w_s * (y1[c][q] - y0[c][q])));
            for (hb, tb) in h.iter_mut().zip(&self.trig) {
                let t = &tb[s];
                for c in 0..3 {
                    hb[c][0] += work[c][0] * t[c][0] + work[c][3] * t[c][1];
                    hb[c][1] += work[c][1] * t[c][0];
                    hb[c][2] += work[c][2] * t[c][0];
                }
            }
        }
    }

    /// The `Delta M_J` work at one point, added to `h`: `rho0 w_rho (J - 1) u` on the values
    /// `U_c` only (the mass has no derivatives).
    fn mass_work(&self, pt: &Point, f: &[[[f64; 3]; 3]], h: &mut [[[f64; 3]; 3]]) {
        let w_s = 2.0 * PI / self.samples as f64;
        for s in 0..self.samples {
            let mut u = [0.0; 3];
            for (fb, tb) in f.iter().zip(&self.trig) {
                let t = &tb[s];
                for c in 0..3 {
                    u[c] += fb[c][0] * t[c][0];
                }
            }
            let (_, _, _, jac) = self.map_at(pt, s);
            let wr = if pt.dense { self.weights[s][1] } else { 1.0 };
            let m = w_s * self.density * wr * (jac - 1.0);
            for (hb, tb) in h.iter_mut().zip(&self.trig) {
                let t = &tb[s];
                for c in 0..3 {
                    hb[c][0] += m * u[c] * t[c][0];
                }
            }
        }
    }

    /// `y += Delta K x` (module doc).
    pub fn add_delta_k(
        &self,
        placed: &[(usize, usize, &Dofs)],
        mesh: &Mesh,
        x: &[f64],
        y: &mut [f64],
    ) {
        self.product(placed, mesh, x, y, true);
    }

    /// `y += Delta M_J x`, the mass of the map's Jacobian (module doc); nothing without
    /// thickness harmonics or a tilted rim.
    pub fn add_delta_m(
        &self,
        placed: &[(usize, usize, &Dofs)],
        mesh: &Mesh,
        x: &[f64],
        y: &mut [f64],
    ) {
        if self.imperfections.is_mapped() {
            self.product(placed, mesh, x, y, false);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic gradient of the map's field against central differences, inside the wall,
    /// above it and at several orders.
    #[test]
    fn map_gradient_matches_differences() {
        let (a, b) = (0.0145, 0.0155);
        for (k, mid) in [(0u32, false), (1, false), (2, true), (4, false), (4, true)] {
            for x0 in [
                [0.01, 0.011],
                [0.015, 0.0002],
                [0.002, 0.0152],
                [0.001, 0.0160],
            ] {
                let (_, g) = map_field(k, a, b, x0, mid);
                let hstep = 1e-7;
                for j in 0..2 {
                    let mut xp = x0;
                    let mut xm = x0;
                    xp[j] += hstep;
                    xm[j] -= hstep;
                    let (dp, _) = map_field(k, a, b, xp, mid);
                    let (dm, _) = map_field(k, a, b, xm, mid);
                    for i in 0..2 {
                        let fd = (dp[i] - dm[i]) / (2.0 * hstep);
                        assert!(
                            (fd - g[i][j]).abs() < 1e-6 * (1.0 + g[i][j].abs()),
                            "{k} {x0:?} {i}{j}: {fd} vs {}",
                            g[i][j]
                        );
                    }
                }
            }
        }
        // the outer surface moves by h sin^k theta along e_rho, the inner one stays
        let th: f64 = 0.7;
        let (d, _) = map_field(3, a, b, [b * th.sin(), b * th.cos()], false);
        assert!((d[0].hypot(d[1]) - (b - a) * th.sin().powi(3)).abs() < 1e-15);
        let (d, _) = map_field(3, a, b, [a * th.sin(), a * th.cos()], false);
        assert!(d[0].hypot(d[1]) < 1e-15 * a, "{d:?}");
    }
}
