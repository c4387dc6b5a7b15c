//! The README's build-script example is, byte for byte, the crate
//! `examples/urdf-user` (its `Cargo.toml`, `build.rs` and `src/main.rs`),
//! and that `main.rs`, compiled with the module kanegen generates for its
//! URDF, gets not one warning (`-D warnings`). (CI's
//! `cargo clippy --workspace --all-targets -- -D warnings` also builds the
//! whole crate, build script included.)
use kanegen::codegen::Config;
use std::path::Path;
use std::process::Command;

const CRATE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/urdf-user");

/// The contents of every fenced block of the README with this info string.
fn blocks(readme: &str, lang: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut current: Option<String> = None;
    for line in readme.lines() {
        match &mut current {
            None if line == format!("```{lang}") => current = Some(String::new()),
            Some(block) if line == "```" => {
                out.push(std::mem::take(block));
                current = None;
            }
            Some(block) => {
                block.push_str(line);
                block.push('\n');
            }
            None => {}
        }
    }
    out
}

#[test]
fn the_readme_shows_the_example_crate_exactly() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let (rust, toml) = (blocks(&readme, "rust"), blocks(&readme, "toml"));
    for (file, found) in [("Cargo.toml", &toml), ("build.rs", &rust), ("src/main.rs", &rust)] {
        let text = std::fs::read_to_string(Path::new(CRATE).join(file)).unwrap();
        assert!(found.contains(&text), "the README has no block equal to examples/urdf-user/{file}:\n{text}");
    }
}

#[test]
fn the_example_main_builds_without_a_warning() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("readme-example-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let generated = Config::from_file(Path::new(CRATE).join("arm.urdf")).generate().unwrap();
    std::fs::write(dir.join("arm.rs"), &generated.code).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(rustc)
        .args([
            "--edition",
            "2021",
            "--crate-type",
            "bin",
            "--emit=metadata",
            "-D",
            "warnings",
            "--crate-name",
            "urdf_user",
        ])
        .arg("--out-dir")
        .arg(&dir)
        .arg(Path::new(CRATE).join("src/main.rs"))
        .env("OUT_DIR", &dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && stderr.trim().is_empty(), "rustc:\n{stderr}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The "Identifying an arm" workflow, line for line: the README's `sh`
/// block that runs `identify`, each `cargo run --release --` line run as
/// the kanegen binary (from the repository root), with `/tmp/` replaced by
/// a scratch directory; then the same block for the Panda (its robot file,
/// its trajectory and output names). Every step must succeed and write its
/// file; docs/identification.md's copy of `identified.toml` must be the
/// file written.
#[test]
fn the_identification_workflow_runs_as_written_for_the_ur10_and_the_panda() {
    let root = env!("CARGO_MANIFEST_DIR");
    let readme = std::fs::read_to_string(Path::new(root).join("README.md")).unwrap();
    let block = blocks(&readme, "sh").into_iter().find(|b| b.contains(" identify ")).expect("the workflow block");
    for robot in ["ur10", "panda"] {
        let dir =
            Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("readme-identify-{robot}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let scratch = format!("{}/", dir.display());
        let lines: Vec<&str> = block.lines().filter(|l| !l.trim().is_empty()).collect();
        assert_eq!(lines.len(), 5, "{block}");
        for line in lines {
            let line = if robot == "panda" {
                line.replace("robots/ur10.toml", "robots/panda.toml")
                    .replace("tests/data/full_state.csv", "tests/data/panda_full_state.csv")
                    .replace("ur10_identified", "panda_identified")
            } else {
                line.to_string()
            };
            assert!(line.starts_with("cargo run --release -- "), "{line}");
            let args: Vec<String> = line.split_whitespace().map(|a| a.replace("/tmp/", &scratch)).collect();
            let out = Command::new(env!("CARGO_BIN_EXE_kanegen")).args(&args[4..]).current_dir(root).output().unwrap();
            assert!(out.status.success(), "{line}: {}", String::from_utf8_lossy(&out.stderr));
        }
        for f in [
            "excitation.csv",
            "recorded.csv",
            "truth.toml",
            "identified.toml",
            "identified_fit.svg",
            "identified_fit.png",
            "predicted.csv",
            &format!("{robot}_identified.rs"),
        ] {
            assert!(dir.join(f).is_file(), "{robot}: {f} not written");
        }
        if robot == "ur10" {
            // docs/identification.md's copy of identified.toml is the file
            // written: its lines, but for the `# …` cuts, in the file's order.
            let page = std::fs::read_to_string(Path::new(root).join("docs/identification.md")).unwrap();
            let shown = blocks(&page, "text").into_iter().find(|b| b.starts_with("# Identified by")).expect("the file");
            let written = std::fs::read_to_string(dir.join("identified.toml")).unwrap();
            let mut lines = written.lines();
            for line in shown.lines().filter(|l| !l.starts_with("# …")) {
                assert!(lines.any(|w| w == line), "the README shows a line identified.toml does not have: {line}");
            }
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
