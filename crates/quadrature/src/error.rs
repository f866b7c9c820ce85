//! The error type of the crate.
//!
//! Every public function validates its input and reports a problem through
//! [`QuadratureError`] instead of panicking.

use std::fmt;

/// Everything that can go wrong when computing a quadrature.
#[derive(Debug, Clone, PartialEq)]
pub enum QuadratureError {
    /// The interval `[a, b]` cannot be used: an endpoint is NaN or infinite,
    /// `a > b`, or the length `b - a` overflows.
    InvalidInterval {
        /// Lower endpoint as given.
        a: f64,
        /// Upper endpoint as given.
        b: f64,
    },
    /// The pole angle of a theta-integral `int_{theta0}^{pi/2}` is not in
    /// `[0, pi/2)` (this includes NaN).
    InvalidPoleAngle {
        /// The rejected pole angle.
        theta0: f64,
    },
    /// The integrand returned NaN or an infinity at `x`, or the weighted sum
    /// of the rule overflowed when the value at `x` was added.
    NonFinite {
        /// The abscissa at which the non-finite value appeared.
        x: f64,
    },
    /// The N-against-2N comparison did not meet the tolerance before the
    /// node budget ran out (or, for [`nodes_needed`](crate::nodes_needed), no
    /// rule reached the reference value).
    NotConverged {
        /// Number of nodes of the last (largest) rule evaluated.
        nodes: usize,
        /// Value of that rule.
        value: f64,
        /// The last error estimate (`|I_2N - I_N|`, or `|I_n - reference|`).
        error_estimate: f64,
        /// The bound the error estimate had to meet.
        tolerance: f64,
    },
    /// An option or argument is outside its allowed range.
    InvalidOptions {
        /// What is wrong, naming the offending parameter.
        reason: String,
    },
}

impl QuadratureError {
    /// Shorthand for [`QuadratureError::InvalidOptions`].
    pub(crate) fn options(reason: impl Into<String>) -> Self {
        Self::InvalidOptions {
            reason: reason.into(),
        }
    }
}

impl fmt::Display for QuadratureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInterval { a, b } => write!(
                f,
                "invalid integration interval [{a}, {b}]: the endpoints must be finite \
                 with a <= b and a finite length b - a"
            ),
            Self::InvalidPoleAngle { theta0 } => write!(
                f,
                "invalid pole angle theta0 = {theta0}: theta0 must lie in [0, pi/2) \
                 (the theta-integrals run over [theta0, pi/2])"
            ),
            Self::NonFinite { x } => write!(
                f,
                "the integrand is not finite at x = {x} (it returned NaN or an infinity, \
                 or the weighted sum overflowed there)"
            ),
            Self::NotConverged {
                nodes,
                value,
                error_estimate,
                tolerance,
            } => write!(
                f,
                "Gauss-Legendre quadrature did not converge: with {nodes} nodes the value is \
                 {value:e} with error estimate {error_estimate:e}, above the tolerance {tolerance:e}"
            ),
            Self::InvalidOptions { reason } => write!(f, "invalid quadrature options: {reason}"),
        }
    }
}

impl std::error::Error for QuadratureError {}
