//! The command line's error type.

use std::path::PathBuf;

/// Why a command failed. Each message names what it was working on.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file or directory failed.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// An input CSV file is malformed (names the file and line).
    #[error(transparent)]
    Csv(#[from] crate::csv::CsvError),
    /// An output path cannot be used.
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
    /// Drawing a picture failed.
    #[error(transparent)]
    Plot(#[from] crate::plot::PlotError),
    /// The model did not build or trace.
    #[error("model: {0}")]
    Model(#[from] kanegen_codegen::Error),
    /// A 6×6 system (Jacobian or mass matrix) was singular.
    #[error("{what} is singular at t = {t} s")]
    Singular {
        /// Which matrix.
        what: &'static str,
        /// When.
        t: f64,
    },
    /// Identification failed (too few samples, poor excitation).
    #[error(transparent)]
    Identify(#[from] crate::identify::failure::IdentifyError),
    /// An identified-parameters file cannot be used.
    #[error(transparent)]
    Identified(#[from] crate::identified::IdentifiedError),
    /// `kanegen ik` refused its poses or its seed, or a pose is unreachable.
    #[error(transparent)]
    Ik(#[from] crate::ik::failure::IkError),
    /// `kanegen rehab` failed (a duration out of range, a singular pose).
    #[error(transparent)]
    Rehab(#[from] crate::rehab::RehabError),
    /// A command-line option has an unusable value.
    #[error("{0}")]
    Option(String),
    /// Newton's differential-kinematics correction did not converge.
    #[error("inverse kinematics did not converge at t = {t} s (residual {residual:e})")]
    NoConvergence {
        /// When.
        t: f64,
        /// The residual left.
        residual: f64,
    },
}

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Error {
        let path = path.into();
        move |source| Error::Io { path, source }
    }
}
