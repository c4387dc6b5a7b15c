//! `kanegen generate`: the module on stdout or in `--out`, op counts and
//! timing on stderr, typed errors with file and line and a non-zero exit.
use std::path::Path;
use std::process::Command;

fn kanegen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kanegen")).args(args).current_dir(env!("CARGO_MANIFEST_DIR")).output().unwrap()
}

#[test]
fn generates_the_ur10_module_to_stdout() {
    let out = kanegen(&["generate", "robots/ur10.toml"]);
    assert!(out.status.success());
    let code = String::from_utf8(out.stdout).unwrap();
    let expected = kanegen::codegen::Config::new(kanegen::codegen::Robot::ur10()).generate().unwrap().code;
    assert_eq!(code, expected, "robots/ur10.toml through the CLI = Robot::ur10()");
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("(6 moving joints) generated in"), "{err}");
    assert!(err.contains("torques") && err.contains("mul,") && err.contains("sin_cos"), "{err}");
}

#[test]
fn writes_out_with_tip_and_locks() {
    let dir = std::env::temp_dir().join(format!("kanegen-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("hand.rs");
    let out = kanegen(&[
        "generate",
        "robots/two_finger_hand.toml",
        "--tip",
        "right_tip",
        "--lock",
        "left_base=pi/4",
        "--lock",
        "left_tip_joint=-0.2",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stdout.is_empty());
    let code = std::fs::read_to_string(&file).unwrap();
    assert!(code.contains("pub const DOF: usize = 3;"), "{}", &code[..400]);
    assert!(code.contains("pub fn jacobian(q: &[f64; 3]) -> [[f64; 3]; 6]"));
    assert!(code.contains("pub fn mass_matrix(q: &[f64; 3]) -> [[f64; 3]; 3]"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn chooses_the_functions() {
    // Without forward dynamics a robot with a singular mass matrix is fine.
    let out =
        kanegen(&["generate", "codegen/tests/data/bad/singular.urdf", "--functions", "forward_kinematics,torques"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let code = String::from_utf8(out.stdout).unwrap();
    assert!(code.contains("pub fn torques(") && code.contains("pub fn forward_kinematics("));
    assert!(!code.contains("pub fn mass_matrix(") && !code.contains("pub fn forward_dynamics("));
}

#[test]
fn bad_input_fails_with_location_and_no_output_file() {
    let dir = std::env::temp_dir().join(format!("kanegen-cli-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("never.rs");
    for (robot, extra, message) in [
        (
            "codegen/tests/data/bad/floating.urdf",
            &[][..],
            "floating.urdf:10: joint `j1`: a `floating` joint is supported only at the root",
        ),
        ("codegen/tests/data/bad/malformed.toml", &[][..], "malformed.toml:11: TOML:"),
        (
            "codegen/tests/data/bad/truncated.urdf",
            &[][..],
            "truncated.urdf:16: XML: Unexpected end of stream: still inside the root element",
        ),
        (
            "codegen/tests/data/bad/singular.urdf",
            &[][..],
            "singular.urdf:15: joint `j2`: has nothing massive beyond it",
        ),
        ("robots/two_finger_hand.toml", &[][..], "2 moving leaf links"),
        ("robots/ur10.toml", &["--lock", "wrist3"][..], "--lock `wrist3`: expected JOINT=VALUE"),
        ("robots/ur10.toml", &["--lock", "thumb=0"][..], "joint `thumb`: cannot be locked"),
        ("no/such/robot.urdf", &[][..], "no/such/robot.urdf: file:"),
        ("robots/ur10.toml", &["--functions", "torques,inverse"][..], "unknown function `inverse`"),
    ] {
        let mut args = vec!["generate", robot, "--out", file.to_str().unwrap()];
        args.extend(extra);
        let out = kanegen(&args);
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(1), "{robot}: {err}");
        assert!(err.contains(message), "{robot}: `{err}` should contain `{message}`");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!Path::new(&file).exists(), "{robot}: a failed run must not write {}", file.display());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn functions_names_the_controller_functions_too() {
    let out =
        kanegen(&["generate", "robots/panda.toml", "--functions", "coriolis_matrix,all_terms,torques_derivatives"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let code = String::from_utf8(out.stdout).unwrap();
    assert!(code.contains("pub fn coriolis_matrix(q: &[f64; 7], qd: &[f64; 7]) -> [[f64; 7]; 7]"), "{code}");
    assert!(code.contains("pub fn all_terms(q: &[f64; 7], qd: &[f64; 7]) -> AllTerms"));
    assert!(code.contains("pub struct AllTerms"));
    assert!(code.contains("-> ([f64; 7], [[f64; 7]; 7], [[f64; 7]; 7])"));
    assert!(!code.contains("pub fn torques("), "only the requested functions");
}

#[test]
fn writes_c_header_and_source_into_the_out_directory() {
    let dir = std::env::temp_dir().join(format!("kanegen-cli-c-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = kanegen(&["generate", "robots/ur10.toml", "--lang", "c", "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let expected = kanegen::codegen::Config::new(kanegen::codegen::Robot::ur10())
        .lang(kanegen::codegen::Lang::C)
        .generate()
        .unwrap();
    assert_eq!(std::fs::read_to_string(dir.join("ur10.c")).unwrap(), expected.code);
    let header = std::fs::read_to_string(dir.join("ur10.h")).unwrap();
    assert_eq!(Some(&header), expected.header.as_ref());
    assert!(header
        .contains("void ur10_torques(const double q[6], const double qd[6], const double qdd[6], double tau[6]);"));
    assert!(!expected.code.contains("<math.h>"), "the default polynomial needs no libm");
    // --math libm: <math.h>'s sin and cos.
    let out =
        kanegen(&["generate", "robots/ur10.toml", "--lang", "c", "--math", "libm", "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let code = std::fs::read_to_string(dir.join("ur10.c")).unwrap();
    assert!(code.contains("#include <math.h>") && code.contains("const double s1 = sin(q[0]);"));
    // The two files and no temporary left beside them.
    let mut names: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["ur10.c", "ur10.h"]);
    std::fs::remove_dir_all(&dir).unwrap();
    // Two files need a directory: without --out it fails and writes nothing.
    let out = kanegen(&["generate", "robots/ur10.toml", "--lang", "c"]);
    assert!(!out.status.success() && out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--lang c writes two files"));
}

#[test]
fn refuses_to_overwrite_its_input() {
    let dir = std::env::temp_dir().join(format!("kanegen-cli-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let robot = dir.join("p.toml");
    let original = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/ur10.toml")).unwrap();
    std::fs::write(&robot, &original).unwrap();
    // The same file under another spelling too.
    for out in [robot.clone(), dir.join(".").join("p.toml")] {
        let o = kanegen(&["generate", robot.to_str().unwrap(), "--out", out.to_str().unwrap()]);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert_eq!(
            err,
            format!("error: {}: the output would overwrite the input; choose another --out\n", out.display())
        );
        assert_eq!(std::fs::read_to_string(&robot).unwrap(), original, "the description is untouched");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Type-checks the Rust module `file` as a library crate (`rustc
/// --emit=metadata`, its output in `dir`); fails with rustc's message.
fn type_checks(dir: &std::path::Path, file: &std::path::Path) {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let check = Command::new(rustc)
        .args(["--edition", "2021", "--crate-type", "lib", "--emit=metadata"])
        .arg("--out-dir")
        .arg(dir)
        .arg(file)
        .output()
        .unwrap();
    assert!(check.status.success(), "{}", String::from_utf8_lossy(&check.stderr));
}

#[test]
fn a_function_named_twice_is_generated_once_and_the_module_compiles() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("generate-twice-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("twice.rs");
    let o = kanegen(&[
        "generate",
        "robots/ur10.toml",
        "--functions",
        "torques,gravity,torques, torques",
        "--out",
        file.to_str().unwrap(),
    ]);
    let err = String::from_utf8(o.stderr).unwrap();
    assert!(o.status.success(), "{err}");
    let code = std::fs::read_to_string(&file).unwrap();
    // Once each in f64, in the f32 module and in the x4 batch; the summary lists it once.
    assert_eq!(code.matches("pub fn torques(").count(), 3);
    assert_eq!(code.matches("pub fn gravity(").count(), 3);
    assert_eq!(err.lines().filter(|l| l.trim_start().starts_with("torques ")).count(), 1, "{err}");
    // Type-check the module as a crate (E0428 would be a duplicate definition).
    type_checks(&dir, &file);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn x8_adds_the_eight_lane_f32_batch_and_the_module_compiles() {
    let dir = std::env::temp_dir().join(format!("kanegen-cli-x8-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("x8.rs");
    let args = ["generate", "robots/ur10.toml", "--functions", "torques,forward_dynamics,jacobian,inverse_kinematics"];
    let without = kanegen(&args);
    assert!(without.status.success(), "{}", String::from_utf8_lossy(&without.stderr));
    assert!(!String::from_utf8(without.stdout).unwrap().contains("pub mod x8"));
    let o = kanegen(&[&args[..], &["--x8", "--out", file.to_str().unwrap()]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let code = std::fs::read_to_string(&file).unwrap();
    // In f64, f32, x4 and f32::x8 (the batch has no inverse kinematics).
    assert_eq!(code.matches("pub fn torques(").count(), 4);
    assert_eq!(code.matches("pub fn inverse_kinematics(").count(), 2);
    assert!(code.contains("pub mod x8") && code.contains("struct Lanes<const L: usize>([f32; L]);"));
    assert!(code.contains("q: &[[f32; 8]; 6]"), "the x8 functions take eight f32 lanes");
    type_checks(&dir, &file);
    std::fs::remove_dir_all(&dir).unwrap();
    // The C has no batch: --x8 there is an error, and no file is written.
    let c_dir = std::env::temp_dir().join(format!("kanegen-cli-x8-c-{}", std::process::id()));
    let o = kanegen(&["generate", "robots/ur10.toml", "--lang", "c", "--x8", "--out", c_dir.to_str().unwrap()]);
    let err = String::from_utf8(o.stderr).unwrap();
    assert!(!o.status.success() && err.contains("--x8 applies to --lang rust only"), "{err}");
    assert!(!c_dir.join("ur10.c").exists() && !c_dir.join("ur10.h").exists());
}

#[test]
fn math_chooses_the_rust_trigonometry() {
    let code = |math: Option<&str>| {
        let mut args = vec!["generate", "robots/ur10.toml", "--functions", "gravity"];
        if let Some(m) = math {
            args.extend(["--math", m]);
        }
        let o = kanegen(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    // The default and `poly`: kanegen's own polynomial, needing nothing.
    let poly = code(None);
    assert_eq!(poly, code(Some("poly")));
    assert!(poly.contains("fn sin_cos_quadrant(") && !poly.contains("libm") && !poly.contains("x.sin_cos()"));
    assert!(code(Some("std")).contains("x.sin_cos()"));
    assert!(code(Some("libm")).contains("::libm::sincos(x)"));
    let o = kanegen(&["generate", "robots/ur10.toml", "--math", "fast"]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--math"));
}

#[test]
fn fma_fuses_the_products_and_says_how_many() {
    let run = |extra: &[&str]| {
        let mut args = vec!["generate", "robots/ur10.toml", "--functions", "torques,gravity", "--math", "libm"];
        args.extend(extra);
        let o = kanegen(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        (String::from_utf8(o.stdout).unwrap(), String::from_utf8(o.stderr).unwrap())
    };
    let (plain, plain_err) = run(&[]);
    let (fused, fused_err) = run(&["--fma"]);
    assert!(!plain.contains("mul_add(") && !plain_err.contains("fused"), "{plain_err}");
    // With `--math libm`, the module's `mul_add` is libm's `fma` (no std).
    assert!(fused.contains("fn mul_add(a: f64, b: f64, c: f64) -> f64 {") && fused.contains("::libm::fma(a, b, c)"));
    assert!(fused.contains("fn mul_add(a: f32, b: f32, c: f32) -> f32 {") && fused.contains("::libm::fmaf(a, b, c)"));
    // The same operations, and the stderr line says how many pairs fuse.
    let line = |err: &str, f: &str| err.lines().find(|l| l.trim_start().starts_with(f)).unwrap().to_string();
    let torques = line(&fused_err, "torques");
    assert!(torques.starts_with(&line(&plain_err, "torques")), "{torques}");
    assert!(torques.ends_with("(130 mul + add pairs fused)"), "{torques}");
    assert!(fused.matches("mul_add(").count() > 130);
}
