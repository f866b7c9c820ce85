//! The closed forms in the pole angle read as a physicist writes them (issue 12, Presentation):
//! functions of `c = cos θ₀` with `ln(1 + cos θ₀)`, checked exactly against the closed pole and
//! numerically against Gauss-Legendre quadrature of the integrands, and the sign and order
//! conventions of sums and fractions.

use hrg_algebra::cosine::CosForm;
use hrg_algebra::render::{self, Options};
use hrg_algebra::{
    Expr, Fraction, PoleAngle, Style, Symbol, at_closed_pole, integrate_theta, q, qi,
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
