//! The checked-in generated UR10 code (`ur10-generated/snapshot/ur10.rs`, as
//! `ur10-generated/build.rs` configures it, with the `na` module,
//! for review) must equal a fresh generation byte for byte, and contain no
//! branches or loops. `KANEGEN_BLESS=1 cargo test --test snapshot`
//! rewrites the snapshot after a deliberate change.
use kanegen::codegen::{Config, Robot};
use proc_macro2::{TokenStream, TokenTree};

const SNAPSHOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/ur10-generated/snapshot/ur10.rs");

#[test]
fn snapshot_matches_fresh_generation() {
    let fresh = Config::new(Robot::ur10()).nalgebra(true).generate().unwrap().code;
    if std::env::var_os("KANEGEN_BLESS").is_some() {
        std::fs::write(SNAPSHOT, &fresh).unwrap();
    }
    let checked_in = std::fs::read_to_string(SNAPSHOT).unwrap();
    assert!(
        checked_in == fresh,
        "ur10-generated/snapshot/ur10.rs is stale: review the change and run \
         `KANEGEN_BLESS=1 cargo test --release --test snapshot`"
    );
}

fn idents(tokens: TokenStream, out: &mut Vec<String>) {
    for t in tokens {
        match t {
            TokenTree::Ident(i) => out.push(i.to_string()),
            TokenTree::Group(g) => idents(g.stream(), out),
            _ => {}
        }
    }
}

#[test]
fn generated_code_has_no_branches_or_loops() {
    let code = Config::new(Robot::ur10()).generate().unwrap().code;
    // `impl Trait for Type` headers (the x4 lanes' arithmetic) are not loops.
    let code: String = code
        .lines()
        .map(|l| if l.trim_start().starts_with("impl ") { "impl X {" } else { l })
        .collect::<Vec<_>>()
        .join("\n");
    assert!(code.contains("impl X {"), "the x4 module's operator impls are gone: update this test");
    let tokens: TokenStream = code.parse().unwrap();
    let mut words = Vec::new();
    idents(tokens, &mut words);
    for keyword in ["if", "match", "for", "while", "loop", "unsafe", "panic", "unwrap", "Vec", "Box"] {
        assert!(!words.iter().any(|w| w == keyword), "generated code contains `{keyword}`");
    }
    // Sanity: the scan does see the code.
    assert!(words.iter().filter(|w| *w == "fn").count() >= 14);
}
