//! Checks on an output path, made before anything is computed, so that a
//! command that cannot write its result says why in words rather than as
//! an OS error: the output would overwrite the input, its directory does
//! not exist, or a directory is where a file must be (and the reverse).

use std::path::{Path, PathBuf};

/// Why an output path cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The output is the input file.
    #[error("{path}: the output would overwrite the input; choose another --out")]
    OverwritesInput {
        /// The file.
        path: PathBuf,
    },
    /// The output's directory does not exist.
    #[error("{path}: the directory `{dir}` does not exist; create it first or choose another --out")]
    MissingDirectory {
        /// The file.
        path: PathBuf,
        /// Its parent directory.
        dir: PathBuf,
    },
    /// A directory is where the output file would go.
    #[error("{path}: is a directory; --out takes a file name")]
    IsDirectory {
        /// The path.
        path: PathBuf,
    },
    /// A file is where the output directory would go.
    #[error("{path}: is a file, not a directory; --out takes a directory (created if needed)")]
    NotADirectory {
        /// The path.
        path: PathBuf,
    },
}

/// Checks that `out` can be written as a file: it is not `input` (when
/// given), not a directory, and its directory exists.
pub fn check_file(out: &Path, input: Option<&Path>) -> Result<(), OutputError> {
    if input.is_some_and(|input| same_file(input, out)) {
        return Err(OutputError::OverwritesInput { path: out.to_path_buf() });
    }
    if out.is_dir() {
        return Err(OutputError::IsDirectory { path: out.to_path_buf() });
    }
    match out.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => {
            Err(OutputError::MissingDirectory { path: out.to_path_buf(), dir: dir.to_path_buf() })
        }
        _ => Ok(()),
    }
}

/// Checks that `out` can be used as an output directory: it is one, or
/// nothing is there yet (it is then created with its parents).
pub fn check_dir(out: &Path) -> Result<(), OutputError> {
    if out.exists() && !out.is_dir() {
        return Err(OutputError::NotADirectory { path: out.to_path_buf() });
    }
    // A file among the parents makes creation fail: name it.
    if let Some(file) = out.ancestors().skip(1).find(|a| !a.as_os_str().is_empty() && a.is_file()) {
        return Err(OutputError::NotADirectory { path: file.to_path_buf() });
    }
    Ok(())
}

/// Whether `a` and `b` are the same existing file (through links and
/// relative paths).
pub fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_what_is_wrong() {
        let dir = std::env::temp_dir().join(format!("kanegen-output-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("in.csv");
        std::fs::write(&file, "x").unwrap();
        let e = check_file(&file, Some(&dir.join(".").join("in.csv"))).unwrap_err();
        assert!(matches!(e, OutputError::OverwritesInput { .. }), "{e}");
        let e = check_file(&dir.join("missing/out.csv"), None).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "{}: the directory `{}` does not exist; create it first or choose another --out",
                dir.join("missing/out.csv").display(),
                dir.join("missing").display()
            )
        );
        assert!(matches!(check_file(&dir, None), Err(OutputError::IsDirectory { .. })));
        assert!(check_file(&dir.join("new.csv"), Some(&file)).is_ok());
        assert!(check_file(Path::new("relative.csv"), None).is_ok());
        assert!(matches!(check_dir(&file), Err(OutputError::NotADirectory { .. })));
        assert!(matches!(check_dir(&file.join("sub")), Err(OutputError::NotADirectory { path }) if path == file));
        assert!(check_dir(&dir.join("a/b")).is_ok());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
