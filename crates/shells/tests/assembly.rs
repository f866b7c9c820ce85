//! The Ritz matrices of the block assembly (`ritz::matrices`: Gauss-Legendre nodes, weighted
//! jets, one matrix product per jet count and row functions, parameter groups combined) against
//! an independent route: the quadratic form `½ xᵀ H x` of a coefficient vector is the functional
//! `F[P]` of the profiles `P = Σ x φ` evaluated pointwise by the adaptive quadrature of
//! `Mode::functional` (no matrices, no products); and the matrices are exactly symmetric.

use hrg_algebra::Symbol;
use hrg_model::Resonator;
use hrg_shells::ritz::{self, Mode};
use hrg_shells::{Model, ShellModel};

fn check(model: Model, r: &Resonator, size: usize) {
    let m = ShellModel::new(model, r.mode).unwrap();
    let d = &m.derivation;
    let basis = ritz::default_basis(d, r, size);
    let (hk, hm) = ritz::matrices(d, r, &basis).unwrap();
    let dim = hk.nrows();
    assert_eq!(hk, hk.transpose(), "{model:?}: H_k exactly symmetric");
    assert_eq!(hm, hm.transpose(), "{model:?}: H_m exactly symmetric");
    let env = |s: &Symbol| ritz::parameter(r, s);
    // two coefficient vectors with every entry non-zero, of decreasing size (a smooth mode)
    for phase in [0.3, 1.7] {
        let x: Vec<f64> = (0..dim)
            .map(|i| (phase + i as f64).sin() / (1.0 + (i % size) as f64))
            .collect();
        let mode = Mode {
            basis: &basis,
            coefficients: &x,
            profiles: d.profiles.len(),
        };
        let xv = nalgebra::DVector::from_vec(x.clone());
        for (h, f, name) in [(&hk, &d.stiffness, "k"), (&hm, &d.mass, "m")] {
            let matrix = 0.5 * xv.dot(&(h * &xv));
            let direct = mode.functional(f, &env).unwrap().value;
            assert!(
                (matrix / direct - 1.0).abs() < 1e-11,
                "{model:?} {name}: ½ xᵀHx = {matrix}, F[P] = {direct}"
            );
        }
    }
}

#[test]
fn block_assembly_matches_the_pointwise_functionals() {
    let closed = Resonator::default();
    let cut = Resonator {
        pole_angle_deg: 15.0,
        thickness: 0.015 / 30.0,
        ..Resonator::default()
    };
    // the shear-deformable basis is stretched towards the rim (h/R), and at a clamped cut
    // every field has the same functions (one product for all row profiles)
    check(Model::ShearDeformable, &closed, 10);
    // a basis of at most 5 functions, which nalgebra multiplies without its GEMM kernel
    check(Model::ShearDeformable, &closed, 4);
    check(Model::ShearDeformable, &cut, 10);
    check(Model::KirchhoffLove, &closed, 10);
    check(
        Model::KirchhoffLove,
        &Resonator {
            mode: 3,
            ..cut.clone()
        },
        8,
    );
}
