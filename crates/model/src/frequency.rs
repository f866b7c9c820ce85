//! Step 8. Natural frequency and precession factor (paper §3.7, Eqs. (35)-(46)).
//!
//! For constant `Ω` and without damping the equations per unit mass read
//! `p̈ - 2υ Ω q̇ + (ω₀² - c Ω²) p = 0`, `q̈ + 2υ Ω ṗ + (ω₀² - c Ω²) q = 0` with `υ = n K`.
//! With `Z = p + j q`: `Z̈ + 2 j υ Ω Ż + (ω₀² - c Ω²) Z = 0` (derived here from the two real
//! equations, its real and imaginary parts checked). `Z = e^(j λ t)` gives the characteristic
//! polynomial `P(λ) = -λ² - 2 υ Ω λ + ω₀² - c Ω² = -(λ + υ Ω)² + ω²` with
//! `ω² = ω₀² + (υ² - c) Ω²` (both `Ω²` terms kept; the paper's `ω = √(ω₀² + υ² Ω²)` drops the
//! centrifugal one), so `Z = e^(-j υ Ω t) [D1 e^(j ω t) + D2 e^(-j ω t)]`, with the mean
//! `-υ Ω` and half-difference `ω` of the roots computed and the sum substituted back.
//! The standing wave `A cos n(φ - ϑ)`, expanded ([`StandingWave`]), has `(p, q) =
//! A (cos nϑ, sin nϑ)`, so `Z = A e^(j n ϑ)` and `ϑ = arg(Z)/n`.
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
    /// The equations for constant `Ω` without damping (`Ω̇` and `ω₀/Q` dropped, `Ω²` kept).
    pub constant_rate: Vec<Expr>,
    /// `Z̈ + 2 j υ Ω Ż + (ω₀² - c Ω²) Z`, built from the coefficients of [`Self::constant_rate`].
    pub complex_equation: Expr,
    /// The real and imaginary parts of `complex_equation` with `Z = p + j q` are the two real
    /// equations (checked exactly, `j² = -1`).
    pub complex_equation_checked: bool,
    /// `P(λ) = e^(-j λ t) (complex equation at Z = e^(j λ t))`, a real polynomial in `λ`.
    pub characteristic: Expr,
    /// `ω² = (coefficient of λ / 2)² + P(0)`: `ω₀² + (υ² - c) Ω²`.
    pub omega_squared: Expr,
    /// [`Self::omega_squared`] written with the Bryan coefficient `υ = n K` of
    /// [`Self::upsilon`]: `K` replaced by `υ / n` (exact), `ω₀² + (υ² - c) Ω²`.
    pub omega_squared_upsilon: Expr,
    /// `omega_squared_upsilon` with `υ = n K` substituted back is `omega_squared` (exact).
    pub omega_squared_upsilon_checked: bool,
    /// The roots `λ₁,₂ = -υ Ω ± ω` of `P`.
    pub roots: [Expr; 2],
    /// `P(λ₁) = P(λ₂) = 0` with `ω²` from [`Self::omega_squared`] (checked exactly).
    pub roots_checked: bool,
    /// `(λ₁ + λ₂)/2`, computed from [`Self::roots`]: `-υ Ω`, the rate at which `Z` turns.
    pub root_mean: Expr,
    /// `(λ₁ - λ₂)/2`, computed from [`Self::roots`]: `ω`.
    pub root_half_difference: Expr,
    /// The general solution `Z = D₁ e^(j λ₁ t) + D₂ e^(j λ₂ t) = e^(j (λ₁+λ₂)/2 t)
    /// [D₁ e^(j (λ₁-λ₂)/2 t) + D₂ e^(-j (λ₁-λ₂)/2 t)]`: the mean is `-υ Ω` and the
    /// half-difference `ω` exactly, and the sum, substituted into [`Self::complex_equation`]
    /// (written in `υ`), vanishes with `ω²` from [`Self::omega_squared_upsilon`].
    pub general_solution_checked: bool,
    /// The standing wave `A cos n(φ - ϑ)` read as the coordinates `p, q` and `Z`.
    pub standing_wave: StandingWave,
    /// `dϑ/dt = -(υ/n) Ω`: the azimuth rate of the standing wave on the body.
    pub azimuth_rate: Expr,
    /// `ω₀² = Λ E h² / ((1 + ν) ρ R⁴)` as a quotient in `Λ, E, h, ν, ρ, R`.
    pub omega0_squared_material: Fraction,
    /// `k/m` with `D = E h³ / (12 (1 - ν²))` and `Λ = I_k / (12 I_m)` equals
    /// [`Self::omega0_squared_material`] (checked exactly by cross-multiplication).
    pub omega0_squared_material_checked: bool,
}

/// The standing wave `w = A W(θ) cos n(φ - ϑ)` with antinode at `ϑ`, expanded and read as
/// the coordinates of the mode `w = W(θ) (p cos nφ + q sin nφ)` (paper §3.4, Eq. (17)).
///
/// Definition. `cos n(φ - ϑ) = Re[e^(j n φ) e^(-j n ϑ)]` with `e^(j n φ) = cos nφ + j sin nφ`
/// (harmonics of the algebra) and `e^(-j n ϑ) = cos nϑ - j sin nϑ` (`cos nϑ`, `sin nϑ` as
/// symbols); the product is reduced with `j² = -1`. The coefficients of `cos nφ` and
/// `sin nφ` are `p = A cos nϑ` and `q = A sin nϑ`, so `Z = p + j q = A (cos nϑ + j sin nϑ)
/// = A e^(j n ϑ)` and `ϑ = arg(Z)/n`.
///
/// Requirements. `n >= 1`; [`Self::checked`] holds when the expansion times `W(θ)` is the
/// mode's `w` with these `p, q`, when it equals `A cos n(φ - ϑ)` numerically at sample
/// points, and when `(Z/A) e^(-j n ϑ) = cos² nϑ + sin² nϑ` (real), i.e. `Z/A = e^(j n ϑ)`.
///
/// Reference. Euler's formula; the mode (4.1)-(4.3) of the steps.
#[derive(Clone, Debug)]
pub struct StandingWave {
    /// The mode order `n`: `Z = A e^(j n ϑ)`, `ϑ = arg(Z)/n`.
    pub order: u32,
    /// `A cos n(φ - ϑ) = A cos nϑ cos nφ + A sin nϑ sin nφ` (computed).
    pub expansion: Expr,
    /// `(p, q)`, the coefficients of `cos nφ` and `sin nφ` in [`Self::expansion`].
    pub coordinates: [Expr; 2],
    /// `Z = p + j q`.
    pub complex: Expr,
    /// The three checks of the requirements hold.
    pub checked: bool,
}

/// `A`, the amplitude of a standing wave.
pub fn wave_amplitude() -> Symbol {
    Symbol::param("A")
}

/// `cos nϑ` (`sine = false`) or `sin nϑ` of the standing wave's azimuth `ϑ`, a symbol.
pub fn azimuth_harmonic(n: u32, sine: bool) -> Symbol {
    let f = if sine { "sin" } else { "cos" };
    Symbol::Param(hrg_algebra::Name::new(
        &format!("{f} {n}ϑ"),
        &format!("\\{f} {n}\\vartheta"),
    ))
}

/// The standing wave of order `n` (see [`StandingWave`]).
pub fn standing_wave(n: u32) -> Result<StandingWave, ModelError> {
    use hrg_algebra::Harmonic;
    let j = Expr::sym(imaginary_unit());
    let a = Expr::sym(wave_amplitude());
    let (c, s) = (
        Expr::sym(azimuth_harmonic(n, false)),
        Expr::sym(azimuth_harmonic(n, true)),
    );
    let e_phi = &Expr::harmonic(Harmonic::Cos(n)) + &(&j * &Expr::harmonic(Harmonic::Sin(n)));
    let e_minus_theta = &c - &(&j * &s);
    let (re, _) = reduce_j(&(&e_phi * &e_minus_theta));
    let expansion = &a * &re;
    let read = |h: Harmonic| -> Expr {
        expansion
            .terms()
            .filter(|(_, hh, _)| *hh == h)
            .map(|(m, _, th)| Expr::term(th.clone(), Harmonic::ONE, m.clone()))
            .sum()
    };
    let (p, q) = (read(Harmonic::Cos(n)), read(Harmonic::Sin(n)));
    let complex = &p + &(&j * &q);
    // (a) W(θ) times the expansion is the mode's w with these p, q
    let mode_w = crate::rayleigh::separated_unknown(n).displacement().m;
    let w_profile = Expr::sym(Symbol::profile("W"));
    let as_mode = mode_w
        .substitute(&|x| match x {
            Symbol::Coord { name, dt: 0 } if name == "p" => Some(p.clone()),
            Symbol::Coord { name, dt: 0 } if name == "q" => Some(q.clone()),
            _ => None,
        })
        .map_err(|e| ModelError::Structure(e.to_string()))?;
    let matches_mode = as_mode == &w_profile * &expansion;
    // (b) numerically A cos n(φ - ϑ) at sample points
    let nn = n as f64;
    let numeric = [(0.3, 0.7), (2.1, -0.4), (5.0, 1.9)]
        .iter()
        .all(|&(phi, th)| {
            let env = |x: &Symbol| {
                if *x == wave_amplitude() {
                    Some(1.5)
                } else if *x == azimuth_harmonic(n, false) {
                    Some((nn * th).cos())
                } else if *x == azimuth_harmonic(n, true) {
                    Some((nn * th).sin())
                } else {
                    None
                }
            };
            expansion
                .eval(&env, 0.0, phi)
                .is_ok_and(|v| (v - 1.5 * (nn * (phi - th)).cos()).abs() < 1e-12)
        });
    // (c) (Z/A) e^(-j n ϑ) = cos² nϑ + sin² nϑ: Z/A is e^(j n ϑ)
    let z_over_a = &c + &(&j * &s);
    let unit = &(&c * &c) + &(&s * &s);
    let (re_c, im_c) = reduce_j(&(&z_over_a * &e_minus_theta));
    let polar = re_c == unit && im_c.is_zero() && complex == &a * &z_over_a;
    Ok(StandingWave {
        order: n,
        expansion,
        coordinates: [p, q],
        complex,
        checked: matches_mode && numeric && polar,
    })
}

/// `true` when `e`, a polynomial of degree at most 2 in `ω`, vanishes with `ω²` replaced by
/// `omega_squared` ([`Expr::vanishes_with_square`]).
fn vanishes_with(e: &Expr, omega_squared: &Expr) -> bool {
    e.vanishes_with_square(&omega_symbol(), omega_squared)
}

/// `j`, the imaginary unit of `Z = p + j q` (reduced with `j² = -1` by [`reduce_j`]).
pub fn imaginary_unit() -> Symbol {
    Symbol::constant("j", "j")
}

/// `Z = p + j q` and its time derivatives (`dt = 0, 1, 2`).
pub fn complex_coordinate(dt: u8) -> Symbol {
    Symbol::Coord {
        name: "Z".into(),
        dt,
    }
}

/// `λ`, the angular frequency of a trial solution `Z = e^(j λ t)`.
pub fn trial_frequency() -> Symbol {
    Symbol::Param(hrg_algebra::Name::new("λ", "\\lambda"))
}

/// `ω`, the angular frequency of the standing wave in the rotating frame.
pub fn omega_symbol() -> Symbol {
    Symbol::Param(hrg_algebra::Name::new("ω", "\\omega"))
}

/// `υ`, the Bryan coefficient `n K` of the Coriolis coupling (`-2 υ Ω q̇` in the `p` equation).
pub fn upsilon_symbol() -> Symbol {
    Symbol::Param(hrg_algebra::Name::new("υ", "\\upsilon"))
}

/// `(real part, imaginary part)` of an expression polynomial in `j`, with `j² = -1`.
pub fn reduce_j(e: &Expr) -> (Expr, Expr) {
    let j = imaginary_unit();
    let by = e.collect(|s| *s == j);
    let (mut re, mut im) = (Expr::zero(), Expr::zero());
    for (m, c) in by {
        let k = m.exponent(&j).rem_euclid(4);
        match k {
            0 => re = &re + &c,
            1 => im = &im + &c,
            2 => re = &re - &c,
            _ => im = &im - &c,
        }
    }
    (re, im)
}

fn coord(name: &str, dt: u8) -> Symbol {
    Symbol::Coord {
        name: name.into(),
        dt,
    }
}

/// The complex equation from the two real ones: with `e_p = p̈ + a ṗ + b q̇ + c p + d q` and
/// `e_q = q̈ + a q̇ - b ṗ + c q - d p`, `e_p + j e_q = Z̈ + (a - j b) Ż + (c - j d) Z`.
/// Returns the equation and whether its real and imaginary parts give `e_p` and `e_q` back.
fn complex_form(ep: &Expr, eq: &Expr) -> (Expr, bool) {
    let coords = |s: &Symbol| matches!(s, Symbol::Coord { .. });
    let co =
        |e: &Expr, name: &str, dt: u8| e.coefficient(&Monomial::power(coord(name, dt), 1), coords);
    let j = Expr::sym(imaginary_unit());
    let a = co(ep, "p", 1);
    let b = co(ep, "q", 1);
    let c = co(ep, "p", 0);
    let d = co(ep, "q", 0);
    let z = |dt| Expr::sym(complex_coordinate(dt));
    let ze = &(&z(2) * &co(ep, "p", 2))
        + &(&(&(&a - &(&j * &b)) * &z(1)) + &(&(&c - &(&j * &d)) * &z(0)));
    // Check: substitute Z = p + j q and split.
    let sub = ze
        .substitute(&|s| match s {
            Symbol::Coord { name, dt } if name == "Z" => {
                Some(&Expr::sym(coord("p", *dt)) + &(&j * &Expr::sym(coord("q", *dt))))
            }
            _ => None,
        })
        .ok();
    let ok = sub.is_some_and(|e| {
        let (re, im) = reduce_j(&e);
        re == *ep && im == *eq
    });
    (ze, ok)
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

    // Constant Ω, no damping: drop Ω̇ and 1/Q, keep Ω².
    let constant_rate: Vec<Expr> = eqs
        .per_unit_mass
        .iter()
        .map(|e| {
            e.filter(|m, _| {
                let (_, dot) = rate_order(m);
                !dot && m.exponent(&qsym) == 0
            })
        })
        .collect();
    let (complex_equation, complex_equation_checked) =
        complex_form(&constant_rate[0], &constant_rate[1]);
    // Z = e^(j λ t): Z -> 1, Ż -> j λ, Z̈ -> -λ² (the common factor e^(j λ t) divided out).
    let w = Expr::sym(trial_frequency());
    let j = Expr::sym(imaginary_unit());
    let trial = complex_equation
        .substitute(&|s| match s {
            Symbol::Coord { name, dt } if name == "Z" => Some(match dt {
                0 => Expr::int(1),
                1 => &j * &w,
                _ => -&(&w * &w),
            }),
            _ => None,
        })
        .map_err(|e| ModelError::Structure(e.to_string()))?;
    let (characteristic, imaginary) = reduce_j(&trial);
    if !imaginary.is_zero() {
        return Err(ModelError::Structure(
            "the characteristic polynomial of Z is not real".into(),
        ));
    }
    let wsym = trial_frequency();
    let by_w = characteristic.collect(|s| *s == wsym);
    let wc = |k: i32| {
        by_w.get(&Monomial::power(wsym.clone(), k))
            .cloned()
            .unwrap_or_default()
    };
    if wc(2) != Expr::int(-1) {
        return Err(ModelError::Structure("P(λ) is not monic in -λ²".into()));
    }
    // -w² + b w + c0 = -(w - b/2)² + (b/2)² + c0
    let half_b = wc(1).scale(&hrg_algebra::q(1, 2));
    let omega_squared = &(&half_b * &half_b) + &wc(0);
    // the same with υ: K = υ / n, and back (υ = n K, derived above from the equations)
    let ups = Expr::sym(upsilon_symbol());
    let omega_squared_upsilon = omega_squared
        .subs(&precession(), &ups.scale(&hrg_algebra::q(1, n as i64)))
        .map_err(|e| ModelError::Structure(e.to_string()))?;
    let omega_squared_upsilon_checked = omega_squared_upsilon
        .subs(&upsilon_symbol(), &upsilon)
        .is_ok_and(|e| e == omega_squared)
        && !omega_squared_upsilon.symbols().contains(&precession());
    // the roots in υ like (8.6): the shift -υ Ω is half the coefficient of λ with K = υ / n,
    // checked on the characteristic polynomial written in υ
    let to_upsilon = |e: &Expr| {
        e.subs(&precession(), &ups.scale(&hrg_algebra::q(1, n as i64)))
            .map_err(|e| ModelError::Structure(e.to_string()))
    };
    let half_b_upsilon = to_upsilon(&half_b)?;
    let characteristic_upsilon = to_upsilon(&characteristic)?;
    let om = Expr::sym(omega_symbol());
    let roots = [&half_b_upsilon + &om, &half_b_upsilon - &om];
    let roots_checked = roots.iter().all(|r| {
        characteristic_upsilon
            .subs(&wsym, r)
            .is_ok_and(|e| vanishes_with(&e, &omega_squared_upsilon))
    });
    // Z = D₁ e^(j λ₁ t) + D₂ e^(j λ₂ t) = e^(j m t) [D₁ e^(j d t) + D₂ e^(-j d t)] with the
    // mean m and half-difference d of the roots, computed here
    let half = hrg_algebra::q(1, 2);
    let root_mean = (&roots[0] + &roots[1]).scale(&half);
    let root_half_difference = (&roots[0] - &roots[1]).scale(&half);
    let expected_mean = -&(&ups * &Expr::sym(Symbol::rate()));
    // the general solution in the complex equation: Z⁽ᵏ⁾ = Σ (j λᵢ)ᵏ Dᵢ Eᵢ, Eᵢ = e^(j λᵢ t)
    let branch = |i: usize| {
        Expr::monomial(Monomial::from_pairs([
            (Symbol::param(&format!("D{}", i + 1)), 1),
            (Symbol::param(&format!("E{}", i + 1)), 1),
        ]))
    };
    let complex_upsilon = to_upsilon(&complex_equation)?;
    let general = complex_upsilon
        .substitute(&|s| match s {
            Symbol::Coord { name, dt } if name == "Z" => Some(
                (0..2)
                    .map(|i| &(&j * &roots[i]).pow(u32::from(*dt)) * &branch(i))
                    .sum(),
            ),
            _ => None,
        })
        .map_err(|e| ModelError::Structure(e.to_string()))?;
    let (general_re, general_im) = reduce_j(&general);
    let general_solution_checked = root_mean == expected_mean
        && root_half_difference == om
        && (0..2).all(|i| {
            let key = match branch(i).terms().next() {
                Some((m, _, _)) => m.clone(),
                None => return false,
            };
            let is_branch = |s: &Symbol| matches!(s, Symbol::Param(_)) && key.exponent(s) > 0;
            [&general_re, &general_im].iter().all(|part| {
                vanishes_with(&part.coefficient(&key, is_branch), &omega_squared_upsilon)
            })
        })
        && [&general_re, &general_im].iter().all(|part| {
            // nothing but the two branches
            part.terms().all(|(m, _, _)| {
                (0..2).any(|i| {
                    branch(i)
                        .terms()
                        .all(|(k, _, _)| k.factors().all(|(s, e)| m.exponent(s) == e))
                })
            })
        });
    let standing_wave = standing_wave(n)?;
    let azimuth_rate = (&upsilon * &Expr::sym(Symbol::rate())).scale(&hrg_algebra::q(-1, n as i64));
    // ω₀² = Λ E h² / ((1 + ν) ρ R⁴), checked against k/m with D = E h³/(12 (1 - ν²)) and
    // Λ = I_k/(12 I_m):  Λ E h² · 12 (1 - ν²) ρ h R⁴ I_m = I_k ... cross-multiplied.
    let p = |name: &str, e: i32| Monomial::power(Symbol::param(name), e);
    let nu = Expr::sym(Symbol::param("ν"));
    let one = Expr::int(1);
    let lam = Symbol::Param(hrg_algebra::Name::new("Λ", "\\Lambda"));
    let omega0_squared_material = Fraction::new(
        Expr::monomial(Monomial::from_pairs([
            (lam.clone(), 1),
            (Symbol::param("E"), 1),
            (Symbol::param("h"), 2),
        ])),
        (&one + &nu).times_monomial(&p("ρ", 1).mul(&p("R", 4))),
    );
    // k/m = π D (1 - ν) I_k / R² / (π ρ h R² I_m) with D = E h³ / (12 (1 - ν²)):
    // numerator E h³ (1 - ν) I_k, denominator 12 (1 - ν²) ρ h R⁴ I_m.
    let km = Fraction::new(
        (&one - &nu).times_monomial(&Monomial::from_pairs([
            (Symbol::param("E"), 1),
            (Symbol::param("h"), 3),
            (Symbol::param("I_k"), 1),
        ])),
        (&(&one - &(&nu * &nu)) * &Expr::int(12)).times_monomial(&Monomial::from_pairs([
            (Symbol::param("ρ"), 1),
            (Symbol::param("h"), 1),
            (Symbol::param("R"), 4),
            (Symbol::param("I_m"), 1),
        ])),
    );
    // with Λ = I_k / (12 I_m): Λ E h² / ((1 + ν) ρ R⁴) = I_k E h² / (12 I_m (1 + ν) ρ R⁴)
    let material_in_integrals = Fraction::new(
        omega0_squared_material
            .num
            .subs(&lam, &Expr::sym(Symbol::param("I_k")))
            .unwrap_or_default(),
        omega0_squared_material
            .den
            .times_monomial(&Monomial::from_pairs([(Symbol::param("I_m"), 1)]))
            .scale(&qi(12)),
    );
    // and k/m as derived: ω₀² with D = E h³ X, X = 1 / (12 (1 - ν²)).
    let derived = omega0_squared
        .subs(
            &Symbol::param("D"),
            &Expr::monomial(Monomial::from_pairs([
                (Symbol::param("E"), 1),
                (Symbol::param("h"), 3),
            ])),
        )
        .map_err(|e| ModelError::Structure(e.to_string()))?;
    let derived = Fraction::new(derived, (&one - &(&nu * &nu)).scale(&qi(12)));
    let omega0_squared_material_checked = material_in_integrals.equals(&km) && derived.equals(&km);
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
        constant_rate,
        complex_equation,
        complex_equation_checked,
        characteristic,
        omega_squared,
        omega_squared_upsilon,
        omega_squared_upsilon_checked,
        roots,
        roots_checked,
        root_mean,
        root_half_difference,
        general_solution_checked,
        standing_wave,
        azimuth_rate,
        omega0_squared_material,
        omega0_squared_material_checked,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standing_wave_reads_p_and_q_off_cos_n_phi_and_sin_n_phi() {
        for n in 2..=5 {
            let sw = standing_wave(n).unwrap();
            assert!(sw.checked, "n = {n}");
            let a = Expr::sym(wave_amplitude());
            assert_eq!(
                sw.coordinates[0],
                &a * &Expr::sym(azimuth_harmonic(n, false))
            );
            assert_eq!(
                sw.coordinates[1],
                &a * &Expr::sym(azimuth_harmonic(n, true))
            );
            let (re, im) = reduce_j(&sw.complex);
            assert_eq!(
                (re, im),
                (sw.coordinates[0].clone(), sw.coordinates[1].clone())
            );
        }
    }

    #[test]
    fn vanishes_with_rejects_what_is_not_a_root() {
        // λ = -υ Ω ± ω is a root of -(λ + υ Ω)² + ω²; λ = ω is not (unless υ Ω = 0)
        let om = Expr::sym(omega_symbol());
        let shift = &Expr::sym(upsilon_symbol()) * &Expr::sym(Symbol::rate());
        let omega_sq = Expr::sym(Symbol::param("W2"));
        let p = |l: &Expr| -&(&(l + &shift) * &(l + &shift)) + om.pow(2);
        assert!(vanishes_with(&p(&(&om - &shift)), &om.pow(2)));
        assert!(!vanishes_with(&p(&om), &om.pow(2)));
        // ω² must be replaced by the given value
        assert!(!vanishes_with(&(&om.pow(2) - &Expr::int(1)), &omega_sq));
        assert!(vanishes_with(&(&om.pow(2) - &omega_sq), &omega_sq));
    }
}
