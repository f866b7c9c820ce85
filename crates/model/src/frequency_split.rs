//! Steps 4.2-4.5. State equations, characteristic equation, frequency split and principal axes
//! of a resonator with mass non-uniformity (paper §4.2), plus point masses and rotation.
//!
//! With `x = (p, q)` and ignoring `Ω` and damping, Lagrange's equations read `M ẍ + k x = 0`,
//! i.e. `ẋ_s = A x_s` for the state `x_s = (p, q, ṗ, q̇)` with `A = [[0, I], [-k M⁻¹, 0]]`.
//! The characteristic equation `det(k I - ω² M) = 0` is the biquadratic
//! `det M · ω⁴ - k (m_pp + m_qq) ω² + k² = 0`, whose roots are `ω² = k/μ±`,
//! `μ± = (m_pp + m_qq)/2 ± √(((m_pp - m_qq)/2)² + m_pq²)` (the eigenvalues of `M`).
//! The split is computed from the discriminant, without subtracting nearly equal roots:
//! `ω_h - ω_l = k (μ+ - μ-) / (μ+ μ- (ω_h + ω_l))`. To first order in `ε_2n`,
//! `Δf / f0 = c_n ε_2n` with `c_n = J / (2 I_m)`, `J = ∫ (U² + W² - V²) sin θ dθ`.
//! The principal axes are the eigenvectors of `M`: `tan 2ψ = 2 m_pq / (m_pp - m_qq)` in the
//! `(p, q)` plane, i.e. the body azimuth `ϑ = ψ / n`; the two axes are `π/(2n)` apart and the
//! heavier one (larger `μ`) has the lower frequency.

use crate::density::{self, DensityHarmonic};
use crate::error::ModelError;
use crate::geometry::Geometry;
use crate::integrals::NamedIntegral;
use crate::mass_nonuniformity::{KineticForms, NonUniformKinetic};
use crate::resonator::Resonator;
use crate::strains::Displacement;
use hrg_algebra::{Expr, Fraction, Monomial, Name, PoleAngle, Symbol, ThetaFn, qi};
use nalgebra::{Matrix2, Matrix4, Schur};
use serde::Serialize;
use std::f64::consts::PI;

/// The θ-integrals of the imperfect resonator and their exact check.
#[derive(Clone, Debug)]
pub struct SplitIntegrals {
    /// Mode number.
    pub n: u32,
    /// `I_m` (mass).
    pub i_m: NamedIntegral,
    /// `J`: `m_pp - m_qq = π ρ0 h R² J a_2n`.
    pub j: NamedIntegral,
    /// `I_g` (gyroscopic).
    pub i_g: NamedIntegral,
    /// `I_c` (centrifugal).
    pub i_c: NamedIntegral,
    /// `J_c`: the `2n`-th harmonic part of the centrifugal matrix.
    pub j_c: NamedIntegral,
    /// `c_n = J / (2 I_m)`, exact.
    pub first_order: Fraction,
    /// `c_n` as a number.
    pub first_order_value: f64,
}

fn base_monomial() -> Monomial {
    Monomial::from_pairs([
        (Symbol::pi(), 1),
        (Symbol::param("R"), 2),
        (Symbol::param("h"), 1),
        (density::rho0(), 1),
    ])
}

/// `f(θ)` in `e = base · harmonic-monomial · f(θ)`, requiring that form.
fn part(e: &Expr, harmonic: &Monomial) -> Result<ThetaFn, ModelError> {
    let key = base_monomial().mul(harmonic);
    let mut out = ThetaFn::zero();
    for (m, h, c) in e.terms() {
        if !h.is_one() {
            return Err(ModelError::Structure(
                "φ left after the φ-integration".into(),
            ));
        }
        if *m == key {
            out = &out + c;
        }
    }
    Ok(out)
}

fn rebuild(parts: &[(ThetaFn, Monomial)]) -> Expr {
    parts
        .iter()
        .map(|(f, m)| {
            Expr::term(
                f.clone(),
                hrg_algebra::Harmonic::ONE,
                base_monomial().mul(m),
            )
        })
        .sum()
}

/// Identifies `M = π ρ0 h R² [(1 + ε0) I_m 1 + (J/2) [[a, b], [b, -a]]]`, the same for `C`
/// with `I_c, J_c`, and `G = (1 + ε0) π ρ0 h R² I_g [[0, 1], [-1, 0]]` in the derived forms
/// (an exact check: anything else is a structure error).
pub fn split_integrals(
    k: &NonUniformKinetic,
    pole: PoleAngle,
) -> Result<SplitIntegrals, ModelError> {
    let n = k.n;
    let f = &k.forms;
    let one = Monomial::one();
    let e0 = Monomial::power(density::eps0(), 1);
    let a = Monomial::power(density::a(2 * n), 1);
    let b = Monomial::power(density::b(2 * n), 1);
    let check = |e: &Expr, parts: &[(ThetaFn, Monomial)]| -> Result<(), ModelError> {
        if rebuild(parts) != *e {
            return Err(ModelError::Structure(format!(
                "unexpected form {}",
                hrg_algebra::render::expr(e, hrg_algebra::Style::Text)
            )));
        }
        Ok(())
    };
    let fm = part(&f.mass[0][0], &one)?;
    let fj = part(&f.mass[0][0], &a)?.scale(&qi(2));
    let fc = part(&f.centrifugal[0][0], &one)?;
    let fjc = part(&f.centrifugal[0][0], &a)?.scale(&qi(2));
    let fg = part(&f.gyroscopic[0][1], &one)?;
    let half = |x: &ThetaFn| x.scale(&hrg_algebra::q(1, 2));
    for (mat, fu, fh) in [(&f.mass, &fm, &fj), (&f.centrifugal, &fc, &fjc)] {
        check(
            &mat[0][0],
            &[
                (fu.clone(), one.clone()),
                (fu.clone(), e0.clone()),
                (half(fh), a.clone()),
            ],
        )?;
        check(
            &mat[1][1],
            &[
                (fu.clone(), one.clone()),
                (fu.clone(), e0.clone()),
                (-half(fh), a.clone()),
            ],
        )?;
        check(&mat[0][1], &[(half(fh), b.clone())])?;
        check(&mat[1][0], &[(half(fh), b.clone())])?;
    }
    check(
        &f.gyroscopic[0][1],
        &[(fg.clone(), one.clone()), (fg.clone(), e0.clone())],
    )?;
    check(
        &f.gyroscopic[1][0],
        &[(-&fg, one.clone()), (-&fg, e0.clone())],
    )?;
    check(&f.gyroscopic[0][0], &[])?;
    check(&f.gyroscopic[1][1], &[])?;
    let named = |t: &str, l: &str, meaning: &str, g: ThetaFn| {
        NamedIntegral::new(Name::new(t, l), meaning, g, pole)
    };
    let i_m = named("I_m", "I_m", "mass integral", fm)?;
    let j = named(
        "J",
        "J",
        "2n-th harmonic mass integral, m_pp - m_qq = π ρ₀ h R² J a_2n",
        fj,
    )?;
    let i_g = named("I_g", "I_g", "gyroscopic integral", fg)?;
    let i_c = named("I_c", "I_c", "centrifugal integral", fc)?;
    let j_c = named("J_c", "J_c", "2n-th harmonic centrifugal integral", fjc)?;
    let first_order = Fraction::new(j.exact.clone(), i_m.exact.scale(&qi(2)));
    let first_order_value = j.value() / (2.0 * i_m.value());
    Ok(SplitIntegrals {
        n,
        i_m,
        j,
        i_g,
        i_c,
        j_c,
        first_order,
        first_order_value,
    })
}

/// A point mass added (`mass_kg > 0`) or removed (`< 0`) at `(θ, φ)` on the mid-surface.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PointMass {
    /// Mass, kg (negative: removed material).
    pub mass_kg: f64,
    /// Meridian angle, degrees from the pole.
    pub theta_deg: f64,
    /// Azimuth, degrees.
    pub phi_deg: f64,
}

impl PointMass {
    /// Checks that the point lies on the shell (`θ0 <= θ <= 90°`) and the values are finite.
    pub fn validate(&self, pole_angle_deg: f64) -> Result<(), ModelError> {
        let bad = |value: String, allowed: &str| ModelError::Parameter {
            field: "point_mass".into(),
            value,
            allowed: allowed.into(),
        };
        if !(self.mass_kg.is_finite() && self.phi_deg.is_finite()) {
            return Err(bad(
                format!("{},{},{}", self.mass_kg, self.theta_deg, self.phi_deg),
                "finite numbers",
            ));
        }
        if !(self.theta_deg.is_finite()
            && self.theta_deg >= pole_angle_deg
            && self.theta_deg <= 90.0)
        {
            return Err(bad(
                format!("θ = {}°", self.theta_deg),
                &format!("a point on the shell: {pole_angle_deg} <= θ <= 90 degrees"),
            ));
        }
        Ok(())
    }
}

/// The kinetic-energy forms of a unit point mass, as functions of `(θ, φ)`.
#[derive(Clone, Debug)]
pub struct PointMassForms {
    /// `½ |V|²` of the mode at a point, in forms (entries functions of `θ, φ`).
    pub forms: KineticForms,
}

/// Derives `½ |V(θ, φ)|²` of the mode (unit mass), the kinetic energy of a point mass.
pub fn point_mass_forms(g: &Geometry, disp: &Displacement) -> Result<PointMassForms, ModelError> {
    let unit = Expr::int(1);
    let v = crate::kinetic_energy::velocity(g, &Displacement::general(), &unit);
    let total: Expr = v.density_parts.iter().cloned().sum();
    // velocity() gives ½ ρ h |V|²; with ρ = 1 remove h.
    let t = disp
        .substitute_into(&total)?
        .times_monomial(&Monomial::power(Symbol::param("h"), -1));
    Ok(PointMassForms {
        forms: KineticForms::from_kinetic(&t)?,
    })
}

/// The numerical 2×2 system `M ẍ + (Ω(G - Gᵀ) + D) ẋ + (k I - Ω² C) x = forcing`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct System {
    /// Mass matrix, kg (`mass_isotropic · 1 + mass_delta`).
    pub mass: Matrix2<f64>,
    /// The isotropic part of the distributed mass matrix, `π ρ0 h R² (1 + ε0) I_m`, kg.
    pub mass_isotropic: f64,
    /// The rest: the `2n`-th harmonic and the point masses, kg (kept apart so that the
    /// discriminant does not lose digits to cancellation).
    pub mass_delta: Matrix2<f64>,
    /// Gyroscopic matrix `G`, kg.
    pub gyroscopic: Matrix2<f64>,
    /// Centrifugal matrix `C`, kg.
    pub centrifugal: Matrix2<f64>,
    /// Modal stiffness `k`, N/m.
    pub stiffness: f64,
    /// Mean modal mass of the uniform resonator, kg.
    pub mean_mass: f64,
}

/// The numbers of the imperfect resonator.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SplitResult {
    /// `(f_low, f_high)`, Hz (no rotation).
    pub frequencies_hz: [f64; 2],
    /// `f_high - f_low`, Hz, from the discriminant.
    pub frequency_split_hz: f64,
    /// `c_n ε_2n f0` (first order), Hz.
    pub first_order_split_hz: f64,
    /// Body azimuth of an antinode of the lower mode, degrees in `[0, 180/n)`.
    pub low_frequency_axis_deg: f64,
    /// Body azimuth of an antinode of the higher mode, degrees in `[0, 180/n)`.
    pub high_frequency_axis_deg: f64,
    /// Mass matrix, kg.
    pub mass_matrix: [[f64; 2]; 2],
    /// `f0` of the uniform resonator, Hz.
    pub uniform_frequency_hz: f64,
}

/// Fast evaluator of the split for given harmonics and point masses at fixed `n, θ0`.
#[derive(Clone, Debug)]
pub struct SplitModel {
    /// Mode number.
    pub n: u32,
    /// `I_m, J, I_g, I_c, J_c, I_k` (quadrature values).
    pub i_m: f64,
    /// `J`.
    pub j: f64,
    /// `I_g`.
    pub i_g: f64,
    /// `I_c`.
    pub i_c: f64,
    /// `J_c`.
    pub j_c: f64,
    /// `I_k`.
    pub i_k: f64,
    /// `c_n`.
    pub c_n: f64,
    point: Option<PointMassForms>,
}

fn j_a(j: f64, a: f64) -> f64 {
    j * a
}

impl SplitModel {
    /// From the θ-integrals of the derivation and the stiffness integral.
    pub fn new(s: &SplitIntegrals, i_k: f64, point: Option<PointMassForms>) -> Self {
        SplitModel {
            n: s.n,
            i_m: s.i_m.value(),
            j: s.j.value(),
            i_g: s.i_g.value(),
            i_c: s.i_c.value(),
            j_c: s.j_c.value(),
            i_k,
            c_n: s.first_order_value,
            point,
        }
    }

    /// `(ε0, a_2n, b_2n)` of a set of harmonics (the only ones the derivation lets in).
    pub fn relevant(&self, hs: &[DensityHarmonic]) -> (f64, f64, f64) {
        let (mut e0, mut a, mut b) = (0.0, 0.0, 0.0);
        for h in hs {
            if h.order == 0 {
                e0 += h.amplitude;
            } else if h.order == 2 * self.n {
                let (x, y) = h.ab();
                a += x;
                b += y;
            }
        }
        (e0, a, b)
    }

    /// The 2×2 system for a resonator, harmonics and point masses.
    pub fn system(&self, r: &Resonator, hs: &[DensityHarmonic], points: &[PointMass]) -> System {
        let (e0, a, b) = self.relevant(hs);
        let base = PI * r.density * r.thickness * r.radius * r.radius;
        let form = |i: f64, j: f64| {
            Matrix2::new(
                base * ((1.0 + e0) * i + 0.5 * j * a),
                base * 0.5 * j * b,
                base * 0.5 * j * b,
                base * ((1.0 + e0) * i - 0.5 * j * a),
            )
        };
        let mass_isotropic = base * (1.0 + e0) * self.i_m;
        let mut mass_delta = Matrix2::new(
            0.5 * j_a(self.j, a),
            0.5 * self.j * b,
            0.5 * self.j * b,
            -0.5 * j_a(self.j, a),
        ) * base;
        let mut centrifugal = form(self.i_c, self.j_c);
        let mut gyroscopic = Matrix2::new(0.0, 1.0, -1.0, 0.0) * (base * (1.0 + e0) * self.i_g);
        if let Some(pf) = &self.point {
            for pm in points {
                let th = pm.theta_deg.to_radians();
                let ph = pm.phi_deg.to_radians();
                let env = |s: &Symbol| -> Option<f64> {
                    if *s == Symbol::param("R") {
                        Some(r.radius)
                    } else {
                        None
                    }
                };
                let ev = |e: &Expr| e.eval(&env, th, ph).unwrap_or(f64::NAN) * pm.mass_kg;
                let f = &pf.forms;
                let m2 = |x: &[[Expr; 2]; 2]| {
                    Matrix2::new(ev(&x[0][0]), ev(&x[0][1]), ev(&x[1][0]), ev(&x[1][1]))
                };
                mass_delta += m2(&f.mass);
                centrifugal += m2(&f.centrifugal);
                gyroscopic += m2(&f.gyroscopic);
            }
        }
        let nu = r.poisson_ratio;
        let d = r.youngs_modulus * r.thickness.powi(3) / (12.0 * (1.0 - nu * nu));
        let stiffness = PI * d * (1.0 - nu) * self.i_k / (r.radius * r.radius);
        System {
            mass: Matrix2::identity() * mass_isotropic + mass_delta,
            mass_isotropic,
            mass_delta,
            gyroscopic,
            centrifugal,
            stiffness,
            mean_mass: base * self.i_m,
        }
    }

    /// Split, frequencies and axes (no rotation, no damping). An error when `M` is not
    /// positive definite (too much mass removed).
    pub fn split(
        &self,
        r: &Resonator,
        hs: &[DensityHarmonic],
        points: &[PointMass],
    ) -> Result<SplitResult, ModelError> {
        let s = self.system(r, hs, points);
        let m = s.mass;
        let dm = s.mass_delta;
        let (m11, m12, m22) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
        // The discriminant from the anisotropic part alone (no cancellation).
        let half_diff = 0.5 * (dm[(0, 0)] - dm[(1, 1)]);
        let d12 = 0.5 * (dm[(0, 1)] + dm[(1, 0)]);
        let rad = half_diff.hypot(d12);
        let mean = s.mass_isotropic + 0.5 * (dm[(0, 0)] + dm[(1, 1)]);
        let mu_plus = mean + rad;
        let mu_minus = mean - rad;
        let det = mu_plus * mu_minus;
        if !(mu_minus > 0.0 && det.is_finite()) {
            return Err(ModelError::Parameter {
                field: "point_mass".into(),
                value: format!("det M = {det:e} kg²"),
                allowed: "imperfections that keep the mass matrix positive definite".into(),
            });
        }
        let k = s.stiffness;
        let w_low = (k / mu_plus).sqrt();
        let w_high = (k / mu_minus).sqrt();
        let dw = k * (2.0 * rad) / (det * (w_high + w_low));
        let w_mean = (k / mean).sqrt();
        let first = w_mean * rad / mean; // Δω ≈ ω (μ+ - μ-)/(2 μ̄)
        let nn = self.n as f64;
        let psi = 0.5 * (2.0 * d12).atan2(2.0 * half_diff); // heavier axis in the (p, q) plane
        let period = 180.0 / nn;
        let low = (psi.to_degrees() / nn).rem_euclid(period);
        let high = (low + 90.0 / nn).rem_euclid(period);
        let uniform = (k / s.mean_mass).sqrt() / (2.0 * PI);
        Ok(SplitResult {
            frequencies_hz: [w_low / (2.0 * PI), w_high / (2.0 * PI)],
            frequency_split_hz: dw / (2.0 * PI),
            first_order_split_hz: first / (2.0 * PI),
            low_frequency_axis_deg: if low.abs() < 1e-12 || (period - low).abs() < 1e-12 {
                0.0
            } else {
                low
            },
            high_frequency_axis_deg: high,
            mass_matrix: [[m11, m12], [m[(1, 0)], m22]],
            uniform_frequency_hz: uniform,
        })
    }
}

impl System {
    /// `ω̄ = √(k / m̄)`, the time scale of the dimensionless state matrix.
    pub fn reference_rate(&self) -> f64 {
        (self.stiffness / self.mean_mass).sqrt()
    }

    /// The 4×4 state matrix `A` of `ẋ_s = A x_s` for a constant rate `Ω` and damping `ω0/Q`
    /// (mass-proportional, `D = (ω0/Q) m̄ I`), similar to
    /// `[[0, I], [-M⁻¹(k I - Ω² C), -M⁻¹(Ω(G - Gᵀ) + D)]]` (the paper's state equations):
    /// it is written in the mass-normalised coordinates `y = Lᵀ x` (`M = L Lᵀ`, Cholesky) and
    /// the dimensionless time `ω̄ t`, i.e.
    /// `A = [[0, I], [-L⁻¹(k I - Ω² C)L⁻ᵀ/ω̄², -L⁻¹(Ω(G - Gᵀ) + D)L⁻ᵀ/ω̄]]`. The similarity
    /// keeps the eigenvalues (times `ω̄`) and makes the stiffness block symmetric with entries of
    /// order one, so that the eigenvalues, and their small differences, are accurate to
    /// round-off. `None` when `M` is not positive definite.
    pub fn state_matrix(&self, rate: f64, quality: Option<f64>) -> Option<Matrix4<f64>> {
        let l = self.mass.cholesky()?.l();
        let li = l.try_inverse()?;
        let w = self.reference_rate();
        let damping = quality.map_or(0.0, |q| w / q) * self.mean_mass;
        let stiff = Matrix2::identity() * self.stiffness - self.centrifugal * (rate * rate);
        let vel =
            (self.gyroscopic - self.gyroscopic.transpose()) * rate + Matrix2::identity() * damping;
        let a21 = -(li * stiff * li.transpose()) / (w * w);
        let a22 = -(li * vel * li.transpose()) / w;
        let mut a = Matrix4::zeros();
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        for i in 0..2 {
            for j in 0..2 {
                a[(2 + i, j)] = a21[(i, j)];
                a[(2 + i, 2 + j)] = a22[(i, j)];
            }
        }
        Some(a)
    }

    /// `A² + I` for the undamped, non-rotating state matrix, in the mass-normalised coordinates
    /// and the time scale `ω̄_iso = √(k / m_iso)`: `A² = diag(B, B)` with
    /// `B = -m_iso L⁻¹ L⁻ᵀ`, so `B + I = L⁻¹ ΔM L⁻ᵀ` is built from the anisotropic mass
    /// `ΔM` directly. By spectral mapping its eigenvalues are `1 + λ²/ω̄_iso² = 1 - ω²/ω̄_iso²`:
    /// small numbers whose differences (the split) Schur resolves to round-off relative to
    /// themselves, where the eigenvalues of `A` near `±j` carry an absolute round-off of the
    /// order of `ε_mach ω̄`.
    pub fn deflated_square(&self) -> Option<Matrix4<f64>> {
        let l = self.mass.cholesky()?.l();
        let li = l.try_inverse()?;
        let b = li * self.mass_delta * li.transpose();
        let mut a = Matrix4::zeros();
        for i in 0..2 {
            for j in 0..2 {
                a[(i, j)] = b[(i, j)];
                a[(2 + i, 2 + j)] = b[(i, j)];
            }
        }
        Some(a)
    }

    /// The two frequencies (Hz, ascending) from the Schur eigenvalues of [`System::deflated_square`].
    pub fn frequencies_from_deflated(&self) -> Option<[f64; 2]> {
        let ev = eigenvalues(&self.deflated_square()?)?;
        let mut nu: Vec<f64> = ev.iter().map(|(re, _)| *re).collect();
        nu.sort_by(f64::total_cmp);
        let w = (self.stiffness / self.mass_isotropic).sqrt();
        // each eigenvalue is double: ν_low = largest, ν_high = smallest
        let (nu_high, nu_low) = (nu[0], nu[3]);
        Some([
            w * (1.0 - nu_low).sqrt() / (2.0 * PI),
            w * (1.0 - nu_high).sqrt() / (2.0 * PI),
        ])
    }

    /// The split (Hz) from [`System::frequencies_from_deflated`], without cancellation:
    /// `ω̄ (ν_l - ν_h) / (√(1 - ν_h) + √(1 - ν_l))`.
    pub fn split_from_deflated(&self) -> Option<f64> {
        let ev = eigenvalues(&self.deflated_square()?)?;
        let mut nu: Vec<f64> = ev.iter().map(|(re, _)| *re).collect();
        nu.sort_by(f64::total_cmp);
        let w = (self.stiffness / self.mass_isotropic).sqrt();
        let (nu_high, nu_low) = (nu[0], nu[3]);
        Some(w * (nu_low - nu_high) / ((1.0 - nu_high).sqrt() + (1.0 - nu_low).sqrt()) / (2.0 * PI))
    }

    /// Eigenvalues `λ` (rad/s) of the state equations, by [`eigenvalues`] of the scaled matrix.
    pub fn eigenvalues(&self, rate: f64, quality: Option<f64>) -> Option<Vec<(f64, f64)>> {
        let w = self.reference_rate();
        let a = self.state_matrix(rate, quality)?;
        Some(
            eigenvalues(&a)?
                .into_iter()
                .map(|(re, im)| (re * w, im * w))
                .collect(),
        )
    }
}

/// Eigenvalues of a state matrix by a bounded Schur decomposition (`Schur::try_new` with at
/// most 10 000 iterations), sorted by imaginary part; `None` when it does not converge.
pub fn eigenvalues(a: &Matrix4<f64>) -> Option<Vec<(f64, f64)>> {
    let schur = Schur::try_new(*a, f64::EPSILON, 10_000)?;
    let mut v: Vec<(f64, f64)> = schur
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    v.sort_by(|x, y| x.1.total_cmp(&y.1).then(x.0.total_cmp(&y.0)));
    Some(v)
}

/// The frequencies `Im λ / 2π` of the eigenvalues with positive imaginary part, ascending.
pub fn frequencies_from_eigenvalues(ev: &[(f64, f64)]) -> Vec<f64> {
    let mut f: Vec<f64> = ev
        .iter()
        .filter(|(_, im)| *im > 0.0)
        .map(|(_, im)| im / (2.0 * PI))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

/// The symbols `m_pp, m_pq, m_qq` of a general symmetric mass matrix.
pub fn mass_symbols() -> [Symbol; 3] {
    [
        Symbol::Param(Name::new("m_pp", "m_{pp}")),
        Symbol::Param(Name::new("m_pq", "m_{pq}")),
        Symbol::Param(Name::new("m_qq", "m_{qq}")),
    ]
}

/// `ω` as a symbol (for the characteristic equation).
pub fn omega() -> Symbol {
    Symbol::Param(Name::new("ω", "\\omega"))
}

/// `det(k I - ω² M)` expanded: the characteristic polynomial, biquadratic in `ω`.
pub fn characteristic_polynomial() -> Expr {
    let [mpp, mpq, mqq] = mass_symbols().map(Expr::sym);
    let w2 = &Expr::sym(omega()) * &Expr::sym(omega());
    let k = Expr::sym(Symbol::param("k"));
    let a11 = &k - &(&w2 * &mpp);
    let a22 = &k - &(&w2 * &mqq);
    let a12 = -(&w2 * &mpq);
    &(&a11 * &a22) - &(&a12 * &a12)
}
