//! The repository is self-contained: no text file in it points at material
//! outside it (the shared UR10 notes, the shared copy of the paper, or the
//! machine's work directory). What the project relies on from those is in
//! `docs/ur10-model.md`; the paper is cited by its bibliographic reference.
//!
//! The walk starts at the package root and skips `target/`, `.git` and the
//! paper command's default output `out/`, so it needs no git.

use std::path::{Path, PathBuf};

/// The forbidden strings, built from pieces so this file does not contain
/// them itself.
fn forbidden() -> [String; 3] {
    [["shared", "/ur10"].concat(), ["shared", "/paper"].concat(), ["/wo", "rk/"].concat()]
}

/// Directory names never walked: build output and git's metadata anywhere,
/// `out` at the root, and the Pinocchio benchmark's build directory (its
/// compile commands name the machine's paths; it is not tracked).
fn skipped(rel: &Path) -> bool {
    let name = rel.file_name().and_then(|n| n.to_str()).unwrap_or("");
    name == "target" || name == ".git" || rel == Path::new("out") || rel == Path::new("benches/pinocchio/build")
}

fn walk(root: &Path, dir: &Path, files: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        let rel = path.strip_prefix(root).unwrap().to_path_buf();
        if skipped(&rel) {
            continue;
        }
        if path.is_dir() {
            walk(root, &path, files);
        } else if path.is_file() {
            files.push(rel);
        }
    }
}

/// Text files: no NUL byte in the first 8000 bytes (git's test).
fn is_text(bytes: &[u8]) -> bool {
    !bytes[..bytes.len().min(8000)].contains(&0)
}

/// `(file, line number, line)` of every forbidden string in the text files
/// under `root`, paths relative to `root` with `/` separators.
fn hits(root: &Path) -> Vec<(String, usize, String)> {
    let mut files = Vec::new();
    walk(root, root, &mut files);
    let patterns = forbidden();
    let mut out = Vec::new();
    for rel in files {
        let bytes = std::fs::read(root.join(&rel)).unwrap();
        if !is_text(&bytes) {
            continue;
        }
        let name = rel.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/");
        for (n, line) in String::from_utf8_lossy(&bytes).lines().enumerate() {
            if patterns.iter().any(|p| line.contains(p.as_str())) {
                out.push((name.clone(), n + 1, line.trim().to_string()));
            }
        }
    }
    out
}

#[test]
fn no_text_file_points_outside_the_repository() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let problems: Vec<String> = hits(root).iter().map(|(file, n, line)| format!("{file}:{n}: {line}")).collect();
    assert!(problems.is_empty(), "cite docs/ur10-model.md instead:\n{}", problems.join("\n"));
}

#[test]
fn the_search_finds_what_it_looks_for() {
    // A scratch tree under the build directory: a hit in a text file is
    // found, one in a binary file or under `target/` is not.
    let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join("self_contained");
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(root.join("docs")).unwrap();
    std::fs::create_dir_all(root.join("target")).unwrap();
    let [ur10, paper, work] = forbidden();
    std::fs::write(root.join("docs/a.md"), format!("fine\nsee {ur10}/README.md\n")).unwrap();
    std::fs::write(root.join("b.rs"), format!("// {paper}/x.txt and {work}main\n")).unwrap();
    std::fs::write(root.join("target/c.md"), &ur10).unwrap();
    std::fs::write(root.join("d.png"), [b"\x89PNG\0".as_slice(), ur10.as_bytes()].concat()).unwrap();
    let found: Vec<(String, usize)> = hits(&root).into_iter().map(|(f, n, _)| (f, n)).collect();
    assert_eq!(found, [("b.rs".to_string(), 1), ("docs/a.md".to_string(), 2)]);
}
