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

/// Every identifier, except the `for` of an `impl Trait for Type` header
/// (the x4 lanes' arithmetic), which is not a loop, and the body of
/// `sin_cos_all`: its loop over at most eight angles is unrolled by the
/// compiler, which `codegen/tests/descriptions.rs` checks in the compiled
/// code (no jump at all).
fn idents(tokens: TokenStream, out: &mut Vec<String>) {
    let mut impl_header = false;
    let mut unrolled = false;
    for t in tokens {
        match t {
            TokenTree::Ident(i) if impl_header && i == "for" => {}
            TokenTree::Ident(i) => {
                impl_header |= i == "impl";
                unrolled |= i == "sin_cos_all" && out.last().is_some_and(|w| w == "fn");
                out.push(i.to_string());
            }
            TokenTree::Group(g) if unrolled && g.delimiter() == proc_macro2::Delimiter::Brace => unrolled = false,
            TokenTree::Group(g) => {
                impl_header &= g.delimiter() != proc_macro2::Delimiter::Brace;
                idents(g.stream(), out);
            }
            _ => {}
        }
    }
}

#[test]
fn generated_code_has_no_branches_or_loops() {
    let code = Config::new(Robot::ur10()).generate().unwrap().code;
    let tokens: TokenStream = code.parse().unwrap();
    let mut words = Vec::new();
    idents(tokens, &mut words);
    for keyword in ["if", "match", "for", "while", "loop", "unsafe", "panic", "unwrap", "Vec", "Box"] {
        assert!(!words.iter().any(|w| w == keyword), "generated code contains `{keyword}`");
    }
    // Sanity: the scan does see the code, and the functions call `sin_cos_all`.
    assert!(words.iter().filter(|w| *w == "fn").count() >= 14);
    assert!(words.iter().filter(|w| *w == "sin_cos_all").count() >= 14);
}
