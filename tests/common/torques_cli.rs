//! Running `kanegen torques` from the tests and reading what it wrote
//! (`tests/trajectory_tool.rs`, `tests/torques_options.rs`).

use kanegen::csv::{self, Table};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A file of `tests/data`.
pub fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
        "{}-{name}-{}",
        env!("CARGO_CRATE_NAME"),
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub fn torques(input: &Path, out: &Path, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .arg("torques")
        .arg("--trajectory")
        .arg(input)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

pub fn ok(input: &Path, out: &Path, extra: &[&str]) -> (Table, String) {
    let o = torques(input, out, extra);
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(o.status.success(), "failed: {}", String::from_utf8_lossy(&o.stderr));
    (csv_with_text(out), stdout)
}

/// Reads the output, whose last column (`violations`) is text.
pub fn csv_with_text(path: &Path) -> Table {
    let text = std::fs::read_to_string(path).unwrap();
    let numeric: String = text.lines().map(|l| format!("{}\n", &l[..l.rfind(',').unwrap()])).collect();
    csv::parse(path, &numeric).unwrap()
}

pub fn violations(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines().skip(1).map(|l| l[l.rfind(',').unwrap() + 1..].to_string()).collect()
}
