//! Fields and their jets: the one substitution of named fields (and their derivatives) into
//! expressions over general fields, and the separated form of a field for harmonic `n`.
//!
//! Definition. A field is an unknown function `f(θ, φ, t)` named by a letter (`u, v, w` of the
//! mid-surface displacement, the rotations `x, y` of a shear-deformable shell, ...); its jets
//! are the symbols `f`, `f_θ`, `f_θφ`, `ḟ`, ... ([`Symbol::Field`]). A set of [`Fields`]
//! assigns an expression to each name, and substituting it replaces every jet
//! `∂^{i+j+k} f / ∂θ^i ∂φ^j ∂t^k` by that derivative of the assigned expression
//! ([`Fields::substitute_into`]).
//!
//! Separated form for harmonic `n` with generalised coordinates `p(t), q(t)` and a meridian
//! profile `F(θ)` (physics brief §3, paper §3.4, Eqs. (17)-(19)):
//! `f = F(θ) (p cos nφ + q sin nφ)` for a field of the [`Pattern::Cosine`] pattern
//! (`u, w`, and a rotation in the meridian plane) and `f = F(θ) (p sin nφ - q cos nφ)` for
//! the [`Pattern::Sine`] pattern (`v`, and a rotation in the parallel plane); the minus sign
//! on `q cos nφ` makes the `q`-mode the `p`-mode turned by `π/(2n)`.
//!
//! The mid-surface displacement of a set of fields is `s = u e₁ + v e₂ + w m`
//! ([`Fields::displacement`]; `u` meridional, `v` circumferential, `w` along the outward
//! normal `m`), the vector the strains (step 2) and the velocity (step 6) are written with.
//!
//! Requirements. A jet of a field the set does not define is an error
//! ([`AlgebraError::MissingField`]), never silently left in place.
//!
//! Reference. Novozhilov, *Thin shell theory*, §5; Soedel, *Vibrations of shells and plates*,
//! ch. 2 (separation of variables for shells of revolution); physics brief `shared/physics.md`.

use crate::geometry::Local;
use hrg_algebra::{AlgebraError, Expr, Harmonic, Symbol, Var};

/// The fields of the mid-surface displacement `u e₁ + v e₂ + w m`.
pub const MID_SURFACE: [&str; 3] = ["u", "v", "w"];

/// `u e₁ + v e₂ + w m` over the general (unknown) fields `u, v, w` (the displacement of
/// [`Fields::general`] of [`MID_SURFACE`]).
pub fn general_displacement() -> Local {
    let [u, v, w] = MID_SURFACE.map(|name| Expr::sym(Symbol::field(name)));
    Local::new(u, v, w)
}

/// The coordinates `p` and `q`.
pub fn coords() -> (Expr, Expr) {
    (Expr::sym(Symbol::coord("p")), Expr::sym(Symbol::coord("q")))
}

/// `(p cos nφ + q sin nφ, p sin nφ - q cos nφ)`, the two circumferential patterns.
pub fn patterns(n: u32) -> (Expr, Expr) {
    let (p, q) = coords();
    let c = Expr::harmonic(Harmonic::Cos(n));
    let s = Expr::harmonic(Harmonic::Sin(n));
    (&(&p * &c) + &(&q * &s), &(&p * &s) - &(&q * &c))
}

/// The circumferential pattern of a field in the separated form for harmonic `n`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pattern {
    /// `p cos nφ + q sin nφ` (`u`, `w`).
    Cosine,
    /// `p sin nφ - q cos nφ` (`v`).
    Sine,
}

/// The profile name of a field: `u -> U`, ..., `y -> Y`.
pub fn profile_name(field: &str) -> String {
    field.to_uppercase()
}

/// A set of named fields: per name the expression that replaces its jets.
#[derive(Clone, Debug, PartialEq)]
pub struct Fields {
    /// `(field name, expression)`, e.g. `("u", U(θ)(p cos nφ + q sin nφ))`.
    pub fields: Vec<(String, Expr)>,
}

impl Fields {
    /// General (unknown) fields with the given names: each name is its own jet `f`.
    pub fn general(names: &[&str]) -> Self {
        Fields {
            fields: names
                .iter()
                .map(|n| (n.to_string(), Expr::sym(Symbol::field(n))))
                .collect(),
        }
    }

    /// The separated form for harmonic `n` (module documentation) with the given meridian
    /// profiles: per field `(name, profile F(θ), pattern)`, `f = F(θ) · pattern`.
    pub fn separated(n: u32, fields: &[(&str, Expr, Pattern)]) -> Self {
        let (cosine, sine) = patterns(n);
        Fields {
            fields: fields
                .iter()
                .map(|(name, profile, pattern)| {
                    let pattern = match pattern {
                        Pattern::Cosine => &cosine,
                        Pattern::Sine => &sine,
                    };
                    (name.to_string(), profile * pattern)
                })
                .collect(),
        }
    }

    /// The separated form for harmonic `n` with unknown profiles named by [`profile_name`]
    /// (`u -> U(θ)`, ...): per field `(name, pattern)`.
    pub fn separated_unknown(n: u32, fields: &[(&str, Pattern)]) -> Self {
        let with_profiles: Vec<(&str, Expr, Pattern)> = fields
            .iter()
            .map(|&(name, pattern)| {
                (
                    name,
                    Expr::sym(Symbol::profile(&profile_name(name))),
                    pattern,
                )
            })
            .collect();
        Fields::separated(n, &with_profiles)
    }

    /// The expression of a field.
    pub fn get(&self, name: &str) -> Option<&Expr> {
        self.fields.iter().find(|(n, _)| n == name).map(|(_, e)| e)
    }

    /// The mid-surface displacement `s = u e₁ + v e₂ + w m` of these fields (a component
    /// whose field the set does not define is zero).
    pub fn displacement(&self) -> Local {
        let get = |n: &str| self.get(n).cloned().unwrap_or_default();
        Local::new(get("u"), get("v"), get("w"))
    }

    /// Replaces every field jet `f_{θ^i φ^j t^k}` (`u_θ`, `x_φ`, `ẇ`, ...) in `e` by
    /// `∂^{i+j+k} F / ∂θ^i ∂φ^j ∂t^k`, where `F` is the expression of the field named `f` in
    /// this set. A jet of a field the set does not define is an error
    /// ([`AlgebraError::MissingField`]) naming that jet.
    pub fn substitute_into(&self, e: &Expr) -> Result<Expr, AlgebraError> {
        for s in e.symbols() {
            if let Symbol::Field { name, .. } = &s
                && self.get(name).is_none()
            {
                return Err(AlgebraError::MissingField { field: s.text() });
            }
        }
        e.substitute(&|s| {
            let Symbol::Field {
                name,
                d_theta,
                d_phi,
                dt,
            } = s
            else {
                return None;
            };
            let mut x = self.get(name)?.clone();
            for (var, order) in [(Var::Theta, d_theta), (Var::Phi, d_phi), (Var::Time, dt)] {
                for _ in 0..*order {
                    x = x.derivative(var);
                }
            }
            Some(x)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{inv_radius, sphere};
    use crate::rayleigh::Profiles;
    use crate::strains::{Strains, kirchhoff_love};
    use hrg_algebra::{Harmonic, ThetaFn, q};

    fn th(f: ThetaFn) -> Expr {
        Expr::theta(f)
    }

    fn profile(name: &str, d_theta: u8) -> Expr {
        Expr::sym(Symbol::Profile {
            name: name.into(),
            d_theta,
        })
    }

    /// The Kirchhoff-Love relations of the physics brief §2 written out by hand for the
    /// sphere (`A = R`, `B = R sin θ`, `R1 = R2 = R`), applied directly to given `u, v, w`:
    /// `ε_α = (u_θ + w)/R`, `ε_β = (v_φ/sin θ + u cot θ + w)/R`,
    /// `γ = (u_φ/sin θ + v_θ - v cot θ)/R`, `β_α = (u - w_θ)/R`, `β_β = (v - w_φ/sin θ)/R`,
    /// `κ1 = β_α,θ/R`, `κ2 = (β_β,φ/sin θ + β_α cot θ)/R`,
    /// `τ = (β_α,φ/sin θ + β_β,θ - β_β cot θ)/R`, `χ = τ/2`.
    fn hand_written(u: &Expr, v: &Expr, w: &Expr) -> [Expr; 9] {
        let r = inv_radius();
        let (csc, cot) = (th(ThetaFn::csc()), th(ThetaFn::cot()));
        let dth = |e: &Expr| e.derivative(Var::Theta);
        let dph = |e: &Expr| e.derivative(Var::Phi);
        let eps_alpha = &r * &(&dth(u) + w);
        let eps_beta = &r * &(&(&(&csc * &dph(v)) + &(&cot * u)) + w);
        let gamma = &r * &(&(&(&csc * &dph(u)) + &dth(v)) - &(&cot * v));
        let beta_alpha = &r * &(u - &dth(w));
        let beta_beta = &r * &(v - &(&csc * &dph(w)));
        let kappa1 = &r * &dth(&beta_alpha);
        let kappa2 = &r * &(&(&csc * &dph(&beta_beta)) + &(&cot * &beta_alpha));
        let tau = &r * &(&(&(&csc * &dph(&beta_alpha)) + &dth(&beta_beta)) - &(&cot * &beta_beta));
        let chi = tau.scale(&q(1, 2));
        [
            eps_alpha, eps_beta, gamma, beta_alpha, beta_beta, kappa1, kappa2, tau, chi,
        ]
    }

    /// The nine measures in the order of [`hand_written`].
    fn measures(s: &Strains) -> [&Expr; 9] {
        [
            &s.eps_alpha,
            &s.eps_beta,
            &s.gamma,
            &s.beta_alpha,
            &s.beta_beta,
            &s.kappa1,
            &s.kappa2,
            &s.tau,
            &s.chi,
        ]
    }

    /// The general strains (built from the Lamé parameters over the field jets) with a set of
    /// fields substituted equal the hand-written sphere relations applied to those fields:
    /// for the separated form with unknown profiles, for a concrete mode (Rayleigh's `n = 3`
    /// profiles plus an extensional `w`), and for the general fields themselves (the
    /// substitution of a field by its own jet is the identity).
    #[test]
    fn substitution_reproduces_the_hand_written_kirchhoff_love_strains() {
        let general = kirchhoff_love(&sphere());
        let (tn, s, c) = (ThetaFn::tan_half_pow(3), ThetaFn::sin(), ThetaFn::cos());
        let concrete = [
            ("u", th(&s * &tn), Pattern::Cosine),
            ("v", th(&s * &tn), Pattern::Sine),
            ("w", th(&c * &c), Pattern::Cosine),
        ];
        for fields in [
            Fields::separated_unknown(2, &crate::rayleigh::PATTERNS),
            Fields::separated(3, &concrete),
            Fields::general(&MID_SURFACE),
        ] {
            let (u, v, w) = (
                fields.get("u").unwrap(),
                fields.get("v").unwrap(),
                fields.get("w").unwrap(),
            );
            let expected = hand_written(u, v, w);
            let got = general.substitute(&fields).unwrap();
            assert_eq!(measures(&got), expected.each_ref());
            assert!(!got.is_inextensional());
        }
        assert_eq!(
            general.substitute(&Fields::general(&MID_SURFACE)).unwrap(),
            general
        );
        assert_eq!(
            Fields::general(&MID_SURFACE).displacement(),
            general_displacement()
        );
    }

    /// A field beyond `u, v, w` (a rotation `x` of the cosine pattern, `y` of the sine
    /// pattern, harmonic 3) is replaced by the derivatives of its separated form:
    /// `x_θφ = X'(θ) (-3 p sin 3φ + 3 q cos 3φ)`, `ẏ = Y(θ) (ṗ sin 3φ - q̇ cos 3φ)`,
    /// `u = U(θ) (p cos 3φ + q sin 3φ)`; a jet of a field the set does not define is an error.
    #[test]
    fn an_extra_field_is_substituted_by_its_separated_form() {
        let f = Fields::separated_unknown(
            3,
            &[
                ("u", Pattern::Cosine),
                ("x", Pattern::Cosine),
                ("y", Pattern::Sine),
            ],
        );
        let jet = |name: &str, d_theta, d_phi, dt| {
            Expr::sym(Symbol::Field {
                name: name.into(),
                d_theta,
                d_phi,
                dt,
            })
        };
        let e = &(&jet("x", 1, 1, 0) + &jet("y", 0, 0, 1).scale(&q(2, 1))) + &jet("u", 0, 0, 0);
        let (p, qq) = coords();
        let dot = |name: &str| {
            Expr::sym(Symbol::Coord {
                name: name.into(),
                dt: 1,
            })
        };
        let (c3, s3) = (
            Expr::harmonic(Harmonic::Cos(3)),
            Expr::harmonic(Harmonic::Sin(3)),
        );
        let x_th_ph = &profile("X", 1) * &(&(&qq * &c3) - &(&p * &s3)).scale(&q(3, 1));
        let y_dot = &profile("Y", 0) * &(&(&dot("p") * &s3) - &(&dot("q") * &c3));
        let u = &profile("U", 0) * &(&(&p * &c3) + &(&qq * &s3));
        let expected = &(&x_th_ph + &y_dot.scale(&q(2, 1))) + &u;
        assert_eq!(f.substitute_into(&e).unwrap(), expected);
        assert!(!expected.is_zero());
        // a field the set does not define
        let missing = &e + &jet("w", 1, 0, 0);
        assert_eq!(
            f.substitute_into(&missing),
            Err(AlgebraError::MissingField {
                field: "w_θ".into()
            })
        );
        // the mid-surface displacement of these fields: u e₁ (no v, w)
        let s = f.displacement();
        assert_eq!((s.e1, s.e2.is_zero(), s.m.is_zero()), (u, true, true));
        // given profiles: the same form as the Rayleigh mode's fields
        let (a, b) = (ThetaFn::sin(), ThetaFn::cos());
        let given = Fields::separated(
            3,
            &[
                ("u", th(a.clone()), Pattern::Cosine),
                ("v", th(b.clone()), Pattern::Sine),
                ("w", th(a.clone()), Pattern::Cosine),
            ],
        );
        let mode = Profiles {
            u: a.clone(),
            v: b,
            w: a,
        };
        assert_eq!(mode.fields(3), given);
    }

    /// The Rayleigh mode as [`Fields`] ([`Profiles::fields`]) gives the separated strains of
    /// the physics brief written out by hand, for `n = 2` and `3`: the brief's §3 mode
    /// `u = U (p cos nφ + q sin nφ)`, `v = V (p sin nφ - q cos nφ)`,
    /// `w = W (p cos nφ + q sin nφ)` with `U = V = sin θ tan^n(θ/2)`,
    /// `W = -(n + cos θ) tan^n(θ/2)`, put into the §2 relations of [`hand_written`]. The
    /// membrane strains are exactly zero and the bending ones are not (`κ₂ = -κ₁ ≠ 0`).
    #[test]
    fn the_rayleigh_mode_as_fields_gives_the_hand_written_separated_strains() {
        let general = kirchhoff_love(&sphere());
        for n in [2u32, 3] {
            let (p, qq) = (Expr::sym(Symbol::coord("p")), Expr::sym(Symbol::coord("q")));
            let (c, s) = (
                Expr::harmonic(Harmonic::Cos(n)),
                Expr::harmonic(Harmonic::Sin(n)),
            );
            let tn = ThetaFn::tan_half_pow(n as i64);
            let uv = th(&ThetaFn::sin() * &tn);
            let w_profile = th(&(&ThetaFn::constant(q(-(n as i64), 1)) - &ThetaFn::cos()) * &tn);
            let u = &uv * &(&(&p * &c) + &(&qq * &s));
            let v = &uv * &(&(&p * &s) - &(&qq * &c));
            let w = &w_profile * &(&(&p * &c) + &(&qq * &s));
            let expected = hand_written(&u, &v, &w);

            let mode = Profiles::rayleigh(n).fields(n);
            assert_eq!(
                [mode.get("u"), mode.get("v"), mode.get("w")],
                [Some(&u), Some(&v), Some(&w)]
            );
            let got = general.substitute(&mode).unwrap();
            assert_eq!(measures(&got), expected.each_ref(), "n = {n}");
            assert!(expected[..3].iter().all(Expr::is_zero), "n = {n}");
            assert!(
                !expected[5].is_zero() && expected[6] == -&expected[5],
                "n = {n}"
            );
            // the step-4 derivation keeps the same strains
            let derived = crate::rayleigh::mode(&sphere(), n).unwrap();
            assert_eq!(derived.strains, got);
        }
    }
}
