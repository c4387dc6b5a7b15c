//! Why identification failed (besides the command line's errors).

use std::path::PathBuf;

/// Why identification failed (besides the CLI's `Error`s).
#[derive(Debug, thiserror::Error)]
pub enum IdentifyError {
    /// Too few samples for the unknowns.
    #[error("{path}: {samples} samples, but identifying {unknowns} unknowns needs at least {unknowns}")]
    TooFewSamples {
        /// The data file.
        path: PathBuf,
        /// Its samples.
        samples: usize,
        /// The unknowns.
        unknowns: usize,
    },
    /// The robot has no parameter that moves a torque (no moving joint).
    #[error(
        "{robot}: no inertial parameter moves a joint torque (the robot has {dof} moving joints): nothing to identify"
    )]
    NothingToIdentify {
        /// The robot's name.
        robot: String,
        /// Its moving joints.
        dof: usize,
    },
    /// The output is not a `.toml` file.
    #[error("--out {path}: the identified parameters are written as TOML: give a file ending in .toml")]
    NotToml {
        /// The output given.
        path: PathBuf,
    },
    /// The result could not be written as TOML.
    #[error("{path}: cannot write the result as TOML: {message}")]
    Serialize {
        /// The output file.
        path: PathBuf,
        /// Why.
        message: String,
    },
    /// The motion does not excite some unknowns.
    #[error("{path}: excitation too poor to identify every parameter:\n{message}")]
    PoorExcitation {
        /// The data file.
        path: PathBuf,
        /// The unknowns and the joints that need more motion.
        message: String,
    },
}
