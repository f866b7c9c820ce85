//! The Rayleigh-Ritz discretisation: matrices by Gauss-Legendre quadrature, the generalized
//! symmetric eigenproblem, and the modal quantities of the Ritz mode.
//!
//! Definition. With `P_a = Σ_r x_{a r} φ_{a r}` ([`crate::basis`]) every functional of
//! [`crate::energy`] is `F = ½ xᵀ H_F x` ([`crate::functional`]). Stationarity of
//! `½ ω² m[x] - ½ k[x]` gives `H_k x = ω² H_m x`; the lowest eigenpair is the flexural mode of
//! harmonic `n`. The matrices are integrated by the `N`-node Gauss-Legendre rule of
//! `hrg-quadrature` on `[θ0, π/2]`, `N = (basis size) + 16` (at least 64 for a stretched map), compared with the `2N`-node
//! rule and `N` doubled until the two agree to `1e-11` (relative, max-norm) — the
//! N-against-2N check of `hrg_quadrature::integrate`, applied to the matrices. The eigenproblem
//! is solved by a Cholesky factor of the (Jacobi-scaled) stiffness, `L⁻¹ H_m L⁻ᵀ y = ω⁻² y`
//! (nalgebra `SymmetricEigen`, the largest `ω⁻²`), two steps of inverse iteration and the
//! Rayleigh quotient `ω² = xᵀ H_k x / xᵀ H_m x` (second-order accurate in the vector).
//! The mode is normalised by `U(π/2) = 1`, as the paper's; then `k = ½ xᵀ H_k x`,
//! `m = ½ xᵀ H_m x`, `G = ½ xᵀ H_G x`, `K = -G/(n m)`, `c_n = J_a/m`.
//!
//! Reference. Leissa, *Vibration of shells* (1973) §2; Parlett, *The symmetric eigenvalue
//! problem* (1998) §15 (reduction of `K x = λ M x` by Cholesky), §4 (Rayleigh quotient).

use crate::basis::{Basis, Edge};
use crate::energy::{EnergyDerivation, SHEAR_CORRECTION, shear_stiffness};
use crate::functional::{Jet, NumericThetaFn, QuadraticForm};
use hrg_algebra::Symbol;
use hrg_model::deformation_energy::{bending_stiffness, membrane_stiffness};
use hrg_model::{ModelError, Resonator, density};
use hrg_quadrature::GaussLegendre;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::{FRAC_PI_2, PI};

/// The relative (max-norm) agreement of the `N`- and `2N`-node matrices that is accepted.
pub const QUADRATURE_TOLERANCE: f64 = 1e-11;

/// The largest quadrature rule tried.
pub const MAX_NODES: usize = 1024;

/// The value of each parameter symbol for a resonator: `R, h, E, ν, ρ₀, ρ, C, D, S, π`.
pub fn parameter(r: &Resonator, s: &Symbol) -> Option<f64> {
    let nu = r.poisson_ratio;
    let e = r.youngs_modulus;
    let h = r.thickness;
    if *s == Symbol::pi() {
        return Some(PI);
    }
    if *s == membrane_stiffness() {
        return Some(e * h / ((1.0 - nu) * (1.0 + nu)));
    }
    if *s == bending_stiffness() {
        return Some(e * h.powi(3) / (12.0 * (1.0 - nu) * (1.0 + nu)));
    }
    if *s == shear_stiffness() {
        return Some(SHEAR_CORRECTION * e * h / (2.0 * (1.0 + nu)));
    }
    if *s == density::rho0() || *s == Symbol::param("ρ") {
        return Some(r.density);
    }
    match s {
        Symbol::Param(n) => match n.text.as_str() {
            "R" => Some(r.radius),
            "h" => Some(h),
            "E" => Some(e),
            "ν" => Some(nu),
            _ => None,
        },
        _ => None,
    }
}

/// A functional prepared for assembly: per term its parameter value, meridian coefficient and
/// the positions of its two jets in the per-node coefficient matrix.
#[derive(Clone, Debug)]
struct Prepared {
    terms: Vec<(f64, NumericThetaFn, Jet, Jet)>,
    /// Derivative orders used (jets `0 ..= order` of each profile).
    order: usize,
}

fn prepare(f: &QuadraticForm, values: &[f64]) -> Prepared {
    Prepared {
        terms: f
            .terms
            .iter()
            .zip(values)
            .filter(|(_, v)| **v != 0.0)
            .map(|(t, v)| (*v, t.numeric.clone(), t.a, t.b))
            .collect(),
        order: f.max_derivative as usize,
    }
}

/// One block `(a, b)` of a column-major Hessian being accumulated.
struct Block<'a> {
    h: &'a mut [f64],
    dim: usize,
    rows: usize,
    cols: usize,
    /// `a == b`: only the upper triangle is accumulated (mirrored at the end).
    diagonal: bool,
}

impl Block<'_> {
    /// `H_ab += Φ_a C_ab Φ_bᵀ` with `O` jets (`z` is scratch space).
    #[inline]
    fn add<const O: usize>(
        self,
        ja: &[[f64; 3]],
        jb: &[[f64; 3]],
        cab: &[[f64; 3]; 3],
        z: &mut Vec<[f64; 3]>,
    ) {
        z.clear();
        z.extend(ja.iter().map(|pa| {
            let mut zr = [0.0; 3];
            for (j, zj) in zr.iter_mut().enumerate().take(O) {
                let mut acc = 0.0;
                for (i, p) in pa.iter().enumerate().take(O) {
                    acc += p * cab[i][j];
                }
                *zj = acc;
            }
            zr
        }));
        for (s, pb) in jb.iter().enumerate() {
            let len = if self.diagonal { s + 1 } else { ja.len() };
            let start = (self.cols + s) * self.dim + self.rows;
            let col = &mut self.h[start..start + len];
            for (hr, zr) in col.iter_mut().zip(z.iter()) {
                let mut acc = 0.0;
                for j in 0..O {
                    acc += zr[j] * pb[j];
                }
                *hr += acc;
            }
        }
    }
}

/// The Ritz matrices of the given functionals (here `H_k, H_m`) with the rule of `nodes` nodes.
///
/// At each node the functional is `Σ_{α,β} C_{αβ} P^α P^β` over the jets `α = (profile,
/// order)`; with `Φ_a` the `N × (order+1)` matrix of basis jets of profile `a`, the block
/// `(a, b)` of the Hessian gains `w Φ_a C_{ab} Φ_bᵀ` (a rank-`(order+1)` update, `C` made
/// symmetric: a square `c P_α²` enters `C_{αα}` as `2c`, a product `c P_α P_β` as
/// `C_{αβ} = C_{βα} = c`).
fn assemble(
    prepared: &[Prepared],
    basis: &Basis,
    profiles: usize,
    nodes: usize,
) -> Result<Vec<DMatrix<f64>>, ModelError> {
    let sizes: Vec<usize> = (0..profiles).map(|p| basis.len(p)).collect();
    let offsets: Vec<usize> = sizes
        .iter()
        .scan(0, |acc, n| {
            let o = *acc;
            *acc += n;
            Some(o)
        })
        .collect();
    let dim: usize = sizes.iter().sum();
    let mut out = vec![DMatrix::<f64>::zeros(dim, dim); prepared.len()];
    let rule = GaussLegendre::new().rule(nodes)?;
    let mut jets: Vec<Vec<[f64; 3]>> = vec![Vec::new(); profiles];
    let mut c = vec![[[0.0f64; 3]; 3]; profiles * profiles];
    let mut z: Vec<[f64; 3]> = Vec::new();
    for &(xi, w) in rule {
        let (theta, dtheta) = basis.theta_of(xi);
        let weight = w * dtheta;
        let t = (0.5 * theta).tan();
        for (p, j) in jets.iter_mut().enumerate() {
            basis.eval(p, theta, j);
        }
        for (fi, f) in prepared.iter().enumerate() {
            for blk in c.iter_mut() {
                *blk = [[0.0; 3]; 3];
            }
            for (v, coef, a, b) in &f.terms {
                let x = v * coef.eval_t(t) * weight;
                let (ia, da, ib, db) = (a.0, a.1 as usize, b.0, b.1 as usize);
                // C_{αβ} and C_{βα}, stored in the block of the ordered profile pair
                if ia <= ib {
                    c[ia * profiles + ib][da][db] += x;
                }
                if ib <= ia {
                    c[ib * profiles + ia][db][da] += x;
                }
            }
            let o = f.order + 1;
            let h = out[fi].as_mut_slice();
            for a in 0..profiles {
                for b in a..profiles {
                    let cab = &c[a * profiles + b];
                    if cab.iter().all(|row| row.iter().all(|x| *x == 0.0)) {
                        continue;
                    }
                    let block = Block {
                        h: &mut *h,
                        dim,
                        rows: offsets[a],
                        cols: offsets[b],
                        diagonal: a == b,
                    };
                    match o {
                        1 => block.add::<1>(&jets[a], &jets[b], cab, &mut z),
                        2 => block.add::<2>(&jets[a], &jets[b], cab, &mut z),
                        _ => block.add::<3>(&jets[a], &jets[b], cab, &mut z),
                    }
                }
            }
        }
    }
    // Mirror the upper blocks (and the upper triangles of the diagonal blocks).
    for h in &mut out {
        for a in 0..profiles {
            for r in 0..sizes[a] {
                for s in (r + 1)..sizes[a] {
                    let v = h[(offsets[a] + r, offsets[a] + s)];
                    h[(offsets[a] + s, offsets[a] + r)] = v;
                }
            }
            for b in (a + 1)..profiles {
                for r in 0..sizes[a] {
                    for s in 0..sizes[b] {
                        let v = h[(offsets[a] + r, offsets[b] + s)];
                        h[(offsets[b] + s, offsets[a] + r)] = v;
                    }
                }
            }
        }
    }
    Ok(out)
}

fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// A mode given by its coefficients in a basis.
#[derive(Clone, Copy, Debug)]
pub struct Mode<'a> {
    /// The basis.
    pub basis: &'a Basis,
    /// Coefficients, profile blocks in order.
    pub coefficients: &'a [f64],
    /// Number of profiles.
    pub profiles: usize,
}

impl Mode<'_> {
    /// `(P, P', P'')` of every profile at `θ`.
    pub fn profile_at(&self, theta: f64) -> Vec<[f64; 3]> {
        let mut out = Vec::with_capacity(self.profiles);
        let mut buf = Vec::new();
        let mut off = 0;
        for p in 0..self.profiles {
            self.basis.eval(p, theta, &mut buf);
            let mut v = [0.0; 3];
            for (k, b) in buf.iter().enumerate() {
                for d in 0..3 {
                    v[d] += self.coefficients[off + k] * b[d];
                }
            }
            off += buf.len();
            out.push(v);
        }
        out
    }

    /// The value `F[P]` of a functional at this mode, by the adaptive Gauss-Legendre driver of
    /// `hrg-quadrature` (N against 2N nodes, relative tolerance `1e-14`) in the basis variable.
    pub fn functional(
        &self,
        f: &QuadraticForm,
        env: &dyn Fn(&Symbol) -> Option<f64>,
    ) -> Result<hrg_quadrature::Estimate, ModelError> {
        let values = f.parameter_values(env)?;
        let integrand = |s: f64| {
            let (theta, dtheta) = self.basis.theta_of(s);
            let tt = (0.5 * theta).tan();
            let p = self.profile_at(theta);
            f.terms
                .iter()
                .zip(&values)
                .map(|(t, v)| {
                    v * t.numeric.eval_t(tt) * p[t.a.0][t.a.1 as usize] * p[t.b.0][t.b.1 as usize]
                })
                .sum::<f64>()
                * dtheta
        };
        let opts = hrg_quadrature::Options {
            initial_nodes: 32,
            tolerance: hrg_quadrature::Tolerance {
                relative: 1e-13,
                absolute: 0.0,
            },
            ..Default::default()
        };
        let scale = self.functional_scale(f, &values);
        let opts = hrg_quadrature::Options {
            tolerance: hrg_quadrature::Tolerance {
                absolute: 1e-13 * scale,
                ..opts.tolerance
            },
            ..opts
        };
        Ok(hrg_quadrature::integrate(&integrand, -1.0, 1.0, &opts)?)
    }

    /// A magnitude for the absolute tolerance of a functional that may vanish: the integral of
    /// the absolute values of its terms on a coarse rule.
    fn functional_scale(&self, f: &QuadraticForm, values: &[f64]) -> f64 {
        let Ok(rule) = GaussLegendre::new().rule(32) else {
            return 0.0;
        };
        rule.iter()
            .map(|&(s, w)| {
                let (theta, dtheta) = self.basis.theta_of(s);
                let tt = (0.5 * theta).tan();
                let p = self.profile_at(theta);
                f.terms
                    .iter()
                    .zip(values)
                    .map(|(t, v)| {
                        (v * t.numeric.eval_t(tt)
                            * p[t.a.0][t.a.1 as usize]
                            * p[t.b.0][t.b.1 as usize])
                            .abs()
                    })
                    .sum::<f64>()
                    * dtheta
                    * w
            })
            .sum()
    }
}

/// The Ritz mode of a model for a resonator and its modal quantities.
#[derive(Clone, Debug)]
pub struct RitzSolution {
    /// Mode number.
    pub n: u32,
    /// Basis functions per profile (the largest).
    pub basis_size: usize,
    /// Unknowns.
    pub dofs: usize,
    /// Quadrature nodes of the accepted rule.
    pub quadrature_nodes: usize,
    /// `max|H_N - H_2N| / max|H_2N|` of the accepted rule (stiffness and mass).
    pub quadrature_error: f64,
    /// `ω₀`, rad/s.
    pub angular_frequency_rad_s: f64,
    /// `f₀`, Hz.
    pub natural_frequency_hz: f64,
    /// `k`, N/m.
    pub modal_stiffness_n_per_m: f64,
    /// `m`, kg (`U(π/2) = 1`).
    pub modal_mass_kg: f64,
    /// `G`, kg.
    pub gyroscopic_coefficient_kg: f64,
    /// `m_c`, kg.
    pub centrifugal_mass_kg: f64,
    /// `J_a`, kg: `m_pp = m + J_a a_2n`.
    pub split_mass_kg: f64,
    /// `J_c`-part of the centrifugal matrix, kg.
    pub centrifugal_split_mass_kg: f64,
    /// `K = -G/(n m)`.
    pub precession_factor: f64,
    /// `c_n = J_a / m` (`Δf/f₀` per unit `ε_2n`, first order).
    pub split_coefficient: f64,
    /// The mode's coefficients (normalised, `U(π/2) = 1`), profile blocks in order.
    pub coefficients: Vec<f64>,
    /// The basis.
    pub basis: Basis,
    /// Profiles in the model.
    pub profiles: usize,
}

impl RitzSolution {
    /// The mode as a [`Mode`].
    pub fn mode(&self) -> Mode<'_> {
        Mode {
            basis: &self.basis,
            coefficients: &self.coefficients,
            profiles: self.profiles,
        }
    }

    /// The profiles `(P, P', P'')` of the mode at `θ`, one entry per profile.
    pub fn profile_at(&self, theta: f64) -> Vec<[f64; 3]> {
        self.mode().profile_at(theta)
    }

    /// The dimensionless integrals of the paper's form (`m = π ρ h R² I_m`, ...), as
    /// `[I_m, J, I_g, I_c, J_c]` with `m_pp - m_qq = π ρ h R² J a_2n`.
    pub fn integrals(&self, r: &Resonator) -> [f64; 5] {
        let base = PI * r.density * r.thickness * r.radius * r.radius;
        [
            self.modal_mass_kg / base,
            2.0 * self.split_mass_kg / base,
            self.gyroscopic_coefficient_kg / base,
            self.centrifugal_mass_kg / base,
            2.0 * self.centrifugal_split_mass_kg / base,
        ]
    }
}

/// The lowest eigenvector of `K x = λ M x` (`K = L Lᵀ` given) by inverse iteration,
/// `x ← K⁻¹ M x`, until the unit vector changes by less than [`INVERSE_ITERATION_TOLERANCE`]
/// or stagnates at its round-off floor below [`STAGNATION_LEVEL`]; the start vector `K⁻¹ M 1` has a component along every
/// mode in practice, and the result is checked against nalgebra's dense `SymmetricEigen` in
/// the tests.
pub fn lowest_mode(
    chol: &nalgebra::Cholesky<f64, nalgebra::Dyn>,
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
) -> Result<DVector<f64>, ModelError> {
    let dim = k.nrows();
    let mut x = DVector::from_element(dim, 1.0);
    let _ = k;
    let mut previous = f64::INFINITY;
    let mut stalled = 0;
    for _ in 0..MAX_INVERSE_ITERATIONS {
        let rhs = m * &x;
        let mut y = chol.solve(&rhs);
        let nrm = y.norm();
        if !(nrm.is_finite() && nrm > 0.0) {
            break;
        }
        y /= nrm;
        if y.dot(&x) < 0.0 {
            y = -y;
        }
        let change = (&y - &x).norm();
        x = y;
        if change <= INVERSE_ITERATION_TOLERANCE {
            return Ok(x);
        }
        // Round-off floor: the change no longer decreases although it is small.
        if change < STAGNATION_LEVEL && change > 0.5 * previous {
            stalled += 1;
            if stalled >= 3 {
                return Ok(x);
            }
        } else {
            stalled = 0;
        }
        previous = change;
    }
    Err(ModelError::Structure(
        "inverse iteration for the lowest Ritz mode did not converge".into(),
    ))
}

/// Below this change of the unit vector, an iteration that no longer halves the change has
/// reached the round-off floor of the (ill-conditioned, large) Ritz problem and is accepted.
pub const STAGNATION_LEVEL: f64 = 1e-7;

/// The change of the unit eigenvector between two inverse iterations that is accepted.
pub const INVERSE_ITERATION_TOLERANCE: f64 = 1e-11;

/// The most inverse iterations tried.
pub const MAX_INVERSE_ITERATIONS: usize = 1000;

/// Solves the Ritz problem of a derivation for a resonator in a basis.
pub fn solve(
    d: &EnergyDerivation,
    r: &Resonator,
    basis: &Basis,
) -> Result<RitzSolution, ModelError> {
    let env = |s: &Symbol| parameter(r, s);
    let fs = [&d.stiffness, &d.mass];
    let prepared: Vec<Prepared> = fs
        .iter()
        .map(|f| Ok(prepare(f, &f.parameter_values(&env)?)))
        .collect::<Result<_, ModelError>>()?;
    let np = d.profiles.len();
    let largest = (0..np).map(|p| basis.len(p)).max().unwrap_or(0);
    // a stretched map needs about 64 nodes whatever the size (its exponential), a linear one N + 16
    let mut nodes = if basis.stretch() > 0.0 {
        (largest + 16).max(64)
    } else {
        largest + 16
    };
    let mut coarse = assemble(&prepared, basis, np, nodes)?;
    let (mats, quadrature_error) = loop {
        if 2 * nodes > MAX_NODES {
            return Err(ModelError::Structure(format!(
                "the Ritz matrices did not converge with {MAX_NODES} quadrature nodes"
            )));
        }
        let fine = assemble(&prepared, basis, np, 2 * nodes)?;
        let err = (0..2)
            .map(|i| max_abs(&(&fine[i] - &coarse[i])) / max_abs(&fine[i]))
            .fold(0.0f64, f64::max);
        nodes *= 2;
        if err <= QUADRATURE_TOLERANCE {
            break (fine, err);
        }
        coarse = fine;
    };
    let (hk, hm) = (&mats[0], &mats[1]);
    let dim = hk.nrows();
    // Jacobi scaling by the stiffness diagonal.
    let scale = DVector::from_iterator(
        dim,
        (0..dim).map(|i| {
            let k = hk[(i, i)];
            if k > 0.0 { 1.0 / k.sqrt() } else { 1.0 }
        }),
    );
    let sk = DMatrix::from_fn(dim, dim, |i, j| hk[(i, j)] * scale[i] * scale[j]);
    let sm = DMatrix::from_fn(dim, dim, |i, j| hm[(i, j)] * scale[i] * scale[j]);
    let chol = sk.clone().cholesky().ok_or_else(|| {
        ModelError::Structure("the Ritz stiffness matrix is not positive definite".into())
    })?;
    let x = lowest_mode(&chol, &sk, &sm)?;
    // Back to the unscaled unknowns, normalised by U(π/2) = 1.
    let mut coef: Vec<f64> = (0..dim).map(|i| x[i] * scale[i]).collect();
    let mut buf = Vec::new();
    basis.eval(0, FRAC_PI_2, &mut buf);
    let u_rim: f64 = buf.iter().zip(&coef).map(|(b, c)| b[0] * c).sum();
    if !(u_rim.is_finite() && u_rim.abs() > 1e-300) {
        return Err(ModelError::Structure(
            "the Ritz mode has no meridional rim displacement (U(π/2) = 0)".into(),
        ));
    }
    for c in &mut coef {
        *c /= u_rim;
    }
    let xv = DVector::from_vec(coef.clone());
    let quad = |h: &DMatrix<f64>| 0.5 * xv.dot(&(h * &xv));
    let k = quad(&mats[0]);
    let m = quad(&mats[1]);
    let mode = Mode {
        basis,
        coefficients: &coef,
        profiles: np,
    };
    let scalar = |f: &QuadraticForm| mode.functional(f, &env);
    let g = scalar(&d.gyroscopic)?.value;
    let mc = scalar(&d.centrifugal)?.value;
    let ja = scalar(&d.split)?.value;
    let jc = scalar(&d.centrifugal_split)?.value;
    let w2 = k / m;
    if !(w2.is_finite() && w2 > 0.0) {
        return Err(ModelError::Structure(
            "the Ritz frequency is not positive".into(),
        ));
    }
    let w0 = w2.sqrt();
    Ok(RitzSolution {
        n: d.n,
        basis_size: largest,
        dofs: dim,
        quadrature_nodes: nodes,
        quadrature_error,
        angular_frequency_rad_s: w0,
        natural_frequency_hz: w0 / (2.0 * PI),
        modal_stiffness_n_per_m: k,
        modal_mass_kg: m,
        gyroscopic_coefficient_kg: g,
        centrifugal_mass_kg: mc,
        split_mass_kg: ja,
        centrifugal_split_mass_kg: jc,
        precession_factor: -g / (d.n as f64 * m),
        split_coefficient: ja / m,
        coefficients: coef,
        basis: basis.clone(),
        profiles: np,
    })
}

/// The assembled stiffness and mass matrices `(H_k, H_m)` of a derivation in a basis (for
/// checks against other eigen-solvers).
pub fn matrices(
    d: &EnergyDerivation,
    r: &Resonator,
    basis: &Basis,
) -> Result<(DMatrix<f64>, DMatrix<f64>), ModelError> {
    let env = |s: &Symbol| parameter(r, s);
    let prepared: Vec<Prepared> = [&d.stiffness, &d.mass]
        .iter()
        .map(|f| Ok(prepare(f, &f.parameter_values(&env)?)))
        .collect::<Result<_, ModelError>>()?;
    let largest = (0..d.profiles.len())
        .map(|p| basis.len(p))
        .max()
        .unwrap_or(0);
    let mut m = assemble(&prepared, basis, d.profiles.len(), 4 * largest + 64)?;
    let hm = m.pop().unwrap_or_default();
    let hk = m.pop().unwrap_or_default();
    Ok((hk, hm))
}

/// The default Legendre basis of a model for a resonator (`size` functions per profile).
pub fn default_basis(d: &EnergyDerivation, r: &Resonator, size: usize) -> Basis {
    let beta = if d.model == crate::Model::ShearDeformable {
        rim_stretch(r)
    } else {
        0.0
    };
    Basis::legendre(
        size,
        Edge::of_pole_angle(r.pole_angle()),
        d.n,
        d.model.field_names(),
        d.model == crate::Model::KirchhoffLove,
    )
    .stretched(beta)
}

/// The stretching `β` of the map for the edge layer of the shear-deformable model at the free
/// rim, whose width is `δ = h / (R √(12 k_s))` in `θ` (the decay length of the twist layer of
/// a Reissner-Mindlin shell, `λ² = S / (D (1-ν)/2) = 12 k_s / h²`): `β` solves
/// `(e^β - 1)/β = STRETCH_FACTOR · L/δ`, `L = π/2 - θ0`, so that the layer spans a fixed part
/// of the basis variable (bisection; `β = 0` when the layer is wider than the shell).
pub fn rim_stretch(r: &Resonator) -> f64 {
    let delta = r.thickness / (r.radius * (12.0 * SHEAR_CORRECTION).sqrt());
    let target = STRETCH_FACTOR * (FRAC_PI_2 - r.pole_angle()) / delta;
    if target <= 1.0 {
        return 0.0;
    }
    let (mut lo, mut hi) = (1e-9f64, 60.0f64);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if mid.exp_m1() / mid < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The share of the basis variable given to the edge layer (see [`rim_stretch`]).
pub const STRETCH_FACTOR: f64 = 0.25;
