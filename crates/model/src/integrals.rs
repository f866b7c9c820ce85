//! Named θ-integrals: evaluated by Gauss-Legendre quadrature (the route used for numbers) and
//! exactly by the algebra (the independent cross-check).

use crate::error::ModelError;
use hrg_algebra::{Expr, Name, PoleAngle, ThetaFn, integrate::value, integrate_theta};
use hrg_quadrature::{Estimate, Options};

/// The largest relative disagreement accepted between the exact and the quadrature values.
pub const TOLERANCE: f64 = 1e-9;

/// `I = ∫_{θ0}^{π/2} f(θ) dθ` with a name, its integrand, its exact value and its quadrature.
#[derive(Clone, Debug)]
pub struct NamedIntegral {
    /// Its name, e.g. `I_m`.
    pub name: Name,
    /// What it is, in words.
    pub meaning: String,
    /// The integrand `f(θ)`.
    pub integrand: ThetaFn,
    /// The exact value: in `Q + Q ln 2 + Q π` for `θ0 = 0`, an expression in `θ₀` otherwise.
    pub exact: Expr,
    /// The exact value as a number.
    pub exact_value: f64,
    /// The Gauss-Legendre estimate.
    pub quadrature: Estimate,
}

impl NamedIntegral {
    /// Integrates `f` over `[θ0, π/2]` both ways.
    pub fn new(
        name: Name,
        meaning: &str,
        integrand: ThetaFn,
        pole: PoleAngle,
    ) -> Result<Self, ModelError> {
        let exact = integrate_theta(&integrand, pole)?;
        let exact_value = value(&exact, pole)?;
        let quadrature =
            hrg_quadrature::integrate_theta(&integrand, pole.radians(), &Options::default())?;
        let out = NamedIntegral {
            name,
            meaning: meaning.into(),
            integrand,
            exact,
            exact_value,
            quadrature,
        };
        // The two routes must agree: the quadrature converged to 1e-14, and the closed form is
        // exact up to its evaluation in f64.
        if out.relative_discrepancy() > TOLERANCE {
            return Err(ModelError::Structure(format!(
                "the exact ({}) and quadrature ({}) values of {} disagree",
                out.exact_value, out.quadrature.value, out.name.text
            )));
        }
        Ok(out)
    }

    /// The value used for numbers (quadrature).
    pub fn value(&self) -> f64 {
        self.quadrature.value
    }

    /// `|quadrature - exact| / |exact|`.
    pub fn relative_discrepancy(&self) -> f64 {
        let d = (self.quadrature.value - self.exact_value).abs();
        if self.exact_value == 0.0 {
            d
        } else {
            d / self.exact_value.abs()
        }
    }
}
