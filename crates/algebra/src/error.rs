//! Errors of the algebra layer.

use std::fmt;

/// What can go wrong in an exact manipulation.
#[derive(Clone, Debug, PartialEq)]
pub enum AlgebraError {
    /// A θ-integral does not converge at the lower limit.
    DivergentIntegral {
        /// Why, e.g. `1/t^3 at t = 0 (θ = 0)`.
        reason: String,
    },
    /// The pole angle is outside `[0, π/2)`.
    InvalidPoleAngle {
        /// The angle given, radians.
        theta0: f64,
    },
    /// A substitution left a field or symbol without a value.
    MissingValue {
        /// The symbol's text.
        symbol: String,
    },
    /// A substitution was asked for a symbol with a negative exponent.
    NegativePowerSubstitution {
        /// The symbol's text.
        symbol: String,
    },
    /// A substitution did not define every field jet that occurs.
    MissingField {
        /// The field jet's text.
        field: String,
    },
}

impl fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlgebraError::DivergentIntegral { reason } => {
                write!(f, "the θ-integral diverges: {reason}")
            }
            AlgebraError::InvalidPoleAngle { theta0 } => write!(
                f,
                "pole angle θ₀ = {theta0} rad is outside the allowed range [0, π/2)"
            ),
            AlgebraError::MissingValue { symbol } => {
                write!(f, "no value given for the symbol {symbol}")
            }
            AlgebraError::NegativePowerSubstitution { symbol } => write!(
                f,
                "cannot substitute {symbol}: it occurs with a negative exponent"
            ),
            AlgebraError::MissingField { field } => {
                write!(f, "the substitution does not define the field {field}")
            }
        }
    }
}

impl std::error::Error for AlgebraError {}
