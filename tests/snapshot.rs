//! The checked-in generated UR10 code (`ur10-generated/snapshot/ur10.rs`, as
//! `ur10-generated/build.rs` configures it, with the `na` module and the
//! `f32::x8` batch, for review) must equal a fresh generation byte for byte, and contain no
//! branches or loops. `KANEGEN_BLESS=1 cargo test --test suite snapshot::`
//! rewrites the snapshot after a deliberate change.
use kanegen::codegen::{Config, Robot};

use crate::generated_code;

const SNAPSHOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/ur10-generated/snapshot/ur10.rs");

#[test]
fn snapshot_matches_fresh_generation() {
    let fresh = Config::new(Robot::ur10()).nalgebra(true).x8(true).generate().unwrap().code;
    if std::env::var_os("KANEGEN_BLESS").is_some() {
        std::fs::write(SNAPSHOT, &fresh).unwrap();
    }
    let checked_in = std::fs::read_to_string(SNAPSHOT).unwrap();
    assert!(
        checked_in == fresh,
        "ur10-generated/snapshot/ur10.rs is stale: review the change and run \
         `KANEGEN_BLESS=1 cargo test --release --test suite snapshot::`"
    );
}

#[test]
fn generated_code_has_no_branches_or_loops() {
    let code = Config::new(Robot::ur10()).x8(true).generate().unwrap().code;
    let words = generated_code::words(&code);
    for keyword in generated_code::FORBIDDEN {
        assert!(!words.iter().any(|w| w == keyword), "generated code contains `{keyword}`");
    }
    // Sanity: the scan does see the code, and the functions call `sin_cos_all`.
    assert!(words.iter().filter(|w| *w == "fn").count() >= 14);
    assert!(words.iter().filter(|w| *w == "sin_cos_all").count() >= 14);
}
