//! Global stiffness and mass of harmonic `n`, with the axis regularity conditions and the
//! clamped faces.
//!
//! Definition. Each node carries `(U, V, W)`. On a clamped face all three vanish. On the axis
//! `r = 0` a smooth 3-D field must be single-valued: the Cartesian components
//! `u_x = U cos n phi cos phi - V sin n phi sin phi`, `u_y = U cos n phi sin phi + V sin n phi cos phi`
//! are independent of `phi` only if
//! - `n = 0`: `U = V = 0` (`W` free);
//! - `n = 1`: `U + V = 0` (then `u_x = U`, `u_y = 0`) and `u_z` single-valued needs `W = 0`;
//! - `n >= 2`: `U = V = W = 0`.
//!
//! The `n = 1` condition is imposed by one shared unknown, `V = -U`. Nodes are numbered in
//! reverse Cuthill-McKee order of the element graph, which keeps the profile of
//! [`crate::skyline`] small.
//!
//! Requirements. The mesh's axis nodes are those with `r = 0` to the merge tolerance.
//!
//! Reference. Axis conditions: Zienkiewicz & Taylor, vol. 2, §9.3; Cuthill & McKee, *Reducing
//! the bandwidth of sparse symmetric matrices*, ACM 1969; George & Liu, *Computer solution of
//! large sparse positive definite systems* (1981), §4.3 (RCM).

use crate::element::{Material, ShapeTable, matrices_into};
use crate::mesh::Mesh;
use crate::skyline::Skyline;
use crate::sparse::{Pattern, Symmetric};
use std::collections::VecDeque;
use std::sync::Arc;

/// Where one nodal component goes: a global unknown with a sign, or nowhere (zero).
pub type Slot = Option<(usize, f64)>;

/// The map from nodal components to unknowns.
#[derive(Clone, Debug)]
pub struct Dofs {
    /// `slots[3 k + c]` for node `k`, component `c` (`0: U`, `1: V`, `2: W`).
    pub slots: Vec<Slot>,
    /// Number of unknowns.
    pub count: usize,
}

impl Dofs {
    /// The nodal values `(U, V, W)` of node `k` from the global vector `x`.
    pub fn nodal(&self, x: &[f64], k: usize) -> [f64; 3] {
        let mut v = [0.0; 3];
        for (c, vc) in v.iter_mut().enumerate() {
            if let Some((g, s)) = self.slots[3 * k + c] {
                *vc = s * x[g];
            }
        }
        v
    }
}

/// Reverse Cuthill-McKee order of the nodes (element adjacency); `order[i]` is the node
/// numbered `i`.
pub fn rcm(mesh: &Mesh) -> Vec<usize> {
    let nn = mesh.nodes.len();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nn];
    for el in &mesh.elements {
        for &a in &el.nodes {
            for &b in &el.nodes {
                if a != b {
                    adj[a].push(b);
                }
            }
        }
    }
    for a in adj.iter_mut() {
        a.sort_unstable();
        a.dedup();
    }
    let bfs = |start: usize, visited: &mut Vec<bool>, out: &mut Vec<usize>| {
        let mut q = VecDeque::new();
        q.push_back(start);
        visited[start] = true;
        while let Some(v) = q.pop_front() {
            out.push(v);
            let mut nb: Vec<usize> = adj[v].iter().copied().filter(|&w| !visited[w]).collect();
            nb.sort_by_key(|&w| adj[w].len());
            for w in nb {
                visited[w] = true;
                q.push_back(w);
            }
        }
    };
    let mut visited = vec![false; nn];
    let mut order = Vec::with_capacity(nn);
    while order.len() < nn {
        let seed = (0..nn)
            .filter(|&v| !visited[v])
            .min_by_key(|&v| adj[v].len())
            .expect("an unvisited node");
        // pseudo-peripheral start: the last node of a BFS from the seed
        let mut tmp_vis = visited.clone();
        let mut tmp = Vec::new();
        bfs(seed, &mut tmp_vis, &mut tmp);
        let start = *tmp.last().expect("non-empty");
        bfs(start, &mut visited, &mut order);
    }
    order.reverse();
    order
}

/// The unknowns of harmonic `n` (module doc conditions), numbered in RCM node order.
pub fn dofs(mesh: &Mesh, n: u32) -> Dofs {
    let nn = mesh.nodes.len();
    let mut slots: Vec<Slot> = vec![None; 3 * nn];
    let mut count = 0;
    for k in rcm(mesh) {
        if mesh.clamped[k] {
            continue;
        }
        let mut next = || {
            count += 1;
            count - 1
        };
        if mesh.on_axis[k] {
            match n {
                0 => slots[3 * k + 2] = Some((next(), 1.0)),
                1 => {
                    let g = next();
                    slots[3 * k] = Some((g, 1.0));
                    slots[3 * k + 1] = Some((g, -1.0));
                }
                _ => {}
            }
        } else {
            for c in 0..3 {
                slots[3 * k + c] = Some((next(), 1.0));
            }
        }
    }
    Dofs { slots, count }
}

/// The assembled problem of one harmonic.
#[derive(Clone, Debug)]
pub struct System {
    /// Harmonic `n`.
    pub n: u32,
    /// Unknowns.
    pub dofs: Dofs,
    /// Stiffness `K`.
    pub k: Skyline,
    /// Mass `M`.
    pub m: Skyline,
}

/// Assembles `K` and `M` of harmonic `n` with the `q x q` Gauss rule.
pub fn assemble(mesh: &Mesh, n: u32, mat: &Material, q: usize) -> System {
    let dofs = dofs(mesh, n);
    let first = profile(mesh, &dofs);
    assemble_in(mesh, dofs, first, n, mat, q)
}

/// The first row of each column of the profile of `K` and `M` (the lowest unknown that shares
/// an element with it): what [`Skyline::zeros`] allocates, known before any entry is computed.
pub fn profile(mesh: &Mesh, dofs: &Dofs) -> Vec<usize> {
    let mut first: Vec<usize> = (0..dofs.count).collect();
    let elem_slots = |nodes: &[usize; 9]| -> Vec<Slot> {
        let mut v = Vec::with_capacity(27);
        for &k in nodes {
            for c in 0..3 {
                v.push(dofs.slots[3 * k + c]);
            }
        }
        v
    };
    for el in &mesh.elements {
        let s = elem_slots(&el.nodes);
        let lo = s.iter().flatten().map(|&(g, _)| g).min();
        if let Some(lo) = lo {
            for &(g, _) in s.iter().flatten() {
                first[g] = first[g].min(lo);
            }
        }
    }
    first
}

/// Assembles `K` and `M` of harmonic `n` on the unknowns `dofs` and the profile `first`
/// ([`profile`]).
pub fn assemble_in(
    mesh: &Mesh,
    dofs: Dofs,
    first: Vec<usize>,
    n: u32,
    mat: &Material,
    q: usize,
) -> System {
    let mut k = Skyline::zeros(first.clone());
    let mut m = Skyline::zeros(first);
    for_each_entry(mesh, &dofs, n, mat, q, |e| {
        k.add(e.gi, e.gj, e.k);
        if let Some(v) = e.m {
            m.add(e.gi, e.gj, v);
        }
    });
    System { n, dofs, k, m }
}

/// Assembles `K` and `M` of harmonic `n` on the sparse pattern of its unknowns `dofs`
/// ([`crate::sparse::Pattern`], made for these unknowns): the same sums of element entries as
/// [`assemble_in`], in the same order, stored only where an element makes an entry.
pub fn assemble_on(
    mesh: &Mesh,
    dofs: &Dofs,
    pattern: Arc<Pattern>,
    n: u32,
    mat: &Material,
    q: usize,
) -> (Symmetric, Symmetric) {
    assert!(pattern.fits(dofs), "the pattern of these unknowns");
    let mut k = Symmetric::zeros(pattern.clone());
    let mut m = Symmetric::zeros(pattern.clone());
    for_each_entry(mesh, dofs, n, mat, q, |e| {
        let p = pattern
            .position(e.element, e.i, e.j)
            .expect("an element's entry is in its pattern");
        k.values[p] += e.k;
        if let Some(v) = e.m {
            m.values[p] += v;
        }
    });
    (k, m)
}

/// One element's contribution to an entry of the upper triangle, `g_i <= g_j`.
struct Entry {
    /// The element.
    element: usize,
    /// The local unknowns (`3 a + c`: node `a`, component `c`).
    i: usize,
    j: usize,
    /// The global unknowns.
    gi: usize,
    gj: usize,
    /// The stiffness entry, with the signs of the slots.
    k: f64,
    /// The consistent-mass entry (the scalar mass on equal components), `None` for
    /// different components.
    m: Option<f64>,
}

/// Computes each element's matrices with the `q x q` Gauss rule and hands every entry it makes
/// in the upper triangle of `K` and `M` to `add`, element by element.
fn for_each_entry(
    mesh: &Mesh,
    dofs: &Dofs,
    n: u32,
    mat: &Material,
    q: usize,
    mut add: impl FnMut(Entry),
) {
    let table = ShapeTable::new(q);
    let mut ke = [0.0; 729];
    let mut me = [0.0; 81];
    let mut s: [Slot; 27] = [None; 27];
    for (element, el) in mesh.elements.iter().enumerate() {
        matrices_into(&mesh.blocks[el.block], el, n, mat, &table, &mut ke, &mut me);
        for (a, &node) in el.nodes.iter().enumerate() {
            for c in 0..3 {
                s[3 * a + c] = dofs.slots[3 * node + c];
            }
        }
        for (i, si) in s.iter().enumerate() {
            let Some((gi, sgi)) = *si else { continue };
            let (a, c) = (i / 3, i % 3);
            for (j, sj) in s.iter().enumerate() {
                let Some((gj, sgj)) = *sj else { continue };
                if gi > gj {
                    continue;
                }
                let sign = sgi * sgj;
                add(Entry {
                    element,
                    i,
                    j,
                    gi,
                    gj,
                    k: sign * ke[i * 27 + j],
                    m: (j % 3 == c).then(|| sign * me[a * 9 + j / 3]),
                });
            }
        }
    }
}
