//! The 9-node quadratic ring element of harmonic `n`: strains, stiffness and consistent mass.
//!
//! Definition. In cylindrical coordinates `(r, phi, z)` the displacement of harmonic `n` is
//! (the "cos-set") `u_r = U(r,z) cos n phi`, `u_phi = V(r,z) sin n phi`, `u_z = W(r,z) cos n phi`.
//! The six engineering strains of 3-D linear elasticity are then, exactly (no shell theory),
//!
//! ```text
//! eps_r    = U_,r                       cos n phi
//! eps_z    = W_,z                       cos n phi
//! eps_phi  = (U + n V) / r              cos n phi
//! gam_rz   = U_,z + W_,r                cos n phi
//! gam_rphi = V_,r - V / r - n U / r     sin n phi
//! gam_zphi = V_,z - n W / r             sin n phi
//! ```
//!
//! With Hooke's law `sigma = D eps` (`D`: Lamé `lambda + 2 mu` on the normal block, `lambda`
//! off-diagonal, `mu` on the shears), the phi-integrals `int cos^2 = int sin^2 = pi` (`n >= 1`)
//! are a common factor of stiffness and mass and are left out: per radian-pair,
//! `K_e = int B^T D B r dr dz` and `M_e = rho int N^T N r dr dz` (consistent mass). `U, V, W`
//! are interpolated with the tensor-product quadratic Lagrange functions of `(xi, eta)`; the
//! geometry is the exact block map ([`crate::geometry::Block::map`]). Integrals use the
//! Gauss-Legendre rule of `hrg-quadrature` (`q x q` points, `q = 4` by default: the `r` and
//! `1/r` weights make the integrands non-polynomial).
//!
//! Requirements. Gauss points are interior, so `r > 0` there; the axis conditions of
//! [`crate::assembly`] keep the `1/r` terms bounded.
//!
//! Reference. Wilson, *Structural analysis of axisymmetric solids*, AIAA J. 3 (1965);
//! Zienkiewicz & Taylor, *The finite element method*, vol. 2, §9 (semi-analytical,
//! Fourier-series elements); strains: Love, *Treatise on elasticity*, §22.

use crate::geometry::Block;
use crate::mesh::Element;
use hrg_quadrature::GaussLegendre;

/// Isotropic linear-elastic material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Young's modulus `E`, Pa.
    pub youngs_modulus: f64,
    /// Poisson's ratio `nu`.
    pub poisson_ratio: f64,
    /// Density `rho`, kg/m³.
    pub density: f64,
}

impl Material {
    /// Lamé constants `(lambda, mu)`: `mu = E / (2 (1 + nu))`, `lambda = E nu / ((1 + nu)(1 - 2 nu))`.
    pub fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.youngs_modulus, self.poisson_ratio);
        (
            e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)),
            e / (2.0 * (1.0 + nu)),
        )
    }
}

/// Quadratic Lagrange functions on `{-1, 0, 1}` and their derivatives.
pub fn lagrange(x: f64) -> ([f64; 3], [f64; 3]) {
    (
        [0.5 * x * (x - 1.0), 1.0 - x * x, 0.5 * x * (x + 1.0)],
        [x - 0.5, -2.0 * x, x + 0.5],
    )
}

/// Shape values and physical derivatives at one point of an element.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// `(r, z)`.
    pub x: [f64; 2],
    /// `N_k`.
    pub n: [f64; 9],
    /// `N_k,r`.
    pub dr: [f64; 9],
    /// `N_k,z`.
    pub dz: [f64; 9],
    /// `|det J|` of `(xi, eta) -> (r, z)`.
    pub det: f64,
}

/// Evaluates the shape functions of `el` (in block `blk`) at `(xi, eta)`.
pub fn sample(blk: &Block, el: &Element, xi: f64, eta: f64) -> Sample {
    let (s, t) = el.parameters(xi, eta);
    let (x, xs, xt) = blk.map(s, t);
    let hs = 0.5 * (el.s[1] - el.s[0]);
    let ht = 0.5 * (el.t[1] - el.t[0]);
    // J = [[r_xi, z_xi], [r_eta, z_eta]]
    let (r_xi, z_xi) = (xs[0] * hs, xs[1] * hs);
    let (r_eta, z_eta) = (xt[0] * ht, xt[1] * ht);
    let det = r_xi * z_eta - z_xi * r_eta;
    let (lx, dlx) = lagrange(xi);
    let (ly, dly) = lagrange(eta);
    let mut out = Sample {
        x,
        n: [0.0; 9],
        dr: [0.0; 9],
        dz: [0.0; 9],
        det: det.abs(),
    };
    for b in 0..3 {
        for a in 0..3 {
            let k = a + 3 * b;
            let n_xi = dlx[a] * ly[b];
            let n_eta = lx[a] * dly[b];
            out.n[k] = lx[a] * ly[b];
            // [N_r, N_z] = J^{-1} [N_xi, N_eta]
            out.dr[k] = (z_eta * n_xi - z_xi * n_eta) / det;
            out.dz[k] = (-r_eta * n_xi + r_xi * n_eta) / det;
        }
    }
    out
}

/// The Gauss points `(xi, eta, weight)` of the `q x q` rule.
pub fn gauss_points(q: usize) -> Vec<(f64, f64, f64)> {
    let rule = GaussLegendre::new()
        .rule(q)
        .expect("a rule of 1..=MAX_RULE_NODES points");
    let mut v = Vec::with_capacity(q * q);
    for &(y, wy) in rule {
        for &(x, wx) in rule {
            v.push((x, y, wx * wy));
        }
    }
    v
}

/// Element stiffness and mass, `27 x 27` each, row-major, dofs `(U_k, V_k, W_k)` node by node
/// (module doc formulas).
pub fn matrices(
    blk: &Block,
    el: &Element,
    n: u32,
    mat: &Material,
    points: &[(f64, f64, f64)],
) -> (Vec<f64>, Vec<f64>) {
    let (lam, mu) = mat.lame();
    let l2m = lam + 2.0 * mu;
    let nf = n as f64;
    let mut ke = vec![0.0; 27 * 27];
    let mut me = vec![0.0; 27 * 27];
    for &(xi, eta, w) in points {
        let sp = sample(blk, el, xi, eta);
        let r = sp.x[0];
        let dv = w * sp.det * r;
        // B columns for (U, V, W) of each node: rows eps_r, eps_z, eps_phi, gam_rz, gam_rphi, gam_zphi.
        let mut bm = [[0.0f64; 6]; 27];
        for k in 0..9 {
            let (nn, nr, nz) = (sp.n[k], sp.dr[k], sp.dz[k]);
            bm[3 * k] = [nr, 0.0, nn / r, nz, -nf * nn / r, 0.0];
            bm[3 * k + 1] = [0.0, 0.0, nf * nn / r, 0.0, nr - nn / r, nz];
            bm[3 * k + 2] = [0.0, nz, 0.0, nr, 0.0, -nf * nn / r];
        }
        // D B
        let mut db = [[0.0f64; 6]; 27];
        for (c, b) in bm.iter().enumerate() {
            let tr = b[0] + b[1] + b[2];
            db[c] = [
                2.0 * mu * b[0] + lam * tr,
                2.0 * mu * b[1] + lam * tr,
                2.0 * mu * b[2] + lam * tr,
                mu * b[3],
                mu * b[4],
                mu * b[5],
            ];
        }
        let _ = l2m;
        for i in 0..27 {
            let bi = &bm[i];
            for j in i..27 {
                let dj = &db[j];
                let v = bi[0] * dj[0]
                    + bi[1] * dj[1]
                    + bi[2] * dj[2]
                    + bi[3] * dj[3]
                    + bi[4] * dj[4]
                    + bi[5] * dj[5];
                ke[i * 27 + j] += v * dv;
            }
        }
        let dm = mat.density * dv;
        for a in 0..9 {
            for b in a..9 {
                let v = sp.n[a] * sp.n[b] * dm;
                for c in 0..3 {
                    me[(3 * a + c) * 27 + 3 * b + c] += v;
                }
            }
        }
    }
    for i in 0..27 {
        for j in 0..i {
            ke[i * 27 + j] = ke[j * 27 + i];
        }
    }
    for a in 0..9 {
        for b in 0..a {
            for c in 0..3 {
                me[(3 * a + c) * 27 + 3 * b + c] = me[(3 * b + c) * 27 + 3 * a + c];
            }
        }
    }
    (ke, me)
}
