//! The checks of point masses (tests only) against independent routes: the first order from
//! `hrg-fem`'s own mode and modal mass (closed form of [`crate::point_mass`]), the `O(m_p^2)`
//! remainder of the coupled result, the sign of the axis at the mass, the cancellation of the
//! first order by two masses `90°/n` apart, and the convergence in the harmonic set.

use crate::analysis::{Request, pair_on, truncate};
use crate::coupled::Region;
use crate::pair::PairSolution;
use crate::point_mass::harmonic_set;
use hrg_model::point_mass::PointMass;

use crate::checks::shell;

fn point(kg: f64, theta_deg: f64, phi_deg: f64) -> PointMass {
    PointMass {
        mass_kg: kg,
        theta_deg,
        phi_deg,
    }
}

fn request(points: Vec<PointMass>) -> Request {
    Request {
        n: 2,
        harmonics: vec![],
        region: Region::Shell,
        tolerance: 1e-4,
        point_masses: points,
        mapped: Default::default(),
    }
}

fn pair(points: Vec<PointMass>, top: u32, level: usize) -> PairSolution {
    let (shape, mat) = shell();
    pair_on(&shape, &mat, &request(points), &harmonic_set(top), level).expect("a pair")
}

/// The first-order split of a rim point mass is the closed form
/// `Delta f_1 / f_0 = m_p (w^2 + u^2 - v^2) / (2 M_modal)` from `hrg-fem`'s refined mode on the
/// same mesh (its mid-surface amplitudes at the rim, normal `w`, meridional `u = 1`,
/// circumferential `v`, and its modal mass for `u = 1`): a different route (the mode sampled
/// by `hrg-fem`, its modal mass integral) to the coupled path's `D` of the rank-3 update.
#[test]
fn first_order_of_a_rim_point_mass_is_the_closed_form() {
    let (shape, mat) = shell();
    let mp = 1e-7;
    let p = pair(vec![point(mp, 90.0, 20.0)], 4, 2);
    let fem = hrg_fem::solution::solve(&shape, &mat, 2, 2, 3).expect("hrg-fem");
    let ms = &fem.mid_surface;
    let last = ms.theta.len() - 1;
    assert!((ms.theta[last] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    let (u, v, w) = (ms.u[last], ms.v[last], ms.w[last]);
    assert!((u - 1.0).abs() < 1e-12);
    let closed = fem.frequency_hz * mp * (w * w + u * u - v * v) / (2.0 * fem.modal_mass_kg);
    assert!(
        (p.first_order_split_hz - closed).abs() < 1e-9 * closed,
        "{} vs {closed}",
        p.first_order_split_hz
    );
}

/// The coupled split tends to the first order as `m_p -> 0` with a remainder `O(m_p^2)`: it
/// shrinks 4-fold when `m_p` halves, and it is real (far above the rounding of the split).
#[test]
fn coupled_split_tends_to_first_order_with_a_quadratic_remainder() {
    let mut rem = Vec::new();
    for mp in [2e-6, 1e-6] {
        let p = pair(vec![point(mp, 90.0, 20.0)], 8, 1);
        let r = p.split_hz - p.first_order_split_hz;
        assert!(r.abs() > 1e-6 * p.split_hz, "{r}");
        rem.push(r);
    }
    let ratio = rem[0] / rem[1];
    assert!((3.9..4.1).contains(&ratio), "O(m_p^2): ratio {ratio}");
}

/// A point mass on mode `n` makes the mode with the antinode of `u_r` at the mass the heavy,
/// low one (`w^2 + u^2 > v^2` at the rim): the low axis is at `phi_p` modulo `180°/n`; a
/// removal (negative mass) makes it the high one: the low axis `90°/n` away.
#[test]
fn the_low_axis_is_at_an_added_mass_and_away_from_a_removed_one() {
    for (kg, phi, want) in [(1e-7, 20.0, 20.0), (1e-7, 130.0, 40.0), (-1e-7, 20.0, 65.0)] {
        let p = pair(vec![point(kg, 90.0, phi)], 4, 1);
        let d = (p.low_axis_deg - want).rem_euclid(90.0);
        assert!(d.min(90.0 - d) < 1e-6, "{kg} at {phi}: {}", p.low_axis_deg);
        assert!((p.first_order_low_axis_deg - want).abs() < 1e-6);
    }
}

/// Two equal masses `90°/n = 45°` apart: no first-order split (`D` is a multiple of the
/// identity), while each alone splits the pair; what is left is of second order (4-fold
/// smaller when the masses halve).
#[test]
fn two_masses_ninety_over_n_apart_give_no_first_order_split() {
    let alone = pair(vec![point(1e-6, 90.0, 10.0)], 8, 1);
    let mut splits = Vec::new();
    for mp in [2e-6, 1e-6] {
        let p = pair(vec![point(mp, 90.0, 10.0), point(mp, 90.0, 55.0)], 8, 1);
        assert!(
            p.first_order_split_hz.abs() < 1e-12 * p.unperturbed_hz,
            "{}",
            p.first_order_split_hz
        );
        splits.push(p.split_hz);
    }
    assert!(splits[1] < 1e-2 * alone.split_hz, "{splits:?}");
    let ratio = splits[0] / splits[1];
    assert!(
        (3.5..4.5).contains(&ratio),
        "second order: {ratio} {splits:?}"
    );
}

/// The split converges as the harmonic set grows: the changes of the doubling sets
/// (`m = 0 … 4, 8, …`) decrease, and the truncation's choice differs from a set twice as
/// large by less than its estimate (here; the estimate is a bound only where the observed
/// ratios halve, which the algebraic decay of a point mass's coupling need not give:
/// `Truncation::is_bound` says which).
#[test]
fn the_split_converges_as_the_harmonic_set_grows() {
    let (shape, mat) = shell();
    let req = Request {
        tolerance: 1e-3,
        ..request(vec![point(1e-7, 90.0, 20.0)])
    };
    let t = truncate(&shape, &mat, &req, 1).expect("truncation");
    let splits: Vec<f64> = t.values.iter().map(|v| v.split_hz).collect();
    let changes: Vec<f64> = splits.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    assert!(changes.len() >= 2, "{splits:?}");
    for w in changes.windows(2) {
        assert!(w[1] < w[0], "{changes:?}");
    }
    let top = *t.harmonics.last().expect("a set");
    let reference = pair(req.point_masses.clone(), 2 * top, 1);
    let d = (t.values[t.chosen].split_hz - reference.split_hz).abs();
    assert!(d <= t.error.split_hz, "{d} > {}", t.error.split_hz);
}

fn rim_sites(count: usize) -> Vec<crate::trim::TrimSite> {
    (0..count)
        .map(|i| crate::trim::TrimSite {
            theta_deg: 90.0,
            phi_deg: 360.0 * i as f64 / count as f64,
        })
        .collect()
}

fn sigma() -> f64 {
    let (shape, mat) = shell();
    -0.5 * hrg_fem::solution::reference_omega2(&shape, &mat)
}

/// The round trip of the 3-D trim: a `2n`-th density harmonic and a point mass, the plan on 16
/// rim sites, and the planned removals given back as negative point masses to a fresh request
/// (the path of `hrg fem`'s coupled solve): the split left is below `1e-6` of the initial one,
/// while the first-order plan alone left far more (the Newton steps with the full coupled
/// solve did the rest).
#[test]
fn planned_removals_fed_back_cancel_the_split() {
    let (shape, mat) = shell();
    let req = Request {
        harmonics: vec![hrg_model::density::DensityHarmonic {
            order: 4,
            amplitude: 2e-5,
            phase_deg: 10.0,
        }],
        ..request(vec![point(3e-8, 90.0, 33.0)])
    };
    let set = harmonic_set(8);
    let sites = rim_sites(16);
    let p = crate::trim::plan(&shape, &mat, &req, &sites, 1e-6, &set, 1, sigma())
        .expect("solves")
        .expect("a plan");
    assert!(p.before.split_hz > 0.1, "{}", p.before.split_hz);
    let again = crate::trim::round_trip(&shape, &mat, &req, &p, &set, 1);
    assert_eq!(again.split_hz, p.after.split_hz);
}

/// A point mass at a site is cancelled by removing the same mass there, which restores the
/// perfect body exactly: the plan removes that mass at that site (to `1e-9`) and nothing
/// elsewhere (below `1e-6` of it: the rounding of the axis the plan starts from).
#[test]
fn a_mass_at_a_site_is_removed_there() {
    let (shape, mat) = shell();
    let mp = 2e-8;
    let req = request(vec![point(mp, 90.0, 22.5)]);
    let sites = rim_sites(16);
    let p = crate::trim::plan(
        &shape,
        &mat,
        &req,
        &sites,
        1e-6,
        &harmonic_set(8),
        1,
        sigma(),
    )
    .expect("solves")
    .expect("a plan");
    for x in &p.removals {
        if x.site == 1 {
            assert!((x.mass_kg - mp).abs() < 1e-9 * mp, "{:?}", p.removals);
        } else {
            assert!(x.mass_kg.abs() < 1e-6 * mp, "{:?}", p.removals);
        }
    }
    assert!(p.removals.iter().any(|x| x.site == 1));
    assert!(p.left_fraction() < 1e-6, "{}", p.left_fraction());
}
