//! Meridian bases for the Rayleigh-Ritz method.
//!
//! Definition. For a profile `P` of the model's list, the basis functions are
//! `φ_k(θ) = s_P(θ) P_k(ξ)`, `k = 0 .. N-1`, with `P_k` the Legendre polynomials in the mapped
//! variable `ξ = 2(θ - θ0)/(π/2 - θ0) - 1 ∈ [-1, 1]` (orthogonal, so the Ritz matrices stay
//! well conditioned as `N` grows) and an edge factor `s_P`:
//! - closed pole (`θ0 = 0`): `s = sin^(n-1) θ` for the tangential fields `u, v, x, y` and
//!   `s = sin^n θ` for `w`, the regularity of a smooth displacement of harmonic `n` at the pole
//!   (`u, v ~ θ^(n-1)`, `w ~ θ^n`); every term of the energies is then bounded;
//! - clamped cut (`θ0 > 0`): `s = (θ - θ0)` for `u, v, x, y` (and `w` of the shear-deformable
//!   model) and `s = (θ - θ0)²` for the Kirchhoff-Love `w` (`u = v = w = ∂w/∂θ = 0`);
//! - the rim `θ = π/2` is free (no factor; the natural boundary conditions follow from the
//!   minimisation).
//!
//! The variable `ξ` is either the linear image of `θ` or, for the shear-deformable model, an
//! exponentially stretched one ([`Basis::theta_of`]) that clusters resolution at the free rim
//! (edge layer of width `h/(R√(12 k_s))`) and, at a clamped cut, also at the cut: with the rim
//! stretch alone the cut end is `β` times coarser than with the linear map, and the clamped
//! edge layers (transverse shear, width `~h`; bending, width `~√(R h)`) converge slowly there
//! (3e-7 at 64 functions for `R/h = 60`, `θ0 = 20°`), so the map is composed with a second
//! exponential stretch towards the cut ([`cut_stretch`]).
//!
//! A second kind of basis holds given exact profiles (one function per profile, e.g.
//! Rayleigh's inextensional functions): the Ritz method restricted to that subspace.
//!
//! Reference. Leissa, *Vibration of shells* (1973) ch. 2 (Ritz method for shells); Boyd,
//! *Chebyshev and Fourier spectral methods* (2001) ch. 2 (Legendre bases, geometric convergence).

use hrg_algebra::ThetaFn;
use std::f64::consts::FRAC_PI_2;

/// How the cap edge at `θ0` is supported.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Edge {
    /// A closed pole (`θ0 = 0`): regularity of harmonic `n`.
    ClosedPole,
    /// A cut at `θ0 > 0` (radians), clamped.
    Clamped(f64),
}

impl Edge {
    /// The edge of a resonator with pole angle `θ0` (radians).
    pub fn of_pole_angle(theta0: f64) -> Self {
        if theta0 == 0.0 {
            Edge::ClosedPole
        } else {
            Edge::Clamped(theta0)
        }
    }

    /// `θ0`.
    pub fn theta0(self) -> f64 {
        match self {
            Edge::ClosedPole => 0.0,
            Edge::Clamped(t) => t,
        }
    }
}

/// A basis for every profile of a model.
#[derive(Clone, Debug, PartialEq)]
pub enum Basis {
    /// Edge factor times Legendre polynomials of degree `< size`.
    Legendre {
        /// Functions per profile.
        size: usize,
        /// Edge support.
        edge: Edge,
        /// Mode number (the pole regularity exponents).
        n: u32,
        /// Per profile: the exponent of the edge factor.
        exponents: Vec<i32>,
        /// Stretching `β` of the map towards the rim (0: linear map).
        stretch: f64,
        /// Stretching `γ` of the map towards the cut `θ0` (0: none).
        cut_stretch: f64,
    },
    /// Given exact profiles: per profile, its functions (and their derivatives up to 2).
    Profiles {
        /// `[profile][function][derivative order]`.
        functions: Vec<Vec<[ThetaFn; 3]>>,
        /// Edge (for the interval).
        edge: Edge,
    },
}

impl Basis {
    /// The Legendre basis for the fields of a model (`fields`: `u, v, w[, x, y]`).
    pub fn legendre(size: usize, edge: Edge, n: u32, fields: &[&str], kirchhoff: bool) -> Self {
        let exponents = fields
            .iter()
            .map(|f| {
                let normal = *f == "w";
                match edge {
                    Edge::ClosedPole => n as i32 - 1 + normal as i32,
                    Edge::Clamped(_) => 1 + (normal && kirchhoff) as i32,
                }
            })
            .collect();
        Basis::Legendre {
            size,
            edge,
            n,
            exponents,
            stretch: 0.0,
            cut_stretch: 0.0,
        }
    }

    /// The same basis with the map stretched towards the rim by `β` (see [`Basis::theta_of`]).
    pub fn stretched(mut self, beta: f64) -> Self {
        if let Basis::Legendre { stretch, .. } = &mut self {
            *stretch = beta;
        }
        self
    }

    /// The same basis with the map stretched towards the cut by `γ` (see [`Basis::theta_of`]).
    pub fn cut_stretched(mut self, gamma: f64) -> Self {
        if let Basis::Legendre { cut_stretch, .. } = &mut self {
            *cut_stretch = gamma;
        }
        self
    }

    /// The same basis with `size` functions per profile (a Legendre basis; a
    /// [`Basis::Profiles`] is returned unchanged).
    pub fn with_size(&self, size: usize) -> Self {
        let mut b = self.clone();
        if let Basis::Legendre { size: s, .. } = &mut b {
            *s = size;
        }
        b
    }

    /// The stretching `γ` towards the cut (0: none).
    pub fn cut_stretch(&self) -> f64 {
        match self {
            Basis::Legendre { cut_stretch, .. } => *cut_stretch,
            Basis::Profiles { .. } => 0.0,
        }
    }

    /// The stretching `β` (0 for the linear map).
    pub fn stretch(&self) -> f64 {
        match self {
            Basis::Legendre { stretch, .. } => *stretch,
            Basis::Profiles { .. } => 0.0,
        }
    }

    /// The map of the basis variable `s ∈ [-1, 1]` to `θ ∈ [θ0, π/2]` and `dθ/ds`.
    ///
    /// Linear for `β = 0`: `θ = θ0 + L (1 + s)/2`, `L = π/2 - θ0`. For `β > 0` the map
    /// clusters towards the rim (for the edge layer of the shear-deformable model):
    /// `θ = θ0 + L [1 - (e^(β(1-s)/2) - 1)/(e^β - 1)]`, so that `s = 1` is the rim and
    /// `dθ/ds = L β / (2 (e^β - 1))` there, `(e^β - 1)/β` times finer than at the pole end.
    /// With a cut stretch `γ > 0` that rim map is applied to
    /// `σ = -1 + 2 (e^(γ(1+s)/2) - 1)/(e^γ - 1)` instead of `s` (`dσ/ds = γ e^(γ(1+s)/2)/(e^γ - 1)`,
    /// `γ/(e^γ - 1)` at `s = -1`): a composition of two entire maps, so a function analytic in
    /// `θ` stays analytic in `s` and the Legendre series keeps its geometric convergence
    /// (Boyd 2001, ch. 16-17, mapped coordinates; Tee and Trefethen 2006 for maps that cluster
    /// at an edge layer).
    pub fn theta_of(&self, s: f64) -> (f64, f64) {
        let gamma = self.cut_stretch();
        if gamma == 0.0 {
            return self.rim_theta_of(s);
        }
        let e = gamma.exp_m1();
        let x = (0.5 * gamma * (1.0 + s)).exp();
        let sigma = -1.0 + 2.0 * (x - 1.0) / e;
        let (theta, dtheta) = self.rim_theta_of(sigma);
        (theta, dtheta * gamma * x / e)
    }

    fn rim_theta_of(&self, s: f64) -> (f64, f64) {
        let theta0 = self.edge().theta0();
        let len = FRAC_PI_2 - theta0;
        let beta = self.stretch();
        if beta == 0.0 {
            (theta0 + 0.5 * len * (1.0 + s), 0.5 * len)
        } else {
            let e = beta.exp_m1();
            let x = (0.5 * beta * (1.0 - s)).exp();
            (
                theta0 + len * (1.0 - (x - 1.0) / e),
                len * 0.5 * beta * x / e,
            )
        }
    }

    /// `(s, ds/dθ, d²s/dθ²)` at `θ` (the inverse of [`Basis::theta_of`]).
    pub fn coordinate(&self, theta: f64) -> [f64; 3] {
        let [sigma, d1, d2] = self.rim_coordinate(theta);
        let gamma = self.cut_stretch();
        if gamma == 0.0 {
            return [sigma, d1, d2];
        }
        let e = gamma.exp_m1();
        let q = 1.0 + 0.5 * (1.0 + sigma) * e;
        let (s1, s2) = (e / (gamma * q), -e * e / (2.0 * gamma * q * q));
        [-1.0 + 2.0 / gamma * q.ln(), s1 * d1, s2 * d1 * d1 + s1 * d2]
    }

    fn rim_coordinate(&self, theta: f64) -> [f64; 3] {
        let theta0 = self.edge().theta0();
        let len = FRAC_PI_2 - theta0;
        let beta = self.stretch();
        if beta == 0.0 {
            [2.0 * (theta - theta0) / len - 1.0, 2.0 / len, 0.0]
        } else {
            let e = beta.exp_m1();
            let y = 1.0 - (theta - theta0) / len;
            let q = 1.0 + y * e;
            [
                1.0 - 2.0 / beta * q.ln(),
                2.0 * e / (beta * len * q),
                2.0 * e * e / (beta * len * len * q * q),
            ]
        }
    }

    /// One function per profile (an exact subspace).
    pub fn profiles(profiles: &[ThetaFn], edge: Edge) -> Self {
        Basis::Profiles {
            functions: profiles
                .iter()
                .map(|f| {
                    let d1 = f.d_theta();
                    let d2 = d1.d_theta();
                    vec![[f.clone(), d1, d2]]
                })
                .collect(),
            edge,
        }
    }

    /// The edge.
    pub fn edge(&self) -> Edge {
        match self {
            Basis::Legendre { edge, .. } | Basis::Profiles { edge, .. } => *edge,
        }
    }

    /// Number of functions of profile `p`.
    pub fn len(&self, p: usize) -> usize {
        match self {
            Basis::Legendre { size, .. } => *size,
            Basis::Profiles { functions, .. } => functions[p].len(),
        }
    }

    /// `true` when profile `p` has no function.
    pub fn is_empty(&self, p: usize) -> bool {
        self.len(p) == 0
    }

    /// The first profile before `p` with the same functions as `p` (a Legendre basis whose
    /// edge exponents agree: e.g. `u, v, x, y` at a closed pole, or every field at a clamped
    /// cut of the shear-deformable model), whose values can be copied instead of evaluated.
    pub fn same_functions_as(&self, p: usize) -> Option<usize> {
        match self {
            Basis::Legendre { exponents, .. } => (0..p).find(|&q| exponents[q] == exponents[p]),
            Basis::Profiles { .. } => None,
        }
    }

    /// The values `φ_k^{(d)}(θ)`, `d = 0, 1, 2`, of profile `p`, written to `out[k][d]`.
    pub fn eval(&self, p: usize, theta: f64, out: &mut Vec<[f64; 3]>) {
        out.clear();
        match self {
            Basis::Profiles { functions, .. } => {
                for f in &functions[p] {
                    out.push([f[0].eval(theta), f[1].eval(theta), f[2].eval(theta)]);
                }
            }
            Basis::Legendre { .. } => {
                let mut legendre = Vec::new();
                self.legendre_jets(theta, &mut legendre);
                self.edge_times(p, theta, &legendre, out);
            }
        }
    }

    /// The values of every profile at `θ`, profile 0 first (`out[offset_p + k][d]`), each
    /// exactly as [`Basis::eval`] gives them; the Legendre jets in `θ` are computed once for
    /// all profiles and a profile with the functions of an earlier one
    /// ([`Basis::same_functions_as`]) is copied.
    pub fn eval_all(&self, profiles: usize, theta: f64, out: &mut Vec<[f64; 3]>) {
        out.clear();
        let largest = (0..profiles).map(|p| self.len(p)).max().unwrap_or(0);
        out.reserve((0..profiles).map(|p| self.len(p)).sum());
        let mut buf = Vec::with_capacity(largest);
        let mut offsets = Vec::with_capacity(profiles);
        let mut legendre = Vec::with_capacity(largest);
        if let Basis::Legendre { .. } = self {
            self.legendre_jets(theta, &mut legendre);
        }
        for p in 0..profiles {
            offsets.push(out.len());
            match self.same_functions_as(p) {
                Some(q) => out.extend_from_within(offsets[q]..offsets[q] + self.len(q)),
                None => {
                    match self {
                        Basis::Legendre { .. } => self.edge_times(p, theta, &legendre, &mut buf),
                        Basis::Profiles { .. } => self.eval(p, theta, &mut buf),
                    }
                    out.extend_from_slice(&buf);
                }
            }
        }
    }

    /// `(L_k, dL_k/dθ, d²L_k/dθ²)` of the Legendre polynomials `L_k(ξ(θ))`, `k < size`, by the
    /// three-term recurrence and its derivatives (empty for a [`Basis::Profiles`]):
    /// `P_{k+1} = ((2k+1) ξ P_k - k P_{k-1})/(k+1)`, `P'_{k+1} = P'_{k-1} + (2k+1) P_k`.
    pub fn legendre_jets(&self, theta: f64, out: &mut Vec<[f64; 3]>) {
        out.clear();
        let Basis::Legendre { size, .. } = self else {
            return;
        };
        let [xi, c, c2] = self.coordinate(theta);
        let (mut prev, mut cur) = ([0.0; 3], [1.0, 0.0, 0.0]);
        for k in 0..*size {
            out.push([cur[0], cur[1] * c, cur[2] * c * c + cur[1] * c2]);
            let kk = k as f64;
            let next = [
                ((2.0 * kk + 1.0) * xi * cur[0] - kk * prev[0]) / (kk + 1.0),
                prev[1] + (2.0 * kk + 1.0) * cur[0],
                prev[2] + (2.0 * kk + 1.0) * cur[1],
            ];
            prev = cur;
            cur = next;
        }
    }

    /// `φ_k = s_p L_k` and its `θ`-derivatives from the Legendre jets of
    /// [`Basis::legendre_jets`] (Leibniz rule; nothing for a [`Basis::Profiles`]).
    pub fn edge_times(&self, p: usize, theta: f64, legendre: &[[f64; 3]], out: &mut Vec<[f64; 3]>) {
        out.clear();
        let Basis::Legendre {
            edge, exponents, ..
        } = self
        else {
            return;
        };
        let s = edge_factor(*edge, exponents[p], theta);
        out.extend(legendre.iter().map(|&[l, lt, ltt]| {
            [
                s[0] * l,
                s[1] * l + s[0] * lt,
                s[2] * l + 2.0 * s[1] * lt + s[0] * ltt,
            ]
        }));
    }
}

/// The stretching `γ` towards a clamped cut that, after the rim stretch `β`, gives the cut end
/// the spacing `ratio` times that of the linear map: with the composed map of
/// [`Basis::theta_of`], `dθ/ds` at `s = -1` is `(L/2) [β e^β/(e^β - 1)] [γ/(e^γ - 1)]`, so `γ`
/// solves `γ/(e^γ - 1) = ratio (e^β - 1)/(β e^β)` (bisection; `γ = 0` when the rim stretch
/// alone leaves the cut end that fine).
pub fn cut_stretch(beta: f64, ratio: f64) -> f64 {
    let coarsening = if beta == 0.0 {
        1.0
    } else {
        beta / (-(-beta).exp_m1())
    };
    let target = ratio / coarsening;
    let g = |x: f64| x / x.exp_m1();
    if target >= 1.0 {
        return 0.0;
    }
    let (mut lo, mut hi) = (1e-12f64, 700.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// `s, s', s''` of the edge factor `sin^e θ` (closed pole) or `(θ - θ0)^e` (clamped cut).
fn edge_factor(edge: Edge, e: i32, theta: f64) -> [f64; 3] {
    let ef = e as f64;
    match edge {
        Edge::ClosedPole => {
            let (s, c) = theta.sin_cos();
            let pw = |k: i32| {
                if k <= 0 {
                    if k == 0 { 1.0 } else { 0.0 }
                } else {
                    s.powi(k)
                }
            };
            [
                pw(e),
                ef * pw(e - 1) * c,
                ef * (ef - 1.0) * pw(e - 2) * c * c - ef * pw(e),
            ]
        }
        Edge::Clamped(t0) => {
            let d = theta - t0;
            let pw = |k: i32| {
                if k <= 0 {
                    if k == 0 { 1.0 } else { 0.0 }
                } else {
                    d.powi(k)
                }
            };
            [pw(e), ef * pw(e - 1), ef * (ef - 1.0) * pw(e - 2)]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Legendre values and derivatives against the closed forms of P_2 and P_3.
    #[test]
    fn legendre_jets() {
        let b = Basis::legendre(4, Edge::Clamped(0.2), 2, &["u"], true);
        let mut out = Vec::new();
        // exponent 1 factor (θ - θ0); derivatives against central differences
        let th = 0.7;
        b.eval(0, th, &mut out);
        let h = 1e-5;
        let mut a = Vec::new();
        let mut c = Vec::new();
        b.eval(0, th - h, &mut a);
        b.eval(0, th + h, &mut c);
        for k in 0..4 {
            let fd1 = (c[k][0] - a[k][0]) / (2.0 * h);
            let fd2 = (c[k][0] - 2.0 * out[k][0] + a[k][0]) / (h * h);
            assert!((fd1 - out[k][1]).abs() < 1e-7, "k {k}");
            assert!((fd2 - out[k][2]).abs() < 1e-4, "k {k}");
        }
        // P_3(ξ) (θ - θ0) at θ: ξ = 2(θ - θ0)/(π/2 - θ0) - 1
        let xi: f64 = 2.0 * (th - 0.2) / (FRAC_PI_2 - 0.2) - 1.0;
        let p3 = 0.5 * (5.0 * xi.powi(3) - 3.0 * xi);
        assert!((out[3][0] - p3 * (th - 0.2)).abs() < 1e-14);
    }

    #[test]
    fn closed_pole_factor_derivatives() {
        let b = Basis::legendre(3, Edge::ClosedPole, 3, &["w"], true);
        let (th, h) = (0.4, 1e-5);
        let (mut o, mut a, mut c) = (Vec::new(), Vec::new(), Vec::new());
        b.eval(0, th, &mut o);
        b.eval(0, th - h, &mut a);
        b.eval(0, th + h, &mut c);
        for k in 0..3 {
            assert!(((c[k][0] - a[k][0]) / (2.0 * h) - o[k][1]).abs() < 1e-8);
            assert!(((c[k][1] - a[k][1]) / (2.0 * h) - o[k][2]).abs() < 1e-7);
        }
        assert!((o[0][0] - th.sin().powi(3)).abs() < 1e-15);
    }

    /// The stretched map and its inverse agree, and the jets follow central differences.
    #[test]
    fn stretched_map() {
        let b = Basis::legendre(5, Edge::Clamped(0.3), 2, &["x"], false).stretched(4.0);
        for s in [-0.9, -0.2, 0.5, 0.99] {
            let (th, dth) = b.theta_of(s);
            let [s2, ds, _] = b.coordinate(th);
            assert!((s2 - s).abs() < 1e-13);
            assert!((ds * dth - 1.0).abs() < 1e-13);
        }
        let (th, h) = (1.2, 1e-5);
        let (mut o, mut a, mut c) = (Vec::new(), Vec::new(), Vec::new());
        b.eval(0, th, &mut o);
        b.eval(0, th - h, &mut a);
        b.eval(0, th + h, &mut c);
        for k in 0..5 {
            assert!(
                ((c[k][0] - a[k][0]) / (2.0 * h) - o[k][1]).abs() < 1e-6 * (1.0 + o[k][1].abs())
            );
            assert!(
                ((c[k][1] - a[k][1]) / (2.0 * h) - o[k][2]).abs() < 1e-5 * (1.0 + o[k][2].abs())
            );
        }
        assert!((b.theta_of(1.0).0 - FRAC_PI_2).abs() < 1e-15);
        assert!((b.theta_of(-1.0).0 - 0.3).abs() < 1e-15);
    }

    /// The map stretched towards the rim and the cut: inverse, jets against central
    /// differences, and the cut-end spacing that [`cut_stretch`] asks for.
    #[test]
    fn rim_and_cut_stretched_map() {
        let (beta, ratio) = (5.0, 0.5);
        let gamma = cut_stretch(beta, ratio);
        assert!(gamma > 0.0);
        let b = Basis::legendre(6, Edge::Clamped(0.35), 2, &["x"], false)
            .stretched(beta)
            .cut_stretched(gamma);
        for s in [-0.999, -0.6, 0.1, 0.7, 0.999] {
            let (th, dth) = b.theta_of(s);
            let [s2, ds, _] = b.coordinate(th);
            assert!((s2 - s).abs() < 1e-13, "{s} {s2}");
            assert!((ds * dth - 1.0).abs() < 1e-13);
            // dθ/ds against a central difference of the forward map
            let h = 1e-6;
            let fd = (b.theta_of(s + h).0 - b.theta_of(s - h).0) / (2.0 * h);
            assert!((fd / dth - 1.0).abs() < 1e-8);
        }
        let len = FRAC_PI_2 - 0.35;
        let cut_spacing = b.theta_of(-1.0).1 / (0.5 * len);
        assert!((cut_spacing - ratio).abs() < 1e-12, "{cut_spacing}");
        assert!((b.theta_of(1.0).0 - FRAC_PI_2).abs() < 1e-15);
        assert!((b.theta_of(-1.0).0 - 0.35).abs() < 1e-15);
        let (th, h) = (0.9, 1e-5);
        let (mut o, mut a, mut c) = (Vec::new(), Vec::new(), Vec::new());
        b.eval(0, th, &mut o);
        b.eval(0, th - h, &mut a);
        b.eval(0, th + h, &mut c);
        for k in 0..6 {
            assert!(
                ((c[k][0] - a[k][0]) / (2.0 * h) - o[k][1]).abs() < 1e-6 * (1.0 + o[k][1].abs())
            );
            assert!(
                ((c[k][1] - a[k][1]) / (2.0 * h) - o[k][2]).abs() < 1e-5 * (1.0 + o[k][2].abs())
            );
        }
        // no cut stretch where the rim stretch leaves the cut end fine enough
        assert_eq!(cut_stretch(0.0, 1.0), 0.0);
        assert_eq!(cut_stretch(1e-9, 2.0), 0.0);
    }
}
