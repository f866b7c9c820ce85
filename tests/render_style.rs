//! The generic rendering rules of issue 12 ("order and factor as a physicist writes"; "no
//! ambiguous juxtaposition") as they show in the derivation: the bending and membrane
//! densities read the same in §3, the shell models and the conventions page; the first
//! coefficient of the Kirchhoff-Love stiffness functional is factored; no rational coefficient
//! stands in front of a product.

use hrg_derivations::render::step_text;
use hrg_model::Resonator;
use hrg_shells::Model;

/// The text after `label = ` on the line of the equation labelled `label` (one line).
fn equation<'a>(text: &'a str, label: &str) -> &'a str {
    let line = text
        .lines()
        .find(|l| l.contains(&format!("{label} = ")))
        .unwrap_or_else(|| panic!("no equation {label} in\n{text}"));
    line.split_once(&format!("{label} = "))
        .unwrap()
        .1
        .trim_end()
}

fn section3_step3() -> String {
    let d = hrg_derivations::section3::ideal(&Resonator::default()).unwrap();
    let s = d
        .steps
        .iter()
        .position(|s| s.id == "3.3-deformation-energy")
        .expect("step 3");
    step_text(&d.steps[s], s + 1)
}

fn shell_step(model: Model, k: usize) -> String {
    let d = hrg_derivations::shells::derivation(&Resonator::default(), model).unwrap();
    step_text(&d.steps[k - 1], k)
}

#[test]
fn the_bending_and_membrane_densities_read_the_same_everywhere() {
    let bending = "D/2 [κ₁² + κ₂² + 2 ν κ₁ κ₂ + 2 (1 - ν) χ²]";
    let membrane = "C/4 [2 ε_α² + 2 ε_β² + 4 ν ε_α ε_β + (1 - ν) γ_αβ²]";
    let s3 = section3_step3();
    assert_eq!(
        equation(&s3, "W_b, bending density (D := Ē h³/12)"),
        bending
    );
    assert_eq!(equation(&s3, "W_m, membrane density (C := Ē h)"), membrane);
    for model in [Model::KirchhoffLove, Model::ShearDeformable] {
        let s = shell_step(model, 2);
        assert_eq!(equation(&s, "W_b, bending (D)"), bending, "{model:?}");
        assert_eq!(equation(&s, "W_m, membrane (C)"), membrane, "{model:?}");
    }
    // the conventions page writes them as the derivation prints them
    let page = hrg_docs::pages::CONVENTIONS;
    assert!(
        page.contains(&format!("`{bending}`")),
        "conventions: bending"
    );
    assert!(
        page.contains(&format!("`{membrane}`")),
        "conventions: membrane"
    );
    // and before the density is factored, the thickness integral has the same bracket
    assert_eq!(
        equation(&s3, "∫ W(z) dz (bending part)"),
        "Ē h³ [κ₁² + κ₂² + 2 ν κ₁ κ₂ + 2 (1 - ν) χ²] / 24"
    );
}

#[test]
fn the_kirchhoff_love_stiffness_coefficients_are_factored() {
    let s = shell_step(Model::KirchhoffLove, 3);
    let k = equation(&s, "k[P]: integrand");
    assert!(
        k.starts_with("π [(C + D / R²) (cos²θ + 2 - 2 ν) U² / sin θ"),
        "{k}"
    );
    for factored in [
        "+ 2 (3 - ν) (C + D / R²) cos θ U V / sin θ",
        "+ 2 ν (C + D / R²) cos θ U U′",
        "- 4 (2 - ν) D cos θ V W′ / (R² sin θ)",
        "- 2 D (cos²θ + 4 - 4 ν) U W′ / (R² sin θ)",
        // a sum of such products, one per stiffness
        "+ (2 (1 + ν) C cos θ + 8 (2 - ν) D cos θ / (R² sin²θ)) U W",
    ] {
        assert!(s.contains(factored), "{factored} not in\n{s}");
    }
    // no bracket in ν opens with ν (ν cos θ - 2 cos θ is -(2 - ν) cos θ)
    assert!(
        !s.contains("(ν cos θ -") && !s.contains("(2 ν cos θ -"),
        "{s}"
    );
}

#[test]
fn no_rational_coefficient_stands_in_front_of_a_product() {
    // `1/3 π ρ₀ h R³ b_2` could be read as 1/(3 π ρ₀ h R³) b_2: every displayed term writes its
    // denominator after what it divides (§4 (1.12)-(1.15), (2.1); §3 (3.9), (6.6))
    let r = Resonator::default();
    let d3 = hrg_derivations::section3::ideal(&r).unwrap();
    let mut text: String = d3
        .steps
        .iter()
        .enumerate()
        .map(|(i, s)| step_text(s, i + 1))
        .collect();
    for model in [Model::KirchhoffLove, Model::ShearDeformable] {
        let d = hrg_derivations::shells::derivation(&r, model).unwrap();
        for (i, s) in d.steps.iter().enumerate() {
            text.push_str(&step_text(s, i + 1));
        }
    }
    let equations: Vec<&str> = text
        .lines()
        .filter(|l| l.trim_start().starts_with('(') || l.starts_with("      "))
        .collect();
    for l in &equations {
        // a fraction such as 1/2 or 2/3 directly followed by a letter or a bracket
        let b = l.as_bytes();
        for (i, w) in b.windows(2).enumerate() {
            if w[0] == b'/' && i > 0 && b[i - 1].is_ascii_digit() && w[1].is_ascii_digit() {
                let mut j = i + 1;
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
                let next = l[j..].chars().nth(1);
                let juxtaposed =
                    l[j..].starts_with(' ') && next.is_some_and(|c| c.is_alphabetic() || c == '(');
                assert!(!juxtaposed, "a fraction in front of a product: {l}");
            }
        }
    }
}
