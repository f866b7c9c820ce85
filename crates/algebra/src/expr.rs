//! Expressions of the derivation: finite sums of
//! `c(θ) · H(φ) · s1^e1 s2^e2 ...` with `c` a [`ThetaFn`], `H` a [`Harmonic`] and `s_i`
//! [`Symbol`]s (integer exponents, negative ones allowed for parameters such as `1/R`).
//!
//! The representation is canonical: terms are keyed by (monomial, harmonic) in a sorted map,
//! coefficients are canonical theta-functions and zero terms are dropped. Two equal expressions
//! therefore have identical representations and render identically, and `==` is an exact
//! equality test.

use crate::error::AlgebraError;
use crate::fourier::Harmonic;
use crate::rational::{Q, qi};
use crate::symbol::{Symbol, Var};
use crate::theta::ThetaFn;
use num_traits::{One, Zero};
use std::collections::BTreeMap;
use std::collections::btree_map::Entry;
use std::ops::{Add, Mul, Neg, Sub};
use std::sync::Arc;

/// A product of symbols with non-zero integer exponents.
///
/// Held as the factors sorted by symbol, shared between copies (a monomial is copied into
/// every term it multiplies, so a copy is a reference count, not a copy of the symbols); the
/// order of monomials is that of their factor lists, as for a sorted map.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Monomial(Arc<[(Symbol, i32)]>);

impl Monomial {
    /// The empty product 1.
    pub fn one() -> Self {
        Monomial::default()
    }

    /// `s^e`.
    pub fn power(s: Symbol, e: i32) -> Self {
        if e == 0 {
            Monomial::one()
        } else {
            Monomial(Arc::from([(s, e)]))
        }
    }

    /// Builds a monomial from `(symbol, exponent)` pairs.
    pub fn from_pairs(pairs: impl IntoIterator<Item = (Symbol, i32)>) -> Self {
        let mut m = Monomial::one();
        for (s, e) in pairs {
            m = m.mul(&Monomial::power(s, e));
        }
        m
    }

    /// Exponent of `s` (0 when absent).
    pub fn exponent(&self, s: &Symbol) -> i32 {
        self.0.iter().find(|(x, _)| x == s).map_or(0, |(_, e)| *e)
    }

    /// Factors in canonical order.
    pub fn factors(&self) -> impl Iterator<Item = (&Symbol, i32)> {
        self.0.iter().map(|(s, e)| (s, *e))
    }

    /// `true` for the empty product.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// Product of two monomials (a merge of the sorted factor lists).
    pub fn mul(&self, other: &Monomial) -> Monomial {
        if other.is_one() {
            return self.clone();
        }
        if self.is_one() {
            return other.clone();
        }
        let (a, b) = (&self.0, &other.0);
        let mut out: Vec<(Symbol, i32)> = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let e = a[i].1 + b[j].1;
                    if e != 0 {
                        out.push((a[i].0.clone(), e));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Monomial(Arc::from(out))
    }

    /// Total degree in the symbols selected by `pred`.
    pub fn degree_in(&self, pred: impl Fn(&Symbol) -> bool) -> i32 {
        self.0
            .iter()
            .filter(|(s, _)| pred(s))
            .map(|(_, e)| *e)
            .sum()
    }

    /// Splits into (factors selected by `pred`, the rest).
    pub fn split(&self, pred: impl Fn(&Symbol) -> bool) -> (Monomial, Monomial) {
        if self.0.iter().all(|(s, _)| pred(s)) {
            return (self.clone(), Monomial::one());
        }
        if !self.0.iter().any(|(s, _)| pred(s)) {
            return (Monomial::one(), self.clone());
        }
        let (a, b): (Vec<_>, Vec<_>) = self.0.iter().cloned().partition(|(s, _)| pred(s));
        (Monomial(Arc::from(a)), Monomial(Arc::from(b)))
    }
}

/// A canonical sum of terms `c(θ) · H(φ) · monomial`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Default)]
pub struct Expr {
    terms: BTreeMap<(Monomial, Harmonic), ThetaFn>,
}

impl Expr {
    /// Zero.
    pub fn zero() -> Self {
        Expr::default()
    }

    /// The rational constant `c`.
    pub fn rational(c: Q) -> Self {
        Expr::theta(ThetaFn::constant(c))
    }

    /// The integer constant `n`.
    pub fn int(n: i64) -> Self {
        Expr::rational(qi(n))
    }

    /// A theta-function (no `φ`, no symbols).
    pub fn theta(f: ThetaFn) -> Self {
        Expr::term(f, Harmonic::ONE, Monomial::one())
    }

    /// A harmonic `cos kφ` / `sin kφ`.
    pub fn harmonic(h: Harmonic) -> Self {
        Expr::term(ThetaFn::one(), h, Monomial::one())
    }

    /// A symbol.
    pub fn sym(s: Symbol) -> Self {
        Expr::term(ThetaFn::one(), Harmonic::ONE, Monomial::power(s, 1))
    }

    /// A monomial.
    pub fn monomial(m: Monomial) -> Self {
        Expr::term(ThetaFn::one(), Harmonic::ONE, m)
    }

    /// A single term.
    pub fn term(c: ThetaFn, h: Harmonic, m: Monomial) -> Self {
        let mut e = Expr::zero();
        e.add_term(c, h, m);
        e
    }

    fn add_term(&mut self, c: ThetaFn, h: Harmonic, m: Monomial) {
        if c.is_zero() {
            return;
        }
        match self.terms.entry((m, h)) {
            Entry::Occupied(mut o) => {
                let sum = o.get() + &c;
                if sum.is_zero() {
                    o.remove();
                } else {
                    *o.get_mut() = sum;
                }
            }
            Entry::Vacant(v) => {
                v.insert(c);
            }
        }
    }

    /// Adds every term of `other` (consumed) in place.
    fn add_assign_terms(&mut self, other: Expr) {
        if self.terms.is_empty() {
            *self = other;
            return;
        }
        for ((m, h), c) in other.terms {
            self.add_term(c, h, m);
        }
    }

    /// Terms in canonical order: `(monomial, harmonic, coefficient)`.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, Harmonic, &ThetaFn)> {
        self.terms.iter().map(|((m, h), c)| (m, *h, c))
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Exact zero test.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// `true` for the empty sum (zero).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// `Some(c)` when the expression is the rational constant `c`.
    pub fn as_rational(&self) -> Option<Q> {
        match self.terms.len() {
            0 => Some(Q::zero()),
            1 => {
                let ((m, h), c) = self.terms.iter().next()?;
                if m.is_one() && h.is_one() {
                    c.as_constant()
                } else {
                    None
                }
            }
            _ => None,
        }
    }

    /// Multiplies by a rational.
    pub fn scale(&self, c: &Q) -> Expr {
        if c.is_zero() {
            return Expr::zero();
        }
        Expr {
            terms: self
                .terms
                .iter()
                .map(|(k, f)| (k.clone(), f.scale(c)))
                .collect(),
        }
    }

    /// `e^k`.
    pub fn pow(&self, k: u32) -> Expr {
        if k == 0 {
            return Expr::int(1);
        }
        let mut out = self.clone();
        for _ in 1..k {
            out = &out * self;
        }
        out
    }

    /// The derivative with respect to `θ`, `φ` or `t`, by the chain rule over the symbols that
    /// depend on the variable (field jets, coordinates, the rate) and, for `θ` and `φ`, the
    /// explicit theta-function and harmonic factors.
    pub fn derivative(&self, var: Var) -> Expr {
        let mut out = Expr::zero();
        for ((m, h), c) in &self.terms {
            match var {
                Var::Theta => out.add_term(c.d_theta(), *h, m.clone()),
                Var::Phi => {
                    if let Some((k, dh)) = h.d_phi() {
                        out.add_term(c.scale(&k), dh, m.clone());
                    }
                }
                Var::Time => {}
            }
            for (s, e) in m.factors() {
                if let Some(ds) = s.derivative(var) {
                    let rest = m.mul(&Monomial::power(s.clone(), -1));
                    let mm = rest.mul(&Monomial::power(ds, 1));
                    out.add_term(c.scale(&qi(e as i64)), *h, mm);
                }
            }
        }
        out
    }

    /// `∂/∂s`, every other symbol held fixed (as in `∂L/∂ṗ`).
    pub fn partial(&self, s: &Symbol) -> Expr {
        let mut out = Expr::zero();
        for ((m, h), c) in &self.terms {
            let e = m.exponent(s);
            if e != 0 {
                let mm = m.mul(&Monomial::power(s.clone(), -1));
                out.add_term(c.scale(&qi(e as i64)), *h, mm);
            }
        }
        out
    }

    /// Replaces the symbols for which `rule` answers `Some` by the given expressions.
    /// A substituted symbol with a negative exponent is an error (the ring has no division).
    pub fn substitute(&self, rule: &dyn Fn(&Symbol) -> Option<Expr>) -> Result<Expr, AlgebraError> {
        // the rule's answer per symbol, and the powers of the substituted values, each once
        let mut cache: BTreeMap<Symbol, Option<Expr>> = BTreeMap::new();
        let mut powers: BTreeMap<(Symbol, i32), Expr> = BTreeMap::new();
        let mut out = Expr::zero();
        for ((m, h), c) in &self.terms {
            let mut term = Expr::term(c.clone(), *h, Monomial::one());
            let mut kept = Monomial::one();
            for (s, e) in m.factors() {
                let val = cache.entry(s.clone()).or_insert_with(|| rule(s));
                match val {
                    Some(v) => {
                        if e < 0 {
                            return Err(AlgebraError::NegativePowerSubstitution {
                                symbol: s.text(),
                            });
                        }
                        let p = powers
                            .entry((s.clone(), e))
                            .or_insert_with(|| v.pow(e as u32));
                        term = &term * &*p;
                    }
                    None => kept = kept.mul(&Monomial::power(s.clone(), e)),
                }
            }
            out.add_assign_terms(term.times_monomial(&kept));
        }
        Ok(out)
    }

    /// Replaces one symbol by an expression.
    pub fn subs(&self, s: &Symbol, value: &Expr) -> Result<Expr, AlgebraError> {
        self.substitute(&|x| (x == s).then(|| value.clone()))
    }

    /// The exact integral over `φ ∈ [0, 2π)`: only the constant harmonic survives, with weight
    /// `2π` (the symbol `π` is kept exact).
    pub fn integrate_phi(&self) -> Expr {
        let mut out = Expr::zero();
        for ((m, h), c) in &self.terms {
            if h.is_one() {
                out.add_term(
                    c.scale(&qi(2)),
                    Harmonic::ONE,
                    m.mul(&Monomial::power(Symbol::pi(), 1)),
                );
            }
        }
        out
    }

    /// `∫₀^{2π} h(φ) e dφ`, term by term without expanding the product: for each term with
    /// harmonic `H`, the constant part of `h H` times `2π` (orthogonality; the symbol `π` is kept
    /// exact). Equal to `(Expr::harmonic(h) * self).integrate_phi()`.
    pub fn integrate_phi_against(&self, h: Harmonic) -> Expr {
        let mut out = Expr::zero();
        for ((m, hh), c) in &self.terms {
            for (w, prod) in h.times(*hh) {
                if prod.is_one() {
                    out.add_term(
                        c.scale(&(w * qi(2))),
                        Harmonic::ONE,
                        m.mul(&Monomial::power(Symbol::pi(), 1)),
                    );
                }
            }
        }
        out
    }

    /// The symbols that occur.
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut v: Vec<Symbol> = self
            .terms
            .keys()
            .flat_map(|(m, _)| m.factors().map(|(s, _)| s.clone()))
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// Groups the terms by their factors in the symbols selected by `pred`:
    /// `e = Σ_k key_k · rest_k`, returned as `key -> rest` in canonical order.
    pub fn collect(&self, pred: impl Fn(&Symbol) -> bool) -> BTreeMap<Monomial, Expr> {
        let mut out: BTreeMap<Monomial, Expr> = BTreeMap::new();
        for ((m, h), c) in &self.terms {
            let (key, rest) = m.split(&pred);
            out.entry(key).or_default().add_term(c.clone(), *h, rest);
        }
        out
    }

    /// The coefficient of the monomial `key` in the symbols selected by `pred`.
    pub fn coefficient(&self, key: &Monomial, pred: impl Fn(&Symbol) -> bool) -> Expr {
        self.collect(pred).remove(key).unwrap_or_default()
    }

    /// `true` when `self`, a polynomial of degree at most 2 in `x`, vanishes with `x²` replaced
    /// by `square`: the coefficient of `x` is zero and `e₂ square + e₀ = 0` (so `x = ±√square`
    /// are its roots).
    pub fn vanishes_with_square(&self, x: &Symbol, square: &Expr) -> bool {
        let by = self.collect(|s| s == x);
        let get = |k: i32| {
            by.get(&Monomial::power(x.clone(), k))
                .cloned()
                .unwrap_or_default()
        };
        by.keys().all(|m| m.exponent(x) <= 2)
            && get(1).is_zero()
            && (&(&get(2) * square) + &get(0)).is_zero()
    }

    /// Applies `f` to every theta-coefficient (used by the exact θ-integration).
    pub fn try_map_theta<E>(&self, f: impl Fn(&ThetaFn) -> Result<Expr, E>) -> Result<Expr, E> {
        let mut out = Expr::zero();
        for ((m, h), c) in &self.terms {
            let v = f(c)?;
            out.add_assign_terms(&v * &Expr::term(ThetaFn::one(), *h, m.clone()));
        }
        Ok(out)
    }

    /// Numerical value at `(θ, φ)` with symbol values given by `env`.
    pub fn eval(
        &self,
        env: &dyn Fn(&Symbol) -> Option<f64>,
        theta: f64,
        phi: f64,
    ) -> Result<f64, AlgebraError> {
        let mut sum = 0.0;
        for ((m, h), c) in &self.terms {
            let mut v = c.eval(theta) * h.eval(phi);
            for (s, e) in m.factors() {
                let x = env(s).ok_or_else(|| AlgebraError::MissingValue { symbol: s.text() })?;
                v *= x.powi(e);
            }
            sum += v;
        }
        Ok(sum)
    }
}

impl From<Symbol> for Expr {
    fn from(s: Symbol) -> Self {
        Expr::sym(s)
    }
}

impl From<ThetaFn> for Expr {
    fn from(f: ThetaFn) -> Self {
        Expr::theta(f)
    }
}

impl Add for &Expr {
    type Output = Expr;
    fn add(self, rhs: &Expr) -> Expr {
        // the longer sum is cloned, the shorter one added to it
        let (long, short) = if self.terms.len() >= rhs.terms.len() {
            (self, rhs)
        } else {
            (rhs, self)
        };
        let mut out = long.clone();
        for ((m, h), c) in &short.terms {
            out.add_term(c.clone(), *h, m.clone());
        }
        out
    }
}

impl Sub for &Expr {
    type Output = Expr;
    fn sub(self, rhs: &Expr) -> Expr {
        self + &(-rhs)
    }
}

impl Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr {
            terms: self.terms.iter().map(|(k, c)| (k.clone(), -c)).collect(),
        }
    }
}

impl Mul for &Expr {
    type Output = Expr;
    fn mul(self, rhs: &Expr) -> Expr {
        let mut out = Expr::zero();
        for ((m1, h1), c1) in &self.terms {
            for ((m2, h2), c2) in &rhs.terms {
                let c = c1 * c2;
                let m = m1.mul(m2);
                match h1.times_pair(*h2) {
                    [Some((w, h)), None] => {
                        let c = if w.is_one() { c } else { c.scale(&w) };
                        out.add_term(c, h, m);
                    }
                    [first, second] => {
                        for (w, h) in first.into_iter().chain(second) {
                            out.add_term(c.scale(&w), h, m.clone());
                        }
                    }
                }
            }
        }
        out
    }
}

macro_rules! forward_owned {
    ($tr:ident, $m:ident) => {
        impl $tr for Expr {
            type Output = Expr;
            fn $m(self, rhs: Expr) -> Expr {
                (&self).$m(&rhs)
            }
        }
        impl $tr<&Expr> for Expr {
            type Output = Expr;
            fn $m(self, rhs: &Expr) -> Expr {
                (&self).$m(rhs)
            }
        }
        impl $tr<Expr> for &Expr {
            type Output = Expr;
            fn $m(self, rhs: Expr) -> Expr {
                self.$m(&rhs)
            }
        }
    };
}
impl Add for Expr {
    type Output = Expr;
    fn add(self, rhs: Expr) -> Expr {
        // the shorter sum is added into the longer one
        let (mut long, short) = if self.terms.len() >= rhs.terms.len() {
            (self, rhs)
        } else {
            (rhs, self)
        };
        long.add_assign_terms(short);
        long
    }
}
impl Add<&Expr> for Expr {
    type Output = Expr;
    fn add(mut self, rhs: &Expr) -> Expr {
        for ((m, h), c) in &rhs.terms {
            self.add_term(c.clone(), *h, m.clone());
        }
        self
    }
}
impl Add<Expr> for &Expr {
    type Output = Expr;
    fn add(self, rhs: Expr) -> Expr {
        rhs + self
    }
}
forward_owned!(Sub, sub);
forward_owned!(Mul, mul);

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        -&self
    }
}

impl std::iter::Sum for Expr {
    fn sum<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        iter.fold(Expr::zero(), |a, b| a + b)
    }
}

impl Expr {
    /// Keeps the terms for which `keep(monomial, harmonic)` is true (e.g. to neglect `Ω²`).
    pub fn filter(&self, keep: impl Fn(&Monomial, Harmonic) -> bool) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .filter(|((m, h), _)| keep(m, *h))
                .map(|(k, c)| (k.clone(), c.clone()))
                .collect(),
        }
    }

    /// Multiplies by a monomial (negative exponents allowed).
    pub fn times_monomial(&self, m: &Monomial) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .map(|((mm, h), c)| ((mm.mul(m), *h), c.clone()))
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbol::Symbol;

    #[test]
    fn time_derivative_follows_chain_rule() {
        let p = Expr::sym(Symbol::coord("p"));
        let om = Expr::sym(Symbol::rate());
        let e = &(&p * &p) * &om;
        let d = e.derivative(Var::Time);
        let pd = Expr::sym(Symbol::coord("p").derivative(Var::Time).unwrap());
        let omd = Expr::sym(Symbol::rate().derivative(Var::Time).unwrap());
        let expect = &(&(&p * &pd).scale(&qi(2)) * &om) + &(&(&p * &p) * &omd);
        assert_eq!(d, expect);
    }

    #[test]
    fn phi_integral_uses_orthogonality() {
        let c2 = Expr::harmonic(Harmonic::Cos(2));
        let s2 = Expr::harmonic(Harmonic::Sin(2));
        let pi = Expr::sym(Symbol::pi());
        assert_eq!((&c2 * &c2).integrate_phi(), pi.clone());
        assert_eq!((&s2 * &s2).integrate_phi(), pi);
        assert!((&c2 * &s2).integrate_phi().is_zero());
    }
}
