//! The integration-test crate of `hrg`: cross-crate checks against the anchors of the physics
//! brief, the independent reference data in `tests/reference/`, limits, scaling laws, a
//! time-domain integration, the command line, and the snapshots of every derivation step.

mod anchors;
mod citation;
mod cli;
mod closing_the_loop;
mod completions;
mod derive_json;
mod docs;
mod docs_fe;
mod eqforms;
mod error_messages;
mod fem;
mod fem_design;
mod fem_imperfect;
mod fem_point_mass;
mod fem_qbudget;
mod fixtures;
mod gyro;
mod identify;
mod json_schema;
mod number_lines;
mod presentation;
mod process;
mod provenance;
mod readme;
mod reference;
mod render_style;
mod robustness;
mod s3forms;
mod scaling;
mod schemas;
mod shells;
mod snapshots;
mod source_lines;
mod split;
mod standard_streams;
mod suggestions;
mod temperature;
mod terminal_width;
mod time_domain;
mod trim;
mod trim_fem;
mod typesetting;
