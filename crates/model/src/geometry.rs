//! Step 1. Geometry of the mid-surface and the coordinate systems (paper §3.1-3.2).
//!
//! Mid-surface: the sphere `r(θ, φ) = R (sin θ cos φ, sin θ sin φ, cos θ)` in the resonator
//! frame `O-x_h y_h z_h` (`z_h` the symmetry axis, pointing from the centre to the pole
//! `θ = 0`). Local frame at a point: `e1 = ∂r/∂θ / |∂r/∂θ|` along the meridian (away from the
//! pole), `e2 = ∂r/∂φ / |∂r/∂φ|` along the parallel, `m = e1 × e2` the outward normal.
//! Lamé parameters `A = |∂r/∂θ| = R`, `B = |∂r/∂φ| = R sin θ`; Rodrigues' formula
//! `∂m/∂θ = (A/R1) e1`, `∂m/∂φ = (B/R2) e2` gives `R1 = R2 = R`.
//! Reference: Novozhilov, *Thin shell theory*, §1-2; Soedel, *Vibrations of shells and plates*, ch. 2.

use hrg_algebra::{Expr, Harmonic, Symbol, ThetaFn, Var};

/// The radius symbol `R`.
pub fn radius() -> Expr {
    Expr::sym(Symbol::param("R"))
}

/// `1/R`.
pub fn inv_radius() -> Expr {
    Expr::monomial(hrg_algebra::Monomial::power(Symbol::param("R"), -1))
}

/// A vector given by its Cartesian components in the resonator frame `O-x_h y_h z_h`.
pub type Cartesian = [Expr; 3];

/// A vector given by its components on the local frame `(e1, e2, m)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Local {
    /// Component along the meridian `e1`.
    pub e1: Expr,
    /// Component along the parallel `e2`.
    pub e2: Expr,
    /// Component along the outward normal `m`.
    pub m: Expr,
}

impl Local {
    /// `a e1 + b e2 + c m`.
    pub fn new(e1: Expr, e2: Expr, m: Expr) -> Self {
        Local { e1, e2, m }
    }

    /// Component-wise sum.
    pub fn add(&self, o: &Local) -> Local {
        Local::new(&self.e1 + &o.e1, &self.e2 + &o.e2, &self.m + &o.m)
    }

    /// Multiplies every component by a scalar expression.
    pub fn scale(&self, s: &Expr) -> Local {
        Local::new(&self.e1 * s, &self.e2 * s, &self.m * s)
    }

    /// Cross product in the right-handed orthonormal frame (`e1 × e2 = m`, `e2 × m = e1`,
    /// `m × e1 = e2`).
    pub fn cross(&self, o: &Local) -> Local {
        Local::new(
            &(&self.e2 * &o.m) - &(&self.m * &o.e2),
            &(&self.m * &o.e1) - &(&self.e1 * &o.m),
            &(&self.e1 * &o.e2) - &(&self.e2 * &o.e1),
        )
    }

    /// Dot product (orthonormal frame).
    pub fn dot(&self, o: &Local) -> Expr {
        &(&(&self.e1 * &o.e1) + &(&self.e2 * &o.e2)) + &(&self.m * &o.m)
    }

    /// Time derivative of the components (the frame is fixed to the body).
    pub fn d_dt(&self) -> Local {
        Local::new(
            self.e1.derivative(Var::Time),
            self.e2.derivative(Var::Time),
            self.m.derivative(Var::Time),
        )
    }
}

fn th(f: ThetaFn) -> Expr {
    Expr::theta(f)
}

fn harm(h: Harmonic) -> Expr {
    Expr::harmonic(h)
}

/// Everything step 1 establishes, each item computed from the position vector.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// Position of a mid-surface point, Cartesian.
    pub position: Cartesian,
    /// `∂r/∂θ`, Cartesian.
    pub r_theta: Cartesian,
    /// `∂r/∂φ`, Cartesian.
    pub r_phi: Cartesian,
    /// `A^2 = |∂r/∂θ|^2`.
    pub a_squared: Expr,
    /// `B^2 = |∂r/∂φ|^2`.
    pub b_squared: Expr,
    /// Lamé parameter `A = R`.
    pub lame_a: Expr,
    /// Lamé parameter `B = R sin θ`.
    pub lame_b: Expr,
    /// `e1`, Cartesian.
    pub e1: Cartesian,
    /// `e2`, Cartesian.
    pub e2: Cartesian,
    /// `m`, Cartesian.
    pub m: Cartesian,
    /// `e1 × e2` computed from the Cartesian components (must equal `m`).
    pub e1_cross_e2: Cartesian,
    /// `∂m/∂θ` (must be `e1 · A/R1`).
    pub m_theta: Cartesian,
    /// The symmetry axis `z` on the local frame: `(z·e1, z·e2, z·m)`.
    pub axis_local: Local,
    /// `1/R1`, `1/R2`.
    pub inv_r1: Expr,
    /// `1/R2`.
    pub inv_r2: Expr,
}

fn cart_dot(a: &Cartesian, b: &Cartesian) -> Expr {
    &(&(&a[0] * &b[0]) + &(&a[1] * &b[1])) + &(&a[2] * &b[2])
}

fn cart_cross(a: &Cartesian, b: &Cartesian) -> Cartesian {
    [
        &(&a[1] * &b[2]) - &(&a[2] * &b[1]),
        &(&a[2] * &b[0]) - &(&a[0] * &b[2]),
        &(&a[0] * &b[1]) - &(&a[1] * &b[0]),
    ]
}

fn cart_d(a: &Cartesian, v: Var) -> Cartesian {
    [a[0].derivative(v), a[1].derivative(v), a[2].derivative(v)]
}

fn cart_scale(a: &Cartesian, s: &Expr) -> Cartesian {
    [&a[0] * s, &a[1] * s, &a[2] * s]
}

/// Computes the geometry of the spherical mid-surface.
pub fn sphere() -> Geometry {
    let (s, c) = (ThetaFn::sin(), ThetaFn::cos());
    let m: Cartesian = [
        &th(s.clone()) * &harm(Harmonic::Cos(1)),
        &th(s.clone()) * &harm(Harmonic::Sin(1)),
        th(c.clone()),
    ];
    let r = radius();
    let position = cart_scale(&m, &r);
    let r_theta = cart_d(&position, Var::Theta);
    let r_phi = cart_d(&position, Var::Phi);
    let a_squared = cart_dot(&r_theta, &r_theta);
    let b_squared = cart_dot(&r_phi, &r_phi);
    let lame_a = r.clone();
    let lame_b = &r * &th(s.clone());
    let inv_r = inv_radius();
    // e1 = r_θ / A, e2 = r_φ / B (A = R, B = R sin θ; 1/sin θ is in the ring).
    let e1 = cart_scale(&r_theta, &inv_r);
    let e2 = cart_scale(&r_phi, &(&inv_r * &th(ThetaFn::csc())));
    let e1_cross_e2 = cart_cross(&e1, &e2);
    let m_theta = cart_d(&m, Var::Theta);
    let z: Cartesian = [Expr::zero(), Expr::zero(), Expr::int(1)];
    let axis_local = Local::new(cart_dot(&z, &e1), cart_dot(&z, &e2), cart_dot(&z, &m));
    Geometry {
        position,
        r_theta,
        r_phi,
        a_squared,
        b_squared,
        lame_a,
        lame_b,
        e1,
        e2,
        m,
        e1_cross_e2,
        m_theta,
        axis_local,
        inv_r1: inv_r.clone(),
        inv_r2: inv_r,
    }
}

impl Geometry {
    /// `true` when the computed items satisfy their defining identities exactly:
    /// `A^2 = R^2`, `B^2 = (R sin θ)^2`, the frame is orthonormal, `e1 × e2 = m`, and
    /// `∂m/∂θ = e1` (so `A/R1 = 1`, `R1 = R`), `∂m/∂φ = sin θ e2` (`R2 = R`).
    pub fn identities_hold(&self) -> bool {
        let one = Expr::int(1);
        let ortho = cart_dot(&self.e1, &self.e1) == one
            && cart_dot(&self.e2, &self.e2) == one
            && cart_dot(&self.m, &self.m) == one
            && cart_dot(&self.e1, &self.e2).is_zero()
            && cart_dot(&self.e1, &self.m).is_zero()
            && cart_dot(&self.e2, &self.m).is_zero();
        let m_phi = cart_d(&self.m, Var::Phi);
        ortho
            && self.a_squared == &self.lame_a * &self.lame_a
            && self.b_squared == &self.lame_b * &self.lame_b
            && self.e1_cross_e2 == self.m
            && self.m_theta == self.e1
            && m_phi == cart_scale(&self.e2, &th(ThetaFn::sin()))
    }

    /// The position vector on the local frame, `(r·e1, r·e2, r·m)`, computed from the
    /// Cartesian components (it is `R m`).
    pub fn position_local(&self) -> Local {
        Local::new(
            cart_dot(&self.position, &self.e1),
            cart_dot(&self.position, &self.e2),
            cart_dot(&self.position, &self.m),
        )
    }
}
