//! The fixed Gauss-Legendre rules, their cache, and their application to an
//! integrand.

use std::collections::BTreeMap;
use std::num::NonZeroUsize;
use std::sync::{Mutex, OnceLock};

use crate::QuadratureError;

/// Largest number of nodes a single rule may have (`2^16`).
///
/// The bound keeps a mistyped node count from allocating gigabytes; the
/// theta-integrals of the derivation need a few dozen nodes.
pub const MAX_RULE_NODES: usize = 1 << 16;

/// A real function of one real variable, `x -> f(x)`.
///
/// Implemented for every closure or function `Fn(f64) -> f64`; implement it
/// directly for integrands that carry data.
pub trait Integrand {
    /// The value `f(x)`.
    fn value(&self, x: f64) -> f64;
}

impl<F: Fn(f64) -> f64 + ?Sized> Integrand for F {
    fn value(&self, x: f64) -> f64 {
        self(x)
    }
}

/// One node `x_i` in `(-1, 1)` and its weight `w_i > 0`.
type Pair = (f64, f64);

/// Process-wide cache: rule size `n` -> nodes and weights on `[-1, 1]`.
///
/// Each rule is computed once and then kept for the life of the program
/// (`16 n` bytes each), which is what makes [`GaussLegendre::rule`] able to
/// hand out plain slices.
fn cache() -> &'static Mutex<BTreeMap<usize, &'static [Pair]>> {
    static CACHE: OnceLock<Mutex<BTreeMap<usize, &'static [Pair]>>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(BTreeMap::new()))
}

/// Checks `1 <= n <= MAX_RULE_NODES`.
pub(crate) fn check_nodes(n: usize, name: &str) -> Result<NonZeroUsize, QuadratureError> {
    match NonZeroUsize::new(n) {
        Some(nz) if n <= MAX_RULE_NODES => Ok(nz),
        _ => Err(QuadratureError::options(format!(
            "{name} = {n} must lie in 1..={MAX_RULE_NODES}"
        ))),
    }
}

/// Checks that `[a, b]` is a finite interval with `a <= b` and finite length.
pub(crate) fn check_interval(a: f64, b: f64) -> Result<(), QuadratureError> {
    if a.is_finite() && b.is_finite() && a <= b && (b - a).is_finite() {
        Ok(())
    } else {
        Err(QuadratureError::InvalidInterval { a, b })
    }
}

/// Computes the `n`-node rule on `[-1, 1]` (Bogaert's O(n) algorithm, as
/// implemented by `gauss-quad`), nodes in increasing order.
///
/// `gauss-quad` returns `x_i = cos(theta_i)`, which is symmetric only to
/// about one ulp (its middle node for odd `n` is `cos(pi/2) = 6.1e-17`); the
/// nodes are symmetrised here, `x_{n+1-i} = -x_i` exactly with the middle
/// node `0`, so that odd integrands on symmetric intervals give zero up to
/// rounding of the sum. The weights are already exactly symmetric.
pub(crate) fn compute_rule(n: NonZeroUsize) -> Box<[Pair]> {
    let mut pairs = gauss_quad::GaussLegendre::new(n).into_node_weight_pairs();
    let n = pairs.len();
    for i in 0..n / 2 {
        let x = 0.5 * (pairs[n - 1 - i].0 - pairs[i].0);
        pairs[i].0 = -x;
        pairs[n - 1 - i].0 = x;
    }
    if n % 2 == 1 {
        pairs[n / 2].0 = 0.0;
    }
    pairs
}

/// Applies a rule given on `[-1, 1]` to `f` on `[a, b]` (already validated):
/// `(b-a)/2 sum_i w_i f((b-a)/2 x_i + (a+b)/2)`.
///
/// The abscissae are clamped into `[a, b]` so that rounding never evaluates
/// `f` outside the interval, and the terms are added with Neumaier's
/// compensated summation.
pub(crate) fn apply<I: Integrand + ?Sized>(
    pairs: &[Pair],
    f: &I,
    a: f64,
    b: f64,
) -> Result<f64, QuadratureError> {
    let half = 0.5 * (b - a);
    let mid = a + half;
    let (mut sum, mut compensation) = (0.0_f64, 0.0_f64);
    for &(node, weight) in pairs {
        let x = (half * node + mid).clamp(a, b);
        let y = f.value(x);
        let term = half * weight * y;
        let next = sum + term;
        if !next.is_finite() {
            return Err(QuadratureError::NonFinite { x });
        }
        compensation += if sum.abs() >= term.abs() {
            (sum - next) + term
        } else {
            (term - next) + sum
        };
        sum = next;
    }
    Ok(sum + compensation)
}

/// The family of Gauss-Legendre rules, backed by a process-wide cache.
///
/// The `n`-node Gauss-Legendre rule has as nodes `x_i` the `n` roots of the
/// Legendre polynomial `P_n` and weights
/// `w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2)`; it integrates every polynomial of
/// degree `<= 2n - 1` exactly:
///
/// `int_a^b f(x) dx ~ (b-a)/2 sum_{i=1}^n w_i f((b-a)/2 x_i + (a+b)/2)`.
///
/// The value is a cheap handle (zero-sized, `Copy`, `Send + Sync`): all
/// handles share one cache, so creating one per call costs nothing and every
/// rule is computed at most once per process.
#[derive(Debug, Clone, Copy, Default)]
pub struct GaussLegendre;

impl GaussLegendre {
    /// A handle to the shared rule cache.
    pub fn new() -> Self {
        Self
    }

    /// The `n`-node rule on `[-1, 1]`: pairs `(x_i, w_i)` with the nodes
    /// `x_i` in increasing order, `sum w_i = 2`.
    ///
    /// Computed on first use and cached for the rest of the program, hence
    /// the `'static` lifetime.
    ///
    /// # Errors
    /// [`QuadratureError::InvalidOptions`] unless `1 <= n <= MAX_RULE_NODES`.
    pub fn rule(&self, n: usize) -> Result<&'static [(f64, f64)], QuadratureError> {
        let nz = check_nodes(n, "number of nodes n")?;
        // A poisoned lock only means another thread panicked while holding
        // it; the map itself is always consistent (one insert per key).
        let mut map = cache()
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let rule = *map.entry(n).or_insert_with(|| Box::leak(compute_rule(nz)));
        Ok(rule)
    }

    /// The `n`-node rule applied to `f` on `[a, b]`:
    /// `int_a^b f dx ~ (b-a)/2 sum_{i=1}^n w_i f((b-a)/2 x_i + (a+b)/2)`.
    ///
    /// # Errors
    /// [`QuadratureError::InvalidInterval`] for a bad interval,
    /// [`QuadratureError::InvalidOptions`] for a bad `n`,
    /// [`QuadratureError::NonFinite`] if `f` is NaN/infinite at a node.
    pub fn fixed<I: Integrand + ?Sized>(
        &self,
        f: &I,
        a: f64,
        b: f64,
        n: usize,
    ) -> Result<f64, QuadratureError> {
        check_interval(a, b)?;
        apply(self.rule(n)?, f, a, b)
    }
}
