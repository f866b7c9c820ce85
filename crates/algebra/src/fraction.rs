//! Quotients of two expressions, kept as numerator and denominator in a normal form.
//!
//! Used for closed forms such as `K = (48 ln 2 - 32)/(60 ln 2 - 37)`: both sides are scaled by
//! one rational so that every constant coefficient is an integer with no common factor and
//! the first term of the denominator is positive. Equality is tested by cross-multiplication.

use crate::expr::Expr;
use crate::rational::Q;
use crate::render::{self, Style};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// `num / den`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fraction {
    /// Numerator.
    pub num: Expr,
    /// Denominator (non-zero).
    pub den: Expr,
}

fn constant_coeffs(e: &Expr) -> Option<Vec<Q>> {
    e.terms().map(|(_, _, c)| c.as_constant()).collect()
}

impl Fraction {
    /// `num / den` in normal form (scaled so that the coefficients are coprime integers).
    pub fn new(num: Expr, den: Expr) -> Fraction {
        let (Some(a), Some(b)) = (constant_coeffs(&num), constant_coeffs(&den)) else {
            // Coefficients that depend on θ₀: only make the first rendered term of the
            // denominator positive.
            let first = den
                .terms()
                .find(|(m, h, c)| !(m.is_one() && h.is_one() && c.as_constant().is_some()))
                .or_else(|| den.terms().next());
            let negative = first.is_some_and(|(_, _, c)| {
                crate::trig::render(c, Style::Text, &crate::trig::Angle::THETA0).negative
            });
            return if negative {
                Fraction {
                    num: -&num,
                    den: -&den,
                }
            } else {
                Fraction { num, den }
            };
        };
        let mut lcm = BigInt::one();
        for c in a.iter().chain(b.iter()) {
            lcm = lcm.lcm(&c.denom());
        }
        let mut gcd = BigInt::zero();
        for c in a.iter().chain(b.iter()) {
            let v = (c * Q::from_integer(lcm.clone())).to_integer();
            gcd = gcd.gcd(&v);
        }
        if gcd.is_zero() {
            return Fraction { num, den };
        }
        let mut s = Q::new(lcm, gcd);
        // The sign makes the first rendered term of the denominator positive (a constant term
        // renders last).
        let lead = den
            .terms()
            .find(|(m, _, _)| !m.is_one())
            .or_else(|| den.terms().next())
            .and_then(|(_, _, c)| c.as_constant());
        if lead.is_some_and(|x| x.is_negative()) {
            s = -s;
        }
        Fraction {
            num: num.scale(&s),
            den: den.scale(&s),
        }
    }

    /// The value of a quotient of constants (`ln 2`, `π`, functions of `θ₀`) for a pole angle.
    pub fn value(&self, lower: crate::integrate::PoleAngle) -> Result<f64, crate::AlgebraError> {
        Ok(crate::integrate::value(&self.num, lower)? / crate::integrate::value(&self.den, lower)?)
    }

    /// Exact equality by cross-multiplication.
    pub fn equals(&self, other: &Fraction) -> bool {
        &self.num * &other.den == &other.num * &self.den
    }

    /// Renders `(num)/(den)` (text) or `\frac{num}{den}` (LaTeX).
    pub fn render(&self, style: Style, opts: &render::Options) -> String {
        let n = render::expr_with(&self.num, style, opts);
        let d = render::expr_with(&self.den, style, opts);
        if self.den.as_rational().is_some_and(|x| x.is_one()) {
            return n;
        }
        match style {
            Style::Text => {
                let wrap = |s: String, e: &Expr| {
                    if e.len() > 1 || s.contains('/') {
                        format!("({s})")
                    } else {
                        s
                    }
                };
                format!("{} / {}", wrap(n, &self.num), wrap(d, &self.den))
            }
            Style::Latex => format!("\\frac{{{n}}}{{{d}}}"),
        }
    }
}
