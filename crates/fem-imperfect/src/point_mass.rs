//! Point masses on the mid-surface: an exact low-rank update of the coupled mass.
//!
//! Definition. A point mass `m_p` at the mid-surface point `x_p = (R sin theta_p, R cos
//! theta_p)` of the meridian section, azimuth `phi_p`, adds the kinetic energy
//! `T_p = 1/2 m_p |u'(x_p, phi_p)|^2`. With the displacement of the coupled blocks
//! ([`crate::fourier`]), `u_a(x_p, phi_p) = sum_b g^b_a(phi_p) sum_k N_k(x_p) X^b_{k a}`
//! (`a = r, phi, z`, orthonormal cylindrical components, so `|u|^2 = u_r^2 + u_phi^2 + u_z^2`;
//! `N_k` the shape functions of the element holding `x_p`, `X^b_{ka}` the nodal value of
//! component `a` of block `b` through the axis slots of [`hrg_fem::assembly::Dofs`]). So
//! `u_a(x_p, phi_p) = w_a^T x` with a sparse global vector `w_a` (nine nodes per block), and
//!
//! `M -> M + m_p (w_r w_r^T + w_phi w_phi^T + w_z w_z^T)`
//!
//! exactly: a rank-3 update per mass, no smearing into harmonics. Since `w_a` has an entry in
//! every block, a point mass couples every harmonic `m` with every other ([`harmonic_set`]).
//! A removal is a negative `m_p`.
//!
//! First order (the independent closed form of the tests): for the unperturbed pair, the cos
//! and sin copies `v_c, v_s` of the `M_n`-unit mode `(U, V, W)` (scaled by `1/sqrt(pi)`),
//! `D = m_p / pi [(U^2 + W^2) e e^T + V^2 e_perp e_perp^T]`, `e = (cos n phi_p, sin n phi_p)`,
//! `e_perp = (sin n phi_p, -cos n phi_p)`: the eigenvalues `mu = m_p (U^2 + W^2) / pi` (the
//! mode with its antinode of `u_r` at `phi_p`, the heavier one when `U^2 + W^2 > V^2`: low) and
//! `m_p V^2 / pi`, so `Delta f_1 = f_0 m_p (U^2 + W^2 - V^2) / (2 pi)`, i.e.
//! `Delta f_1 / f_0 = m_p (|u_r|^2 + |u_z|^2 - |u_phi|^2) / (2 M_modal)` with the modal mass
//! `M_modal = int rho |u|^2 dV` of the 3-D mode (`= pi` for the `M_n`-unit mode) and the
//! amplitudes of its cos copy at the antinode. Two equal masses `90°/n` apart give
//! `e e^T + e' e'^T = I`: no first-order split.
//!
//! The harmonic set ([`harmonic_set`]): every `m` from `0` to a top harmonic, doubled in turn
//! by the truncation ([`top_harmonic`]). On one mesh the coupling to harmonic `m` decays
//! algebraically (the section's stiffness of harmonic `m` grows like `m^2` to `m^4`, the point's
//! `w_a` does not decay), so doubling the top turns it into a geometric sequence whose ratios
//! [`crate::analysis::truncate`] checks. In the limit of fine meshes a point mass on a 3-D
//! continuum is singular at second order in `m_p` (the elastic Green's function at the point
//! grows like `1 / distance`): the second-order term is `~ m_p omega^2 / (E h_e)` of the first
//! (`h_e` the element size at the point), small for trimming masses, and the mesh sequence
//! reports whether its estimates are bounds.
//!
//! Requirements. The point lies on the mid-surface of the meshed body (`theta_p` from the pole
//! or the cut to the rim); the mass matrix stays positive on the pair (small removals).
//!
//! Reference. Zienkiewicz & Taylor, vol. 2, §9.4 (coupled harmonics); Fox, J. Sound Vib. 142
//! (1990) (point masses on rings: the `cos 2n phi_p` law); Rayleigh, *Theory of Sound* §90.

use crate::coupled::Coupled;
use crate::fourier::component;
use hrg_fem::element::sample;
use hrg_fem::mesh::Mesh;
use hrg_model::point_mass::PointMass;

/// A point mass attached to a coupled system: `m_p` and the vectors `w_r, w_phi, w_z` (module
/// doc) as sorted `(global index, value)` lists.
#[derive(Clone, Debug, PartialEq)]
pub struct Attached {
    /// The point mass.
    pub point: PointMass,
    /// `m_p`, kg (scaled by [`Coupled::scale_perturbation`]).
    pub mass_kg: f64,
    /// `w_a`, `a = r, phi, z`.
    pub vectors: [Vec<(usize, f64)>; 3],
}

impl Attached {
    /// `y += m_p sum_a w_a (w_a^T x)`.
    pub fn add_to(&self, x: &[f64], y: &mut [f64]) {
        for w in &self.vectors {
            let p: f64 = w.iter().map(|&(i, v)| v * x[i]).sum();
            let s = self.mass_kg * p;
            w.iter().for_each(|&(i, v)| y[i] += s * v);
        }
    }

    /// `u_a(x_p, phi_p) = w_a^T x` of a global vector `x`.
    pub fn displacement(&self, x: &[f64]) -> [f64; 3] {
        [0, 1, 2].map(|a| self.vectors[a].iter().map(|&(i, v)| v * x[i]).sum())
    }
}

/// Block parameters `(s, t)` of the point `p` in block `blk`, by Newton's method on the block
/// map (`None` when the point is not inside it).
fn invert(mesh: &Mesh, blk: usize, p: [f64; 2], scale: f64) -> Option<(f64, f64)> {
    let b = &mesh.blocks[blk];
    let (mut s, mut t) = (0.5, 0.5);
    for _ in 0..50 {
        let (x, xs, xt) = b.map(s, t);
        let (dr, dz) = (p[0] - x[0], p[1] - x[1]);
        let det = xs[0] * xt[1] - xs[1] * xt[0];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let ds = (dr * xt[1] - dz * xt[0]) / det;
        let dt = (xs[0] * dz - xs[1] * dr) / det;
        s = (s + ds).clamp(-0.5, 1.5);
        t = (t + dt).clamp(-0.5, 1.5);
        if dr.hypot(dz) <= 1e-13 * scale && ds.abs().max(dt.abs()) <= 1e-12 {
            let tol = 1e-9;
            let inside = (-tol..=1.0 + tol).contains(&s) && (-tol..=1.0 + tol).contains(&t);
            return inside.then_some((s.clamp(0.0, 1.0), t.clamp(0.0, 1.0)));
        }
    }
    None
}

/// The element holding the mid-surface point at `theta` (rad) of a body of mid-surface radius
/// `radius`, and its local coordinates: `(element, xi, eta)`.
pub fn locate(mesh: &Mesh, radius: f64, theta: f64) -> Option<(usize, f64, f64)> {
    let p = [radius * theta.sin(), radius * theta.cos()];
    (0..mesh.blocks.len())
        .find_map(|blk| invert(mesh, blk, p, radius).map(|(s, t)| mesh.locate(blk, s, t)))
}

/// Attaches a point mass to the coupled system `c` of a body of mid-surface radius `radius`
/// (module doc); `None` when the point is not on the meshed body.
pub fn attach(c: &Coupled, radius: f64, pm: &PointMass) -> Option<Attached> {
    let (e, xi, eta) = locate(&c.mesh, radius, pm.theta_deg.to_radians())?;
    let el = &c.mesh.elements[e];
    let sp = sample(&c.mesh.blocks[el.block], el, xi, eta);
    let phi = pm.phi_deg.to_radians();
    let mut vectors: [Vec<(usize, f64)>; 3] = Default::default();
    for (i, p) in c.blocks.iter().enumerate() {
        let dofs = c.dofs(i);
        for (a, w) in vectors.iter_mut().enumerate() {
            let g = component(p.block, a);
            let arg = g.order as f64 * phi;
            let trig = g.sign * if g.cos { arg.cos() } else { arg.sin() };
            for (k, &node) in el.nodes.iter().enumerate() {
                if let Some((slot, sign)) = dofs.slots[3 * node + a] {
                    let v = sign * trig * sp.n[k];
                    if v != 0.0 {
                        w.push((p.offset + slot, v));
                    }
                }
            }
        }
    }
    for w in vectors.iter_mut() {
        w.sort_unstable_by_key(|e| e.0);
        let mut merged: Vec<(usize, f64)> = Vec::with_capacity(w.len());
        for &(j, v) in w.iter() {
            match merged.last_mut() {
                Some(last) if last.0 == j => last.1 += v,
                _ => merged.push((j, v)),
            }
        }
        *w = merged;
    }
    Some(Attached {
        point: *pm,
        mass_kg: pm.mass_kg,
        vectors,
    })
}

/// The top harmonic of the `j`-th set of the truncation with point masses (`j >= 1`):
/// `2^j n` (at least `2^j`), doubled in turn (module doc).
pub fn top_harmonic(n: u32, j: u32) -> u32 {
    n.max(1).saturating_mul(1u32 << j.min(20))
}

/// The harmonic set with point masses: every `m` in `0 ..= top` (a point mass couples all).
pub fn harmonic_set(top: u32) -> Vec<u32> {
    (0..=top).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coupled::Region;
    use hrg_fem::Material;
    use hrg_fem::mesh::{Density, Shape, mesh};

    fn shape(stem: bool) -> Shape {
        Shape {
            radius: 0.015,
            thickness: 0.001,
            pole_angle: 0.0,
            stem: if stem {
                hrg_fem::Stem {
                    radius: 0.002,
                    inner_length: 0.004,
                    outer_length: 0.004,
                    inner_fillet_radius: 0.0005,
                    outer_fillet_radius: 0.0,
                }
            } else {
                Default::default()
            },
            clamped: true,
        }
    }

    /// The located element's map gives the point back, on every block a mid-surface point
    /// can lie in (the shell, over the stem, the fillet's block), and the pole is found.
    #[test]
    fn mid_surface_points_are_located() {
        for stem in [false, true] {
            let s = shape(stem);
            let m = mesh(&s, &Density::for_mode(&s, 2, 1));
            for deg in [0.0, 3.0, 7.0, 8.0, 30.0, 89.0, 90.0] {
                let th = f64::to_radians(deg);
                let (e, xi, eta) = locate(&m, s.radius, th).expect("located");
                let el = &m.elements[e];
                let sp = sample(&m.blocks[el.block], el, xi, eta);
                let want = [s.radius * th.sin(), s.radius * th.cos()];
                assert!(
                    (sp.x[0] - want[0]).hypot(sp.x[1] - want[1]) < 1e-12 * s.radius,
                    "{stem} {deg}: {:?} vs {want:?}",
                    sp.x
                );
            }
        }
    }

    /// `x^T Delta M x` of an attached mass equals `m_p |u(x_p, phi_p)|^2` with `u` summed
    /// directly from the blocks' fields (the route of the coupled mass test).
    #[test]
    fn the_update_is_the_point_kinetic_energy() {
        let s = shape(false);
        let mat = Material {
            youngs_modulus: 7.67e10,
            poisson_ratio: 0.17,
            density: 2200.0,
        };
        let msh = mesh(&s, &Density::for_mode(&s, 2, 1));
        let c = Coupled::new(msh, &mat, &[0, 1, 2, 3], &[], Region::Shell).expect("a system");
        let pm = PointMass {
            mass_kg: 1e-5,
            theta_deg: 70.0,
            phi_deg: 25.0,
        };
        let at = attach(&c, s.radius, &pm).expect("on the body");
        let x: Vec<f64> = (0..c.len).map(|i| (i as f64 * 0.61).cos()).collect();
        let mut y = vec![0.0; c.len];
        at.add_to(&x, &mut y);
        let quad: f64 = x.iter().zip(&y).map(|(a, b)| a * b).sum();
        let (e, xi, eta) = locate(&c.mesh, s.radius, pm.theta_deg.to_radians()).unwrap();
        let el = &c.mesh.elements[e];
        let blk = el.block;
        let (s_par, t_par) = el.parameters(xi, eta);
        let phi = pm.phi_deg.to_radians();
        let mut u = [0.0; 3];
        for (b, p) in c.blocks.iter().enumerate() {
            let (v, _) = hrg_fem::modal::at(&c.mesh, c.dofs(b), c.part(b, &x), blk, s_par, t_par);
            for a in 0..3 {
                let g = component(p.block, a);
                let arg = g.order as f64 * phi;
                u[a] += g.sign * if g.cos { arg.cos() } else { arg.sin() } * v[a];
            }
        }
        let want = pm.mass_kg * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        assert!((quad - want).abs() < 1e-12 * want.abs(), "{quad} vs {want}");
    }
}
