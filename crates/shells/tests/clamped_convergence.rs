//! The shear-deformable model at a thin clamped cut: its default basis is converged to the
//! issue's 1e-9 (relative) in `f₀`, checked against an independent basis.
//!
//! The reference is the Ritz solution in the plain Legendre basis (linear map, no stretch at
//! either end) with N = 52 and 56 functions per profile: a different sequence of subspaces,
//! whose own convergence is checked here (the two agree to 1e-11). The default basis is the
//! composed exponential map stretched towards the free rim and the clamped cut; with the rim
//! stretch alone (the map before the cut stretch) even N = 64 is 1e-7 away, which is checked
//! too, as the reason for the cut stretch.

use hrg_model::Resonator;
use hrg_shells::basis::{Basis, Edge};
use hrg_shells::models::{CONVERGENCE_TARGET, MAX_BASIS_SIZE};
use hrg_shells::{Model, ShellModel, ritz};

#[test]
fn thin_clamped_cut_default_basis_is_converged_to_1e9() {
    let n = 2;
    let r = Resonator {
        mode: n,
        pole_angle_deg: 20.0,
        thickness: 0.015 / 60.0,
        ..Resonator::default()
    };
    let m = ShellModel::new(Model::ShearDeformable, n).unwrap();
    let res = m.result(&r).unwrap();
    assert!(res.basis_size <= MAX_BASIS_SIZE);
    assert!(
        res.basis_convergence <= CONVERGENCE_TARGET,
        "estimate {:.2e} at N = {}",
        res.basis_convergence,
        res.basis_size
    );
    // the independent reference: the linear-map Legendre basis, its own convergence checked
    let linear = |size| {
        let b = Basis::legendre(
            size,
            Edge::Clamped(r.pole_angle()),
            n,
            Model::ShearDeformable.field_names(),
            false,
        );
        ritz::solve(&m.derivation, &r, &b)
            .unwrap()
            .natural_frequency_hz
    };
    let (f52, f56) = (linear(52), linear(56));
    assert!((f52 / f56 - 1.0).abs() < 1e-11, "{f52} {f56}");
    let err = res.natural_frequency_hz / f56 - 1.0;
    assert!(
        err.abs() < CONVERGENCE_TARGET,
        "default basis (N = {}) {} Hz against the linear basis {f56} Hz: {err:.2e}",
        res.basis_size,
        res.natural_frequency_hz
    );
    // measured: 1.4e-11 (the N-against-N-4 estimate, 3.0e-10, bounds the error of N - 4)
    assert!(err.abs() < 1e-10, "{err:.2e}");
    // the rim stretch alone at the 64 cap: 1.3e-7 above (the clamped layers unresolved)
    let rim_only = ritz::default_basis(&m.derivation, &r, 64).cut_stretched(0.0);
    let f_rim = ritz::solve(&m.derivation, &r, &rim_only)
        .unwrap()
        .natural_frequency_hz;
    assert!(f_rim / f56 - 1.0 > 5e-8, "{f_rim} {f56}");
}
