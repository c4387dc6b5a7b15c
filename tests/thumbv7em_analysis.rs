//! `benches/thumbv7em/analysis.rs`, the reader of Cortex-M4F assembly that
//! `cargo bench --bench thumbv7em -- --check` relies on: its classes,
//! frames, cycles and branch rule on excerpts of real `rustc` output, and
//! its ELF reader on a file built here. Then the Panda's `f32` functions
//! (7 joints, a full call of 8 angles), compiled for the target when its
//! standard library is installed, have no branch.
#[path = "../benches/thumbv7em/analysis.rs"]
mod analysis;
use crate::generated_code;

use analysis::{analyse, cycles, elf32_function_sizes};

/// The prologue of the UR10's `f32::torques` as rustc 1.95 compiles it,
/// a jump over a literal pool, and the return.
const PROLOGUE_AND_POOL: &str = "\
torques:
\t.fnstart
\t.save\t{r4, r5, r6, r7, lr}
\tpush\t{r4, r5, r6, r7, lr}
\t.setfp\tr7, sp, #12
\tadd\tr7, sp, #12
\t.save\t{r8, r9, r10, r11}
\tpush.w\t{r8, r9, r10, r11}
\t.pad\t#4
\tsub\tsp, #4
\t.vsave\t{d8, d9, d10, d11, d12, d13, d14, d15}
\tvpush\t{d8, d9, d10, d11, d12, d13, d14, d15}
\t.pad\t#232
\tsub\tsp, #232
\tvmov.f32\ts9, #5.000000e-01
\tldrd\tr12, r6, [r1, #4]
\tvldr\ts0, .LCPI2_44
\tvmla.f32\ts6, s10, s18
\tvmul.f32\ts16, s10, s5
\tvdiv.f32\ts1, s2, s3
\tstr\tr0, [sp, #100]
\tb.w\t.LBB2_26
\t.p2align\t2
.LCPI2_44:
\t.long\t0x3f22f983
.LCPI2_45:
\t.long\t0x4b400000
.LBB2_26:
\tvstr\ts1, [r0, #4]
\tbl\t__aeabi_memclr4
\tadd\tsp, #232
\tvpop\t{d8, d9, d10, d11, d12, d13, d14, d15}
\tadd\tsp, #4
\tpop.w\t{r8, r9, r10, r11}
\tpop\t{r4, r5, r6, r7, pc}
.Lfunc_end2:
\t.fnend
";

#[test]
fn classes_frame_and_cycles_of_a_real_prologue() {
    let f = &analyse(PROLOGUE_AND_POOL, &["torques"])["torques"];
    assert_eq!(f.instructions, 21);
    // vmla, vmul, vdiv.
    assert_eq!((f.fp_arith, f.div_sqrt), (3, 1));
    // push ×2, vpush, ldrd, vldr, str, vstr, vpop, pop ×2.
    assert_eq!(f.loads_stores, 10);
    // add, sub, sub, vmov, b.w, bl, add, add.
    assert_eq!(f.other, 8);
    // 5 + 4 core registers, 8 d registers, pads of 4 and 232.
    assert_eq!(f.stack_bytes, 4 * 9 + 8 * 8 + 4 + 232);
    assert_eq!(f.pool_bytes, 8);
    assert_eq!((f.pool_jumps, f.memset_calls), (1, 1));
    assert!(f.branches.is_empty(), "{:?}", f.branches);
    // push 6 + add 1 + push.w 5 + sub 1 + vpush 17 + sub 1 + vmov 1 + ldrd 3 + vldr 1–2 + vmla 3 +
    // vmul 1 + vdiv 14 + str 1–2 + b.w 2–4 + vstr 1–2 + bl 2–4 + add 1 + vpop 17 + add 1 +
    // pop.w 5 + pop {…, pc} 7–9.
    assert_eq!(f.cycles, (91, 100));
}

#[test]
fn the_loop_sin_cos_all_kept_on_thumbv7em_is_a_branch() {
    // The UR10's f32 forward_kinematics before the printer unrolled sin_cos_all (its loop's
    // head and tail, shortened): a backward conditional branch.
    let asm = "fk32:\n\tmovs\tr1, #0\n.LBB0_1:\n\tvldr\ts15, [r1, #4]\n\tstr\tr0, [r3, #12]\n\
               \tbne.w\t.LBB0_1\n\tbx\tlr\n.Lfunc_end0:\n";
    let f = &analyse(asm, &["fk32"])["fk32"];
    assert_eq!(f.branches, ["bne.w .LBB0_1"]);
    assert_eq!(f.pool_jumps, 0);
    // Backward and unconditional, or forward over code, are branches too; so is a call.
    for body in ["\tb\t.LBB0_1\n", "\tb\t.LBB0_9\n\tadds\tr0, #1\n.LBB0_9:\n", "\tbl\tsinf\n", "\tcbz\tr0, .LBB0_1\n"] {
        let asm = format!("f:\n.LBB0_1:\n\tmovs\tr0, #1\n{body}\tbx\tlr\n.Lfunc_end0:\n");
        let f = &analyse(&asm, &["f"])["f"];
        assert_eq!(f.branches.len(), 1, "{body}");
    }
    // `bic`, `bfi` and `bx lr` are not branches.
    let asm = "f:\n\tbic\tr0, r0, #1\n\tbfi\tr0, r1, #0, #1\n\tbx\tlr\n.Lfunc_end0:\n";
    let f = &analyse(asm, &["f"])["f"];
    assert!(f.branches.is_empty() && f.instructions == 3, "{f:?}");
}

#[test]
fn cycles_follow_the_cortex_m4_tables() {
    assert_eq!(cycles("vadd.f32", "s0, s1, s2"), (1, 1));
    assert_eq!(cycles("vfma.f32", "s0, s1, s2"), (3, 3));
    assert_eq!(cycles("vsqrt.f32", "s0, s1"), (14, 14));
    assert_eq!(cycles("vldr", "s0, [r0]"), (1, 2));
    assert_eq!(cycles("vldr", "d0, [r0]"), (3, 3));
    assert_eq!(cycles("vmov", "s0, s1, r0, r1"), (2, 2));
    assert_eq!(cycles("vmov", "r0, s1"), (1, 1));
    assert_eq!(cycles("push", "{r4, r5, r6, r7, lr}"), (6, 6));
    assert_eq!(cycles("vpop", "{d8, d9}"), (5, 5));
    assert_eq!(cycles("pop", "{r4, pc}"), (4, 6));
    assert_eq!(cycles("bne.w", ".LBB0_1"), (2, 4));
    assert_eq!(cycles("itt", "ne"), (0, 1));
    assert_eq!(cycles("udiv", "r0, r1, r2"), (2, 12));
}

/// A minimal 32-bit little-endian ELF: a null section, a string table and
/// a symbol table of a null symbol, a function `f` of 42 bytes and an
/// object `o` of 7.
fn tiny_elf() -> Vec<u8> {
    let strtab = b"\0f\0o\0".to_vec();
    let sym = |name: u32, size: u32, info: u8| {
        let mut s = Vec::new();
        s.extend(name.to_le_bytes());
        s.extend(0u32.to_le_bytes());
        s.extend(size.to_le_bytes());
        s.extend([info, 0, 1, 0]);
        s
    };
    let symtab = [sym(0, 0, 0), sym(1, 42, 0x12), sym(3, 7, 0x11)].concat();
    let (str_at, sym_at) = (52u32, 52 + strtab.len() as u32);
    let shoff = sym_at + symtab.len() as u32;
    let mut elf = vec![0x7f, b'E', b'L', b'F', 1, 1, 1];
    elf.resize(0x20, 0);
    elf.extend(shoff.to_le_bytes());
    elf.resize(0x2e, 0);
    elf.extend(40u16.to_le_bytes());
    elf.extend(3u16.to_le_bytes());
    elf.resize(52, 0);
    elf.extend(&strtab);
    elf.extend(&symtab);
    let header = |kind: u32, offset: u32, size: u32, link: u32| {
        let mut h = vec![0; 4];
        h.extend(kind.to_le_bytes());
        h.resize(0x10, 0);
        h.extend(offset.to_le_bytes());
        h.extend(size.to_le_bytes());
        h.extend(link.to_le_bytes());
        h.resize(40, 0);
        h
    };
    elf.extend(header(0, 0, 0, 0));
    elf.extend(header(3, str_at, strtab.len() as u32, 0));
    elf.extend(header(2, sym_at, symtab.len() as u32, 1));
    elf
}

#[test]
fn elf_function_sizes_are_read_from_the_symbol_table() {
    let sizes = elf32_function_sizes(&tiny_elf()).unwrap();
    assert_eq!(sizes.len(), 1);
    assert_eq!(sizes["f"], 42);
    assert!(elf32_function_sizes(b"\x7fELF\x02\x01").is_err());
    let mut cut = tiny_elf();
    cut.truncate(60);
    assert!(elf32_function_sizes(&cut).is_err());
}

/// The Panda's `f32` `forward_kinematics`, `jacobian`, `torques` and
/// `mass_matrix` (seven angles, padded to one call of eight) compiled for
/// `thumbv7em-none-eabihf` have no branch but jumps over literal pools.
/// Skipped (with a message) without the target's standard library.
#[test]
fn panda_f32_functions_are_branch_free_on_thumbv7em() {
    use kanegen::codegen::{Config, Function};
    let code = Config::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/panda.toml"))
        .functions(&[Function::ForwardKinematics, Function::Jacobian, Function::Torques, Function::MassMatrix])
        .x4(false)
        .module("arm")
        .generate()
        .unwrap()
        .code;
    assert!(code.contains("[s1, s2, s3, s4, s5, s6, s7, _]"), "the Panda's angles are not one call of eight");
    let exports = "
        #[no_mangle] pub fn fk(q: &[f32; 7]) -> [[f32; 4]; 4] { arm::f32::forward_kinematics(q) }
        #[no_mangle] pub fn j(q: &[f32; 7]) -> [[f32; 7]; 6] { arm::f32::jacobian(q) }
        #[no_mangle] pub fn t(q: &[f32; 7], v: &[f32; 7], a: &[f32; 7]) -> [f32; 7] { arm::f32::torques(q, v, a) }
        #[no_mangle] pub fn m(q: &[f32; 7]) -> [[f32; 7]; 7] { arm::f32::mass_matrix(q) }
    ";
    let dir = generated_code::scratch("panda-thumbv7em");
    std::fs::write(dir.join("main.rs"), format!("#![no_std]\n{code}\n{exports}")).unwrap();
    let out = std::process::Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .args(["--edition", "2021", "-O", "--crate-type", "lib", "--target", "thumbv7em-none-eabihf"])
        .args(["--emit=asm", "-o", "module.s", "main.rs"])
        .current_dir(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    if stderr.contains("can't find crate for `core`") || stderr.contains("target may not be installed") {
        eprintln!("skipped: the thumbv7em-none-eabihf standard library is not installed");
        return;
    }
    assert!(out.status.success(), "{stderr}");
    let asm = std::fs::read_to_string(dir.join("module.s")).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let figures = analyse(&asm, &["fk", "j", "t", "m"]);
    assert_eq!(figures.len(), 4, "not every function was compiled");
    for (name, f) in &figures {
        assert!(f.branches.is_empty() && f.memset_calls == 0, "{name}: branches {:?}", f.branches);
        assert!(f.fp_arith > 100, "{name}: {f:?}");
    }
}
