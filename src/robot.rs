//! The robot of a command: its description file loaded with `--tip` and
//! `--lock` (shared by `identify`, `torques`, `excite` and
//! `simulate-recording`), and the file's warnings printed on stderr as
//! `generate` prints them.

use crate::error::Error;
use kanegen_codegen::load::{Warning, WarningKind};
use kanegen_codegen::MultiBody;
use std::path::Path;

/// Which of a robot file's warnings a command prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shown {
    /// Every warning, and the notice of each URDF joint friction taken: the
    /// command computes with the description's friction.
    All,
    /// The warnings, without the friction notices: the command leaves the
    /// description's friction out, replaces or identifies it.
    NoFriction,
    /// Only the friction notices (after [`Shown::NoFriction`], once it is
    /// known that the description's friction is used after all).
    OnlyFriction,
}

/// The robot file `path` loaded with its `--tip` and `--lock`s, after its
/// warnings ([`print_warnings`] with `shown`).
pub fn load(path: &Path, tip: Option<&str>, lock: &[String], shown: Shown) -> Result<MultiBody, Error> {
    print_warnings(path, lock, shown);
    let mut config = kanegen_codegen::Config::from_file(path).functions(&[kanegen_codegen::Function::Torques]);
    if let Some(tip) = tip {
        config = config.tip(tip);
    }
    for l in lock {
        let (joint, value) = crate::lock::parse_lock(l).map_err(|e| Error::Option(e.to_string()))?;
        config = config.lock(&joint, value);
    }
    Ok(config.multibody()?)
}

/// What the robot file `path` warns about ([`kanegen_codegen::Config::warnings`]:
/// unknown URDF elements and attributes, angles that look like degrees,
/// the URDF friction of each joint not locked by `lock`), as `shown` selects.
/// Empty for a file that does not load (the loader says why).
pub fn warnings(path: &Path, lock: &[String], shown: Shown) -> Vec<Warning> {
    let mut config = kanegen_codegen::Config::from_file(path);
    for (joint, value) in lock.iter().filter_map(|l| crate::lock::parse_lock(l).ok()) {
        config = config.lock(&joint, value);
    }
    let keep = |w: &Warning| match shown {
        Shown::All => true,
        Shown::NoFriction => w.kind != WarningKind::FrictionTaken,
        Shown::OnlyFriction => w.kind == WarningKind::FrictionTaken,
    };
    config.warnings().into_iter().filter(keep).collect()
}

/// Prints [`warnings`] on stderr, each as `warning: FILE:LINE: ELEMENT:
/// MESSAGE` (`note:` for a friction notice), before the command runs, so
/// that a failure's cause (an `<inertail>`) shows too.
pub fn print_warnings(path: &Path, lock: &[String], shown: Shown) {
    for w in warnings(path, lock, shown) {
        eprintln!("{}: {w}", w.label());
    }
}
