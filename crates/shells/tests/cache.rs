//! The stored discretisations of a `ShellModel` (matrices split by parameter monomial, reused
//! for a new material or, where the basis allows, a new size) give exactly the numbers of a
//! fresh assembly.

use hrg_model::Resonator;
use hrg_shells::ritz;
use hrg_shells::{Model, ShellModel};

fn same(a: &ritz::RitzSolution, b: &ritz::RitzSolution) {
    assert_eq!(a.natural_frequency_hz, b.natural_frequency_hz);
    assert_eq!(a.precession_factor, b.precession_factor);
    assert_eq!(a.split_coefficient, b.split_coefficient);
    assert_eq!(a.modal_mass_kg, b.modal_mass_kg);
    assert_eq!(a.centrifugal_mass_kg, b.centrifugal_mass_kg);
    assert_eq!(a.quadrature_nodes, b.quadrature_nodes);
    assert_eq!(a.coefficients, b.coefficients);
}

#[test]
fn cached_matrices_give_the_numbers_of_a_fresh_assembly() {
    for (model, size) in [(Model::KirchhoffLove, 12), (Model::ShearDeformable, 12)] {
        let m = ShellModel::new(model, 2).unwrap();
        let first = Resonator::default();
        m.solve(&first, size).unwrap();
        // a new material (and for Kirchhoff-Love a new size: its basis does not depend on R, h)
        let mut others = vec![Resonator {
            youngs_modulus: 80e9,
            poisson_ratio: 0.2,
            density: 2500.0,
            ..Resonator::default()
        }];
        if model == Model::KirchhoffLove {
            others.push(Resonator {
                radius: 0.02,
                thickness: 0.0005,
                ..Resonator::default()
            });
        }
        for r in &others {
            let cached = m.solve(r, size).unwrap();
            let basis = ritz::default_basis(&m.derivation, r, size);
            let fresh = ritz::solve(&m.derivation, r, &basis).unwrap();
            same(&cached, &fresh);
            assert_eq!(m.frequency_hz(r, size).unwrap(), fresh.natural_frequency_hz);
        }
        // the numbers differ from the first resonator's (the test sees the material)
        let a = m.solve(&first, size).unwrap();
        let b = m.solve(&others[0], size).unwrap();
        assert!((a.natural_frequency_hz / b.natural_frequency_hz - 1.0).abs() > 1e-3);
    }
}

/// The discretisation of the `N - 4` basis taken from the `N` basis's matrices (same map, same
/// first rule: the shear-deformable default N = 24 and 20, 48 nodes) is bit for bit a fresh
/// assembly of the smaller basis; bases on another rule or map are not taken from it.
#[test]
fn leading_part_of_a_larger_basis_is_the_smaller_assembly() {
    let m = ShellModel::new(Model::ShearDeformable, 2).unwrap();
    for r in [
        Resonator::default(),
        Resonator {
            pole_angle_deg: 10.0,
            thickness: 0.015 / 25.0,
            ..Resonator::default()
        },
    ] {
        let big = ritz::default_basis(&m.derivation, &r, 24);
        let small = ritz::default_basis(&m.derivation, &r, 20);
        let disc = ritz::Discretisation::new(&m.derivation, &big).unwrap();
        let mut cut = disc.truncated(&small).expect("same map and first rule");
        let fresh = ritz::solve(&m.derivation, &r, &small).unwrap();
        same(&cut.solve(&m.derivation, &r).unwrap(), &fresh);
        // through the model's cache: N first, then N - 4 from its matrices
        let cached = m.clone();
        cached.solve(&r, 24).unwrap();
        assert_eq!(
            cached.frequency_hz(&r, 20).unwrap(),
            fresh.natural_frequency_hz
        );
        // N = 16 has a first rule of 48 nodes too; N = 28 is larger; another map is another basis
        assert!(
            disc.truncated(&ritz::default_basis(&m.derivation, &r, 16))
                .is_some()
        );
        assert!(
            disc.truncated(&ritz::default_basis(&m.derivation, &r, 28))
                .is_none()
        );
        let thinner = Resonator {
            thickness: r.thickness * 0.9,
            ..r.clone()
        };
        assert!(
            disc.truncated(&ritz::default_basis(&m.derivation, &thinner, 20))
                .is_none()
        );
    }
    // Kirchhoff-Love: N + 16 nodes, so N - 4 has another rule and is assembled afresh
    let kl = ShellModel::new(Model::KirchhoffLove, 2).unwrap();
    let r = Resonator::default();
    let big = ritz::default_basis(&kl.derivation, &r, 20);
    let disc = ritz::Discretisation::new(&kl.derivation, &big).unwrap();
    assert!(
        disc.truncated(&ritz::default_basis(&kl.derivation, &r, 16))
            .is_none()
    );
}
