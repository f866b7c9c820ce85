//! Scaling laws and invariants of the ideal resonator's numbers.

use hrg_model::{Resonator, derive};

fn eval(r: &Resonator) -> hrg_model::Results {
    r.validate().unwrap();
    derive(r.mode, r.pole_angle_deg)
        .unwrap()
        .coefficients()
        .evaluate(r)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn frequency_scales_as_h_over_r_squared() {
    let base = Resonator::default();
    let f0 = eval(&base).natural_frequency_hz;
    let thick = Resonator {
        thickness: 2.0 * base.thickness,
        ..base.clone()
    };
    assert!(rel(eval(&thick).natural_frequency_hz, 2.0 * f0) < 1e-14);
    let big = Resonator {
        radius: 1.5 * base.radius,
        ..base.clone()
    };
    assert!(rel(eval(&big).natural_frequency_hz, f0 / 2.25) < 1e-14);
}

#[test]
fn frequency_scales_as_sqrt_e_over_rho_one_plus_nu() {
    let base = Resonator::default();
    let f0 = eval(&base).natural_frequency_hz;
    let e = Resonator {
        youngs_modulus: 4.0 * base.youngs_modulus,
        ..base.clone()
    };
    assert!(rel(eval(&e).natural_frequency_hz, 2.0 * f0) < 1e-14);
    let rho = Resonator {
        density: 9.0 * base.density,
        ..base.clone()
    };
    assert!(rel(eval(&rho).natural_frequency_hz, f0 / 3.0) < 1e-14);
    let nu = Resonator {
        poisson_ratio: 0.3,
        ..base.clone()
    };
    let expect = f0 * ((1.0 + base.poisson_ratio) / 1.3).sqrt();
    assert!(rel(eval(&nu).natural_frequency_hz, expect) < 1e-14);
}

#[test]
fn precession_factor_is_independent_of_size_and_material() {
    let base = Resonator::default();
    let k0 = eval(&base).precession_factor;
    for r in [
        Resonator {
            radius: 0.03,
            ..base.clone()
        },
        Resonator {
            thickness: 0.0003,
            ..base.clone()
        },
        Resonator {
            youngs_modulus: 200e9,
            density: 7800.0,
            poisson_ratio: 0.3,
            ..base.clone()
        },
        Resonator {
            poisson_ratio: -0.5,
            ..base.clone()
        },
    ] {
        assert_eq!(eval(&r).precession_factor, k0);
    }
}

#[test]
fn default_resonator_numbers() {
    // f0 = sqrt(Λ E h² / ((1+ν) ρ R⁴)) / 2π with Λ = 21/(120 ln 2 - 74)
    let r = Resonator::default();
    let lambda = 21.0 / (120.0 * std::f64::consts::LN_2 - 74.0);
    let w0 = (lambda * r.youngs_modulus * r.thickness.powi(2)
        / ((1.0 + r.poisson_ratio) * r.density * r.radius.powi(4)))
    .sqrt();
    let res = eval(&r);
    assert!(rel(res.angular_frequency_rad_s, w0) < 1e-13);
    assert!(
        rel(
            res.modal_mass_kg,
            std::f64::consts::PI
                * 2200.0
                * 1e-3
                * 0.015f64.powi(2)
                * (20.0 * std::f64::consts::LN_2 - 37.0 / 3.0)
        ) < 1e-13
    );
    // K decreases with n and with a stem it changes only slightly
    let k3 = eval(&Resonator {
        mode: 3,
        ..r.clone()
    })
    .precession_factor;
    assert!(k3 < res.precession_factor);
    let k20 = eval(&Resonator {
        pole_angle_deg: 20.0,
        ..r.clone()
    })
    .precession_factor;
    assert!((k20 - res.precession_factor).abs() < 1e-4 && k20 != res.precession_factor);
}
