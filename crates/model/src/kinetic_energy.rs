//! Step 6. Kinetic energy in the case frame by the Coriolis theorem (paper §3.5).
//!
//! The case (resonator body) turns at `Ω(t)` about its symmetry axis `z`. A mid-surface point
//! at `r = R m` displaced by `s = u e1 + v e2 + w m` has the absolute velocity
//! `V = ds/dt + Ω z × (r + s)` (relative velocity plus transport velocity; the frame
//! `e1, e2, m` is fixed to the body). With `z = -sin θ e1 + cos θ m`,
//! `T = ½ ∫∫ ρ h |V|² A B dθ dφ`; `|V|²` splits into the relative part (`Ω⁰`), the Coriolis
//! and transport part (`Ω¹`) and the centrifugal part (`Ω²`). After the mode is substituted and
//! `φ` integrated exactly,
//! `T = ½ m (ṗ² + q̇²) + G Ω (ṗ q - p q̇) + ½ m_c Ω² (p² + q²) + T_rigid`.
//! Reference: Goldstein, *Classical Mechanics*, §4.10 (Coriolis theorem); paper §3.5.

use crate::error::ModelError;
use crate::fields::{Fields, general_displacement};
use crate::geometry::{Geometry, Local};
use crate::integrals::NamedIntegral;
use hrg_algebra::{Expr, Monomial, Name, PoleAngle, Symbol, ThetaFn, q, qi};
use std::collections::BTreeMap;

/// `Ω`.
pub fn rate() -> Expr {
    Expr::sym(Symbol::rate())
}

/// `ρ`.
pub fn density() -> Symbol {
    Symbol::param("ρ")
}

/// What step 6 establishes over general fields.
#[derive(Clone, Debug)]
pub struct Velocity {
    /// `ds/dt = u̇ e1 + v̇ e2 + ẇ m`.
    pub relative: Local,
    /// `Ω z × (r + s)`.
    pub transport: Local,
    /// `V = ds/dt + Ω z × (r + s)`.
    pub absolute: Local,
    /// `½ ρ h |V|²`, split by the power of `Ω`: relative, Coriolis/transport, centrifugal.
    pub density_parts: [Expr; 3],
}

/// The velocity of a point of the mid-surface displaced by `s = u e1 + v e2 + w m` (e.g.
/// [`general_displacement`]), with density `rho`.
pub fn velocity(g: &Geometry, s: &Local, rho: &Expr) -> Velocity {
    let relative = s.d_dt();
    let r_plus_s = g.position_local().add(s);
    let transport = g.axis_local.cross(&r_plus_s).scale(&rate());
    let absolute = relative.add(&transport);
    let h = Expr::sym(Symbol::param("h"));
    let density = (&(rho * &h) * &absolute.dot(&absolute)).scale(&q(1, 2));
    let om = Symbol::rate();
    let by = density.collect(|x| *x == om);
    let part = |k: i32| {
        by.get(&Monomial::power(om.clone(), k))
            .cloned()
            .unwrap_or_default()
            .times_monomial(&Monomial::power(om.clone(), k))
    };
    Velocity {
        relative,
        transport,
        absolute,
        density_parts: [part(0), part(1), part(2)],
    }
}

/// The kinetic energy of the mode.
#[derive(Clone, Debug)]
pub struct KineticEnergy {
    /// Over general fields `u, v, w`.
    pub general: Velocity,
    /// `½ ρ h |V|² A B` of the mode, before the `φ`-integration.
    pub density_mode: Expr,
    /// After the exact `φ`-integration (function of `θ`).
    pub phi_integrated: Expr,
    /// The coordinate-free part (rigid rotation energy `½ J Ω²`, no effect on the equations).
    pub rigid: Expr,
    /// `I_m`: `m = π ρ h R² I_m`.
    pub mass_integral: NamedIntegral,
    /// `I_g`: `G = π ρ h R² I_g`.
    pub gyroscopic_integral: NamedIntegral,
    /// `I_c`: `m_c = π ρ h R² I_c`.
    pub centrifugal_integral: NamedIntegral,
    /// `T` in the symbols `m, G, m_c`.
    pub symbolic: Expr,
}

/// Splits `e` by the monomials of the coordinates and the rate; each coefficient must be a
/// single term `params × f(θ)`.
pub fn by_coordinates(e: &Expr) -> Result<BTreeMap<Monomial, (Monomial, ThetaFn)>, ModelError> {
    let mut out = BTreeMap::new();
    for (key, rest) in e.collect(|x| matches!(x, Symbol::Coord { .. } | Symbol::Rate { .. })) {
        let mut t = rest.terms();
        match (t.next(), t.next()) {
            (Some((m, h, c)), None) if h.is_one() => {
                out.insert(key, (m.clone(), c.clone()));
            }
            _ => {
                return Err(ModelError::Structure(format!(
                    "coefficient of {} is not a single term",
                    hrg_algebra::render::monomial(&key, hrg_algebra::Style::Text)
                )));
            }
        }
    }
    Ok(out)
}

fn dot(name: &str) -> Symbol {
    Symbol::Coord {
        name: name.into(),
        dt: 1,
    }
}

fn mono(pairs: &[(Symbol, i32)]) -> Monomial {
    Monomial::from_pairs(pairs.iter().cloned())
}

/// The symbols `m`, `G`, `m_c`.
pub fn mass_symbol() -> Symbol {
    Symbol::param("m")
}

/// `G`, the gyroscopic coefficient.
pub fn gyro_symbol() -> Symbol {
    Symbol::param("G")
}

/// `m_c`, the centrifugal coefficient (mass units).
pub fn centrifugal_symbol() -> Symbol {
    Symbol::Param(Name::new("m_c", "m_c"))
}

/// Step 6 for a uniform resonator, with the mode's fields `disp` (e.g. the Rayleigh mode,
/// [`crate::rayleigh::Profiles::fields`]).
pub fn kinetic_energy(
    g: &Geometry,
    disp: &Fields,
    pole: PoleAngle,
) -> Result<KineticEnergy, ModelError> {
    let rho = Expr::sym(density());
    let general = velocity(g, &general_displacement(), &rho);
    let total_general: Expr = general.density_parts.iter().cloned().sum();
    let area = &g.lame_a * &g.lame_b;
    let density_mode = &disp.substitute_into(&total_general)? * &area;
    let phi_integrated = density_mode.integrate_phi();
    let coeffs = by_coordinates(&phi_integrated)?;
    let (p, qq, om) = (Symbol::coord("p"), Symbol::coord("q"), Symbol::rate());
    let get = |m: Monomial| coeffs.get(&m).cloned();
    let (pre, f_m) = get(mono(&[(dot("p"), 2)]))
        .ok_or_else(|| ModelError::Structure("no ṗ² term in T".into()))?;
    let want = |m: Monomial, f: &ThetaFn| -> bool {
        match get(m) {
            Some((pm, ff)) => pm == pre && ff == *f,
            None => f.is_zero(),
        }
    };
    let (_, f_g) = get(mono(&[(om.clone(), 1), (dot("p"), 1), (qq.clone(), 1)]))
        .unwrap_or((pre.clone(), ThetaFn::zero()));
    let (_, f_c) =
        get(mono(&[(om.clone(), 2), (p.clone(), 2)])).unwrap_or((pre.clone(), ThetaFn::zero()));
    let ok = want(mono(&[(dot("q"), 2)]), &f_m)
        && want(
            mono(&[(om.clone(), 1), (dot("q"), 1), (p.clone(), 1)]),
            &-&f_g,
        )
        && want(mono(&[(om.clone(), 2), (qq.clone(), 2)]), &f_c);
    // Reconstruct T from the identified coefficients plus the rigid part; it must be all of T.
    let rigid =
        phi_integrated.filter(|m, _| m.degree_in(|x| matches!(x, Symbol::Coord { .. })) == 0);
    let sym = |x: Symbol| Expr::sym(x);
    let (pe, qe, pd, qd) = (
        sym(p.clone()),
        sym(qq.clone()),
        sym(dot("p")),
        sym(dot("q")),
    );
    let ome = sym(om.clone());
    let pre_e = Expr::monomial(pre.clone());
    let pq_sq = &(&pe * &pe) + &(&qe * &qe);
    let v_sq = &(&pd * &pd) + &(&qd * &qd);
    let gyro_form = &(&pd * &qe) - &(&qd * &pe);
    let rebuilt = &(&(&(&pre_e * &Expr::theta(f_m.clone())) * &v_sq)
        + &(&(&(&pre_e * &Expr::theta(f_g.clone())) * &ome) * &gyro_form))
        + &(&(&(&pre_e * &Expr::theta(f_c.clone())) * &(&ome * &ome)) * &pq_sq);
    if !ok || &rebuilt + &rigid != phi_integrated {
        return Err(ModelError::Structure(
            "T is not of the form ½ m (ṗ² + q̇²) + G Ω (ṗ q - p q̇) + ½ m_c Ω² (p² + q²) + T_rigid"
                .into(),
        ));
    }
    let expected_pre = mono(&[
        (Symbol::pi(), 1),
        (density(), 1),
        (Symbol::param("h"), 1),
        (Symbol::param("R"), 2),
    ]);
    if pre != expected_pre {
        return Err(ModelError::Structure("unexpected prefactor of T".into()));
    }
    let mass_integral = NamedIntegral::new(
        Name::new("I_m", "I_m"),
        "mass integral, m = π ρ h R² I_m",
        f_m.scale(&qi(2)),
        pole,
    )?;
    let gyroscopic_integral = NamedIntegral::new(
        Name::new("I_g", "I_g"),
        "gyroscopic integral, G = π ρ h R² I_g",
        f_g,
        pole,
    )?;
    let centrifugal_integral = NamedIntegral::new(
        Name::new("I_c", "I_c"),
        "centrifugal integral, m_c = π ρ h R² I_c",
        f_c.scale(&qi(2)),
        pole,
    )?;
    let m = sym(mass_symbol());
    let gg = sym(gyro_symbol());
    let mc = sym(centrifugal_symbol());
    let symbolic = &(&(&m * &v_sq).scale(&q(1, 2)) + &(&(&gg * &ome) * &gyro_form))
        + &(&(&mc * &(&ome * &ome)) * &pq_sq).scale(&q(1, 2));
    Ok(KineticEnergy {
        general,
        density_mode,
        phi_integrated,
        rigid,
        mass_integral,
        gyroscopic_integral,
        centrifugal_integral,
        symbolic,
    })
}
