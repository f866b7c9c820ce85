//! The errors of the finite-element layer.
//!
//! Definition. [`FemError`] names what failed in the FE computation, with the numbers that
//! show it: a factorisation (`K - sigma M` not positive definite), the Lanczos process (no
//! Ritz values, or not converged at its step limit), the mode search (no wineglass mode among
//! the modes computed), the refinement sequence (too few meshes for an estimate). Input that
//! the analysis refuses, and a failure of the inextensional model derived beside the meshes,
//! are [`hrg_model::ModelError`]s, carried as [`FemError::Model`]: this crate depends on
//! `hrg-model`, so the two layers meet here, and `ModelError::Structure` stays the algebra's.
//!
//! Requirements. Every variant's message says what failed; the command line adds what the
//! user can change (`src/fem.rs`).
//!
//! Reference. The layered error types of diffsol (`crates/diffsol/src/error.rs`) and argmin
//! (`core/errors.rs`), as in `../shared/style.md`.

use hrg_model::ModelError;
use std::fmt;

/// What failed in the FE computation (module doc).
#[derive(Debug)]
pub enum FemError {
    /// The input was refused, or the inextensional model beside the meshes failed.
    Model(ModelError),
    /// `K - sigma M` has a pivot that is not positive (at `column` of the profile).
    NotPositiveDefinite {
        /// The column of the failing pivot.
        column: usize,
        /// The pivot.
        pivot: f64,
    },
    /// The Lanczos process produced no Ritz values (an empty problem).
    NoRitzValues,
    /// The Lanczos process reached its step limit with pairs unconverged.
    LanczosNotConverged {
        /// Steps taken.
        steps: usize,
        /// Pairs wanted.
        wanted: usize,
        /// Pairs converged (the lowest ones, in order).
        converged: usize,
    },
    /// No wineglass mode (module doc of [`crate::wineglass`]) among the modes computed: a
    /// modelling result (the shell's lowest modes of harmonic `n` are of another kind).
    NoWineglassMode {
        /// The harmonic `n`.
        harmonic: u32,
        /// How many of its lowest modes were examined.
        searched: usize,
        /// Their frequencies on the mesh, Hz.
        frequencies_hz: Vec<f64>,
    },
    /// The Sturm count of `K - mu M` differs from the number of modes Lanczos found below
    /// `mu`: a mode was missed.
    MissedModes {
        /// `sqrt(mu) / (2 pi)`, Hz.
        below_hz: f64,
        /// Modes Lanczos found below it.
        found: usize,
        /// Negative pivots of `K - mu M`.
        sturm: usize,
    },
    /// The first meshes a bound needs would exceed the memory or work bound
    /// ([`crate::cost`]): predicted before any is solved.
    BeyondCostBound {
        /// The level of the last of them.
        level: usize,
        /// Its unknowns (predicted).
        dofs: usize,
        /// Its memory, bytes (predicted).
        bytes: f64,
        /// The work of all of them, multiply-adds (predicted).
        work: f64,
    },
    /// A sequence whose bound was required did not reach the tolerance.
    NotConverged {
        /// Why it ended.
        termination: crate::sequence::Termination,
        /// The largest relative error estimate of `f`, `K`, `c` it reached.
        relative_error: f64,
    },
    /// The ordering or symbolic analysis of the sparse pattern of a set of unknowns
    /// ([`crate::sparse::Pattern`]) ran out of memory (or the pattern has `2^32` entries).
    SparseAnalysis {
        /// The unknowns.
        unknowns: usize,
    },
    /// The refinement sequence ended with fewer meshes than an estimate needs.
    TooFewMeshes {
        /// Meshes solved.
        solved: usize,
        /// Meshes needed.
        needed: usize,
    },
}

impl fmt::Display for FemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FemError::Model(e) => write!(f, "{e}"),
            FemError::NotPositiveDefinite { column, pivot } => write!(
                f,
                "K - sigma M is not positive definite (pivot {pivot:e} in column {column})"
            ),
            FemError::NoRitzValues => write!(f, "Lanczos produced no Ritz values"),
            FemError::SparseAnalysis { unknowns } => write!(
                f,
                "the sparse analysis of {unknowns} unknowns failed (out of memory)"
            ),
            FemError::LanczosNotConverged {
                steps,
                wanted,
                converged,
            } => write!(
                f,
                "Lanczos did not converge: {converged} of the {wanted} lowest modes after \
                 {steps} steps (the step limit)"
            ),
            FemError::NoWineglassMode {
                harmonic,
                searched,
                frequencies_hz,
            } => {
                let fs: Vec<String> = frequencies_hz.iter().map(|f| format!("{f:.0}")).collect();
                write!(
                    f,
                    "no wineglass mode among the lowest {searched} modes of harmonic {harmonic} \
                     ({} Hz): none has a normal displacement of one sign along the meridian, \
                     largest at the rim",
                    fs.join(", ")
                )
            }
            FemError::MissedModes {
                below_hz,
                found,
                sturm,
            } => write!(
                f,
                "the Sturm count of K - mu M finds {sturm} modes below {below_hz:.6e} Hz, \
                 Lanczos {found}"
            ),
            FemError::BeyondCostBound {
                level,
                dofs,
                bytes,
                work,
            } => write!(
                f,
                "the {} meshes of an error bound exceed the cost bounds: the last (level \
                 {level}) would have about {dofs} unknowns and need {:.1} GB (bound {:.1} GB), \
                 all of them about {:.0} s (bound {:.0} s)",
                crate::refinement::MIN_MESHES,
                bytes / 1e9,
                crate::cost::MEMORY_BOUND_BYTES / 1e9,
                crate::cost::Cost::seconds(*work),
                crate::cost::Cost::seconds(crate::cost::WORK_BOUND),
            ),
            FemError::NotConverged {
                termination,
                relative_error,
            } => {
                let why = match termination {
                    crate::sequence::Termination::Converged => "a check of K or c failed".into(),
                    crate::sequence::Termination::LevelsExhausted => "the levels ran out".into(),
                    crate::sequence::Termination::CostBound { cost, .. } => {
                        format!("the cost bound came first at level {}", cost.level)
                    }
                };
                write!(
                    f,
                    "the mesh sequence did not bound the frequency within its tolerance ({why}; \
                     relative error estimate {relative_error:.1e})"
                )
            }
            FemError::TooFewMeshes { solved, needed } => write!(
                f,
                "the mesh sequence ended after {solved} meshes; an estimate needs {needed}"
            ),
        }
    }
}

impl std::error::Error for FemError {}

impl From<ModelError> for FemError {
    fn from(e: ModelError) -> Self {
        FemError::Model(e)
    }
}
