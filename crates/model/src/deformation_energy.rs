//! Steps 3 and 5. Deformation energy (paper §3.3, Eqs. (11)-(16), and its evaluation for the
//! mode).
//!
//! Strains at distance `z` from the mid-surface (Kirchhoff-Love, thin shell, `z/R` neglected):
//! `ε_α(z) = ε_α + z κ1`, `ε_β(z) = ε_β + z κ2`, `γ(z) = γ_αβ + 2 z χ`. Plane stress with
//! `Ē = E/(1-ν²)`: `σ_α = Ē(ε_α(z) + ν ε_β(z))`, `σ_β = Ē(ε_β(z) + ν ε_α(z))`,
//! `τ = Ē (1-ν)/2 · γ(z)`. The energy density `(σ_α ε_α + σ_β ε_β + τ γ)/2` integrated over
//! `z ∈ [-h/2, h/2]` splits into a membrane part with `C = Ē h` and a bending-torsion part with
//! `D = Ē h³/12`:
//! `Π = ½∫∫ C[ε_α² + ε_β² + 2ν ε_α ε_β + (1-ν)/2 γ²] A B dα dβ
//! + ½∫∫ D[κ1² + κ2² + 2ν κ1 κ2 + 2(1-ν) χ²] A B dα dβ`.
//!
//! Under the inextensional hypothesis (ε_α = ε_β = γ = 0) only the second integral remains.
//!
//! Reference: Novozhilov §6; Soedel §2.8 (with the tensor twist, physics brief §2).

use crate::error::ModelError;
use crate::geometry::Geometry;
use crate::integrals::NamedIntegral;
use crate::rayleigh::Mode;
use hrg_algebra::{Expr, Monomial, Name, PoleAngle, Symbol, q, qi};

/// The strain symbols of the energy density.
pub fn strain_symbols() -> [Symbol; 6] {
    [
        Symbol::Param(Name::new("ε_α", "\\varepsilon_\\alpha")),
        Symbol::Param(Name::new("ε_β", "\\varepsilon_\\beta")),
        Symbol::Param(Name::new("γ_αβ", "\\gamma_{\\alpha\\beta}")),
        Symbol::Param(Name::new("κ₁", "\\kappa_1")),
        Symbol::Param(Name::new("κ₂", "\\kappa_2")),
        Symbol::Param(Name::new("χ", "\\chi")),
    ]
}

/// `Ē = E/(1-ν²)`, the plane-stress modulus.
pub fn e_bar() -> Symbol {
    Symbol::Param(Name::new("Ē", "\\bar{E}"))
}

/// `ν`.
pub fn nu() -> Symbol {
    Symbol::param("ν")
}

/// `h`.
pub fn thickness() -> Symbol {
    Symbol::param("h")
}

/// `D = E h³/(12(1-ν²))`, the bending stiffness.
pub fn bending_stiffness() -> Symbol {
    Symbol::param("D")
}

/// `C = E h/(1-ν²)`, the membrane stiffness.
pub fn membrane_stiffness() -> Symbol {
    Symbol::param("C")
}

fn zsym() -> Symbol {
    Symbol::param("z")
}

fn s(x: &Symbol) -> Expr {
    Expr::sym(x.clone())
}

/// What step 3 establishes.
#[derive(Clone, Debug)]
pub struct DeformationEnergy {
    /// `ε_α(z), ε_β(z), γ(z)`.
    pub strains_at_z: [Expr; 3],
    /// `σ_α, σ_β, τ_αβ`.
    pub stresses: [Expr; 3],
    /// `(σ_α ε_α(z) + σ_β ε_β(z) + τ γ(z))/2`.
    pub density_at_z: Expr,
    /// `∫ density dz` over the thickness.
    pub density: Expr,
    /// Its membrane part (terms in `ε_α, ε_β, γ`).
    pub membrane: Expr,
    /// Its bending-torsion part (terms in `κ1, κ2, χ`).
    pub bending: Expr,
    /// The membrane part with `Ē h` replaced by `C`.
    pub membrane_in_c: Expr,
    /// The bending part with `Ē h³` replaced by `12 D`.
    pub bending_in_d: Expr,
}

/// `∫_{-h/2}^{h/2} z^k dz = h^(k+1) / (2^k (k+1))` for even `k`, 0 for odd `k`.
pub fn integrate_thickness(e: &Expr) -> Expr {
    let z = zsym();
    let mut out = Expr::zero();
    for (key, rest) in e.collect(|x| *x == z) {
        let k = key.exponent(&z);
        if k % 2 == 1 {
            continue;
        }
        let w = q(1, (1i64 << k) * (k as i64 + 1));
        out = &out
            + &rest
                .times_monomial(&Monomial::power(thickness(), k + 1))
                .scale(&w);
    }
    out
}

/// Derives the density of the deformation energy.
pub fn deformation_energy() -> DeformationEnergy {
    let [ea, eb, g, k1, k2, chi] = strain_symbols().map(|x| s(&x));
    let z = s(&zsym());
    let nu = s(&nu());
    let eb_ = s(&e_bar());
    let one = Expr::int(1);
    let ea_z = &ea + &(&z * &k1);
    let eb_z = &eb + &(&z * &k2);
    let g_z = &g + &(&z * &chi).scale(&qi(2));
    let sa = &eb_ * &(&ea_z + &(&nu * &eb_z));
    let sb = &eb_ * &(&eb_z + &(&nu * &ea_z));
    let tau = &(&eb_ * &(&one - &nu)).scale(&q(1, 2)) * &g_z;
    let density_at_z = (&(&(&sa * &ea_z) + &(&sb * &eb_z)) + &(&tau * &g_z)).scale(&q(1, 2));
    let density = integrate_thickness(&density_at_z);
    let membrane_syms = strain_symbols()[..3].to_vec();
    let groups = density.collect(|x| membrane_syms.contains(x));
    let mut membrane = Expr::zero();
    let mut bending = Expr::zero();
    for (key, rest) in groups {
        let part = &rest * &Expr::monomial(key.clone());
        if key.is_one() {
            bending = &bending + &part;
        } else {
            membrane = &membrane + &part;
        }
    }
    let c = s(&membrane_stiffness());
    let d = s(&bending_stiffness());
    let membrane_in_c =
        membrane.times_monomial(&Monomial::from_pairs([(e_bar(), -1), (thickness(), -1)])) * &c;
    let bending_in_d = bending
        .times_monomial(&Monomial::from_pairs([(e_bar(), -1), (thickness(), -3)]))
        .scale(&qi(12))
        * &d;
    DeformationEnergy {
        strains_at_z: [ea_z, eb_z, g_z],
        stresses: [sa, sb, tau],
        density_at_z,
        density,
        membrane,
        bending,
        membrane_in_c,
        bending_in_d,
    }
}

/// What step 5 establishes.
#[derive(Clone, Debug)]
pub struct ModeEnergy {
    /// The bending density of the mode, times `A B`, before the `φ`-integration.
    pub density: Expr,
    /// After the exact `φ`-integration.
    pub phi_integrated: Expr,
    /// The `ν`-free and `ν` parts of the `p²` coefficient are opposite: the energy carries the
    /// factor `(1 - ν)` exactly.
    pub one_minus_nu_factor: bool,
    /// `I_k`, with `k = π D (1-ν) I_k / R²`.
    pub stiffness_integral: NamedIntegral,
    /// `Π = ½ k (p² + q²)` with `k` in symbols `D, ν, R` and `I_k`.
    pub potential: Expr,
}

/// Step 5: the deformation energy of the mode.
pub fn mode_energy(
    g: &Geometry,
    de: &DeformationEnergy,
    mode: &Mode,
    pole: PoleAngle,
) -> Result<ModeEnergy, ModelError> {
    let st = &mode.strains;
    let syms = strain_symbols();
    let values = [
        st.eps_alpha.clone(),
        st.eps_beta.clone(),
        st.gamma.clone(),
        st.kappa1.clone(),
        st.kappa2.clone(),
        st.chi.clone(),
    ];
    let dens = de
        .bending_in_d
        .substitute(&|x| syms.iter().position(|y| y == x).map(|i| values[i].clone()))?;
    let area = &g.lame_a * &g.lame_b;
    let density = &dens * &area;
    let phi_integrated = density.integrate_phi();
    // Coefficient of p²: π D R^-2 (G0(θ) + ν G1(θ)).
    let coords = |x: &Symbol| matches!(x, Symbol::Coord { .. });
    let p2 = Monomial::power(Symbol::coord("p"), 2);
    let q2 = Monomial::power(Symbol::coord("q"), 2);
    let pq = Monomial::from_pairs([(Symbol::coord("p"), 1), (Symbol::coord("q"), 1)]);
    let cp = phi_integrated.coefficient(&p2, coords);
    let cq = phi_integrated.coefficient(&q2, coords);
    let cpq = phi_integrated.coefficient(&pq, coords);
    if cp != cq || !cpq.is_zero() {
        return Err(ModelError::Structure(
            "the deformation energy of the mode is not of the form k (p² + q²)/2".into(),
        ));
    }
    let nu_s = nu();
    let by_nu = cp.collect(|x| *x == nu_s);
    let g0 = by_nu.get(&Monomial::one()).cloned().unwrap_or_default();
    let g1 = by_nu
        .get(&Monomial::power(nu_s.clone(), 1))
        .cloned()
        .unwrap_or_default();
    let one_minus_nu_factor = (&g0 + &g1).is_zero() && by_nu.len() <= 2;
    if !one_minus_nu_factor {
        return Err(ModelError::Structure(
            "the bending energy of the mode is not proportional to (1 - ν)".into(),
        ));
    }
    // g0 = (π D / R²) f(θ) / 2 ... extract the θ-function: k/2 = g0 (1-ν) => k = 2 g0 (1 - ν).
    let prefactor = Monomial::from_pairs([
        (Symbol::pi(), 1),
        (bending_stiffness(), 1),
        (Symbol::param("R"), -2),
    ]);
    let f = theta_part(&g0, &prefactor)?;
    let integrand = f.scale(&qi(2));
    let stiffness_integral = NamedIntegral::new(
        Name::new("I_k", "I_k"),
        "stiffness integral, k = π D (1 - ν) I_k / R²",
        integrand,
        pole,
    )?;
    let (p, qq) = crate::rayleigh::coords();
    let k = stiffness_symbolic();
    let potential = (&k * &(&(&p * &p) + &(&qq * &qq))).scale(&q(1, 2));
    Ok(ModeEnergy {
        density,
        phi_integrated,
        one_minus_nu_factor,
        stiffness_integral,
        potential,
    })
}

/// `k = π D (1 - ν) I_k R⁻²` as an expression in symbols.
pub fn stiffness_symbolic() -> Expr {
    let base = Expr::monomial(Monomial::from_pairs([
        (Symbol::pi(), 1),
        (bending_stiffness(), 1),
        (Symbol::param("I_k"), 1),
        (Symbol::param("R"), -2),
    ]));
    &base * &(&Expr::int(1) - &Expr::sym(nu()))
}

/// The theta-function `f` in `e = prefactor · f(θ)`; an error when `e` has another form.
pub fn theta_part(e: &Expr, prefactor: &Monomial) -> Result<hrg_algebra::ThetaFn, ModelError> {
    let mut terms = e.terms();
    match (terms.next(), terms.next()) {
        (Some((m, h, c)), None) if m == prefactor && h.is_one() => Ok(c.clone()),
        (None, _) => Ok(hrg_algebra::ThetaFn::zero()),
        _ => Err(ModelError::Structure(format!(
            "expected {} × f(θ), found {}",
            hrg_algebra::render::monomial(prefactor, hrg_algebra::Style::Text),
            hrg_algebra::render::expr(e, hrg_algebra::Style::Text)
        ))),
    }
}
