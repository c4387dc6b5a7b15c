//! `kanegen generate --lang c --prefix NAME`: two robots of one name (the
//! UR10 from TOML and from URDF, both `ur10`) generated under two prefixes
//! compile and link into one C program, and each computes the UR10's
//! torques. Without a C compiler (`cc`, or `$CC`) the test says so on
//! stderr and passes.
use kanegen::codegen::{algo, Config};
use std::path::Path;
use std::process::Command;

fn kanegen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kanegen")).args(args).current_dir(env!("CARGO_MANIFEST_DIR")).output().unwrap()
}

/// The states' joint values: `q`, `q̇`, `q̈` (rad, rad/s, rad/s²).
const STATE: [[f64; 6]; 3] =
    [[0.3, -1.2, 0.8, -0.4, 1.1, -2.0], [0.5, -0.25, 1.5, 0.75, -1.0, 0.2], [-2.0, 1.0, 0.5, -0.5, 3.0, 1.5]];

/// A C array initialiser of `v`, every value round-tripping.
fn array(v: &[f64; 6]) -> String {
    v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(", ")
}

#[test]
fn two_prefixes_link_into_one_c_program() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c_prefix");
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    for args in [
        &["generate", "robots/ur10.toml", "--lang", "c", "--prefix", "ur10_toml", "--out", d][..],
        &["generate", "robots/ur10.urdf", "--tip", "tool0", "--lang", "c", "--prefix", "ur10_urdf", "--out", d][..],
    ] {
        let out = kanegen(args);
        assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    }
    for (name, upper) in [("ur10_toml", "UR10_TOML"), ("ur10_urdf", "UR10_URDF")] {
        let header = std::fs::read_to_string(dir.join(format!("{name}.h"))).unwrap();
        assert!(header.contains(&format!("#ifndef KANEGEN_{upper}_H")), "{name}.h: its own guard");
        assert!(header.contains(&format!("#define {upper}_DOF 6")), "{name}.h");
        assert!(header.contains(&format!("void {name}_torques(const double q[6]")), "{name}.h");
        let source = std::fs::read_to_string(dir.join(format!("{name}.c"))).unwrap();
        assert!(source.contains(&format!("#include \"{name}.h\"")), "{name}.c");
    }
    // The driver includes both headers in one translation unit and calls both.
    let [q, qd, qdd] = STATE.each_ref().map(array);
    let main = format!(
        "#include <stdio.h>\n#include \"ur10_toml.h\"\n#include \"ur10_urdf.h\"\n\n\
         int main(void) {{\n\
         \x20   const double q[6] = {{{q}}}, qd[6] = {{{qd}}}, qdd[6] = {{{qdd}}};\n\
         \x20   double a[UR10_TOML_DOF], b[UR10_URDF_DOF];\n    int i;\n\
         \x20   ur10_toml_torques(q, qd, qdd, a);\n    ur10_urdf_torques(q, qd, qdd, b);\n\
         \x20   for (i = 0; i < 6; i++) printf(\"%.17g %.17g\\n\", a[i], b[i]);\n    return 0;\n}}\n"
    );
    std::fs::write(dir.join("main.c"), main).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    if !Command::new(&cc).arg("--version").output().is_ok_and(|o| o.status.success()) {
        eprintln!("skipped: no working `{cc}` on this machine (set CC)");
        return;
    }
    let exe = dir.join("main");
    let out = Command::new(&cc)
        .args(["-std=c99", "-O1", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-o"])
        .arg(&exe)
        .args(["main.c", "ur10_toml.c", "ur10_urdf.c"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{cc} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let run = Command::new(&exe).output().unwrap();
    assert!(run.status.success());
    let mb = Config::from_file(Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/ur10.toml")).multibody().unwrap();
    let reference = algo::rnea(&mb, &STATE[0], &STATE[1], &STATE[2]);
    let scale = reference.iter().fold(1.0f64, |m, t| m.max(t.abs()));
    let text = String::from_utf8(run.stdout).unwrap();
    assert_eq!(text.lines().count(), 6, "{text}");
    for (line, r) in text.lines().zip(&reference) {
        let values: Vec<f64> = line.split(' ').map(|w| w.parse().unwrap()).collect();
        for v in values {
            // The URDF's frames differ from the D-H ones: 1e-12 of the largest torque.
            assert!((v - r).abs() <= 1e-12 * scale, "C torque {v} vs reference {r} (N m)");
        }
    }
}

#[test]
fn prefix_is_c_only_and_a_c_identifier() {
    let out = kanegen(&["generate", "robots/ur10.toml", "--prefix", "ur10_a"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("--prefix applies to --lang c only"), "{err}");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c_prefix_bad");
    let out =
        kanegen(&["generate", "robots/ur10.toml", "--lang", "c", "--prefix", "ur10-a", "--out", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("C prefix `ur10-a`: `-` is not an ASCII letter, digit or `_`"), "{err}");
    assert!(!dir.join("ur10-a.h").exists() && !dir.join("ur10.h").exists(), "no file written");
}
