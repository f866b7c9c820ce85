//! The checks of the 3-D trim of a resonator with a stem and of the equivalent harmonic of a
//! measurement (tests only): where the shell's sites begin (closed forms of the stem and fillet
//! geometry), the round trip of the planned removals on the body with the stem, and the
//! equivalent harmonic of the split and axis of a known harmonic (the harmonic comes back).

use crate::analysis::{Request, analyse};
use crate::checks::shell;
use crate::coupled::Region;
use crate::equivalent::{Measured, equivalent};
use crate::point_mass::harmonic_set;
use crate::trim::{TrimSite, check_sites, influence, plan, shell_start_deg};
use hrg_fem::mesh::{Shape, Stem};
use hrg_fem::{FemError, Material};
use hrg_model::density::DensityHarmonic;
use hrg_model::point_mass::PointMass;

/// The crate's shell with a stem of radius 2 mm, 4 mm inside and outside the bowl.
fn stemmed() -> (Shape, Material) {
    let (mut s, m) = shell();
    s.stem = Stem {
        radius: 0.002,
        inner_length: 0.004,
        outer_length: 0.004,
        ..Default::default()
    };
    (s, m)
}

fn request(harmonics: Vec<DensityHarmonic>, points: Vec<PointMass>, tolerance: f64) -> Request {
    Request {
        n: 2,
        harmonics,
        region: Region::Shell,
        tolerance,
        point_masses: points,
        mapped: Default::default(),
    }
}

fn sigma(shape: &Shape, mat: &Material) -> f64 {
    -0.5 * hrg_fem::solution::reference_omega2(shape, mat)
}

fn ring(count: usize, theta_deg: f64) -> Vec<TrimSite> {
    (0..count)
        .map(|i| TrimSite {
            theta_deg,
            phi_deg: 360.0 * i as f64 / count as f64,
        })
        .collect()
}

/// The sites begin where the whole wall section is outside the stem cylinder,
/// `sin theta = r_s / (R - h/2)`, or, with an outer fillet of radius `r_f`, at its tangent
/// point on the outer sphere: the fillet circle's centre is at `r_s + r_f` from the axis and
/// `R + h/2 + r_f` from the centre, so `sin theta_f = (r_s + r_f) / (R + h/2 + r_f)`. A site
/// at that angle or nearer the pole is refused with the field and the range; one just beyond
/// is accepted.
#[test]
fn sites_begin_outside_the_stem_and_its_fillets() {
    let (mut shape, _) = stemmed();
    let a = 0.015 - 0.0005;
    let bare = (0.002f64 / a).asin().to_degrees();
    assert!((shell_start_deg(&shape) - bare).abs() < 1e-12, "{bare}");
    shape.stem.outer_fillet_radius = 0.002;
    let filleted = ((0.002f64 + 0.002) / (0.0155 + 0.002)).asin().to_degrees();
    assert!(filleted > bare);
    assert!(
        (shell_start_deg(&shape) - filleted).abs() < 1e-12,
        "{filleted}"
    );
    for theta in [filleted, 5.0, 90.5, f64::NAN] {
        match check_sites(&shape, &ring(3, theta)) {
            Err(FemError::Model(hrg_model::ModelError::Parameter { field, allowed, .. })) => {
                assert_eq!(field, "site_theta_deg");
                assert!(allowed.contains("outside the stem"), "{allowed}");
            }
            other => panic!("{theta}: {other:?}"),
        }
    }
    assert!(check_sites(&shape, &ring(3, filleted + 1e-9)).is_ok());
    // without a stem the pole itself is on the shell
    assert!(check_sites(&shell().0, &ring(3, 0.0)).is_ok());
}

/// The round trip of the 3-D trim with the stem: a `2n`-th density harmonic and a point mass,
/// the plan on 16 rim sites and 16 at 60°, and the planned removals given back as negative point
/// masses to a fresh request on the body with the stem (the path of `hrg fem`): the split left
/// is below `1e-6` of the initial one. The stem matters: the influence of a rim site differs
/// from the shell's without it by more than `1e-3`.
#[test]
fn planned_removals_fed_back_cancel_the_split_with_a_stem() {
    let (shape, mat) = stemmed();
    let req = request(
        vec![DensityHarmonic {
            order: 4,
            amplitude: 2e-5,
            phase_deg: 10.0,
        }],
        vec![PointMass {
            mass_kg: 3e-8,
            theta_deg: 60.0,
            phi_deg: 33.0,
        }],
        1e-4,
    );
    let set = harmonic_set(8);
    let mut sites = ring(16, 90.0);
    sites.extend(ring(16, 60.0));
    check_sites(&shape, &sites).expect("on the shell");
    let s = sigma(&shape, &mat);
    let p = plan(&shape, &mat, &req, &sites, 1e-6, &set, 1, s)
        .expect("solves")
        .expect("a plan");
    assert!(p.before.split_hz > 0.01, "{}", p.before.split_hz);
    crate::trim::round_trip(&shape, &mat, &req, &p, &set, 1);
    let (free, _) = shell();
    let rim = &sites[..1];
    let g = influence(&shape, &mat, &req, rim, 1, s).expect("g")[0];
    let g0 = influence(&free, &mat, &req, rim, 1, sigma(&free, &mat)).expect("g")[0];
    assert!((g / g0 - 1.0).abs() > 1e-3, "{g} vs {g0}");
}

/// The equivalent harmonic of the split and axis that the analysis of a known `2n`-th
/// harmonic gives, on the body with the stem, is that harmonic: its amplitude to `1e-6` and
/// its phase to `1e-6°` (the secant on the coupled split; the measured axis at `phi_e`), with
/// the residual of the split, computed after the last analysis, below `1e-12 f_0` (the split's
/// rounding: `1e-7` of it here). The
/// first-order estimate it starts from is within `1 %` (its coefficient on the coarse
/// truncation mesh, the `O(eps)` remainder) but not equal.
#[test]
fn equivalent_harmonic_of_a_known_harmonic_is_that_harmonic() {
    let (shape, mat) = stemmed();
    let known = DensityHarmonic {
        order: 4,
        amplitude: 3e-5,
        phase_deg: 25.0,
    };
    let base = request(vec![], vec![], 1e-3);
    let a = analyse(
        &shape,
        &mat,
        &Request {
            harmonics: vec![known],
            ..base.clone()
        },
    )
    .expect("analysis");
    let m = Measured {
        split_hz: a.split_hz.value,
        low_axis_deg: a.low_axis_deg.value,
    };
    assert!((m.low_axis_deg - 25.0).abs() < 1e-6, "{m:?}");
    let e = equivalent(&shape, &mat, &base, &m).expect("equivalent");
    let h = e.harmonic;
    assert_eq!(h.order, 4);
    assert!(
        (h.amplitude / known.amplitude - 1.0).abs() < 1e-6,
        "{h:?} {:?}",
        e.amplitudes
    );
    assert!((h.phase_deg - 25.0).abs() < 1e-6, "{h:?}");
    let f0 = a.finest().unperturbed_hz;
    assert!(e.split_residual_hz.abs() <= 1e-12 * f0, "{e:?}");
    assert!(e.axis_residual_deg.abs() < 1e-6, "{e:?}");
    let rel = (e.first_order_amplitude / known.amplitude - 1.0).abs();
    assert!(rel < 1e-2 && rel > 0.0, "{rel}");
}

/// A measurement the model cannot reproduce or that is not a number is refused with the
/// field: a split of zero (nothing to cancel), NaN, an axis that is not finite, and a split
/// whose equivalent harmonic would need `eps >= 1`.
#[test]
fn equivalent_refuses_bad_measurements() {
    let (shape, mat) = stemmed();
    let base = request(vec![], vec![], 1e-3);
    for (split, axis, field) in [
        (0.0, 0.0, "measured_split_hz"),
        (f64::NAN, 0.0, "measured_split_hz"),
        (1.0, f64::INFINITY, "measured_axis_deg"),
        (1e9, 0.0, "measured_split_hz"),
    ] {
        let m = Measured {
            split_hz: split,
            low_axis_deg: axis,
        };
        match equivalent(&shape, &mat, &base, &m) {
            Err(FemError::Model(hrg_model::ModelError::Parameter { field: f, .. })) => {
                assert_eq!(f, field, "{m:?}")
            }
            other => panic!("{m:?}: {other:?}"),
        }
    }
}
