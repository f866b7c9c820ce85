//! The shifted operator `K - sigma M` factorised as a general sparse `L D L^T` in a
//! fill-reducing order (faer's supernodal Cholesky), for the many factors of the
//! coupled-harmonic solver.
//!
//! Definition. The pattern ([`Pattern`]) is the lower triangle of the element connectivity
//! of one harmonic's unknowns ([`crate::assembly::Dofs`]): `(i, j)` is in it when some
//! element holds both unknowns, the only entries the assembly can make non-zero. With it go
//! each element's positions in it (where the assembly adds its entries,
//! [`crate::assembly::assemble_on`]), a fill-reducing order (approximate minimum degree on the
//! graph of the nodes, each node's unknowns together) and the symbolic analysis (the
//! elimination tree and the supernodes); every harmonic with the same unknowns (the same axis
//! conditions: `m = 0`, `m = 1` and `m >= 2` each share theirs, [`crate::assembly`]) reuses it
//! ([`Patterns`]). `K` and `M` are assembled on it ([`Symmetric`]) and `K - sigma M` is
//! factorised `P A P^T = L D L^T` without pivoting (as the profile factorisation of
//! [`crate::skyline`]). By Sylvester's law of inertia the number of negative `d_j` is, in
//! any symmetric order, the number of eigenvalues of `K x = lambda M x` below `sigma`.
//!
//! Why both this and [`crate::skyline`]: the profile factorisation suits one harmonic of a
//! strip-like mesh and is what the axisymmetric analysis uses; the coupled solver factorises
//! two or more harmonics on every mesh of a sequence, where the minimum-degree order (about
//! half the profile's fill on the meshes with a stem) and supernodal blocks make a factor
//! about three times faster, and the matrices on the pattern hold about a fifth of the
//! profile's entries (measured on level 6 of the stemmed default resonator of the split
//! benchmark of `hrg-fem-imperfect`: 3.8 M profile entries per matrix against 0.8 M; that
//! benchmark fell from 2.23 s to 1.35 s with this module and the truncation on level 1).
//!
//! Requirements. The matrices are symmetric, assembled on the pattern of their unknowns.
//!
//! Reference. Amestoy, Davis & Duff, SIAM J. Matrix Anal. Appl. 17 (1996) (approximate minimum
//! degree); Liu, Ng & Peyton, SIAM J. Sci. Comput. 14 (1993) (supernodal Cholesky); Bathe,
//! *Finite element procedures* (1996), §11.4.3 (the Sturm sequence check).

use crate::assembly::Dofs;
use crate::error::FemError;
use crate::mesh::Mesh;
use crate::skyline::Csr;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::perm::PermRef;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::amd;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LdltRef, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
    factorize_symbolic_cholesky, supernodal,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, Mat, Par, Side};
use std::sync::{Arc, Mutex};

/// The analysed pattern of one set of unknowns (module doc).
#[derive(Debug)]
pub struct Pattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// `positions[729 e + 27 i + j]`: where the entry of the local unknowns `(i, j)` of
    /// element `e` goes (`i = 3 a + c`, node `a`, component `c`), for `g_i <= g_j`; `NONE`
    /// for a fixed component or `g_i > g_j`.
    positions: Vec<u32>,
    /// The unknowns it was made for.
    slots: Vec<crate::assembly::Slot>,
    symbolic: SymbolicCholesky<usize>,
}

/// The position of an entry the assembly does not make.
const NONE: u32 = u32::MAX;

impl Pattern {
    /// The pattern of the unknowns `dofs` on `mesh`, with each element's positions, ordered
    /// and analysed (module doc). The error: the analysis ran out of memory, or the pattern
    /// has `2^32` entries or more.
    pub fn new(mesh: &Mesh, dofs: &Dofs) -> Result<Pattern, FemError> {
        let n = dofs.count;
        let failed = || FemError::SparseAnalysis { unknowns: n };
        let globals = |el: &crate::mesh::Element| -> [Option<usize>; 27] {
            std::array::from_fn(|i| dofs.slots[3 * el.nodes[i / 3] + i % 3].map(|s| s.0))
        };
        let mut rows: Vec<Vec<usize>> = vec![Vec::new(); n];
        for el in &mesh.elements {
            let mut g: Vec<usize> = globals(el).into_iter().flatten().collect();
            g.sort_unstable();
            g.dedup();
            for (a, &j) in g.iter().enumerate() {
                rows[j].extend_from_slice(&g[a..]);
            }
        }
        let (col_ptr, row_idx) = compressed(rows);
        if u32::try_from(row_idx.len()).is_err() {
            return Err(failed());
        }
        let mut positions = vec![NONE; 729 * mesh.elements.len()];
        for (el, pos) in mesh.elements.iter().zip(positions.chunks_exact_mut(729)) {
            let g = globals(el);
            for (i, gi) in g.iter().enumerate() {
                let Some(gi) = *gi else { continue };
                let col = &row_idx[col_ptr[gi]..col_ptr[gi + 1]];
                for (j, gj) in g.iter().enumerate() {
                    if let Some(gj) = *gj
                        && gi <= gj
                    {
                        let k = col
                            .binary_search(&gj)
                            .expect("an element's pair is in its pattern");
                        pos[27 * i + j] = (col_ptr[gi] + k) as u32;
                    }
                }
            }
        }
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            ..Default::default()
        };
        let (fwd, inv) = node_order(mesh, dofs).ok_or_else(failed)?;
        let symbolic = factorize_symbolic_cholesky(
            sym,
            Side::Lower,
            SymmetricOrdering::Custom(PermRef::new_checked(&fwd, &inv, n)),
            params,
        )
        .map_err(|_| failed())?;
        Ok(Pattern {
            n,
            col_ptr,
            row_idx,
            positions,
            slots: dofs.slots.clone(),
            symbolic,
        })
    }

    /// Where the entry `(i, j)` of the local unknowns of element `e` goes ([`Pattern`]'s
    /// `positions`), `None` when the assembly makes none.
    #[inline]
    pub fn position(&self, e: usize, i: usize, j: usize) -> Option<usize> {
        let p = self.positions[729 * e + 27 * i + j];
        (p != NONE).then_some(p as usize)
    }

    /// `true` when this pattern was made for the unknowns `dofs`.
    pub fn fits(&self, dofs: &Dofs) -> bool {
        self.n == dofs.count && self.slots == dofs.slots
    }

    /// The number of stored entries of `L` (with the diagonal).
    pub fn factor_entries(&self) -> usize {
        self.symbolic.len_val()
    }
}

/// The patterns of one mesh, one per set of unknowns (`m = 0`, `1`, `>= 2`), made and
/// analysed by the first harmonic that needs each and shared by the others (also across
/// threads).
#[derive(Debug, Default)]
pub struct Patterns(Mutex<Vec<Arc<Pattern>>>);

impl Patterns {
    /// No pattern yet.
    pub fn new() -> Patterns {
        Patterns::default()
    }

    /// The pattern of the unknowns `dofs` on `mesh`: the one made before, or a new one.
    pub fn of(&self, mesh: &Mesh, dofs: &Dofs) -> Result<Arc<Pattern>, FemError> {
        let mut cache = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(p) = cache.iter().find(|p| p.fits(dofs)) {
            return Ok(p.clone());
        }
        let p = Arc::new(Pattern::new(mesh, dofs)?);
        cache.push(p.clone());
        Ok(p)
    }
}

/// A symmetric matrix on a [`Pattern`]: the values of its lower triangle, column by column.
#[derive(Clone, Debug)]
pub struct Symmetric {
    /// The pattern.
    pub pattern: Arc<Pattern>,
    /// The values, at the pattern's entries.
    pub values: Vec<f64>,
}

impl Symmetric {
    /// The zero matrix on `pattern`.
    pub fn zeros(pattern: Arc<Pattern>) -> Symmetric {
        let values = crate::skyline::written_zeros(pattern.row_idx.len());
        Symmetric { pattern, values }
    }

    /// Order.
    pub fn order(&self) -> usize {
        self.pattern.n
    }

    /// `a_ij` (zero outside the pattern).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        let p = &self.pattern;
        let rows = &p.row_idx[p.col_ptr[j]..p.col_ptr[j + 1]];
        rows.binary_search(&i)
            .map_or(0.0, |k| self.values[p.col_ptr[j] + k])
    }

    /// `y = A x`: each stored `a_ij` (`i >= j`) adds to `y_i` and, off the diagonal, to `y_j`.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        let p = &self.pattern;
        y.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..p.n {
            let (a, b) = (p.col_ptr[j], p.col_ptr[j + 1]);
            let xj = x[j];
            let mut acc = 0.0;
            for (&i, &v) in p.row_idx[a..b].iter().zip(&self.values[a..b]) {
                if i == j {
                    y[j] += v * xj;
                } else {
                    y[i] += v * xj;
                    acc += v * x[i];
                }
            }
            y[j] += acc;
        }
    }

    /// The non-zero entries in compressed rows, both triangles (for the many products of
    /// the mass: the consistent mass couples only equal components, a third of the pattern).
    pub fn to_csr(&self) -> Csr {
        let p = &self.pattern;
        // the columns' rows ascending: the rows of [`Csr::from_skyline`] (the same sums in the
        // products)
        Csr::from_lower(p.n, || {
            (0..p.n).flat_map(move |j| {
                (p.col_ptr[j]..p.col_ptr[j + 1])
                    .filter(|&k| self.values[k] != 0.0)
                    .map(move |k| (p.row_idx[k], j, self.values[k]))
            })
        })
    }
}

/// The compressed columns `(col_ptr, row_idx)` of the row lists `cols[j]` (each sorted and
/// deduplicated here).
fn compressed(mut cols: Vec<Vec<usize>>) -> (Vec<usize>, Vec<usize>) {
    let mut col_ptr = Vec::with_capacity(cols.len() + 1);
    let mut row_idx = Vec::new();
    col_ptr.push(0);
    for r in cols.iter_mut() {
        r.sort_unstable();
        r.dedup();
        row_idx.extend_from_slice(r);
        col_ptr.push(row_idx.len());
    }
    (col_ptr, row_idx)
}

/// The fill-reducing order of the unknowns: approximate minimum degree on the graph of the
/// nodes (an edge where two nodes share an element; three times fewer vertices and nine
/// times fewer edges than the unknowns' graph, whose order it gives up to the order within a
/// node), each node's unknowns numbered together. `(forward, inverse)`: `forward[k]` is the
/// unknown eliminated `k`-th.
fn node_order(mesh: &Mesh, dofs: &Dofs) -> Option<(Vec<usize>, Vec<usize>)> {
    let nn = mesh.nodes.len();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nn];
    for el in &mesh.elements {
        for &a in &el.nodes {
            adj[a].extend(el.nodes.iter().copied().filter(|&b| b >= a));
        }
    }
    let (col_ptr, row_idx) = compressed(adj);
    let graph = SymbolicSparseColMatRef::new_checked(nn, nn, &col_ptr, None, &row_idx);
    let (mut perm, mut perm_inv) = (vec![0usize; nn], vec![0usize; nn]);
    let mut mem = MemBuffer::try_new(amd::order_scratch::<usize>(nn, row_idx.len())).ok()?;
    amd::order(
        &mut perm,
        &mut perm_inv,
        graph,
        amd::Control::default(),
        MemStack::new(&mut mem),
    )
    .ok()?;
    let n = dofs.count;
    let mut fwd = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    for &node in &perm {
        for c in 0..3 {
            if let Some((g, _)) = dofs.slots[3 * node + c]
                && !seen[g]
            {
                seen[g] = true;
                fwd.push(g);
            }
        }
    }
    if fwd.len() != n {
        return None;
    }
    let mut inv = vec![0usize; n];
    for (k, &g) in fwd.iter().enumerate() {
        inv[g] = k;
    }
    Some((fwd, inv))
}

/// `P (K - sigma M) P^T = L D L^T` on a [`Pattern`] (module doc).
#[derive(Debug)]
pub struct SparseLdlt {
    pattern: Arc<Pattern>,
    values: Vec<f64>,
    /// The pivots `d_j`, in the elimination order.
    pivots: Vec<f64>,
}

impl SparseLdlt {
    /// Factorises `k - sigma m` (matrices on one pattern). The error names a zero pivot
    /// (`sigma` an eigenvalue of a leading block), as the profile factorisation's.
    pub fn new(k: &Symmetric, m: &Symmetric, sigma: f64) -> Result<SparseLdlt, FemError> {
        assert!(
            Arc::ptr_eq(&k.pattern, &m.pattern),
            "K and M on one pattern"
        );
        let pattern = k.pattern.clone();
        let a: Vec<f64> = k
            .values
            .iter()
            .zip(&m.values)
            .map(|(kv, mv)| kv - sigma * mv)
            .collect();
        let sym = SymbolicSparseColMatRef::new_checked(
            pattern.n,
            pattern.n,
            &pattern.col_ptr,
            None,
            &pattern.row_idx,
        );
        let a = SparseColMatRef::new(sym, &a);
        let s = &pattern.symbolic;
        let mut values = crate::skyline::written_zeros(s.len_val());
        let par = Par::Seq;
        let mut mem =
            MemBuffer::new(s.factorize_numeric_ldlt_scratch::<f64>(par, Default::default()));
        s.factorize_numeric_ldlt::<f64>(
            &mut values,
            a,
            Side::Lower,
            LdltRegularization::default(),
            par,
            MemStack::new(&mut mem),
            Default::default(),
        )
        .map_err(|e| {
            let faer::linalg::cholesky::ldlt::factor::LdltError::ZeroPivot { index } = e;
            FemError::NotPositiveDefinite {
                column: index,
                pivot: 0.0,
            }
        })?;
        let pivots = pivots(s, &values);
        if let Some((j, &d)) = pivots
            .iter()
            .enumerate()
            .find(|(_, d)| **d == 0.0 || !d.is_finite())
        {
            return Err(FemError::NotPositiveDefinite {
                column: j,
                pivot: d,
            });
        }
        Ok(SparseLdlt {
            pattern,
            values,
            pivots,
        })
    }

    /// Solves `A x_r = b_r` in place for each right-hand side.
    pub fn solve_many(&self, xs: &mut [&mut [f64]]) {
        let n = self.pattern.n;
        let k = xs.len();
        if k == 0 {
            return;
        }
        let mut rhs = Mat::<f64>::from_fn(n, k, |i, c| xs[c][i]);
        let s = &self.pattern.symbolic;
        let par = Par::Seq;
        let mut mem = MemBuffer::new(s.solve_in_place_scratch::<f64>(k, par));
        LdltRef::new(s, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs.as_mut(),
            par,
            MemStack::new(&mut mem),
        );
        for (c, x) in xs.iter_mut().enumerate() {
            for (i, xi) in x.iter_mut().enumerate().take(n) {
                *xi = rhs[(i, c)];
            }
        }
    }

    /// The pivots `d_j` in the elimination order.
    pub fn pivots(&self) -> &[f64] {
        &self.pivots
    }
}

/// The diagonal `D` of a supernodal `L D L^T`: the diagonals of the supernodes' leading
/// blocks.
fn pivots(s: &SymbolicCholesky<usize>, values: &[f64]) -> Vec<f64> {
    let SymbolicCholeskyRaw::Supernodal(sn) = s.raw() else {
        unreachable!("the analysis forces the supernodal factorisation")
    };
    let l = supernodal::SupernodalLdltRef::new(sn, values);
    let mut d = Vec::with_capacity(s.nrows());
    for i in 0..sn.n_supernodes() {
        let v = l.supernode(i).val();
        for c in 0..v.ncols() {
            d.push(v[(c, c)]);
        }
    }
    d
}
