//! # hrg-derivations: the derivation narrative and its renderer
//!
//! Definition. The steps of the paper's derivations, in the paper's order, one module per
//! section ([`section3`]: the ideal resonator), each step a [`step::Step`] whose equations are
//! values computed by `hrg-model`. [`render`] is the one renderer for the terminal, the
//! snapshots and the docs.
//!
//! Requirements. Steps are computed, not typed in: the mode number, the pole angle and the
//! material flow through all of them. Rendering is deterministic.
//!
//! Reference. Huo, Ren, Yi & Wang, *Motion equations of hemispherical resonator and analysis of
//! frequency split caused by slight mass non-uniformity*, Chinese Journal of Aeronautics, 2020.

pub mod balancing;
pub mod factor;
pub mod gyro;
pub mod main_job;
pub mod render;
pub mod section3;
pub mod section4;
pub mod shells;
pub mod step;

pub use render::Format;
pub use step::{Derivation, Step};
