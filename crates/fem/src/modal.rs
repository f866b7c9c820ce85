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
//! Requirements. The mode is given as the global vector of [`crate::assembly::Dofs`].
//!
//! Reference. Shell model's `m = pi rho h R^2 I_m`: paper §3, `hrg_model::coefficients`.

use crate::assembly::Dofs;
use crate::element::{Material, gauss_points, sample};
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
        let vals: Vec<[f64; 3]> = el.nodes.iter().map(|&k| dofs.nodal(x, k)).collect();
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
