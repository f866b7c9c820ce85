//! # hrg-algebra: the exact algebra of the HRG derivation
//!
//! Definition. An exact, canonical expression layer for exactly the objects met in deriving
//! the motion equations of a hemispherical resonator (Huo, Ren, Yi & Wang, Chinese Journal of
//! Aeronautics 2020), not a general computer-algebra system:
//!
//! - [`theta::ThetaFn`]: meridian functions, elements of `Q[t, 1/t, 1/(1+t^2)]`,
//!   `t = tan(θ/2)`, with `d/dθ`, an exact zero test and evaluation;
//! - [`fourier::Harmonic`]: `cos kφ`, `sin kφ`, with product-to-sum and `∫_0^{2π}`;
//! - [`symbol::Symbol`]: coordinates `p, q` and their time derivatives, the rate `Ω`, the
//!   displacement fields `u, v, w` with their jets, physical parameters and named constants;
//! - [`expr::Expr`]: canonical sums of `c(θ) · H(φ) · monomial`, with `∂/∂θ`, `∂/∂φ`,
//!   `d/dt` (chain rule), `∂/∂s`, substitution and exact `φ`-integration;
//! - [`integrate`]: exact `θ`-integration over `[θ0, π/2]`;
//! - [`cosine`]: the values of definite integrals as rational functions of `cos θ₀`;
//! - [`render`] and [`trig`]: deterministic plain-text and LaTeX rendering.
//!
//! Requirements. Every coefficient is an exact rational; canonical forms make `==` an exact
//! equality test and make equal expressions render identically.
//!
//! Reference. The ring and its half-angle substitution: physics brief §3 (`shared/physics.md`).

pub mod cosine;
pub mod error;
pub mod expr;
pub mod fourier;
pub mod fraction;
pub mod integrate;
pub mod poly;
pub mod rational;
pub mod render;
pub mod symbol;
pub mod theta;
pub mod trig;

pub use error::AlgebraError;
pub use expr::{Expr, Monomial};
pub use fourier::Harmonic;
pub use fraction::Fraction;
pub use integrate::{PoleAngle, antiderivative, at_closed_pole, integrate_theta};
pub use rational::{Q, q, qi};
pub use render::Style;
pub use symbol::{DensityPart, Name, Symbol, Var};
pub use theta::ThetaFn;
