//! Factoring for display: pulling the factors the physics predicts (`1 - ν`, `p² + q²`) out of
//! an expanded expression ([`factorise`]), and the factor common to every term of a displayed
//! sum ([`common_factor`]: `π ρ₀ h R²`, `D/2`, `6 tan²(θ/2) / (R² sin²θ)`, `m ω₀ / (2 Q)`),
//! each with an exact check that the product gives the expression back. The renderer applies
//! [`common_factor`] to every displayed sum (`crate::render::displayed`).

use hrg_algebra::fraction::rational_content;
use hrg_algebra::trig::TrigForm;
use hrg_algebra::{Expr, Harmonic, Monomial, Q, Symbol, ThetaFn, qi};

/// A factor to try.
#[derive(Clone, Debug)]
pub enum Factor {
    /// `1 - s` for a symbol `s` (e.g. `1 - ν`).
    OneMinus(Symbol),
    /// `a² + b²` for two symbols (e.g. `p² + q²`).
    SumOfSquares(Symbol, Symbol),
}

impl Factor {
    fn expr(&self) -> Expr {
        match self {
            Factor::OneMinus(s) => &Expr::int(1) - &Expr::sym(s.clone()),
            Factor::SumOfSquares(a, b) => {
                &Expr::monomial(Monomial::power(a.clone(), 2))
                    + &Expr::monomial(Monomial::power(b.clone(), 2))
            }
        }
    }

    /// `e / factor` when the factor divides `e` exactly.
    fn divide(&self, e: &Expr) -> Option<Expr> {
        let q = match self {
            Factor::OneMinus(s) => {
                // e = A + B s with B = -A  =>  e = A (1 - s)
                let by = e.collect(|x| x == s);
                let a = by.get(&Monomial::one()).cloned().unwrap_or_default();
                let b = by
                    .get(&Monomial::power(s.clone(), 1))
                    .cloned()
                    .unwrap_or_default();
                if by.len() > 2 || a.is_zero() || &a + &b != Expr::zero() {
                    return None;
                }
                a
            }
            Factor::SumOfSquares(x, y) => {
                let by = e.collect(|s| s == x || s == y);
                let cx = by
                    .get(&Monomial::power(x.clone(), 2))
                    .cloned()
                    .unwrap_or_default();
                let cy = by
                    .get(&Monomial::power(y.clone(), 2))
                    .cloned()
                    .unwrap_or_default();
                if by.len() != 2 || cx.is_zero() || cx != cy {
                    return None;
                }
                cx
            }
        };
        (&q * &self.expr() == *e).then_some(q)
    }
}

/// `e = c · f₁ · f₂ ...` with the candidate factors that divide `e` (in the order given), or
/// `None` when none does. The product is checked to be `e` exactly.
pub fn factorise(e: &Expr, candidates: &[Factor]) -> Option<Vec<Expr>> {
    let mut rest = e.clone();
    let mut found = Vec::new();
    for f in candidates {
        if let Some(q) = f.divide(&rest) {
            rest = q;
            found.push(f.expr());
        }
    }
    if found.is_empty() {
        return None;
    }
    let mut factors = vec![rest];
    factors.extend(found);
    let product = factors
        .iter()
        .skip(1)
        .fold(factors[0].clone(), |acc, f| &acc * f);
    (product == *e).then_some(factors)
}

/// A factor common to every term of a sum, as every printed term shows it:
/// `± r · s₁^k₁ s₂^k₂ ... · tan^e(θ/2) · sin^j θ · (1 - ν)`.
///
/// Definition (the display rule of issue 12, "factor common factors"): for a sum of at least
/// two terms,
/// - a symbol enters with the smallest power it has in every term, provided its exponent has
///   the same sign in every term (so a common `1/R²` is a factor, `R` and `1/R` are not); only
///   parameters, named constants other than logarithms (`ln 2` is a number of the closed forms,
///   not a factor of the physics) and the rate `Ω` enter, never a symbol the sum is grouped on
///   (those are the variables: coordinates, fields, density amplitudes, `z`, `ω`);
/// - `tan(θ/2)` and `sin θ` enter with the smallest power (same sign in every term) of the
///   trigonometric form of each coefficient ([`hrg_algebra::trig::TrigForm`]): the factor is
///   what every printed term visibly shares;
/// - `r` is the positive rational content of the coefficients when no term holds a number
///   such as `ln 2` or `π` (so `20 ln 2 - 37/3` stays visible as a whole); for trigonometric
///   coefficients only the content that every term shows, an integer content, or a content
///   `1/d` whose denominator every term shows (no `1/2` that would put `2`s into the other
///   terms);
/// - a bare rational is not a factor: there must be a symbol, a trigonometric part or `1 - ν`;
/// - `1 - ν` when it divides what is left.
///
/// Requirement: the factor times the rest is the sum exactly (checked by
/// [`common_factor`]). The sign is decided when the rest is printed (every printed term
/// negative: the minus goes in front).
#[derive(Clone, Debug, PartialEq)]
pub struct CommonFactor {
    /// The rational content (positive).
    pub scale: Q,
    /// The symbols (non-zero exponents of either sign).
    pub monomial: Monomial,
    /// Exponent of `tan(θ/2)`.
    pub tan_half: i64,
    /// Exponent of `sin θ`.
    pub sin: i64,
    /// `Some(ν)` when `1 - ν` divides the rest.
    pub one_minus: Option<Symbol>,
}

impl CommonFactor {
    /// `tan^e(θ/2) sin^j θ · r`.
    pub fn theta(&self) -> ThetaFn {
        let s = if self.sin >= 0 {
            ThetaFn::sin().pow(self.sin as u32)
        } else {
            ThetaFn::csc().pow((-self.sin) as u32)
        };
        (&ThetaFn::tan_half_pow(self.tan_half) * &s).scale(&self.scale)
    }

    /// The factor without `1 - ν`.
    pub fn monomial_part(&self) -> Expr {
        Expr::term(self.theta(), Harmonic::ONE, self.monomial.clone())
    }

    /// The factor as an expression.
    pub fn expr(&self) -> Expr {
        let base = self.monomial_part();
        match &self.one_minus {
            Some(s) => &base * &(&Expr::int(1) - &Expr::sym(s.clone())),
            None => base,
        }
    }

    /// `true` when the factor has a denominator of symbols or of `sin θ` (`m ω₀ / (2 Q)`).
    pub fn is_fraction(&self) -> bool {
        self.sin < 0 || self.monomial.factors().any(|(_, k)| k < 0)
    }

    /// `true` when the factor has a trigonometric part.
    pub fn has_theta(&self) -> bool {
        self.tan_half != 0 || self.sin != 0
    }
}

/// `true` for the symbols that may enter a common factor when the sum is grouped on the
/// symbols selected by `grouped`.
fn factorable(s: &Symbol, grouped: &dyn Fn(&Symbol) -> bool) -> bool {
    let kind = match s {
        Symbol::Param(_) | Symbol::Rate { .. } => true,
        Symbol::Const(n) => !n.text.starts_with("ln"),
        _ => false,
    };
    kind && !grouped(s)
}

/// The power common to every item: the smallest in magnitude when all have the same sign,
/// else 0.
fn common_power(ks: impl IntoIterator<Item = i64>) -> i64 {
    let ks: Vec<i64> = ks.into_iter().collect();
    if ks.iter().all(|k| *k > 0) {
        ks.iter().copied().min().unwrap_or(0)
    } else if ks.iter().all(|k| *k < 0) {
        ks.iter().copied().max().unwrap_or(0)
    } else {
        0
    }
}

/// `(c, e / c)` for the [`CommonFactor`] `c` of `e` (see there for the rule), `None` when `e`
/// has fewer than two terms or nothing is common. `grouped` selects the symbols `e` is grouped
/// on; `integrated` marks a function of `θ₀` (a definite integral's value), whose coefficients
/// are not searched for trigonometric factors. The product is checked to give `e` exactly.
pub fn common_factor(
    e: &Expr,
    grouped: &dyn Fn(&Symbol) -> bool,
    integrated: bool,
) -> Option<(CommonFactor, Expr)> {
    use std::collections::BTreeMap;
    if e.len() < 2 {
        return None;
    }
    let mut common: Option<BTreeMap<Symbol, i32>> = None;
    for (m, _, _) in e.terms() {
        let here: BTreeMap<Symbol, i32> = m
            .factors()
            .filter(|(s, _)| factorable(s, grouped))
            .map(|(s, k)| (s.clone(), k))
            .collect();
        common = Some(match common {
            None => here,
            Some(c) => c
                .into_iter()
                .filter_map(|(s, k)| {
                    let h = *here.get(&s)?;
                    (h.signum() == k.signum()).then(|| (s, if k > 0 { k.min(h) } else { k.max(h) }))
                })
                .collect(),
        });
    }
    let monomial = Monomial::from_pairs(common?);
    // the trigonometric forms of the coefficients (none for the functions of θ₀)
    let forms: Option<Vec<TrigForm>> = if integrated {
        None
    } else {
        e.terms().map(|(_, _, c)| TrigForm::of(c)).collect()
    };
    let (tan_half, sin) = match &forms {
        Some(fs) => (
            common_power(fs.iter().map(|f| f.e)),
            common_power(fs.iter().map(|f| f.s as i64 - f.m as i64)),
        ),
        None => (0, 0),
    };
    // the rational content, when no term holds a number such as ln 2 or π
    let numbers = e.terms().any(|(m, _, _)| {
        m.factors()
            .any(|(s, k)| matches!(s, Symbol::Const(_)) && monomial.exponent(s) != k)
    });
    let scale = if numbers {
        qi(1)
    } else if let Some(cs) = e
        .terms()
        .map(|(_, _, c)| c.as_constant())
        .collect::<Option<Vec<Q>>>()
    {
        // constant coefficients: their rational content (D/2, Ē/4, m ω₀ / (2 Q))
        rational_content(&cs)
    } else if let Some(fs) = &forms {
        // trigonometric coefficients: the content every term shows (6 tan²(θ/2), 1/2
        // tan⁴(θ/2) [6 + 4 cos θ - cos²θ + ...]), else an integer content, else none (no 1/2
        // that would put 2s into the other terms)
        let per_term: Vec<Q> = fs
            .iter()
            .map(|f| {
                let cs: Vec<Q> =
                    f.p.coeffs()
                        .iter()
                        .chain(f.q.coeffs())
                        .filter(|c| **c != qi(0))
                        .cloned()
                        .collect();
                rational_content(&cs)
            })
            .collect();
        let all = rational_content(&per_term);
        if per_term.iter().all(|c| *c == per_term[0]) {
            per_term[0].clone()
        } else if all.denom() == qi(1).denom() || per_term.iter().all(|c| c.denom() == all.denom())
        {
            // an integer content, or a denominator that every term shows (3 a_1 p̈ / 2 +
            // a_3 p̈ / 2 is (3 a_1 p̈ + a_3 p̈) / 2)
            all
        } else {
            qi(1)
        }
    } else {
        qi(1)
    };
    let mut c = CommonFactor {
        scale,
        monomial,
        tan_half,
        sin,
        one_minus: None,
    };
    let inverse = CommonFactor {
        scale: &qi(1) / &c.scale,
        monomial: Monomial::from_pairs(c.monomial.factors().map(|(s, k)| (s.clone(), -k))),
        tan_half: -c.tan_half,
        sin: -c.sin,
        one_minus: None,
    };
    let mut rest = e * &inverse.monomial_part();
    let nu = Symbol::param("ν");
    if let Some(f) = factorise(&rest, &[Factor::OneMinus(nu.clone())])
        && f.len() == 2
        && !f[0].is_empty()
    {
        rest = f[0].clone();
        c.one_minus = Some(nu);
    }
    // a bare number in front of a bracket only moves fractions into the other terms
    // (T = 1/2 (-2 G Ω p q̇ + ...)): a factor needs a symbol, a trigonometric part or 1 - ν
    // (-2 (1 - ν) (C + D / R²))
    if c.monomial.is_one() && !c.has_theta() && c.one_minus.is_none() {
        return None;
    }
    (&c.expr() * &rest == *e).then_some((c, rest))
}

/// `true` for the symbols that are scalars of a group's coefficient (parameters, named
/// constants, the rate): what may multiply the common polynomial of [`common_polynomial`].
fn scalar(s: &Symbol) -> bool {
    matches!(s, Symbol::Param(_) | Symbol::Const(_) | Symbol::Rate { .. })
}

/// `e = s · P` with `s` one term free of the variables (a theta-function times parameters)
/// and `P` a sum of at least two terms in the variables (coordinates, harmonics) with
/// rational coefficients, made primitive: integer coefficients without a common divisor, the
/// first term (canonical order) positive. `None` when `e` is no such product.
fn scalar_times_primitive(e: &Expr) -> Option<(Expr, Expr)> {
    if e.len() < 2 {
        return None;
    }
    let mut it = e.terms();
    let (m0, _, c0) = it.next()?;
    let (s0, _) = m0.split(scalar);
    let lead = c0.numerator().leading();
    let mut parts: Vec<(Q, Monomial, Harmonic)> = Vec::new();
    for (m, h, c) in e.terms() {
        let (s, x) = m.split(scalar);
        if s != s0 {
            return None;
        }
        let ratio = &c.numerator().leading() / &lead;
        if c0.scale(&ratio) != *c {
            return None;
        }
        parts.push((ratio, x, h));
    }
    let ratios: Vec<Q> = parts.iter().map(|p| p.0.clone()).collect();
    let content = rational_content(&ratios);
    let content = if ratios[0] < qi(0) { -content } else { content };
    let inv = &qi(1) / &content;
    let p: Expr = parts
        .into_iter()
        .map(|(r, x, h)| Expr::term(ThetaFn::constant(&r * &inv), h, x))
        .sum();
    let s = Expr::term(c0.scale(&content), Harmonic::ONE, s0);
    Some((s, p))
}

/// The polynomial common to every group of a grouped sum (issue 12, "factor common factors"):
/// `e = P · Σ_k s_k key_k`, where `key_k` are the groups' keys in the symbols selected by
/// `grouped`, each `s_k` is a scalar (a theta-function times parameters, the rate and
/// rationals) and `P` a primitive polynomial of at least two terms in the other variables
/// (coordinates, harmonics): `[(p cos 2φ + q sin 2φ) U′ + (p cos 2φ + q sin 2φ) W] / R` is
/// `(p cos 2φ + q sin 2φ) (U′ + W) / R`. The sign of `P` makes most `s_k` positive (ties: the
/// first group in the canonical order). Returns `(P, Σ s_k key_k)`, `None` when there are
/// fewer than two groups or they share no such polynomial; the product is checked to give `e`
/// exactly.
pub fn common_polynomial(e: &Expr, grouped: &dyn Fn(&Symbol) -> bool) -> Option<(Expr, Expr)> {
    let groups = e.collect(grouped);
    if groups.len() < 2 {
        return None;
    }
    let mut poly: Option<Expr> = None;
    let mut scalars = Vec::with_capacity(groups.len());
    for (key, rest) in &groups {
        let (s, p) = scalar_times_primitive(rest)?;
        match &poly {
            None => poly = Some(p),
            Some(q) if *q == p => {}
            Some(_) => return None,
        }
        scalars.push((key.clone(), s));
    }
    let mut poly = poly?;
    // most scalars positive (a scalar's sign as it prints)
    let prints_negative = |s: &Expr| {
        s.terms().all(|(m, h, c)| {
            hrg_algebra::render::term(m, h, c, hrg_algebra::Style::Text, &Default::default()).0
        })
    };
    let negative = scalars.iter().filter(|(_, s)| prints_negative(s)).count();
    let flip = 2 * negative > scalars.len()
        || (2 * negative == scalars.len() && prints_negative(&scalars[0].1));
    let mut quotient: Expr = scalars.into_iter().map(|(k, s)| s.times_monomial(&k)).sum();
    if flip {
        poly = -&poly;
        quotient = -&quotient;
    }
    (&poly * &quotient == *e).then_some((poly, quotient))
}

/// A coefficient as the product a physicist writes for it (issue 12, "factor common
/// factors"): `e = stiffness · ν-bracket · θ-part`, with
/// - `stiffness` a primitive sum (integer coefficients without a common divisor, the first
///   term positive) of monomials in the parameters other than `ν` (`C + D/R²`), or one such
///   monomial (`D/R²`);
/// - `nu` the polynomial in `ν` when the rest is `L(ν) g(θ)` (`3 - ν`, `2 - ν`, `1 - ν`), made
///   primitive with a positive constant term (so `ν - 2` reads `-(2 - ν)`), or `None` when the
///   rest is no such product;
/// - `theta` the rest: `g(θ)` times the rational content (its sign included) when `nu` is
///   `Some`, else the whole polynomial in `ν` and `θ` (`cos²θ + 2 - 2 ν`).
///
/// So `C (cos²θ + 2) - 2 C ν + D (cos²θ + 2)/R² - 2 D ν/R²` is `(C + D/R²) (cos²θ + 2 - 2 ν)`
/// and `3 C cos θ - C ν cos θ + 3 D cos θ/R² - D ν cos θ/R²` is `(3 - ν) (C + D/R²) cos θ`.
/// Requirements: `e` has at least two terms, every symbol of it is a parameter, no harmonic;
/// the coefficients of the stiffness monomials are rational multiples of one polynomial in
/// `ν` and `θ`. Exact: [`ParameterProduct::expr`] is `e` (checked before returning).
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterProduct {
    /// The sum (or monomial) in the stiffness parameters.
    pub stiffness: Expr,
    /// `L(ν)` when the rest separates as `L(ν) g(θ)`.
    pub nu: Option<Expr>,
    /// `g(θ)` with the rational content (when `nu` is `Some`), else the rest in `ν` and `θ`.
    pub theta: Expr,
}

impl ParameterProduct {
    /// The product as an expression.
    pub fn expr(&self) -> Expr {
        let rest = match &self.nu {
            Some(l) => l * &self.theta,
            None => self.theta.clone(),
        };
        &self.stiffness * &rest
    }
}

/// `c = r · p` for a rational `r`: `r`, else `None` (both non-zero).
fn rational_multiple(c: &Expr, p: &Expr) -> Option<Q> {
    let (m0, h0, f0) = p.terms().next()?;
    let (_, _, f) = c.terms().find(|(m, h, _)| *m == m0 && *h == h0)?;
    let r = &f.numerator().leading() / &f0.numerator().leading();
    (p.scale(&r) == *c).then_some(r)
}

/// `(content, e / content)` with the positive rational content of the coefficients of `e`
/// (read from the trigonometric forms, so that `2 cos θ` has content 2) and the sign that
/// makes the first term (canonical order) positive.
fn primitive(e: &Expr) -> (Q, Expr) {
    let mut cs: Vec<Q> = Vec::new();
    for (_, _, f) in e.terms() {
        match TrigForm::of(f) {
            Some(t) => cs.extend(
                t.p.coeffs()
                    .iter()
                    .chain(t.q.coeffs())
                    .filter(|c| **c != qi(0))
                    .cloned(),
            ),
            None => return (qi(1), e.clone()),
        }
    }
    let mut content = rational_content(&cs);
    let first_negative = e.terms().next().is_some_and(|(m, h, f)| {
        hrg_algebra::render::term(m, h, f, hrg_algebra::Style::Text, &Default::default()).0
    });
    if first_negative {
        content = -content;
    }
    (content.clone(), e.scale(&(&qi(1) / &content)))
}

/// See [`ParameterProduct`]; `None` when `e` is no such product or nothing is gained (a
/// single stiffness monomial and no `ν`).
pub fn parameter_product(e: &Expr, nu: &Symbol) -> Option<ParameterProduct> {
    if e.len() < 2
        || !e
            .terms()
            .all(|(m, h, _)| h.is_one() && m.factors().all(|(s, _)| matches!(s, Symbol::Param(_))))
    {
        return None;
    }
    let by = e.collect(|s| s != nu);
    let (_, first) = by.iter().next()?;
    let (_, p) = primitive(first);
    let mut stiffness = Expr::zero();
    for (key, c) in &by {
        let r = rational_multiple(c, &p)?;
        stiffness = &stiffness + &Expr::term(ThetaFn::constant(r), Harmonic::ONE, key.clone());
    }
    // the stiffness primitive, its content into the rest
    let rs: Vec<Q> = stiffness
        .terms()
        .filter_map(|(_, _, f)| f.as_constant())
        .collect();
    let mut content = rational_content(&rs);
    if rs.first().is_some_and(|r| *r < qi(0)) {
        content = -content;
    }
    let stiffness = stiffness.scale(&(&qi(1) / &content));
    let mut rest = p.scale(&content);
    // the rest as L(ν) g(θ)
    let powers = rest.collect(|s| s == nu);
    let mut nu_part = None;
    if powers.len() >= 2 {
        let mut it = powers.iter();
        let (_, g0) = it.next()?;
        let (g_content, g) = primitive(g0);
        let mut l = Expr::zero();
        let mut separable = true;
        for (k, c) in &powers {
            match rational_multiple(c, &g) {
                Some(r) => l = &l + &Expr::term(ThetaFn::constant(r), Harmonic::ONE, k.clone()),
                None => {
                    separable = false;
                    break;
                }
            }
        }
        let _ = g_content;
        if separable {
            // L primitive with a positive constant term, its content into g
            let ls: Vec<Q> = l.terms().filter_map(|(_, _, f)| f.as_constant()).collect();
            let mut lc = rational_content(&ls);
            let constant = l
                .collect(|s| s == nu)
                .get(&Monomial::one())
                .and_then(|c| c.as_rational());
            if constant.is_some_and(|c| c < qi(0)) {
                lc = -lc;
            }
            nu_part = Some(l.scale(&(&qi(1) / &lc)));
            rest = g.scale(&lc);
        }
    }
    // nothing gained: a single stiffness monomial and no ν, or a sum of parameters times a
    // bare number (ω₀² + (υ² - c) Ω² keeps its form)
    let bare = rest.as_rational().is_some();
    if (stiffness.len() < 2 || bare) && nu_part.is_none() && powers.len() < 2 {
        return None;
    }
    let out = ParameterProduct {
        stiffness,
        nu: nu_part,
        theta: rest,
    };
    (out.expr() == *e).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_one_minus_nu_and_sum_of_squares() {
        let nu = Symbol::param("ν");
        let (p, q) = (Symbol::coord("p"), Symbol::coord("q"));
        let d = Expr::sym(Symbol::param("D"));
        let f = [
            Factor::OneMinus(nu.clone()),
            Factor::SumOfSquares(p.clone(), q.clone()),
        ];
        let e = &(&d * &f[0].expr()) * &f[1].expr();
        let got = factorise(&e, &f).unwrap();
        assert_eq!(got, vec![d.clone(), f[0].expr(), f[1].expr()]);
        // not divisible: D (1 + ν)
        let e2 = &d * &(&Expr::int(1) + &Expr::sym(nu));
        assert!(factorise(&e2, &f[..1]).is_none());
    }

    #[test]
    fn the_polynomial_common_to_every_group_comes_out() {
        use hrg_algebra::Harmonic;
        let (p, q) = (Expr::sym(Symbol::coord("p")), Expr::sym(Symbol::coord("q")));
        let poly =
            &(&q * &Expr::harmonic(Harmonic::Cos(2))) - &(&p * &Expr::harmonic(Harmonic::Sin(2)));
        let (u, v) = (Symbol::profile("U"), Symbol::profile("V"));
        let cot = Expr::theta(&ThetaFn::cos() * &ThetaFn::csc());
        // (q cos 2φ - p sin 2φ) (2 U / sin θ + cos θ V / sin θ - V′) with V′ = a third key
        let w = Symbol::profile("W");
        let keys = &(&(&Expr::theta(ThetaFn::csc().scale(&qi(2))) * &Expr::sym(u))
            + &(&cot * &Expr::sym(v)))
            - &Expr::sym(w);
        let e = &poly * &keys;
        let profiles = |s: &Symbol| matches!(s, Symbol::Profile { .. });
        let (got, rest) = common_polynomial(&e, &profiles).unwrap();
        assert_eq!(got, poly, "the sign that makes most multipliers positive");
        assert_eq!(rest, keys);
        // groups that are not multiples of one polynomial: none
        let other = &e + &(&p * &Expr::sym(Symbol::profile("X")));
        assert!(common_polynomial(&other, &profiles).is_none());
    }

    #[test]
    fn parameter_polynomials_come_out_of_a_coefficient_exactly() {
        let (c, d, nu) = (
            Expr::sym(Symbol::param("C")),
            Expr::sym(Symbol::param("D")),
            Symbol::param("ν"),
        );
        let n = Expr::sym(nu.clone());
        let r2 = Expr::monomial(Monomial::power(Symbol::param("R"), -2));
        let stiff = &c + &(&d * &r2);
        let cos = Expr::theta(ThetaFn::cos());
        // KL (3.1): (C + D/R²) (cos²θ + 2 - 2 ν), expanded
        let p = &Expr::theta(&ThetaFn::cos().pow(2) + &ThetaFn::constant(qi(2))) - &n.scale(&qi(2));
        let e = &stiff * &p;
        let pp = parameter_product(&e, &nu).unwrap();
        assert_eq!(pp.stiffness, stiff);
        assert_eq!(pp.nu, None, "cos²θ + 2 - 2 ν is no product L(ν) g(θ)");
        assert_eq!(pp.expr(), e);
        // (3 - ν) (C + D/R²) cos θ
        let three = &Expr::int(3) - &n;
        let e = &(&three * &stiff) * &cos;
        let pp = parameter_product(&e, &nu).unwrap();
        assert_eq!(
            (pp.nu.clone(), pp.theta.clone()),
            (Some(three.clone()), cos.clone())
        );
        assert_eq!(pp.expr(), e);
        // 4 D (ν cos θ - 2 cos θ) = -4 (2 - ν) D cos θ: the ν bracket opens with its constant
        let e = &(&d.scale(&qi(4)) * &(&n - &Expr::int(2))) * &cos;
        let pp = parameter_product(&e, &nu).unwrap();
        assert_eq!(pp.nu, Some(&Expr::int(2) - &n));
        assert_eq!(pp.theta, cos.scale(&qi(-4)));
        assert_eq!(pp.expr(), e);
        // nothing gained: a sum of parameters times a number keeps its form (υ² - c)
        let u2 = Expr::monomial(Monomial::power(Symbol::param("υ"), 2));
        assert!(parameter_product(&(&u2 - &Expr::sym(Symbol::param("c"))), &nu).is_none());
        // not a product: C cos θ + D/R²
        assert!(parameter_product(&(&(&c * &cos) + &(&d * &r2)), &nu).is_none());
    }
}
