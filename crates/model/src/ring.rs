//! The thin-ring comparison model, computed by the same machinery as the shell.
//!
//! A ring of radius `R` and rectangular section `b × h` at the rim (`θ = π/2`) with the
//! inextensional in-plane mode `u = 0`, `v = p sin nφ - q cos nφ`, `w = -n(p cos nφ + q sin nφ)`
//! (`U = 0, V = 1, W = -n`). Its kinetic energy is `½ ∫ ρ A |V|² R dφ` with the same velocity
//! `V = ds/dt + Ω z × (r + s)` as the shell; its bending energy is `½ ∫ E I κ₂² R dφ` with the
//! shell's `κ₂` at the rim, `I/A = h²/12`. Classical results (Bryan 1890; Fox 1990):
//! `K = 2/(n² + 1)`, `ω² = E h² n² (n² - 1)² / (12 ρ R⁴ (n² + 1))`.

use crate::error::ModelError;
use crate::fields::general_displacement;
use crate::geometry::Geometry;
use crate::kinetic_energy::{by_coordinates, density, velocity};
use crate::rayleigh::Profiles;
use crate::strains::kirchhoff_love;
use hrg_algebra::{Expr, Fraction, Monomial, PoleAngle, Symbol, ThetaFn, qi};

/// What the ring comparison establishes.
#[derive(Clone, Debug)]
pub struct RingModel {
    /// Mode number.
    pub n: u32,
    /// Modal mass per `π ρ A R`: `1 + n²`.
    pub mass: Expr,
    /// Gyroscopic coefficient per `π ρ A R`: `-2n`.
    pub gyroscopic: Expr,
    /// Stiffness per `π E I / R³`: `n² (n² - 1)²`.
    pub stiffness: Expr,
    /// `K = -G/(n m)`.
    pub precession_factor: Fraction,
    /// `ω² ρ R⁴ / (E h²) = n²(n²-1)² / (12 (n²+1))`.
    pub frequency_constant: Fraction,
}

fn at_rim(e: &Expr) -> Result<Expr, ModelError> {
    let one = qi(1);
    e.try_map_theta(|c: &ThetaFn| -> Result<Expr, ModelError> {
        Ok(Expr::rational(c.eval_t_exact(&one).ok_or_else(|| {
            ModelError::Structure("pole at the rim".into())
        })?))
    })
}

impl RingModel {
    /// `K_ring` exactly, as the quotient of the two rational constants of its fraction
    /// (`2/5` for n = 2); `None` if either is not a rational constant.
    pub fn precession_factor_exact(&self) -> Option<hrg_algebra::Q> {
        let f = &self.precession_factor;
        let (n, d) = (f.num.as_rational()?, f.den.as_rational()?);
        (d != hrg_algebra::qi(0)).then(|| n / d)
    }

    /// `K_ring` as a number (exact rationals: no constant to evaluate).
    pub fn precession_factor_value(&self) -> f64 {
        self.precession_factor
            .value(PoleAngle::CLOSED)
            .unwrap_or(f64::NAN)
    }

    /// `Λ_ring = ω² ρ R⁴ / (E h²)` as a number.
    pub fn frequency_constant_value(&self) -> f64 {
        self.frequency_constant
            .value(PoleAngle::CLOSED)
            .unwrap_or(f64::NAN)
    }

    /// The ring's natural frequency (Hz) for the radius, thickness and material of `r`:
    /// `ω² = Λ_ring E h² / (ρ R⁴)`.
    pub fn frequency_hz(&self, r: &crate::resonator::Resonator) -> f64 {
        (self.frequency_constant_value() * r.youngs_modulus * r.thickness.powi(2)
            / (r.density * r.radius.powi(4)))
        .sqrt()
            / (2.0 * std::f64::consts::PI)
    }
}

/// Derives the ring model for mode `n`.
pub fn ring(g: &Geometry, n: u32) -> Result<RingModel, ModelError> {
    let profiles = Profiles {
        u: ThetaFn::zero(),
        v: ThetaFn::one(),
        w: ThetaFn::constant(qi(-(n as i64))),
    };
    let disp = profiles.fields(n);
    let rho = Expr::sym(density());
    let vel = velocity(g, &general_displacement(), &rho);
    let total: Expr = vel.density_parts.iter().cloned().sum();
    // per unit length: ρ A instead of ρ h, arc element R dφ
    let t_density = at_rim(&disp.substitute_into(&total)?)?;
    let t = t_density.integrate_phi();
    let c = by_coordinates(&t)?;
    let pd = Symbol::Coord {
        name: "p".into(),
        dt: 1,
    };
    let key_m = Monomial::power(pd.clone(), 2);
    let key_g = Monomial::from_pairs([(Symbol::rate(), 1), (pd, 1), (Symbol::coord("q"), 1)]);
    let base = Monomial::from_pairs([(Symbol::pi(), 1), (density(), 1), (Symbol::param("h"), 1)]);
    let get = |k: &Monomial| -> Result<Expr, ModelError> {
        match c.get(k) {
            Some((m, f)) if *m == base => Ok(Expr::theta(f.clone())),
            _ => Err(ModelError::Structure(
                "unexpected ring kinetic energy".into(),
            )),
        }
    };
    let mass = get(&key_m)?.scale(&qi(2));
    let gyroscopic = get(&key_g)?;
    let strains = kirchhoff_love(g).substitute(&disp)?;
    let k2 = at_rim(&strains.kappa2)?;
    let bend = (&k2 * &k2).integrate_phi();
    let key_p2 = Monomial::power(Symbol::coord("p"), 2);
    let kcoef = bend.coefficient(&key_p2, |s| matches!(s, Symbol::Coord { .. }));
    // Π = ½ E I R ∮ κ₂² dφ = ½ k (p² + q²), so k = E I R × (coefficient of p² in ∮ κ₂² dφ);
    // that coefficient is π S / R⁴, hence k / (π E I / R³) = S = coefficient × R⁴ / π.
    let stiffness = kcoef.times_monomial(&Monomial::from_pairs([
        (Symbol::param("R"), 4),
        (Symbol::pi(), -1),
    ]));
    let nn = Expr::int(n as i64);
    let precession_factor = Fraction::new(-&gyroscopic, &nn * &mass);
    let frequency_constant = Fraction::new(stiffness.clone(), mass.scale(&qi(12)));
    Ok(RingModel {
        n,
        mass,
        gyroscopic,
        stiffness,
        precession_factor,
        frequency_constant,
    })
}
