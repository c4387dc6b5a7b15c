//! The kanegen crate's integration tests, one module per file, in one binary
//! (`autotests = false` in `Cargo.toml`): linking one test binary instead of
//! one per file saves minutes of CI. Run them all with
//! `cargo test --release --test suite`, or one file's with a filter, e.g.
//! `cargo test --release --test suite snapshot::`.
mod common;
#[path = "../codegen/tests/common/generated_code.rs"]
mod generated_code;

mod atan2_sqrt;
mod c_prefix;
mod cli_messages;
mod controller_functions;
mod doc_links;
mod exit_status;
mod generate_cli;
mod generate_warnings;
mod generated_docs;
mod generated_vs_recursive;
mod identify_consistent;
mod identify_end_to_end;
mod identify_figure;
mod identify_rejects;
mod identities;
mod ik_cli;
mod inverse_kinematics;
mod legged_robots;
mod non_physical;
mod paper;
mod paper_figures;
mod parameters;
mod readme_example;
mod rehab;
mod robot_warnings;
mod self_contained;
mod sin_cos;
mod snap_angles_cli;
mod snapshot;
mod thumbv7em_analysis;
mod torques_options;
mod trajectory_tool;
mod ur10_model;
mod x86_64_v3_lanes;
mod x8_lanes;
