//! `--lock JOINT=VALUE`, as every command takes it: a joint turned into a
//! fixed one at a position (rad or m; `pi/2` style allowed).

use crate::arm::MAX_ABS_POSITION;

/// Why a `--lock` argument is unusable.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LockError {
    /// Not `JOINT=VALUE`.
    #[error("--lock `{0}`: expected JOINT=VALUE, e.g. --lock finger=0.02 or --lock wrist=pi/2")]
    Syntax(String),
    /// The value is a number, but not a finite one.
    #[error("--lock `{0}`: the value `{1}` is not a finite number")]
    NotFinite(String, String),
    /// The value is beyond [`MAX_ABS_POSITION`].
    #[error(
        "--lock `{0}`: {value} is beyond the bound |q| <= {MAX_ABS_POSITION:e} (rad or m) of a joint position",
        value = crate::number::sig4(*.1)
    )]
    TooLarge(String, f64),
}

/// Parses `JOINT=VALUE`.
pub fn parse_lock(arg: &str) -> Result<(String, f64), LockError> {
    let bad = || LockError::Syntax(arg.to_string());
    let (joint, value) = arg.split_once('=').ok_or_else(bad)?;
    if joint.trim().is_empty() {
        return Err(bad());
    }
    let value = match kanegen_codegen::load::parse_angle(value) {
        Some(v) if v.is_finite() => v,
        Some(_) => return Err(LockError::NotFinite(arg.to_string(), value.trim().to_string())),
        None => return Err(bad()),
    };
    if value.abs() > MAX_ABS_POSITION {
        return Err(LockError::TooLarge(joint.trim().to_string(), value));
    }
    Ok((joint.trim().to_string(), value))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locks_parse_and_refuse_with_the_argument_named() {
        assert_eq!(parse_lock(" wrist = pi/2 "), Ok(("wrist".to_string(), std::f64::consts::FRAC_PI_2)));
        assert_eq!(parse_lock("wrist"), Err(LockError::Syntax("wrist".into())));
        assert_eq!(parse_lock("=1"), Err(LockError::Syntax("=1".into())));
        assert_eq!(parse_lock("w=inf"), Err(LockError::NotFinite("w=inf".into(), "inf".into())));
        assert_eq!(
            parse_lock("w=1e308").unwrap_err().to_string(),
            "--lock `w`: 1.000e308 is beyond the bound |q| <= 1e4 (rad or m) of a joint position"
        );
    }
}
