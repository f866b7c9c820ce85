//! Exact rational numbers.
//!
//! Every coefficient of the derivation is an element of Q, held as an arbitrary-precision
//! fraction (`num_rational::BigRational`) so that no step can overflow or round.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive};

/// An exact rational number (arbitrary precision, always in lowest terms).
pub type Q = BigRational;

/// The rational `n / d`. `d` must be non-zero (a programming error otherwise).
pub fn q(n: i64, d: i64) -> Q {
    assert!(d != 0, "rational with zero denominator");
    Q::new(BigInt::from(n), BigInt::from(d))
}

/// The integer `n` as a rational.
pub fn qi(n: i64) -> Q {
    Q::from_integer(BigInt::from(n))
}

/// The nearest `f64` of an exact rational (`num-rational` rounds large ratios correctly).
pub fn to_f64(x: &Q) -> f64 {
    x.to_f64().unwrap_or(f64::NAN)
}

/// Plain-text form: `3`, `-3/2`.
pub fn text(x: &Q) -> String {
    if x.denom().is_one() {
        x.numer().to_string()
    } else {
        format!("{}/{}", x.numer(), x.denom())
    }
}

/// LaTeX form: `3`, `-\frac{3}{2}`.
pub fn latex(x: &Q) -> String {
    if x.denom().is_one() {
        x.numer().to_string()
    } else if x.is_negative() {
        format!("-\\frac{{{}}}{{{}}}", -x.numer(), x.denom())
    } else {
        format!("\\frac{{{}}}{{{}}}", x.numer(), x.denom())
    }
}
