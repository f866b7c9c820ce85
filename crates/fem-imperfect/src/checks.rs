//! Step 4: the checks of the coupled path against independent routes (tests only): `hrg-fem`'s
//! first-order `split_coefficient`, second-order perturbation theory
//! ([`crate::perturbation`]), the symmetry that forbids a split, and the second-order split of
//! the harmonic `k = n`.

use crate::coupled::{Coupled, Region, harmonic_set};
use crate::pair::{PairSolution, solve};
use crate::perturbation::second_order;
use hrg_fem::Material;
use hrg_fem::mesh::{Density, Shape, mesh};
use hrg_fem::solution::reference_omega2;
use hrg_model::density::DensityHarmonic;

/// The default resonator's shell (R = 15 mm, h = 1 mm, closed free pole), fused silica: the
/// fixture of this crate's tests.
pub(crate) fn shell() -> (Shape, Material) {
    (
        Shape {
            radius: 0.015,
            thickness: 0.001,
            pole_angle: 0.0,
            stem: Default::default(),
            clamped: true,
        },
        Material {
            youngs_modulus: 7.67e10,
            poisson_ratio: 0.17,
            density: 2200.0,
        },
    )
}

fn harmonic(k: u32, eps: f64, phase_deg: f64) -> DensityHarmonic {
    DensityHarmonic {
        order: k,
        amplitude: eps,
        phase_deg,
    }
}

fn coupled(level: usize, hs: &[DensityHarmonic], max_m: u32) -> Coupled {
    let (shape, mat) = shell();
    let orders: Vec<u32> = hs.iter().map(|h| h.order).collect();
    let msh = mesh(&shape, &Density::for_mode(&shape, 2, level));
    Coupled::new(
        msh,
        &mat,
        &harmonic_set(2, &orders, max_m),
        hs,
        Region::Shell,
    )
    .expect("a system")
}

fn sigma() -> f64 {
    let (shape, mat) = shell();
    -0.5 * reference_omega2(&shape, &mat)
}

fn pair(level: usize, hs: &[DensityHarmonic], max_m: u32) -> PairSolution {
    solve(&coupled(level, hs, max_m), 2, sigma()).expect("a pair")
}

/// The first-order coefficient of the coupled path is `hrg-fem`'s `split_coefficient` on the
/// same mesh (a different route: the integral `B / (2 A)` of the refined mode).
#[test]
fn first_order_coefficient_is_hrg_fem_split_coefficient() {
    let (shape, mat) = shell();
    let eps = 1e-3;
    let p = pair(2, &[harmonic(4, eps, 0.0)], 6);
    let c = p.first_order_split_hz / (eps * p.unperturbed_hz);
    let fem = hrg_fem::solution::solve(&shape, &mat, 2, 2, 3).expect("hrg-fem");
    assert!(
        (c - fem.split_coefficient).abs() < 1e-9 * c,
        "{c} {}",
        fem.split_coefficient
    );
    assert!((p.unperturbed_hz - fem.frequency_hz).abs() < 1e-9 * fem.frequency_hz);
    // and the exact split agrees with it to first order
    assert!((p.split_hz - p.first_order_split_hz).abs() < 1e-3 * eps * p.split_hz);
}

/// A pure `2n`-th harmonic: the frequencies follow second-order perturbation theory to
/// `O(eps^3)` (their residual shrinks 8-fold when `eps` halves); the split has no `eps^2` term
/// (its deviation from first order scales as `eps^3`); the low mode sits on the density
/// maximum.
#[test]
fn fourth_harmonic_follows_second_order_theory() {
    let mut unit = coupled(1, &[harmonic(4, 1.0, 0.0)], 10);
    let so = second_order(&unit, 2, sigma()).expect("second order");
    assert!(
        (so[0].a + so[1].a).abs() < 1e-12 * so[0].a.abs(),
        "a_s = -a_c"
    );
    assert!(
        (so[0].s - so[1].s).abs() < 1e-8 * so[0].s.abs(),
        "S_s = S_c"
    );
    let f = |l: f64| l.sqrt() / (2.0 * std::f64::consts::PI);
    let mut res = Vec::new();
    let mut dev = Vec::new();
    let mut scale = 1.0;
    for eps in [0.02, 0.01] {
        unit.scale_perturbation(eps / scale);
        scale = eps;
        let p = solve(&unit, 2, sigma()).expect("a pair");
        assert!(
            p.low_axis_deg.min(90.0 - p.low_axis_deg) < 1e-9,
            "{}",
            p.low_axis_deg
        );
        let pred = [f(so[0].eigenvalue(eps)), f(so[1].eigenvalue(eps))];
        let first = [
            f(so[0].lambda0 * (1.0 - eps * so[0].a)),
            f(so[0].lambda0 * (1.0 - eps * so[1].a)),
        ];
        let r = (p.frequencies_hz[0] - pred[0])
            .abs()
            .max((p.frequencies_hz[1] - pred[1]).abs());
        // the eps^2 term is real and predicted: the residual is far below it
        let second = (p.frequencies_hz[0] - first[0]).abs();
        assert!(r < 0.05 * second, "{r} vs {second}");
        res.push(r);
        dev.push((p.split_hz - p.first_order_split_hz).abs());
    }
    for v in [&res, &dev] {
        let ratio = v[0] / v[1];
        assert!((6.5..9.5).contains(&ratio), "O(eps^3): ratio {ratio}");
    }
}

/// Harmonics that cannot split mode 2 (3 does not divide 4): the split is at round-off, at any
/// phase and with several of them.
#[test]
fn third_harmonic_does_not_split() {
    for hs in [
        vec![harmonic(3, 0.05, 0.0)],
        vec![harmonic(3, 0.05, 17.0), harmonic(6, -0.03, 40.0)],
    ] {
        let p = pair(1, &hs, 12);
        assert!(
            p.split_hz.abs() < 1e-9 * p.frequencies_hz[0],
            "{}",
            p.split_hz
        );
        // while the frequencies do move (at second order)
        assert!((p.frequencies_hz[0] - p.unperturbed_hz).abs() > 1e-6 * p.unperturbed_hz);
    }
}

/// `k = n = 2`: no first-order split, a second-order split `f_0 eps^2 lambda_0 |S_c - S_s| / 2`
/// with the low mode on the family of the larger `S` (module doc of
/// [`crate::perturbation`]); even in `eps`; the axes turn with the phase.
#[test]
fn second_harmonic_splits_at_second_order() {
    let unit = coupled(1, &[harmonic(2, 1.0, 0.0)], 8);
    let so = second_order(&unit, 2, sigma()).expect("second order");
    assert!(so[0].a.abs() < 1e-14 && so[1].a.abs() < 1e-14);
    let eps = 0.01;
    let f0 = so[0].lambda0.sqrt() / (2.0 * std::f64::consts::PI);
    let predicted = 0.5 * f0 * eps * eps * so[0].lambda0 * (so[0].s - so[1].s).abs();
    let low_axis = if so[1].s > so[0].s { 45.0 } else { 0.0 };
    for (amp, phase) in [(eps, 0.0), (-eps, 0.0), (eps, 10.0)] {
        let p = pair(1, &[harmonic(2, amp, phase)], 8);
        assert!(p.first_order_split_hz.abs() < 1e-12 * f0);
        assert!(
            (p.split_hz - predicted).abs() < 1e-3 * predicted,
            "{} {predicted}",
            p.split_hz
        );
        let want = (low_axis + phase) % 90.0;
        assert!(
            (p.low_axis_deg - want).abs() < 1e-6,
            "{} {want}",
            p.low_axis_deg
        );
    }
}
