//! The compiled engine: the robot's generated C and the [`crate::shim`],
//! compiled by the system C compiler into a shared library in the user's
//! cache, and loaded.
//!
//! # The cache
//!
//! A library is stored as `KEY.so` in the cache directory
//! (`$KANEGEN_CACHE_DIR`, else `$XDG_CACHE_HOME/kanegen`, else
//! `~/.cache/kanegen`). `KEY` is the SHA-256 of the generated source (the
//! header, the C and the shim), the compiler's path and `--version`, the
//! flags and the target, so that a library is used only for exactly what
//! it was compiled from, and a stale one is never loaded. The library also
//! returns its key (`PREFIX_source_key()`), checked on load: a file that is
//! not what its name says is compiled again. It is written to a temporary
//! file in the cache and renamed into place, so a failed or interrupted
//! compile leaves no partial library.
//!
//! A second start skips generation too: `index/INPUTS` maps the SHA-256 of
//! what the source is generated from (this extension module's own bytes,
//! the robot file's bytes and the options) and the compiler to `KEY`.

use crate::layout::output_len;
use crate::shim;
use kanegen_codegen::{Config, Function, Lang, MultiBody};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The prefix of every C symbol of a compiled robot.
pub const PREFIX: &str = "kanegen_py";

/// The flags every library is compiled with.
pub const FLAGS: &[&str] = &["-O2", "-std=c99", "-fPIC", "-shared"];

/// One entry of the shim: argument pointers in, the flat outputs out.
type Entry = unsafe extern "C" fn(*const *const f64, *mut f64);

/// A loaded library and its entries, by [`Function`].
pub struct Library {
    /// Keeps the entries' code mapped.
    _library: libloading::Library,
    entries: Vec<Option<Entry>>,
    /// The file.
    pub path: PathBuf,
    /// Whether this start compiled it (else it came from the cache).
    pub compiled: bool,
    /// Seconds spent generating and compiling (0 from the cache).
    pub seconds: f64,
    /// The compiler used.
    pub compiler: String,
    lens: Vec<usize>,
}

impl Library {
    /// Calls `f` with `args` into `out` if the library has it.
    pub fn call(&self, f: Function, args: &[&[f64]], out: &mut [f64]) -> bool {
        let Some(Some(entry)) = self.entries.get(f as usize) else { return false };
        if out.len() != self.lens[f as usize] {
            return false;
        }
        let pointers: [*const f64; 4] = std::array::from_fn(|k| args.get(k).map_or(std::ptr::null(), |a| a.as_ptr()));
        // SAFETY: `entry` is the shim's `PREFIX_call_NAME` for this robot
        // (checked by the source key), which reads `args[k]` for each of
        // f's arguments (at most 4; the caller passes every one at its
        // length) and writes exactly `output_len(f)` values to `out`.
        unsafe { entry(pointers.as_ptr(), out.as_mut_ptr()) };
        true
    }
}

/// Why the compiled engine is not available.
#[derive(Debug, thiserror::Error)]
pub enum CompileError {
    /// No C compiler answers.
    #[error("no C compiler found ({0}); the reference engine is used")]
    NoCompiler(String),
    /// The compiler failed.
    #[error("{compiler} failed on the generated C ({dir}):\n{stderr}")]
    Failed {
        /// The compiler.
        compiler: String,
        /// Where the sources are.
        dir: String,
        /// What it said.
        stderr: String,
    },
    /// Generation failed.
    #[error("{0}")]
    Generate(#[from] kanegen_codegen::Error),
    /// A file of the cache.
    #[error("the cache {path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The library did not load.
    #[error("{path}: {message}")]
    Load {
        /// The library.
        path: PathBuf,
        /// The loader's message.
        message: String,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> CompileError + '_ {
    move |source| CompileError::Io { path: path.to_path_buf(), source }
}

/// The cache directory.
pub fn cache_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("KANEGEN_CACHE_DIR").filter(|d| !d.is_empty()) {
        return PathBuf::from(d);
    }
    if let Some(d) = std::env::var_os("XDG_CACHE_HOME").filter(|d| !d.is_empty()) {
        return PathBuf::from(d).join("kanegen");
    }
    let home = std::env::var_os("HOME").map_or_else(std::env::temp_dir, PathBuf::from);
    home.join(".cache").join("kanegen")
}

/// The C compiler: `$CC` if set (alone), else the first of `cc`, `gcc`,
/// `clang` that answers `--version`; its path as given and the first line
/// of its `--version`.
pub fn compiler() -> Result<(String, String), CompileError> {
    let candidates: Vec<String> = match std::env::var("CC") {
        Ok(cc) if !cc.trim().is_empty() => vec![cc.trim().to_string()],
        _ => ["cc", "gcc", "clang"].map(String::from).to_vec(),
    };
    for cc in &candidates {
        if let Ok(out) = Command::new(cc).arg("--version").output() {
            if out.status.success() {
                let version = String::from_utf8_lossy(&out.stdout).lines().next().unwrap_or("").to_string();
                return Ok((cc.clone(), version));
            }
        }
    }
    Err(CompileError::NoCompiler(format!("tried {}", candidates.join(", "))))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// What a library's name is made of: every input but the source.
fn toolchain(compiler: &str, version: &str) -> String {
    format!(
        "compiler={compiler}\nversion={version}\nflags={}\ntarget={}-{}\n",
        FLAGS.join(" "),
        std::env::consts::ARCH,
        std::env::consts::OS
    )
}

/// What the robot's C depends on, given to [`load_or_compile`]: the
/// configuration, the robot it loads, and a text that changes whenever the
/// configuration's source does (the file's bytes and the options).
pub struct Inputs<'a> {
    /// The robot's configuration (file, tip, locks, parameters).
    pub config: &'a Config,
    /// The robot.
    pub mb: &'a MultiBody,
    /// The functions the robot has.
    pub functions: &'a [Function],
    /// The inputs' identity: the extension's and the file's bytes, the options.
    pub identity: Vec<u8>,
}

/// The library for `inputs`: from the cache, or generated and compiled.
pub fn load_or_compile(inputs: &Inputs) -> Result<Library, CompileError> {
    let start = Instant::now();
    let (cc, version) = compiler()?;
    let chain = toolchain(&cc, &version);
    let dir = cache_dir();
    let index_dir = dir.join("index");
    std::fs::create_dir_all(&index_dir).map_err(io(&index_dir))?;
    let inputs_key = hex(&Sha256::new().chain_update(&inputs.identity).chain_update(chain.as_bytes()).finalize());
    let index = index_dir.join(&inputs_key);
    if let Ok(key) = std::fs::read_to_string(&index) {
        let key = key.trim();
        let path = dir.join(format!("{key}.so"));
        if let Ok(lib) = open(&path, key, inputs.mb, inputs.functions) {
            return Ok(Library { compiled: false, seconds: 0.0, compiler: cc, ..lib });
        }
    }
    // Generate: the C of every function, f64 only.
    let generated =
        inputs.config.clone().lang(Lang::C).prefix(PREFIX).f32(false).functions(inputs.functions).generate()?;
    let header = generated.header.clone().unwrap_or_default();
    let functions: Vec<Function> = generated.op_counts.iter().map(|(f, _)| *f).collect();
    let source_key = {
        let mut h = Sha256::new();
        h.update(header.as_bytes());
        h.update(generated.code.as_bytes());
        h.update(shim::source(PREFIX, "kanegen_py.h", "", inputs.mb, &functions).as_bytes());
        h.update(chain.as_bytes());
        hex(&h.finalize())
    };
    let path = dir.join(format!("{source_key}.so"));
    let from_cache = open(&path, &source_key, inputs.mb, &functions);
    let lib = match from_cache {
        Ok(lib) => lib,
        Err(_) => {
            let work = tempfile::Builder::new().prefix("build-").tempdir_in(&dir).map_err(io(&dir))?;
            let w = work.path();
            let write = |name: &str, text: &str| std::fs::write(w.join(name), text).map_err(io(&w.join(name)));
            write("kanegen_py.h", &header)?;
            write("kanegen_py.c", &generated.code)?;
            write("shim.c", &shim::source(PREFIX, "kanegen_py.h", &source_key, inputs.mb, &functions))?;
            let tmp = w.join("robot.so");
            let out = Command::new(&cc)
                .args(FLAGS)
                .arg("-o")
                .arg(&tmp)
                .arg(w.join("kanegen_py.c"))
                .arg(w.join("shim.c"))
                .arg("-lm")
                .output()
                .map_err(io(Path::new(&cc)))?;
            if !out.status.success() {
                let stderr = String::from_utf8_lossy(&out.stderr).chars().take(4000).collect();
                let kept = work.keep();
                return Err(CompileError::Failed { compiler: cc, dir: kept.display().to_string(), stderr });
            }
            std::fs::rename(&tmp, &path).map_err(io(&path))?;
            let lib = open(&path, &source_key, inputs.mb, &functions)?;
            Library { compiled: true, ..lib }
        }
    };
    write_atomic(&index, &source_key)?;
    Ok(Library { seconds: start.elapsed().as_secs_f64(), compiler: cc, ..lib })
}

/// Writes `text` to `path` through a temporary file and a rename.
fn write_atomic(path: &Path, text: &str) -> Result<(), CompileError> {
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(io(dir))?;
    std::io::Write::write_all(&mut tmp, text.as_bytes()).map_err(io(path))?;
    tmp.persist(path).map_err(|e| CompileError::Io { path: path.to_path_buf(), source: e.error })?;
    Ok(())
}

/// Loads `path` and checks that it is the library of `key`.
fn open(path: &Path, key: &str, mb: &MultiBody, functions: &[Function]) -> Result<Library, CompileError> {
    let fail = |message: String| CompileError::Load { path: path.to_path_buf(), message };
    if !path.is_file() {
        return Err(fail("not in the cache".into()));
    }
    // SAFETY: loading runs no initialiser of ours beyond the C runtime's:
    // the library is kanegen's generated C and shim, compiled above.
    let library = unsafe { libloading::Library::new(path) }.map_err(|e| fail(e.to_string()))?;
    let source_key = format!("{PREFIX}_source_key");
    // SAFETY: the symbol is `const char *PREFIX_source_key(void)`, which
    // returns a static NUL-terminated string.
    let found = unsafe {
        let get: libloading::Symbol<unsafe extern "C" fn() -> *const std::ffi::c_char> =
            library.get(source_key.as_bytes()).map_err(|e| fail(e.to_string()))?;
        std::ffi::CStr::from_ptr(get()).to_string_lossy().into_owned()
    };
    if found != key {
        return Err(fail(format!("holds the library of {found}, not {key}")));
    }
    let mut entries: Vec<Option<Entry>> = vec![None; Function::EVERY.len()];
    let mut lens = vec![0; Function::EVERY.len()];
    for &f in functions {
        let name = format!("{PREFIX}_call_{}", f.name());
        // SAFETY: the shim defines every `PREFIX_call_NAME` with the `Entry` signature.
        let entry: Entry = unsafe { *library.get::<Entry>(name.as_bytes()).map_err(|e| fail(e.to_string()))? };
        entries[f as usize] = Some(entry);
        lens[f as usize] = output_len(f, mb);
    }
    Ok(Library {
        _library: library,
        entries,
        path: path.to_path_buf(),
        compiled: false,
        seconds: 0.0,
        compiler: String::new(),
        lens,
    })
}
