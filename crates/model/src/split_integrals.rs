//! Step 4.1 (continued). The θ-integrals of the imperfect resonator, identified in the derived
//! quadratic forms by an exact check (paper §4.1).
//!
//! The derivation gives `M = π ρ0 h R² [(1 + ε0) I_m 1 + (J/2) [[a_2n, b_2n], [b_2n, -a_2n]]]`,
//! the same form for the centrifugal matrix with `I_c, J_c`, and the Coriolis matrix
//! `G = (1 + ε0) π ρ0 h R² I_g [[0, 1], [-1, 0]]`; the first-order split coefficient is
//! `c_n = J / (2 I_m)` with `J = ∫ (U² + W² - V²) sin θ dθ`.

use crate::density;
use crate::error::ModelError;
use crate::integrals::NamedIntegral;
use crate::mass_nonuniformity::NonUniformKinetic;
use hrg_algebra::{Expr, Fraction, Monomial, Name, PoleAngle, Symbol, ThetaFn, qi};

/// The θ-integrals of the imperfect resonator and their exact check.
#[derive(Clone, Debug)]
pub struct SplitIntegrals {
    /// Mode number.
    pub n: u32,
    /// `I_m` (mass).
    pub i_m: NamedIntegral,
    /// `J`: `m_pp - m_qq = π ρ0 h R² J a_2n`.
    pub j: NamedIntegral,
    /// `I_g` (gyroscopic).
    pub i_g: NamedIntegral,
    /// `I_c` (centrifugal).
    pub i_c: NamedIntegral,
    /// `J_c`: the `2n`-th harmonic part of the centrifugal matrix.
    pub j_c: NamedIntegral,
    /// `c_n = J / (2 I_m)`, exact.
    pub first_order: Fraction,
    /// `c_n` as a number.
    pub first_order_value: f64,
}

fn base_monomial() -> Monomial {
    Monomial::from_pairs([
        (Symbol::pi(), 1),
        (Symbol::param("R"), 2),
        (Symbol::param("h"), 1),
        (density::rho0(), 1),
    ])
}

/// `f(θ)` in `e = base · harmonic-monomial · f(θ)`, requiring that form.
fn part(e: &Expr, harmonic: &Monomial) -> Result<ThetaFn, ModelError> {
    let key = base_monomial().mul(harmonic);
    let mut out = ThetaFn::zero();
    for (m, h, c) in e.terms() {
        if !h.is_one() {
            return Err(ModelError::Structure(
                "φ left after the φ-integration".into(),
            ));
        }
        if *m == key {
            out = &out + c;
        }
    }
    Ok(out)
}

fn rebuild(parts: &[(ThetaFn, Monomial)]) -> Expr {
    parts
        .iter()
        .map(|(f, m)| {
            Expr::term(
                f.clone(),
                hrg_algebra::Harmonic::ONE,
                base_monomial().mul(m),
            )
        })
        .sum()
}

/// Identifies `M = π ρ0 h R² [(1 + ε0) I_m 1 + (J/2) [[a, b], [b, -a]]]`, the same for `C`
/// with `I_c, J_c`, and `G = (1 + ε0) π ρ0 h R² I_g [[0, 1], [-1, 0]]` in the derived forms
/// (an exact check: anything else is a structure error).
pub fn split_integrals(
    k: &NonUniformKinetic,
    pole: PoleAngle,
) -> Result<SplitIntegrals, ModelError> {
    let n = k.n;
    let f = &k.forms;
    let one = Monomial::one();
    let e0 = Monomial::power(density::eps0(), 1);
    let a = Monomial::power(density::a(2 * n), 1);
    let b = Monomial::power(density::b(2 * n), 1);
    let check = |e: &Expr, parts: &[(ThetaFn, Monomial)]| -> Result<(), ModelError> {
        if rebuild(parts) != *e {
            return Err(ModelError::Structure(format!(
                "unexpected form {}",
                hrg_algebra::render::expr(e, hrg_algebra::Style::Text)
            )));
        }
        Ok(())
    };
    let fm = part(&f.mass[0][0], &one)?;
    let fj = part(&f.mass[0][0], &a)?.scale(&qi(2));
    let fc = part(&f.centrifugal[0][0], &one)?;
    let fjc = part(&f.centrifugal[0][0], &a)?.scale(&qi(2));
    let fg = part(&f.gyroscopic[0][1], &one)?;
    let half = |x: &ThetaFn| x.scale(&hrg_algebra::q(1, 2));
    for (mat, fu, fh) in [(&f.mass, &fm, &fj), (&f.centrifugal, &fc, &fjc)] {
        check(
            &mat[0][0],
            &[
                (fu.clone(), one.clone()),
                (fu.clone(), e0.clone()),
                (half(fh), a.clone()),
            ],
        )?;
        check(
            &mat[1][1],
            &[
                (fu.clone(), one.clone()),
                (fu.clone(), e0.clone()),
                (-half(fh), a.clone()),
            ],
        )?;
        check(&mat[0][1], &[(half(fh), b.clone())])?;
        check(&mat[1][0], &[(half(fh), b.clone())])?;
    }
    check(
        &f.gyroscopic[0][1],
        &[(fg.clone(), one.clone()), (fg.clone(), e0.clone())],
    )?;
    check(
        &f.gyroscopic[1][0],
        &[(-&fg, one.clone()), (-&fg, e0.clone())],
    )?;
    check(&f.gyroscopic[0][0], &[])?;
    check(&f.gyroscopic[1][1], &[])?;
    let named = |t: &str, l: &str, meaning: &str, g: ThetaFn| {
        NamedIntegral::new(Name::new(t, l), meaning, g, pole)
    };
    let i_m = named("I_m", "I_m", "mass integral", fm)?;
    let j = named(
        "J",
        "J",
        "2n-th harmonic mass integral, m_pp - m_qq = π ρ₀ h R² J a_2n",
        fj,
    )?;
    let i_g = named("I_g", "I_g", "gyroscopic integral", fg)?;
    let i_c = named("I_c", "I_c", "centrifugal integral", fc)?;
    let j_c = named("J_c", "J_c", "2n-th harmonic centrifugal integral", fjc)?;
    let first_order = Fraction::new(j.exact.clone(), i_m.exact.scale(&qi(2)));
    let first_order_value = j.value() / (2.0 * i_m.value());
    Ok(SplitIntegrals {
        n,
        i_m,
        j,
        i_g,
        i_c,
        j_c,
        first_order,
        first_order_value,
    })
}
