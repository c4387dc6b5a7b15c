//! The generated UR10's `f32` functions as a Cortex-M4F
//! (`thumbv7em-none-eabihf`) runs them: static instructions by class, code
//! and stack bytes, the branches (none allowed but jumps over a literal
//! pool), and cycle estimates from the Cortex-M4's published timings.
//!
//! ```sh
//! cargo bench --bench thumbv7em                  # print the table
//! cargo bench --bench thumbv7em -- --markdown    # the same, as docs/microcontroller.md's table
//! cargo bench --bench thumbv7em -- --check       # fail on a branch, or on growth > 3 % over the baseline
//! cargo bench --bench thumbv7em -- --bless       # rewrite the baseline
//! ```
//!
//! It generates the UR10 as `ur10-generated/build.rs` does, wraps each
//! `f32` function in a `#[no_mangle]` function (so that the `#[inline]`
//! ones are emitted), compiles that with `rustc -C opt-level=3 --target
//! thumbv7em-none-eabihf --emit asm,obj` (one codegen unit) and reads the
//! assembly ([`analysis`]) and the object's symbol sizes. Left out: the
//! scalar helpers (`sin_cos`, `atan2`, …, inlined into the rest) and the
//! numeric inverse kinematics (`inverse_kinematics`,
//! `inverse_kinematics_near`), which loop by nature. The baseline is
//! `benches/thumbv7em.baseline`, `name instructions code_bytes
//! stack_bytes memset_calls` per line; `.ci/run` runs `--check`. A
//! branch fails it, except a jump over a literal pool (forward, nothing
//! but data in between) and a call of the compiler's `memset`
//! (`__aeabi_memclr4`, zeroing a large output), which are reported; a
//! `memset` call more than the baseline's fails too. Without the target's
//! standard library it prints that it skipped and succeeds.
#[path = "thumbv7em/analysis.rs"]
mod analysis;

use analysis::Figures;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, ExitCode};

const TARGET: &str = "thumbv7em-none-eabihf";
/// The growth `--check` tolerates over the baseline.
const TOLERANCE: f64 = 0.03;
const BASELINE: &str = "benches/thumbv7em.baseline";
/// The clock of the cycle estimates' µs (an STM32F4's maximum).
const MHZ: f64 = 168.0;
/// Not reported: the helpers, and the loops of the numeric inverse kinematics.
const SKIPPED: [&str; 6] = ["sin_cos", "sign", "atan2", "sqrt", "inverse_kinematics", "inverse_kinematics_near"];

/// The crate compiled for the target: the generated module and one
/// `#[no_mangle]` wrapper per reported `f32` function; and their names.
fn wrapped_source() -> Result<(String, Vec<String>), String> {
    use kanegen::codegen::{Config, Robot};
    let code = Config::new(Robot::ur10()).generate().map_err(|e| format!("cannot generate the UR10: {e}"))?.code;
    let file = syn::parse_file(&code).map_err(|e| format!("the generated code does not parse: {e}"))?;
    let f32_items = file
        .items
        .iter()
        .find_map(|item| match item {
            syn::Item::Mod(m) if m.ident == "f32" => m.content.as_ref().map(|(_, items)| items),
            _ => None,
        })
        .ok_or("the generated code has no `mod f32`")?;
    let (mut wrappers, mut names) = (Vec::new(), Vec::new());
    for item in f32_items {
        let syn::Item::Fn(f) = item else { continue };
        let name = &f.sig.ident;
        if !matches!(f.vis, syn::Visibility::Public(_)) || SKIPPED.iter().any(|s| name == s) {
            continue;
        }
        let args = f.sig.inputs.iter().filter_map(|a| match a {
            syn::FnArg::Typed(t) => Some(&t.pat),
            syn::FnArg::Receiver(_) => None,
        });
        let (inputs, output) = (&f.sig.inputs, &f.sig.output);
        wrappers.push(quote::quote! {
            #[no_mangle]
            pub fn #name(#inputs) #output { super::ur10::f32::#name(#(#args),*) }
        });
        names.push(name.to_string());
    }
    let source = format!(
        "#![no_std]\n#![allow(unused)]\npub mod ur10 {{\n{code}\n}}\npub mod exports {{\nuse super::ur10::f32::*;\n{}\n}}\n",
        quote::quote!(#(#wrappers)*)
    );
    Ok((source, names))
}

/// Compiles the wrapped module for the target; `None` if the target's
/// standard library is not installed.
fn compile(dir: &Path, source: &str) -> Result<Option<(String, Vec<u8>)>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let (lib, asm, obj) = (dir.join("lib.rs"), dir.join("lib.s"), dir.join("lib.o"));
    std::fs::write(&lib, source).map_err(|e| format!("cannot write {}: {e}", lib.display()))?;
    let emit = format!("--emit=asm={},obj={}", asm.display(), obj.display());
    let out = Command::new("rustc")
        .args(["--edition", "2021", "-C", "opt-level=3", "-C", "codegen-units=1", "--crate-type", "lib"])
        .args(["--target", TARGET, &emit])
        .arg(&lib)
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        if stderr.contains("can't find crate for `core`") || stderr.contains("target may not be installed") {
            return Ok(None);
        }
        return Err(format!("rustc failed for {TARGET}:\n{stderr}"));
    }
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()));
    Ok(Some((String::from_utf8_lossy(&read(&asm)?).into_owned(), read(&obj)?)))
}

/// `name → [instructions, code bytes, stack bytes, memset calls]` of a baseline file.
fn read_baseline(path: &Path) -> Result<BTreeMap<String, [u64; 4]>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut map = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let parts: Vec<&str> = line.split_whitespace().collect();
        let numbers: Option<Vec<u64>> = parts.iter().skip(1).map(|p| p.parse().ok()).collect();
        match (parts.first(), numbers.as_deref()) {
            (Some(name), Some(&[a, b, c, d])) => {
                map.insert(name.to_string(), [a, b, c, d]);
            }
            _ => {
                return Err(format!(
                    "{}:{}: expected `NAME INSTRUCTIONS CODE_BYTES STACK_BYTES MEMSET_CALLS`, found `{line}`",
                    path.display(),
                    i + 1
                ))
            }
        }
    }
    Ok(map)
}

/// One function's measured figures, as the baseline stores them.
fn triple(f: &Figures, code: u32) -> [u64; 4] {
    [f.instructions as u64, u64::from(code), u64::from(f.stack_bytes), f.memset_calls as u64]
}

fn print_table(rows: &[(String, Figures, u32)], markdown: bool) {
    let us = |c: u32| f64::from(c) / MHZ;
    if markdown {
        println!(
            "| `f32::` | instructions | FP arith. (div, sqrt) | loads, stores | other | pool jumps | memset calls \
             | code bytes | stack bytes | cycles (est.) | µs at 168 MHz (est.) |"
        );
        println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    } else {
        println!(
            "{:<30} {:>6} {:>10} {:>6} {:>6} {:>5} {:>6} {:>6} {:>6} {:>11} {:>11}",
            "f32::", "instr", "fp(div/sq)", "ld/st", "other", "jumps", "memset", "code", "stack", "cycles", "µs@168"
        );
    }
    for (name, f, code) in rows {
        let fp = format!("{} ({})", f.fp_arith, f.div_sqrt);
        let cycles = format!("{}–{}", f.cycles.0, f.cycles.1);
        let micros = format!("{:.1}–{:.1}", us(f.cycles.0), us(f.cycles.1));
        let (n, ls, o, j, ms, st) =
            (f.instructions, f.loads_stores, f.other, f.pool_jumps, f.memset_calls, f.stack_bytes);
        if markdown {
            println!("| `{name}` | {n} | {fp} | {ls} | {o} | {j} | {ms} | {code} | {st} | {cycles} | {micros} |");
        } else {
            println!(
                "{name:<30} {n:>6} {fp:>10} {ls:>6} {o:>6} {j:>5} {ms:>6} {code:>6} {st:>6} {cycles:>11} {micros:>11}"
            );
        }
    }
}

fn run() -> Result<ExitCode, String> {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let flag = |f: &str| args.iter().any(|a| a == f);
    let (check, bless, markdown) = (flag("--check"), flag("--bless"), flag("--markdown"));
    let (source, names) = wrapped_source()?;
    let dir = std::env::temp_dir().join(format!("kanegen-thumbv7em-{}", std::process::id()));
    let compiled = compile(&dir, &source);
    std::fs::remove_dir_all(&dir).ok();
    let Some((asm, object)) = compiled? else {
        println!("thumbv7em: skipped, the {TARGET} standard library is not installed (rustup target add {TARGET})");
        return Ok(ExitCode::SUCCESS);
    };
    let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let figures = analysis::analyse(&asm, &name_refs);
    let sizes = analysis::elf32_function_sizes(&object)?;
    let mut rows = Vec::new();
    let mut problems = Vec::new();
    for name in &names {
        match (figures.get(name), sizes.get(name)) {
            (Some(f), Some(code)) => match analysis::only_callee(&asm, f) {
                // Not inlined into its wrapper: the function itself, and the wrapper's frame.
                Some(callee) => {
                    let mut inner = analysis::analyse(&asm, &[callee]).remove(callee).unwrap_or_default();
                    inner.stack_bytes += f.stack_bytes;
                    rows.push((name.clone(), inner, sizes.get(callee).copied().unwrap_or(0)));
                }
                None => rows.push((name.clone(), f.clone(), *code)),
            },
            _ => problems.push(format!("{name}: not found in the compiled code")),
        }
    }
    print_table(&rows, markdown);
    let total: u32 = rows.iter().map(|r| r.2).sum();
    println!("({} functions, {total} code bytes in all; cycles estimated from the Cortex-M4 TRM timings, zero wait states, no stalls; memset not counted)", rows.len());
    for (name, f, _) in &rows {
        if !f.branches.is_empty() {
            problems.push(format!("{name}: branches {:?}", f.branches));
        }
    }
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(BASELINE);
    if check {
        let baseline = read_baseline(&path)?;
        for (name, f, code) in &rows {
            let now = triple(f, *code);
            match baseline.get(name) {
                Some(base) => {
                    let what = ["instructions", "code bytes", "stack bytes", "memset calls"];
                    for (i, ((what, b), n)) in what.iter().zip(base).zip(now).enumerate() {
                        let tolerance = if i == 3 { 0.0 } else { TOLERANCE };
                        if n as f64 > *b as f64 * (1.0 + tolerance) {
                            problems.push(format!("{name}: {what} {b} → {n}"));
                        }
                    }
                }
                None => problems.push(format!("{name}: not in the baseline")),
            }
        }
    }
    if bless {
        let mut text = String::from(
            "# The generated UR10's f32 functions on thumbv7em-none-eabihf: instructions, code bytes,\n\
             # stack bytes and memset calls, written by `cargo bench --bench thumbv7em -- --bless`.\n",
        );
        for (name, f, code) in &rows {
            let [a, b, c, d] = triple(f, *code);
            text.push_str(&format!("{name} {a} {b} {c} {d}\n"));
        }
        kanegen::codegen::write_atomic(&path, text.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    if !problems.is_empty() {
        eprintln!(
            "error: on {TARGET}:\n  {}\nA branch is a defect of the printer; a growth over {:.0} % that is intended is \
             blessed with `cargo bench --bench thumbv7em -- --bless` (commit {BASELINE}).",
            problems.join("\n  "),
            TOLERANCE * 100.0
        );
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
