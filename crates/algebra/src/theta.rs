//! Theta-functions: the ring `Q[t, 1/t, 1/(1+t^2)]` with `t = tan(θ/2)`.
//!
//! Definition. With `t = tan(θ/2)` one has `sin θ = 2t/(1+t^2)`, `cos θ = (1-t^2)/(1+t^2)`,
//! `tan^n(θ/2) = t^n` and `d/dθ = (1+t^2)/2 · d/dt`. Every meridian factor of the derivation
//! (Lamé parameter `R sin θ` and its inverse, `cot θ`, Rayleigh's functions and all their
//! derivatives) is an element of `Q[t, 1/t, 1/(1+t^2)]`, and the ring is closed under `d/dθ`
//! (physics brief, section 3).
//!
//! Canonical form. An element is held as `N(t) / (t^a (1+t^2)^b)` with `a, b >= 0`,
//! `t ∤ N` when `a > 0` and `(1+t^2) ∤ N` when `b > 0`; zero is `0 / 1`. Two elements are equal
//! exactly when their canonical forms are equal, so `==` is an exact zero test.

use crate::poly::Poly;
use crate::rational::{Q, q, qi};
use num_traits::{One, Zero};
use std::ops::{Add, Mul, Neg, Sub};

/// An element `N(t) / (t^a (1+t^2)^b)` of `Q[t, 1/t, 1/(1+t^2)]`, `t = tan(θ/2)`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ThetaFn {
    num: Poly,
    a: u32,
    b: u32,
}

impl Default for ThetaFn {
    fn default() -> Self {
        ThetaFn::zero()
    }
}

impl ThetaFn {
    /// Builds `num / (t^a (1+t^2)^b)` and brings it to canonical form.
    pub fn from_parts(num: Poly, a: u32, b: u32) -> Self {
        let mut f = ThetaFn { num, a, b };
        f.normalise();
        f
    }

    /// Builds `num · t^k / (1+t^2)^b` for a possibly negative `k`.
    pub fn from_laurent(num: Poly, k: i64, b: u32) -> Self {
        if k >= 0 {
            ThetaFn::from_parts(num.shift_up(k as usize), 0, b)
        } else {
            ThetaFn::from_parts(num, (-k) as u32, b)
        }
    }

    fn normalise(&mut self) {
        if self.num.is_zero() {
            self.a = 0;
            self.b = 0;
            return;
        }
        let v = (self.num.t_valuation() as u32).min(self.a);
        if v > 0 {
            self.num = self.num.shift_down(v as usize);
            self.a -= v;
        }
        while self.b > 0 {
            match self.num.div_exact_one_plus_t2() {
                Some(quo) => {
                    self.num = quo;
                    self.b -= 1;
                }
                None => break,
            }
        }
    }

    /// Zero.
    pub fn zero() -> Self {
        ThetaFn {
            num: Poly::zero(),
            a: 0,
            b: 0,
        }
    }

    /// The constant `c`.
    pub fn constant(c: Q) -> Self {
        ThetaFn::from_parts(Poly::constant(c), 0, 0)
    }

    /// The constant one.
    pub fn one() -> Self {
        ThetaFn::constant(Q::one())
    }

    /// `t = tan(θ/2)`.
    pub fn t() -> Self {
        ThetaFn::from_parts(Poly::monomial(Q::one(), 1), 0, 0)
    }

    /// `tan^k(θ/2) = t^k` for any integer `k` (negative powers are `cot^|k|(θ/2)`).
    pub fn tan_half_pow(k: i64) -> Self {
        ThetaFn::from_laurent(Poly::constant(Q::one()), k, 0)
    }

    /// `sin θ = 2t / (1+t^2)`.
    pub fn sin() -> Self {
        ThetaFn::from_parts(Poly::monomial(qi(2), 1), 0, 1)
    }

    /// `cos θ = (1-t^2) / (1+t^2)`.
    pub fn cos() -> Self {
        ThetaFn::from_parts(Poly::new(vec![qi(1), qi(0), qi(-1)]), 0, 1)
    }

    /// `1 / sin θ = (1+t^2) / (2t)`; `sin θ` is a unit of the ring.
    pub fn csc() -> Self {
        ThetaFn::from_parts(Poly::new(vec![q(1, 2), qi(0), q(1, 2)]), 1, 0)
    }

    /// `cot θ = cos θ / sin θ = (1-t^2) / (2t)`.
    pub fn cot() -> Self {
        ThetaFn::from_parts(Poly::new(vec![q(1, 2), qi(0), q(-1, 2)]), 1, 0)
    }

    /// Numerator `N(t)` of the canonical form.
    pub fn numerator(&self) -> &Poly {
        &self.num
    }

    /// Exponent `a` of `t` in the denominator.
    pub fn t_denominator(&self) -> u32 {
        self.a
    }

    /// Exponent `b` of `1+t^2` in the denominator.
    pub fn one_plus_t2_denominator(&self) -> u32 {
        self.b
    }

    /// Exact zero test.
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// `Some(c)` when the function is the constant `c`.
    pub fn as_constant(&self) -> Option<Q> {
        if self.a == 0 && self.b == 0 && self.num.degree().unwrap_or(0) == 0 {
            Some(self.num.coeff(0))
        } else {
            None
        }
    }

    /// Order at `t = 0`: the integer `v` with `f = t^v g`, `g(0)` finite and non-zero.
    pub fn valuation_at_zero(&self) -> i64 {
        self.num.t_valuation() as i64 - self.a as i64
    }

    /// Order at `t = ∞`: `f ~ c t^d` for large `t`.
    pub fn order_at_infinity(&self) -> i64 {
        self.num.degree().unwrap_or(0) as i64 - self.a as i64 - 2 * self.b as i64
    }

    /// Multiplies by a rational.
    pub fn scale(&self, c: &Q) -> Self {
        if c.is_zero() {
            return ThetaFn::zero();
        }
        // a non-zero factor keeps the canonical form canonical
        ThetaFn {
            num: self.num.scale(c),
            a: self.a,
            b: self.b,
        }
    }

    /// `f^k`.
    pub fn pow(&self, k: u32) -> Self {
        let mut out = ThetaFn::one();
        for _ in 0..k {
            out = &out * self;
        }
        out
    }

    /// `d/dθ = (1+t^2)/2 · d/dt`. For `f = N t^{-a} (1+t^2)^{-b}`:
    /// `df/dθ = [t(1+t^2) N' - a(1+t^2) N - 2b t^2 N] / (2 t^{a+1} (1+t^2)^b)`.
    pub fn d_theta(&self) -> Self {
        if self.is_zero() {
            return ThetaFn::zero();
        }
        let n = &self.num;
        let f = Poly::one_plus_t2();
        let t = Poly::monomial(Q::one(), 1);
        let term1 = &(&t * &f) * &n.derivative();
        let term2 = (&f * n).scale(&qi(self.a as i64));
        let term3 = n.shift_up(2).scale(&qi(2 * self.b as i64));
        let top = &(&term1 - &term2) - &term3;
        ThetaFn::from_parts(top.scale(&q(1, 2)), self.a + 1, self.b)
    }

    /// Value at the meridian angle `theta` (radians), through `t = tan(θ/2)`.
    pub fn eval(&self, theta: f64) -> f64 {
        self.eval_t((theta / 2.0).tan())
    }

    /// Value at a given `t`.
    pub fn eval_t(&self, t: f64) -> f64 {
        self.num.eval(t) / (t.powi(self.a as i32) * (1.0 + t * t).powi(self.b as i32))
    }

    /// Exact value at a rational `t` (`None` at a pole).
    pub fn eval_t_exact(&self, t: &Q) -> Option<Q> {
        let den = t.pow(self.a as i32) * (Q::one() + t * t).pow(self.b as i32);
        if den.is_zero() {
            return None;
        }
        Some(self.num.eval_q(t) / den)
    }

    fn common(&self, other: &ThetaFn) -> (Poly, Poly, u32, u32) {
        let a = self.a.max(other.a);
        let b = self.b.max(other.b);
        let lift = |g: &ThetaFn| -> Poly {
            g.num
                .shift_up((a - g.a) as usize)
                .times_one_plus_t2_pow(b - g.b)
        };
        (lift(self), lift(other), a, b)
    }
}

impl Add for &ThetaFn {
    type Output = ThetaFn;
    fn add(self, rhs: &ThetaFn) -> ThetaFn {
        if self.is_zero() {
            return rhs.clone();
        }
        if rhs.is_zero() {
            return self.clone();
        }
        if self.a == rhs.a && self.b == rhs.b {
            return ThetaFn::from_parts(&self.num + &rhs.num, self.a, self.b);
        }
        let (x, y, a, b) = self.common(rhs);
        ThetaFn::from_parts(&x + &y, a, b)
    }
}

impl Sub for &ThetaFn {
    type Output = ThetaFn;
    fn sub(self, rhs: &ThetaFn) -> ThetaFn {
        self + &(-rhs)
    }
}

impl Neg for &ThetaFn {
    type Output = ThetaFn;
    fn neg(self) -> ThetaFn {
        ThetaFn {
            num: -&self.num,
            a: self.a,
            b: self.b,
        }
    }
}

impl Mul for &ThetaFn {
    type Output = ThetaFn;
    fn mul(self, rhs: &ThetaFn) -> ThetaFn {
        if self.is_zero() || rhs.is_zero() {
            return ThetaFn::zero();
        }
        ThetaFn::from_parts(&self.num * &rhs.num, self.a + rhs.a, self.b + rhs.b)
    }
}

macro_rules! forward_owned {
    ($tr:ident, $m:ident) => {
        impl $tr for ThetaFn {
            type Output = ThetaFn;
            fn $m(self, rhs: ThetaFn) -> ThetaFn {
                (&self).$m(&rhs)
            }
        }
    };
}
forward_owned!(Add, add);
forward_owned!(Sub, sub);
forward_owned!(Mul, mul);

impl Neg for ThetaFn {
    type Output = ThetaFn;
    fn neg(self) -> ThetaFn {
        -&self
    }
}

/// A theta-function is an integrand of the quadrature crate: `f(θ)` through `t = tan(θ/2)`.
impl hrg_quadrature::Integrand for ThetaFn {
    fn value(&self, theta: f64) -> f64 {
        self.eval(theta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pythagoras_is_exactly_one() {
        let s = ThetaFn::sin();
        let c = ThetaFn::cos();
        assert_eq!(&(&s * &s) + &(&c * &c), ThetaFn::one());
        assert_eq!(&s * &ThetaFn::csc(), ThetaFn::one());
        assert_eq!(&ThetaFn::cos() * &ThetaFn::csc(), ThetaFn::cot());
    }

    #[test]
    fn derivatives_of_sin_and_cos() {
        assert_eq!(ThetaFn::sin().d_theta(), ThetaFn::cos());
        assert_eq!(ThetaFn::cos().d_theta(), -ThetaFn::sin());
        // d/dθ tan(θ/2) = (1 + tan^2(θ/2)) / 2
        let t = ThetaFn::t();
        let expect = (&ThetaFn::one() + &(&t * &t)).scale(&q(1, 2));
        assert_eq!(t.d_theta(), expect);
    }
}
