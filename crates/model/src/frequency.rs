//! Step 8. Natural frequency and precession factor (paper §3.7, Eqs. (35)-(46)).
//!
//! Neglecting `Ω²`, `Ω̇` and `ω₀/Q`, the equations per unit mass read
//! `p̈ - 2υ Ω q̇ + ω₀² p = 0`, `q̈ + 2υ Ω ṗ + ω₀² q = 0` with `υ = n K`. With `Z = p + j q`:
//! `Z̈ + 2 j υ Ω Ż + ω₀² Z = 0`, whose solution for constant `Ω` is
//! `Z = e^(-j υ Ω t) [D1 e^(j ω t) + D2 e^(-j ω t)]`, `ω = √(ω₀² + υ² Ω²)`.
//! `Z` turns at `-υ Ω` in the complex plane, so the standing wave turns at `-υ Ω / n = -K Ω`
//! on the body (it lags; `(1 - K) Ω` in inertial space) and its azimuth is
//! `ϑ = ϑ₀ - K ∫ Ω dt`. From the coefficients: `K = -G/(n m) = -I_g/(n I_m)`,
//! `ω₀² = k/m = D (1-ν) I_k / (ρ h R⁴ I_m) = Λ E h² / ((1+ν) ρ R⁴)`, `Λ = I_k / (12 I_m)`,
//! using `D (1-ν) = E h³ / (12 (1+ν))`; `c = m_c/m = I_c/I_m`.

use crate::error::ModelError;
use crate::integrals::NamedIntegral;
use crate::lagrange::{MotionEquations, precession, quality};
use hrg_algebra::{Expr, Fraction, Monomial, Symbol, qi};

/// What step 8 establishes.
#[derive(Clone, Debug)]
pub struct FrequencyAnalysis {
    /// The equations with `Ω²`, `Ω̇` and `ω₀/Q` neglected.
    pub reduced: Vec<Expr>,
    /// The coefficient `-2υ` of `Ω q̇` in the `p` equation, read off the reduced equations.
    pub coriolis_coefficient: Expr,
    /// `υ = n K` (symbolic, from the equations).
    pub upsilon: Expr,
    /// The exact precession factor `K = -I_g/(n I_m)`.
    pub precession_factor: Fraction,
    /// `K` as a number (from the quadrature values).
    pub precession_factor_value: f64,
    /// `Λ = I_k/(12 I_m)` in `ω₀² = Λ E h² / ((1+ν) ρ R⁴)`.
    pub frequency_constant: Fraction,
    /// `Λ` as a number.
    pub frequency_constant_value: f64,
    /// `c = I_c/I_m`.
    pub centrifugal: Fraction,
    /// `c` as a number.
    pub centrifugal_value: f64,
    /// `c = (n² + 1) K / 2` holds exactly.
    pub centrifugal_identity: bool,
    /// `ω₀² = k/m` with `k = π D (1 - ν) I_k / R²` and `m = π ρ h R² I_m` (symbols).
    pub omega0_squared: Expr,
}

fn rate_order(m: &Monomial) -> (i32, bool) {
    let mut power = 0;
    let mut dot = false;
    for (s, e) in m.factors() {
        if let Symbol::Rate { dt } = s {
            if *dt == 0 {
                power += e;
            } else {
                dot = true;
            }
        }
    }
    (power, dot)
}

/// Step 8 from the motion equations and the named integrals.
pub fn frequency_analysis(
    eqs: &MotionEquations,
    n: u32,
    i_m: &NamedIntegral,
    i_g: &NamedIntegral,
    i_c: &NamedIntegral,
    i_k: &NamedIntegral,
) -> Result<FrequencyAnalysis, ModelError> {
    let qsym = quality();
    let reduced: Vec<Expr> = eqs
        .per_unit_mass
        .iter()
        .map(|e| {
            e.filter(|m, _| {
                let (pw, dot) = rate_order(m);
                pw < 2 && !dot && m.exponent(&qsym) == 0
            })
        })
        .collect();
    let coords = |s: &Symbol| matches!(s, Symbol::Coord { .. } | Symbol::Rate { .. });
    let qdot = Symbol::Coord {
        name: "q".into(),
        dt: 1,
    };
    let pdot = Symbol::Coord {
        name: "p".into(),
        dt: 1,
    };
    let key = |x: &Symbol| Monomial::from_pairs([(Symbol::rate(), 1), (x.clone(), 1)]);
    let a = reduced[0].coefficient(&key(&qdot), coords);
    let b = reduced[1].coefficient(&key(&pdot), coords);
    if &a + &b != Expr::zero() {
        return Err(ModelError::Structure(
            "the Coriolis coupling is not antisymmetric".into(),
        ));
    }
    let upsilon = a.scale(&hrg_algebra::q(-1, 2));
    if upsilon != Expr::sym(precession()).scale(&qi(n as i64)) {
        return Err(ModelError::Structure("υ is not n K".into()));
    }
    let nn = Expr::int(n as i64);
    let precession_factor = Fraction::new(-&i_g.exact, &nn * &i_m.exact);
    let precession_factor_value = -i_g.value() / (n as f64 * i_m.value());
    let frequency_constant = Fraction::new(i_k.exact.clone(), i_m.exact.scale(&qi(12)));
    let frequency_constant_value = i_k.value() / (12.0 * i_m.value());
    let centrifugal = Fraction::new(i_c.exact.clone(), i_m.exact.clone());
    let centrifugal_value = i_c.value() / i_m.value();
    // c = (n²+1) K / 2  <=>  2 n I_c = -(n²+1) I_g
    let centrifugal_identity =
        i_c.exact.scale(&qi(2 * n as i64)) == i_g.exact.scale(&qi(-(n as i64 * n as i64 + 1)));
    // ω₀² = k/m from the symbolic stiffness and modal mass.
    let mass = Monomial::from_pairs([
        (Symbol::pi(), 1),
        (Symbol::param("ρ"), 1),
        (Symbol::param("h"), 1),
        (Symbol::param("R"), 2),
        (Symbol::param("I_m"), 1),
    ]);
    let inv_mass = Monomial::from_pairs(mass.factors().map(|(s, e)| (s.clone(), -e)));
    let omega0_squared = crate::deformation_energy::stiffness_symbolic().times_monomial(&inv_mass);
    Ok(FrequencyAnalysis {
        reduced,
        coriolis_coefficient: a,
        upsilon,
        precession_factor,
        precession_factor_value,
        frequency_constant,
        frequency_constant_value,
        centrifugal,
        centrifugal_value,
        centrifugal_identity,
        omega0_squared,
    })
}
