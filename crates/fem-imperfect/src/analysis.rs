//! Step 3: the harmonic truncation and the mesh sequence, each with its error estimate.
//!
//! Definition. Truncation ([`truncate`]): with `k_max` the largest non-zero order of the
//! density harmonics, the harmonic sets `H_j = harmonic_set(n, k's, n + j k_max)`,
//! `j = 0, 1, 2, ...` ([`crate::coupled::harmonic_set`]; `H_0` holds `n` and what the
//! harmonics reach below it) are solved in turn on one mesh (the [`TRUNCATION_LEVEL`]-th,
//! one [`crate::level::Level`]: each harmonic assembled and factorised once for all sets). A
//! harmonic `j` coupling steps away enters the pair at order `eps^j` and its eigenvalues at
//! `eps^{2j}`, so the changes `Delta_j` of `f_low`, `f_high`, the split and the axis decay
//! geometrically. The sequence stops when every change is below `1e-2 tolerance` of its scale
//! (`f_0`; the split, or `1e-12 f_0` when it is at round-off; `180°/n`) after at least three
//! sets, or when every change is at the rounding level (below). The result is that of the set
//! `H_{J-1}` before the last (the last one's change measures its error directly); the estimate
//! of what the dropped harmonics would add is `F_s max(Delta_J, rounding)` (`F_s = 2`), which
//! bounds `Delta_J` plus the geometric tail `Delta_J rho / (1 - rho)` when the observed ratio
//! `rho = Delta_J / Delta_{J-1} <= 1/2` (then [`Truncation::is_bound`]; a change at the
//! rounding level counts as converged: `1e-13 f_0` for the frequencies and the split, and for
//! the axis the larger of `1e-13 · 180°/n` and the turn `VECTOR_TOLERANCE / n` rad that the
//! Ritz vectors' own accuracy, [`crate::pair::VECTOR_TOLERANCE`], leaves in it). The tests
//! check it against a set three steps larger, on the truncation level and on the finest mesh
//! of the sequence (the reported result; the dropped harmonics act through the response of
//! their modes, which a finer mesh softens only by those modes' mesh error, inside `F_s`).
//! The truncation level is the coarsest mesh: the dropped harmonics' share is a property of
//! the coupling, resolved there within that mesh's own error (the test on the finest mesh
//! holds it), and the sets are solved where they cost least; that level's pair of the final set
//! is also the mesh sequence's first.
//! A perturbation of order 0 only keeps the set `{n}`: exact.
//!
//! Meshes ([`analyse`]): the final set is solved on the meshes of `hrg-fem`'s levels
//! ([`hrg_fem::refinement::LEVELS`], the family [`hrg_fem::mesh::Density::for_mode`]); from the
//! fifth on, `f_low`, `f_high` (decreasing: conforming elements), the split, the axis and the
//! first-order split are estimated with the checks of [`hrg_fem::refinement::estimate`], until
//! the bounds of the frequencies and the split are below the tolerance (the split's relative
//! to itself, or to `f_0` when below `1e-9 f_0`), or [`MAX_LEVEL`] / [`MAX_UNKNOWNS`] is reached.
//! Each mesh is one [`crate::level::Level`] (its harmonics assembled and factorised on two
//! threads, the unperturbed mode from the preconditioner's factor at the shift of the coarser
//! mesh's `lambda_0`); the truncation level's pair of the final set is the sequence's own on
//! that level (the same computation).
//!
//!
//! A pair degenerate by symmetry ([`symmetry_order`]): when the orders of all the harmonics
//! (density, thickness, Young's modulus; a tilted rim counts as order 1) have the greatest
//! common divisor `g`, and there is no point mass, the body is mapped onto itself by the
//! rotation by `360°/g`. Every coupled model of [`crate::coupled`] keeps that symmetry exactly
//! (its harmonic sets hold the harmonics `m = ±n mod g`, its couplings are exact
//! `phi`-integrals), and when `g` does not divide `2n` the rotation acts on the pair by
//! `e^{±2 pi i n / g}`, two different characters: the pair is a two-dimensional irreducible
//! representation, degenerate on every mesh and every harmonic set (the perturbation module's
//! selection rule, [`crate::perturbation`], to every order). The split is then exactly 0 with
//! zero mesh and truncation errors ([`Verdict::Symmetry`]), and the mesh sequence refines the
//! frequencies only, provided that the computed split is at the rounding level on every mesh
//! (below [`SPLIT_FLOOR`] `f_0`): that is checked on the result, and if it fails the split is
//! estimated as any other.
//!
//! Requirements. The density keeps `w > 0` ([`hrg_model::density::check_positive`]); `n >= 1`.
//!
//! Reference. Roache (1998), ch. 5 (the mesh sequence, as in `hrg-fem`); the truncation of
//! coupled Fourier series: Zienkiewicz & Taylor, vol. 2, §9.4.

use crate::coupled::{Coupled, Region, harmonic_set};
use crate::level::{Carry, Level};
use crate::mapped::MappedImperfections;
use crate::pair::{PairSolution, VECTOR_TOLERANCE, solve};
use hrg_fem::mesh::{Density, Shape, mesh};
use hrg_fem::refinement::{Direction, Extrapolated, LEVELS, MIN_MESHES, Verdict, estimate};
use hrg_fem::solution::reference_omega2;
use hrg_fem::{FemError, Material};
use hrg_model::density::DensityHarmonic;
use hrg_model::point_mass::PointMass;

/// The split's floor, relative to `f_0`: a split below `SPLIT_FLOOR f_0` is judged against
/// that floor (the mesh sequence), and a split that vanishes by symmetry must be below it on
/// every mesh ([`symmetry_order`]; the computed ones are near `1e-14 f_0`).
pub const SPLIT_FLOOR: f64 = 1e-9;
/// The mesh level of the truncation sequence.
pub const TRUNCATION_LEVEL: usize = 1;
/// The largest number of truncation steps.
pub const MAX_TRUNCATION_STEPS: u32 = 12;
/// The finest mesh level of the sequence.
pub const MAX_LEVEL: usize = 14;
/// The largest global order of the coupled system.
pub const MAX_UNKNOWNS: usize = 2_000_000;
/// Changes below this fraction of their scale are rounding (of the Ritz values); the estimate
/// is at least `F_s` times it.
pub const ROUNDING: f64 = 1e-13;
/// The largest top harmonic of the truncation with point masses (the set `0 ..=` it).
pub const MAX_POINT_MASS_HARMONICS: usize = 64;
/// The safety factor of the truncation estimate.
pub const SAFETY_FACTOR: f64 = 2.0;

/// What to compute.
#[derive(Clone, Debug, PartialEq)]
pub struct Request {
    /// Harmonic `n` of the working pair.
    pub n: u32,
    /// The density harmonics.
    pub harmonics: Vec<DensityHarmonic>,
    /// Where they act.
    pub region: Region,
    /// Relative tolerance.
    pub tolerance: f64,
    /// Point masses on the mid-surface ([`crate::point_mass`]).
    pub point_masses: Vec<PointMass>,
    /// Thickness and Young's-modulus harmonics ([`crate::mapped`]).
    pub mapped: MappedImperfections,
}

/// `f_low`, `f_high`, split and axis: values or errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quantities {
    /// `[low, high]`, Hz.
    pub frequencies_hz: [f64; 2],
    /// Split, Hz.
    pub split_hz: f64,
    /// Axis of the low mode, degrees.
    pub low_axis_deg: f64,
}

impl Quantities {
    fn of(p: &PairSolution) -> Quantities {
        Quantities {
            frequencies_hz: p.frequencies_hz,
            split_hz: p.split_hz,
            low_axis_deg: p.low_axis_deg,
        }
    }

    fn change(&self, o: &Quantities, n: u32) -> Quantities {
        let period = 180.0 / n as f64;
        let da = (self.low_axis_deg - o.low_axis_deg).rem_euclid(period);
        Quantities {
            frequencies_hz: [0, 1].map(|i| (self.frequencies_hz[i] - o.frequencies_hz[i]).abs()),
            split_hz: (self.split_hz - o.split_hz).abs(),
            low_axis_deg: da.min(period - da),
        }
    }

    fn list(&self) -> [f64; 4] {
        [
            self.frequencies_hz[0],
            self.frequencies_hz[1],
            self.split_hz,
            self.low_axis_deg,
        ]
    }
}

/// The truncation sequence (module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct Truncation {
    /// The highest harmonic of each set solved.
    pub max_harmonics: Vec<u32>,
    /// The results of each set.
    pub values: Vec<Quantities>,
    /// The final set.
    pub harmonics: Vec<u32>,
    /// Its index in `values` (the set before the last when the sequence settled).
    pub chosen: usize,
    /// The estimate of the error of the final set's results.
    pub error: Quantities,
    /// The observed ratios `Delta_J / Delta_{J-1}` (frequencies, split, axis; `None`: at the
    /// rounding level or fewer than three sets).
    pub ratios: [Option<f64>; 4],
    /// `true` when the estimate is a bound (module doc).
    pub is_bound: bool,
}

/// The coupled system of the set `set` on the mesh of `level`. The error: the sparse analysis
/// of a pattern failed ([`crate::coupled::HarmonicSystem::new`]).
pub fn system(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    set: &[u32],
    level: usize,
) -> Result<Coupled, FemError> {
    let msh = mesh(shape, &Density::for_mode(shape, req.n, level));
    let mut c = Coupled::new(msh, mat, set, &req.harmonics, req.region)?.with_mapped(
        &req.mapped,
        shape,
        &req.harmonics,
        req.region,
    );
    c.point_masses = req
        .point_masses
        .iter()
        .map(|p| {
            crate::point_mass::attach(&c, shape.radius, p)
                .expect("the point masses are on the body (validated)")
        })
        .collect();
    Ok(c)
}

/// The (negative) Lanczos shift of the unperturbed wineglass search, `-omega_ref^2 / 2`.
pub fn sigma(shape: &Shape, mat: &Material) -> f64 {
    -0.5 * reference_omega2(shape, mat)
}

/// Solves the pair for the set `set` on `level`.
pub fn pair_on(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    set: &[u32],
    level: usize,
) -> Result<PairSolution, FemError> {
    solve(
        &system(shape, mat, req, set, level)?,
        req.n,
        sigma(shape, mat),
    )
}

/// The rounding levels of the changes of `f_low`, `f_high`, the split (that of the
/// frequencies it is the difference of) and the axis (module doc).
fn rounding_levels(f0: f64, n: u32) -> [f64; 4] {
    let r = ROUNDING * f0;
    let axis = (ROUNDING * 180.0 / n as f64).max(VECTOR_TOLERANCE.to_degrees() / n as f64);
    [r, r, r, axis]
}

fn scales(p: &PairSolution) -> [f64; 4] {
    let f0 = p.unperturbed_hz;
    [f0, f0, p.split_hz.abs().max(1e-12 * f0), 180.0 / p.n as f64]
}

/// The truncation sequence on `level` (module doc).
pub fn truncate(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    level: usize,
) -> Result<Truncation, FemError> {
    Ok(truncate_sequence(shape, mat, req, level)?.0)
}

/// [`truncate`], and the pair of the final set on `level` with what the level passes on.
fn truncate_sequence(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    level: usize,
) -> Result<(Truncation, PairSolution, Carry), FemError> {
    let orders: Vec<u32> = req
        .harmonics
        .iter()
        .map(|h| h.order)
        .chain(req.mapped.orders())
        .filter(|&k| k > 0)
        .collect();
    let points = !req.point_masses.is_empty();
    let kmax = orders.iter().max().copied().unwrap_or(0);
    if kmax == 0 && !points {
        let lv = Level::new(shape, mat, req, &[req.n], level, sigma(shape, mat), None)?;
        let (p, carry) = lv.into_pair(req)?;
        let t = Truncation {
            max_harmonics: vec![req.n],
            values: vec![Quantities::of(&p)],
            harmonics: vec![req.n],
            chosen: 0,
            error: Quantities {
                frequencies_hz: [0.0; 2],
                split_hz: 0.0,
                low_axis_deg: 0.0,
            },
            ratios: [None; 4],
            is_bound: true,
        };
        return Ok((t, p, carry));
    };
    let mut sets: Vec<Vec<u32>> = Vec::new();
    let mut values: Vec<Quantities> = Vec::new();
    let mut pairs: Vec<PairSolution> = Vec::new();
    let mut changes: Vec<[f64; 4]> = Vec::new();
    let mut settled = false;
    let mut lv: Option<Level> = None;
    // point masses: the doubling sets 0…2^j n from j = 1; harmonics: from the set {n}
    for j in u32::from(points)..=MAX_TRUNCATION_STEPS {
        let set = if points {
            crate::point_mass::harmonic_set(crate::point_mass::top_harmonic(req.n, j))
        } else {
            harmonic_set(req.n, &orders, req.n + j * kmax)
        };
        if points && set.len() > MAX_POINT_MASS_HARMONICS + 1 {
            break;
        }
        if sets.last() == Some(&set) {
            continue;
        }
        let l = match lv.as_mut() {
            Some(l) => {
                l.extend(&set)?;
                l
            }
            None => lv.insert(Level::new(
                shape,
                mat,
                req,
                &set,
                level,
                sigma(shape, mat),
                None,
            )?),
        };
        let p = l.pair(req, &set)?;
        let q = Quantities::of(&p);
        if let Some(prev) = values.last() {
            changes.push(q.change(prev, req.n).list());
        }
        sets.push(set);
        values.push(q);
        let scale = scales(&p);
        let f0 = p.unperturbed_hz;
        pairs.push(p);
        let small = changes.last().is_some_and(|d| {
            d.iter()
                .zip(&scale)
                .all(|(d, s)| *d <= 1e-2 * req.tolerance * s)
        });
        let rounding = changes.last().is_some_and(|d| {
            d.iter()
                .zip(&rounding_levels(f0, req.n))
                .all(|(d, r)| *d <= *r)
        });
        if (values.len() >= 3 && small) || rounding {
            settled = true;
            break;
        }
    }
    let carry = lv.as_ref().expect("a level").carry();
    let p = pairs.last().expect("at least one set solved");
    // the rounding of the split is that of the frequencies it is the difference of
    let levels = rounding_levels(p.unperturbed_hz, req.n);
    let zero = [0.0; 4];
    let last = *changes.last().unwrap_or(&zero);
    let before = if changes.len() >= 2 {
        Some(changes[changes.len() - 2])
    } else {
        None
    };
    let mut ratios = [None; 4];
    // with two sets only, every change must be at the rounding level
    let mut is_bound = true;
    for i in 0..4 {
        let rounding = last[i] <= levels[i];
        if rounding {
            continue;
        }
        let r = before.map(|b| last[i] / b[i]);
        is_bound &= before.is_some();
        ratios[i] = r;
        is_bound &= r.is_some_and(|r| r <= 0.5);
    }
    let e = [0, 1, 2, 3].map(|i| SAFETY_FACTOR * last[i].max(levels[i]));
    // settled: the set before the last, whose error the last change measures directly
    let chosen = if settled {
        sets.len() - 2
    } else {
        sets.len() - 1
    };
    let t = Truncation {
        max_harmonics: sets.iter().map(|s| *s.last().expect("non-empty")).collect(),
        harmonics: sets[chosen].clone(),
        chosen,
        values,
        error: Quantities {
            frequencies_hz: [e[0], e[1]],
            split_hz: e[2],
            low_axis_deg: e[3],
        },
        ratios,
        is_bound,
    };
    Ok((t, pairs.swap_remove(chosen), carry))
}

/// The pairs of the request `base` with its one density harmonic (order `k`, its phase, on
/// its region) at each of the `amplitudes`, on the mesh of `level` with the harmonics reached
/// in `steps` coupling steps from `n` (`harmonic_set(n, [k], n + steps k)`): one [`Level`]
/// (assembly, factors, unperturbed mode) for every amplitude, which enters only `Delta M`. No
/// mesh or truncation estimate: for a figure of the law `split(eps)`, where both are far
/// below what it shows.
pub fn amplitude_sweep(
    shape: &Shape,
    mat: &Material,
    base: &Request,
    amplitudes: &[f64],
    level: usize,
    steps: u32,
) -> Result<Vec<PairSolution>, FemError> {
    let [h] = base.harmonics.as_slice() else {
        return Err(FemError::Model(hrg_model::ModelError::parameter(
            "mass-harmonic",
            format!("{} harmonics", base.harmonics.len()),
            "exactly one density harmonic for a sweep of its amplitude",
        )));
    };
    let set = harmonic_set(base.n, &[h.order], base.n + steps * h.order);
    let request = |amplitude: f64| Request {
        harmonics: vec![DensityHarmonic { amplitude, ..*h }],
        ..base.clone()
    };
    for &a in amplitudes {
        validate(&request(a))?;
    }
    let lv = Level::new(
        shape,
        mat,
        &request(0.0),
        &set,
        level,
        sigma(shape, mat),
        None,
    )?;
    amplitudes
        .iter()
        .map(|&a| lv.pair(&request(a), &set))
        .collect()
}

/// The analysis of an imperfect resonator (module doc).
#[derive(Clone, Debug)]
pub struct ImperfectAnalysis {
    /// The request.
    pub request: Request,
    /// `[low, high]`, Hz, with the mesh error.
    pub frequencies_hz: [Extrapolated; 2],
    /// Split, Hz, with the mesh error.
    pub split_hz: Extrapolated,
    /// The low mode's axis, degrees, with the mesh error.
    pub low_axis_deg: Extrapolated,
    /// First-order split, Hz, with the mesh error.
    pub first_order_split_hz: Extrapolated,
    /// The truncation sequence.
    pub truncation: Truncation,
    /// The meshes: level and pair, coarse to fine.
    pub meshes: Vec<(usize, PairSolution)>,
    /// `true` when the mesh errors of the frequencies and the split are bounds below the
    /// tolerance.
    pub converged: bool,
    /// `Some(g)` when the split vanishes by the body's `g`-fold symmetry (`0`: axisymmetric)
    /// and the computed splits confirmed it ([`symmetry_order`]): then `split_hz` is `0 ± 0`.
    pub symmetry_order: Option<u32>,
}

/// The order `g` of the rotational symmetry of the imperfect body when it keeps the pair
/// degenerate (module doc): `g = gcd` of the orders of the density, thickness and
/// Young's-modulus harmonics (a tilted rim: 1; amplitude-0 harmonics left out), `0` when the
/// body is axisymmetric; `Some(g)` when `g` does not divide `2n` (or `g = 0`), `None` when it
/// does or there is a point mass.
pub fn symmetry_order(req: &Request) -> Option<u32> {
    if !req.point_masses.is_empty() {
        return None;
    }
    let gcd = |mut a: u32, mut b: u32| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let m = &req.mapped;
    let g = req
        .harmonics
        .iter()
        .chain(&m.thickness)
        .chain(&m.youngs_modulus)
        .filter(|h| h.amplitude != 0.0)
        .map(|h| h.order)
        .chain(m.rim_tilt.map(|_| 1))
        .fold(0, gcd);
    // `is_multiple_of(0)` holds only for 0: an axisymmetric body keeps every pair
    (!(2 * req.n).is_multiple_of(g)).then_some(g)
}

/// `true` when the split of every mesh is below [`SPLIT_FLOOR`] of its `f_0`.
fn at_floor(meshes: &[(usize, PairSolution)]) -> bool {
    meshes
        .iter()
        .all(|(_, p)| p.split_hz.abs() <= SPLIT_FLOOR * p.unperturbed_hz)
}

impl ImperfectAnalysis {
    /// The finest mesh's pair.
    pub fn finest(&self) -> &PairSolution {
        &self.meshes.last().expect("at least one mesh").1
    }
}

fn estimates(meshes: &[(usize, PairSolution)]) -> [Extrapolated; 5] {
    let levels: Vec<usize> = meshes.iter().map(|m| m.0).collect();
    let pick = |f: &dyn Fn(&PairSolution) -> f64, d: Direction| {
        let v: Vec<f64> = meshes.iter().map(|m| f(&m.1)).collect();
        estimate(&levels, &v, d)
    };
    [
        pick(&|p| p.frequencies_hz[0], Direction::Decreasing),
        pick(&|p| p.frequencies_hz[1], Direction::Decreasing),
        pick(&|p| p.split_hz, Direction::Monotone),
        axis_estimate(meshes),
        pick(&|p| p.first_order_split_hz, Direction::Monotone),
    ]
}

/// The mesh estimate of the axis: the values unwrapped onto the period nearest the finest
/// mesh's and raised by one period (so that an axis at `0` has the scale of the period, and
/// its rounding is recognised as such), then reduced back to `[0, 180/n)`.
fn axis_estimate(meshes: &[(usize, PairSolution)]) -> Extrapolated {
    let levels: Vec<usize> = meshes.iter().map(|m| m.0).collect();
    let period = 180.0 / meshes[0].1.n as f64;
    let last = meshes.last().expect("a mesh").1.low_axis_deg;
    let v: Vec<f64> = meshes
        .iter()
        .map(|m| {
            let a = m.1.low_axis_deg;
            a + period * ((last - a) / period).round() + period
        })
        .collect();
    let mut e = estimate(&levels, &v, Direction::Monotone);
    let reduce = |x: f64| {
        let y = x.rem_euclid(period);
        if y >= period { 0.0 } else { y + 0.0 }
    };
    e.value = reduce(e.value);
    e.finest = reduce(e.finest);
    e
}

/// Validates the request: the density stays positive, `1e-9 <= tolerance <= 1e-2`, `n >= 1`,
/// each point mass on the mid-surface of the meshed body (the coarsest mesh: every level
/// meshes the same blocks).
pub fn validate_on(shape: &Shape, req: &Request) -> Result<(), FemError> {
    validate(req)?;
    let msh = mesh(shape, &Density::for_mode(shape, req.n.max(1), 1));
    for p in &req.point_masses {
        let th = p.theta_deg.to_radians();
        if !p.mass_kg.is_finite() || crate::point_mass::locate(&msh, shape.radius, th).is_none() {
            return Err(FemError::Model(hrg_model::ModelError::parameter(
                "point_mass",
                format!("{},{},{}", p.mass_kg, p.theta_deg, p.phi_deg),
                "a finite mass at a point of the mid-surface (θ from the pole or cut to 90°)",
            )));
        }
    }
    Ok(())
}

/// Validates the request: the density stays positive, `1e-9 <= tolerance <= 1e-2`, `n >= 1`.
pub fn validate(req: &Request) -> Result<(), FemError> {
    hrg_model::density::check_positive(&req.harmonics).map_err(FemError::Model)?;
    crate::mapped::validate(&req.mapped)?;
    if req.n == 0 {
        return Err(FemError::Model(hrg_model::ModelError::parameter(
            "mode",
            "0".to_string(),
            "mode >= 1 (the working pair)",
        )));
    }
    if !(req.tolerance.is_finite() && (1e-9..=1e-2).contains(&req.tolerance)) {
        return Err(FemError::Model(hrg_model::ModelError::parameter(
            "tolerance",
            format!("{}", req.tolerance),
            "1e-9 <= tolerance <= 1e-2 (relative)",
        )));
    }
    Ok(())
}

/// The truncation, then the mesh sequence of the final set (module doc).
pub fn analyse(
    shape: &Shape,
    mat: &Material,
    req: &Request,
) -> Result<ImperfectAnalysis, FemError> {
    validate_on(shape, req)?;
    crate::mapped::validate_shape(&req.mapped, shape)?;
    let (mut truncation, truncation_pair, truncation_carry) =
        truncate_sequence(shape, mat, req, TRUNCATION_LEVEL)?;
    let symmetry = symmetry_order(req);
    let set = truncation.harmonics.clone();
    let mut meshes: Vec<(usize, PairSolution)> = Vec::new();
    let mut converged = false;
    let mut carry: Option<Carry> = None;
    let mut reuse = Some((truncation_pair, truncation_carry));
    for &level in LEVELS.iter().take_while(|&&l| l <= MAX_LEVEL) {
        let (pair, next) = match reuse.take_if(|_| level == TRUNCATION_LEVEL) {
            // the truncation level's pair of the final set: the same computation
            Some(done) => done,
            None => {
                let lv = Level::new(shape, mat, req, &set, level, sigma(shape, mat), carry)?;
                if lv.unknowns() > MAX_UNKNOWNS && meshes.len() >= 2 {
                    break;
                }
                lv.into_pair(req)?
            }
        };
        carry = Some(next);
        meshes.push((level, pair));
        if meshes.len() >= MIN_MESHES {
            let e = estimates(&meshes);
            let f0 = meshes.last().expect("a mesh").1.unperturbed_hz;
            let split_scale = e[2].value.abs().max(SPLIT_FLOOR * f0);
            let split_ok = (e[2].verdict.is_bound() && e[2].error <= req.tolerance * split_scale)
                || (symmetry.is_some() && at_floor(&meshes));
            let ok = e[0].verdict.is_bound()
                && e[1].verdict.is_bound()
                && e[0].error <= req.tolerance * e[0].value
                && e[1].error <= req.tolerance * e[1].value
                && split_ok;
            if ok {
                converged = true;
                break;
            }
        }
    }
    let [
        f_low,
        f_high,
        mut split_hz,
        low_axis_deg,
        first_order_split_hz,
    ] = estimates(&meshes);
    // the split that vanishes by symmetry, checked on the result (module doc)
    let symmetry = symmetry.filter(|_| at_floor(&meshes));
    if symmetry.is_some() {
        split_hz = Extrapolated {
            value: 0.0,
            error: 0.0,
            order: None,
            verdict: Verdict::Symmetry,
            ..split_hz
        };
        truncation.error.split_hz = 0.0;
    }
    Ok(ImperfectAnalysis {
        symmetry_order: symmetry,
        request: req.clone(),
        frequencies_hz: [f_low, f_high],
        split_hz,
        low_axis_deg,
        first_order_split_hz,
        truncation,
        meshes,
        converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::checks::shell;

    /// The symmetry rule against the selection rule of [`crate::perturbation`] (`k` splits
    /// mode `n` iff `k | 2n`) and the group argument for several orders: `gcd` of the orders,
    /// amplitude-0 harmonics left out, a tilted rim of order 1, a point mass breaking it.
    #[test]
    fn symmetry_order_is_the_gcd_that_does_not_divide_2n() {
        let h = |order: u32, amplitude: f64| DensityHarmonic {
            order,
            amplitude,
            phase_deg: 17.0,
        };
        let req =
            |n: u32, density: Vec<DensityHarmonic>, thickness: Vec<DensityHarmonic>| Request {
                n,
                harmonics: density,
                region: Region::Shell,
                tolerance: 1e-3,
                point_masses: vec![],
                mapped: MappedImperfections {
                    thickness,
                    ..Default::default()
                },
            };
        // a single harmonic: degenerate exactly when k does not divide 2n
        for n in 2..=4u32 {
            for k in 1..=12u32 {
                let want = ((2 * n) % k != 0).then_some(k);
                assert_eq!(symmetry_order(&req(n, vec![h(k, 0.01)], vec![])), want);
            }
        }
        // several orders: their gcd (3 and 6 keep 3-fold symmetry; 3 and 4 none)
        let two = |a: u32, b: u32| req(2, vec![h(a, 0.01)], vec![h(b, 0.001)]);
        assert_eq!(symmetry_order(&two(3, 6)), Some(3));
        assert_eq!(symmetry_order(&two(6, 9)), Some(3));
        assert_eq!(symmetry_order(&two(3, 4)), None);
        assert_eq!(symmetry_order(&two(5, 10)), Some(5));
        // an amplitude-0 harmonic is no imperfection; none at all: axisymmetric
        assert_eq!(
            symmetry_order(&req(2, vec![h(3, 0.01), h(1, 0.0)], vec![])),
            Some(3)
        );
        assert_eq!(symmetry_order(&req(2, vec![], vec![])), Some(0));
        // a tilted rim (order 1) and a point mass break every symmetry
        let mut tilted = req(2, vec![h(3, 0.01)], vec![]);
        tilted.mapped.rim_tilt = Some(crate::tilt::RimTilt {
            angle_deg: 1.0,
            azimuth_deg: 0.0,
        });
        assert_eq!(symmetry_order(&tilted), None);
        let mut with_mass = req(2, vec![h(3, 0.01)], vec![]);
        with_mass.point_masses = vec![PointMass {
            mass_kg: 1e-6,
            theta_deg: 90.0,
            phi_deg: 0.0,
        }];
        assert_eq!(symmetry_order(&with_mass), None);
    }

    /// The truncation estimate bounds the difference to a set three steps larger, and the
    /// sequence converges geometrically (ratios below 1/2), for a large 4th and a 2nd harmonic
    /// together (both couple, the 2nd at second order; amplitudes far beyond perturbation
    /// theory, so that the truncation matters: `1e-4` Hz from the harmonics 10 on).
    #[test]
    fn truncation_estimate_bounds_a_larger_set() {
        let (shape, mat) = shell();
        let req = Request {
            n: 2,
            harmonics: vec![
                DensityHarmonic {
                    order: 4,
                    amplitude: 0.5,
                    phase_deg: 0.0,
                },
                DensityHarmonic {
                    order: 2,
                    amplitude: 0.3,
                    phase_deg: 30.0,
                },
            ],
            region: Region::Shell,
            tolerance: 1e-6,
            point_masses: vec![],
            mapped: Default::default(),
        };
        let t = truncate(&shape, &mat, &req, 1).expect("truncation");
        assert!(t.is_bound, "{t:?}");
        let top = *t.harmonics.last().expect("a set");
        let reference_set = harmonic_set(2, &[4, 2], top + 3 * 4);
        let r = Quantities::of(&pair_on(&shape, &mat, &req, &reference_set, 1).expect("pair"));
        let v = &t.values[t.chosen];
        let d = v.change(&r, 2).list();
        let e = t.error.list();
        for i in 0..4 {
            assert!(
                d[i] <= e[i].max(1e-12 * v.frequencies_hz[0]),
                "{i}: {} > {}",
                d[i],
                e[i]
            );
        }
        // and the truncation did matter on the way (the first set differs)
        assert!(t.values[0].change(v, 2).split_hz > 10.0 * t.error.split_hz);
    }

    /// The truncation estimate, measured on the truncation level, bounds the truncation error
    /// of the reported (finest) mesh: there, the final set against a set three steps larger,
    /// for the large 4th and 2nd harmonics of the test above (where the truncation matters).
    /// The dropped harmonics act through the response of their modes, which a finer mesh
    /// softens only by those modes' mesh error (conforming elements), well inside `F_s = 2`.
    #[test]
    fn truncation_estimate_holds_on_the_finest_mesh() {
        let (shape, mat) = shell();
        let req = Request {
            n: 2,
            harmonics: vec![
                DensityHarmonic {
                    order: 4,
                    amplitude: 0.5,
                    phase_deg: 0.0,
                },
                DensityHarmonic {
                    order: 2,
                    amplitude: 0.3,
                    phase_deg: 30.0,
                },
            ],
            region: Region::Shell,
            tolerance: 1e-3,
            point_masses: Vec::new(),
            mapped: Default::default(),
        };
        let a = analyse(&shape, &mat, &req).expect("analysis");
        let t = &a.truncation;
        assert!(t.is_bound, "{t:?}");
        let level = a.meshes.last().expect("a mesh").0;
        assert!(level > TRUNCATION_LEVEL, "finest level {level}");
        let top = *t.harmonics.last().expect("a set");
        let reference_set = harmonic_set(2, &[4, 2], top + 3 * 4);
        let r = Quantities::of(&pair_on(&shape, &mat, &req, &reference_set, level).expect("pair"));
        let v = Quantities::of(a.finest());
        let d = v.change(&r, 2).list();
        let e = t.error.list();
        for i in 0..4 {
            assert!(d[i] <= e[i], "{i}: {} > {} on level {level}", d[i], e[i]);
        }
        // the truncation matters on the finest mesh too: the set {n} alone is far off
        let alone = Quantities::of(&pair_on(&shape, &mat, &req, &[2], level).expect("pair"));
        assert!(alone.change(&v, 2).split_hz > 100.0 * t.error.split_hz);
    }

    /// The mesh bounds of the frequencies and the split hold against a reference from finer
    /// meshes (Richardson on levels 8, 10, 12), for a 4th harmonic of 2 %.
    #[test]
    fn mesh_bounds_hold_against_finer_meshes() {
        let (shape, mat) = shell();
        let req = Request {
            n: 2,
            harmonics: vec![DensityHarmonic {
                order: 4,
                amplitude: 0.02,
                phase_deg: 0.0,
            }],
            region: Region::Shell,
            tolerance: 1e-4,
            point_masses: vec![],
            mapped: Default::default(),
        };
        let a = analyse(&shape, &mat, &req).expect("analysis");
        assert!(a.converged);
        let levels = [8, 10, 12];
        let fine: Vec<PairSolution> = levels
            .iter()
            .map(|&l| pair_on(&shape, &mat, &req, &a.truncation.harmonics, l).expect("pair"))
            .collect();
        let reference = |f: &dyn Fn(&PairSolution) -> f64| {
            let v: Vec<f64> = fine.iter().map(f).collect();
            hrg_fem::refinement::richardson(&levels, &v).value
        };
        let checks = [
            (a.frequencies_hz[0], reference(&|p| p.frequencies_hz[0])),
            (a.frequencies_hz[1], reference(&|p| p.frequencies_hz[1])),
            (a.split_hz, reference(&|p| p.split_hz)),
        ];
        for (x, r) in checks {
            assert!(x.verdict.is_bound());
            assert!(
                (x.value - r).abs() <= x.error,
                "{} vs {r} ± {}",
                x.value,
                x.error
            );
            assert!(x.error <= req.tolerance * x.value);
        }
    }
}
