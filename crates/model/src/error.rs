//! Errors of the model.

use hrg_algebra::AlgebraError;
use hrg_quadrature::QuadratureError;
use std::fmt;

/// What can go wrong while deriving or evaluating the model.
#[derive(Debug)]
pub enum ModelError {
    /// An exact manipulation failed.
    Algebra(AlgebraError),
    /// A quadrature failed.
    Quadrature(QuadratureError),
    /// A parameter is out of its allowed range.
    Parameter {
        /// The parameter's name as the user spells it (CLI option / TOML key).
        field: String,
        /// The value given.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// The derived expression does not have the structure the next step relies on.
    Structure(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Algebra(e) => write!(f, "{e}"),
            ModelError::Quadrature(e) => write!(f, "quadrature: {e}"),
            ModelError::Parameter {
                field,
                value,
                allowed,
            } => write!(f, "invalid {field} = {value}: allowed range is {allowed}"),
            ModelError::Structure(s) => write!(f, "unexpected structure in the derivation: {s}"),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<AlgebraError> for ModelError {
    fn from(e: AlgebraError) -> Self {
        ModelError::Algebra(e)
    }
}

impl From<QuadratureError> for ModelError {
    fn from(e: QuadratureError) -> Self {
        ModelError::Quadrature(e)
    }
}
