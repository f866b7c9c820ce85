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
//! `β = φ`, `A = R`, `B = R sin θ`, `R1 = R2 = R`; the mode shapes are substituted afterwards.

use crate::geometry::Geometry;
use hrg_algebra::{AlgebraError, Expr, Symbol, ThetaFn, Var, q};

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

/// The displacement of the mid-surface: `u e1 + v e2 + w m`.
#[derive(Clone, Debug, PartialEq)]
pub struct Displacement {
    /// Meridional component `u`.
    pub u: Expr,
    /// Circumferential component `v`.
    pub v: Expr,
    /// Normal component `w` (outward).
    pub w: Expr,
}

impl Displacement {
    /// General fields `u, v, w` (jets of unknown functions of `θ, φ, t`).
    pub fn general() -> Self {
        Displacement {
            u: Expr::sym(Symbol::field("u")),
            v: Expr::sym(Symbol::field("v")),
            w: Expr::sym(Symbol::field("w")),
        }
    }

    fn field(&self, name: &str) -> Option<&Expr> {
        match name {
            "u" => Some(&self.u),
            "v" => Some(&self.v),
            "w" => Some(&self.w),
            _ => None,
        }
    }

    /// Replaces every field jet (`u_θ`, `w_θφ`, `u̇`, ...) in `e` by the corresponding
    /// derivative of this displacement. A jet of a field this displacement does not define
    /// is an error.
    pub fn substitute_into(&self, e: &Expr) -> Result<Expr, AlgebraError> {
        for s in e.symbols() {
            if let Symbol::Field { name, .. } = &s
                && self.field(name).is_none()
            {
                return Err(AlgebraError::MissingField { field: s.text() });
            }
        }
        e.substitute(&|s| match s {
            Symbol::Field {
                name,
                d_theta,
                d_phi,
                dt,
            } => {
                let mut x = self.field(name)?.clone();
                for _ in 0..*d_theta {
                    x = x.derivative(Var::Theta);
                }
                for _ in 0..*d_phi {
                    x = x.derivative(Var::Phi);
                }
                for _ in 0..*dt {
                    x = x.derivative(Var::Time);
                }
                Some(x)
            }
            _ => None,
        })
    }
}

/// Kirchhoff-Love relations of the spherical shell, over general `u, v, w`.
pub fn kirchhoff_love(g: &Geometry) -> Strains {
    let d = Displacement::general();
    kirchhoff_love_of(g, &d)
}

fn th(f: ThetaFn) -> Expr {
    Expr::theta(f)
}

/// The relations of the module documentation, applied to a given displacement.
pub fn kirchhoff_love_of(g: &Geometry, d: &Displacement) -> Strains {
    let inv_r = crate::geometry::inv_radius();
    let a = &g.lame_a;
    let b = &g.lame_b;
    let inv_a = inv_r.clone();
    let inv_b = &inv_r * &th(ThetaFn::csc());
    let da_db = a.derivative(Var::Phi);
    let db_da = b.derivative(Var::Theta);
    let dth = |e: &Expr| e.derivative(Var::Theta);
    let dph = |e: &Expr| e.derivative(Var::Phi);
    let (u, v, w) = (&d.u, &d.v, &d.w);
    let inv_ab = &inv_a * &inv_b;
    let eps_alpha = &(&(&inv_a * &dth(u)) + &(&(v * &inv_ab) * &da_db)) + &(w * &g.inv_r1);
    let eps_beta = &(&(&inv_b * &dph(v)) + &(&(u * &inv_ab) * &db_da)) + &(w * &g.inv_r2);
    let gamma = &(&(a * &inv_b) * &dph(&(u * &inv_a))) + &(&(b * &inv_a) * &dth(&(v * &inv_b)));
    let beta_alpha = &(u * &g.inv_r1) - &(&inv_a * &dth(w));
    let beta_beta = &(v * &g.inv_r2) - &(&inv_b * &dph(w));
    let kappa1 = &(&inv_a * &dth(&beta_alpha)) + &(&(&beta_beta * &inv_ab) * &da_db);
    let kappa2 = &(&inv_b * &dph(&beta_beta)) + &(&(&beta_alpha * &inv_ab) * &db_da);
    let tau = &(&(a * &inv_b) * &dph(&(&beta_alpha * &inv_a)))
        + &(&(b * &inv_a) * &dth(&(&beta_beta * &inv_b)));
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
    /// Substitutes a displacement into every strain measure.
    pub fn substitute(&self, d: &Displacement) -> Result<Strains, AlgebraError> {
        let f = |e: &Expr| d.substitute_into(e);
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
