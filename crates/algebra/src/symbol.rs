//! Named symbols of the derivation.
//!
//! Generalised coordinates and their time derivatives (`p, ṗ, p̈`), the case rate (`Ω, Ω̇`),
//! unknown displacement fields with their jets (`u, u_θ, w_θφ, u̇, ...`), time-independent
//! physical parameters (`R, h, E, ν, ρ, D, C`, harmonic amplitudes) and named constants
//! (`π, ln 2, θ₀`). The variant order fixes the canonical order of factors in a monomial (and so
//! the order of terms); products are displayed in the physicist's order of
//! `render::reading_factors` (`π ρ h R²`).

use std::fmt;

/// A printable name: its plain-text and LaTeX spellings.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Name {
    /// Unicode text, e.g. `ν`.
    pub text: String,
    /// LaTeX, e.g. `\nu`.
    pub latex: String,
}

impl Name {
    /// A name with explicit spellings.
    pub fn new(text: &str, latex: &str) -> Self {
        Name {
            text: text.into(),
            latex: latex.into(),
        }
    }

    /// A name whose LaTeX spelling is derived from the text (Greek letters and subscripts).
    pub fn auto(text: &str) -> Self {
        Name::new(text, &latex_of(text))
    }
}

fn latex_of(text: &str) -> String {
    let greek = [
        ("α", "\\alpha"),
        ("β", "\\beta"),
        ("γ", "\\gamma"),
        ("ε", "\\varepsilon"),
        ("θ", "\\theta"),
        ("κ", "\\kappa"),
        ("ν", "\\nu"),
        ("ρ", "\\rho"),
        ("π", "\\pi"),
        ("φ", "\\varphi"),
        ("χ", "\\chi"),
        ("ω", "\\omega"),
        ("Ω", "\\Omega"),
        ("Π", "\\Pi"),
        ("υ", "\\upsilon"),
    ];
    let (base, sub) = match text.split_once('_') {
        Some((b, s)) => (b, Some(s)),
        None => (text, None),
    };
    let mut out = String::new();
    for ch in base.chars() {
        let s = ch.to_string();
        match greek.iter().find(|(g, _)| *g == s) {
            Some((_, l)) => {
                out.push_str(l);
                out.push(' ');
            }
            None => out.push(ch),
        }
    }
    let mut out = out.trim_end().to_string();
    if let Some(s) = sub {
        let mut sub_l = String::new();
        for ch in s.chars() {
            let st = ch.to_string();
            match greek.iter().find(|(g, _)| *g == st) {
                Some((_, l)) => sub_l.push_str(l),
                None => sub_l.push(ch),
            }
        }
        out = format!("{out}_{{{sub_l}}}");
    }
    out
}

/// The part of a density harmonic that a [`Symbol::Density`] amplitude stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DensityPart {
    /// `ε₀`, the uniform shift (`k = 0`).
    Shift,
    /// `a_k = ε_k cos kφ_k`.
    Cos,
    /// `b_k = ε_k sin kφ_k`.
    Sin,
}

/// The independent variables that a symbol may depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    /// Meridian angle `θ`.
    Theta,
    /// Circumferential angle `φ`.
    Phi,
    /// Time `t`.
    Time,
}

/// A symbol of the derivation.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Symbol {
    /// A named constant: `π`, `ln 2`, `θ₀`, `ln tan(θ₀/2)`, ...
    Const(Name),
    /// A time-independent physical parameter: `R`, `h`, `E`, `ν`, `ρ`, `D`, `C`, `ε_4`, ...
    Param(Name),
    /// A density-harmonic amplitude of `ρ(φ) = ρ₀ [1 + ε₀ + Σ (a_k cos kφ + b_k sin kφ)]`.
    Density {
        /// Which amplitude.
        part: DensityPart,
        /// The order `k` (0 for the shift).
        k: u32,
    },
    /// The case rate `Ω` (`dt = 0`) and its time derivatives.
    Rate {
        /// Order of the time derivative.
        dt: u8,
    },
    /// A generalised coordinate (`p`, `q`) and its time derivatives.
    Coord {
        /// `p` or `q`.
        name: String,
        /// Order of the time derivative.
        dt: u8,
    },
    /// A field of `(θ, φ, t)` with its partial derivatives (a jet): `u`, `u_θ`, `w_θφ`, `u̇`.
    Field {
        /// `u`, `v` or `w`.
        name: String,
        /// Order of `∂/∂θ`.
        d_theta: u8,
        /// Order of `∂/∂φ`.
        d_phi: u8,
        /// Order of `∂/∂t`.
        dt: u8,
    },
    /// An unknown meridian profile of `θ` alone (Rayleigh's `U, V, W`) and its derivatives.
    Profile {
        /// `U`, `V` or `W`.
        name: String,
        /// Order of `d/dθ`.
        d_theta: u8,
    },
}

impl Symbol {
    /// A physical parameter with an automatic LaTeX spelling.
    pub fn param(text: &str) -> Self {
        Symbol::Param(Name::auto(text))
    }

    /// A named constant with explicit spellings.
    pub fn constant(text: &str, latex: &str) -> Self {
        Symbol::Const(Name::new(text, latex))
    }

    /// `π`.
    pub fn pi() -> Self {
        Symbol::constant("π", "\\pi")
    }

    /// `ln 2`.
    pub fn ln2() -> Self {
        Symbol::constant("ln 2", "\\ln 2")
    }

    /// `θ₀`, the pole (stem) angle.
    pub fn theta0() -> Self {
        Symbol::constant("θ₀", "\\theta_0")
    }

    /// `ln(1 + cos θ₀)`: the logarithm the definite θ-integrals contain for a pole angle
    /// `θ₀ > 0` (`ln 2 + 2 ln cos(θ₀/2)`; `ln 2` at the closed pole).
    pub fn ln_one_plus_cos_theta0() -> Self {
        Symbol::constant("ln(1 + cos θ₀)", "\\ln(1 + \\cos\\theta_0)")
    }

    /// `ln(1 - cos θ₀)` (from `ln tan(θ₀/2) = [ln(1 - cos θ₀) - ln(1 + cos θ₀)]/2`; it diverges
    /// at the closed pole).
    pub fn ln_one_minus_cos_theta0() -> Self {
        Symbol::constant("ln(1 - cos θ₀)", "\\ln(1 - \\cos\\theta_0)")
    }

    /// A generalised coordinate.
    pub fn coord(name: &str) -> Self {
        Symbol::Coord {
            name: name.into(),
            dt: 0,
        }
    }

    /// The case rate `Ω`.
    pub fn rate() -> Self {
        Symbol::Rate { dt: 0 }
    }

    /// A displacement field (no derivatives).
    pub fn field(name: &str) -> Self {
        Symbol::Field {
            name: name.into(),
            d_theta: 0,
            d_phi: 0,
            dt: 0,
        }
    }

    /// The derivative of this symbol with respect to `var`, or `None` when it does not depend
    /// on `var` (parameters and constants depend on nothing; coordinates and `Ω` on time only).
    pub fn derivative(&self, var: Var) -> Option<Symbol> {
        match (self, var) {
            (Symbol::Rate { dt }, Var::Time) => Some(Symbol::Rate { dt: dt + 1 }),
            (Symbol::Coord { name, dt }, Var::Time) => Some(Symbol::Coord {
                name: name.clone(),
                dt: dt + 1,
            }),
            (
                Symbol::Field {
                    name,
                    d_theta,
                    d_phi,
                    dt,
                },
                v,
            ) => {
                let (a, b, c) = match v {
                    Var::Theta => (d_theta + 1, *d_phi, *dt),
                    Var::Phi => (*d_theta, d_phi + 1, *dt),
                    Var::Time => (*d_theta, *d_phi, dt + 1),
                };
                Some(Symbol::Field {
                    name: name.clone(),
                    d_theta: a,
                    d_phi: b,
                    dt: c,
                })
            }
            (Symbol::Profile { name, d_theta }, Var::Theta) => Some(Symbol::Profile {
                name: name.clone(),
                d_theta: d_theta + 1,
            }),
            _ => None,
        }
    }

    /// An unknown meridian profile `U(θ)`.
    pub fn profile(name: &str) -> Self {
        Symbol::Profile {
            name: name.into(),
            d_theta: 0,
        }
    }

    /// Plain-text spelling: `ṗ`, `Ω̇`, `u_θφ`, `ẇ`.
    pub fn text(&self) -> String {
        self.spell(&TEXT)
    }

    /// LaTeX spelling: `\dot{p}`, `\dot{\Omega}`, `u_{\theta\varphi}`.
    pub fn latex(&self) -> String {
        self.spell(&LATEX)
    }

    fn spell(&self, sp: &Spelling) -> String {
        match self {
            Symbol::Const(n) | Symbol::Param(n) => (sp.name)(n),
            Symbol::Density { part, k } => match part {
                DensityPart::Shift => sp.eps0.into(),
                DensityPart::Cos => (sp.sub)("a", &k.to_string()),
                DensityPart::Sin => (sp.sub)("b", &k.to_string()),
            },
            Symbol::Rate { dt } => (sp.dotted)(sp.omega, *dt),
            Symbol::Coord { name, dt } => (sp.dotted)(name, *dt),
            Symbol::Field {
                name,
                d_theta,
                d_phi,
                dt,
            } => {
                let base = (sp.dotted)(name, *dt);
                if d_theta + d_phi == 0 {
                    base
                } else {
                    let jet = format!(
                        "{}{}",
                        sp.theta.repeat(*d_theta as usize),
                        sp.phi.repeat(*d_phi as usize)
                    );
                    (sp.sub)(&base, &jet)
                }
            }
            Symbol::Profile { name, d_theta } => {
                format!("{name}{}", sp.prime.repeat(*d_theta as usize))
            }
        }
    }
}

/// How one output style spells the parts of a symbol.
struct Spelling {
    name: fn(&Name) -> String,
    sub: fn(&str, &str) -> String,
    dotted: fn(&str, u8) -> String,
    eps0: &'static str,
    omega: &'static str,
    theta: &'static str,
    phi: &'static str,
    prime: &'static str,
}

const TEXT: Spelling = Spelling {
    name: |n| n.text.clone(),
    sub: |b, s| format!("{b}_{s}"),
    dotted,
    eps0: "ε₀",
    omega: "Ω",
    theta: "θ",
    phi: "φ",
    prime: "′",
};

const LATEX: Spelling = Spelling {
    name: |n| n.latex.clone(),
    sub: |b, s| format!("{b}_{{{s}}}"),
    dotted: dotted_latex,
    eps0: "\\varepsilon_0",
    omega: "\\Omega",
    theta: "\\theta",
    phi: "\\varphi",
    prime: "'",
};

fn dotted(base: &str, dt: u8) -> String {
    match dt {
        0 => base.to_string(),
        1 => format!("{base}\u{307}"),
        2 => format!("{base}\u{308}"),
        k => format!("{base}^({k})"),
    }
}

fn dotted_latex(base: &str, dt: u8) -> String {
    match dt {
        0 => base.to_string(),
        1 => format!("\\dot{{{base}}}"),
        2 => format!("\\ddot{{{base}}}"),
        k => format!("{base}^{{({k})}}"),
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings() {
        let p = Symbol::coord("p").derivative(Var::Time).unwrap();
        assert_eq!(p.text(), "p\u{307}");
        assert_eq!(p.latex(), "\\dot{p}");
        let w = Symbol::field("w")
            .derivative(Var::Theta)
            .unwrap()
            .derivative(Var::Phi)
            .unwrap();
        assert_eq!(w.text(), "w_θφ");
        assert_eq!(w.latex(), "w_{\\theta\\varphi}");
        assert_eq!(Symbol::param("ε_4").latex(), "\\varepsilon_{4}");
        assert!(Symbol::param("R").derivative(Var::Time).is_none());
    }
}
