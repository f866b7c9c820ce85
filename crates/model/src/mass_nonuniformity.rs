//! Step 4.1. Kinetic energy of a resonator with circumferential mass non-uniformity
//! (paper §4.1).
//!
//! With `ρ(φ) = ρ0 [1 + ε_0 + Σ (a_k cos kφ + b_k sin kφ)]` the same velocity
//! `V = ds/dt + Ω z × (r + s)` gives, after the exact `φ`-integration,
//! `T = ½ ẋᵀ M ẋ + Ω ẋᵀ G x + ½ Ω² xᵀ C x + Ω fᵀ ẋ + Ω² gᵀ x + T_rigid`, `x = (p, q)`.
//! Orthogonality decides which harmonics survive: products `cos nφ cos nφ` and
//! `sin nφ sin nφ` contain `cos 0φ` and `cos 2nφ`, so only `k = 0` and `k = 2n` enter `M`;
//! the terms linear in `x` (driven by `Ω̇` and `Ω²` through Lagrange's equations) contain
//! `cos nφ`, so `k = n` enters `f` and `g`.

use crate::density;
use crate::error::ModelError;
use crate::fields::{Fields, general_displacement};
use crate::geometry::Geometry;
use crate::kinetic_energy::velocity;
use hrg_algebra::{Expr, Monomial, PoleAngle, Symbol, qi};
use std::collections::BTreeSet;

fn coord(name: &str, dt: u8) -> Symbol {
    Symbol::Coord {
        name: name.into(),
        dt,
    }
}

/// The quadratic forms of `T` (entries are functions of `θ` before the θ-integration).
#[derive(Clone, Debug, PartialEq)]
pub struct KineticForms {
    /// `M` (2×2, symmetric): `T ⊃ ½ ẋᵀ M ẋ`.
    pub mass: [[Expr; 2]; 2],
    /// `G`: `T ⊃ Ω ẋᵀ G x`.
    pub gyroscopic: [[Expr; 2]; 2],
    /// `C` (symmetric): `T ⊃ ½ Ω² xᵀ C x`.
    pub centrifugal: [[Expr; 2]; 2],
    /// `f`: `T ⊃ Ω fᵀ ẋ`.
    pub velocity_forcing: [Expr; 2],
    /// `g`: `T ⊃ Ω² gᵀ x`.
    pub position_forcing: [Expr; 2],
    /// The rest, free of `p, q` (rigid-body energy).
    pub rigid: Expr,
}

impl KineticForms {
    /// Reads the forms off a `φ`-integrated kinetic energy; anything else left over is an error.
    pub fn from_kinetic(t: &Expr) -> Result<KineticForms, ModelError> {
        let groups = t.collect(|s| matches!(s, Symbol::Coord { .. } | Symbol::Rate { .. }));
        let x = ["p", "q"];
        let get = |pairs: &[(Symbol, i32)]| -> Expr {
            groups
                .get(&Monomial::from_pairs(pairs.iter().cloned()))
                .cloned()
                .unwrap_or_default()
        };
        let om = Symbol::rate();
        let mut used: BTreeSet<Monomial> = BTreeSet::new();
        let mut take = |pairs: Vec<(Symbol, i32)>| -> Expr {
            used.insert(Monomial::from_pairs(pairs.iter().cloned()));
            get(&pairs)
        };
        let mut mass: [[Expr; 2]; 2] = Default::default();
        let mut centrifugal: [[Expr; 2]; 2] = Default::default();
        let mut gyroscopic: [[Expr; 2]; 2] = Default::default();
        for i in 0..2 {
            mass[i][i] = take(vec![(coord(x[i], 1), 2)]).scale(&qi(2));
            centrifugal[i][i] = take(vec![(om.clone(), 2), (coord(x[i], 0), 2)]).scale(&qi(2));
            for j in 0..2 {
                gyroscopic[i][j] = take(vec![
                    (om.clone(), 1),
                    (coord(x[i], 1), 1),
                    (coord(x[j], 0), 1),
                ]);
            }
        }
        let mpq = take(vec![(coord("p", 1), 1), (coord("q", 1), 1)]);
        let cpq = take(vec![
            (om.clone(), 2),
            (coord("p", 0), 1),
            (coord("q", 0), 1),
        ]);
        mass[0][1] = mpq.clone();
        mass[1][0] = mpq;
        centrifugal[0][1] = cpq.clone();
        centrifugal[1][0] = cpq;
        let velocity_forcing = [
            take(vec![(om.clone(), 1), (coord("p", 1), 1)]),
            take(vec![(om.clone(), 1), (coord("q", 1), 1)]),
        ];
        let position_forcing = [
            take(vec![(om.clone(), 2), (coord("p", 0), 1)]),
            take(vec![(om.clone(), 2), (coord("q", 0), 1)]),
        ];
        let mut rigid = Expr::zero();
        for (key, rest) in &groups {
            if used.contains(key) {
                continue;
            }
            if key.degree_in(|s| matches!(s, Symbol::Coord { .. })) == 0 {
                rigid = &rigid + &rest.times_monomial(key);
            } else {
                return Err(ModelError::Structure(format!(
                    "unexpected term {} in T",
                    hrg_algebra::render::monomial(key, hrg_algebra::Style::Text)
                )));
            }
        }
        Ok(KineticForms {
            mass,
            gyroscopic,
            centrifugal,
            velocity_forcing,
            position_forcing,
            rigid,
        })
    }

    /// Applies `f` to every entry.
    pub fn try_map(
        &self,
        f: impl Fn(&Expr) -> Result<Expr, ModelError>,
    ) -> Result<KineticForms, ModelError> {
        let m2 = |m: &[[Expr; 2]; 2]| -> Result<[[Expr; 2]; 2], ModelError> {
            Ok([[f(&m[0][0])?, f(&m[0][1])?], [f(&m[1][0])?, f(&m[1][1])?]])
        };
        Ok(KineticForms {
            mass: m2(&self.mass)?,
            gyroscopic: m2(&self.gyroscopic)?,
            centrifugal: m2(&self.centrifugal)?,
            velocity_forcing: [f(&self.velocity_forcing[0])?, f(&self.velocity_forcing[1])?],
            position_forcing: [f(&self.position_forcing[0])?, f(&self.position_forcing[1])?],
            rigid: f(&self.rigid)?,
        })
    }
}

/// The harmonic orders that occur in an expression.
pub fn orders(e: &Expr) -> BTreeSet<u32> {
    e.symbols().iter().filter_map(density::order_of).collect()
}

/// Which harmonics enter which part of `T`.
#[derive(Clone, Debug, PartialEq)]
pub struct Survival {
    /// Orders in the mass matrix.
    pub mass: BTreeSet<u32>,
    /// Orders in the gyroscopic (Coriolis) matrix.
    pub gyroscopic: BTreeSet<u32>,
    /// Orders in the centrifugal matrix.
    pub centrifugal: BTreeSet<u32>,
    /// Orders in the forcing terms (linear in `p, q`).
    pub forcing: BTreeSet<u32>,
}

/// What step 4.1 establishes.
#[derive(Clone, Debug)]
pub struct NonUniformKinetic {
    /// Mode number.
    pub n: u32,
    /// Highest harmonic order modelled.
    pub kmax: u32,
    /// `ρ(φ)`.
    pub density: Expr,
    /// The `φ`-integrated kinetic energy (functions of `θ`).
    pub phi_integrated: Expr,
    /// Its forms, entries functions of `θ`.
    pub forms: KineticForms,
    /// The forms after the exact θ-integration.
    pub integrated: KineticForms,
    /// Which harmonics survive where.
    pub survival: Survival,
    /// `true` when the Coriolis matrix is that of the uniform resonator scaled by `1 + ε_0`
    /// (no other harmonic enters it).
    pub coriolis_unchanged: bool,
}

fn union(ms: &[&Expr]) -> BTreeSet<u32> {
    ms.iter().flat_map(|e| orders(e)).collect()
}

/// `∫ ½ ρ(φ) h |V|² A B dφ` with `ρ = ρ₀ [1 + ε₀ + Σ (a_k cos kφ + b_k sin kφ)]`: the integrand
/// is linear in the density, so it is formed once with `ρ₀` and each harmonic's part is its
/// φ-moment, `a_k ∫ cos kφ (…) dφ` (orthogonality, term by term), instead of expanding the
/// product with the whole density (the same expression, about ten times faster).
pub fn phi_integrated(g: &Geometry, disp: &Fields, kmax: u32) -> Result<Expr, ModelError> {
    use hrg_algebra::Harmonic;
    let v = velocity(g, &general_displacement(), &Expr::sym(density::rho0()));
    let total: Expr = v.density_parts.iter().cloned().sum();
    let area = &g.lame_a * &g.lame_b;
    let uniform = &disp.substitute_into(&total)? * &area;
    let mut out = &(&Expr::int(1) + &Expr::sym(density::eps0())) * &uniform.integrate_phi();
    for k in 1..=kmax {
        out =
            &out + &(&Expr::sym(density::a(k)) * &uniform.integrate_phi_against(Harmonic::Cos(k)));
        out =
            &out + &(&Expr::sym(density::b(k)) * &uniform.integrate_phi_against(Harmonic::Sin(k)));
    }
    Ok(out)
}

/// Derives the kinetic energy with density harmonics `0 ..= kmax` for mode `n`.
pub fn kinetic(
    g: &Geometry,
    disp: &Fields,
    n: u32,
    kmax: u32,
    pole: PoleAngle,
) -> Result<NonUniformKinetic, ModelError> {
    let rho = density::symbolic(kmax);
    let phi_integrated = phi_integrated(g, disp, kmax)?;
    let forms = KineticForms::from_kinetic(&phi_integrated)?;
    let integrated = forms.try_map(|e| Ok(e.integrate_theta(pole)?))?;
    let f = &forms;
    let survival = Survival {
        mass: union(&[&f.mass[0][0], &f.mass[0][1], &f.mass[1][1]]),
        gyroscopic: union(&[
            &f.gyroscopic[0][0],
            &f.gyroscopic[0][1],
            &f.gyroscopic[1][0],
            &f.gyroscopic[1][1],
        ]),
        centrifugal: union(&[
            &f.centrifugal[0][0],
            &f.centrifugal[0][1],
            &f.centrifugal[1][1],
        ]),
        forcing: union(&[
            &f.velocity_forcing[0],
            &f.velocity_forcing[1],
            &f.position_forcing[0],
            &f.position_forcing[1],
        ]),
    };
    // The uniform Coriolis matrix times (1 + ε0): set every harmonic but ε0 to zero and compare.
    let only_eps0 = |e: &Expr| -> Result<Expr, ModelError> {
        Ok(e.substitute(&|s| {
            (density::is_harmonic_symbol(s) && density::order_of(s) != Some(0)).then(Expr::zero)
        })?)
    };
    let mut coriolis_unchanged = true;
    for i in 0..2 {
        for j in 0..2 {
            if only_eps0(&f.gyroscopic[i][j])? != f.gyroscopic[i][j] {
                coriolis_unchanged = false;
            }
        }
    }
    Ok(NonUniformKinetic {
        n,
        kmax,
        density: rho,
        phi_integrated,
        forms,
        integrated,
        survival,
        coriolis_unchanged,
    })
}

#[cfg(test)]
mod phi_moment_tests {
    use super::*;

    /// The φ-moments give exactly the expression of the direct route (the whole density
    /// multiplied in, then integrated over φ).
    #[test]
    fn moments_equal_the_direct_product() {
        let g = crate::geometry::sphere();
        let n = 2;
        let disp = crate::rayleigh::Profiles::rayleigh(n).fields(n);
        let kmax = 2 * n + 2;
        let rho = density::symbolic(kmax);
        let v = velocity(&g, &general_displacement(), &rho);
        let total: Expr = v.density_parts.iter().cloned().sum();
        let area = &g.lame_a * &g.lame_b;
        let direct = (&disp.substitute_into(&total).unwrap() * &area).integrate_phi();
        assert_eq!(phi_integrated(&g, &disp, kmax).unwrap(), direct);
    }
}
