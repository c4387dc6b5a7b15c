//! Why `kanegen ik` refused its input: [`IkError`], apart from the command
//! so that `crate::error` can hold it without importing the command.

use super::poses::PosesError;
use std::path::PathBuf;

/// Why `kanegen ik` refused its input (beyond the robot and the file's
/// format, which `crate::error::Error` and [`PosesError`] cover).
#[derive(Debug, thiserror::Error)]
pub enum IkError {
    /// The poses file is malformed.
    #[error(transparent)]
    Poses(#[from] PosesError),
    /// A pose has no valid solution.
    #[error("{path}:{line}: t = {t} s: no joint angles reach this pose: {why}{others}; no file written")]
    Unreachable {
        /// The poses file.
        path: PathBuf,
        /// The first unreachable sample's line.
        line: usize,
        /// Its time (s, four significant figures).
        t: String,
        /// Why the solver found none.
        why: String,
        /// The other unreachable lines, if any.
        others: String,
    },
    /// `--seed` is unusable.
    #[error("--seed `{text}`: {why}")]
    Seed {
        /// The argument.
        text: String,
        /// What is wrong.
        why: String,
    },
}
