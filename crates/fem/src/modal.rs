//! Integrals of a mode over the solid, with the element shape functions.
//!
//! Definition. For a mode `(U, V, W)(r, z)` of harmonic `n >= 1` (cos-set), with
//! `dV' = r dr dz` over the meridian section:
//! - `A = int rho (U^2 + V^2 + W^2) dV'` (so `int rho |u|^2 dV = pi A`),
//! - `G = int rho U V dV'` (the Coriolis coupling, [`crate::gyroscopic`]),
//! - `B = int rho (U^2 + W^2 - V^2) dV'` (the `2n`-th density harmonic, [`crate::split`]).
//!
//! The modal mass, normalised as the shell model (rim meridional amplitude 1, so that `p, q`
//! are in metres), is `m = pi A / u_rim^2` with `u_rim` the meridional displacement at the
//! mid-surface of the rim, `(r, z) = (R, 0)`.
//!
//! The wineglass eigenvalue is the Rayleigh quotient `lambda = E / A` of the mode, with the
//! strain energy (twice) `E = int eps^T D eps dV'` evaluated from the strains of the element
//! ([`crate::element`]) at the Gauss points ([`strain_energy`]). This is `x^T K x / x^T M x` of
//! the assembled matrices in exact arithmetic; in floating point it is far more accurate for a
//! thin shell: the stiffness entries are of the order of the stiffest (through-thickness)
//! strains of the smallest elements, so the rounding of `K` and of its factorisation moves the
//! Lanczos eigenvalue by about `eps |x|^T |K| |x|`, which for `R/h = 1000` is `1e-4` of the
//! bending eigenvalue; the quotient of the strain energy rounds only the strains, and is
//! stationary at the eigenvector, so the eigenvector's own error enters squared.
//!
//! Requirements. The mode is given as the global vector of [`crate::assembly::Dofs`].
//!
//! Reference. Shell model's `m = pi rho h R^2 I_m`: paper §3, `hrg_model::coefficients`.

use crate::assembly::Dofs;
use crate::element::{Material, Sample, gauss_points, hooke, sample};
use crate::mesh::Mesh;

/// The integrals `A`, `G`, `B` of the module doc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeIntegrals {
    /// `A`.
    pub a: f64,
    /// `G`.
    pub g: f64,
    /// `B`.
    pub b: f64,
}

/// Computes `A, G, B` of a mode with the `q x q` Gauss rule.
pub fn integrals(mesh: &Mesh, dofs: &Dofs, x: &[f64], mat: &Material, q: usize) -> ModeIntegrals {
    let pts = gauss_points(q);
    let mut out = ModeIntegrals {
        a: 0.0,
        g: 0.0,
        b: 0.0,
    };
    for el in &mesh.elements {
        let vals: [[f64; 3]; 9] = el.nodes.map(|k| dofs.nodal(x, k));
        for &(xi, eta, w) in &pts {
            let sp = sample(&mesh.blocks[el.block], el, xi, eta);
            let mut u = [0.0; 3];
            for (k, v) in vals.iter().enumerate() {
                for c in 0..3 {
                    u[c] += sp.n[k] * v[c];
                }
            }
            let dv = mat.density * w * sp.det * sp.x[0];
            out.a += (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * dv;
            out.g += u[0] * u[1] * dv;
            out.b += (u[0] * u[0] + u[2] * u[2] - u[1] * u[1]) * dv;
        }
    }
    out
}

/// The six engineering strains `(eps_r, eps_z, eps_phi, gam_rz, gam_rphi, gam_zphi)` of a mode
/// of harmonic `n` at one point of an element ([`crate::element`] module doc), from the
/// nodal values `vals` of the element.
pub fn strains(sp: &Sample, vals: &[[f64; 3]], nf: f64) -> [f64; 6] {
    let r = sp.x[0];
    let (mut u, mut ur, mut uz) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    for (k, v) in vals.iter().enumerate() {
        for c in 0..3 {
            u[c] += sp.n[k] * v[c];
            ur[c] += sp.dr[k] * v[c];
            uz[c] += sp.dz[k] * v[c];
        }
    }
    [
        ur[0],
        uz[2],
        (u[0] + nf * u[1]) / r,
        uz[0] + ur[2],
        ur[1] - (u[1] + nf * u[0]) / r,
        uz[1] - nf * u[2] / r,
    ]
}

/// Twice the strain energy per radian-pair, `E = int eps^T D eps r dr dz` (the `phi`-factor
/// `pi` left out, as in the stiffness), of a mode of harmonic `n`, from the strains of
/// [`crate::element`] at the points of the `q x q` Gauss rule: `x^T K x` computed without
/// `K` (module doc).
pub fn strain_energy(mesh: &Mesh, dofs: &Dofs, x: &[f64], mat: &Material, n: u32, q: usize) -> f64 {
    let (lam, mu) = mat.lame();
    let pts = gauss_points(q);
    let mut e = 0.0;
    for el in &mesh.elements {
        let vals: [[f64; 3]; 9] = el.nodes.map(|k| dofs.nodal(x, k));
        for &(xi, eta, w) in &pts {
            let sp = sample(&mesh.blocks[el.block], el, xi, eta);
            let eps = strains(&sp, &vals, n as f64);
            let sig = hooke(&eps, lam, mu);
            let work: f64 = eps.iter().zip(&sig).map(|(a, b)| a * b).sum();
            e += w * sp.det * sp.x[0] * work;
        }
    }
    e
}

/// The internal force `K x = int B^T D eps r dr dz` of a mode, from its strains and stresses
/// at the points of the `q x q` Gauss rule, without `K`: each entry rounds only the stresses
/// of its elements, not the entries of the assembled stiffness (module doc), so the residual
/// `K x - lambda M x` of a computed mode is accurate enough to refine it
/// ([`crate::solution::solve_deferred`]).
pub fn internal_force(
    mesh: &Mesh,
    dofs: &Dofs,
    x: &[f64],
    mat: &Material,
    n: u32,
    q: usize,
) -> Vec<f64> {
    let pts = gauss_points(q);
    let mut f = vec![0.0; x.len()];
    for el in &mesh.elements {
        let sps: Vec<(Sample, f64)> = pts
            .iter()
            .map(|&(xi, eta, w)| (sample(&mesh.blocks[el.block], el, xi, eta), w))
            .collect();
        element_force(el, &sps, dofs, x, mat, n, &mut f);
    }
    f
}

/// The samples of the `q x q` Gauss rule on every element with their weights, element by
/// element: the geometry that [`internal_force`] evaluates for each field, computed once for
/// a mesh whose fields are many ([`internal_force_sampled`]).
pub fn gauss_samples(mesh: &Mesh, q: usize) -> Vec<Vec<(Sample, f64)>> {
    let pts = gauss_points(q);
    mesh.elements
        .iter()
        .map(|el| {
            pts.iter()
                .map(|&(xi, eta, w)| (sample(&mesh.blocks[el.block], el, xi, eta), w))
                .collect()
        })
        .collect()
}

/// [`internal_force`] from the samples of [`gauss_samples`] (the same arithmetic: the same
/// result).
pub fn internal_force_sampled(
    mesh: &Mesh,
    samples: &[Vec<(Sample, f64)>],
    dofs: &Dofs,
    x: &[f64],
    mat: &Material,
    n: u32,
) -> Vec<f64> {
    let mut f = vec![0.0; x.len()];
    for (el, sps) in mesh.elements.iter().zip(samples) {
        element_force(el, sps, dofs, x, mat, n, &mut f);
    }
    f
}

/// One element's share of [`internal_force`], added to `f`.
fn element_force(
    el: &crate::mesh::Element,
    sps: &[(Sample, f64)],
    dofs: &Dofs,
    x: &[f64],
    mat: &Material,
    n: u32,
    f: &mut [f64],
) {
    let (lam, mu) = mat.lame();
    let nf = n as f64;
    let vals: [[f64; 3]; 9] = el.nodes.map(|k| dofs.nodal(x, k));
    let mut fe = [[0.0f64; 3]; 9];
    for (sp, w) in sps {
        let r = sp.x[0];
        let s = hooke(&strains(sp, &vals, nf), lam, mu);
        let dv = w * sp.det * r;
        for (k, fk) in fe.iter_mut().enumerate() {
            let (nn, nr, nz) = (sp.n[k], sp.dr[k], sp.dz[k]);
            let p = nn / r;
            // the columns of B for U, V, W of node k (the strains' coefficients)
            fk[0] += dv * (nr * s[0] + p * s[2] + nz * s[3] - nf * p * s[4]);
            fk[1] += dv * (nf * p * s[2] + (nr - p) * s[4] + nz * s[5]);
            fk[2] += dv * (nz * s[1] + nr * s[3] - nf * p * s[5]);
        }
    }
    for (k, &node) in el.nodes.iter().enumerate() {
        for (c, v) in fe[k].iter().enumerate() {
            if let Some((g, sign)) = dofs.slots[3 * node + c] {
                f[g] += sign * v;
            }
        }
    }
}

/// `(U, V, W)` of a mode at block parameters `(s, t)` of block `blk`, and the point `(r, z)`.
pub fn at(mesh: &Mesh, dofs: &Dofs, x: &[f64], blk: usize, s: f64, t: f64) -> ([f64; 3], [f64; 2]) {
    let (e, xi, eta) = mesh.locate(blk, s, t);
    let el = &mesh.elements[e];
    let sp = sample(&mesh.blocks[blk], el, xi, eta);
    let mut u = [0.0; 3];
    for (k, &node) in el.nodes.iter().enumerate() {
        let v = dofs.nodal(x, node);
        for c in 0..3 {
            u[c] += sp.n[k] * v[c];
        }
    }
    (u, sp.x)
}
