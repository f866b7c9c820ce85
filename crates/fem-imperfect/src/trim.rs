//! Trimming from the 3-D model: removals that cancel the split of the coupled solve.
//!
//! Definition. The split of the pair is a vector in the plane of `2 n alpha` (`alpha` the low
//! mode's axis): `z = Delta f (cos 2 n alpha, sin 2 n alpha)`, smooth in the imperfection
//! (its length is the split, its direction the axis; it vanishes with the split, where the axis
//! has no meaning). A point mass `m` at `(theta_s, phi_s)` adds to it, to first order
//! ([`crate::point_mass`]), `m g(theta_s) (cos 2 n phi_s, sin 2 n phi_s)` with
//! `g = f_0 (U^2 + W^2 - V^2) / (2 pi)` from the `M_n`-unit 3-D mode at the site's mid-surface
//! point; a removal `mu >= 0` is `m = -mu`. So the influence of the removals is the `2 x N`
//! matrix `J_s = -g(theta_s) (cos 2 n phi_s, sin 2 n phi_s)`, and the plan:
//!
//! 1. first order ([`first_order_plan`]): the removals `mu >= 0` (each at most the bound) with
//!    `J mu = -z_0` and the least total mass; a linear programme with two equality rows, whose
//!    optimum uses at most two sites, found by trying every site alone and every pair;
//! 2. Newton ([`plan`]): on the two chosen sites, `mu <- mu - J_2^{-1} z(mu)` with `z(mu)`
//!    from the full coupled solve of the imperfection with the removals
//!    ([`crate::pair::solve`]: every order, every harmonic of the set), until `|z|` is below
//!    [`NEWTON_TOLERANCE`] of `|z_0|` or stops shrinking; `J` stays the first-order one (a
//!    chord method: it converges linearly at the rate of the second-order effects, `~1e-3` per
//!    step for trimming masses).
//!
//! The residual is what the last coupled solve gives (recomputed, not predicted); all solves
//! are on one mesh and one harmonic set (the caller's): the plan is exact for that
//! discretisation, and its mesh error is the caller's to estimate.
//!
//! Requirements. The sites on the shell's mid-surface where the wall is the shell's
//! ([`check_sites`]: outside the stem cylinder and beyond the fillets' tangent points, up to the
//! rim); at least one site with `g != 0`.
//!
//! Reference. Fox, J. Sound Vib. 142 (1990) (the `cos 2n phi` law of a point mass); Dennis &
//! Schnabel, *Numerical methods for unconstrained optimization* (1983), §5.4 (chord method).

use crate::analysis::{Request, system};
use crate::pair::{PairSolution, solve, wineglass};
use crate::point_mass::attach;
use hrg_fem::mesh::Shape;
use hrg_fem::{FemError, Material};
use hrg_model::point_mass::PointMass;
use std::f64::consts::PI;

/// Newton stops when `|z|` is below this fraction of `|z_0|`.
pub const NEWTON_TOLERANCE: f64 = 1e-9;
/// The largest number of Newton steps.
pub const MAX_NEWTON_STEPS: usize = 8;

/// A site where material can be removed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimSite {
    /// Meridian angle, degrees from the pole.
    pub theta_deg: f64,
    /// Azimuth, degrees.
    pub phi_deg: f64,
}

/// A planned removal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlannedRemoval {
    /// Index of the site.
    pub site: usize,
    /// The site.
    pub at: TrimSite,
    /// Removed mass, kg (`> 0`).
    pub mass_kg: f64,
    /// The first-order plan's mass, kg.
    pub first_order_kg: f64,
}

impl PlannedRemoval {
    /// The removal as a (negative) point mass.
    pub fn point_mass(&self) -> PointMass {
        PointMass {
            mass_kg: -self.mass_kg,
            theta_deg: self.at.theta_deg,
            phi_deg: self.at.phi_deg,
        }
    }
}

/// The plan (module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct FemPlan {
    /// The removals (one or two sites).
    pub removals: Vec<PlannedRemoval>,
    /// The pair before trimming, on the planning discretisation.
    pub before: PairSolution,
    /// The pair after trimming, recomputed with the removals.
    pub after: PairSolution,
    /// `|z|` after each coupled solve, Hz (the first: before; then after each step).
    pub residuals_hz: Vec<f64>,
    /// `g(theta_s)` of each site, Hz/kg.
    pub influence_hz_per_kg: Vec<f64>,
}

impl FemPlan {
    /// `|z_after| / |z_before|`.
    pub fn left_fraction(&self) -> f64 {
        self.after.split_hz.abs() / self.before.split_hz.abs()
    }
}

/// The split vector `z` of a pair (module doc), Hz.
pub fn split_vector(p: &PairSolution) -> [f64; 2] {
    let a = (2.0 * p.n as f64 * p.low_axis_deg).to_radians();
    [p.split_hz * a.cos(), p.split_hz * a.sin()]
}

/// `g(theta_s)` of each site from the unperturbed `M_n`-unit 3-D mode (module doc), Hz/kg.
pub fn influence(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    sites: &[TrimSite],
    level: usize,
    sigma: f64,
) -> Result<Vec<f64>, FemError> {
    let c = system(
        shape,
        mat,
        &Request {
            point_masses: vec![],
            ..req.clone()
        },
        &[req.n],
        level,
    )?;
    let (lambda0, phi) = wineglass(&c, req.n, sigma)?;
    let f0 = lambda0.sqrt() / (2.0 * PI);
    // the cos copy v_c = phi_n / sqrt(pi) (the sin block zero)
    let mut x = vec![0.0; c.len];
    let cos = c
        .find(crate::fourier::Block {
            m: req.n,
            family: crate::fourier::Family::Cos,
        })
        .expect("the cos block of n");
    let off = c.blocks[cos].offset;
    x[off..off + phi.len()]
        .iter_mut()
        .zip(&phi)
        .for_each(|(a, v)| *a = v / PI.sqrt());
    sites
        .iter()
        .map(|s| {
            // the cos block at phi = 0: (U, V sin 0 = 0, W); V from phi = 90°/n
            let at = |phi_deg: f64| {
                let pm = PointMass {
                    mass_kg: 1.0,
                    theta_deg: s.theta_deg,
                    phi_deg,
                };
                attach(&c, shape.radius, &pm)
                    .map(|a| a.displacement(&x))
                    .ok_or_else(|| site_error(s))
            };
            let u0 = at(0.0)?;
            let u1 = at(90.0 / req.n as f64)?;
            let (uu, vv, ww) = (u0[0], u1[1], u0[2]);
            // (U^2 + W^2 - V^2) / pi of the M_n-unit mode
            Ok(0.5 * f0 * (uu * uu + ww * ww - vv * vv))
        })
        .collect()
}

/// The smallest meridian angle of a site, degrees: the pole (or the clamped cut) without a
/// stem; with one, the largest of `asin(r_s / (R - h/2))` (from there on the whole wall
/// section, inner surface to outer, lies outside the stem cylinder `r = r_s`) and the meridian
/// angles of the fillets' tangent points on the spheres ([`hrg_fem::mesh::Fillet`]): the wall
/// there is the shell's, not the stem's or a fillet's.
pub fn shell_start_deg(shape: &Shape) -> f64 {
    let st = &shape.stem;
    if !st.is_present() {
        return shape.pole_angle.to_degrees();
    }
    let a = shape.radius - 0.5 * shape.thickness;
    let b = shape.radius + 0.5 * shape.thickness;
    let fillet = |sphere: f64, rf: f64, outer: bool| {
        (rf > 0.0)
            .then(|| hrg_fem::mesh::Fillet::new(st.radius, sphere, rf, outer))
            .flatten()
            .map_or(0.0, |f| f.theta)
    };
    (st.radius / a)
        .asin()
        .max(fillet(a, st.inner_fillet_radius, false))
        .max(fillet(b, st.outer_fillet_radius, true))
        .to_degrees()
}

/// Each site on the shell's mid-surface: `shell_start_deg < θ <= 90°` with a stem
/// (`θ₀ <= θ <= 90°` without), finite azimuths; the error names `site_theta_deg` (or
/// `site_phi_deg`) and the range.
pub fn check_sites(shape: &Shape, sites: &[TrimSite]) -> Result<(), FemError> {
    let t0 = shell_start_deg(shape);
    let stem = shape.stem.is_present();
    for (i, s) in sites.iter().enumerate() {
        let above = if stem {
            s.theta_deg > t0
        } else {
            s.theta_deg >= t0
        };
        if !(s.theta_deg.is_finite() && above && s.theta_deg <= 90.0) {
            let allowed = if stem {
                format!(
                    "{}° < θ <= 90° (a site on the shell's mid-surface outside the stem and its \
                     fillets)",
                    hrg_model::error::bound(t0)
                )
            } else {
                format!(
                    "{}° <= θ <= 90° (a site on the shell)",
                    hrg_model::error::bound(t0)
                )
            };
            return Err(FemError::Model(hrg_model::ModelError::parameter(
                "site_theta_deg",
                format!(
                    "{} (site {})",
                    hrg_model::resonator::show(s.theta_deg),
                    i + 1
                ),
                allowed,
            )));
        }
        if !s.phi_deg.is_finite() {
            return Err(FemError::Model(hrg_model::ModelError::parameter(
                "site_phi_deg",
                format!("{} (site {})", hrg_model::resonator::show(s.phi_deg), i + 1),
                "a finite azimuth in degrees",
            )));
        }
    }
    Ok(())
}

fn site_error(s: &TrimSite) -> FemError {
    FemError::Model(hrg_model::ModelError::parameter(
        "sites",
        format!("θ = {}°, φ = {}°", s.theta_deg, s.phi_deg),
        "sites on the mid-surface of the meshed body (θ from the pole or cut to 90°)",
    ))
}

fn column(g: f64, n: u32, s: &TrimSite) -> [f64; 2] {
    let a = (2.0 * n as f64 * s.phi_deg).to_radians();
    [-g * a.cos(), -g * a.sin()]
}

/// The first-order plan (module doc, step 1): `(site, mu)` of one or two sites, or `None` when
/// no combination within the bound reaches `-z_0`.
pub fn first_order_plan(
    z0: [f64; 2],
    g: &[f64],
    n: u32,
    sites: &[TrimSite],
    max_kg: f64,
) -> Option<Vec<(usize, f64)>> {
    let cols: Vec<[f64; 2]> = g.iter().zip(sites).map(|(&g, s)| column(g, n, s)).collect();
    let target = [-z0[0], -z0[1]];
    let norm = target[0].hypot(target[1]);
    let mut best: Option<(f64, Vec<(usize, f64)>)> = None;
    let mut offer = |total: f64, plan: Vec<(usize, f64)>| {
        if best.as_ref().is_none_or(|b| total < b.0 * (1.0 - 1e-12)) {
            best = Some((total, plan));
        }
    };
    for (i, c) in cols.iter().enumerate() {
        let cn = c[0].hypot(c[1]);
        if cn == 0.0 {
            continue;
        }
        // alone: the target along the column
        let cross = c[0] * target[1] - c[1] * target[0];
        let mu = (c[0] * target[0] + c[1] * target[1]) / (cn * cn);
        if cross.abs() <= 1e-12 * cn * norm && mu >= 0.0 && mu <= max_kg {
            offer(mu, vec![(i, mu)]);
        }
        for (j, d) in cols.iter().enumerate().skip(i + 1) {
            let det = c[0] * d[1] - c[1] * d[0];
            if det.abs() <= 1e-12 * cn * d[0].hypot(d[1]) {
                continue;
            }
            let a = (target[0] * d[1] - target[1] * d[0]) / det;
            let b = (c[0] * target[1] - c[1] * target[0]) / det;
            if a >= 0.0 && b >= 0.0 && a <= max_kg && b <= max_kg {
                offer(a + b, vec![(i, a), (j, b)]);
            }
        }
    }
    best.map(|b| b.1)
}

/// The plan (module doc): first order, then Newton with the coupled solve on `level` and the
/// harmonic set `set`; `max_kg` bounds each removal.
#[allow(clippy::too_many_arguments)]
pub fn plan(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    sites: &[TrimSite],
    max_kg: f64,
    set: &[u32],
    level: usize,
    sigma: f64,
) -> Result<Option<FemPlan>, FemError> {
    let solve_with = |removals: &[(usize, f64)]| {
        let mut r = req.clone();
        r.point_masses
            .extend(removals.iter().map(|&(i, mu)| PointMass {
                mass_kg: -mu,
                theta_deg: sites[i].theta_deg,
                phi_deg: sites[i].phi_deg,
            }));
        solve(&system(shape, mat, &r, set, level)?, req.n, sigma)
    };
    let before = solve_with(&[])?;
    let z0 = split_vector(&before);
    let g = influence(shape, mat, req, sites, level, sigma)?;
    let Some(first) = first_order_plan(z0, &g, req.n, sites, max_kg) else {
        return Ok(None);
    };
    let mut mu = first.clone();
    let mut residuals = vec![z0[0].hypot(z0[1])];
    let mut after = solve_with(&mu)?;
    loop {
        let z = split_vector(&after);
        let r = z[0].hypot(z[1]);
        let last = *residuals.last().expect("z_0");
        residuals.push(r);
        let done = r <= NEWTON_TOLERANCE * residuals[0]
            || r >= 0.5 * last
            || residuals.len() > MAX_NEWTON_STEPS;
        if done {
            break;
        }
        // the chord step on the chosen sites
        let cols: Vec<[f64; 2]> = mu
            .iter()
            .map(|&(i, _)| column(g[i], req.n, &sites[i]))
            .collect();
        let step: Vec<f64> = if cols.len() == 2 {
            let det = cols[0][0] * cols[1][1] - cols[0][1] * cols[1][0];
            vec![
                -(z[0] * cols[1][1] - z[1] * cols[1][0]) / det,
                -(cols[0][0] * z[1] - cols[0][1] * z[0]) / det,
            ]
        } else {
            let c = cols[0];
            vec![-(c[0] * z[0] + c[1] * z[1]) / (c[0] * c[0] + c[1] * c[1])]
        };
        mu.iter_mut().zip(&step).for_each(|(m, d)| m.1 += d);
        after = solve_with(&mu)?;
    }
    let removals = mu
        .iter()
        .zip(&first)
        .map(|(&(i, kg), &(_, f))| PlannedRemoval {
            site: i,
            at: sites[i],
            mass_kg: kg,
            first_order_kg: f,
        })
        .collect();
    Ok(Some(FemPlan {
        removals,
        before,
        after,
        residuals_hz: residuals,
        influence_hz_per_kg: g,
    }))
}

/// The round trip of a plan (tests): the first-order plan alone would have left a split (the
/// Newton steps mattered: `residuals_hz[1] > 1e-5` of the initial split), and the removals fed
/// back as negative point masses leave below `1e-6` of it, on the plan's mesh `level` and set.
/// Returns that pair.
#[cfg(test)]
pub(crate) fn round_trip(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    p: &FemPlan,
    set: &[u32],
    level: usize,
) -> crate::pair::PairSolution {
    let initial = p.before.split_hz;
    assert!(p.residuals_hz[1] > 1e-5 * initial, "{:?}", p.residuals_hz);
    let mut back = req.clone();
    back.point_masses
        .extend(p.removals.iter().map(|x| x.point_mass()));
    let again = crate::analysis::pair_on(shape, mat, &back, set, level).expect("a pair");
    assert!(
        again.split_hz < 1e-6 * initial,
        "{} of {initial}",
        again.split_hz
    );
    again
}
