//! The checks of thickness and Young's-modulus harmonics ([`crate::mapped`]) against
//! independent routes (tests only): a uniform thickness change against the axisymmetric solid
//! of that thickness, uniform Young's modulus against the exact scaling, the first-order split
//! of a `2n`-th Young's-modulus harmonic against the strain-energy integrals of the mode, equal
//! harmonics of `E` and `rho`, and the symmetry that forbids a split.
//!
//! Derivations checked here (module doc of [`crate::mapped`] for the couplings):
//!
//! - `k = 0`: `E -> E (1 + eps)` multiplies `K`, so `f -> f sqrt(1 + eps)` exactly; the same
//!   `eps` on `E` and `rho` everywhere leaves `f` exactly unchanged. A uniform thickness change
//!   `eta_0` maps the shell onto the concentric one of inner radius `a`, thickness
//!   `h (1 + eta_0)`: the same element maps, so the same discrete eigenvalue.
//! - `E(phi) = E_0 [1 + eps cos 2n phi]` on a region, first order: the cos-family mode's strain
//!   energy density is `e_A cos^2 n phi + e_B sin^2 n phi` (`e_A` from the strains
//!   `eps_r, eps_z, eps_phi, gam_rz`, `e_B` from `gam_rphi, gam_zphi`; isotropic `D` does not
//!   couple the two groups), so with `E_A, E_B` their integrals over the region and `E` the
//!   mode's whole strain energy, `lambda_cos = lambda_0 (1 + eps c_E)`, `lambda_sin =
//!   lambda_0 (1 - eps c_E)`, `c_E = (E_A - E_B) / (2 E)`, and the split is `f_0 eps |c_E|`
//!   with the low mode on the stiffness minimum when `E_A > E_B` (axis `90°/n` off the
//!   maximum): the opposite axis of a density harmonic, whose heavier family is low.
//! - The same harmonic on `E` and `rho` (same `eps`, phase, region): `lambda_cos = lambda_0
//!   (1 + eps (c_E - c_rho))`, `c_rho = (T_A - T_B) / (2 T)` (`T_A` from `U^2 + W^2`, `T_B`
//!   from `V^2`): the split does NOT vanish at first order unless the mode's strain energy and
//!   kinetic energy have the same share of their `2n`-th harmonic. A varying weight `w(phi)` on
//!   both is not a rescaling: the field equation becomes `w (div sigma + lambda rho u) +
//!   sigma grad w = 0`, and the last term is not zero (for a ring, `c_E = 1/2` and `c_rho =
//!   (n^2 - 1) / (2 (n^2 + 1))`: the split `f_0 eps / (n^2 + 1)`). Only `k = 0` is exact.

use crate::coupled::{Coupled, Region, harmonic_set};
use crate::mapped::{Harmonic, MappedImperfections};
use crate::pair::{PairSolution, solve, wineglass};
use hrg_fem::Material;
use hrg_fem::element::{gauss_points, hooke, sample};
use hrg_fem::mesh::{Density, Shape, mesh};
use hrg_fem::modal::strains;
use hrg_fem::solution::reference_omega2;
use std::f64::consts::PI;

use crate::checks::shell;

fn h(k: u32, amplitude: f64, phase_deg: f64) -> Harmonic {
    Harmonic {
        order: k,
        amplitude,
        phase_deg,
    }
}

fn sigma(shape: &Shape, mat: &Material) -> f64 {
    -0.5 * reference_omega2(shape, mat)
}

struct Case<'a> {
    shape: Shape,
    level: usize,
    max_m: u32,
    density: &'a [Harmonic],
    region: Region,
    mapped: MappedImperfections,
}

fn coupled(c: &Case) -> Coupled {
    let (_, mat) = shell();
    let orders: Vec<u32> = c
        .density
        .iter()
        .map(|h| h.order)
        .chain(c.mapped.orders())
        .collect();
    let msh = mesh(&c.shape, &Density::for_mode(&c.shape, 2, c.level));
    Coupled::new(
        msh,
        &mat,
        &harmonic_set(2, &orders, c.max_m),
        c.density,
        c.region,
    )
    .expect("a system")
    .with_mapped(&c.mapped, &c.shape, c.density, c.region)
}

fn pair(c: &Case) -> PairSolution {
    let (_, mat) = shell();
    solve(&coupled(c), 2, sigma(&c.shape, &mat)).expect("a pair")
}

fn case(mapped: MappedImperfections, max_m: u32) -> Case<'static> {
    Case {
        shape: shell().0,
        level: 1,
        max_m,
        density: &[],
        region: Region::Shell,
        mapped,
    }
}

/// `eta_0 = 0.1`: the mapped shell has the frequency of the concentric shell of inner radius
/// `R - h/2` and thickness `1.1 h` on the same element layout (an independent route: the
/// element maps of `hrg-fem` on the new shape, no map, no `Delta K`).
#[test]
fn uniform_thickness_is_the_thicker_shell() {
    let (shape, mat) = shell();
    let eta = 0.1;
    let p = pair(&case(
        MappedImperfections {
            thickness: vec![h(0, eta, 0.0)],
            ..Default::default()
        },
        2,
    ));
    let thick = Shape {
        radius: shape.radius + 0.5 * eta * shape.thickness,
        thickness: shape.thickness * (1.0 + eta),
        ..shape
    };
    // the layout of the original shape's density (element counts), on the new shape
    let msh = mesh(&thick, &Density::for_mode(&shape, 2, 1));
    let c = Coupled::new(msh, &mat, &[2], &[], Region::Shell).expect("a system");
    let (l, _) = wineglass(&c, 2, sigma(&shape, &mat)).expect("mode");
    let f = l.sqrt() / (2.0 * PI);
    for fi in p.frequencies_hz {
        assert!((fi - f).abs() < 1e-9 * f, "{fi} vs {f}");
    }
    // and the thicker shell is stiffer (the check is not vacuous)
    assert!(f > 1.05 * p.unperturbed_hz);
}

/// `E (1 + eps)` everywhere: `f sqrt(1 + eps)`; with the same `eps` on the density: `f`.
#[test]
fn uniform_youngs_modulus_scales_the_frequency() {
    let eps = 0.1;
    let e = MappedImperfections {
        youngs_modulus: vec![h(0, eps, 0.0)],
        youngs_region: Some(Region::Solid),
        ..Default::default()
    };
    let p = pair(&case(e.clone(), 2));
    let want = p.unperturbed_hz * (1.0 + eps).sqrt();
    for fi in p.frequencies_hz {
        assert!((fi - want).abs() < 1e-11 * want, "{fi} vs {want}");
    }
    let both = Case {
        density: &[h(0, eps, 0.0)],
        region: Region::Solid,
        ..case(e, 2)
    };
    let p = pair(&both);
    for fi in p.frequencies_hz {
        assert!((fi - p.unperturbed_hz).abs() < 1e-11 * fi, "{fi}");
    }
}

/// The strain-energy integrals `E_A, E_B` of the mode over the shell block and `E` over the
/// solid, and the kinetic ones `T_A, T_B, T` (module doc), from the strains of `hrg-fem`'s
/// element at the Gauss points: the independent route of the first order.
fn energy_split(c: &Coupled, x: &[f64], region: Region) -> (f64, f64) {
    let (_, mat) = shell();
    let (lam, mu) = mat.lame();
    let dofs = c.dofs(
        c.find(crate::fourier::Block {
            m: 2,
            family: crate::fourier::Family::Cos,
        })
        .unwrap(),
    );
    let (mut ea, mut eb, mut e, mut ta, mut tb, mut t) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for el in &c.mesh.elements {
        let vals: Vec<[f64; 3]> = el.nodes.iter().map(|&k| dofs.nodal(x, k)).collect();
        let inside = region == Region::Solid || el.block == 0;
        for &(xi, eta, w) in &gauss_points(4) {
            let sp = sample(&c.mesh.blocks[el.block], el, xi, eta);
            let dv = w * sp.det * sp.x[0];
            let eps = strains(&sp, &vals, 2.0);
            let s = hooke(&eps, lam, mu);
            let a: f64 = (0..4).map(|i| eps[i] * s[i]).sum::<f64>() * dv;
            let b: f64 = (4..6).map(|i| eps[i] * s[i]).sum::<f64>() * dv;
            let mut u = [0.0; 3];
            for (k, v) in vals.iter().enumerate() {
                for i in 0..3 {
                    u[i] += sp.n[k] * v[i];
                }
            }
            let (ka, kb) = (
                mat.density * (u[0] * u[0] + u[2] * u[2]) * dv,
                mat.density * u[1] * u[1] * dv,
            );
            e += a + b;
            t += ka + kb;
            if inside {
                ea += a;
                eb += b;
                ta += ka;
                tb += kb;
            }
        }
    }
    ((ea - eb) / (2.0 * e), (ta - tb) / (2.0 * t))
}

/// A `2n`-th Young's-modulus harmonic: the first-order split is `f_0 eps |c_E|` with `c_E` from
/// the strain energies of the mode (module doc), the exact split agrees with it to `O(eps)`,
/// and the low mode sits on the stiffness minimum, `45°` off the maximum: the opposite axis of
/// the density harmonic of the same phase (on its maximum).
#[test]
fn youngs_modulus_harmonic_splits_by_the_strain_energy() {
    let (shape, mat) = shell();
    let eps = 1e-3;
    let c = case(
        MappedImperfections {
            youngs_modulus: vec![h(4, eps, 0.0)],
            ..Default::default()
        },
        6,
    );
    let sys = coupled(&c);
    let (_, mode) = wineglass(&sys, 2, sigma(&shape, &mat)).expect("mode");
    let (c_e, _) = energy_split(&sys, &mode, Region::Shell);
    let p = solve(&sys, 2, sigma(&shape, &mat)).expect("pair");
    let want = p.unperturbed_hz * eps * c_e.abs();
    assert!(
        (p.first_order_split_hz - want).abs() < 1e-8 * want,
        "{} vs {want}",
        p.first_order_split_hz
    );
    assert!(
        (p.split_hz - want).abs() < 10.0 * eps * want,
        "{} vs {want}",
        p.split_hz
    );
    assert!(c_e > 0.0, "bending in the normal strains dominates: {c_e}");
    assert!((p.low_axis_deg - 45.0).abs() < 1e-6, "{}", p.low_axis_deg);
    let d = pair(&Case {
        density: &[h(4, eps, 0.0)],
        mapped: Default::default(),
        ..c
    });
    assert!(
        d.low_axis_deg.min(90.0 - d.low_axis_deg) < 1e-6,
        "{}",
        d.low_axis_deg
    );
}

/// Equal `2n`-th harmonics of `E` and `rho` on the whole solid: the first-order split is
/// `f_0 eps |c_E - c_rho|` (module doc), not zero: a common weight is not a rescaling.
#[test]
fn equal_youngs_and_density_harmonics_still_split() {
    let (shape, mat) = shell();
    let eps = 1e-3;
    let dens = [h(4, eps, 0.0)];
    let c = Case {
        density: &dens,
        region: Region::Solid,
        ..case(
            MappedImperfections {
                youngs_modulus: vec![h(4, eps, 0.0)],
                youngs_region: Some(Region::Solid),
                ..Default::default()
            },
            6,
        )
    };
    let sys = coupled(&c);
    let (_, mode) = wineglass(&sys, 2, sigma(&shape, &mat)).expect("mode");
    let (c_e, c_rho) = energy_split(&sys, &mode, Region::Solid);
    let p = solve(&sys, 2, sigma(&shape, &mat)).expect("pair");
    let want = p.unperturbed_hz * eps * (c_e - c_rho).abs();
    assert!(
        (p.first_order_split_hz - want).abs() < 1e-8 * want,
        "{} vs {want}",
        p.first_order_split_hz
    );
    assert!((p.split_hz - want).abs() < 10.0 * eps * want);
    // the split is a real fraction of either alone
    assert!(
        want > 0.05 * p.unperturbed_hz * eps * c_rho.abs(),
        "{c_e} {c_rho}"
    );
}

/// A 3rd thickness harmonic cannot split mode 2 (3 does not divide 4): the split stays at
/// round-off, while the frequencies move at second order.
#[test]
fn third_thickness_harmonic_does_not_split() {
    let p = pair(&case(
        MappedImperfections {
            thickness: vec![h(3, 0.05, 17.0)],
            ..Default::default()
        },
        8,
    ));
    assert!(
        p.split_hz.abs() < 1e-9 * p.frequencies_hz[0],
        "{}",
        p.split_hz
    );
    assert!((p.frequencies_hz[0] - p.unperturbed_hz).abs() > 1e-6 * p.unperturbed_hz);
}

/// The first-order split of a `2n`-th thickness harmonic (the form: inner surface
/// fixed, `sin^k theta`) against Hadamard's boundary-variation formula, an independent route
/// (a surface integral of the unperturbed mode, no map): moving the traction-free outer
/// surface by `V_n = h eta sin^k theta cos 2n phi` changes `K` by `int_Gamma eps:D:eps V_n dS`
/// and `M` by `int_Gamma rho |u|^2 V_n dS`, so with the cos-family mode's surface densities
/// `e_A cos^2 + e_B sin^2` and `t_A cos^2 + t_B sin^2` (module doc),
/// `kappa_c = (h eta pi/2) int sin^k (e_A - e_B) r b dtheta / (lambda_0 M)` and
/// `mu_c = (h eta pi/2) int sin^k rho (t_A - t_B) r b dtheta / M`. Only the sum of the two
/// parts is invariant: the map also stretches the wall inside (its `J` and `A^{-1}` change
/// both forms there by terms that cancel through the eigen-equation), so the mapped route's
/// mass and stiffness parts ([`crate::first_order`]) are not Hadamard's, while the split is
/// (`2.5816` Hz both, to `2e-5`, at level 4; the surface strains of the FE mode converge more
/// slowly than the volume integrals, hence the tolerance `1e-3`).
#[test]
fn thickness_first_order_is_hadamards_boundary_variation() {
    let (shape, mat) = shell();
    let eta = 1e-3;
    let c = Case {
        level: 4,
        ..case(
            MappedImperfections {
                thickness: vec![h(4, eta, 0.0)],
                ..Default::default()
            },
            6,
        )
    };
    let sys = coupled(&c);
    let parts = crate::first_order::split_parts(&sys, 2, sigma(&shape, &mat)).expect("parts");
    let (lambda0, mode) = wineglass(&sys, 2, sigma(&shape, &mat)).expect("mode");
    let bc = sys
        .find(crate::fourier::Block {
            m: 2,
            family: crate::fourier::Family::Cos,
        })
        .unwrap();
    let dofs = sys.dofs(bc);
    let (lam, mu) = mat.lame();
    let b = shape.radius + 0.5 * shape.thickness;
    let blk = &sys.mesh.blocks[0];
    let rule = hrg_quadrature::GaussLegendre::new()
        .rule(6)
        .unwrap()
        .to_vec();
    let (mut de, mut dt) = (0.0, 0.0);
    for w in blk.s_breaks.windows(2) {
        for &(x, wx) in &rule {
            let s = w[0] + 0.5 * (x + 1.0) * (w[1] - w[0]);
            let ds = 0.5 * (w[1] - w[0]) * wx;
            let (e, xi, et) = sys.mesh.locate(0, s, 1.0);
            let el = &sys.mesh.elements[e];
            let sp = sample(blk, el, xi, et);
            let vals: Vec<[f64; 3]> = el.nodes.iter().map(|&k| dofs.nodal(&mode, k)).collect();
            let eps = strains(&sp, &vals, 2.0);
            let sig = hooke(&eps, lam, mu);
            let ea: f64 = (0..4).map(|i| eps[i] * sig[i]).sum();
            let eb: f64 = (4..6).map(|i| eps[i] * sig[i]).sum();
            let mut u = [0.0; 3];
            for (k, v) in vals.iter().enumerate() {
                for i in 0..3 {
                    u[i] += sp.n[k] * v[i];
                }
            }
            let theta = sp.x[0].atan2(sp.x[1]);
            let dtheta = ds * (std::f64::consts::FRAC_PI_2 - shape.pole_angle);
            let weight = theta.sin().powi(4) * sp.x[0] * b * dtheta;
            de += weight * (ea - eb);
            dt += weight * mat.density * (u[0] * u[0] + u[2] * u[2] - u[1] * u[1]);
        }
    }
    // M = pi int rho |u|^2 r dr dz = pi for the M_n-unit mode
    let scale = shape.thickness * eta * 0.5 * PI / PI;
    let (kappa_c, mu_c) = (scale * de / lambda0, scale * dt);
    let f0 = parts.unperturbed_hz;
    let (mass, stiffness) = (f0 * mu_c, -f0 * kappa_c);
    eprintln!(
        "Hadamard: mass {mass:.6e} stiffness {stiffness:.6e}; mapped: mass {:.6e} stiffness {:.6e}",
        parts.mass_hz, parts.stiffness_hz
    );
    let (hadamard, mapped) = (mass + stiffness, parts.mass_hz + parts.stiffness_hz);
    assert!(
        (hadamard - mapped).abs() < 1e-3 * mapped,
        "{hadamard} vs {mapped}"
    );
    // both parts matter: the check is not of the mass alone
    assert!(stiffness.abs() > 0.1 * mapped && (mass - mapped).abs() > 0.1 * mapped);
}
