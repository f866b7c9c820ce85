//! Univariate polynomials over Q in the half-angle variable `t = tan(θ/2)`.
//!
//! The numerator of every theta-function of the derivation is such a polynomial
//! (see [`crate::theta`]). Coefficients are stored from the constant term up, with no trailing
//! zeros, so equal polynomials have equal representations.

use crate::rational::{Q, qi, to_f64};
use num_traits::{One, Zero};
use std::ops::{Add, Mul, Neg, Sub};

/// A polynomial `c0 + c1 t + c2 t^2 + ...` with exact rational coefficients.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Poly {
    coeffs: Vec<Q>,
}

impl Poly {
    /// Builds a polynomial from its coefficients (constant term first) and normalises it.
    pub fn new(coeffs: Vec<Q>) -> Self {
        let mut p = Poly { coeffs };
        p.trim();
        p
    }

    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly { coeffs: Vec::new() }
    }

    /// The constant polynomial `c`.
    pub fn constant(c: Q) -> Self {
        Poly::new(vec![c])
    }

    /// The monomial `c t^k`.
    pub fn monomial(c: Q, k: usize) -> Self {
        let mut v = vec![Q::zero(); k + 1];
        v[k] = c;
        Poly::new(v)
    }

    /// `1 + t^2`, the factor whose powers form the second kind of denominator.
    pub fn one_plus_t2() -> Self {
        Poly::new(vec![Q::one(), Q::zero(), Q::one()])
    }

    fn trim(&mut self) {
        while self.coeffs.last().is_some_and(|c| c.is_zero()) {
            self.coeffs.pop();
        }
    }

    /// Coefficients, constant term first (empty for zero).
    pub fn coeffs(&self) -> &[Q] {
        &self.coeffs
    }

    /// Coefficient of `t^k` (zero beyond the degree).
    pub fn coeff(&self, k: usize) -> Q {
        self.coeffs.get(k).cloned().unwrap_or_else(Q::zero)
    }

    /// `true` for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// Degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }

    /// Leading coefficient (zero for the zero polynomial).
    pub fn leading(&self) -> Q {
        self.coeffs.last().cloned().unwrap_or_else(Q::zero)
    }

    /// Multiplies by a rational.
    pub fn scale(&self, c: &Q) -> Self {
        if c.is_zero() {
            return Poly::zero();
        }
        Poly::new(self.coeffs.iter().map(|x| x * c).collect())
    }

    /// Multiplies by `t^k`.
    pub fn shift_up(&self, k: usize) -> Self {
        if self.is_zero() {
            return Poly::zero();
        }
        let mut v = vec![Q::zero(); k];
        v.extend(self.coeffs.iter().cloned());
        Poly::new(v)
    }

    /// Number of factors `t` dividing the polynomial (its t-adic valuation); 0 for zero.
    pub fn t_valuation(&self) -> usize {
        self.coeffs.iter().take_while(|c| c.is_zero()).count()
    }

    /// Divides by `t^k`; the caller guarantees that `t^k` divides.
    pub fn shift_down(&self, k: usize) -> Self {
        Poly::new(self.coeffs.iter().skip(k).cloned().collect())
    }

    /// `d/dt`.
    pub fn derivative(&self) -> Self {
        Poly::new(
            self.coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| c * qi(k as i64))
                .collect(),
        )
    }

    /// Euclidean division: `(quotient, remainder)` with `deg remainder < deg divisor`.
    /// Returns `None` when the divisor is zero.
    pub fn div_rem(&self, divisor: &Poly) -> Option<(Poly, Poly)> {
        let dd = divisor.degree()?;
        let lead = divisor.leading();
        let mut rem = self.coeffs.clone();
        let mut quot = vec![Q::zero(); rem.len().saturating_sub(dd)];
        while rem.len() > dd && !rem.is_empty() {
            let k = rem.len() - 1 - dd;
            let c = rem.last().cloned().unwrap_or_else(Q::zero) / &lead;
            if !c.is_zero() {
                for (i, dc) in divisor.coeffs.iter().enumerate() {
                    rem[k + i] -= &c * dc;
                }
                quot[k] = c;
            }
            rem.pop();
        }
        Some((Poly::new(quot), Poly::new(rem)))
    }

    /// Extended Euclid: `(g, x, y)` with `x a + y b = g`, `g` monic, for non-zero inputs.
    pub fn gcd_ext(a: &Poly, b: &Poly) -> (Poly, Poly, Poly) {
        let (mut r0, mut r1) = (a.clone(), b.clone());
        let (mut s0, mut s1) = (Poly::constant(Q::one()), Poly::zero());
        let (mut t0, mut t1) = (Poly::zero(), Poly::constant(Q::one()));
        while !r1.is_zero() {
            let (quo, rem) = r0.div_rem(&r1).expect("non-zero divisor");
            r0 = std::mem::replace(&mut r1, rem);
            let s2 = &s0 - &(&quo * &s1);
            s0 = std::mem::replace(&mut s1, s2);
            let t2 = &t0 - &(&quo * &t1);
            t0 = std::mem::replace(&mut t1, t2);
        }
        let lead = r0.leading();
        if lead.is_zero() {
            return (r0, s0, t0);
        }
        let inv = Q::one() / lead;
        (r0.scale(&inv), s0.scale(&inv), t0.scale(&inv))
    }

    /// `p (1+t^2)^k`, by shifted additions.
    pub fn times_one_plus_t2_pow(&self, k: u32) -> Poly {
        let mut v = self.coeffs.clone();
        for _ in 0..k {
            if v.is_empty() {
                break;
            }
            // (1+t^2) p: c_i += c_{i-2}, from the top down
            v.push(Q::zero());
            v.push(Q::zero());
            for i in (2..v.len()).rev() {
                if !v[i - 2].is_zero() {
                    let add = v[i - 2].clone();
                    v[i] += add;
                }
            }
        }
        Poly { coeffs: v }
    }

    /// `p / (1+t^2)` when `1+t^2` divides `p` (`None` otherwise, and for zero). The quotient
    /// follows from `c_k = q_k + q_{k-2}` from the top down, with subtractions only.
    pub fn div_exact_one_plus_t2(&self) -> Option<Poly> {
        let n = self.coeffs.len();
        if n < 3 || !self.vanishes_at_i() {
            return None;
        }
        let mut quo = vec![Q::zero(); n - 2];
        for k in (0..n - 2).rev() {
            // q_k = c_{k+2} - q_{k+2}
            quo[k] = match quo.get(k + 2) {
                Some(above) => &self.coeffs[k + 2] - above,
                None => self.coeffs[k + 2].clone(),
            };
        }
        // the remainder c_1 - q_1, c_0 - q_0 must vanish
        let r1 = match quo.get(1) {
            Some(q1) => *q1 == self.coeffs[1],
            None => self.coeffs[1].is_zero(),
        };
        if r1 && quo[0] == self.coeffs[0] {
            Some(Poly { coeffs: quo })
        } else {
            None
        }
    }

    /// `p(i) = 0` (`i² = -1`): `c0 - c2 + c4 - ... = 0` and `c1 - c3 + c5 - ... = 0`, the test
    /// of divisibility by the irreducible `1+t^2`, without a division.
    fn vanishes_at_i(&self) -> bool {
        let mut re = Q::zero();
        let mut im = Q::zero();
        for (k, c) in self.coeffs.iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            let part = if k % 2 == 0 { &mut re } else { &mut im };
            if k % 4 < 2 {
                *part += c;
            } else {
                *part -= c;
            }
        }
        re.is_zero() && im.is_zero()
    }

    /// Value at a rational point.
    pub fn eval_q(&self, x: &Q) -> Q {
        self.coeffs
            .iter()
            .rev()
            .fold(Q::zero(), |acc, c| acc * x + c)
    }

    /// Value at a real point (Horner's scheme).
    pub fn eval(&self, x: f64) -> f64 {
        self.coeffs
            .iter()
            .rev()
            .fold(0.0, |acc, c| acc * x + to_f64(c))
    }

    /// `true` when every Bernstein coefficient of `p` on `[0, 1]` is non-negative, which
    /// implies `p(x) >= 0` for `0 <= x <= 1` (a sufficient, exact test).
    ///
    /// Definition: for `p = Σ a_i x^i` of degree `d`, `p = Σ_k b_k C(d,k) x^k (1 - x)^(d-k)`
    /// with `b_k = Σ_{i<=k} C(k,i)/C(d,i) a_i`; the basis functions are non-negative on
    /// `[0, 1]`. `false` for the zero polynomial. Reference: Farouki, "The Bernstein
    /// polynomial basis: a centennial retrospective", CAGD 29 (2012), §3.
    pub fn bernstein_nonnegative_on_unit_interval(&self) -> bool {
        let Some(d) = self.degree() else {
            return false;
        };
        let binom = |n: usize, k: usize| -> Q {
            (0..k).fold(Q::one(), |acc, i| {
                acc * qi((n - i) as i64) / qi((i + 1) as i64)
            })
        };
        (0..=d).all(|k| {
            let b = (0..=k).fold(Q::zero(), |acc, i| {
                acc + binom(k, i) / binom(d, i) * &self.coeffs[i]
            });
            b >= Q::zero()
        })
    }

    /// `p^k`.
    pub fn pow(&self, k: u32) -> Poly {
        let mut out = Poly::constant(Q::one());
        for _ in 0..k {
            out = &out * self;
        }
        out
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, rhs: &Poly) -> Poly {
        let (long, short) = if self.coeffs.len() >= rhs.coeffs.len() {
            (self, rhs)
        } else {
            (rhs, self)
        };
        let mut v = long.coeffs.clone();
        for (x, y) in v.iter_mut().zip(&short.coeffs) {
            if !y.is_zero() {
                *x += y;
            }
        }
        Poly::new(v)
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        let n = self.coeffs.len().max(rhs.coeffs.len());
        Poly::new((0..n).map(|k| self.coeff(k) - rhs.coeff(k)).collect())
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        Poly::new(self.coeffs.iter().map(|c| -c).collect())
    }
}

impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, rhs: &Poly) -> Poly {
        if self.is_zero() || rhs.is_zero() {
            return Poly::zero();
        }
        let mut v = vec![Q::zero(); self.coeffs.len() + rhs.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in rhs.coeffs.iter().enumerate() {
                v[i + j] += a * b;
            }
        }
        Poly::new(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rational::q;

    #[test]
    fn division_reconstructs() {
        let a = Poly::new(vec![qi(3), qi(-2), qi(0), qi(5), qi(1)]);
        let b = Poly::new(vec![qi(1), qi(0), qi(1)]);
        let (quo, rem) = a.div_rem(&b).unwrap();
        assert!(rem.degree().unwrap_or(0) < 2);
        assert_eq!(&(&quo * &b) + &rem, a);
    }

    #[test]
    fn one_plus_t2_multiplication_and_exact_division() {
        let f = Poly::one_plus_t2();
        let polys = [
            Poly::new(vec![qi(3), qi(-2), qi(0), qi(5), qi(1)]),
            Poly::new(vec![q(1, 2)]),
            Poly::new(vec![qi(0), qi(1)]),
            Poly::new(vec![qi(1), qi(7), qi(1)]),
            Poly::new(vec![qi(1), qi(0), qi(1)]),
        ];
        for p in &polys {
            for k in 0..3 {
                let lifted = p.times_one_plus_t2_pow(k);
                assert_eq!(lifted, p * &f.pow(k));
            }
            let by_division = p
                .div_rem(&f)
                .and_then(|(quo, rem)| rem.is_zero().then_some(quo));
            assert_eq!(p.div_exact_one_plus_t2(), by_division, "{p:?}");
            assert_eq!((p * &f).div_exact_one_plus_t2().as_ref(), Some(p));
        }
        assert_eq!(Poly::zero().div_exact_one_plus_t2(), None);
        // 1 + t + t^2 and 1 + t^3 are not multiples of 1 + t^2
        assert_eq!(
            Poly::new(vec![qi(1), qi(0), qi(0), qi(1)]).div_exact_one_plus_t2(),
            None
        );
    }

    #[test]
    fn gcd_ext_of_coprime_factors_is_one() {
        let a = Poly::monomial(qi(1), 3);
        let b = Poly::one_plus_t2().pow(2);
        let (g, x, y) = Poly::gcd_ext(&a, &b);
        assert_eq!(g, Poly::constant(qi(1)));
        assert_eq!(&(&x * &a) + &(&y * &b), g);
        assert_eq!(Poly::new(vec![q(1, 2), q(-1, 3)]).eval_q(&qi(3)), q(-1, 2));
    }
}
