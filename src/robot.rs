//! The robot of a command: its description file loaded with `--tip` and
//! `--lock` (shared by `identify`, `torques`, `excite` and
//! `simulate-recording`).

use crate::error::Error;
use kanegen_codegen::MultiBody;
use std::path::Path;

/// The robot file `path` loaded with its `--tip` and `--lock`s.
pub fn load(path: &Path, tip: Option<&str>, lock: &[String]) -> Result<MultiBody, Error> {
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
