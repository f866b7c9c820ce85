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
