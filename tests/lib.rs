//! The integration-test crate of `hrg`: cross-crate checks against the anchors of the physics
//! brief, the independent reference data in `tests/reference/`, limits, scaling laws, a
//! time-domain integration, the command line, and the snapshots of every derivation step.

mod anchors;
mod cli;
mod docs;
mod docs_fe;
mod fem;
mod fixtures;
mod gyro;
mod presentation;
mod process;
mod provenance;
mod readme;
mod reference;
mod render_style;
mod robustness;
mod scaling;
mod shells;
mod snapshots;
mod split;
mod terminal_width;
mod time_domain;
mod trim;
