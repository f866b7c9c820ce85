//! Step 1 (continued): the coupled stiffness and mass of the harmonic blocks.
//!
//! Definition. For the harmonic set `H` ([`harmonic_set`]) every `m` in `H` is assembled by
//! `hrg-fem` ([`hrg_fem::assembly::assemble`], same mesh for all `m`, its own axis conditions);
//! its blocks ([`crate::fourier::Block`]: cos and sin family, one block at `m = 0`) share the
//! matrices, scaled by `c_m = int g^2 dphi` (`pi`, or `2 pi` at `m = 0`). The global vector is
//! the concatenation of the blocks' unknowns. The stiffness is block-diagonal (the body's
//! elasticity is axisymmetric): `K = diag(c_m K_m)`. The mass is
//!
//! `M = diag(c_m M_m) + Delta M`, `Delta M_{(b,i),(b',j)} = sum_a C^{bb'}_a S_{node(i) node(j)}`
//!
//! for unknowns `i` of block `b` and `j` of `b'` that carry the same component `a`, with
//! `C^{bb'}_a = int (w - 1) g^b_a g^{b'}_a dphi` ([`crate::fourier::coupling`]) and the scalar
//! consistent mass of the perturbed region, `S_ij = int_region rho0 N_i N_j r dr dz` (Gauss rule
//! of `hrg-fem`; the region is the shell block, or the whole solid: [`Region`]). The product
//! `Delta M x` is formed node-wise: each block's nodal `(U, V, W)` (through the axis slots of
//! its harmonic, [`hrg_fem::assembly::Dofs`]) times `S`, scaled by `C` and gathered by the
//! transposed slots.
//!
//! Requirements. The density harmonics keep `w > 0` (validated by the analysis).
//!
//! Reference. Zienkiewicz & Taylor, vol. 2, §9.4 (non-symmetric loads and properties by
//! coupled Fourier harmonics).

use crate::fourier::{Block, Family, coupling};
use crate::mapped::{Mapped, MappedImperfections};
use hrg_fem::FemError;
use hrg_fem::Material;
use hrg_fem::assembly::{Dofs, assemble_on};
use hrg_fem::element::{Sample, gauss_points, sample};
use hrg_fem::mesh::{Mesh, Shape};
use hrg_fem::skyline::Csr;
use hrg_fem::sparse::{Patterns, Symmetric};
use hrg_model::density::DensityHarmonic;
use std::f64::consts::PI;

/// Where the density harmonics act.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Region {
    /// The shell block only (block 0 of the mesh: the bowl outside the stem radius).
    Shell,
    /// The whole solid (shell, the shell over the stem, the stem and its fillets).
    Solid,
}

/// The harmonics reached from `n` by steps `± k` (`k` the orders of the density harmonics,
/// `|m - k|` for `m < k`), up to `max_m`, ascending.
pub fn harmonic_set(n: u32, orders: &[u32], max_m: u32) -> Vec<u32> {
    let mut set = vec![n];
    let mut i = 0;
    while i < set.len() {
        let m = set[i];
        for &k in orders {
            for next in [m + k, m.abs_diff(k)] {
                if next <= max_m && !set.contains(&next) {
                    set.push(next);
                }
            }
        }
        i += 1;
    }
    set.sort_unstable();
    set
}

/// One harmonic's assembled matrices.
#[derive(Clone, Debug)]
pub struct HarmonicSystem {
    /// `m`.
    pub m: u32,
    /// Unknowns.
    pub dofs: Dofs,
    /// `K_m`, on the sparse pattern of the unknowns ([`hrg_fem::sparse`]).
    pub k: Symmetric,
    /// `M_m` on the same pattern (for the shifted factors).
    pub m_sparse: Symmetric,
    /// `M_m`, its non-zero entries in compressed rows (for the many products).
    pub mass: Csr,
    /// `c_m`.
    pub scale: f64,
}

impl HarmonicSystem {
    /// Assembles harmonic `m` on `mesh` ([`hrg_fem::assembly::assemble_on`]), on the pattern
    /// of its unknowns from `patterns` (made there by the first harmonic with these unknowns).
    /// The error: the sparse analysis of a new pattern failed.
    pub fn new(
        mesh: &Mesh,
        m: u32,
        mat: &Material,
        patterns: &Patterns,
    ) -> Result<HarmonicSystem, FemError> {
        let dofs = hrg_fem::assembly::dofs(mesh, m);
        let pattern = patterns.of(mesh, &dofs)?;
        let (k, m_sparse) = assemble_on(mesh, &dofs, pattern, m, mat, hrg_fem::solution::GAUSS);
        Ok(HarmonicSystem {
            m,
            mass: m_sparse.to_csr(),
            dofs,
            k,
            m_sparse,
            scale: if m == 0 { 2.0 * PI } else { PI },
        })
    }
}

/// A block and where its unknowns sit in the global vector.
#[derive(Clone, Copy, Debug)]
pub struct Placed {
    /// The block.
    pub block: Block,
    /// Index of its harmonic in [`Coupled::harmonics`].
    pub harmonic: usize,
    /// First global index.
    pub offset: usize,
    /// Number of unknowns.
    pub len: usize,
}

/// The coupled system (module doc).
#[derive(Clone, Debug)]
pub struct Coupled {
    /// The mesh.
    pub mesh: Mesh,
    /// The material.
    pub material: Material,
    /// The harmonics.
    pub harmonics: Vec<HarmonicSystem>,
    /// The blocks.
    pub blocks: Vec<Placed>,
    /// Global order.
    pub len: usize,
    /// `S` of the region, node by node (rows of `(node, value)`).
    pub region_mass: Vec<Vec<(usize, f64)>>,
    /// `C^{bb'}_a` for `b, b'` in [`Coupled::blocks`] order, `coef[b * nb + b'][a]`.
    pub coef: Vec<[f64; 3]>,
    /// The point masses, each a rank-3 part of `Delta M` ([`crate::point_mass`]).
    pub point_masses: Vec<crate::point_mass::Attached>,
    /// The Gauss samples of the mesh ([`hrg_fem::modal::gauss_samples`]), shared by the
    /// internal forces of every block and field.
    pub samples: Vec<Vec<(Sample, f64)>>,
    /// Thickness and Young's-modulus harmonics ([`crate::mapped`]), when any.
    pub mapped: Option<Mapped>,
}

/// The scalar consistent mass `S` of the region (module doc).
pub fn region_mass(
    mesh: &Mesh,
    mat: &Material,
    region: Region,
    q: usize,
) -> Vec<Vec<(usize, f64)>> {
    let pts = gauss_points(q);
    let mut rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); mesh.nodes.len()];
    for el in &mesh.elements {
        if region == Region::Shell && el.block != 0 {
            continue;
        }
        let mut me = [[0.0f64; 9]; 9];
        for &(xi, eta, w) in &pts {
            let sp = sample(&mesh.blocks[el.block], el, xi, eta);
            let dv = mat.density * w * sp.det * sp.x[0];
            for (row, na) in me.iter_mut().zip(&sp.n) {
                for (m, nb) in row.iter_mut().zip(&sp.n) {
                    *m += na * nb * dv;
                }
            }
        }
        for (row, &ka) in me.iter().zip(&el.nodes) {
            for (&m, &kb) in row.iter().zip(&el.nodes) {
                rows[ka].push((kb, m));
            }
        }
    }
    for r in rows.iter_mut() {
        r.sort_unstable_by_key(|e| e.0);
        let mut merged: Vec<(usize, f64)> = Vec::with_capacity(r.len());
        for &(j, v) in r.iter() {
            match merged.last_mut() {
                Some(last) if last.0 == j => last.1 += v,
                _ => merged.push((j, v)),
            }
        }
        *r = merged;
    }
    rows
}

impl Coupled {
    /// Assembles the harmonics `set` on `mesh` with the density harmonics `hs` on `region`.
    /// The error: the sparse analysis of a pattern failed ([`HarmonicSystem::new`]).
    pub fn new(
        mesh: Mesh,
        mat: &Material,
        set: &[u32],
        hs: &[DensityHarmonic],
        region: Region,
    ) -> Result<Coupled, FemError> {
        let q = hrg_fem::solution::GAUSS;
        let patterns = Patterns::new();
        let harmonics: Vec<HarmonicSystem> = set
            .iter()
            .map(|&m| HarmonicSystem::new(&mesh, m, mat, &patterns))
            .collect::<Result<_, _>>()?;
        let s = region_mass(&mesh, mat, region, q);
        Ok(Coupled::from_systems(mesh, mat, harmonics, hs, s))
    }

    /// The coupled system of harmonics assembled beforehand on `mesh` (ascending `m`), with
    /// the region's scalar mass `region_mass` ([`region_mass`]) and the density harmonics `hs`:
    /// what [`Coupled::new`] builds, without assembling again what several harmonic sets on
    /// one mesh share.
    pub fn from_systems(
        mesh: Mesh,
        mat: &Material,
        harmonics: Vec<HarmonicSystem>,
        hs: &[DensityHarmonic],
        region_mass: Vec<Vec<(usize, f64)>>,
    ) -> Coupled {
        let mut blocks = Vec::new();
        let mut offset = 0;
        for (i, h) in harmonics.iter().enumerate() {
            let fams: &[Family] = if h.m == 0 {
                &[Family::Cos]
            } else {
                &[Family::Cos, Family::Sin]
            };
            for &family in fams {
                blocks.push(Placed {
                    block: Block { m: h.m, family },
                    harmonic: i,
                    offset,
                    len: h.dofs.count,
                });
                offset += h.dofs.count;
            }
        }
        let mut coef = Vec::with_capacity(blocks.len() * blocks.len());
        for b in &blocks {
            for bp in &blocks {
                coef.push([0, 1, 2].map(|a| coupling(hs, false, b.block, bp.block, a)));
            }
        }
        Coupled {
            samples: hrg_fem::modal::gauss_samples(&mesh, hrg_fem::solution::GAUSS),
            region_mass,
            mesh,
            material: *mat,
            harmonics,
            blocks,
            len: offset,
            coef,
            point_masses: Vec::new(),
            mapped: None,
        }
    }

    /// Adds the stiffness and mass couplings of thickness and Young's-modulus harmonics
    /// ([`crate::mapped`]); `hs`, `region`: the density harmonics of [`Coupled::new`] (the
    /// Jacobian's mass carries them). Nothing when `p` is empty.
    pub fn with_mapped(
        mut self,
        p: &MappedImperfections,
        shape: &Shape,
        hs: &[DensityHarmonic],
        region: Region,
    ) -> Coupled {
        if p.is_empty() {
            return self;
        }
        let blocks: Vec<Block> = self.blocks.iter().map(|b| b.block).collect();
        self.mapped = Some(Mapped::new(
            p,
            shape,
            &self.mesh,
            &self.material,
            &blocks,
            hs,
            region,
            hrg_fem::solution::GAUSS,
        ));
        self
    }

    /// `(offset, length, unknowns)` of each block, for [`crate::mapped`].
    fn placed(&self) -> Vec<(usize, usize, &Dofs)> {
        self.blocks
            .iter()
            .map(|p| (p.offset, p.len, &self.harmonics[p.harmonic].dofs))
            .collect()
    }

    /// `y += Delta K x`, the stiffness coupling of thickness and Young's-modulus harmonics
    /// ([`crate::mapped`]; nothing without them).
    pub fn add_delta_k(&self, x: &[f64], y: &mut [f64]) {
        if let Some(mp) = &self.mapped {
            mp.add_delta_k(&self.placed(), &self.mesh, x, y);
        }
    }

    /// `y += (Delta M - Delta K / lambda0) x`: the perturbation whose form on the pair gives
    /// the first order, `lambda = lambda0 (1 - mu)` with `mu` its eigenvalues ([`crate::pair`]).
    pub fn add_first_order(&self, x: &[f64], y: &mut [f64], lambda0: f64) {
        self.add_delta_m(x, y);
        if let Some(mp) = &self.mapped {
            let mut k = vec![0.0; self.len];
            mp.add_delta_k(&self.placed(), &self.mesh, x, &mut k);
            y.iter_mut().zip(&k).for_each(|(a, b)| *a -= b / lambda0);
        }
    }

    /// Multiplies the perturbation by `s` (the amplitudes `eps_k -> s eps_k`: `Delta M` is linear
    /// in them).
    pub fn scale_perturbation(&mut self, s: f64) {
        self.coef
            .iter_mut()
            .for_each(|c| c.iter_mut().for_each(|v| *v *= s));
        self.point_masses.iter_mut().for_each(|p| p.mass_kg *= s);
    }

    /// The index of block `b`, if present.
    pub fn find(&self, b: Block) -> Option<usize> {
        self.blocks.iter().position(|p| p.block == b)
    }

    /// The unknowns of the harmonic of block `i`.
    pub fn dofs(&self, i: usize) -> &Dofs {
        &self.harmonics[self.blocks[i].harmonic].dofs
    }

    /// The part of `x` of block `i`.
    pub fn part<'a>(&self, i: usize, x: &'a [f64]) -> &'a [f64] {
        let p = &self.blocks[i];
        &x[p.offset..p.offset + p.len]
    }

    /// `y = K x`, from the assembled `K_m`.
    pub fn mul_k(&self, x: &[f64], y: &mut [f64]) {
        for p in &self.blocks {
            let h = &self.harmonics[p.harmonic];
            let ys = &mut y[p.offset..p.offset + p.len];
            h.k.mul(&x[p.offset..p.offset + p.len], ys);
            ys.iter_mut().for_each(|v| *v *= h.scale);
        }
    }

    /// `y = K x` from the strains and stresses of each block's field
    /// ([`hrg_fem::modal::internal_force`]): free of the rounding of the assembled `K`, whose
    /// entries are of the size of the stiffest strains (in the Rayleigh-Ritz matrix it would
    /// mix the two modes of a small split by `~1e-11 lambda / Delta lambda`).
    pub fn internal_force(&self, x: &[f64], y: &mut [f64]) {
        // the blocks on the threads of [`crate::threads::share`] (each as in a serial loop)
        let forces = crate::threads::share(self.blocks.iter().collect(), |p: &Placed| {
            let h = &self.harmonics[p.harmonic];
            let xs = &x[p.offset..p.offset + p.len];
            if xs.iter().all(|&v| v == 0.0) {
                // a block the vector does not reach: its force is zero
                return None;
            }
            Some(hrg_fem::modal::internal_force_sampled(
                &self.mesh,
                &self.samples,
                &h.dofs,
                xs,
                &self.material,
                h.m,
            ))
        });
        for (p, f) in self.blocks.iter().zip(forces) {
            let h = &self.harmonics[p.harmonic];
            let ys = &mut y[p.offset..p.offset + p.len];
            match f {
                Some(f) => ys.iter_mut().zip(&f).for_each(|(a, b)| *a = h.scale * b),
                None => ys.iter_mut().for_each(|a| *a = 0.0),
            }
        }
        if let Some(mp) = &self.mapped {
            mp.add_delta_k(&self.placed(), &self.mesh, x, y);
        }
    }

    /// `y = M x` (with `Delta M`; `perturbed = false`: the axisymmetric part only).
    pub fn mul_m(&self, x: &[f64], y: &mut [f64], perturbed: bool) {
        for p in &self.blocks {
            let h = &self.harmonics[p.harmonic];
            let ys = &mut y[p.offset..p.offset + p.len];
            h.mass.mul(&x[p.offset..p.offset + p.len], ys);
            ys.iter_mut().for_each(|v| *v *= h.scale);
        }
        if perturbed {
            self.add_delta_m(x, y);
        }
    }

    /// `y += Delta M x` (module doc; with the point masses' rank-3 parts and the mass of a
    /// thickness map's Jacobian, [`crate::mapped`]).
    pub fn add_delta_m(&self, x: &[f64], y: &mut [f64]) {
        self.point_masses.iter().for_each(|p| p.add_to(x, y));
        if let Some(mp) = &self.mapped {
            mp.add_delta_m(&self.placed(), &self.mesh, x, y);
        }
        let nb = self.blocks.len();
        let nn = self.mesh.nodes.len();
        // S times the nodal field of each block that couples with some block
        let sx: Vec<Option<Vec<[f64; 3]>>> =
            crate::threads::share(self.blocks.iter().enumerate().collect(), |(j, p)| {
                if (0..nb).all(|i| self.coef[i * nb + j].iter().all(|&c| c == 0.0)) {
                    return None;
                }
                let dofs = self.dofs(j);
                let xs = &x[p.offset..p.offset + p.len];
                let u: Vec<[f64; 3]> = (0..nn).map(|k| dofs.nodal(xs, k)).collect();
                let mut out = vec![[0.0; 3]; nn];
                for (row, o) in self.region_mass.iter().zip(out.iter_mut()) {
                    for &(c, v) in row {
                        for a in 0..3 {
                            o[a] += v * u[c][a];
                        }
                    }
                }
                Some(out)
            });
        for (i, p) in self.blocks.iter().enumerate() {
            let dofs = self.dofs(i);
            let ys = &mut y[p.offset..p.offset + p.len];
            for (j, s) in sx.iter().enumerate() {
                let Some(s) = s else { continue };
                let c = self.coef[i * nb + j];
                if c.iter().all(|&v| v == 0.0) {
                    continue;
                }
                for (k, sk) in s.iter().enumerate() {
                    for a in 0..3 {
                        if let Some((g, sign)) = dofs.slots[3 * k + a] {
                            ys[g] += sign * c[a] * sk[a];
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fourier::component;
    use hrg_fem::mesh::{Density, Shape, mesh};

    #[test]
    fn harmonic_sets() {
        assert_eq!(harmonic_set(2, &[4], 14), vec![2, 6, 10, 14]);
        assert_eq!(harmonic_set(2, &[2], 8), vec![0, 2, 4, 6, 8]);
        assert_eq!(harmonic_set(2, &[3], 8), vec![1, 2, 4, 5, 7, 8]);
        assert_eq!(harmonic_set(3, &[], 8), vec![3]);
    }

    fn shape() -> Shape {
        Shape {
            radius: 0.015,
            thickness: 0.002,
            pole_angle: 0.3,
            stem: Default::default(),
            clamped: true,
        }
    }

    /// `x^T M x` of the coupled mass against the 3-D kinetic energy integrated numerically: the
    /// field of every block summed at Gauss points of the section and 96 trapezoidal points in
    /// `phi`, times `rho0 w(phi)` (an independent route to the closed-form `phi`-integrals).
    #[test]
    fn coupled_mass_is_the_kinetic_energy() {
        let msh = mesh(&shape(), &Density::for_mode(&shape(), 2, 1));
        let mat = Material {
            youngs_modulus: 7.67e10,
            poisson_ratio: 0.17,
            density: 2200.0,
        };
        let hs = [
            DensityHarmonic {
                order: 4,
                amplitude: 0.05,
                phase_deg: 10.0,
            },
            DensityHarmonic {
                order: 1,
                amplitude: -0.03,
                phase_deg: 70.0,
            },
            DensityHarmonic {
                order: 0,
                amplitude: 0.02,
                phase_deg: 0.0,
            },
        ];
        let set = harmonic_set(2, &[4, 1, 0], 4);
        assert_eq!(set, vec![0, 1, 2, 3, 4]);
        let c = Coupled::new(msh, &mat, &set, &hs, Region::Solid).expect("a system");
        let x: Vec<f64> = (0..c.len)
            .map(|i| ((i as f64) * 0.37).sin() + 0.3)
            .collect();
        let mut mx = vec![0.0; c.len];
        c.mul_m(&x, &mut mx, true);
        let quad: f64 = x.iter().zip(&mx).map(|(a, b)| a * b).sum();
        let np = 96;
        let pts = gauss_points(4);
        let mut e = 0.0;
        for el in &c.mesh.elements {
            for &(xi, eta, w) in &pts {
                let sp = sample(&c.mesh.blocks[el.block], el, xi, eta);
                // each block's (U, V, W) at this point
                let vals: Vec<[f64; 3]> = (0..c.blocks.len())
                    .map(|b| {
                        let (dofs, xs) = (c.dofs(b), c.part(b, &x));
                        let mut u = [0.0; 3];
                        for (k, &node) in el.nodes.iter().enumerate() {
                            let v = dofs.nodal(xs, node);
                            for a in 0..3 {
                                u[a] += sp.n[k] * v[a];
                            }
                        }
                        u
                    })
                    .collect();
                for ip in 0..np {
                    let phi = 2.0 * PI * ip as f64 / np as f64;
                    let wgt = 1.0
                        + hs.iter()
                            .map(|h| {
                                h.amplitude
                                    * (h.order as f64 * (phi - h.phase_deg.to_radians())).cos()
                            })
                            .sum::<f64>();
                    let mut u = [0.0; 3];
                    for (b, p) in c.blocks.iter().enumerate() {
                        for a in 0..3 {
                            let t = component(p.block, a);
                            let arg = t.order as f64 * phi;
                            let g = t.sign * if t.cos { arg.cos() } else { arg.sin() };
                            u[a] += g * vals[b][a];
                        }
                    }
                    let u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
                    e += mat.density * wgt * u2 * w * sp.det * sp.x[0] * 2.0 * PI / np as f64;
                }
            }
        }
        assert!((quad - e).abs() < 1e-12 * e.abs(), "{quad} vs {e}");
    }
}
