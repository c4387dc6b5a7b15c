//! Writing generated files: into a directory or `OUT_DIR`, only when the
//! contents change, and atomically (a temporary file renamed over the
//! target), so a failed run never leaves a partial file.

use crate::{Config, Error};
use std::path::{Path, PathBuf};

impl Config {
    /// Generates into `dir`: `NAME.rs`, or for [`Lang::C`](crate::Lang::C) `NAME.h` and
    /// `NAME.c` (NAME as in [`Generated::name`](crate::Generated::name)), each written only when
    /// its contents change, atomically. Returns the paths written.
    pub fn write_to_dir(&self, dir: impl AsRef<Path>) -> Result<Vec<PathBuf>, Error> {
        let generated = self.generate()?;
        let dir = dir.as_ref();
        let files = match &generated.header {
            Some(header) => {
                vec![(format!("{}.h", generated.name), header), (format!("{}.c", generated.name), &generated.code)]
            }
            None => vec![(format!("{}.rs", generated.name), &generated.code)],
        };
        files
            .into_iter()
            .map(|(file, contents)| {
                let path = dir.join(file);
                write_if_changed(&path, contents).map(|()| path)
            })
            .collect()
    }

    /// Generates into `$OUT_DIR/file_name`, writing only when the contents
    /// change (so dependants are not rebuilt needlessly), and prints
    /// `cargo:rerun-if-changed` for the robot file and `cargo:warning=` for each of
    /// [`Config::warnings`]. Returns the path.
    /// For [`Lang::C`](crate::Lang::C), `file_name` names the source (`arm.c`) and the
    /// header is written beside it with the same stem (`arm.h`).
    pub fn write_to_out_dir(&self, file_name: &str) -> Result<PathBuf, Error> {
        if let Some(file) = self.file() {
            println!("cargo:rerun-if-changed={}", file.display());
        }
        // Before generating, so that a failure's cause (an `<inertail>`) is shown too.
        for w in self.warnings() {
            println!("cargo:warning={}: {w}", w.label());
        }
        let dir = std::env::var_os("OUT_DIR").ok_or(Error::NoOutDir)?;
        let path = Path::new(&dir).join(file_name);
        let stem = Path::new(file_name).file_stem().map(|s| s.to_string_lossy().into_owned());
        let generated = self.generate_with_stem(stem.as_deref())?;
        if let Some(header) = &generated.header {
            write_if_changed(&path.with_extension("h"), header)?;
        }
        write_if_changed(&path, &generated.code)?;
        Ok(path)
    }
}

/// Writes `contents` to `path` unless the file already holds exactly that
/// (atomically, by [`write_atomic`]).
pub fn write_if_changed(path: &Path, contents: &str) -> Result<(), Error> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == contents) {
        return Ok(());
    }
    write_atomic(path, contents.as_bytes()).map_err(|source| Error::Io { path: path.to_path_buf(), source })
}

/// Writes `contents` to `path` atomically: into a temporary file in the
/// same directory, then renamed over `path`, so readers (and a failed run)
/// never see a partial file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    // Unique per process and call, so two threads writing one path never
    // share a temporary file.
    static CALLS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{name}.tmp-{}-{call}", std::process::id()));
    let result = std::fs::write(&tmp, contents).and_then(|()| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
