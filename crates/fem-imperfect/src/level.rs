//! Step 3a: the work one mesh level shares between its harmonic sets, on two threads.
//!
//! Definition. A [`Level`] holds the mesh of one refinement level, the assembled harmonics
//! ([`crate::coupled::HarmonicSystem`]), the scalar mass of the perturbed region, the
//! unperturbed wineglass mode `(lambda_0, phi_n)` and the factors of the shifted operators
//! `K_m - sigma M_m` of the Davidson preconditioner ([`crate::pair`]). Every harmonic set
//! solved on the level ([`Level::pair`]) uses them: a harmonic is assembled and factorised
//! once per level, however many sets contain it ([`Level::extend`]); the harmonics are
//! assembled and factorised on the threads of [`crate::threads::share`].
//!
//! The unperturbed mode from the preconditioner's own factor. On the first level of a
//! sequence the mode is found as [`crate::pair::wineglass`] does (shift-invert Lanczos below
//! the spectrum, a factor of its own) and the factors follow at
//! `sigma = lambda_0 (1 - SHIFT_OFFSET)`. A finer level ([`Carry`]) factorises at once at
//! `sigma = lambda_0' (1 - SHIFT_OFFSET)` with the coarser level's `lambda_0'` (an upper bound
//! of the finer one, conforming elements; the change between levels is below the offset from
//! the third level on) and takes the mode from harmonic `n`'s factor: by Sylvester's law of
//! inertia its number of negative pivots is the number of eigenvalues of harmonic `n` below
//! `sigma`; when it is zero (as on the coarser level: the wineglass mode the lowest of its
//! harmonic), shift-invert Lanczos with that factor ([`hrg_fem::eigen::Lanczos`], eigenvalues
//! nearest above `sigma` first) gives the lowest mode of harmonic `n` in a few steps, and if it
//! passes [`hrg_fem::wineglass::is_wineglass`] it is the mode [`crate::pair::wineglass`] would
//! find. Its eigenvalue is the same strain-energy Rayleigh quotient. If `lambda_0 - sigma` is
//! not within `[SHIFT_OFFSET / 4, 4 SHIFT_OFFSET] lambda_0` the factors are made again at
//! `lambda_0 (1 - SHIFT_OFFSET)`; if any check fails, the first level's route is taken. The
//! shift changes only how fast the Davidson iteration converges, not what to.
//!
//! Requirements. The sets contain `n`.
//!
//! Reference. Bathe, *Finite element procedures* (1996), §11.4.3 (the Sturm sequence check);
//! Ericsson & Ruhe, Math. Comp. 35 (1980) (shift-invert Lanczos near the wanted eigenvalue).

use crate::analysis::Request;
use crate::coupled::{Coupled, HarmonicSystem, region_mass};
use crate::pair::{
    PairSolution, SHIFT_OFFSET, normalised_mode, shifted_factor, solve_with, wineglass_of,
};
use crate::threads::share;
use hrg_fem::eigen::Lanczos;
use hrg_fem::mesh::{Density, Mesh, Shape, mesh};
use hrg_fem::skyline::Factor;
use hrg_fem::sparse::Patterns;
use hrg_fem::wineglass::{is_wineglass, mid_surface};
use hrg_fem::{FemError, Material};

/// What a level passes to the next, finer one: its unperturbed eigenvalue (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Carry {
    /// `lambda_0` of the coarser level.
    pub lambda0: f64,
}

/// One level's shared work (module doc).
pub struct Level {
    /// The refinement level.
    pub level: usize,
    /// The mesh.
    pub mesh: Mesh,
    /// The assembled harmonics, ascending `m`.
    pub systems: Vec<HarmonicSystem>,
    /// The factors of `K_m - shift M_m`, in the order of `systems`.
    pub factors: Vec<Factor>,
    /// The scalar mass of the perturbed region ([`region_mass`]).
    pub region_mass: Vec<Vec<(usize, f64)>>,
    /// `lambda_0`.
    pub lambda0: f64,
    /// `phi_n`, `M_n`-unit.
    pub phi: Vec<f64>,
    /// The shift of the factors.
    pub shift: f64,
    /// `true` when the mode came from the preconditioner's factor (module doc).
    pub mode_from_factor: bool,
    /// The analysed sparse patterns of the harmonics' unknowns, shared by the harmonics
    /// with the same axis conditions ([`hrg_fem::sparse::Patterns`]).
    patterns: Patterns,
    material: Material,
    n: u32,
    /// The body (the mid-surface radius of the point masses, the thickness maps).
    shape: Shape,
}

/// One job of a level's set-up: a harmonic, or the region's mass.
enum Built {
    Harmonic(Box<Harmonic>),
    Region(RegionMass),
}

/// The scalar mass of the perturbed region, row by row ([`region_mass`]).
type RegionMass = Vec<Vec<(usize, f64)>>;

/// A harmonic with its factor at the shift and (for harmonic `n` when asked) the mode from
/// that factor ([`mode_from`]).
type Harmonic = (HarmonicSystem, Option<Factor>, Option<(f64, Vec<f64>)>);

/// Assembles and (with a shift) factorises the harmonics `ms`, and with `region` the
/// region's mass, on the threads; with `mode_of = Some(n)` the job of harmonic `n` also takes
/// the mode from its factor ([`mode_from`]), while the other thread goes on.
fn assemble_all(
    mesh: &Mesh,
    mat: &Material,
    ms: &[u32],
    shift: Option<f64>,
    region: Option<crate::coupled::Region>,
    mode_of: Option<u32>,
    patterns: &Patterns,
) -> Result<(Vec<Harmonic>, RegionMass), FemError> {
    let mut jobs: Vec<Option<u32>> = ms.iter().map(|&m| Some(m)).collect();
    if region.is_some() {
        jobs.push(None);
    }
    let done = share(jobs, |job| -> Result<Built, FemError> {
        Ok(match (job, region) {
            (Some(m), _) => {
                let h = HarmonicSystem::new(mesh, m, mat, patterns)?;
                let f = shift.map(|s| shifted_factor(&h, s)).transpose()?;
                let mode = match (&f, shift) {
                    (Some(f), Some(s)) if mode_of == Some(m) => mode_from(mesh, mat, &h, f, s),
                    _ => None,
                };
                Built::Harmonic(Box::new((h, f, mode)))
            }
            (None, Some(r)) => Built::Region(region_mass(mesh, mat, r, hrg_fem::solution::GAUSS)),
            (None, None) => Built::Region(Vec::new()),
        })
    });
    let mut systems = Vec::new();
    let mut mass = Vec::new();
    for b in done {
        match b? {
            Built::Harmonic(b) => systems.push(*b),
            Built::Region(r) => mass = r,
        }
    }
    Ok((systems, mass))
}

/// The lowest mode of harmonic `h` from its factor at `sigma`, when the checks of the module
/// doc pass (no eigenvalue below `sigma`; the mode nearest above it is a wineglass mode).
fn mode_from(
    mesh: &Mesh,
    mat: &Material,
    h: &HarmonicSystem,
    factor: &Factor,
    sigma: f64,
) -> Option<(f64, Vec<f64>)> {
    if factor.negative_pivots() != 0 {
        return None;
    }
    let eig = Lanczos::new(&h.mass)
        .run(factor, &h.mass, 1, 1, sigma)
        .ok()?;
    let x = eig.vectors.first()?;
    if !(eig.values[0] > sigma && is_wineglass(&mid_surface(mesh, &h.dofs, x, 4))) {
        return None;
    }
    Some(normalised_mode(mesh, mat, h, x))
}

impl Level {
    /// The level `level` with the harmonics `set` (module doc); `lanczos_sigma` is the
    /// negative shift of the first level's route, `carry` what the coarser level passed on.
    pub fn new(
        shape: &Shape,
        mat: &Material,
        req: &Request,
        set: &[u32],
        level: usize,
        lanczos_sigma: f64,
        carry: Option<Carry>,
    ) -> Result<Level, FemError> {
        let n = req.n;
        let msh = mesh(shape, &Density::for_mode(shape, n, level));
        // harmonic n first: its factor gives the mode
        let mut ms: Vec<u32> = vec![n];
        ms.extend(set.iter().copied().filter(|&m| m != n));
        let predicted = carry.map(|c| c.lambda0 * (1.0 - SHIFT_OFFSET));
        let patterns = Patterns::new();
        let (mut built, region) = assemble_all(
            &msh,
            mat,
            &ms,
            predicted,
            Some(req.region),
            Some(n),
            &patterns,
        )?;
        built.sort_by_key(|(h, _, _)| h.m);
        let mut mode = None;
        let mut systems = Vec::with_capacity(built.len());
        let mut factors = Vec::with_capacity(built.len());
        for (h, f, m) in built {
            systems.push(h);
            factors.push(f);
            mode = mode.or(m);
        }
        let mut lv = Level {
            level,
            mesh: msh,
            systems,
            factors: Vec::new(),
            region_mass: region,
            lambda0: 0.0,
            phi: Vec::new(),
            shift: 0.0,
            mode_from_factor: false,
            patterns,
            material: *mat,
            n,
            shape: *shape,
        };
        let ni = lv.index(n).expect("n in the set");
        if let Some(sigma) = predicted {
            let factors: Vec<Factor> = factors.into_iter().flatten().collect();
            if let Some((lambda0, phi)) = mode {
                lv.lambda0 = lambda0;
                lv.phi = phi;
                lv.mode_from_factor = true;
                let offset = (lambda0 - sigma) / lambda0;
                if (0.25 * SHIFT_OFFSET..=4.0 * SHIFT_OFFSET).contains(&offset) {
                    lv.factors = factors;
                    lv.shift = sigma;
                    return Ok(lv);
                }
                drop(factors);
                lv.refactor(lambda0 * (1.0 - SHIFT_OFFSET))?;
                return Ok(lv);
            }
        }
        let (lambda0, phi) = wineglass_of(&lv.mesh, mat, &lv.systems[ni], lanczos_sigma)?;
        lv.lambda0 = lambda0;
        lv.phi = phi;
        lv.refactor(lambda0 * (1.0 - SHIFT_OFFSET))?;
        Ok(lv)
    }

    /// The position of harmonic `m` in `systems`.
    fn index(&self, m: u32) -> Option<usize> {
        self.systems.iter().position(|h| h.m == m)
    }

    /// All factors again at `shift`, on the threads.
    fn refactor(&mut self, shift: f64) -> Result<(), FemError> {
        self.factors = share(self.systems.iter().collect(), |h| shifted_factor(h, shift))
            .into_iter()
            .collect::<Result<Vec<Factor>, FemError>>()?;
        self.shift = shift;
        Ok(())
    }

    /// Assembles and factorises the harmonics of `set` the level does not have yet.
    pub fn extend(&mut self, set: &[u32]) -> Result<(), FemError> {
        let missing: Vec<u32> = set
            .iter()
            .copied()
            .filter(|&m| self.index(m).is_none())
            .collect();
        if missing.is_empty() {
            return Ok(());
        }
        let (built, _) = assemble_all(
            &self.mesh,
            &self.material,
            &missing,
            Some(self.shift),
            None,
            None,
            &self.patterns,
        )?;
        for (h, f, _) in built {
            self.systems.push(h);
            self.factors.push(f.expect("factorised at the shift"));
        }
        let mut order: Vec<usize> = (0..self.systems.len()).collect();
        order.sort_by_key(|&i| self.systems[i].m);
        let mut systems: Vec<Option<HarmonicSystem>> = self.systems.drain(..).map(Some).collect();
        let mut factors: Vec<Option<Factor>> = self.factors.drain(..).map(Some).collect();
        for i in order {
            self.systems.push(systems[i].take().expect("each once"));
            self.factors.push(factors[i].take().expect("each once"));
        }
        Ok(())
    }

    /// The coupled system of the harmonics `set` (all present, [`Level::extend`]).
    pub fn coupled(&self, req: &Request, set: &[u32]) -> Coupled {
        let systems: Vec<HarmonicSystem> = set
            .iter()
            .map(|&m| self.systems[self.index(m).expect("extended")].clone())
            .collect();
        let c = Coupled::from_systems(
            self.mesh.clone(),
            &self.material,
            systems,
            &req.harmonics,
            self.region_mass.clone(),
        );
        with_imperfections(c, &self.shape, req)
    }

    /// The pair of the harmonics `set` on this level ([`crate::pair::solve_with`]).
    pub fn pair(&self, req: &Request, set: &[u32]) -> Result<PairSolution, FemError> {
        let c = self.coupled(req, set);
        let factors: Vec<&Factor> = set
            .iter()
            .map(|&m| &self.factors[self.index(m).expect("extended")])
            .collect();
        solve_with(&c, self.n, self.lambda0, &self.phi, &factors)
    }

    /// The pair of all the level's harmonics, without copying them (the level's last use).
    pub fn into_pair(self, req: &Request) -> Result<(PairSolution, Carry), FemError> {
        let carry = Carry {
            lambda0: self.lambda0,
        };
        let c = Coupled::from_systems(
            self.mesh,
            &self.material,
            self.systems,
            &req.harmonics,
            self.region_mass,
        );
        let c = with_imperfections(c, &self.shape, req);
        let factors: Vec<&Factor> = self.factors.iter().collect();
        Ok((
            solve_with(&c, self.n, self.lambda0, &self.phi, &factors)?,
            carry,
        ))
    }

    /// The order of the coupled system of all the level's harmonics (two blocks per `m > 0`).
    pub fn unknowns(&self) -> usize {
        self.systems
            .iter()
            .map(|h| h.dofs.count * if h.m == 0 { 1 } else { 2 })
            .sum()
    }

    /// What this level passes to the next.
    pub fn carry(&self) -> Carry {
        Carry {
            lambda0: self.lambda0,
        }
    }
}

/// `c` with the request's thickness and Young's-modulus harmonics ([`crate::mapped`]) and its
/// point masses attached ([`crate::point_mass::attach`]: a rank-3 part of `Delta M` each).
fn with_imperfections(c: Coupled, shape: &Shape, req: &Request) -> Coupled {
    let mut c = c.with_mapped(&req.mapped, shape, &req.harmonics, req.region);
    let radius = shape.radius;
    c.point_masses = req
        .point_masses
        .iter()
        .map(|p| {
            crate::point_mass::attach(&c, radius, p)
                .expect("the point masses are on the body (validated)")
        })
        .collect();
    c
}
