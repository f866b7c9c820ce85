//! # hrg: the command line of the hemispherical-resonator derivation
//!
//! `hrg` (no arguments) derives every step for the built-in default resonator;
//! `hrg derive`, `hrg frequency` take the resonator options of [`cli::ResonatorArgs`].
//! Modal coordinates are normalised so that the rim meridional amplitude is 1 (`U(π/2) = 1`).

pub mod cli;
pub mod fem;
pub mod gyro;
pub mod models;
pub mod output;
pub mod split;
pub mod trim;
