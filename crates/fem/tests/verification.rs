//! Verification of the axisymmetric solid elements against exact 3-D elasticity and
//! independent closed forms (kept small: these run in debug builds).

use approx::{assert_abs_diff_eq, assert_relative_eq};
use hrg_fem::analysis::{inextensional, material, shape};
use hrg_fem::assembly::assemble;
use hrg_fem::eigen::lowest;
use hrg_fem::element::Material;
use hrg_fem::geometry::{Block, Curve, Edge, breaks};
use hrg_fem::mesh::{Mesh, from_blocks};
use hrg_fem::refinement::richardson;
use hrg_fem::solution::solve;
use hrg_fem::{Stem, gyroscopic};
use hrg_model::Resonator;
use std::f64::consts::PI;

/// `mu = rho = 1`, `nu = 1/4` (so the shear wave speed is 1).
const UNIT: Material = Material {
    youngs_modulus: 2.5,
    poisson_ratio: 0.25,
    density: 1.0,
};

fn rect(r0: f64, r1: f64, z0: f64, z1: f64, ns: usize, nt: usize) -> Block {
    Block {
        bottom: Curve::Line {
            a: [r0, z0],
            b: [r1, z0],
        },
        top: Curve::Line {
            a: [r0, z1],
            b: [r1, z1],
        },
        left: Curve::Line {
            a: [r0, z0],
            b: [r0, z1],
        },
        right: Curve::Line {
            a: [r1, z0],
            b: [r1, z1],
        },
        s_breaks: breaks(ns, 1.0, 1.0),
        t_breaks: breaks(nt, 1.0, 1.0),
        edges: [Edge::Free; 4],
    }
}

/// The hollow sphere `a <= rho <= b` (all of it: `0 <= theta <= pi`), free.
fn hollow_sphere(a: f64, b: f64, ns: usize, nt: usize) -> Mesh {
    let arc = |rho: f64| Curve::Arc {
        c: [0.0, 0.0],
        rho,
        theta0: 0.0,
        theta1: PI,
    };
    let blk = Block {
        bottom: arc(a),
        top: arc(b),
        left: Curve::Line {
            a: [0.0, a],
            b: [0.0, b],
        },
        right: Curve::Line {
            a: [0.0, -a],
            b: [0.0, -b],
        },
        s_breaks: breaks(ns, 1.0, 1.0),
        t_breaks: breaks(nt, 1.0, 1.0),
        edges: [Edge::Free; 4],
    };
    from_blocks(vec![blk], b)
}

// Spherical Bessel functions of the first and second kind, orders 0..=2 (closed forms).
fn sj(l: u32, x: f64) -> f64 {
    let (s, c) = x.sin_cos();
    match l {
        0 => s / x,
        1 => s / (x * x) - c / x,
        _ => (3.0 / (x * x) - 1.0) * s / x - 3.0 * c / (x * x),
    }
}
fn sy(l: u32, x: f64) -> f64 {
    let (s, c) = x.sin_cos();
    match l {
        0 => -c / x,
        1 => -c / (x * x) - s / x,
        _ => -(3.0 / (x * x) - 1.0) * c / x - 3.0 * s / (x * x),
    }
}

/// The torsional frequency equation of a free hollow sphere: with `u_phi = A(rho) dP_l/dtheta`,
/// `A = alpha j_l(k rho) + beta y_l(k rho)`, the free surfaces need `A' - A/rho = 0`, i.e.
/// `g(k a) h(k b) - g(k b) h(k a) = 0` with `g(x) = x j_{l-1}(x) - (l+2) j_l(x)` (and `h` with
/// `y`), from `x f_l' = x f_{l-1} - (l+1) f_l` (Love, *Treatise*, §195; Eringen & Suhubi,
/// *Elastodynamics* vol. 2, §8.13).
fn torsion_det(l: u32, k: f64, a: f64, b: f64) -> f64 {
    let g = |x: f64| x * sj(l - 1, x) - (l as f64 + 2.0) * sj(l, x);
    let h = |x: f64| x * sy(l - 1, x) - (l as f64 + 2.0) * sy(l, x);
    g(k * a) * h(k * b) - g(k * b) * h(k * a)
}

/// The lowest positive root of the torsional frequency equation (scan, then bisection).
fn torsion_root(l: u32, a: f64, b: f64) -> f64 {
    let mut k0 = 0.05;
    let mut f0 = torsion_det(l, k0, a, b);
    loop {
        let k1 = k0 + 0.01;
        let f1 = torsion_det(l, k1, a, b);
        if f0 * f1 < 0.0 {
            let (mut lo, mut hi) = (k0, k1);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if torsion_det(l, lo, a, b) * torsion_det(l, mid, a, b) <= 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return 0.5 * (lo + hi);
        }
        k0 = k1;
        f0 = f1;
    }
}

/// The torsional (`U = W = 0`) eigenvalues among the lowest `count` of harmonic 0.
fn torsional_omegas(mesh: &Mesh, count: usize, sigma: f64) -> Vec<f64> {
    let sys = assemble(mesh, 0, &UNIT, 4);
    let eig = lowest(&sys.k, &sys.m, count, sigma).expect("eigenpairs");
    let mut out = Vec::new();
    for (lam, x) in eig.values.iter().zip(&eig.vectors) {
        let (mut v2, mut all2) = (0.0, 0.0);
        for k in 0..mesh.nodes.len() {
            let u = sys.dofs.nodal(x, k);
            v2 += u[1] * u[1];
            all2 += u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        }
        if v2 > (1.0 - 1e-9) * all2 && *lam > 1e-2 {
            out.push(lam.sqrt());
        }
    }
    out
}

#[test]
fn torsional_modes_of_a_free_hollow_sphere_to_1e_8() {
    // a = 1/2, b = 1, mu = rho = 1: omega = k. The lowest torsional modes are l = 2, then l = 1.
    let (a, b) = (0.5, 1.0);
    let k2 = torsion_root(2, a, b);
    let levels = [3usize, 4, 6];
    let mut w2 = Vec::new();
    for &m in &levels {
        let mesh = hollow_sphere(a, b, 6 * m, 2 * m);
        let t = torsional_omegas(&mesh, 6, -1.0);
        w2.push(t[0]);
    }
    let ex = richardson(&levels, &w2);
    println!("exact {k2}, meshes {w2:?}");
    let p = ex.order.expect("an observed order");
    println!(
        "hollow sphere, l = 2 torsion: exact k = {k2:.12}; meshes {w2:?}; observed order {p:.3}; \
         Richardson {:.12} (error {:.2e}, estimate {:.2e})",
        ex.value,
        (ex.value - k2).abs() / k2,
        ex.error / ex.value
    );
    for (i, w) in w2.iter().enumerate() {
        assert!(*w > k2, "conforming elements give upper bounds");
        if i > 0 {
            assert!(*w < w2[i - 1], "monotone decrease under refinement");
        }
    }
    // quadratic elements: eigenvalue error h^4
    assert!((3.5..4.6).contains(&p), "observed order {p}");
    assert!((ex.value - k2).abs() / k2 < 1e-8, "{} vs {k2}", ex.value);
    assert!((w2[2] - k2).abs() / k2 < 1e-5);
}

#[test]
fn spherical_bessel_closed_forms_satisfy_the_recurrence() {
    // j_{l+1} + j_{l-1} = (2l+1)/x j_l, same for y (independent check of the closed forms)
    for &x in &[0.3, 1.7, 5.2] {
        assert_abs_diff_eq!(sj(2, x) + sj(0, x), 3.0 / x * sj(1, x), epsilon = 1e-12);
        assert_abs_diff_eq!(sy(2, x) + sy(0, x), 3.0 / x * sy(1, x), epsilon = 1e-12);
    }
}

#[test]
fn rigid_body_modes_of_a_free_hollow_cylinder_are_zero() {
    // Straight-sided blocks make r, z bilinear in the element coordinates, so every rigid
    // motion lies in the element space: harmonic 0 (axial translation, rotation about z) and
    // harmonic 1 (lateral translation, tilting) each give two zero frequencies.
    let mesh = from_blocks(vec![rect(0.0, 1.0, 0.0, 1.5, 3, 4)], 1.5);
    for n in [0u32, 1] {
        let sys = assemble(&mesh, n, &UNIT, 4);
        let eig = lowest(&sys.k, &sys.m, 4, -0.5).expect("eigenpairs");
        let v = &eig.values;
        println!("solid cylinder, harmonic {n}: lambda = {v:?}");
        assert!(
            v[0].abs() < 1e-10 * v[2] && v[1].abs() < 1e-10 * v[2],
            "{v:?}"
        );
        assert!(v[2] > 0.1, "only two rigid modes: {v:?}");
    }
    // harmonic 2 has none
    let sys = assemble(&mesh, 2, &UNIT, 4);
    let eig = lowest(&sys.k, &sys.m, 2, -0.5).expect("eigenpairs");
    assert!(eig.values[0] > 0.1);
}

#[test]
fn rigid_body_modes_of_a_free_hemisphere_vanish_under_refinement() {
    // With exact (non-polynomial) arc geometry the rotations are not exactly in the element
    // space: their frequencies are not zero but vanish with the mesh, far below the wineglass.
    let r = Resonator {
        thickness: 0.002,
        ..Resonator::default()
    };
    let mut sh = shape(&r, &Stem::default());
    sh.clamped = false;
    let mat = material(&r);
    for n in [0u32, 1] {
        let mut prev = f64::INFINITY;
        for level in [1usize, 2] {
            let m = hrg_fem::mesh::mesh(&sh, &hrg_fem::mesh::Density::for_shape(&sh, level));
            let sys = assemble(&m, n, &mat, 4);
            let eig = lowest(&sys.k, &sys.m, 3, -1e8).expect("eigenpairs");
            let v = &eig.values;
            let rigid = v[0].abs().max(v[1].abs());
            println!("free hemisphere, harmonic {n}, level {level}: lambda = {v:?}");
            assert!(rigid < 1e-4 * v[2], "{v:?}");
            assert!(rigid < prev);
            prev = rigid;
        }
    }
}

#[test]
fn thin_ring_in_plane_flexure_matches_the_closed_forms() {
    // A free ring of radius 1, radial width w = 1/100, axial height 2w: in its n = 2 in-plane
    // flexural mode the frequency is Hoppe's omega^2 = E I n^2 (n^2-1)^2 / (rho A R^4 (n^2+1))
    // (I = H w^3 / 12) and the precession factor Bryan's 2 / (n^2 + 1), both up to O((w/R)^2).
    let w = 0.01;
    let mesh = from_blocks(vec![rect(1.0 - 0.5 * w, 1.0 + 0.5 * w, -w, w, 2, 4)], 1.0);
    let n = 2u32;
    let sys = assemble(&mesh, n, &UNIT, 4);
    let eig = lowest(&sys.k, &sys.m, 1, -1e-6).expect("eigenpairs");
    let nn = (n * n) as f64;
    let i = 2.0 * w * w.powi(3) / 12.0;
    let area = 2.0 * w * w;
    let hoppe = UNIT.youngs_modulus * i * nn * (nn - 1.0).powi(2) / (area * (nn + 1.0));
    println!("ring: lambda = {}, Hoppe {hoppe}", eig.values[0]);
    assert_relative_eq!(eig.values[0], hoppe, max_relative = 2e-3);
    let ints = hrg_fem::modal::integrals(&mesh, &sys.dofs, &eig.vectors[0], &UNIT, 4);
    let k = gyroscopic::precession_factor(&ints, n);
    println!(
        "ring: K = {k}, Bryan {}",
        gyroscopic::ring_precession_factor(n)
    );
    assert_abs_diff_eq!(k, 0.4, epsilon = 1e-3);
    assert_eq!(gyroscopic::ring_precession_factor(n), 0.4);
}

#[test]
fn skyline_factorisation_matches_dense_cholesky() {
    let mesh = from_blocks(vec![rect(0.0, 1.0, 0.0, 1.0, 2, 2)], 1.0);
    let sys = assemble(&mesh, 1, &UNIT, 3);
    let a = sys.k.shifted(&sys.m, -0.7);
    let n = a.n;
    let dense = nalgebra::DMatrix::from_fn(n, n, |i, j| a.get(i, j));
    let rhs: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).cos()).collect();
    let mut x = rhs.clone();
    a.clone().factor().expect("SPD").solve(&mut x);
    let chol = nalgebra::Cholesky::new(dense.clone()).expect("SPD");
    let y = chol.solve(&nalgebra::DVector::from_vec(rhs.clone()));
    for i in 0..n {
        assert_abs_diff_eq!(x[i], y[i], epsilon = 1e-10 * y.amax());
    }
    // and the product
    let mut ax = vec![0.0; n];
    a.mul(&x, &mut ax);
    for i in 0..n {
        assert_abs_diff_eq!(ax[i], rhs[i], epsilon = 1e-9);
    }
    // several sides at once: each exactly the single solve
    let f = a.clone().factor().expect("SPD");
    let other: Vec<f64> = (0..n).map(|i| (i as f64 * 1.3).sin()).collect();
    let (mut p, mut q) = (rhs.clone(), other.clone());
    f.solve_many(&mut [&mut p, &mut q]);
    let mut q1 = other;
    f.solve(&mut q1);
    assert_eq!(p, x);
    assert_eq!(q, q1);
}

/// The sparse route of `hrg_fem::sparse` against the profile route on a real mesh (the
/// default resonator with its stem, each axis condition `m = 0, 1, 2`): the assembly on the
/// pattern holds exactly the profile's non-zero entries (the same sums), the products are
/// the same, and `K - sigma M` factorised in the minimum-degree order solves the same
/// systems (to rounding) with the same inertia, a shift above some eigenvalues included.
#[test]
fn sparse_factorisation_matches_the_profile_factorisation() {
    use hrg_fem::assembly::{assemble_on, dofs};
    use hrg_fem::mesh::{Density, mesh};
    use hrg_fem::skyline::{Csr, Factor};
    use hrg_fem::sparse::Patterns;
    let r = Resonator::default();
    let sh = shape(&r, &Stem::default());
    let mat = material(&r);
    let msh = mesh(&sh, &Density::for_mode(&sh, 2, 1));
    let patterns = Patterns::new();
    for m in [0u32, 1, 2] {
        let sys = assemble(&msh, m, &mat, 4);
        let d = dofs(&msh, m);
        let (k, ms) = assemble_on(
            &msh,
            &d,
            patterns.of(&msh, &d).expect("pattern"),
            m,
            &mat,
            4,
        );
        let n = sys.dofs.count;
        assert_eq!(k.order(), n);
        let mut stored = 0;
        for j in 0..n {
            for i in sys.k.first[j]..=j {
                assert_eq!(k.get(i, j), sys.k.get(i, j), "K_{i}{j}, m = {m}");
                assert_eq!(ms.get(i, j), sys.m.get(i, j), "M_{i}{j}, m = {m}");
                stored += usize::from(sys.k.get(i, j) != 0.0);
            }
        }
        assert!(k.values.iter().filter(|v| **v != 0.0).count() == stored);
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).cos()).collect();
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        k.mul(&x, &mut a);
        sys.k.mul(&x, &mut b);
        for (p, q) in a.iter().zip(&b) {
            assert_abs_diff_eq!(
                p,
                q,
                epsilon = 1e-12 * b.iter().fold(0.0f64, |s, v| s.max(v.abs()))
            );
        }
        ms.to_csr().mul(&x, &mut a);
        Csr::from_skyline(&sys.m).mul(&x, &mut b);
        assert_eq!(a, b, "the mass products, m = {m}");
        // the lowest eigenvalue of the harmonic, and shifts below and between eigenvalues
        let lambda = lowest(&sys.k, &sys.m, 3, -1e6).expect("modes").values;
        for sigma in [-1e6, 0.5 * (lambda[1] + lambda[2])] {
            let profile = sys
                .k
                .shifted(&sys.m, sigma)
                .factor_indefinite()
                .expect("regular");
            let sparse = Factor::sparse(&k, &ms, sigma).expect("regular");
            assert_eq!(sparse.negative_pivots(), profile.negative_pivots());
            assert_eq!(
                sparse.negative_pivots(),
                lambda.iter().filter(|&&l| l < sigma).count(),
                "Sylvester, m = {m}, sigma = {sigma}"
            );
            let (mut p, mut q) = (x.clone(), x.clone());
            sparse.solve(&mut p);
            profile.solve(&mut q);
            let scale = q.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for (u, v) in p.iter().zip(&q) {
                assert_abs_diff_eq!(u, v, epsilon = 1e-7 * scale);
            }
        }
        // positive definite below the spectrum: no negative pivot to report
        let below = Factor::sparse(&k, &ms, -1e6).expect("definite");
        assert_eq!(below.first_negative_pivot(), None);
    }
}

#[test]
fn default_resonator_frequencies_decrease_on_nested_meshes() {
    let r = Resonator::default();
    let sh = shape(&r, &Stem::default());
    let mat = material(&r);
    let sols: Vec<_> = [1usize, 2, 4]
        .iter()
        .map(|&l| solve(&sh, &mat, 2, l, 4).expect("solution"))
        .collect();
    for w in sols.windows(2) {
        for (a, b) in w[0]
            .harmonic_frequencies_hz
            .iter()
            .zip(&w[1].harmonic_frequencies_hz)
        {
            assert!(b < a, "{b} < {a}");
        }
    }
    let s = &sols[2];
    println!(
        "default resonator, level 4: f = {} Hz, K = {}, c = {}, MAC = {}",
        s.frequency_hz, s.precession_factor, s.split_coefficient, s.mode_mac
    );
    assert_eq!(s.wineglass_index, 0);
    assert!(s.mode_mac > 0.999);
    // the 3-D frequency is about 12 % below the inextensional model's
    let inx = inextensional(&r, &Stem::default()).expect("model");
    let ratio = inx.natural_frequency_hz / s.frequency_hz;
    assert!((1.10..1.14).contains(&ratio), "{ratio}");
}

#[test]
fn thin_limit_approaches_the_inextensional_model() {
    // As R/h grows, f, K and c of the 3-D wineglass mode tend to the inextensional model's.
    // Measured rates (level 2 meshes): 1 - f_FE/f0 ~ (h/R)^0.6 (the membrane energy of the
    // rim's bending boundary layer, ~ sqrt(h/R), which the inextensional model leaves out),
    // K ~ (h/R)^2, c ~ (h/R)^1.7.
    let ln2 = std::f64::consts::LN_2;
    let k_exact = (48.0 * ln2 - 32.0) / (60.0 * ln2 - 37.0);
    let c_exact = (12.0 * ln2 - 5.0) / (2.0 * (60.0 * ln2 - 37.0));
    // the quadrature route of the shell model's c_n against the closed form (physics brief §6)
    let c_quad = hrg_fem::analysis::rayleigh_split(2, 0.0);
    assert_abs_diff_eq!(c_quad, c_exact, epsilon = 1e-13);
    let mut dev = Vec::new();
    for rh in [20.0, 40.0, 80.0] {
        let r = Resonator {
            thickness: 0.015 / rh,
            ..Resonator::default()
        };
        let inx = inextensional(&r, &Stem::default()).expect("model");
        assert_abs_diff_eq!(inx.precession_factor, k_exact, epsilon = 1e-12);
        let s = solve(&shape(&r, &Stem::default()), &material(&r), 2, 2, 3).expect("solution");
        let d = [
            1.0 - s.frequency_hz / inx.natural_frequency_hz,
            1.0 - s.precession_factor / k_exact,
            1.0 - s.split_coefficient / c_exact,
        ];
        println!(
            "R/h = {rh}: f_FE = {:.3} Hz, f0 = {:.3} Hz; 1 - f/f0 = {:.3e}, 1 - K/K0 = {:.3e}, 1 - c/c0 = {:.3e}, MAC {:.6}",
            s.frequency_hz, inx.natural_frequency_hz, d[0], d[1], d[2], s.mode_mac
        );
        dev.push(d);
    }
    let rate = |i: usize| {
        (
            (dev[1][i] / dev[2][i]).ln() / 2f64.ln(),
            (dev[0][i] / dev[1][i]).ln() / 2f64.ln(),
        )
    };
    for (i, lo) in [(0usize, 0.5), (1, 1.8), (2, 1.5)] {
        let (r12, r01) = rate(i);
        println!("quantity {i}: observed rates {r01:.2}, {r12:.2}");
        assert!(dev.iter().all(|d| d[i] > 0.0), "FE below the model");
        assert!(r01 > lo && r12 > lo, "rate of quantity {i}: {r01}, {r12}");
    }
    assert!(dev[2][0] < 0.05 && dev[2][1] < 3e-4 && dev[2][2] < 2e-4);
}

#[test]
fn a_clamped_stem_stiffens_the_wineglass_mode() {
    // The stem (r_s = 3 mm, 5 mm inside and outside the bowl, clamped ends) holds the pole:
    // the wineglass mode is still identified, still Rayleigh-like, and stiffer than the free cap.
    let r = Resonator::default();
    let stem = Stem {
        radius: 0.003,
        inner_length: 0.005,
        outer_length: 0.005,
        ..Stem::default()
    };
    let mat = material(&r);
    let free = solve(&shape(&r, &Stem::default()), &mat, 2, 2, 3).expect("free");
    let held = solve(&shape(&r, &stem), &mat, 2, 2, 3).expect("stem");
    println!(
        "free cap f = {:.2} Hz, stem f = {:.2} Hz, MAC {:.5}",
        free.frequency_hz, held.frequency_hz, held.mode_mac
    );
    assert!(held.frequency_hz > free.frequency_hz);
    assert!(held.frequency_hz < 1.03 * free.frequency_hz);
    assert!(held.mode_mac > 0.999);
}

/// `2 pi int r dA` over the mesh, and the sign range of the Jacobian at the Gauss points.
fn volume(mesh: &Mesh) -> (f64, f64, f64) {
    let pts = hrg_fem::element::gauss_points(4);
    let (mut v, mut lo, mut hi) = (0.0, f64::INFINITY, f64::NEG_INFINITY);
    for el in &mesh.elements {
        let blk = &mesh.blocks[el.block];
        for &(xi, eta, w) in &pts {
            let sp = hrg_fem::element::sample(blk, el, xi, eta);
            v += 2.0 * PI * w * sp.det * sp.x[0];
            // signed determinant from the block map
            let (s, t) = el.parameters(xi, eta);
            let (_, xs, xt) = blk.map(s, t);
            let det = xs[0] * xt[1] - xs[1] * xt[0];
            lo = lo.min(det);
            hi = hi.max(det);
        }
    }
    (v, lo, hi)
}

#[test]
fn the_mesh_geometry_is_exact_and_not_inverted() {
    // Shell 2 pi (b^3 - a^3) / 3, inner stem pi r^2 (z_a - z_0) + cap(a), outer stem
    // pi r^2 (z_1 - z_b) - cap(b), cap(rho) = pi k^2 (3 rho - k) / 3 with k = rho - sqrt(rho^2 - r^2):
    // the blocks reproduce the arcs exactly, so the volumes agree to rounding.
    let r = Resonator::default();
    let (a, b) = (0.0145, 0.0155);
    let stem = Stem {
        radius: 0.003,
        inner_length: 0.005,
        outer_length: 0.004,
        ..Stem::default()
    };
    let cap = |rho: f64| {
        let k = rho - (rho * rho - stem.radius * stem.radius).sqrt();
        PI * k * k * (3.0 * rho - k) / 3.0
    };
    let za = (a * a - stem.radius * stem.radius).sqrt();
    let zb = (b * b - stem.radius * stem.radius).sqrt();
    let rs2 = stem.radius * stem.radius;
    let exact = 2.0 * PI * (b * b * b - a * a * a) / 3.0
        + PI * rs2 * (za - (a - stem.inner_length))
        + cap(a)
        + PI * rs2 * (b + stem.outer_length - zb)
        - cap(b);
    let sh = shape(&r, &stem);
    let m = hrg_fem::mesh::mesh(&sh, &hrg_fem::mesh::Density::for_shape(&sh, 1));
    let (v, lo, hi) = volume(&m);
    println!("stem volume {v:e} vs exact {exact:e}");
    assert_relative_eq!(v, exact, max_relative = 1e-12);
    assert!(lo * hi > 0.0, "an inverted element");
    // fillets add material (Pappus: the fillet's area times 2 pi times its centroid radius is
    // positive) and never invert an element; bigger fillets add more
    let mut prev = v;
    for rf in [0.0005, 0.001, 0.002] {
        let st = Stem {
            inner_fillet_radius: rf,
            outer_fillet_radius: rf,
            ..stem
        };
        hrg_fem::analysis::validate(&r, &st, 1e-5).expect("fits");
        let sh = shape(&r, &st);
        let m = hrg_fem::mesh::mesh(&sh, &hrg_fem::mesh::Density::for_shape(&sh, 1));
        let (vf, lo, hi) = volume(&m);
        // each fillet region lies between the corner and the fillet circle: its area is at
        // most the square r_f^2 minus the quarter circle, about 0.2146 r_f^2 (plus the sphere's
        // bulge); at least a third of that
        let bound = 2.0 * PI * (stem.radius + rf) * 2.0 * (1.0 - PI / 4.0) * rf * rf;
        println!(
            "fillets {rf}: volume added {:e} (square-minus-quarter-circle bound {bound:e})",
            vf - v
        );
        assert!(lo * hi > 0.0, "an inverted element with fillets {rf}");
        assert!(vf > prev);
        assert!(vf - v < 1.5 * bound && vf - v > 0.3 * bound);
        prev = vf;
    }
}

#[test]
fn fillets_raise_the_frequency_and_the_inner_one_more() {
    // The paper's Fig. 7(g)-(h) claims, on level-2 meshes of the study stem.
    let r = Resonator::default();
    let mat = material(&r);
    let st = hrg_fem::studies::study_stem();
    let f = |fi: f64, fo: f64| {
        let s = Stem {
            inner_fillet_radius: fi,
            outer_fillet_radius: fo,
            ..st
        };
        solve(&shape(&r, &s), &mat, 2, 2, 3)
            .expect("solution")
            .frequency_hz
    };
    let (sharp, inner, outer) = (f(0.0, 0.0), f(0.001, 0.0), f(0.0, 0.001));
    println!(
        "sharp {sharp:.2} Hz, inner fillet 1 mm {inner:.2} Hz, outer fillet 1 mm {outer:.2} Hz"
    );
    assert!(inner > sharp && outer > sharp);
    assert!(inner - sharp > 2.0 * (outer - sharp));
}

/// The level-1 mesh of a stemmed, filleted default resonator (curved, graded, on and off the
/// axis) and its material.
fn filleted_stem_mesh() -> (Mesh, Material) {
    let r = Resonator::default();
    let stem = Stem {
        radius: 0.003,
        inner_length: 0.004,
        outer_length: 0.002,
        inner_fillet_radius: 0.001,
        outer_fillet_radius: 0.0005,
    };
    let sh = shape(&r, &stem);
    let msh = hrg_fem::mesh::mesh(&sh, &hrg_fem::mesh::Density::for_shape(&sh, 1));
    (msh, material(&r))
}

#[test]
fn node_pair_element_matrices_equal_the_textbook_strain_matrix_product() {
    // matrices_into (moments S^xy by node pairs) against matrices (the full 6 x 27 strain
    // matrix B, K = sum B^T D B r |J| w): every element of a stemmed, filleted mesh (curved,
    // graded, on and off the axis), harmonics 0 to 3.
    use hrg_fem::element::{ShapeTable, gauss_points, matrices, matrices_into};
    let (msh, mat) = filleted_stem_mesh();
    let (pts, table) = (gauss_points(4), ShapeTable::new(4));
    let (mut ke, mut me) = ([0.0; 729], [0.0; 81]);
    let mut worst: f64 = 0.0;
    for n in 0..4 {
        for el in &msh.elements {
            let blk = &msh.blocks[el.block];
            let (k0, m0) = matrices(blk, el, n, &mat, &pts);
            matrices_into(blk, el, n, &mat, &table, &mut ke, &mut me);
            let kmax = k0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let mmax = m0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for i in 0..27 {
                for j in 0..27 {
                    worst = worst.max((ke[i * 27 + j] - k0[i * 27 + j]).abs() / kmax);
                    let m = if i % 3 == j % 3 {
                        me[(i / 3) * 9 + j / 3]
                    } else {
                        0.0
                    };
                    worst = worst.max((m - m0[i * 27 + j]).abs() / mmax);
                }
            }
        }
    }
    println!("largest difference {worst:.1e} (relative to the largest entry)");
    assert!(worst < 1e-13, "{worst}");
}

#[test]
fn sparse_mass_product_equals_the_profile_product() {
    use hrg_fem::mesh::{Density, mesh};
    use hrg_fem::skyline::Csr;
    let r = Resonator::default();
    let sh = shape(&r, &Stem::default());
    let sys = assemble(&mesh(&sh, &Density::for_shape(&sh, 1)), 2, &material(&r), 4);
    let csr = Csr::from_skyline(&sys.m);
    // the mass couples equal components of neighbouring nodes only: both triangles of its
    // non-zeros take fewer entries than the upper profile
    println!(
        "mass: {} non-zeros, profile {}",
        csr.values.len(),
        sys.m.values.len()
    );
    assert!(csr.values.len() < sys.m.values.len());
    let x: Vec<f64> = (0..sys.m.n).map(|i| (i as f64 * 0.37).cos()).collect();
    let (mut y0, mut y1) = (vec![0.0; sys.m.n], vec![0.0; sys.m.n]);
    sys.m.mul(&x, &mut y0);
    csr.mul(&x, &mut y1);
    let scale = y0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for (a, b) in y0.iter().zip(&y1) {
        assert_abs_diff_eq!(a, b, epsilon = 1e-14 * scale);
    }
}

#[test]
fn eigenvalues_on_the_gap_bound_equal_the_fully_converged_ones() {
    // lowest_factored with one vector wanted stops the other modes on Parlett's gap bound: their
    // eigenvalues must still agree with the all-vectors run to about 1e-12.
    use hrg_fem::eigen::lowest_factored;
    use hrg_fem::mesh::{Density, mesh};
    use hrg_fem::skyline::Csr;
    let r = Resonator::default();
    let sh = shape(&r, &Stem::default());
    let mat = material(&r);
    let sys = assemble(&mesh(&sh, &Density::for_shape(&sh, 2)), 2, &mat, 4);
    let sigma = -0.5 * hrg_fem::solution::reference_omega2(&sh, &mat);
    let f = sys
        .k
        .clone()
        .shift(&sys.m, sigma)
        .factor()
        .expect("positive definite");
    let m = Csr::from_skyline(&sys.m);
    let loose = lowest_factored(&f, &m, 3, 1, sigma).expect("eigenpairs");
    let strict = lowest_factored(&f, &m, 3, 3, sigma).expect("eigenpairs");
    println!(
        "steps {} (one vector) and {} (three); {:?}",
        loose.steps, strict.steps, loose.values
    );
    assert!(loose.steps <= strict.steps);
    for (a, b) in loose.values.iter().zip(&strict.values) {
        assert_relative_eq!(a, b, max_relative = 1e-11);
    }
    let d: f64 = loose.vectors[0]
        .iter()
        .zip(&strict.vectors[0])
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let s = strict.vectors[0].iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(d < 1e-9 * s, "{d} {s}");
}

#[test]
fn resumed_lanczos_gives_the_frequencies_of_a_fresh_run() {
    // solve = the wineglass mode first, the other modes by resuming the same Lanczos process;
    // against a fresh run for all modes with every vector converged (eigen::lowest).
    use hrg_fem::mesh::{Density, mesh};
    use hrg_fem::solution::{reference_omega2, solve_deferred};
    let r = Resonator::default();
    let sh = shape(&r, &Stem::default());
    let mat = material(&r);
    let (mut sol, pending) = solve_deferred(&sh, &mat, 2, 2, 4).expect("solution");
    assert_eq!(sol.harmonic_frequencies_hz.len(), 1);
    let steps = sol.lanczos_steps;
    pending.finish(&mut sol).expect("more modes");
    assert_eq!(sol.harmonic_frequencies_hz.len(), 4);
    assert!(sol.lanczos_steps > steps);
    let sys = assemble(&mesh(&sh, &Density::for_shape(&sh, 2)), 2, &mat, 4);
    let fresh = lowest(&sys.k, &sys.m, 4, -0.5 * reference_omega2(&sh, &mat)).expect("eigen");
    for (i, (f, l)) in sol
        .harmonic_frequencies_hz
        .iter()
        .zip(&fresh.values)
        .enumerate()
    {
        let g = l.sqrt() / (2.0 * PI);
        // the wineglass frequency is its strain-energy Rayleigh quotient, which differs from
        // the Lanczos eigenvalue by the rounding of K (about 1e-10 relative here)
        let tol = if i == sol.wineglass_index {
            1e-8
        } else {
            1e-11
        };
        assert_relative_eq!(*f, g, max_relative = tol);
    }
    println!(
        "steps: {steps} for the wineglass mode, {} for four modes ({} fresh)",
        sol.lanczos_steps, fresh.steps
    );
}

#[test]
fn grading_toward_two_ends_has_no_slope_jump() {
    // start 3, end 1.5: the two parts meet at u* = 3/4.5 with equal slopes, so neighbouring
    // element lengths differ by O(1/N) only (with the split at 1/2 they jumped by 3/1.5 = 2)
    for n in [21usize, 63, 189] {
        let b = breaks(n, 3.0, 1.5);
        // around the split (away from the graded ends, where u^3 makes the ratios large)
        let worst = b
            .windows(3)
            .enumerate()
            .filter(|(i, _)| (0.4..0.9).contains(&(*i as f64 / n as f64)))
            .map(|(_, w)| ((w[2] - w[1]) / (w[1] - w[0])).ln().abs())
            .fold(0.0, f64::max);
        println!("N = {n}: largest log ratio of neighbouring lengths {worst:.3}");
        assert!(worst < 6.0 / n as f64, "{worst}");
    }
    // equal exponents: the split stays at 1/2 (the closed cap's thickness grading)
    let b = breaks(8, 1.5, 1.5);
    assert_eq!(b[4], 0.5);
}

#[test]
fn a_clamped_cut_converges_at_a_steady_order() {
    // 20-degree clamped cut, levels 2..5 (odd and even meridian counts): the observed orders of
    // successive triples stay near 4 (with the slope jump they alternated 4.2, 2.6).
    let r = Resonator {
        pole_angle_deg: 20.0,
        ..Resonator::default()
    };
    let sh = shape(&r, &Stem::default());
    let mat = material(&r);
    let levels = [2usize, 3, 4, 5];
    let f: Vec<f64> = levels
        .iter()
        .map(|&l| solve(&sh, &mat, 2, l, 1).expect("solution").frequency_hz)
        .collect();
    for i in 0..2 {
        let x = richardson(&levels[i..i + 3], &f[i..i + 3]);
        let p = x.order.expect("an observed order");
        println!(
            "levels {:?}: f* = {:.5} Hz, order {p:.2}",
            &levels[i..i + 3],
            x.value
        );
        assert!((3.5..4.3).contains(&p), "{p}");
        // the independent SciPy value (graded meshes to 199 680 unknowns): 5946.77568 Hz
        assert_abs_diff_eq!(x.value, 5946.77568, epsilon = 1e-5 * 5946.8);
    }
}

#[test]
fn the_strain_energy_quotient_is_the_rayleigh_quotient_of_the_assembled_matrices() {
    // E / A of modal::strain_energy and modal::integrals against x^T K x / x^T M x with the
    // assembled profile matrices, for a stemmed, filleted mesh (curved, graded, on and off
    // the axis) and harmonics 1 to 3: the same integrals, summed in another order
    use hrg_fem::modal::{integrals, strain_energy};
    let (msh, mat) = filleted_stem_mesh();
    for n in 1..4 {
        let sys = assemble(&msh, n, &mat, 4);
        let x: Vec<f64> = (0..sys.dofs.count)
            .map(|i| (0.37 * i as f64).sin() + 0.5)
            .collect();
        let (mut kx, mut mx) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        sys.k.mul(&x, &mut kx);
        sys.m.mul(&x, &mut mx);
        let xkx: f64 = x.iter().zip(&kx).map(|(a, b)| a * b).sum();
        let xmx: f64 = x.iter().zip(&mx).map(|(a, b)| a * b).sum();
        let e = strain_energy(&msh, &sys.dofs, &x, &mat, n, 4);
        let a = integrals(&msh, &sys.dofs, &x, &mat, 4).a;
        println!("n = {n}: E = {e:e} (x^T K x = {xkx:e}), A = {a:e} (x^T M x = {xmx:e})");
        assert_relative_eq!(e, xkx, max_relative = 1e-11);
        assert_relative_eq!(a, xmx, max_relative = 1e-12);
    }
}

#[test]
fn the_rayleigh_quotient_of_a_thin_shell_is_free_of_the_rounding_of_k() {
    // R/h = 1000 on levels 1 and 2: the Lanczos eigenvalue moves with the shift (the rounding
    // of the factorisation of K - sigma M, about eps |x|^T |K| |x|, is 1e-5 to 1e-4 of the
    // bending eigenvalue), the strain-energy quotient of the same vectors does not, and it
    // decreases under refinement as a conforming FE must
    use hrg_fem::eigen::lowest_factored;
    use hrg_fem::mesh::{Density, mesh};
    use hrg_fem::modal::{integrals, strain_energy};
    use hrg_fem::skyline::Csr;
    let r = Resonator {
        thickness: 0.015 / 1000.0,
        ..Resonator::default()
    };
    let sh = shape(&r, &Stem::default());
    let mat = material(&r);
    let w2 = hrg_fem::solution::reference_omega2(&sh, &mat);
    let mut quotients = Vec::new();
    for level in [1, 2] {
        let msh = mesh(&sh, &Density::for_shape(&sh, level));
        let sys = assemble(&msh, 2, &mat, 4);
        let m = Csr::from_skyline(&sys.m);
        let (mut lanczos, mut rq) = (Vec::new(), Vec::new());
        for s in [0.05, 0.5, 5.0] {
            let f = sys.k.shifted(&sys.m, -s * w2).factor().expect("definite");
            let eig = lowest_factored(&f, &m, 1, 1, -s * w2).expect("eigenpair");
            let x = &eig.vectors[0];
            let e = strain_energy(&msh, &sys.dofs, x, &mat, 2, 4);
            let a = integrals(&msh, &sys.dofs, x, &mat, 4).a;
            lanczos.push(eig.values[0]);
            rq.push(e / a);
        }
        let spread = |v: &[f64]| {
            let (lo, hi) = v
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                });
            (hi - lo) / lo
        };
        println!(
            "level {level}: Lanczos spread {:.1e}, quotient spread {:.1e}, quotient {:.10e}",
            spread(&lanczos),
            spread(&rq),
            rq[0]
        );
        assert!(spread(&lanczos) > 1e-6, "{lanczos:?}");
        assert!(spread(&rq) < 1e-9, "{rq:?}");
        quotients.push(rq[0]);
    }
    assert!(quotients[1] < quotients[0]);
}

#[test]
fn lanczos_reports_pairs_unconverged_at_its_step_limit() {
    // K = diag(1 + 1e-9 i), M = I, 400 unknowns: ten pairs in a cluster of relative width
    // 4e-7 cannot be resolved in the 80 steps allowed; the error says how far it got instead
    // of returning unconverged pairs
    use hrg_fem::eigen::{Lanczos, max_steps};
    use hrg_fem::skyline::{Csr, Skyline};
    let n = 400;
    let mut k = Skyline::zeros((0..n).collect());
    let mut m = Skyline::zeros((0..n).collect());
    for i in 0..n {
        k.add(i, i, 1.0 + 1e-9 * i as f64);
        m.add(i, i, 1.0);
    }
    let sigma = -1.0;
    let f = k.shift(&m, sigma).factor().expect("definite");
    let mass = Csr::from_skyline(&m);
    let err = Lanczos::new(&mass)
        .run(&f, &mass, 10, 10, sigma)
        .expect_err("not converged");
    println!("{err}");
    match err {
        hrg_fem::FemError::LanczosNotConverged {
            steps,
            wanted,
            converged,
        } => {
            assert_eq!(steps, max_steps(n, 10));
            assert_eq!(wanted, 10);
            assert!(converged < 10);
        }
        e => panic!("{e}"),
    }
}

#[test]
fn the_sturm_count_equals_the_modes_below_the_shift() {
    // the negative pivots of K - mu M against the eigenvalues of the same mesh (n = 2, the
    // default resonator, level 2): 0 below the lowest, then one more past each
    use hrg_fem::mesh::{Density, mesh};
    use hrg_fem::solution::{reference_omega2, sturm_count};
    let r = Resonator::default();
    let sh = shape(&r, &Stem::default());
    let mat = material(&r);
    let msh = mesh(&sh, &Density::for_shape(&sh, 2));
    let sys = assemble(&msh, 2, &mat, 4);
    let eig = lowest(&sys.k, &sys.m, 4, -0.5 * reference_omega2(&sh, &mat)).expect("eigen");
    let v = &eig.values;
    assert_eq!(sturm_count(&msh, 2, &mat, 0.5 * v[0]).expect("count"), 0);
    for i in 0..3 {
        let mu = 0.5 * (v[i] + v[i + 1]);
        assert_eq!(sturm_count(&msh, 2, &mat, mu).expect("count"), i + 1);
    }
}
