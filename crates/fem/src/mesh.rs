//! The meridian-section mesh: blocks of the resonator (shell, stem core, inner and outer stem)
//! subdivided into 9-node quadrilaterals whose geometry is the exact block map.
//!
//! Definition. The shell is the region `R - h/2 <= rho <= R + h/2`, `theta0 <= theta <= pi/2`
//! (pole on `+z`, rim at `z = 0`) of the meridian half-plane `r >= 0`. A stem of radius `r_s`
//! on the axis has an inner part from the inner pole point `z = R - h/2` down to
//! `z = R - h/2 - L_in` and an outer part from `z = R + h/2` up to `z = R + h/2 + L_out`; its end
//! faces are clamped, as is a conical cut at `theta0 > 0` of a shell without a stem. Where the
//! stem meets a spherical surface (a sharp re-entrant corner, a stress singularity) the
//! elements are graded algebraically toward the corner ([`crate::geometry::breaks`]).
//!
//! Requirements. `r_s < R - h/2`; a stem has at least one part of positive length; a stem and
//! a cut are exclusive. Nodes shared by two blocks are merged (the block maps agree on shared
//! edges exactly, up to rounding).
//!
//! Reference. Zienkiewicz & Taylor, *The finite element method*, vol. 1, ch. 8 (mapped
//! elements) and §9 (axisymmetric solids).

use crate::geometry::{Block, Curve, Edge, Point, breaks};
use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;

/// The stem and its fillets (all lengths in m; zero means absent).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Stem {
    /// Stem radius `r_s`.
    pub radius: f64,
    /// Length of the part inside the bowl, `L_in`.
    pub inner_length: f64,
    /// Length of the part outside the bowl, `L_out`.
    pub outer_length: f64,
    /// Fillet radius at the inner corner, `r_fi` (not yet meshed: must be 0).
    pub inner_fillet_radius: f64,
    /// Fillet radius at the outer corner, `r_fo` (not yet meshed: must be 0).
    pub outer_fillet_radius: f64,
}

impl Stem {
    /// `true` when the resonator has a stem.
    pub fn is_present(&self) -> bool {
        self.radius > 0.0 && (self.inner_length > 0.0 || self.outer_length > 0.0)
    }
}

/// The shape of the solid: shell and stem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shape {
    /// Mid-surface radius `R`, m.
    pub radius: f64,
    /// Wall thickness `h`, m.
    pub thickness: f64,
    /// Angle of a clamped conical cut at the pole, rad (0: closed, free cap).
    pub pole_angle: f64,
    /// The stem.
    pub stem: Stem,
    /// `false` for a body free everywhere (clamped faces ignored; rigid-body tests).
    pub clamped: bool,
}

/// One 9-node element: its block, its parameter rectangle and its nodes.
///
/// Local node `a + 3 b` sits at `xi = a - 1`, `eta = b - 1` (`a, b in {0, 1, 2}`), with `xi`
/// along the block's `s` and `eta` along `t`.
#[derive(Clone, Copy, Debug)]
pub struct Element {
    /// Index into [`Mesh::blocks`].
    pub block: usize,
    /// `[s0, s1]`.
    pub s: [f64; 2],
    /// `[t0, t1]`.
    pub t: [f64; 2],
    /// Global node numbers.
    pub nodes: [usize; 9],
}

impl Element {
    /// Block parameters of local coordinates `(xi, eta)`.
    pub fn parameters(&self, xi: f64, eta: f64) -> (f64, f64) {
        (
            self.s[0] + 0.5 * (xi + 1.0) * (self.s[1] - self.s[0]),
            self.t[0] + 0.5 * (eta + 1.0) * (self.t[1] - self.t[0]),
        )
    }
}

/// The mesh.
#[derive(Clone, Debug)]
pub struct Mesh {
    /// Block maps (index 0 is the shell block; its `t = 1/2` line is the mid-surface).
    pub blocks: Vec<Block>,
    /// Node coordinates `(r, z)`.
    pub nodes: Vec<Point>,
    /// Elements.
    pub elements: Vec<Element>,
    /// Nodes on a clamped face.
    pub clamped: Vec<bool>,
    /// Nodes on the axis `r = 0`.
    pub on_axis: Vec<bool>,
    /// Element numbers of each block, `i + j * (number of s intervals)`.
    pub grid: Vec<Vec<usize>>,
}

/// Mesh density: level `m` multiplies every element count (the mesh family of one level is the
/// image of a uniform `m`-mesh under fixed maps, so `h ~ 1/m`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Density {
    /// Refinement level `m >= 1`.
    pub level: usize,
    /// Elements along the meridian at level 1.
    pub meridian: usize,
    /// Elements through the thickness at level 1.
    pub through_thickness: usize,
    /// Grading exponent toward the sharp re-entrant corners of a stem (corner exponent
    /// `lambda ~ 0.54`) and the clamped edge of a cut.
    pub grading: f64,
    /// Grading exponent toward the rim, whose free 90-degree corners have a solution
    /// `r^lambda`, `Re lambda ~ 2.74` (Williams' free-free wedge), which limits uniform meshes to
    /// an eigenvalue order of about `2 (lambda - 1) = 3.5`.
    pub rim_grading: f64,
}

impl Density {
    /// The default family for a shell of `R/h`: at level 1, two elements through the thickness
    /// and elements about `3.5 h` long along the meridian (the thickness direction, with the
    /// rim's corner layers, dominates the error of the wineglass frequency).
    pub fn for_shape(shape: &Shape, level: usize) -> Density {
        let arc = FRAC_PI_2 * shape.radius / shape.thickness;
        Density {
            level,
            meridian: ((arc / 3.5).round() as usize).max(4),
            through_thickness: 2,
            grading: 3.0,
            rim_grading: 1.5,
        }
    }
}

fn arc(rho: f64, t0: f64, t1: f64) -> Curve {
    Curve::Arc {
        c: [0.0, 0.0],
        rho,
        theta0: t0,
        theta1: t1,
    }
}

fn line(a: Point, b: Point) -> Curve {
    Curve::Line { a, b }
}

/// The blocks of a shape at a density (see the module doc for the layout).
pub fn blocks(shape: &Shape, d: &Density) -> Vec<Block> {
    let a = shape.radius - 0.5 * shape.thickness;
    let b = shape.radius + 0.5 * shape.thickness;
    let m = d.level.max(1);
    let nt = m * d.through_thickness;
    let ns = m * d.meridian;
    let clamp = |yes: bool| {
        if yes && shape.clamped {
            Edge::Clamped
        } else {
            Edge::Free
        }
    };
    let st = shape.stem;
    let rim = d.rim_grading;
    let g = d.grading;
    if !st.is_present() {
        let t0 = shape.pole_angle;
        let cut = t0 > 0.0;
        return vec![Block {
            bottom: arc(a, t0, FRAC_PI_2),
            top: arc(b, t0, FRAC_PI_2),
            left: line([a * t0.sin(), a * t0.cos()], [b * t0.sin(), b * t0.cos()]),
            right: line([a, 0.0], [b, 0.0]),
            s_breaks: breaks(ns, if cut { g } else { 1.0 }, rim),
            t_breaks: breaks(nt, rim, rim),
            edges: [Edge::Free, Edge::Free, clamp(cut), Edge::Free],
        }];
    }
    let rs = st.radius;
    let (lin, lout) = (st.inner_length, st.outer_length);
    let (inner, outer) = (lin > 0.0, lout > 0.0);
    let ta = (rs / a).asin();
    let tb = (rs / b).asin();
    let za = (a * a - rs * rs).sqrt();
    let zb = (b * b - rs * rs).sqrt();
    let t_breaks = breaks(nt, if inner { g } else { rim }, if outer { g } else { rim });
    // stem and core: about one element per wall thickness at level 1
    let per_h = |len: f64| m * ((len / shape.thickness).round() as usize).max(1);
    let core_s = breaks(per_h(rs), 1.0, g);
    let mut out = vec![
        Block {
            bottom: arc(a, ta, FRAC_PI_2),
            top: arc(b, tb, FRAC_PI_2),
            left: line([rs, za], [rs, zb]),
            right: line([a, 0.0], [b, 0.0]),
            s_breaks: breaks(ns, g, rim),
            t_breaks: t_breaks.clone(),
            edges: [Edge::Free; 4],
        },
        Block {
            bottom: arc(a, 0.0, ta),
            top: arc(b, 0.0, tb),
            left: line([0.0, a], [0.0, b]),
            right: line([rs, za], [rs, zb]),
            s_breaks: core_s.clone(),
            t_breaks,
            edges: [Edge::Free; 4],
        },
    ];
    if inner {
        let z0 = a - lin;
        out.push(Block {
            bottom: line([0.0, z0], [rs, z0]),
            top: arc(a, 0.0, ta),
            left: line([0.0, z0], [0.0, a]),
            right: line([rs, z0], [rs, za]),
            s_breaks: core_s.clone(),
            t_breaks: breaks(per_h(lin), 1.0, g),
            edges: [clamp(true), Edge::Free, Edge::Free, Edge::Free],
        });
    }
    if outer {
        let z1 = b + lout;
        out.push(Block {
            bottom: arc(b, 0.0, tb),
            top: line([0.0, z1], [rs, z1]),
            left: line([0.0, b], [0.0, z1]),
            right: line([rs, zb], [rs, z1]),
            s_breaks: core_s,
            t_breaks: breaks(per_h(lout), g, 1.0),
            edges: [Edge::Free, clamp(true), Edge::Free, Edge::Free],
        });
    }
    out
}

/// Builds the mesh of a shape at a density.
pub fn mesh(shape: &Shape, d: &Density) -> Mesh {
    from_blocks(blocks(shape, d), shape.radius + shape.thickness)
}

/// Builds the mesh of given blocks (`scale`: a length of the body, for the merge tolerance).
pub fn from_blocks(blocks: Vec<Block>, scale: f64) -> Mesh {
    let tol = 1e-9 * scale;
    let cell = |p: Point| ((p[0] / tol).round() as i64, (p[1] / tol).round() as i64);
    let mut index: HashMap<(i64, i64), usize> = HashMap::new();
    let mut nodes: Vec<Point> = Vec::new();
    let mut clamped: Vec<bool> = Vec::new();
    let mut elements = Vec::new();
    let mut grid = Vec::new();
    for (bi, blk) in blocks.iter().enumerate() {
        let ns = blk.s_breaks.len() - 1;
        let nt = blk.t_breaks.len() - 1;
        let sv = half_points(&blk.s_breaks);
        let tv = half_points(&blk.t_breaks);
        let mut ids = vec![0usize; sv.len() * tv.len()];
        for (j, &t) in tv.iter().enumerate() {
            for (i, &s) in sv.iter().enumerate() {
                let p = blk.map(s, t).0;
                let on_clamped = (j == 0 && blk.edges[0] == Edge::Clamped)
                    || (j + 1 == tv.len() && blk.edges[1] == Edge::Clamped)
                    || (i == 0 && blk.edges[2] == Edge::Clamped)
                    || (i + 1 == sv.len() && blk.edges[3] == Edge::Clamped);
                let (ci, cj) = cell(p);
                let mut found = None;
                'search: for di in -1..=1 {
                    for dj in -1..=1 {
                        if let Some(&k) = index.get(&(ci + di, cj + dj)) {
                            let q = nodes[k];
                            if (q[0] - p[0]).abs() <= tol && (q[1] - p[1]).abs() <= tol {
                                found = Some(k);
                                break 'search;
                            }
                        }
                    }
                }
                let k = match found {
                    Some(k) => k,
                    None => {
                        nodes.push(p);
                        clamped.push(false);
                        index.insert((ci, cj), nodes.len() - 1);
                        nodes.len() - 1
                    }
                };
                clamped[k] |= on_clamped;
                ids[i + j * sv.len()] = k;
            }
        }
        let mut g = Vec::with_capacity(ns * nt);
        for j in 0..nt {
            for i in 0..ns {
                let mut en = [0usize; 9];
                for b in 0..3 {
                    for a in 0..3 {
                        en[a + 3 * b] = ids[(2 * i + a) + (2 * j + b) * sv.len()];
                    }
                }
                g.push(elements.len());
                elements.push(Element {
                    block: bi,
                    s: [blk.s_breaks[i], blk.s_breaks[i + 1]],
                    t: [blk.t_breaks[j], blk.t_breaks[j + 1]],
                    nodes: en,
                });
            }
        }
        grid.push(g);
    }
    let on_axis = nodes.iter().map(|p| p[0].abs() <= tol).collect();
    Mesh {
        blocks,
        nodes,
        elements,
        clamped,
        on_axis,
        grid,
    }
}

/// Breaks and their midpoints: the node parameters of quadratic elements.
fn half_points(b: &[f64]) -> Vec<f64> {
    let mut v = Vec::with_capacity(2 * b.len() - 1);
    for w in b.windows(2) {
        v.push(w[0]);
        v.push(0.5 * (w[0] + w[1]));
    }
    v.push(*b.last().expect("non-empty"));
    v
}

impl Mesh {
    /// The element of block `blk` containing the parameters `(s, t)` and the local coordinates
    /// `(xi, eta)` of the point in it.
    pub fn locate(&self, blk: usize, s: f64, t: f64) -> (usize, f64, f64) {
        let b = &self.blocks[blk];
        let find = |br: &[f64], x: f64| -> usize {
            let n = br.len() - 1;
            (0..n).find(|&i| x <= br[i + 1]).unwrap_or(n - 1)
        };
        let i = find(&b.s_breaks, s);
        let j = find(&b.t_breaks, t);
        let e = self.grid[blk][i + j * (b.s_breaks.len() - 1)];
        let el = &self.elements[e];
        let xi = 2.0 * (s - el.s[0]) / (el.s[1] - el.s[0]) - 1.0;
        let eta = 2.0 * (t - el.t[0]) / (el.t[1] - el.t[0]) - 1.0;
        (e, xi, eta)
    }
}

/// Checks that the fillets fit (the fillet meshing is not implemented yet, so any positive
/// fillet radius is rejected naming its field).
pub fn fillet_limits(
    _radius: f64,
    _thickness: f64,
    stem: &Stem,
) -> Result<(), hrg_model::ModelError> {
    for (field, v) in [
        ("inner_fillet_radius", stem.inner_fillet_radius),
        ("outer_fillet_radius", stem.outer_fillet_radius),
    ] {
        if v > 0.0 {
            return Err(hrg_model::ModelError::Parameter {
                field: field.into(),
                value: hrg_model::resonator::show(v),
                allowed: "0 (fillets are not meshed yet: sharp corners only)".into(),
            });
        }
    }
    Ok(())
}
