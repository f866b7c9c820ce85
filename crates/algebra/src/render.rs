//! Deterministic rendering of expressions as plain Unicode text and as LaTeX.
//!
//! Terms appear in the canonical order of [`Expr`]; each term reads
//! `coefficient(θ) · constants · parameters · Ω · coordinates · harmonic(φ)`, with the
//! coefficient in the trigonometric form of [`crate::trig`]. Exponents are superscripts in
//! text (`R²`, `R⁻²`) and `^{..}` in LaTeX. Equal expressions render identically.

use crate::expr::{Expr, Monomial};
use crate::rational::{self, Q};
use crate::symbol::Symbol;
use crate::trig::{self, Angle};
use num_traits::One;

/// Output style.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Style {
    /// Plain Unicode text (terminal, snapshots).
    Text,
    /// LaTeX math (docs).
    Latex,
}

impl Style {
    /// A rational number.
    pub fn rational(self, x: &Q) -> String {
        match self {
            Style::Text => rational::text(x),
            Style::Latex => rational::latex(x),
        }
    }

    /// The separator between juxtaposed factors.
    pub fn product_sep(self) -> &'static str {
        match self {
            Style::Text => " ",
            Style::Latex => "\\,",
        }
    }

    /// A symbol.
    pub fn symbol(self, s: &Symbol) -> String {
        match self {
            Style::Text => s.text(),
            Style::Latex => s.latex(),
        }
    }

    /// `x^e` for a rendered base.
    pub fn power(self, base: &str, e: i32) -> String {
        if e == 1 {
            return base.to_string();
        }
        match self {
            Style::Text => format!("{base}{}", superscript(e as i64)),
            Style::Latex => {
                if base.contains('^') || base.starts_with("\\dot") || base.starts_with("\\ddot") {
                    format!("{{{base}}}^{{{e}}}")
                } else {
                    format!("{base}^{{{e}}}")
                }
            }
        }
    }
}

/// Unicode superscript digits for an integer exponent (`²`, `⁻¹`).
pub fn superscript(n: i64) -> String {
    const D: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if n < 0 {
        s.push('⁻');
    }
    for ch in n.unsigned_abs().to_string().chars() {
        s.push(D[ch.to_digit(10).unwrap_or(0) as usize]);
    }
    s
}

/// Renders a monomial (`ρ h R² ṗ`); empty for 1.
pub fn monomial(m: &Monomial, style: Style) -> String {
    m.factors()
        .map(|(s, e)| {
            let b = style.symbol(s);
            let b = if style == Style::Text && b.contains(' ') {
                format!("({b})")
            } else {
                b
            };
            style.power(&b, e)
        })
        .collect::<Vec<_>>()
        .join(style.product_sep())
}

/// Options of [`terms_with`].
#[derive(Clone, Debug)]
pub struct Options {
    /// The angle's name in theta-coefficients (`θ`, or `θ₀` for integrated results).
    pub angle: Angle,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            angle: Angle::THETA,
        }
    }
}

/// The signed terms of `e`, each as `(negative, magnitude)`.
pub fn terms_with(e: &Expr, style: Style, opts: &Options) -> Vec<(bool, String)> {
    let mut out = Vec::new();
    for (m, h, c) in e.terms() {
        let r = trig::render(c, style, &opts.angle);
        let mut factors: Vec<String> = Vec::new();
        let mono = monomial(m, style);
        let harm = match style {
            Style::Text => h.text(),
            Style::Latex => h.latex(),
        };
        let others = !mono.is_empty() || !harm.is_empty();
        if !(r.unit && others) {
            if r.atomic {
                factors.push(r.body.clone());
            } else {
                factors.push(format!("({})", r.body));
            }
        }
        if !mono.is_empty() {
            factors.push(mono);
        }
        if !harm.is_empty() {
            factors.push(harm);
        }
        out.push((r.negative, factors.join(style.product_sep())));
    }
    out
}

/// Joins signed terms: `a + b - c`; `0` when empty.
pub fn join_terms(terms: &[(bool, String)]) -> String {
    if terms.is_empty() {
        return "0".into();
    }
    let mut s = String::new();
    for (i, (neg, body)) in terms.iter().enumerate() {
        match (i, neg) {
            (0, true) => s.push('-'),
            (0, false) => {}
            (_, true) => s.push_str(" - "),
            (_, false) => s.push_str(" + "),
        }
        s.push_str(body);
    }
    s
}

/// Renders `e` on one line.
pub fn expr(e: &Expr, style: Style) -> String {
    join_terms(&terms_with(e, style, &Options::default()))
}

/// Renders `e` with options (e.g. the angle `θ₀` for integrated results).
pub fn expr_with(e: &Expr, style: Style, opts: &Options) -> String {
    join_terms(&terms_with(e, style, opts))
}

/// Renders `e` grouped by its factors in the symbols selected by `pred`:
/// `(rest₁) key₁ + (rest₂) key₂ + ...`, e.g. the Lagrangian grouped by `ṗ², q̇², ṗ q, ...`.
pub fn collected(e: &Expr, pred: impl Fn(&Symbol) -> bool, style: Style, opts: &Options) -> String {
    let groups = e.collect(pred);
    let mut terms = Vec::new();
    for (key, rest) in &groups {
        let key_s = monomial(key, style);
        let rest_terms = terms_with(rest, style, opts);
        if key_s.is_empty() {
            terms.extend(rest_terms);
            continue;
        }
        if rest_terms.len() == 1 {
            let (neg, body) = &rest_terms[0];
            if body == "1" {
                terms.push((*neg, key_s));
            } else {
                terms.push((*neg, format!("{body}{}{key_s}", style.product_sep())));
            }
        } else {
            let inner = join_terms(&rest_terms);
            let paren = match style {
                Style::Text => format!("({inner})"),
                Style::Latex => format!("\\left({inner}\\right)"),
            };
            terms.push((false, format!("{paren}{}{key_s}", style.product_sep())));
        }
    }
    join_terms(&terms)
}

/// `true` when `x` is one (shorthand used by renderers).
pub fn is_one(x: &Q) -> bool {
    x.is_one()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fourier::Harmonic;
    use crate::theta::ThetaFn;

    #[test]
    fn renders_a_mode_shape() {
        let p = Expr::sym(Symbol::coord("p"));
        let q = Expr::sym(Symbol::coord("q"));
        let u = &Expr::theta(&ThetaFn::sin() * &ThetaFn::tan_half_pow(2))
            * &(&(&p * &Expr::harmonic(Harmonic::Cos(2)))
                + &(&q * &Expr::harmonic(Harmonic::Sin(2))));
        assert_eq!(
            expr(&u, Style::Text),
            "sin θ tan²(θ/2) p cos 2φ + sin θ tan²(θ/2) q sin 2φ"
        );
        assert_eq!(
            expr(&u, Style::Latex),
            "\\sin \\theta\\,\\tan^{2}\\frac{\\theta}{2}\\,p\\,\\cos 2\\varphi + \\sin \\theta\\,\\tan^{2}\\frac{\\theta}{2}\\,q\\,\\sin 2\\varphi"
        );
        let r = Expr::sym(Symbol::param("R"));
        let e = (&r * &r).scale(&crate::rational::q(-3, 2));
        assert_eq!(expr(&e, Style::Text), "-3/2 R²");
        assert_eq!(expr(&Expr::zero(), Style::Text), "0");
    }
}
