//! Step B.2. A removed point mass: its effect on the split, the principal axes and the
//! unbalance, and the classic trimming patterns.
//!
//! Definition. A point mass `δm` at `(θ, φ)` adds `δm ΔM(θ, φ)` to the mass matrix with the
//! point-mass forms of `hrg-model` (step 4.4). The derivation here shows that
//! `ΔM = S(θ) 1 + D(θ) [[cos 2nφ, sin 2nφ], [sin 2nφ, -cos 2nφ]]` exactly, with
//! `S = (U² + V² + W²)/2` and `D = (U² + W² - V²)/2` (at the rim `D = n²/2`): an added mass
//! makes its own azimuth the heavy (low-frequency) axis, a removed one (`δm < 0`) the light
//! axis. Against the `2n`-th harmonic, `M ⊃ π ρ0 h R² (J/2) ε_2n [[cos 2nφ_2n, ...]]`, a point
//! mass is the equivalent harmonic `ε_2n = 2 δm D(θ) / (π ρ0 h R² J)` at `φ_2n = φ`.
//!
//! Classic pattern: `2n` equal removals `δm` at `φ_h + jπ/n` (the heavy axes of a harmonic with
//! maxima at `φ_h`) all add the same anisotropy (`2nφ_j = 2nφ_h + 2πj`), so they cancel
//! `ε_2n` with `δm = π ρ0 h R² J ε_2n / (4n D(θ))` per site, while their unbalance cancels by
//! symmetry (`Σ_j e^{i k jπ/n} = 0` for `k = n - 1, n, n + 1`): the pattern trims the split and
//! leaves the stem load as it was.
//!
//! Reference. Fox, J. Sound Vib. 142 (1990) (point-mass trimming of rings); the paper's §4.

use hrg_algebra::{Expr, Harmonic, Monomial, ThetaFn};
use hrg_model::ModelError;
use hrg_model::point_mass::PointMassForms;

/// What step B.2 establishes.
#[derive(Clone, Debug)]
pub struct RemovalForms {
    /// Mode number.
    pub n: u32,
    /// `S(θ)`, the isotropic part of `ΔM` per unit mass.
    pub isotropic: ThetaFn,
    /// `D(θ)`, the anisotropic part of `ΔM` per unit mass.
    pub anisotropic: ThetaFn,
    /// `true` when `ΔM` is exactly `S 1 + D [[cos 2nφ, sin 2nφ], [sin 2nφ, -cos 2nφ]]`.
    pub form_checked: bool,
}

/// Reads `S` and `D` off the point-mass forms and checks the form exactly.
pub fn removal_forms(n: u32, pf: &PointMassForms) -> Result<RemovalForms, ModelError> {
    let m = &pf.forms.mass;
    let half = hrg_algebra::q(1, 2);
    let iso = (&m[0][0] + &m[1][1]).scale(&half);
    let aniso = (&m[0][0] - &m[1][1]).scale(&half);
    let only = |e: &Expr, h: Harmonic| -> Result<ThetaFn, ModelError> {
        let mut f = ThetaFn::zero();
        for (mono, hh, c) in e.terms() {
            if !mono.is_one() {
                return Err(ModelError::Structure(
                    "a point-mass form with a parameter".into(),
                ));
            }
            if hh == h {
                f = &f + c;
            }
        }
        Ok(f)
    };
    let s = only(&iso, Harmonic::ONE)?;
    let d = only(&aniso, Harmonic::Cos(2 * n))?;
    let c2n = Expr::term(d.clone(), Harmonic::Cos(2 * n), Monomial::one());
    let s2n = Expr::term(d.clone(), Harmonic::Sin(2 * n), Monomial::one());
    let form_checked =
        iso == Expr::theta(s.clone()) && aniso == c2n && m[0][1] == s2n && m[1][0] == s2n;
    Ok(RemovalForms {
        n,
        isotropic: s,
        anisotropic: d,
        form_checked,
    })
}

impl RemovalForms {
    /// The equivalent `ε_2n` of a point mass `δm` (kg) at latitude `θ` (degrees):
    /// `2 δm D(θ) / (π ρ0 h R² J)`, with `base = π ρ0 h R²`.
    pub fn equivalent_amplitude(&self, mass_kg: f64, theta_deg: f64, base: f64, j: f64) -> f64 {
        2.0 * mass_kg * self.anisotropic.eval(theta_deg.to_radians()) / (base * j)
    }

    /// The removal per site of the classic `2n`-site pattern at latitude `θ` that cancels
    /// `ε_2n`: `base J ε_2n / (4n D(θ))`.
    pub fn pattern_mass(&self, eps: f64, theta_deg: f64, base: f64, j: f64) -> f64 {
        base * j * eps / (4.0 * self.n as f64 * self.anisotropic.eval(theta_deg.to_radians()))
    }
}
