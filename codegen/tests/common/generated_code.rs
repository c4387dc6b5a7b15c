//! Looking at generated code from the tests: the identifiers it is made
//! of, and the mnemonics `rustc -O` compiles it to. Shared by
//! `codegen/tests/descriptions.rs`, `codegen/tests/long_chains.rs` and the
//! root `tests/snapshot.rs` (each includes this file with `#[path]`).
#![allow(dead_code)]

use proc_macro2::{Delimiter, TokenStream, TokenTree};
use std::path::Path;

/// Words that would mean a branch, a loop, a panic or an allocation.
pub const FORBIDDEN: [&str; 10] = ["if", "match", "for", "while", "loop", "unsafe", "panic", "unwrap", "Vec", "Box"];

/// Every identifier of `code`, except the `for` of an `impl Trait for Type`
/// header (the x4 lanes' arithmetic), which is not a loop, and the bodies
/// of `sin_cos_all`: on x86-64 a loop over at most eight angles that the
/// compiler unrolls (the assembly checks of `codegen/tests/descriptions.rs`
/// find no jump), elsewhere the same steps unrolled under `if`s on the
/// constant `N` (`benches/thumbv7em.rs` and `tests/thumbv7em_analysis.rs`
/// find no branch on a Cortex-M4F).
/// Also skipped: the loops of inverse kinematics, which are loops by nature
/// (`mod ik_kernel`: limits, statuses, damped least squares; and the bodies
/// of `inverse_kinematics` and `inverse_kinematics_near`, which call it);
/// their own tests (`codegen/tests/ik_numeric.rs`, `tests/inverse_kinematics.rs`)
/// check them. The closed form itself, `inverse_kinematics_closed_form`, is
/// checked here like every other function.
pub fn words(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    idents(code.parse().expect("generated code is Rust tokens"), &mut out);
    out
}

fn idents(tokens: TokenStream, out: &mut Vec<String>) {
    let mut impl_header = false;
    let mut unrolled = false;
    for t in tokens {
        match t {
            TokenTree::Ident(i) if impl_header && i == "for" => {}
            TokenTree::Ident(i) => {
                impl_header |= i == "impl";
                let after = |w: &str| out.last().is_some_and(|l| l == w);
                unrolled |= i == "sin_cos_all" && after("fn");
                unrolled |= i == "ik_kernel" && after("mod");
                unrolled |= (i == "inverse_kinematics" || i == "inverse_kinematics_near") && after("fn");
                out.push(i.to_string());
            }
            TokenTree::Group(g) if unrolled && g.delimiter() == Delimiter::Brace => unrolled = false,
            TokenTree::Group(g) => {
                impl_header &= g.delimiter() != Delimiter::Brace;
                idents(g.stream(), out);
            }
            _ => {}
        }
    }
}

/// A fresh temporary directory of this test process, named after `name`.
pub fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("kanegen-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Compiles `source` (as `dir/main.rs`) with `rustc --edition 2021 -O` and
/// `args`, in `dir`; fails the test with rustc's message if it fails.
pub fn rustc(dir: &Path, source: &str, args: &[&str]) {
    rustc_with(dir, source, "-O", args);
}

/// [`rustc`] at `-C opt-level=1`: values do not depend on the level (Rust
/// does not reassociate floating point at any), compile time does.
pub fn rustc_opt1(dir: &Path, source: &str, args: &[&str]) {
    rustc_with(dir, source, "-Copt-level=1", args);
}

fn rustc_with(dir: &Path, source: &str, opt: &str, args: &[&str]) {
    let file = dir.join("main.rs");
    std::fs::write(&file, source).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = std::process::Command::new(rustc)
        .args(["--edition", "2021", opt])
        .args(args)
        .arg(&file)
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// Runs `exe` with `input` on its stdin and returns its stdout; fails the
/// test if it fails. The input is written from another thread: a program
/// that prints as it reads outgrows a pipe's buffer before it has read all
/// its input.
pub fn run_with_input(exe: &Path, input: String) -> String {
    let mut child = std::process::Command::new(exe)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || std::io::Write::write_all(&mut stdin, input.as_bytes()));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap().unwrap();
    assert!(out.status.success(), "{} failed", exe.display());
    String::from_utf8(out.stdout).unwrap()
}

/// Compiles `code` and `exports` (`#[no_mangle]` wrappers, so that the
/// `#[inline]` functions are emitted) with `rustc -O --emit asm` and returns
/// the assembly's mnemonics.
pub fn mnemonics(name: &str, code: &str, exports: &str) -> Vec<String> {
    let dir = scratch(&format!("{name}-asm"));
    rustc(&dir, &format!("{code}\n{exports}"), &["--crate-type", "lib", "--emit=asm", "-o", "module.s"]);
    let asm = std::fs::read_to_string(dir.join("module.s")).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    asm.lines().filter_map(|l| l.split_whitespace().next()).filter(|m| !m.ends_with(':')).map(String::from).collect()
}
