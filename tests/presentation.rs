//! The closed forms in the pole angle read as a physicist writes them (issue 12, Presentation):
//! functions of `c = cos θ₀` with `ln(1 + cos θ₀)`, checked exactly against the closed pole and
//! numerically against Gauss-Legendre quadrature of the integrands, and the sign and order
//! conventions of sums and fractions.

use hrg_algebra::cosine::CosForm;
use hrg_algebra::render::{self, Options};
use hrg_algebra::{
    Expr, Fraction, PoleAngle, Style, Symbol, ThetaFn, at_closed_pole, integrate_theta, q, qi,
};
use hrg_model::derive;
use hrg_model::integrals::NamedIntegral;

fn lin(r: hrg_algebra::Q, l: hrg_algebra::Q) -> Expr {
    &Expr::rational(r) + &Expr::sym(Symbol::ln2()).scale(&l)
}

fn text(e: &Expr) -> String {
    render::expr_with(e, Style::Text, &Options::integrated())
}

fn integrals(d: &hrg_model::IdealDerivation) -> [&NamedIntegral; 4] {
    [
        &d.kinetic.mass_integral,
        &d.kinetic.gyroscopic_integral,
        &d.kinetic.centrifugal_integral,
        &d.mode_energy.stiffness_integral,
    ]
}

#[test]
fn theta0_forms_are_functions_of_cos_theta0_and_reduce_to_the_closed_pole() {
    for (n, angles) in [(2u32, &[5.0, 20.0, 45.0][..]), (3, &[20.0]), (6, &[30.0])] {
        let closed = derive(n, 0.0).unwrap();
        for &deg in angles {
            let d = derive(n, deg).unwrap();
            for (i, i0) in integrals(&d).into_iter().zip(integrals(&closed)) {
                let syms = i.exact.symbols();
                // ln 2 cancels, ln(1 - cos θ₀) and θ₀ itself do not occur
                for s in [
                    Symbol::ln2(),
                    Symbol::ln_one_minus_cos_theta0(),
                    Symbol::theta0(),
                ] {
                    assert!(
                        !syms.contains(&s),
                        "{} (n = {n}): {}",
                        i.name.text,
                        s.text()
                    );
                }
                // every coefficient is a rational function of cos θ₀, and exactly so
                for (_, _, c) in i.exact.terms() {
                    let cf = CosForm::of(c).expect("even in tan(θ₀/2)");
                    assert_eq!(cf.to_theta(), *c);
                }
                // exactly the closed-pole value at θ₀ = 0
                assert_eq!(at_closed_pole(&i.exact).as_ref(), Some(&i0.exact));
                assert_eq!(
                    integrate_theta(&i.integrand, PoleAngle::CLOSED).unwrap(),
                    i0.exact
                );
                // and the quadrature of the integrand over [θ₀, π/2]
                let rel = (i.exact_value - i.quadrature.value).abs() / i.quadrature.value.abs();
                assert!(rel < 1e-10, "{} n = {n} θ₀ = {deg}°: {rel:e}", i.name.text);
            }
            // K(θ₀) → K(0) exactly
            let k = &d.frequency.precession_factor;
            let k0 = Fraction::new(
                at_closed_pole(&k.num).unwrap(),
                at_closed_pole(&k.den).unwrap(),
            );
            assert!(k0.equals(&closed.frequency.precession_factor));
        }
    }
}

#[test]
fn the_printed_theta0_forms_are_the_integrals() {
    let d = derive(2, 20.0).unwrap();
    let i_m = &d.kinetic.mass_integral;
    let i_g = &d.kinetic.gyroscopic_integral;
    let i_k = &d.mode_energy.stiffness_integral;
    assert_eq!(
        text(&i_k.exact),
        "48 cos θ₀ (cos²θ₀ + 3 cos θ₀ + 3) / (1 + cos θ₀)³"
    );
    assert_eq!(
        text(&i_m.exact),
        "20 ln(1 + cos θ₀) - cos θ₀ (cos³θ₀ - 11 cos²θ₀ + 42 cos θ₀ + 42) / (3 (1 + cos θ₀))"
    );
    assert_eq!(
        text(&i_g.exact),
        "4/3 cos θ₀ (cos²θ₀ - 6 cos θ₀ + 21) - 32 ln(1 + cos θ₀)"
    );
    assert_eq!(
        d.frequency
            .precession_factor
            .render(Style::Text, &Options::integrated()),
        "(48 ln(1 + cos θ₀) - 2 cos θ₀ (cos²θ₀ - 6 cos θ₀ + 21)) / (60 ln(1 + cos θ₀) \
         - cos θ₀ (cos³θ₀ - 11 cos²θ₀ + 42 cos θ₀ + 42) / (1 + cos θ₀))"
    );
    // the printed forms, typed in, against Gauss-Legendre quadrature of the integrands at
    // several pole angles (an independent reading of what is printed)
    for deg in [1.0_f64, 10.0, 20.0, 35.0, 60.0, 80.0] {
        let d = derive(2, deg).unwrap();
        let c = deg.to_radians().cos();
        let l = c.ln_1p();
        let printed = [
            (
                &d.kinetic.mass_integral,
                20.0 * l - c * (c.powi(3) - 11.0 * c * c + 42.0 * c + 42.0) / (3.0 * (1.0 + c)),
            ),
            (
                &d.kinetic.gyroscopic_integral,
                4.0 / 3.0 * c * (c * c - 6.0 * c + 21.0) - 32.0 * l,
            ),
            (
                &d.kinetic.centrifugal_integral,
                40.0 * l - 5.0 / 3.0 * c * (c * c - 6.0 * c + 21.0),
            ),
            (
                &d.mode_energy.stiffness_integral,
                48.0 * c * (c * c + 3.0 * c + 3.0) / (1.0 + c).powi(3),
            ),
        ];
        for (i, v) in printed {
            let quad = i.quadrature.value;
            assert!(
                (v - quad).abs() <= 1e-10 * quad.abs().max(1e-3),
                "{} at {deg}°: printed {v}, quadrature {quad}",
                i.name.text
            );
        }
    }
}

#[test]
fn closed_pole_constants_open_with_a_positive_term_and_fractions_are_positive_over_positive() {
    let d2 = derive(2, 0.0).unwrap();
    assert_eq!(d2.kinetic.gyroscopic_integral.exact, lin(q(64, 3), qi(-32)));
    assert_eq!(
        text(&d2.kinetic.gyroscopic_integral.exact),
        "64/3 - 32 ln 2"
    );
    assert_eq!(text(&d2.kinetic.mass_integral.exact), "20 ln 2 - 37/3");
    assert_eq!(text(&d2.mode_energy.stiffness_integral.exact), "42");
    // n = 3: both sides of K are negative as written by the old rule, (96 ln 2 - 67)/(120 ln 2 -
    // 86); now the denominator is positive as a number
    let d3 = derive(3, 0.0).unwrap();
    let k = &d3.frequency.precession_factor;
    assert_eq!(
        k.render(Style::Text, &Options::integrated()),
        "(67 - 96 ln 2) / (86 - 120 ln 2)"
    );
    let den = hrg_algebra::integrate::value(&k.den, PoleAngle::CLOSED).unwrap();
    let num = hrg_algebra::integrate::value(&k.num, PoleAngle::CLOSED).unwrap();
    assert!(den > 0.0 && num > 0.0);
    assert!((num / den - d3.frequency.precession_factor_value).abs() < 1e-15);
    for n in 2..=6 {
        let d = derive(n, 0.0).unwrap();
        for f in [
            &d.frequency.precession_factor,
            &d.frequency.frequency_constant,
            &d.frequency.centrifugal,
        ] {
            let den = hrg_algebra::integrate::value(&f.den, PoleAngle::CLOSED).unwrap();
            assert!(
                den > 0.0,
                "n = {n}: {}",
                f.render(Style::Text, &Options::default())
            );
        }
    }
}

#[test]
fn one_integrand_form_across_n() {
    // f(I_m) = sin θ (n² + 2 + 2n cos θ - cos²θ) tan^(2n)(θ/2), f(J) = sin θ (n + cos θ)²
    // tan^(2n)(θ/2) for every n (n = 2 used to print J as (4 - 3 cos²θ - cos³θ) tan³(θ/2))
    for n in 2..=6i64 {
        let d = derive(n as u32, 0.0).unwrap();
        let f = render::expr(
            &Expr::theta(d.kinetic.mass_integral.integrand.clone()),
            Style::Text,
        );
        let sup = hrg_algebra::render::superscript(2 * n);
        assert_eq!(
            f,
            format!(
                "sin θ ({} + {} cos θ - cos²θ) tan{sup}(θ/2)",
                n * n + 2,
                2 * n
            )
        );
        let p = hrg_model::rayleigh::Profiles::rayleigh(n as u32);
        let j =
            &(&(&(&p.u * &p.u) + &(&p.w * &p.w)) - &(&p.v * &p.v)) * &hrg_algebra::ThetaFn::sin();
        assert_eq!(
            render::expr(&Expr::theta(j), Style::Text),
            format!("sin θ ({} + {} cos θ + cos²θ) tan{sup}(θ/2)", n * n, 2 * n)
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Factoring for display (issue 12, Presentation: "factor common factors", "no ambiguous
// juxtaposition"): the rules of `hrg_derivations::factor::common_factor` and the series form of
// the §4 quadratic forms, checked on every displayed equation of §3 and §4.

use hrg_derivations::render::{Format, displayed, step_text};
use hrg_derivations::section4::Imperfections;
use hrg_derivations::step::{Grouping, Rhs};
use hrg_model::Resonator;
use hrg_model::density::DensityHarmonic;
use hrg_model::point_mass::PointMass;

fn resonator(file: &str) -> Resonator {
    let text = std::fs::read_to_string(format!(
        "{}/tests/resonators/{file}.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    Resonator::from_toml(&text).unwrap()
}

fn eps4() -> Imperfections {
    Imperfections {
        harmonics: vec![DensityHarmonic {
            order: 4,
            amplitude: 1e-3,
            phase_deg: 10.0,
        }],
        point_masses: vec![PointMass {
            mass_kg: 1e-7,
            theta_deg: 60.0,
            phi_deg: 20.0,
        }],
        rate: 10.0,
    }
}

/// §3 for the default, n = 3 and the 20° pole; §4 for the default and the 20° pole.
fn all_derivations() -> Vec<hrg_derivations::Derivation> {
    let mut out = Vec::new();
    for r in [Resonator::default(), resonator("n3"), resonator("pole20")] {
        out.push(hrg_derivations::section3::ideal(&r).unwrap());
    }
    for r in [Resonator::default(), resonator("pole20")] {
        out.push(hrg_derivations::section4::imperfect(&r, &eps4()).unwrap());
    }
    out
}

/// The equation with left-hand side `lhs` of step `id`, as printed (number and all; runs of
/// spaces and the line breaks of a wrapped equation as single spaces).
fn printed(d: &hrg_derivations::Derivation, id: &str, lhs: &str) -> String {
    let (i, s) = d
        .steps
        .iter()
        .enumerate()
        .find(|(_, s)| s.id == id)
        .unwrap();
    let text = step_text(s, i + 1);
    let mut out = Vec::new();
    let mut on = false;
    for line in text.lines() {
        if line.starts_with("  (") {
            on = line.contains(&format!(" {lhs} = "));
        } else if !line.starts_with("       ") {
            on = false;
        }
        if on {
            out.push(line.trim_start().to_string());
        }
    }
    assert!(!out.is_empty(), "{id}: no equation {lhs}");
    out.join(" ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Exponents of the symbols that may be factored (parameters, the rate, constants other than
/// logarithms, not grouped on), of `tan(θ/2)` and of `sin θ` in each term.
fn visible_powers(
    e: &Expr,
    grouping: &Grouping,
    integrated: bool,
) -> Vec<std::collections::BTreeMap<String, i64>> {
    e.terms()
        .map(|(m, _, c)| {
            let mut p: std::collections::BTreeMap<String, i64> = m
                .factors()
                .filter(|(s, _)| {
                    let kind = match s {
                        Symbol::Param(_) | Symbol::Rate { .. } => true,
                        Symbol::Const(n) => !n.text.starts_with("ln"),
                        _ => false,
                    };
                    kind && !grouping.selects(s)
                })
                .map(|(s, k)| (s.text(), k as i64))
                .collect();
            if !integrated && let Some(f) = hrg_algebra::trig::TrigForm::of(c) {
                p.insert("tan(θ/2)".into(), f.e);
                p.insert("sin θ".into(), f.s as i64 - f.m as i64);
            }
            p
        })
        .collect()
}

#[test]
fn every_displayed_sum_is_its_factor_times_the_rest_and_no_common_factor_is_left() {
    let mut factored = 0;
    for d in all_derivations() {
        for s in &d.steps {
            // every displayed sum: the expressions and the matrix cells
            let mut sums = Vec::new();
            for eq in &s.equations {
                match &eq.rhs {
                    Rhs::Expr {
                        expr,
                        grouping,
                        integrated,
                    } => sums.push((eq, expr, grouping, *integrated)),
                    Rhs::Matrix(m, grouping) => {
                        sums.extend(m.iter().flatten().map(|e| (eq, e, grouping, false)))
                    }
                    _ => {}
                }
            }
            for (eq, expr, grouping, integrated) in sums {
                let integrated = &integrated;
                let shown = displayed(expr, grouping, Style::Text, *integrated);
                // the factored form expands back to the algebra's expression, exactly
                assert_eq!(shown.expr(), *expr, "{}: {}", s.id, eq.lhs.text);
                if shown.factor.is_some() {
                    factored += 1;
                }
                // no printed sum whose terms all share a symbol, tan(θ/2) or sin θ (the same
                // sign of the exponent in every term)
                if shown.rest.len() < 2 {
                    continue;
                }
                let powers = visible_powers(&shown.rest, grouping, *integrated);
                for (name, _) in powers[0].iter() {
                    let ks: Vec<i64> = powers
                        .iter()
                        .map(|p| p.get(name).copied().unwrap_or(0))
                        .collect();
                    assert!(
                        !(ks.iter().all(|k| *k > 0) || ks.iter().all(|k| *k < 0)),
                        "{}: {} keeps the common factor {name} in {:?}",
                        s.id,
                        eq.lhs.text,
                        ks
                    );
                }
            }
        }
    }
    assert!(factored > 30, "only {factored} factored sums");
}

#[test]
fn section3_steps_5_and_7_show_the_common_factors() {
    let d = hrg_derivations::section3::ideal(&Resonator::default()).unwrap();
    let k1 = printed(&d, "3.4-mode-deformation-energy", "κ₁");
    assert_eq!(
        k1,
        "(5.5) κ₁ = 6 tan²(θ/2) (p cos 2φ + q sin 2φ) / (R² sin²θ)"
    );
    let k2 = printed(&d, "3.4-mode-deformation-energy", "κ₂");
    assert_eq!(
        k2,
        "(5.6) κ₂ = -6 tan²(θ/2) (p cos 2φ + q sin 2φ) / (R² sin²θ)"
    );
    let f = printed(&d, "3.6-lagrange-equations", "F");
    assert_eq!(f, "(7.2) F = m ω₀ (p\u{307}² + q\u{307}²) / (2 Q)");
    // the printed forms, typed in, are the algebra's expressions
    let sym = |s: &str| Expr::sym(Symbol::param(s));
    let t = Expr::theta(&ThetaFn::tan_half_pow(2) * &ThetaFn::csc().pow(2));
    let r_2 = Expr::monomial(hrg_algebra::Monomial::power(Symbol::param("R"), -2));
    let h = |k| Expr::harmonic(hrg_algebra::Harmonic::Cos(k));
    let sn = |k| Expr::harmonic(hrg_algebra::Harmonic::Sin(k));
    let (p, qq) = (Expr::sym(Symbol::coord("p")), Expr::sym(Symbol::coord("q")));
    let kappa1 = &(&t * &r_2).scale(&qi(6)) * &(&(&p * &h(2)) + &(&qq * &sn(2)));
    let model = hrg_model::derive(2, 0.0).unwrap();
    assert_eq!(kappa1, model.mode.strains.kappa1);
    let dot = |c: &str| Expr::sym(Symbol::coord(c).derivative(hrg_algebra::Var::Time).unwrap());
    let q_1 = Expr::monomial(hrg_algebra::Monomial::power(Symbol::param("Q"), -1));
    let f_typed = &(&(&sym("m") * &Expr::sym(hrg_model::lagrange::omega0())) * &q_1)
        .scale(&q(1, 2))
        * &(&(&dot("p") * &dot("p")) + &(&dot("q") * &dot("q")));
    assert_eq!(f_typed, model.motion.dissipation);
}

#[test]
fn section4_forms_are_series_with_shared_coefficients() {
    let d = hrg_derivations::section4::imperfect(
        &Resonator::default(),
        &hrg_docs::site::example_imperfections(),
    )
    .unwrap();
    let id = "4.1-density-harmonics";
    assert!(printed(&d, id, "ρ(φ)").starts_with("(1.1) ρ(φ) = ρ₀ [1 + ε₀ + a_1 cos φ + "));
    assert_eq!(
        printed(&d, id, "M_pp"),
        "(1.2) M_pp = π R² h ρ₀ [(20 ln 2 - 37/3) (1 + ε₀) + (2 ln 2 - 5/6) a_4]"
    );
    assert_eq!(
        printed(&d, id, "M_qq"),
        "(1.4) M_qq = π R² h ρ₀ [(20 ln 2 - 37/3) (1 + ε₀) - (2 ln 2 - 5/6) a_4]"
    );
    assert_eq!(
        printed(&d, id, "G_pq"),
        "(1.5) G_pq = -π R² h ρ₀ (32 ln 2 - 64/3) (1 + ε₀)"
    );
    assert!(
        printed(&d, id, "M / (π ρ₀ h R²)")
            .starts_with("(1.28) M / (π ρ₀ h R²) = [ I_m (1 + ε₀) + 1/2 J a_4 1/2 J b_4 ]")
    );
    assert_eq!(
        printed(&d, "4.2-characteristic-equation", "det(k I - ω² M)"),
        "(4.1) det(k I - ω² M) = (m_pp m_qq - m_pq²) ω⁴ - k (m_pp + m_qq) ω² + k²"
    );
    // the printed M_pp, M_qq, typed in, are the algebra's entries exactly
    let model = hrg_model::derive_imperfect(2, 0.0).unwrap();
    let ln2 = Expr::sym(Symbol::ln2());
    let i_m = &ln2.scale(&qi(20)) - &Expr::rational(q(37, 3));
    let half_j = &ln2.scale(&qi(2)) - &Expr::rational(q(5, 6));
    let eps0 = Expr::sym(hrg_model::density::eps0());
    let a4 = Expr::sym(hrg_model::density::a(4));
    let base = Expr::monomial(hrg_algebra::Monomial::from_pairs([
        (Symbol::pi(), 1),
        (Symbol::param("R"), 2),
        (Symbol::param("h"), 1),
        (hrg_model::density::rho0(), 1),
    ]));
    let one_eps = &Expr::int(1) + &eps0;
    let m_pp = &base * &(&(&i_m * &one_eps) + &(&half_j * &a4));
    let m_qq = &base * &(&(&i_m * &one_eps) - &(&half_j * &a4));
    let entries = &model.kinetic.integrated.mass;
    assert_eq!(entries[0][0], m_pp);
    assert_eq!(entries[1][1], m_qq);
}

#[test]
fn latex_and_text_never_juxtapose_a_logarithm_with_another_factor() {
    // `20 ln 2 π R²` would read as the logarithm of a product: a logarithm with an undelimited
    // argument followed by a factor is parenthesised in both styles
    let term = Expr::monomial(hrg_algebra::Monomial::from_pairs([
        (Symbol::ln2(), 1),
        (Symbol::pi(), 1),
        (Symbol::param("R"), 2),
    ]))
    .scale(&qi(20));
    assert_eq!(render::expr(&term, Style::Text), "20 (ln 2) π R²");
    assert_eq!(
        render::expr(&term, Style::Latex),
        "20\\,(\\ln 2)\\,\\pi\\,R^{2}"
    );
    // and in every rendering of the derivations: after `ln 2` only an operator, a closing
    // delimiter or the end of the formula; no fraction over a lone parenthesised factor
    for d in all_derivations() {
        let latex = hrg_derivations::render::derivation(&d, Format::Latex);
        for lone in ["}{(1 + \\cos \\theta_0)}", "}{(1 - \\cos \\theta_0)}"] {
            assert!(!latex.contains(lone), "{lone}");
        }
        for (format, pat) in [(Format::Latex, "\\ln 2"), (Format::Text, "ln 2")] {
            let out = hrg_derivations::render::derivation(&d, format);
            for (i, _) in out.match_indices(pat) {
                let after: String = out[i + pat.len()..].chars().take(8).collect();
                let ok = after.is_empty()
                    || [
                        " +", " -", " ", ")", "\\right", "}", "\\tag", " \\qquad", ",", "\n",
                    ]
                    .iter()
                    .any(|p| after.starts_with(p))
                        && !after.starts_with(" (")
                        && !after.starts_with("\\,")
                        && !after.trim_start().starts_with(|c: char| c.is_alphabetic());
                assert!(ok, "{format:?}: `{pat}` followed by `{after}`");
            }
        }
    }
}
