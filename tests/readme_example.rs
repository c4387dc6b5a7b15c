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
