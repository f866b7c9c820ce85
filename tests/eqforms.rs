//! Issue 12, "order and factor as a physicist writes": the motion equations in the form
//! `expression = 0 (qualifier)` ([`Form::EqualsZero`]), and the step-specific orders of §3 steps
//! 2, 3, 4, 7, 10 and §4 step 2, each asserted on the printed text and checked against the
//! algebra's expression.

use crate::fixtures::{harmonic_point_mass_and_rate as eps4, resonator};
use hrg_algebra::{Expr, Style, Symbol};
use hrg_derivations::render::{Format, derivation, equation_latex, powers_displayed};
use hrg_derivations::step::{Form, Grouping, Rhs};
use hrg_derivations::{Derivation, section3, section4};
use hrg_model::Resonator;

/// Every derivation the tool prints: §3 for n = 2, n = 3 and a 20° pole, §4, both shell
/// models, the gyroscope and the trim steps.
fn every_derivation() -> Vec<Derivation> {
    let r = Resonator::default();
    let mut out = Vec::new();
    for r in [r.clone(), resonator("n3"), resonator("pole20")] {
        out.push(section3::ideal(&r).unwrap());
    }
    for r in [r.clone(), resonator("pole20")] {
        out.push(section4::imperfect(&r, &eps4()).unwrap());
    }
    for model in [
        hrg_shells::Model::KirchhoffLove,
        hrg_shells::Model::ShearDeformable,
    ] {
        out.push(hrg_derivations::shells::derivation(&r, model).unwrap());
    }
    let (gr, gi, rate) = hrg_derivations::gyro::example();
    out.push(hrg_derivations::gyro::steps(&gr, &gi, rate).unwrap());
    out.push(hrg_derivations::balancing::balancing(&r, 20).unwrap());
    out
}

/// The printed lines of equation `number`, joined, with runs of spaces as one.
fn equation_lines(text: &str, number: &str) -> String {
    crate::fixtures::equation_lines(text, number)
        .join(" ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

fn ideal_text() -> String {
    derivation(
        &section3::ideal(&Resonator::default()).unwrap(),
        Format::Text,
    )
}

#[test]
fn no_motion_equation_is_written_zero_equals() {
    let mut zero_forms = 0;
    for d in every_derivation() {
        for format in [Format::Text, Format::Markdown, Format::Latex] {
            let out = derivation(&d, format);
            assert!(
                !out.contains("0_{("),
                "{}: `0_{{(` left in {format:?}",
                d.title
            );
            // a text line carries no `= ... = 0` label of the old form
            if format == Format::Text {
                for l in out.lines() {
                    let t = l.trim_start();
                    if let Some(rest) = t.strip_prefix('(').and_then(|r| r.split_once(')')) {
                        let body = rest.1.trim_start();
                        assert!(!body.starts_with("0 ") && !body.contains(": 0 = "), "{l}");
                    }
                    assert!(l.chars().count() <= 100, "{l}");
                }
            }
        }
        for s in &d.steps {
            for e in &s.equations {
                if e.form == Form::EqualsZero {
                    zero_forms += 1;
                    // the expression is still the computed value, grouped for reading
                    assert!(e.rhs.is_computed());
                    assert!(matches!(e.rhs, Rhs::Expr { .. }), "{}", e.lhs.text);
                    assert!(
                        equation_latex(e).contains(" = 0 \\quad ("),
                        "{}",
                        e.lhs.text
                    );
                }
            }
        }
    }
    // §3 (7.7), (7.12), (7.13), (7.14), (8.1), (8.2), (8.4) three times, §4 (2.2)-(2.5) twice
    assert_eq!(zero_forms, 3 * 7 + 2 * 4);
}

#[test]
fn the_motion_equations_read_expression_equals_zero_with_the_qualifier() {
    let s3 = ideal_text();
    for (number, line) in [
        (
            "(7.7)",
            "(7.7) m p̈ + m ω₀ ṗ / Q + 2 G Ω q̇ + (k - m_c Ω²) p + G Ω̇ q = 0 (equation for p)",
        ),
        (
            "(7.12)",
            "(7.12) m q̈ - 2 G Ω ṗ + m ω₀ q̇ / Q - G Ω̇ p + (k - m_c Ω²) q = 0 (equation for q)",
        ),
        (
            "(7.13)",
            "(7.13) p̈ + ω₀ ṗ / Q - 4 K Ω q̇ + (ω₀² - c Ω²) p - 2 K Ω̇ q = 0 (p, per unit mass)",
        ),
        (
            "(7.14)",
            "(7.14) q̈ + 4 K Ω ṗ + ω₀ q̇ / Q + 2 K Ω̇ p + (ω₀² - c Ω²) q = 0 (q, per unit mass)",
        ),
        (
            "(8.1)",
            "(8.1) p̈ - 4 K Ω q̇ + (ω₀² - c Ω²) p = 0 (p, constant Ω)",
        ),
        (
            "(8.4)",
            "(8.4) Z̈ + 4 j K Ω Ż + (ω₀² - c Ω²) Z = 0 (Z = p + j q)",
        ),
    ] {
        let got = equation_lines(&s3, number);
        let got: Vec<&str> = got.split_whitespace().collect();
        let want: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(got, want, "{number}");
    }
    // (7.13) on one line: the expression, `= 0`, then the qualifier
    assert!(s3.contains(
        "  (7.13)  p̈ + ω₀ ṗ / Q - 4 K Ω q̇ + (ω₀² - c Ω²) p - 2 K Ω̇ q = 0   (p, per unit mass)\n"
    ));
    // the expression of (7.13) is the model's equation per unit mass, exactly
    let d = section3::ideal(&Resonator::default()).unwrap();
    let model = hrg_model::derive(2, 0.0).unwrap();
    let step = d
        .steps
        .iter()
        .find(|s| s.id == "3.6-lagrange-equations")
        .unwrap();
    let e = &step.equations[12];
    assert_eq!(e.lhs.text, "p, per unit mass");
    match &e.rhs {
        Rhs::Expr { expr, .. } => assert_eq!(*expr, model.motion.per_unit_mass[0]),
        _ => panic!("(7.13) is not an expression"),
    }
    // §4: the long equation wraps with `= 0` and the qualifier after its last term
    let s4 = derivation(
        &section4::imperfect(&Resonator::default(), &eps4()).unwrap(),
        Format::Text,
    );
    let p = equation_lines(&s4, "(2.2)");
    assert!(p.starts_with("(2.2) m_pp p̈ + m_pq q̈ + m ω₀ ṗ / Q"), "{p}");
    assert!(p.ends_with("- g_p Ω² = 0 (equation for p)"), "{p}");
    let p0 = equation_lines(&s4, "(2.4)");
    assert_eq!(p0, "(2.4) m_pp p̈ + m_pq q̈ + k p = 0 (p, Ω = 0, no damping)");
}

#[test]
fn lagrange_terms_are_ordered_like_the_equations_and_f_has_one_form() {
    let s3 = ideal_text();
    assert!(
        s3.contains("  (7.5)   ∂L/∂p = -G Ω q̇ - (k - m_c Ω²) p\n"),
        "{s3}"
    );
    assert!(s3.contains("  (7.10)  ∂L/∂q = G Ω ṗ - (k - m_c Ω²) q\n"));
    // the printed (7.2) and the prose of §3 step 7 and §4 step 2 show the same F
    let f = "F = m ω₀ (ṗ² + q̇²) / (2 Q)";
    assert!(s3.contains(&format!("  (7.2)   {f}\n")));
    let d3 = section3::ideal(&Resonator::default()).unwrap();
    let d4 = section4::imperfect(&Resonator::default(), &eps4()).unwrap();
    for (d, id) in [
        (&d3, "3.6-lagrange-equations"),
        (&d4, "4.1-motion-equations"),
    ] {
        let s = d.steps.iter().find(|s| s.id == id).unwrap();
        assert!(s.explanation.contains(f), "{id}");
        assert!(!s.explanation.contains("(ω₀/Q) m"), "{id}");
    }
}

#[test]
fn the_coriolis_bracket_has_one_orientation() {
    for d in every_derivation() {
        let out = derivation(&d, Format::Text);
        for bad in ["(p q̇ - ṗ q)", "(ṗ q - q̇ p)", "(q̇ p - ṗ q)"] {
            assert!(!out.contains(bad), "{}: {bad}", d.title);
        }
    }
    let s3 = ideal_text();
    assert!(s3.contains("- 4 sin²θ tan⁴(θ/2) Ω (ṗ q - p q̇)"), "(6.6)");
    assert!(s3.contains("T = m (ṗ² + q̇²) / 2 + G Ω (ṗ q - p q̇) + m_c Ω² (p² + q²) / 2"));
    assert!(s3.contains("L = T - Π = m (ṗ² + q̇²) / 2 + G Ω (ṗ q - p q̇)"));
}

#[test]
fn the_first_order_equations_put_the_derivative_first() {
    for (r, n) in [(Resonator::default(), 2), (resonator("n3"), 3)] {
        let s3 = derivation(&section3::ideal(&r).unwrap(), Format::Text);
        assert!(
            s3.contains(&format!(
                "(4.11)  (4.10) + ODE 3 (S := U + V) = S′ - (cos θ + {n}) S / sin θ"
            )),
            "n = {n}"
        );
        assert!(
            s3.contains(&format!(
                "(4.12)  (4.10) - ODE 3 (D := U - V) = D′ + ({n} - cos θ) D / sin θ"
            )),
            "n = {n}"
        );
    }
}

#[test]
fn energy_density_is_grouped_by_the_powers_of_z_and_checked() {
    let s3 = ideal_text();
    let w = equation_lines(&s3, "(3.7)");
    assert_eq!(
        w,
        "(3.7) W(z) = Ē/4 [2 [κ₁² + κ₂² + 2 ν κ₁ κ₂ + 2 (1 - ν) χ²] z² \
         + 4 [ε_α κ₁ + ν ε_β κ₁ + ν ε_α κ₂ + ε_β κ₂ + (1 - ν) γ_αβ χ] z \
         + 2 ε_α² + 2 ε_β² + 4 ν ε_α ε_β + (1 - ν) γ_αβ²]"
    );
    assert!(s3.contains("[pass] (3.7) by the powers of z"));
    // the displayed parts multiply back to the algebra's W(z), and each coefficient of z² and
    // z is the z² coefficient of the bending density (3.11) times 4 D / Ē h³ ... checked here
    // as: coefficient of z² = 8 × (bending density W_b) / D
    let model = hrg_model::derive(2, 0.0).unwrap();
    let de = &model.deformation;
    let z = Symbol::param("z");
    let strains = Grouping::Factored(
        ["ε_α", "ε_β", "γ_αβ", "κ₁", "κ₂", "χ"]
            .iter()
            .map(|n| Symbol::param(n))
            .collect(),
    );
    for style in [Style::Text, Style::Latex] {
        let p = powers_displayed(&de.density_at_z, &z, &strains, style);
        assert_eq!(p.expr(), de.density_at_z);
        let ks: Vec<i32> = p.powers.iter().map(|(k, _, _)| *k).collect();
        assert_eq!(ks, vec![2, 1, 0]);
    }
    // independent: ∫ z² W dz over the thickness is the bending part, i.e. the z² coefficient of
    // W times h³/12 is the bending part (3.9)
    let z2 = de
        .density_at_z
        .filter(|m, _| m.exponent(&z) == 2)
        .times_monomial(&hrg_algebra::Monomial::power(z.clone(), -2));
    let h3_12 = Expr::monomial(hrg_algebra::Monomial::power(Symbol::param("h"), 3))
        .scale(&hrg_algebra::q(1, 12));
    assert_eq!(&z2 * &h3_12, de.bending);
}

#[test]
fn the_tensor_twist_has_its_half_outside() {
    let s3 = ideal_text();
    assert_eq!(
        equation_lines(&s3, "(2.9)"),
        "(2.9) χ = τ/2 = (u_φ / sin θ - cos θ v / sin θ + v_θ + 2 cos θ w_φ / sin²θ \
         - 2 w_θφ / sin θ) / (2 R²)"
    );
    assert!(s3.contains("[pass] (2.9) with the 1/2 and 1/R² outside is the algebra's χ"));
    let d = section3::ideal(&Resonator::default()).unwrap();
    let st = d
        .steps
        .iter()
        .find(|s| s.id == "3.3-kirchhoff-love-strains")
        .unwrap();
    let model = hrg_model::derive(2, 0.0).unwrap();
    match &st.equations[8].rhs {
        Rhs::Product(fs) => {
            let prod = fs.iter().fold(Expr::int(1), |a, f| &a * f);
            assert_eq!(prod, model.strains.chi);
            // and χ = τ/2
            assert_eq!(prod.scale(&hrg_algebra::qi(2)), model.strains.tau);
        }
        _ => panic!("(2.9) is not a product"),
    }
}

#[test]
fn the_ring_precession_factor_prints_exactly() {
    let s3 = ideal_text();
    assert!(
        s3.contains("thin ring of the same R and h: K = 2/5, f = "),
        "summary"
    );
    assert!(!s3.contains("0.4000000000"));
    assert!(s3.contains("    K_ring = 0.4    (exact: 2/5 = 2/(n² + 1), (10.4))\n"));
    // n = 3: 2/(9 + 1) = 1/5
    let n3 = derivation(&section3::ideal(&resonator("n3")).unwrap(), Format::Text);
    assert!(n3.contains("K = 1/5, f = "));
    assert!(n3.contains("    K_ring = 0.2    (exact: 1/5 = 2/(n² + 1), (10.4))\n"));
}
