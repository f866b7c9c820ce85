//! The displacement fields of the shell models and their separated form for harmonic `n`.
//!
//! Kirchhoff-Love (and the inextensional model): the mid-surface displacement `u` (meridional),
//! `v` (circumferential), `w` (outward normal). The shear-deformable model adds the two
//! independent rotations of the normal fibre, `x = ψ_θ` (in the meridian plane) and
//! `y = ψ_φ` (in the parallel plane): the displacement at distance `z` from the mid-surface
//! is `(u + z x) e₁ + (v + z y) e₂ + w m` (first-order shear deformation; Naghdi 1957,
//! Kraus 1967 §3.2, Reddy, *Theory and analysis of elastic plates and shells*, ch. 8).
//!
//! Separated form for harmonic `n` with generalised coordinates `p(t), q(t)` and the unknown
//! meridian profiles `U, V, W, X, Y` of `θ` (the same patterns as the inextensional mode,
//! physics brief §3):
//! `u, w, x = (U, W, X)(θ) (p cos nφ + q sin nφ)`, `v, y = (V, Y)(θ) (p sin nφ - q cos nφ)`.

use hrg_algebra::{AlgebraError, Expr, Symbol, Var};
use hrg_model::rayleigh::patterns;

/// A set of named fields (general jets or their separated forms).
#[derive(Clone, Debug, PartialEq)]
pub struct Fields {
    /// `(field name, expression)`, e.g. `("u", U(θ)(p cos nφ + q sin nφ))`.
    pub fields: Vec<(String, Expr)>,
}

/// The circumferential pattern of a field: `true` for the `cos nφ` (p) pattern of `u, w, x`,
/// `false` for the `sin nφ` pattern of `v, y`.
pub fn is_cosine_field(name: &str) -> bool {
    matches!(name, "u" | "w" | "x")
}

/// The profile name of a field: `u -> U`, ..., `y -> Y`.
pub fn profile_name(field: &str) -> String {
    field.to_uppercase()
}

impl Fields {
    /// General (unknown) fields with the given names.
    pub fn general(names: &[&str]) -> Self {
        Fields {
            fields: names
                .iter()
                .map(|n| (n.to_string(), Expr::sym(Symbol::field(n))))
                .collect(),
        }
    }

    /// The separated form for harmonic `n` with unknown profiles (module documentation).
    pub fn separated(names: &[&str], n: u32) -> Self {
        let (cos_pattern, sin_pattern) = patterns(n);
        Fields {
            fields: names
                .iter()
                .map(|f| {
                    let profile = Expr::sym(Symbol::profile(&profile_name(f)));
                    let pattern = if is_cosine_field(f) {
                        &cos_pattern
                    } else {
                        &sin_pattern
                    };
                    (f.to_string(), &profile * pattern)
                })
                .collect(),
        }
    }

    /// The expression of a field.
    pub fn get(&self, name: &str) -> Option<&Expr> {
        self.fields.iter().find(|(n, _)| n == name).map(|(_, e)| e)
    }

    /// The mid-surface displacement `(u, v, w)`.
    pub fn displacement(&self) -> hrg_model::strains::Displacement {
        let f = |n: &str| self.get(n).cloned().unwrap_or_default();
        hrg_model::strains::Displacement {
            u: f("u"),
            v: f("v"),
            w: f("w"),
        }
    }

    /// Replaces every field jet (`u_θ`, `x_φ`, `ẇ`, ...) in `e` by the corresponding
    /// derivative of these fields; a jet of a field not defined here is an error.
    pub fn substitute_into(&self, e: &Expr) -> Result<Expr, AlgebraError> {
        for s in e.symbols() {
            if let Symbol::Field { name, .. } = &s
                && self.get(name).is_none()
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
                let mut x = self.get(name)?.clone();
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
