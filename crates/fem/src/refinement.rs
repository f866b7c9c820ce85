//! Mesh refinement, observed order, Richardson extrapolation and the error bound.
//!
//! Definition. The meshes of levels `m_1 < m_2 < m_3` have `h_i = 1/m_i`. If a computed value
//! behaves as `f(h) = f* + C h^p`, then `(f_1 - f_2) / (f_2 - f_3) = (h_1^p - h_2^p) / (h_2^p - h_3^p)`,
//! which is solved for the observed order `p` (bisection on `[0.25, 16]`; the ratio is
//! monotone in `p`), and `f* ~ f_3 + (f_3 - f_2) h_3^p / (h_2^p - h_3^p)` (Richardson,
//! [`richardson`]).
//!
//! The bound ([`estimate`]) needs [`MIN_MESHES`] meshes and checks, on the last five raw
//! values `f_{k-4} .. f_k`, that the sequence is in its asymptotic range:
//! 1. the four differences have one sign (for the frequency of a conforming displacement FE,
//!    which converges from above: they are positive), else [`Verdict::NotMonotone`];
//! 2. each of the three triplets has an observed order, else [`Verdict::NoOrder`], and the
//!    three orders agree within `max(0.5, 0.15 p)`, else [`Verdict::UnsteadyOrder`].
//!
//! Then the extrapolations `f*_{k-2}, f*_{k-1}, f*_k` of the three triplets are examined. The
//! error of `f*_k` is that of the next terms of the expansion, which decay at an order `q`
//! observed on the extrapolations themselves (Richardson's order of `f*_{k-2}, f*_{k-1},
//! f*_k`), so `|f* - f*_k| = |f*_k - f*_{k-1}| / ((h_{k-1}/h_k)^q - 1)`. When that order exists
//! ([`Verdict::Asymptotic`]), with `q' = min(q, p)` (an extrapolation is not trusted to converge
//! faster than the raw values), the bound is
//!
//! `F_s max(|Delta_k| / (r_k^q' - 1), |Delta_{k-1}| / (r_{k-1}^q' - 1) (h_k / h_{k-1})^q')`,
//! `Delta_k = f*_k - f*_{k-1}`, `r_k = h_{k-1} / h_k`,
//!
//! with the safety factor `F_s = 2` ([`SAFETY_FACTOR`]; Roache's 1.25 for three or more meshes
//! with a verified order held on the stem with fillets by 6 % only, with the order of the
//! extrapolations observed on a single triplet), the second term keeping two extrapolations that agree by chance
//! (an error crossing zero) from shrinking the bound faster than the order allows. (Near a
//! singular corner the extrapolations can converge more slowly than the raw values: the stem
//! with fillets converges at `p = 3.4` while its extrapolations do at about 2; `q'` sees it.)
//! When the extrapolations have no observed order ([`Verdict::Finest`]) the bound is that of
//! the finest mesh, `F_s |f*_k - f_k|` (the grid convergence index of Roache). When the last
//! four differences are all below [`ROUNDING`] of the value, the sequence has converged to
//! its rounding level ([`Verdict::Rounding`]) and the bound is `F_s` times four times the
//! largest of them.
//!
//! Requirements. Levels strictly increasing; as many values as levels.
//!
//! Reference. Richardson, Phil. Trans. R. Soc. A 210 (1911); Roache, *Verification and
//! validation in computational science and engineering* (1998), ch. 5 (observed order, grid
//! convergence index, safety factor); Babuška & Osborn, *Eigenvalue problems*, Handbook of
//! numerical analysis II (1991), §8 (a conforming FE eigenvalue is an upper bound).

/// The fewest meshes a bound uses (three triplets, so that the extrapolations themselves can
/// be checked).
pub const MIN_MESHES: usize = 5;

/// The safety factor `F_s` of the bound (module doc).
pub const SAFETY_FACTOR: f64 = 2.0;

/// Relative differences below this are rounding (module doc).
pub const ROUNDING: f64 = 1e-11;

/// What the checks of [`estimate`] found (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// Raw values and extrapolations converge monotonically at a steady order: the bound from
    /// the change of the extrapolated value.
    Asymptotic,
    /// Raw values converge monotonically at a steady order, the extrapolations not yet: the
    /// bound of the finest mesh's value.
    Finest,
    /// The last differences are at the rounding level of the value.
    Rounding,
    /// The quantity vanishes in every discrete model by a symmetry of the body, and the
    /// computed values are at the rounding level: the value is exactly 0, the error 0 (the
    /// caller decides; [`estimate`] never returns it).
    Symmetry,
    /// A single Richardson triplet ([`richardson`]): an estimate, not checked.
    Unchecked,
    /// Fewer than [`MIN_MESHES`] meshes.
    TooFewMeshes,
    /// The raw values do not change monotonically (or the frequency does not decrease) from
    /// the mesh of `level` on.
    NotMonotone {
        /// The level where the change has the wrong sign.
        level: usize,
    },
    /// A triplet has no observed order in `[0.25, 16]`.
    NoOrder,
    /// The observed orders of the last three triplets differ by more than `max(0.5, 0.15 p)`.
    UnsteadyOrder {
        /// The three orders, oldest first.
        orders: [f64; 3],
    },
}

impl Verdict {
    /// `true` when the error is a bound (module doc): the checks passed.
    pub fn is_bound(&self) -> bool {
        matches!(
            self,
            Verdict::Asymptotic | Verdict::Finest | Verdict::Rounding | Verdict::Symmetry
        )
    }
}

/// An extrapolated value with its error estimate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extrapolated {
    /// The value (Richardson's `f*` when available, else the finest mesh's).
    pub value: f64,
    /// Error estimate (absolute): a bound when [`Verdict::is_bound`].
    pub error: f64,
    /// Observed order `p` (None: no extrapolation).
    pub order: Option<f64>,
    /// The finest mesh's value.
    pub finest: f64,
    /// What the checks found.
    pub verdict: Verdict,
}

/// Richardson extrapolation of the last three `(level, value)` pairs (module doc); the error
/// is `|f* - f_3|`, unchecked.
pub fn richardson(levels: &[usize], values: &[f64]) -> Extrapolated {
    let k = values.len();
    assert!(k >= 2 && levels.len() == k, "at least two meshes");
    let f3 = values[k - 1];
    let f2 = values[k - 2];
    let plain = Extrapolated {
        value: f3,
        error: (f3 - f2).abs(),
        order: None,
        finest: f3,
        verdict: Verdict::Unchecked,
    };
    if k < 3 {
        return plain;
    }
    let f1 = values[k - 3];
    let h = |i: usize| 1.0 / levels[i] as f64;
    let (h1, h2, h3) = (h(k - 3), h(k - 2), h(k - 1));
    let (d12, d23) = (f1 - f2, f2 - f3);
    if d23 == 0.0 {
        return Extrapolated {
            error: 0.0,
            ..plain
        };
    }
    let ratio = d12 / d23;
    if !(ratio > 0.0 && ratio.is_finite()) {
        return plain;
    }
    let g = |p: f64| (h1.powf(p) - h2.powf(p)) / (h2.powf(p) - h3.powf(p)) - ratio;
    let (mut lo, mut hi) = (0.25, 16.0);
    if g(lo) * g(hi) > 0.0 {
        return plain;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(lo) * g(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let p = 0.5 * (lo + hi);
    let fx = f3 + (f3 - f2) * h3.powf(p) / (h2.powf(p) - h3.powf(p));
    Extrapolated {
        value: fx,
        error: (fx - f3).abs(),
        order: Some(p),
        ..plain
    }
}

/// The expected direction of a sequence of raw values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Decreasing (an eigenvalue of a conforming FE: an upper bound).
    Decreasing,
    /// Either way, but one way.
    Monotone,
}

/// The checked estimate of a sequence of meshes (module doc): Richardson on the last three,
/// with the bound from the last five when the checks pass; otherwise the verdict says which
/// check failed and the error is only an estimate.
pub fn estimate(levels: &[usize], values: &[f64], direction: Direction) -> Extrapolated {
    let k = values.len();
    let last = richardson(levels, values);
    if k < MIN_MESHES {
        return Extrapolated {
            verdict: Verdict::TooFewMeshes,
            ..last
        };
    }
    let (l5, f5) = (&levels[k - 5..], &values[k - 5..]);
    let d: Vec<f64> = f5.windows(2).map(|w| w[0] - w[1]).collect();
    let scale = f5.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let largest = d.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if largest <= ROUNDING * scale {
        return Extrapolated {
            value: values[k - 1],
            error: SAFETY_FACTOR * (4.0 * largest).max(f64::EPSILON * scale),
            order: None,
            verdict: Verdict::Rounding,
            ..last
        };
    }
    let sign = if direction == Direction::Decreasing {
        1.0
    } else {
        d[3].signum()
    };
    if let Some(i) = d.iter().position(|&x| x * sign <= 0.0) {
        return Extrapolated {
            verdict: Verdict::NotMonotone { level: l5[i + 1] },
            ..last
        };
    }
    let tri: Vec<Extrapolated> = (0..3)
        .map(|i| richardson(&l5[i..i + 3], &f5[i..i + 3]))
        .collect();
    let Some(orders) = tri.iter().map(|t| t.order).collect::<Option<Vec<f64>>>() else {
        return Extrapolated {
            verdict: Verdict::NoOrder,
            ..last
        };
    };
    let (lo, hi) = orders
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &p| {
            (a.min(p), b.max(p))
        });
    let mean = orders.iter().sum::<f64>() / 3.0;
    if hi - lo > (0.15 * mean).max(0.5) {
        return Extrapolated {
            verdict: Verdict::UnsteadyOrder {
                orders: [orders[0], orders[1], orders[2]],
            },
            ..last
        };
    }
    extrapolation_bound(l5, &tri, last)
}

/// The bound of the checked sequence from its three extrapolations `tri` (module doc).
fn extrapolation_bound(l5: &[usize], tri: &[Extrapolated], last: Extrapolated) -> Extrapolated {
    let p = last.order.expect("an observed order");
    let h = |i: usize| 1.0 / l5[i] as f64;
    // the observed order of the extrapolations themselves (levels k-2, k-1, k)
    let ex = [tri[0].value, tri[1].value, tri[2].value];
    let q = richardson(&l5[2..], &ex).order;
    let Some(q) = q.map(|q| q.min(p)) else {
        return Extrapolated {
            error: SAFETY_FACTOR * (last.value - last.finest).abs(),
            verdict: Verdict::Finest,
            ..last
        };
    };
    let change = [ex[1] - ex[0], ex[2] - ex[1]];
    // levels k-1, k (this change) and k-2, k-1 (the change before, carried to h_k)
    let now = change[1].abs() / ((h(3) / h(4)).powf(q) - 1.0);
    let before = change[0].abs() / ((h(2) / h(3)).powf(q) - 1.0) * (h(4) / h(3)).powf(q);
    Extrapolated {
        error: SAFETY_FACTOR * now.max(before),
        verdict: Verdict::Asymptotic,
        ..last
    }
}

/// The levels of the refinement sequence: consecutive integers up to 8 (each extrapolation
/// then estimates the next one's error closely), then steps of about 1.2.
pub const LEVELS: [usize; 15] = [1, 2, 3, 4, 5, 6, 7, 8, 10, 12, 14, 17, 20, 24, 28];
