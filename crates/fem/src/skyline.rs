//! Symmetric matrices in profile (skyline) storage and their `L D L^T` factorisation.
//!
//! Definition. Column `j` of the upper triangle is stored from its first structurally non-zero
//! row `f_j` down to the diagonal. `A = L D L^T` is computed column by column (Crout, "active
//! column" form): for `f_j <= i < j`, `g_ij = a_ij - sum_{k = max(f_i, f_j)}^{i-1} l_ki g_kj`,
//! `l_ij = g_ij / d_i`, and `d_j = a_jj - sum_i l_ij g_ij`. The fill stays inside the profile,
//! so storage and work are `O(N b)` and `O(N b^2)` for a mean column height `b`; with the
//! reverse Cuthill-McKee node order of [`crate::assembly`] the long, thin meridian section has
//! `b` of a few element layers, far below any dense `O(N^3)` route.
//!
//! Why this and a general sparse Cholesky ([`crate::sparse`], faer's): on a strip-like 2-D
//! mesh the profile of the RCM order is within a small factor of a minimum-degree fill, the
//! code is a few dozen lines, checked in the tests against nalgebra's dense Cholesky, and it
//! serves the axisymmetric analysis, which factorises one harmonic a few times. The
//! coupled-harmonic solver of `hrg-fem-imperfect` factorises several harmonics on every mesh
//! of a sequence; there the minimum-degree order and supernodal blocks of [`crate::sparse`]
//! pay (about half the fill on the meshes with a stem, a third of the time per factor).
//! [`Factor`] holds either, with the same solves and the same inertia.
//!
//! Requirements. The matrix is symmetric; the factorisation reports a non-positive pivot
//! (a matrix that is not positive definite) as an error. The indefinite variant (for the
//! Sturm count of `K - mu M`) reports only a zero pivot.
//!
//! Reference. Bathe, *Finite element procedures* (1996), §8.2.3 (the active-column solver);
//! Felippa, *Solution of linear equations with skyline-stored symmetric matrix*, Comput.
//! Struct. 5 (1975).

use crate::error::FemError;

/// `sum a_i b_i` with four partial sums (lets the compiler use SIMD lanes).
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; 4];
    let ca = a.chunks_exact(4);
    let cb = b.chunks_exact(4);
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        acc[0] += x[0] * y[0];
        acc[1] += x[1] * y[1];
        acc[2] += x[2] * y[2];
        acc[3] += x[3] * y[3];
    }
    let mut tail = 0.0;
    for (x, y) in ra.iter().zip(rb) {
        tail += x * y;
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3]) + tail
}

/// `len` zeros written by the process (a `memset`), not taken from the allocator's zeroed pages.
///
/// Why: `vec![0.0; len]` of a large vector maps untouched pages, which the assembly's first
/// `+=` reads (mapping the shared zero page) and then writes (a copy-on-write fault that flushes
/// the other threads' TLBs, an inter-processor interrupt per page). Writing the zeros first
/// faults each page in once, without the flush; on this 2-core machine that halved the time of
/// the assembly.
pub fn written_zeros(len: usize) -> Vec<f64> {
    let mut v: Vec<f64> = Vec::with_capacity(len);
    // opaque to the optimiser, so that allocation and fill are not folded into a zeroed
    // allocation again
    std::hint::black_box(v.as_mut_ptr());
    v.resize(len, 0.0);
    v
}

/// A symmetric matrix in profile storage.
#[derive(Clone, Debug)]
pub struct Skyline {
    /// Order.
    pub n: usize,
    /// First stored row of each column.
    pub first: Vec<usize>,
    /// Start of each column in `values` (length `n + 1`).
    pub start: Vec<usize>,
    /// Column `j` holds rows `first[j] ..= j`.
    pub values: Vec<f64>,
}

impl Skyline {
    /// A zero matrix with the profile given by the first row of each column.
    pub fn zeros(first: Vec<usize>) -> Skyline {
        let n = first.len();
        let mut start = Vec::with_capacity(n + 1);
        let mut acc = 0;
        start.push(0);
        for (j, &f) in first.iter().enumerate() {
            acc += j + 1 - f;
            start.push(acc);
        }
        Skyline {
            n,
            first,
            start,
            values: written_zeros(acc),
        }
    }

    /// Adds `v` to `a_ij` (and, by symmetry, `a_ji`); `(i, j)` must lie in the profile.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (i, j) = if i <= j { (i, j) } else { (j, i) };
        debug_assert!(i >= self.first[j]);
        self.values[self.start[j] + i - self.first[j]] += v;
    }

    /// `a_ij` (zero outside the profile).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i <= j { (i, j) } else { (j, i) };
        if i < self.first[j] {
            0.0
        } else {
            self.values[self.start[j] + i - self.first[j]]
        }
    }

    /// `y = A x`.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..self.n {
            let f = self.first[j];
            let col = &self.values[self.start[j]..self.start[j + 1]];
            let (off, diag) = col.split_at(col.len() - 1);
            let xj = x[j];
            let acc = dot(off, &x[f..j]);
            y[f..j]
                .iter_mut()
                .zip(off)
                .for_each(|(yi, a)| *yi += a * xj);
            y[j] += acc + diag[0] * xj;
        }
    }

    /// `self - sigma * other` (same profile).
    pub fn shifted(&self, other: &Skyline, sigma: f64) -> Skyline {
        let mut out = self.clone();
        for (a, b) in out.values.iter_mut().zip(&other.values) {
            *a -= sigma * b;
        }
        out
    }

    /// `self - sigma * other` (same profile), in place.
    pub fn shift(mut self, other: &Skyline, sigma: f64) -> Skyline {
        for (a, b) in self.values.iter_mut().zip(&other.values) {
            *a -= sigma * b;
        }
        self
    }

    /// Factorises `A = L D L^T` in place (module doc); the error names the column whose pivot
    /// is not positive.
    pub fn factor(self) -> Result<Factor, FemError> {
        self.factor_with(|d| d > 0.0)
    }

    /// Factorises a symmetric matrix that need not be definite, `A = L D L^T` without
    /// pivoting, for its inertia ([`Factor::negative_pivots`]): by Sylvester's law of inertia
    /// the number of negative `d_j` of `K - mu M` is the number of eigenvalues of
    /// `K x = lambda M x` below `mu` (the Sturm sequence check; Bathe, *Finite element
    /// procedures*, §11.4.3). The error names a zero (or non-finite) pivot: `mu` is then an
    /// eigenvalue of a leading block, and a shift a little away gives the count.
    pub fn factor_indefinite(self) -> Result<Factor, FemError> {
        self.factor_with(|d| d != 0.0)
    }

    /// The Crout factorisation of the module doc, in place.
    fn factor_with(mut self, admissible: impl Fn(f64) -> bool) -> Result<Factor, FemError> {
        let n = self.n;
        let mut diag = vec![0.0; n];
        for j in 0..n {
            let fj = self.first[j];
            let sj = self.start[j];
            // g_ij for i in fj..j (in place in column j)
            for i in fj..j {
                let fi = self.first[i];
                let m = fi.max(fj);
                if m < i {
                    let si = self.start[i];
                    let li = &self.values[si + (m - fi)..si + (i - fi)];
                    let gj = &self.values[sj + (m - fj)..sj + (i - fj)];
                    let d = dot(li, gj);
                    self.values[sj + (i - fj)] -= d;
                }
            }
            let mut d = self.values[sj + (j - fj)];
            let col = &mut self.values[sj..sj + (j - fj)];
            for (v, di) in col.iter_mut().zip(&diag[fj..j]) {
                let g = *v;
                let l = g / di;
                d -= l * g;
                *v = l;
            }
            if !(admissible(d) && d.is_finite()) {
                return Err(FemError::NotPositiveDefinite {
                    column: j,
                    pivot: d,
                });
            }
            diag[j] = d;
            self.values[sj + (j - fj)] = 1.0;
        }
        Ok(Factor {
            kind: Kind::Profile { l: self, d: diag },
        })
    }
}

/// A symmetric matrix in compressed sparse rows (both triangles, exact zeros of the profile
/// dropped): the mass matrix in Lanczos, where only `y = A x` is needed. The consistent mass
/// couples a node only with the nodes of its elements, and only equal components, so it has
/// a small fraction of the profile's entries.
#[derive(Clone, Debug)]
pub struct Csr {
    /// Order.
    pub n: usize,
    /// Start of each row in `cols`/`values` (length `n + 1`).
    pub rows: Vec<usize>,
    /// Column of each entry.
    pub cols: Vec<u32>,
    /// Values.
    pub values: Vec<f64>,
}

impl Csr {
    /// The non-zero entries of a profile matrix.
    pub fn from_skyline(a: &Skyline) -> Csr {
        Csr::from_lower(a.n, || {
            (0..a.n).flat_map(move |j| {
                let col = &a.values[a.start[j]..a.start[j + 1]];
                col.iter()
                    .enumerate()
                    .filter(|(_, v)| **v != 0.0)
                    .map(move |(k, &v)| (a.first[j] + k, j, v))
            })
        })
    }

    /// The symmetric matrix of order `n` whose lower triangle is the entries `(i, j, a_ij)`,
    /// `i >= j`, column by column with ascending rows (`entries` gives them anew on each
    /// call: once to count, once to fill). Row `r` then receives the columns `j < r` in turn,
    /// and then its own column's rows `i >= r`: its columns come out ascending.
    pub fn from_lower<I: Iterator<Item = (usize, usize, f64)>>(
        n: usize,
        entries: impl Fn() -> I,
    ) -> Csr {
        let mut count = vec![0usize; n + 1];
        for (i, j, _) in entries() {
            count[i + 1] += 1;
            if i != j {
                count[j + 1] += 1;
            }
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let rows = count.clone();
        let nnz = rows[n];
        let mut cols = vec![0u32; nnz];
        let mut values = vec![0.0; nnz];
        let mut next = count;
        for (i, j, v) in entries() {
            cols[next[i]] = j as u32;
            values[next[i]] = v;
            next[i] += 1;
            if i != j {
                cols[next[j]] = i as u32;
                values[next[j]] = v;
                next[j] += 1;
            }
        }
        Csr {
            n,
            rows,
            cols,
            values,
        }
    }

    /// `y = A x`.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.n) {
            let (a, b) = (self.rows[i], self.rows[i + 1]);
            *yi = self.cols[a..b]
                .iter()
                .zip(&self.values[a..b])
                .map(|(&c, v)| v * x[c as usize])
                .sum();
        }
    }
}

/// `A = L D L^T`: unit `L` in the profile of `A` ([`Skyline::factor`]), or a general sparse
/// `L` in a fill-reducing order ([`Factor::sparse`], [`crate::sparse`]).
#[derive(Debug)]
pub struct Factor {
    kind: Kind,
}

#[derive(Debug)]
enum Kind {
    Profile { l: Skyline, d: Vec<f64> },
    Sparse(crate::sparse::SparseLdlt),
}

impl Factor {
    /// `K - sigma M` factorised on the sparse pattern of `K` and `M` ([`crate::sparse`]).
    pub fn sparse(
        k: &crate::sparse::Symmetric,
        m: &crate::sparse::Symmetric,
        sigma: f64,
    ) -> Result<Factor, FemError> {
        Ok(Factor {
            kind: Kind::Sparse(crate::sparse::SparseLdlt::new(k, m, sigma)?),
        })
    }

    /// Solves `A x = b` in place.
    pub fn solve(&self, x: &mut [f64]) {
        let (l, d) = match &self.kind {
            Kind::Profile { l, d } => (l, d),
            Kind::Sparse(s) => return s.solve_many(&mut [x]),
        };
        for j in 0..l.n {
            let f = l.first[j];
            let col = &l.values[l.start[j]..l.start[j + 1] - 1];
            let d = dot(col, &x[f..j]);
            x[j] -= d;
        }
        for (xj, d) in x.iter_mut().zip(d) {
            *xj /= d;
        }
        for j in (0..l.n).rev() {
            let f = l.first[j];
            let xj = x[j];
            let col = &l.values[l.start[j]..l.start[j + 1] - 1];
            for (xi, a) in x[f..j].iter_mut().zip(col) {
                *xi -= a * xj;
            }
        }
    }

    /// Solves `A x_r = b_r` in place for several right-hand sides: for each the arithmetic
    /// of [`Factor::solve`] (the same results), the factor's columns read once for all of
    /// them instead of once per side (the solve is bound by the memory traffic of `L`).
    pub fn solve_many(&self, xs: &mut [&mut [f64]]) {
        let (l, d) = match &self.kind {
            Kind::Profile { l, d } => (l, d),
            Kind::Sparse(s) => return s.solve_many(xs),
        };
        substitute(l, d, xs)
    }

    /// The pivots `d_j` (of the sparse factor: in its elimination order).
    pub fn pivots(&self) -> &[f64] {
        match &self.kind {
            Kind::Profile { d, .. } => d,
            Kind::Sparse(s) => s.pivots(),
        }
    }

    /// The first negative pivot `(j, d_j)` in the elimination order, if any (a factor of a
    /// matrix that is not positive definite).
    pub fn first_negative_pivot(&self) -> Option<(usize, f64)> {
        self.pivots()
            .iter()
            .enumerate()
            .find(|(_, d)| **d < 0.0)
            .map(|(j, &d)| (j, d))
    }

    /// The number of negative pivots (the inertia; [`Skyline::factor_indefinite`]).
    pub fn negative_pivots(&self) -> usize {
        self.pivots().iter().filter(|&&d| d < 0.0).count()
    }
}

/// The forward, diagonal and backward substitutions of [`Factor::solve_many`].
fn substitute(l: &Skyline, diag: &[f64], xs: &mut [&mut [f64]]) {
    for j in 0..l.n {
        let f = l.first[j];
        let col = &l.values[l.start[j]..l.start[j + 1] - 1];
        for x in xs.iter_mut() {
            let d = dot(col, &x[f..j]);
            x[j] -= d;
        }
    }
    for x in xs.iter_mut() {
        for (xj, d) in x.iter_mut().zip(diag) {
            *xj /= d;
        }
    }
    for j in (0..l.n).rev() {
        let f = l.first[j];
        let col = &l.values[l.start[j]..l.start[j + 1] - 1];
        for x in xs.iter_mut() {
            let xj = x[j];
            for (xi, a) in x[f..j].iter_mut().zip(col) {
                *xi -= a * xj;
            }
        }
    }
}
