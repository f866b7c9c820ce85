//! Step 2. Kirchhoff-Love geometric deformation equations (paper §3.3, Eqs. (9)-(10)).
//!
//! For lines-of-curvature coordinates `α, β` with Lamé parameters `A, B` and principal radii
//! `R1, R2` (Love's first approximation; Novozhilov §5, Soedel ch. 2, Kraus ch. 2):
//!
//! - `ε_α = (1/A) ∂u/∂α + v/(A B) ∂A/∂β + w/R1`
//! - `ε_β = (1/B) ∂v/∂β + u/(A B) ∂B/∂α + w/R2`
//! - `γ_αβ = (A/B) ∂(u/A)/∂β + (B/A) ∂(v/B)/∂α`
//! - `β_α = u/R1 - (1/A) ∂w/∂α`, `β_β = v/R2 - (1/B) ∂w/∂β` (rotations of the normal)
//! - `κ1 = (1/A) ∂β_α/∂α + β_β/(A B) ∂A/∂β`, `κ2 = (1/B) ∂β_β/∂β + β_α/(A B) ∂B/∂α`
//! - `τ = (A/B) ∂(β_α/A)/∂β + (B/A) ∂(β_β/B)/∂α`, and the tensor twist `χ = τ/2`.
//!
//! The relations are written once, over the jets of general fields `u, v, w`, for `α = θ`,
//! `β = φ`, `A = R`, `B = R sin θ`, `R1 = R2 = R`; the mode shapes are substituted afterwards
//! (by the one field substitution of [`crate::fields`]). The changes of curvature and twist
//! are those of a field of rotations `(β_α, β_β)` ([`curvatures`]): of the Kirchhoff-Love
//! rotations here, of independent rotations in a shear-deformable shell.

use crate::fields::{Fields, general_displacement};
use crate::geometry::{Geometry, Local};
use hrg_algebra::{AlgebraError, Expr, ThetaFn, Var, q};

/// The six strain measures and the two rotations.
#[derive(Clone, Debug, PartialEq)]
pub struct Strains {
    /// `ε_α`, meridional membrane strain.
    pub eps_alpha: Expr,
    /// `ε_β`, circumferential membrane strain.
    pub eps_beta: Expr,
    /// `γ_αβ`, membrane shear strain.
    pub gamma: Expr,
    /// `β_α`, rotation of the normal in the meridian plane.
    pub beta_alpha: Expr,
    /// `β_β`, rotation of the normal in the parallel plane.
    pub beta_beta: Expr,
    /// `κ1`, change of curvature along the meridian.
    pub kappa1: Expr,
    /// `κ2`, change of curvature along the parallel.
    pub kappa2: Expr,
    /// `τ`, engineering twist.
    pub tau: Expr,
    /// `χ = τ/2`, tensor twist (the one the bending energy uses with `2(1-ν)χ²`).
    pub chi: Expr,
}

/// Kirchhoff-Love relations of the spherical shell, over general `u, v, w`.
pub fn kirchhoff_love(g: &Geometry) -> Strains {
    kirchhoff_love_of(g, &general_displacement())
}

fn th(f: ThetaFn) -> Expr {
    Expr::theta(f)
}

/// The changes of curvature and the twist of a field of rotations of the normal
/// `(r_α, r_β)` (module documentation, Novozhilov §5):
/// `κ1 = (1/A) ∂r_α/∂α + r_β/(A B) ∂A/∂β`, `κ2 = (1/B) ∂r_β/∂β + r_α/(A B) ∂B/∂α`,
/// `τ = (A/B) ∂(r_α/A)/∂β + (B/A) ∂(r_β/B)/∂α`; returned as `[κ1, κ2, τ]`.
/// Kirchhoff-Love: `r = (β_α, β_β)`; a shear-deformable shell: its independent rotations.
pub fn curvatures(g: &Geometry, r_alpha: &Expr, r_beta: &Expr) -> [Expr; 3] {
    let m = Metric::of(g);
    curvatures_in(g, &m, r_alpha, r_beta)
}

/// The metric factors of the relations: `1/A`, `1/B`, `1/(A B)`, `∂A/∂β`, `∂B/∂α`.
struct Metric {
    inv_a: Expr,
    inv_b: Expr,
    inv_ab: Expr,
    da_db: Expr,
    db_da: Expr,
}

impl Metric {
    fn of(g: &Geometry) -> Self {
        let inv_a = crate::geometry::inv_radius();
        let inv_b = &inv_a * &th(ThetaFn::csc());
        Metric {
            inv_ab: &inv_a * &inv_b,
            da_db: g.lame_a.derivative(Var::Phi),
            db_da: g.lame_b.derivative(Var::Theta),
            inv_a,
            inv_b,
        }
    }
}

fn curvatures_in(g: &Geometry, m: &Metric, r_alpha: &Expr, r_beta: &Expr) -> [Expr; 3] {
    let (a, b) = (&g.lame_a, &g.lame_b);
    let dth = |e: &Expr| e.derivative(Var::Theta);
    let dph = |e: &Expr| e.derivative(Var::Phi);
    let kappa1 = &(&m.inv_a * &dth(r_alpha)) + &(&(r_beta * &m.inv_ab) * &m.da_db);
    let kappa2 = &(&m.inv_b * &dph(r_beta)) + &(&(r_alpha * &m.inv_ab) * &m.db_da);
    let tau = &(&(a * &m.inv_b) * &dph(&(r_alpha * &m.inv_a)))
        + &(&(b * &m.inv_a) * &dth(&(r_beta * &m.inv_b)));
    [kappa1, kappa2, tau]
}

/// The relations of the module documentation, applied to the displacement
/// `s = u e1 + v e2 + w m`.
fn kirchhoff_love_of(g: &Geometry, s: &Local) -> Strains {
    let m = Metric::of(g);
    let (a, b) = (&g.lame_a, &g.lame_b);
    let (inv_a, inv_b, inv_ab) = (&m.inv_a, &m.inv_b, &m.inv_ab);
    let dth = |e: &Expr| e.derivative(Var::Theta);
    let dph = |e: &Expr| e.derivative(Var::Phi);
    let (u, v, w) = (&s.e1, &s.e2, &s.m);
    let eps_alpha = &(&(inv_a * &dth(u)) + &(&(v * inv_ab) * &m.da_db)) + &(w * &g.inv_r1);
    let eps_beta = &(&(inv_b * &dph(v)) + &(&(u * inv_ab) * &m.db_da)) + &(w * &g.inv_r2);
    let gamma = &(&(a * inv_b) * &dph(&(u * inv_a))) + &(&(b * inv_a) * &dth(&(v * inv_b)));
    let beta_alpha = &(u * &g.inv_r1) - &(inv_a * &dth(w));
    let beta_beta = &(v * &g.inv_r2) - &(inv_b * &dph(w));
    let [kappa1, kappa2, tau] = curvatures_in(g, &m, &beta_alpha, &beta_beta);
    let chi = tau.scale(&q(1, 2));
    Strains {
        eps_alpha,
        eps_beta,
        gamma,
        beta_alpha,
        beta_beta,
        kappa1,
        kappa2,
        tau,
        chi,
    }
}

impl Strains {
    /// Substitutes a set of fields (e.g. a separated form, [`Fields::separated`], or the
    /// Rayleigh mode, [`crate::rayleigh::Profiles::fields`]) into every strain measure.
    pub fn substitute(&self, f: &Fields) -> Result<Strains, AlgebraError> {
        self.map(&|e| f.substitute_into(e))
    }

    fn map(
        &self,
        f: &dyn Fn(&Expr) -> Result<Expr, AlgebraError>,
    ) -> Result<Strains, AlgebraError> {
        Ok(Strains {
            eps_alpha: f(&self.eps_alpha)?,
            eps_beta: f(&self.eps_beta)?,
            gamma: f(&self.gamma)?,
            beta_alpha: f(&self.beta_alpha)?,
            beta_beta: f(&self.beta_beta)?,
            kappa1: f(&self.kappa1)?,
            kappa2: f(&self.kappa2)?,
            tau: f(&self.tau)?,
            chi: f(&self.chi)?,
        })
    }

    /// `true` when the three membrane strains vanish identically (inextensional deformation).
    pub fn is_inextensional(&self) -> bool {
        self.eps_alpha.is_zero() && self.eps_beta.is_zero() && self.gamma.is_zero()
    }
}
