//! Mesh refinement, observed order and Richardson extrapolation.
//!
//! Definition. The meshes of levels `m_1 < m_2 < m_3` have `h_i = 1/m_i`. If a computed value
//! behaves as `f(h) = f* + C h^p`, then `(f_1 - f_2) / (f_2 - f_3) = (h_1^p - h_2^p) / (h_2^p - h_3^p)`,
//! which is solved for the observed order `p` (bisection on `[0.25, 16]`; the ratio is
//! monotone in `p`), and `f* ~ f_3 + (f_3 - f_2) h_3^p / (h_2^p - h_3^p)` (Richardson). The
//! reported value is `f*`, with the error estimate `|f* - f_3|` (the estimated error of the
//! finest mesh, which bounds that of `f*` whenever the asymptotic range has been reached). When
//! the differences change sign or `p` falls outside the bracket, there is no extrapolation:
//! the value is `f_3` and the estimate `|f_3 - f_2|`.
//!
//! With four or more meshes the error of the reported value is estimated instead by the
//! change of the extrapolated value, `|f*_k - f*_{k-1}|` (the estimated error of the previous
//! extrapolation, so again an overestimate of the last one in the asymptotic range), provided
//! both extrapolations have an observed order. With five or more, the estimate is at least the
//! change before, carried to the finest mesh at the observed order,
//! `|f*_{k-1} - f*_{k-2}| (h_k / h_{k-1})^p`: two successive extrapolations can agree by chance
//! when their errors change sign (seen near the singular corners of a clamped cut).
//!
//! Requirements. At least two values; levels strictly increasing.
//!
//! Reference. Richardson, Phil. Trans. R. Soc. A 210 (1911); Roache, *Verification and
//! validation in computational science and engineering* (1998), ch. 5 (observed order).

/// An extrapolated value with its error estimate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extrapolated {
    /// The value (Richardson's `f*` when available, else the finest mesh's).
    pub value: f64,
    /// Error estimate (absolute).
    pub error: f64,
    /// Observed order `p` (None: no extrapolation).
    pub order: Option<f64>,
    /// The finest mesh's value.
    pub finest: f64,
}

/// Richardson extrapolation of the last three `(level, value)` pairs (module doc).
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
            value: f3,
            error: 0.0,
            order: None,
            finest: f3,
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
        finest: f3,
    }
}

/// The estimate for a sequence of meshes (module doc): Richardson on the last three, with the
/// error from the change of the extrapolated value when four or more meshes exist.
pub fn estimate(levels: &[usize], values: &[f64]) -> Extrapolated {
    let k = values.len();
    let last = richardson(levels, values);
    if k < 4 || last.order.is_none() {
        return last;
    }
    let prev = richardson(&levels[..k - 1], &values[..k - 1]);
    if prev.order.is_none() {
        return last;
    }
    let mut error = (last.value - prev.value).abs();
    // guard against two extrapolations that agree by chance (an error that changes sign
    // between meshes, as near a singular corner): the change before, carried to this mesh at
    // the observed order, also bounds the error
    if k >= 5 {
        let before = richardson(&levels[..k - 2], &values[..k - 2]);
        if let (Some(_), Some(p)) = (before.order, last.order) {
            let shrink = (levels[k - 2] as f64 / levels[k - 1] as f64).powf(p);
            error = error.max((prev.value - before.value).abs() * shrink);
        }
    }
    Extrapolated { error, ..last }
}

/// The levels of the refinement sequence: consecutive integers up to 8 (each extrapolation
/// then estimates the next one's error closely), then steps of about 1.2.
pub const LEVELS: [usize; 15] = [1, 2, 3, 4, 5, 6, 7, 8, 10, 12, 14, 17, 20, 24, 28];
