//! The solid of revolution: boundary curves and blocks of the meridian section `(r, z)`.
//!
//! Definition. A block is a Coons (transfinite, bilinearly blended) patch
//! `X(s,t) = (1-t) B(s) + t T(s) + (1-s) L(t) + s R(t) - [(1-s)(1-t) X00 + s(1-t) X10 + (1-s) t X01 + s t X11]`
//! over `(s, t) in [0,1]^2` of four boundary curves (straight lines or circular arcs). It
//! reproduces its four edges exactly, so every circular arc of the resonator (inner and outer
//! sphere) is represented exactly: for two concentric arcs joined by two radial lines the patch
//! is the polar map `X = rho(t) (sin theta(s), cos theta(s))` itself.
//!
//! Requirements. Opposite edges run in the same direction; adjacent edges meet at the corners.
//!
//! Reference. Gordon & Hall, *Construction of curvilinear co-ordinate systems and applications
//! to mesh generation*, Int. J. Numer. Meth. Eng. 7 (1973); blending-function geometry of
//! finite elements: Szabó & Babuška, *Finite element analysis* (1991), ch. 6.

/// A point `(r, z)` of the meridian section.
pub type Point = [f64; 2];

/// A boundary curve parametrised over `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Curve {
    /// The straight segment from `a` to `b`.
    Line {
        /// Start.
        a: Point,
        /// End.
        b: Point,
    },
    /// The circular arc `c + rho (sin theta, cos theta)` for `theta` from `theta0` to `theta1`
    /// (`theta` measured from `+z`, as the meridian angle of the sphere).
    Arc {
        /// Centre.
        c: Point,
        /// Radius.
        rho: f64,
        /// Start angle.
        theta0: f64,
        /// End angle.
        theta1: f64,
    },
}

impl Curve {
    /// The point and the derivative with respect to the curve parameter at `s`.
    pub fn eval(&self, s: f64) -> (Point, Point) {
        match *self {
            Curve::Line { a, b } => (
                [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])],
                [b[0] - a[0], b[1] - a[1]],
            ),
            Curve::Arc {
                c,
                rho,
                theta0,
                theta1,
            } => {
                let th = theta0 + s * (theta1 - theta0);
                let d = theta1 - theta0;
                let (sn, cs) = th.sin_cos();
                (
                    [c[0] + rho * sn, c[1] + rho * cs],
                    [rho * cs * d, -rho * sn * d],
                )
            }
        }
    }

    /// The point at `s`.
    pub fn at(&self, s: f64) -> Point {
        self.eval(s).0
    }
}

/// The boundary condition on one block edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Edge {
    /// Interior interface or traction-free surface.
    #[default]
    Free,
    /// Clamped: all three displacement components vanish.
    Clamped,
}

/// A Coons patch with its element subdivision.
#[derive(Clone, Debug)]
pub struct Block {
    /// `t = 0`, `s` from 0 to 1.
    pub bottom: Curve,
    /// `t = 1`, `s` from 0 to 1.
    pub top: Curve,
    /// `s = 0`, `t` from 0 to 1.
    pub left: Curve,
    /// `s = 1`, `t` from 0 to 1.
    pub right: Curve,
    /// Element boundaries in `s` (increasing, from 0 to 1).
    pub s_breaks: Vec<f64>,
    /// Element boundaries in `t` (increasing, from 0 to 1).
    pub t_breaks: Vec<f64>,
    /// Boundary conditions of the edges `[bottom, top, left, right]`.
    pub edges: [Edge; 4],
}

impl Block {
    /// `X(s, t)` and its partial derivatives `X_s`, `X_t` (module doc formula).
    pub fn map(&self, s: f64, t: f64) -> (Point, Point, Point) {
        self.map_with(s, t, &self.corners())
    }

    /// The corners `[X00, X10, X01, X11]` (`X(0,0)`, `X(1,0)`, `X(0,1)`, `X(1,1)`), for
    /// [`Block::map_with`].
    pub fn corners(&self) -> [Point; 4] {
        [
            self.bottom.at(0.0),
            self.bottom.at(1.0),
            self.top.at(0.0),
            self.top.at(1.0),
        ]
    }

    /// [`Block::map`] with the corners precomputed ([`Block::corners`]).
    pub fn map_with(&self, s: f64, t: f64, corners: &[Point; 4]) -> (Point, Point, Point) {
        let (b, db) = self.bottom.eval(s);
        let (tp, dt) = self.top.eval(s);
        let (l, dl) = self.left.eval(t);
        let (r, dr) = self.right.eval(t);
        let [x00, x10, x01, x11] = *corners;
        let mut x = [0.0; 2];
        let mut xs = [0.0; 2];
        let mut xt = [0.0; 2];
        for k in 0..2 {
            x[k] = (1.0 - t) * b[k] + t * tp[k] + (1.0 - s) * l[k] + s * r[k]
                - ((1.0 - s) * (1.0 - t) * x00[k]
                    + s * (1.0 - t) * x10[k]
                    + (1.0 - s) * t * x01[k]
                    + s * t * x11[k]);
            xs[k] = (1.0 - t) * db[k] + t * dt[k] - l[k] + r[k]
                - (-(1.0 - t) * x00[k] + (1.0 - t) * x10[k] - t * x01[k] + t * x11[k]);
            xt[k] = -b[k] + tp[k] + (1.0 - s) * dl[k] + s * dr[k]
                - (-(1.0 - s) * x00[k] - s * x10[k] + (1.0 - s) * x01[k] + s * x11[k]);
        }
        (x, xs, xt)
    }
}

/// Element boundaries on `[0, 1]`: `count` intervals of the algebraically graded family
/// `x_i = g(i/N)` with `g(u) = u^a` toward a singular start (exponent `a = start`), the mirror
/// image toward a singular end (exponent `end`), and, graded toward both ends, each part mapped
/// so: `g(u) = (u/u*)^a / 2` for `u <= u*`, `1 - ((1-u)/(1-u*))^b / 2` beyond, with
/// `u* = a / (a + b)`, where both parts have the slope `a + b` (so `g` is `C^1`; for `a = b`,
/// `u* = 1/2`). Exponent 1 means no grading at that end. An algebraic (not geometric) grading
/// keeps the meshes of one family the image of a uniform mesh under one fixed map, so the
/// error still behaves as `C h^p` with `h = 1/N` and Richardson extrapolation applies; a slope
/// jump in that map (the split at `u = 1/2` for `a != b`) would give the meshes with an odd
/// and an even `N` different constants `C`, and erratic observed orders.
///
/// Reference. Graded meshes for corner singularities: Babuška, Kellogg & Pitkäranta, Numer.
/// Math. 33 (1979); grading `u^a` with `a >= p / (lambda - 1 + 1)` restores the optimal energy
/// rate `h^p` for a corner solution `r^lambda` and elements of degree `p`.
pub fn breaks(count: usize, start: f64, end: f64) -> Vec<f64> {
    let n = count.max(1);
    let (gs, ge) = (start != 1.0, end != 1.0);
    let grade = |u: f64| -> f64 {
        match (gs, ge) {
            (false, false) => u,
            (true, false) => u.powf(start),
            (false, true) => 1.0 - (1.0 - u).powf(end),
            (true, true) => {
                // split where both halves have the same slope (C1): u* = a / (a + b)
                let split = start / (start + end);
                if u <= split {
                    0.5 * (u / split).powf(start)
                } else {
                    1.0 - 0.5 * ((1.0 - u) / (1.0 - split)).powf(end)
                }
            }
        }
    };
    let mut out: Vec<f64> = (0..=n).map(|i| grade(i as f64 / n as f64)).collect();
    out[0] = 0.0;
    out[n] = 1.0;
    out
}
