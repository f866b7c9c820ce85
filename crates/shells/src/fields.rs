//! The displacement fields of the shell models and their separated form for harmonic `n`.
//!
//! Kirchhoff-Love (and the inextensional model): the mid-surface displacement `u` (meridional),
//! `v` (circumferential), `w` (outward normal). The shear-deformable model adds the two
//! independent rotations of the normal fibre, `x = ψ_θ` (in the meridian plane) and
//! `y = ψ_φ` (in the parallel plane): the displacement at distance `z` from the mid-surface
//! is `(u + z x) e₁ + (v + z y) e₂ + w m` (first-order shear deformation; Naghdi 1957,
//! Kraus 1967 §3.2, Reddy, *Theory and analysis of elastic plates and shells*, ch. 8).
//!
//! Separated form for harmonic `n` with generalised coordinates `p(t), q(t)` and the unknown
//! meridian profiles `U, V, W, X, Y` of `θ` (the same patterns as the inextensional mode,
//! physics brief §3):
//! `u, w, x = (U, W, X)(θ) (p cos nφ + q sin nφ)`, `v, y = (V, Y)(θ) (p sin nφ - q cos nφ)`.
//! The fields, their jets and their substitution are those of [`hrg_model::fields`]; this
//! module says only which fields the models have and which pattern each one follows.

pub use hrg_model::fields::{Fields, Pattern, profile_name};

/// The circumferential pattern of a field: [`Pattern::Cosine`] (`p cos nφ + q sin nφ`) for
/// `u, w, x`, [`Pattern::Sine`] (`p sin nφ - q cos nφ`) for `v, y`.
pub fn pattern(name: &str) -> Pattern {
    match name {
        "u" | "w" | "x" => Pattern::Cosine,
        _ => Pattern::Sine,
    }
}

/// The separated form for harmonic `n` of the named fields with unknown profiles (module
/// documentation).
pub fn separated(names: &[&str], n: u32) -> Fields {
    let fields: Vec<(&str, Pattern)> = names.iter().map(|&f| (f, pattern(f))).collect();
    Fields::separated_unknown(n, &fields)
}
