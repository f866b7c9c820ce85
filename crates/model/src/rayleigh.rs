//! Step 4. The inextensional (Rayleigh) mode function of order `n` (paper §3.4, Eqs. (17)-(19)).
//!
//! Separated form (Eq. (17)), with generalised coordinates `p(t), q(t)`:
//! `u = U(θ)(p cos nφ + q sin nφ)`, `v = V(θ)(p sin nφ - q cos nφ)`,
//! `w = W(θ)(p cos nφ + q sin nφ)`: the [`Fields::separated`] form of the fields `u, v, w`
//! with the patterns [`PATTERNS`].
//! Setting the membrane strains to zero gives three ODEs,
//! `U' + W = 0`, `n V + U cos θ + W sin θ = 0`, `V' - V cot θ - n U / sin θ = 0`, whose general
//! solution is `U = sin θ [C1 tan^n(θ/2) + C2 cot^n(θ/2)]`,
//! `V = sin θ [C1 tan^n(θ/2) - C2 cot^n(θ/2)]`, `W = -U'`. Regularity at a closed pole
//! (`θ = 0`) requires `C2 = 0`; with `C1 = 1` (Rayleigh's functions):
//! `U = V = sin θ tan^n(θ/2)`, `W = -(n + cos θ) tan^n(θ/2)`, with rim values `U = V = 1`,
//! `W = -n`. Reference: Rayleigh, *Theory of Sound* §234-235; physics brief §3.

use crate::fields::{Fields, Pattern};
use crate::geometry::Geometry;
use crate::strains::{Strains, kirchhoff_love};
use hrg_algebra::{AlgebraError, Expr, Harmonic, Monomial, Symbol, ThetaFn, qi};

pub use crate::fields::coords;

/// The circumferential patterns of the mode's fields (Eq. (17)): `u` and `w` follow
/// `p cos nφ + q sin nφ`, `v` follows `p sin nφ - q cos nφ`.
pub const PATTERNS: [(&str, Pattern); 3] = [
    ("u", Pattern::Cosine),
    ("v", Pattern::Sine),
    ("w", Pattern::Cosine),
];

/// The separated form (Eq. (17)) with unknown profiles `U(θ), V(θ), W(θ)`.
pub fn separated_unknown(n: u32) -> Fields {
    Fields::separated_unknown(n, &PATTERNS)
}

/// The three ODEs on `U, V, W` that the inextensional hypothesis imposes: the coefficients of
/// `p cos nφ` in `R ε_α` and `R ε_β` and of `p sin nφ` in `R γ_αβ`.
#[derive(Clone, Debug, PartialEq)]
pub struct InextensionalOdes {
    /// The membrane strains of the separated form with unknown profiles.
    pub strains: [Expr; 3],
    /// The ODEs (each `= 0`).
    pub odes: [Expr; 3],
}

fn coefficient_of(e: &Expr, coord: &str, h: Harmonic) -> Expr {
    let key = Monomial::power(Symbol::coord(coord), 1);
    let part = e.coefficient(&key, |s| matches!(s, Symbol::Coord { .. }));
    part.terms()
        .filter(|(_, hh, _)| *hh == h)
        .map(|(m, _, c)| Expr::term(c.clone(), Harmonic::ONE, m.clone()))
        .sum()
}

/// Derives the ODEs by substituting the separated form into the membrane strains.
pub fn inextensional_odes(g: &Geometry, n: u32) -> Result<InextensionalOdes, AlgebraError> {
    let strains = kirchhoff_love(g).substitute(&separated_unknown(n))?;
    let r = crate::geometry::radius();
    let odes = [
        &coefficient_of(&strains.eps_alpha, "p", Harmonic::Cos(n)) * &r,
        &coefficient_of(&strains.eps_beta, "p", Harmonic::Cos(n)) * &r,
        &coefficient_of(&strains.gamma, "p", Harmonic::Sin(n)) * &r,
    ];
    Ok(InextensionalOdes {
        strains: [strains.eps_alpha, strains.eps_beta, strains.gamma],
        odes,
    })
}

/// Meridian profiles `U, V, W` as theta-functions.
#[derive(Clone, Debug, PartialEq)]
pub struct Profiles {
    /// `U(θ)`.
    pub u: ThetaFn,
    /// `V(θ)`.
    pub v: ThetaFn,
    /// `W(θ)`.
    pub w: ThetaFn,
}

impl Profiles {
    /// Rayleigh's regular branch (`C1 = 1`, `C2 = 0`).
    pub fn rayleigh(n: u32) -> Self {
        let tn = ThetaFn::tan_half_pow(n as i64);
        let u = &ThetaFn::sin() * &tn;
        let w = -(&(&ThetaFn::constant(qi(n as i64)) + &ThetaFn::cos()) * &tn);
        Profiles {
            u: u.clone(),
            v: u,
            w,
        }
    }

    /// The second branch (`C1 = 0`, `C2 = 1`), singular at a closed pole:
    /// `U = sin θ cot^n(θ/2)`, `V = -U`, `W = -U'`.
    pub fn second_branch(n: u32) -> Self {
        let u = &ThetaFn::sin() * &ThetaFn::tan_half_pow(-(n as i64));
        let w = -u.d_theta();
        Profiles { v: -&u, u, w }
    }

    /// Substitutes the profiles (and their derivatives) for `U, V, W` in `e`.
    pub fn substitute_into(&self, e: &Expr) -> Result<Expr, AlgebraError> {
        substitute_profiles(e, &|name| match name {
            "U" => Some(&self.u),
            "V" => Some(&self.v),
            "W" => Some(&self.w),
            _ => None,
        })
    }

    /// The mode's fields (Eq. (17)): `u = U(θ)(p cos nφ + q sin nφ)`,
    /// `v = V(θ)(p sin nφ - q cos nφ)`, `w = W(θ)(p cos nφ + q sin nφ)` with these profiles.
    pub fn fields(&self, n: u32) -> Fields {
        let profiles = [&self.u, &self.v, &self.w];
        let fields = [0, 1, 2].map(|i| {
            let (name, pattern) = PATTERNS[i];
            (name, Expr::theta(profiles[i].clone()), pattern)
        });
        Fields::separated(n, &fields)
    }
}

/// Replaces every profile symbol `F^{(k)}(θ)` in `e` by the `k`-th derivative of
/// `profile(F)`; profiles for which `profile` gives `None` stay in place.
fn substitute_profiles<'a>(
    e: &Expr,
    profile: &dyn Fn(&str) -> Option<&'a ThetaFn>,
) -> Result<Expr, AlgebraError> {
    e.substitute(&|s| match s {
        Symbol::Profile { name, d_theta } => {
            let mut f = profile(name)?.clone();
            for _ in 0..*d_theta {
                f = f.d_theta();
            }
            Some(Expr::theta(f))
        }
        _ => None,
    })
}

/// Everything step 4 establishes.
#[derive(Clone, Debug)]
pub struct Mode {
    /// Mode number `n >= 2`.
    pub n: u32,
    /// The ODEs of the inextensional hypothesis.
    pub odes: InextensionalOdes,
    /// The regular branch (Rayleigh's functions, `C1 = 1`).
    pub regular: Profiles,
    /// The singular branch (`C2 = 1`).
    pub singular: Profiles,
    /// The ODEs with the regular branch substituted (all exactly zero).
    pub regular_residuals: [Expr; 3],
    /// The ODEs with the singular branch substituted (all exactly zero).
    pub singular_residuals: [Expr; 3],
    /// The strains of the mode, from the general relations (membrane ones exactly zero).
    pub strains: Strains,
}

/// Derives the mode of order `n`.
pub fn mode(g: &Geometry, n: u32) -> Result<Mode, AlgebraError> {
    let odes = inextensional_odes(g, n)?;
    let regular = Profiles::rayleigh(n);
    let singular = Profiles::second_branch(n);
    let res = |p: &Profiles| -> Result<[Expr; 3], AlgebraError> {
        Ok([
            p.substitute_into(&odes.odes[0])?,
            p.substitute_into(&odes.odes[1])?,
            p.substitute_into(&odes.odes[2])?,
        ])
    };
    let regular_residuals = res(&regular)?;
    let singular_residuals = res(&singular)?;
    let strains = kirchhoff_love(g).substitute(&regular.fields(n))?;
    Ok(Mode {
        n,
        odes,
        regular,
        singular,
        regular_residuals,
        singular_residuals,
        strains,
    })
}

impl Mode {
    /// `true` when both branches satisfy the ODEs and the mode's membrane strains vanish.
    pub fn is_verified(&self) -> bool {
        self.regular_residuals.iter().all(Expr::is_zero)
            && self.singular_residuals.iter().all(Expr::is_zero)
            && self.strains.is_inextensional()
    }

    /// Rim values `(U, V, W)` at `θ = π/2` (exact: `t = 1`).
    pub fn rim_values(&self) -> [hrg_algebra::Q; 3] {
        let one = hrg_algebra::qi(1);
        [
            self.regular.u.eval_t_exact(&one).unwrap_or_default(),
            self.regular.v.eval_t_exact(&one).unwrap_or_default(),
            self.regular.w.eval_t_exact(&one).unwrap_or_default(),
        ]
    }
}

/// The solution of the inextensional ODEs (paper §3.4; Rayleigh, *Theory of Sound* §234):
/// ODE 1 gives `W = -U'`; ODE 1 - ODE 2 and ODE 3 are then two first-order equations in `U, V`,
/// `U' - cot θ U - n V / sin θ = 0` and `V' - cot θ V - n U / sin θ = 0`, whose sum and
/// difference decouple in `S = U + V` and `D = U - V`:
/// `S' = (cot θ + n / sin θ) S`, `D' = (cot θ - n / sin θ) D`, solved by
/// `S = 2 C₁ sin θ tan^n(θ/2)` and `D = 2 C₂ sin θ cot^n(θ/2)` (`d/dθ ln tan(θ/2) = 1/sin θ`).
#[derive(Clone, Debug)]
pub struct Decoupling {
    /// `ODE 1 - ODE 2` (the first-order equation with `W` eliminated).
    pub eliminated: Expr,
    /// `(ODE 1 - ODE 2) + ODE 3` in `S = U + V`, `D = U - V`: only `S` appears.
    pub sum: Expr,
    /// `(ODE 1 - ODE 2) - ODE 3` in `S`, `D`: only `D` appears.
    pub difference: Expr,
    /// `S / (2 C₁) = sin θ tan^n(θ/2)`.
    pub sum_solution: ThetaFn,
    /// `D / (2 C₂) = sin θ cot^n(θ/2)`.
    pub difference_solution: ThetaFn,
    /// `true` when the sum holds no `D`, the difference no `S`, and both solutions satisfy them
    /// exactly.
    pub checked: bool,
}

fn profile(name: &str, d_theta: u8) -> Symbol {
    Symbol::Profile {
        name: name.into(),
        d_theta,
    }
}

/// Decouples and solves the inextensional ODEs of order `n`.
pub fn decouple(odes: &InextensionalOdes, n: u32) -> Result<Decoupling, AlgebraError> {
    let eliminated = &odes.odes[0] - &odes.odes[1];
    let half = hrg_algebra::q(1, 2);
    let to_sd = |e: &Expr| {
        e.substitute(&|s| match s {
            Symbol::Profile { name, d_theta } if name == "U" || name == "V" => {
                let sgn = if name == "U" { 1 } else { -1 };
                let sv = Expr::sym(profile("S", *d_theta));
                let dv = Expr::sym(profile("D", *d_theta));
                Some((&sv + &dv.scale(&hrg_algebra::qi(sgn))).scale(&half))
            }
            _ => None,
        })
    };
    let sum = to_sd(&(&eliminated + &odes.odes[2]))?;
    let difference = to_sd(&(&eliminated - &odes.odes[2]))?;
    let has = |e: &Expr, name: &str| {
        e.symbols()
            .iter()
            .any(|s| matches!(s, Symbol::Profile { name: m, .. } if m == name))
    };
    let sum_solution = &ThetaFn::sin() * &ThetaFn::tan_half_pow(n as i64);
    let difference_solution = &ThetaFn::sin() * &ThetaFn::tan_half_pow(-(n as i64));
    let solve =
        |e: &Expr, name: &str, f: &ThetaFn| substitute_profiles(e, &|m| (m == name).then_some(f));
    let checked = !has(&sum, "D")
        && !has(&difference, "S")
        && solve(&sum, "S", &sum_solution)?.is_zero()
        && solve(&difference, "D", &difference_solution)?.is_zero();
    Ok(Decoupling {
        eliminated,
        sum,
        difference,
        sum_solution,
        difference_solution,
        checked,
    })
}
