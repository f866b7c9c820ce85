//! The N-against-2N convergence check, the theta-integral entry point and the
//! node-count measurement.

use std::f64::consts::FRAC_PI_2;

use crate::rule::{apply, check_interval, check_nodes, compute_rule};
use crate::{GaussLegendre, Integrand, QuadratureError};

/// Convergence tolerance: an estimate `e` of the error of a value `I` is
/// accepted when `e <= max(relative * |I|, absolute)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative bound, multiplied by `|I|`.
    pub relative: f64,
    /// Absolute floor, so that integrals equal to zero can converge.
    pub absolute: f64,
}

impl Default for Tolerance {
    /// `relative = 1e-14`, `absolute = 1e-300`.
    fn default() -> Self {
        Self {
            relative: 1e-14,
            absolute: 1e-300,
        }
    }
}

impl Tolerance {
    /// The accepted error for the value `value`:
    /// `max(relative * |value|, absolute)`.
    pub fn bound(&self, value: f64) -> f64 {
        (self.relative * value.abs()).max(self.absolute)
    }

    /// Checks that both bounds are finite and non-negative.
    ///
    /// # Errors
    /// [`QuadratureError::InvalidOptions`] naming the offending field.
    pub fn validate(&self) -> Result<(), QuadratureError> {
        for (name, v) in [("relative", self.relative), ("absolute", self.absolute)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(QuadratureError::options(format!(
                    "tolerance.{name} = {v} must be finite and >= 0"
                )));
            }
        }
        Ok(())
    }
}

/// Options of the N-against-2N iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// `N` of the first comparison (`N` against `2N` nodes).
    pub initial_nodes: usize,
    /// Node budget: the iteration stops before a rule exceeds this size.
    pub max_nodes: usize,
    /// When to accept `I_2N`.
    pub tolerance: Tolerance,
}

impl Default for Options {
    /// `initial_nodes = 8`, `max_nodes = 1024`, default [`Tolerance`].
    fn default() -> Self {
        Self {
            initial_nodes: 8,
            max_nodes: 1024,
            tolerance: Tolerance::default(),
        }
    }
}

impl Options {
    /// Checks `1 <= initial_nodes`, `2 * initial_nodes <= max_nodes <=`
    /// [`MAX_RULE_NODES`](crate::MAX_RULE_NODES) and the tolerance.
    ///
    /// # Errors
    /// [`QuadratureError::InvalidOptions`] naming the offending field.
    pub fn validate(&self) -> Result<(), QuadratureError> {
        check_nodes(self.initial_nodes, "initial_nodes")?;
        check_nodes(self.max_nodes, "max_nodes")?;
        if self.initial_nodes.saturating_mul(2) > self.max_nodes {
            return Err(QuadratureError::options(format!(
                "max_nodes = {} must be at least 2 * initial_nodes = 2 * {}",
                self.max_nodes, self.initial_nodes
            )));
        }
        self.tolerance.validate()
    }
}

/// A converged quadrature value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The integral: the value `I_2N` of the larger rule.
    pub value: f64,
    /// `|I_2N - I_N|`, an (in practice very pessimistic) bound on the error
    /// of `I_N`, hence of `I_2N`.
    pub error_estimate: f64,
    /// `2N`, the number of nodes of the rule whose value is returned.
    pub nodes: usize,
}

impl GaussLegendre {
    /// `int_a^b f(x) dx` by Gauss-Legendre rules of `N = initial_nodes,
    /// 2 initial_nodes, 4 initial_nodes, ...` nodes.
    ///
    /// Each step compares `I_N` with `I_2N` and returns `I_2N` with
    /// `error_estimate = |I_2N - I_N|` as soon as
    /// `|I_2N - I_N| <= max(relative |I_2N|, absolute)`; otherwise `N` is
    /// doubled, and once `2N > max_nodes` the result is
    /// [`QuadratureError::NotConverged`] (carrying the last comparison).
    /// For `f` analytic on a neighbourhood of `[a, b]` the error of the
    /// `n`-node rule decays geometrically in `n`, so the difference is a
    /// safe bound on the error of `I_N` and hence of `I_2N`.
    ///
    /// # Errors
    /// [`QuadratureError::InvalidInterval`], [`QuadratureError::InvalidOptions`],
    /// [`QuadratureError::NonFinite`] or [`QuadratureError::NotConverged`].
    pub fn integrate<I: Integrand + ?Sized>(
        &self,
        f: &I,
        a: f64,
        b: f64,
        opts: &Options,
    ) -> Result<Estimate, QuadratureError> {
        check_interval(a, b)?;
        opts.validate()?;
        let mut n = opts.initial_nodes;
        let mut coarse = apply(self.rule(n)?, f, a, b)?;
        let mut last = None;
        // `validate` guarantees 2 * initial_nodes <= max_nodes <= MAX_RULE_NODES,
        // so the doubling cannot overflow.
        while 2 * n <= opts.max_nodes {
            let fine = apply(self.rule(2 * n)?, f, a, b)?;
            let error_estimate = (fine - coarse).abs();
            let tolerance = opts.tolerance.bound(fine);
            if error_estimate <= tolerance {
                return Ok(Estimate {
                    value: fine,
                    error_estimate,
                    nodes: 2 * n,
                });
            }
            last = Some(QuadratureError::NotConverged {
                nodes: 2 * n,
                value: fine,
                error_estimate,
                tolerance,
            });
            coarse = fine;
            n *= 2;
        }
        // At least one comparison ran (2 * initial_nodes <= max_nodes).
        Err(last.unwrap_or_else(|| QuadratureError::options("no comparison was possible")))
    }
}

/// `int_a^b f(x) dx` with the N-against-2N check of
/// [`GaussLegendre::integrate`] (shared rule cache).
///
/// # Errors
/// As [`GaussLegendre::integrate`].
pub fn integrate<I: Integrand + ?Sized>(
    f: &I,
    a: f64,
    b: f64,
    opts: &Options,
) -> Result<Estimate, QuadratureError> {
    GaussLegendre::new().integrate(f, a, b, opts)
}

/// A theta-integral of the derivation, `int_{theta0}^{pi/2} f(theta) dtheta`,
/// with the N-against-2N check of [`GaussLegendre::integrate`].
///
/// `theta0` is the pole angle of the shell (the hemisphere is cut at
/// `theta0`; `theta0 = 0` is the full hemisphere).
///
/// # Errors
/// [`QuadratureError::InvalidPoleAngle`] unless `0 <= theta0 < pi/2` (NaN is
/// rejected), otherwise as [`GaussLegendre::integrate`].
pub fn integrate_theta<I: Integrand + ?Sized>(
    f: &I,
    theta0: f64,
    opts: &Options,
) -> Result<Estimate, QuadratureError> {
    if !(0.0..FRAC_PI_2).contains(&theta0) {
        return Err(QuadratureError::InvalidPoleAngle { theta0 });
    }
    integrate(f, theta0, FRAC_PI_2, opts)
}

/// The smallest `n` in `1..=max_nodes` (every `n`, not only powers of two)
/// whose `n`-node rule `I_n` is within `relative` of `reference`:
/// `|I_n - reference| <= relative * |reference|`.
///
/// Used to report how many nodes an integrand needs for a given accuracy,
/// e.g. `1e-14`, against an exact value. The rules are computed afresh (not
/// cached), so a scan does not fill the shared cache; they are bit-for-bit the
/// rules of [`GaussLegendre::rule`]. A `reference` of zero demands an exact
/// zero.
///
/// # Errors
/// [`QuadratureError::InvalidInterval`]; [`QuadratureError::InvalidOptions`]
/// for a non-finite `reference`, a negative or non-finite `relative`, or
/// `max_nodes` outside `1..=MAX_RULE_NODES`; [`QuadratureError::NonFinite`];
/// [`QuadratureError::NotConverged`] (with the `max_nodes` rule) if no rule
/// is close enough.
pub fn nodes_needed<I: Integrand + ?Sized>(
    f: &I,
    a: f64,
    b: f64,
    reference: f64,
    relative: f64,
    max_nodes: usize,
) -> Result<usize, QuadratureError> {
    check_interval(a, b)?;
    if !reference.is_finite() {
        return Err(QuadratureError::options(format!(
            "reference = {reference} must be finite"
        )));
    }
    if !(relative.is_finite() && relative >= 0.0) {
        return Err(QuadratureError::options(format!(
            "relative = {relative} must be finite and >= 0"
        )));
    }
    check_nodes(max_nodes, "max_nodes")?;
    let tolerance = relative * reference.abs();
    let mut last = None;
    for n in 1..=max_nodes {
        let nz = check_nodes(n, "n")?;
        let value = apply(&compute_rule(nz), f, a, b)?;
        let error_estimate = (value - reference).abs();
        if error_estimate <= tolerance {
            return Ok(n);
        }
        last = Some(QuadratureError::NotConverged {
            nodes: n,
            value,
            error_estimate,
            tolerance,
        });
    }
    // max_nodes >= 1, so the loop ran at least once.
    Err(last.unwrap_or_else(|| QuadratureError::options("max_nodes must be >= 1")))
}
