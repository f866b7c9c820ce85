//! The lowest-eigenpair routines of `hrg_shells::eigen` (own Cholesky factor, solves, inverse
//! iteration) against nalgebra on the assembled Ritz matrices of both models: the factor and a
//! solve against nalgebra's `Cholesky`, and the lowest eigenpair against nalgebra's dense
//! `SymmetricEigen` of `L⁻¹ H_k L⁻ᵀ` (`H_m = L Lᵀ`), the full eigendecomposition.

use hrg_model::Resonator;
use hrg_shells::eigen::{Cholesky, dot, lowest_mode, mat_vec};
use hrg_shells::ritz;
use hrg_shells::{Model, ShellModel};
use nalgebra::{DMatrix, DVector};

/// The Ritz matrices `(H_k, H_m)` of a model for a resonator, Jacobi-scaled by the stiffness
/// diagonal as the solver does (the eigenvalues do not change).
fn scaled_matrices(model: Model, r: &Resonator, size: usize) -> (DMatrix<f64>, DMatrix<f64>) {
    let m = ShellModel::new(model, r.mode).unwrap();
    let basis = ritz::default_basis(&m.derivation, r, size);
    let (hk, hm) = ritz::matrices(&m.derivation, r, &basis).unwrap();
    let s = DVector::from_iterator(hk.nrows(), (0..hk.nrows()).map(|i| 1.0 / hk[(i, i)].sqrt()));
    let d = DMatrix::from_diagonal(&s);
    (&d * hk * &d, &d * hm * &d)
}

fn cases() -> Vec<(Model, Resonator, usize)> {
    let cut = Resonator {
        pole_angle_deg: 20.0,
        thickness: 0.015 / 30.0,
        ..Resonator::default()
    };
    vec![
        (Model::KirchhoffLove, Resonator::default(), 12),
        (Model::ShearDeformable, Resonator::default(), 24),
        (Model::ShearDeformable, cut, 16),
    ]
}

#[test]
fn cholesky_and_solve_match_nalgebra() {
    for (model, r, size) in cases() {
        let (k, _) = scaled_matrices(model, &r, size);
        let n = k.nrows();
        let ours = Cholesky::new(k.as_slice().to_vec(), n).unwrap();
        let theirs = k.clone().cholesky().unwrap();
        // the backward error max|L Lᵀ - A| / max|A| (entrywise comparison of the factors is
        // not a test: the trailing pivots of these ill-conditioned matrices carry the rounding
        // of all earlier steps, ~1e-11 relative), against nalgebra's
        let ol = DMatrix::from_fn(n, n, |i, j| ours.l(i, j));
        let backward = |l: &DMatrix<f64>| (l * l.transpose() - &k).amax() / k.amax();
        let (b_ours, b_theirs) = (backward(&ol), backward(&theirs.l()));
        assert!(
            b_ours < 1e-14 && b_ours < 4.0 * b_theirs + 1e-16,
            "{model:?}: backward error {b_ours:e}, nalgebra's {b_theirs:e}"
        );
        // a solve, and the residual of A x = b
        let b = DVector::from_iterator(n, (0..n).map(|i| (0.7 + i as f64).cos()));
        let mut x = b.as_slice().to_vec();
        ours.solve_in_place(&mut x);
        let reference = theirs.solve(&b);
        // backward stable: the residual max|A x - b| against max|A| max|x| (the forward error
        // is that times the condition number), and against nalgebra's
        let mut ax = vec![0.0; n];
        mat_vec(k.as_slice(), &x, &mut ax);
        let ours_res = (0..n).map(|i| (ax[i] - b[i]).abs()).fold(0.0, f64::max);
        let theirs_res = (&k * &reference - &b).amax();
        let xmax = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            ours_res < 1e-14 * k.amax() * xmax && ours_res < 4.0 * theirs_res + 1e-300,
            "{model:?}: residual {ours_res:e}, nalgebra's {theirs_res:e}, scale {:e}",
            k.amax() * xmax
        );
    }
    // not positive definite
    let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
    assert!(Cholesky::new(a.as_slice().to_vec(), 2).is_none());
    assert!(Cholesky::new(vec![f64::NAN], 1).is_none());
}

#[test]
fn lowest_eigenpair_matches_symmetric_eigen() {
    for (model, r, size) in cases() {
        let (k, m) = scaled_matrices(model, &r, size);
        let n = k.nrows();
        let chol = Cholesky::new(k.as_slice().to_vec(), n).unwrap();
        let x = lowest_mode(&chol, m.as_slice()).unwrap();
        assert!((dot(&x, &x) - 1.0).abs() < 1e-14);
        // Rayleigh quotient of our vector
        let (mut kx, mut mx) = (vec![0.0; n], vec![0.0; n]);
        mat_vec(k.as_slice(), &x, &mut kx);
        mat_vec(m.as_slice(), &x, &mut mx);
        let lambda = dot(&x, &kx) / dot(&x, &mx);
        // nalgebra: M = L Lᵀ, C = L⁻¹ K L⁻ᵀ, all eigenpairs
        let lm = m.clone().cholesky().unwrap().l();
        let linv = lm.clone().try_inverse().unwrap();
        let c = &linv * &k * linv.transpose();
        let c = (&c + c.transpose()) * 0.5;
        let eig = nalgebra::SymmetricEigen::new(c);
        let (imin, lmin) =
            eig.eigenvalues
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |a, (i, &v)| if v < a.1 { (i, v) } else { a },
                );
        // the eigenvector: x = L⁻ᵀ y, compared up to sign and norm
        let y = eig.eigenvectors.column(imin).into_owned();
        let xr = linv.transpose() * y;
        let xr = &xr / xr.norm();
        let sign = if xr.dot(&DVector::from_column_slice(&x)) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let diff = (0..n)
            .map(|i| (x[i] - sign * xr[i]).abs())
            .fold(0.0, f64::max);
        assert!(diff < 1e-8, "{model:?}: eigenvector differs by {diff}");
        // The eigenvalue: nalgebra's, through the ill-conditioned L⁻¹ of the mass, agrees to
        // 1e-8 (3e-9 for the shear-deformable N = 24 basis); the Rayleigh quotient of its
        // eigenvector in K x = λ M x (error quadratic in the vector's) to 1e-12 with ours.
        assert!(
            (lambda / lmin - 1.0).abs() < 1e-8,
            "{model:?}: λ = {lambda} against {lmin}"
        );
        let rq = (xr.transpose() * &k * &xr)[(0, 0)] / (xr.transpose() * &m * &xr)[(0, 0)];
        assert!(
            (lambda / rq - 1.0).abs() < 1e-12,
            "{model:?}: λ = {lambda} against the Rayleigh quotient {rq}"
        );
        // and it is the lowest: the next eigenvalue is well separated
        let second = eig
            .eigenvalues
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != imin)
            .map(|(_, v)| *v)
            .fold(f64::INFINITY, f64::min);
        assert!(second > lmin * (1.0 + 1e-6));
    }
}
