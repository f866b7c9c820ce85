//! Step 7. Lagrange's equations (paper §3.6).
//!
//! For each generalised coordinate `x ∈ {p, q}`:
//! `d/dt (∂L/∂ẋ) - ∂L/∂x + ∂F/∂ẋ = 0`, with `L = T - Π` and the Rayleigh dissipation function
//! `F = ½ (ω₀/Q) m (ṗ² + q̇²)`. Every intermediate term is kept (as sympy's
//! `LagrangesMethod` does). Divided by the modal mass and written with `G = -n K m`,
//! `k = ω₀² m`, `m_c = c m`:
//! `p̈ + (ω₀/Q) ṗ - 2 n K Ω q̇ - n K Ω̇ q + (ω₀² - c Ω²) p = 0` and its companion for `q`.
//! Reference: Goldstein §1.4-1.5 (Lagrange, Rayleigh dissipation); paper §3.6.

use crate::error::ModelError;
use crate::kinetic_energy::{centrifugal_symbol, gyro_symbol, mass_symbol};
use hrg_algebra::{Expr, Monomial, Name, Symbol, Var, q, qi};

/// `ω₀`.
pub fn omega0() -> Symbol {
    Symbol::Param(Name::new("ω₀", "\\omega_0"))
}

/// `Q`, the quality factor.
pub fn quality() -> Symbol {
    Symbol::param("Q")
}

/// `K`, the precession factor.
pub fn precession() -> Symbol {
    Symbol::param("K")
}

/// `c`, the centrifugal coefficient per unit modal mass.
pub fn centrifugal_per_mass() -> Symbol {
    Symbol::param("c")
}

/// `k`, the modal stiffness.
pub fn stiffness_symbol() -> Symbol {
    Symbol::param("k")
}

/// The terms of Lagrange's equation for one coordinate.
#[derive(Clone, Debug)]
pub struct LagrangeTerms {
    /// The coordinate.
    pub coord: Symbol,
    /// `∂L/∂ẋ`.
    pub dl_dxdot: Expr,
    /// `d/dt ∂L/∂ẋ`.
    pub ddt_dl_dxdot: Expr,
    /// `∂L/∂x`.
    pub dl_dx: Expr,
    /// `∂F/∂ẋ`.
    pub df_dxdot: Expr,
    /// `d/dt ∂L/∂ẋ - ∂L/∂x + ∂F/∂ẋ` (`= 0`).
    pub equation: Expr,
}

/// Lagrange's equations of `L` with dissipation `F` for the given coordinates.
pub fn lagrange(l: &Expr, f: &Expr, coords: &[Symbol]) -> Vec<LagrangeTerms> {
    coords
        .iter()
        .map(|x| {
            let xd = x
                .derivative(Var::Time)
                .expect("a coordinate depends on time");
            let dl_dxdot = l.partial(&xd);
            let ddt_dl_dxdot = dl_dxdot.derivative(Var::Time);
            let dl_dx = l.partial(x);
            let df_dxdot = f.partial(&xd);
            let equation = &(&ddt_dl_dxdot - &dl_dx) + &df_dxdot;
            LagrangeTerms {
                coord: x.clone(),
                dl_dxdot,
                ddt_dl_dxdot,
                dl_dx,
                df_dxdot,
                equation,
            }
        })
        .collect()
}

/// The 2×2 coefficient matrices of `M ẍ + C ẋ + K x = 0` read off the equations
/// (rows: equations, columns: `p, q`), for the time-derivative order `dt` (2, 1, 0).
pub fn matrix(eqs: &[Expr], coords: &[Symbol], dt: u8) -> Vec<Vec<Expr>> {
    eqs.iter()
        .map(|e| {
            coords
                .iter()
                .map(|x| {
                    let mut s = x.clone();
                    for _ in 0..dt {
                        s = s.derivative(Var::Time).expect("coordinate");
                    }
                    e.coefficient(&Monomial::power(s, 1), |y| {
                        matches!(y, Symbol::Coord { .. })
                    })
                })
                .collect()
        })
        .collect()
}

/// What step 7 establishes.
#[derive(Clone, Debug)]
pub struct MotionEquations {
    /// `L = T - Π` in the symbols `m, G, m_c, k`.
    pub lagrangian: Expr,
    /// `F = ½ (ω₀/Q) m (ṗ² + q̇²)`.
    pub dissipation: Expr,
    /// The terms for `p` and for `q`.
    pub terms: Vec<LagrangeTerms>,
    /// The equations per unit modal mass, in `K, ω₀, c, Q`.
    pub per_unit_mass: Vec<Expr>,
    /// Mass, velocity and displacement matrices of the per-unit-mass equations.
    pub matrices: [Vec<Vec<Expr>>; 3],
}

/// Derives the motion equations of the ideal resonator from `T` (symbolic) and `Π = ½k(p²+q²)`.
pub fn motion_equations(t: &Expr, n: u32) -> Result<MotionEquations, ModelError> {
    let (p, qq) = crate::rayleigh::coords();
    let k = Expr::sym(stiffness_symbol());
    let potential = (&k * &(&(&p * &p) + &(&qq * &qq))).scale(&q(1, 2));
    let lagrangian = t - &potential;
    let m = Expr::sym(mass_symbol());
    let pd = p.derivative(Var::Time);
    let qd = qq.derivative(Var::Time);
    let damping = Expr::monomial(Monomial::from_pairs([(omega0(), 1), (quality(), -1)]));
    let dissipation = (&(&damping * &m) * &(&(&pd * &pd) + &(&qd * &qd))).scale(&q(1, 2));
    let coords = [Symbol::coord("p"), Symbol::coord("q")];
    let terms = lagrange(&lagrangian, &dissipation, &coords);
    let inv_m = Monomial::power(mass_symbol(), -1);
    let nn = qi(n as i64);
    let sym = |s: Symbol| Expr::sym(s);
    let rules = |s: &Symbol| -> Option<Expr> {
        if *s == gyro_symbol() {
            Some((&sym(precession()) * &m).scale(&-nn.clone()))
        } else if *s == stiffness_symbol() {
            Some(&(&sym(omega0()) * &sym(omega0())) * &m)
        } else if *s == centrifugal_symbol() {
            Some(&sym(centrifugal_per_mass()) * &m)
        } else {
            None
        }
    };
    let per_unit_mass = terms
        .iter()
        .map(|t| t.equation.times_monomial(&inv_m).substitute(&rules))
        .collect::<Result<Vec<_>, _>>()?;
    for e in &per_unit_mass {
        if e.symbols().contains(&mass_symbol()) {
            return Err(ModelError::Structure(
                "the modal mass does not cancel from the equations".into(),
            ));
        }
    }
    let matrices = [
        matrix(&per_unit_mass, &coords, 2),
        matrix(&per_unit_mass, &coords, 1),
        matrix(&per_unit_mass, &coords, 0),
    ];
    Ok(MotionEquations {
        lagrangian,
        dissipation,
        terms,
        per_unit_mass,
        matrices,
    })
}
