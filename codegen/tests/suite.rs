//! kanegen-codegen's integration tests, one module per file, in one binary
//! (`autotests = false` in `codegen/Cargo.toml`): one test binary to compile
//! and link instead of one per file. Run them all with
//! `cargo test --release -p kanegen-codegen --test suite`, or one file's
//! with a filter, e.g. `cargo test --release -p kanegen-codegen --test suite
//! contact_dynamics::`.

/// The helpers the files share.
mod common {
    pub mod dh_chain;
    pub mod generated_code;
    pub mod random_tree;
    pub mod reference_values;
    pub mod solo12;
}

mod articulated_body;
mod c_comments;
mod centroidal;
mod contact_dynamics;
mod contact_standing;
mod descriptions;
mod floating_derivatives;
mod floating_derivatives_pinocchio;
mod floating_identities;
mod floating_pinocchio;
mod floating_x4;
mod ik_numeric;
mod ik_round_trip;
mod long_chains;
mod mutations;
mod no_panic;
mod parameters;
mod random_robots;
mod rejected;
mod snap_angles;
mod task_space;
mod warnings;
