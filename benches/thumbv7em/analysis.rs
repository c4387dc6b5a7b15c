//! What one function compiles to on a Cortex-M4F, read from `rustc
//! --emit asm` (ARM syntax, LLVM's directives) and the object file's
//! symbol table: its instructions by class, branches, stack frame, code
//! bytes, and a cycle estimate from the Cortex-M4's published timings.
//! Used by `benches/thumbv7em.rs`; `tests/thumbv7em_analysis.rs` tests it.
#![allow(dead_code)]

use std::collections::BTreeMap;

/// One function's figures.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Figures {
    /// All instructions (not directives, labels or literal-pool data).
    pub instructions: usize,
    /// FP arithmetic: `vadd vsub vmul vnmul vmla vmls vnmla vnmls vfma vfms
    /// vfnma vfnms vneg vabs vdiv vsqrt`.
    pub fp_arith: usize,
    /// Of those, `vdiv` and `vsqrt` (14 cycles each).
    pub div_sqrt: usize,
    /// Loads and stores: `ldr* str* ldm* stm* push pop vldr vstr vldm* vstm* vpush vpop`.
    pub loads_stores: usize,
    /// Everything else (integer ALU, `vmov`, `vcvt`, `vcmp`, `it`, branches).
    pub other: usize,
    /// Unconditional forward jumps over a literal pool (data between the jump and its
    /// target, nothing else): not data-dependent, 2–4 cycles each.
    pub pool_jumps: usize,
    /// Every other branch or call (conditional, backward, `bl`, `cbz`, `tbb`…), as
    /// `mnemonic target`; a branch-free function has none.
    pub branches: Vec<String>,
    /// Calls of the compiler's `memset` (`bl __aeabi_memclr*`, `__aeabi_memset*`), which
    /// the compiler emits to zero a large output: a loop of its own, not counted here.
    pub memset_calls: usize,
    /// The stack frame (bytes): the `.save`d core registers (4 each), the `.vsave`d
    /// FP registers (8 per `d`, 4 per `s`) and the `.pad`s.
    pub stack_bytes: u32,
    /// Literal-pool data inside the function (bytes of `.long`/`.short`/`.byte`).
    pub pool_bytes: u32,
    /// Estimated cycles, low and high ([`cycles`]).
    pub cycles: (u32, u32),
}

/// The cycles of one instruction on a Cortex-M4F, (low, high), from the
/// Cortex-M4 Technical Reference Manual's tables (§3.3.1, and the FPU's
/// §7.2.3): FP add, subtract, multiply, negate, absolute value, compare,
/// convert and move 1; the multiply–accumulates 3; `vdiv`/`vsqrt` 14; a
/// single load or store 1–2 (2, or 1 pipelined with a neighbouring one);
/// `ldrd`/`strd` and `vldr`/`vstr` of a `d` register 3; multiple transfers
/// `1 + N` words (`+ P` for a `pop` into `pc`); a branch `1 + P`, the
/// pipeline refill P 1–3; `it` 0–1; integer multiply 1, multiply–accumulate
/// 2, divide 2–12; other data processing 1. It assumes zero-wait-state
/// memory and no stall on a result not yet ready.
pub fn cycles(mnemonic: &str, operands: &str) -> (u32, u32) {
    let m = base(mnemonic);
    let words = || list_words(operands);
    match m {
        "vadd" | "vsub" | "vmul" | "vnmul" | "vneg" | "vabs" | "vcmp" | "vcmpe" | "vcvt" | "vmrs" | "vmsr" | "vsel" => {
            (1, 1)
        }
        // A move of two registers (`vmov s0, s1, r0, r1` or `vmov r0, r1, d0`) takes 2.
        "vmov" => match operands.split(',').count() {
            3 | 4 => (2, 2),
            _ => (1, 1),
        },
        "vmla" | "vmls" | "vnmla" | "vnmls" | "vfma" | "vfms" | "vfnma" | "vfnms" => (3, 3),
        "vdiv" | "vsqrt" => (14, 14),
        "vldr" | "vstr" if operands.trim_start().starts_with('d') => (3, 3),
        "vldr" | "vstr" | "ldr" | "ldrb" | "ldrh" | "ldrsb" | "ldrsh" | "str" | "strb" | "strh" => (1, 2),
        "ldrd" | "strd" => (3, 3),
        "vpush" | "vpop" | "vldmia" | "vldmdb" | "vstmia" | "vstmdb" | "push" | "pop" | "ldm" | "ldmia" | "ldmdb"
        | "stm" | "stmia" | "stmdb" => {
            let n = words() + 1;
            if (m.starts_with("pop") || m.starts_with("ldm")) && operands.contains("pc") {
                (n + 1, n + 3)
            } else {
                (n, n)
            }
        }
        "it" | "itt" | "ite" | "ittt" | "itte" | "itet" | "itee" | "itttt" => (0, 1),
        "mla" | "mls" => (2, 2),
        "sdiv" | "udiv" => (2, 12),
        _ if is_branch(m) => (2, 4),
        _ => (1, 1),
    }
}

/// The mnemonic without its width (`.w`, `.n`) and FP type (`.f32`, `.f64`,
/// `.32`) suffixes.
pub fn base(mnemonic: &str) -> &str {
    mnemonic.split('.').next().unwrap_or(mnemonic)
}

/// The words a register list moves: `{r4, r5, lr}` is 3, `{d8, d9}` is 4.
fn list_words(operands: &str) -> u32 {
    let Some(list) = operands.split('{').nth(1).and_then(|l| l.split('}').next()) else { return 1 };
    list.split(',').map(|r| r.trim()).filter(|r| !r.is_empty()).map(|r| if r.starts_with('d') { 2 } else { 1 }).sum()
}

const CONDITIONS: [&str; 16] =
    ["eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt", "gt", "le"];

/// Whether `m` (a [`base`] mnemonic) transfers control: `b`, `b<cond>`,
/// `bl`, `blx`, `bx`, `cbz`, `cbnz`, `tbb`, `tbh`.
pub fn is_branch(m: &str) -> bool {
    matches!(m, "b" | "bl" | "blx" | "bx" | "cbz" | "cbnz" | "tbb" | "tbh")
        || m.strip_prefix('b').is_some_and(|c| CONDITIONS.contains(&c))
}

fn is_fp_arith(m: &str) -> bool {
    matches!(
        m,
        "vadd"
            | "vsub"
            | "vmul"
            | "vnmul"
            | "vmla"
            | "vmls"
            | "vnmla"
            | "vnmls"
            | "vfma"
            | "vfms"
            | "vfnma"
            | "vfnms"
            | "vneg"
            | "vabs"
            | "vdiv"
            | "vsqrt"
    )
}

fn is_load_store(m: &str) -> bool {
    ["ldr", "str", "ldm", "stm", "push", "pop", "vldr", "vstr", "vldm", "vstm", "vpush", "vpop"]
        .iter()
        .any(|p| m.starts_with(p))
}

/// One line of assembly, classified.
enum Line<'a> {
    /// An instruction: mnemonic and operands (comment removed).
    Insn(&'a str, &'a str),
    /// A label (without the colon).
    Label(&'a str),
    /// Literal-pool data of this many bytes, or an alignment (0).
    Data(u32),
    /// Any other directive.
    Directive(&'a str),
}

fn classify(line: &str) -> Option<Line<'_>> {
    let line = line.split('@').next().unwrap_or("").trim();
    if line.is_empty() {
        return None;
    }
    if let Some(label) = line.strip_suffix(':') {
        return Some(Line::Label(label));
    }
    let (head, rest) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
    Some(match head {
        ".long" | ".word" => Line::Data(4),
        ".short" | ".hword" => Line::Data(2),
        ".byte" => Line::Data(1),
        ".p2align" | ".align" => Line::Data(0),
        _ if head.starts_with('.') => Line::Directive(line),
        _ => Line::Insn(head, rest.trim()),
    })
}

/// The figures of every function of `asm` named in `names`, by name.
/// A function runs from its `name:` label to the `.fnend` (or
/// `.Lfunc_end`) after it.
pub fn analyse(asm: &str, names: &[&str]) -> BTreeMap<String, Figures> {
    let lines: Vec<&str> = asm.lines().collect();
    let mut out = BTreeMap::new();
    for name in names {
        let label = format!("{name}:");
        let Some(start) = lines.iter().position(|l| l.trim() == label) else { continue };
        let end = lines[start..]
            .iter()
            .position(|l| {
                let l = l.trim();
                l == ".fnend" || l.starts_with(".Lfunc_end")
            })
            .map_or(lines.len(), |e| start + e);
        out.insert(name.to_string(), figures(&lines[start + 1..end]));
    }
    out
}

/// The one function `name` calls or jumps to, if that is its only branch
/// (`bl S` or `b S`, `S` a function of `asm`): a function too large for
/// LLVM to inline into its wrapper.
pub fn only_callee<'a>(asm: &'a str, f: &Figures) -> Option<&'a str> {
    let [branch] = f.branches.as_slice() else { return None };
    let (m, target) = branch.split_once(' ')?;
    let target = target.trim();
    let label = format!("{target}:");
    let found = asm.lines().find(|l| l.trim() == label)?;
    matches!(base(m), "b" | "bl").then(|| found.trim().trim_end_matches(':'))
}

/// The figures of one function's lines.
fn figures(lines: &[&str]) -> Figures {
    let parsed: Vec<Line> = lines.iter().filter_map(|l| classify(l)).collect();
    let label_at = |name: &str| parsed.iter().position(|l| matches!(l, Line::Label(n) if *n == name));
    let mut f = Figures::default();
    for (i, line) in parsed.iter().enumerate() {
        match line {
            Line::Insn(mnemonic, operands) => {
                let m = base(mnemonic);
                f.instructions += 1;
                if is_fp_arith(m) {
                    f.fp_arith += 1;
                    f.div_sqrt += usize::from(m == "vdiv" || m == "vsqrt");
                } else if is_load_store(m) {
                    f.loads_stores += 1;
                } else {
                    f.other += 1;
                }
                let (lo, hi) = cycles(mnemonic, operands);
                f.cycles = (f.cycles.0 + lo, f.cycles.1 + hi);
                if m == "bx" && operands.trim() == "lr" {
                    continue; // the return
                }
                if is_branch(m) {
                    // A jump over data: forward, and only data and labels up to its target.
                    let over_pool = m == "b"
                        && label_at(operands.trim()).is_some_and(|t| {
                            t > i
                                && parsed[i + 1..t].iter().all(|l| matches!(l, Line::Data(_) | Line::Label(_)))
                                && parsed[i + 1..t].iter().any(|l| matches!(l, Line::Data(n) if *n > 0))
                        });
                    let memset = m == "bl" && operands.trim().starts_with("__aeabi_mem");
                    if over_pool {
                        f.pool_jumps += 1;
                    } else if memset {
                        f.memset_calls += 1;
                    } else {
                        f.branches.push(format!("{mnemonic} {operands}"));
                    }
                }
            }
            Line::Data(n) => f.pool_bytes += n,
            Line::Directive(d) => f.stack_bytes += frame_bytes(d),
            Line::Label(_) => {}
        }
    }
    f
}

/// The bytes an EHABI unwind directive says the prologue takes off the
/// stack: `.save {r4, lr}` 8, `.vsave {d8, d9}` 16, `.pad #24` 24.
fn frame_bytes(directive: &str) -> u32 {
    let (head, rest) = directive.split_once(char::is_whitespace).unwrap_or((directive, ""));
    match head {
        ".save" | ".vsave" => 4 * list_words(rest),
        ".pad" => rest.trim().trim_start_matches('#').parse().unwrap_or(0),
        _ => 0,
    }
}

/// The size (bytes) of every function symbol of a 32-bit little-endian
/// ELF object (`st_size`, which for `rustc`'s output covers the code and
/// its literal pools), by name; an error if `object` is not such a file.
pub fn elf32_function_sizes(object: &[u8]) -> Result<BTreeMap<String, u32>, String> {
    let u16_at = |o: usize| object.get(o..o + 2).map(|b| u16::from_le_bytes([b[0], b[1]]));
    let u32_at = |o: usize| object.get(o..o + 4).map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]));
    if object.get(..6) != Some(&[0x7f, b'E', b'L', b'F', 1, 1][..]) {
        return Err("not a 32-bit little-endian ELF file".into());
    }
    let bad = || "truncated ELF file".to_string();
    let shoff = u32_at(0x20).ok_or_else(bad)? as usize;
    let (shentsize, shnum) = (u16_at(0x2e).ok_or_else(bad)? as usize, u16_at(0x30).ok_or_else(bad)? as usize);
    let section = |i: usize| -> Option<(u32, usize, usize, usize)> {
        let h = shoff + i * shentsize;
        Some((u32_at(h + 4)?, u32_at(h + 0x10)? as usize, u32_at(h + 0x14)? as usize, u32_at(h + 0x18)? as usize))
    };
    let mut sizes = BTreeMap::new();
    for i in 0..shnum {
        let (kind, offset, size, link) = section(i).ok_or_else(bad)?;
        if kind != 2 {
            continue; // SHT_SYMTAB
        }
        let (_, str_offset, str_size, _) = section(link).ok_or_else(bad)?;
        let strings = object.get(str_offset..str_offset + str_size).ok_or_else(bad)?;
        for s in (offset..offset + size).step_by(16) {
            let (name, st_size, info) = (u32_at(s).ok_or_else(bad)?, u32_at(s + 8).ok_or_else(bad)?, object[s + 12]);
            if info & 0xf != 2 {
                continue; // STT_FUNC
            }
            let tail = strings.get(name as usize..).ok_or_else(bad)?;
            let end = tail.iter().position(|b| *b == 0).unwrap_or(tail.len());
            sizes.insert(String::from_utf8_lossy(&tail[..end]).into_owned(), st_size);
        }
    }
    Ok(sizes)
}
