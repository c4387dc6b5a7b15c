//! What loading a description reports without refusing it: elements it
//! does not know, numbers that look like degrees, and the URDF friction it
//! takes. [`crate::Config::warnings`] hands them out; the CLI prints them on
//! stderr and [`crate::Config::write_to_out_dir`] as `cargo:warning=`.

use super::LoadError;
use std::path::PathBuf;

/// What a [`Warning`] is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WarningKind {
    /// An element or attribute URDF does not define inside `<joint>`,
    /// `<link>` or `<inertial>` (a typo such as `<axsi>` or `<inertail>`):
    /// it is ignored. [`crate::Config::strict`] refuses it.
    Unknown,
    /// An angle (a D-H `alpha` or `theta`, an `rpy`, an offset, a revolute
    /// position limit) beyond 2π + 10⁻³ rad in magnitude: likely degrees.
    /// [`crate::Config::strict`] refuses it.
    LikelyDegrees,
    /// A notice: a URDF `<dynamics damping friction>` taken as joint
    /// friction (Pinocchio, RBDL and KDL leave it out of inverse dynamics;
    /// [`crate::Config::joint_friction`] can too). Never refused.
    FrictionTaken,
    /// A notice: rotation angles or axes of a joint within the snapping
    /// tolerance of a right angle or a coordinate axis were made exact
    /// ([`crate::load::Angles`]), each listed with how far it moved. Never
    /// refused.
    Snapped,
    /// A rotation angle or axis just beyond the snapping tolerance of a
    /// right angle (`1.5708`, 3.7e-6 rad from π/2), kept as written; the
    /// message names the tolerance that would snap it
    /// ([`crate::Config::snap_angles`]). Never refused: it may be a
    /// calibrated angle.
    RoundedRightAngle,
}

/// One warning (or notice) about a description, located like a [`LoadError`]:
/// displayed as `FILE:LINE: ELEMENT: MESSAGE`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{}: {element}: {message}", file.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
pub struct Warning {
    /// The file.
    pub file: PathBuf,
    /// The 1-based line of the element, where known.
    pub line: Option<usize>,
    /// The element: ``joint `elbow` ``, ``link `tool0` ``.
    pub element: String,
    /// What was found, and what kanegen does with it.
    pub message: String,
    /// What the warning is about.
    pub kind: WarningKind,
}

/// The magnitude beyond which an angle is taken for degrees (rad): a full
/// turn and a little, so that the ±6.28318530718 of UR's files pass.
pub const DEGREES_THRESHOLD: f64 = 2.0 * core::f64::consts::PI + 1e-3;

impl Warning {
    /// Whether [`crate::Config::strict`] turns this warning into an error
    /// (an unknown element, an angle that looks like degrees).
    pub fn refused_when_strict(&self) -> bool {
        matches!(self.kind, WarningKind::Unknown | WarningKind::LikelyDegrees)
    }

    /// The word a command-line tool prints before it: `warning` or `note`.
    pub fn label(&self) -> &'static str {
        match self.kind {
            WarningKind::FrictionTaken | WarningKind::Snapped => "note",
            _ => "warning",
        }
    }

    /// The warning as the error strict mode makes of it.
    pub fn into_error(self) -> LoadError {
        LoadError {
            file: self.file,
            line: self.line,
            element: self.element,
            reason: format!("{} (refused in strict mode)", self.message.replace(": ignored", "")),
        }
    }
}

/// A [`WarningKind::LikelyDegrees`] message for `what` = `value` rad, or
/// `None` when the value is within a turn.
pub(crate) fn degrees(what: &str, value: f64) -> Option<String> {
    (value.abs() > DEGREES_THRESHOLD).then(|| {
        format!(
            "{what} = {value} rad is more than a full turn (2π rad) in magnitude: is it in degrees? \
             ({} rad if so)",
            short(value.to_radians())
        )
    })
}

/// `v` to 4 significant figures, in scientific notation from 10⁴ up and
/// below 10⁻³ (`1.000e308`, `2.500e-5`), trailing zeros dropped otherwise
/// (`6.283`, `-5`, `0.12`); `NaN`, `inf` and `0` as such. The same rule as
/// the command line's `number::sig4`.
pub(crate) fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    // Rounding to four figures can carry into a fifth (9999.6 → 1.000e4).
    let rounded: f64 = format!("{v:.3e}").parse().unwrap_or(v);
    if !(1e-3..1e4).contains(&rounded.abs()) {
        return format!("{v:.3e}");
    }
    let digits = (3 - rounded.abs().log10().floor() as i32).clamp(0, 6) as usize;
    let s = format!("{rounded:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn four_significant_figures() {
        let cases = [
            (std::f64::consts::TAU, "6.283"),
            (-std::f64::consts::FRAC_PI_2, "-1.571"),
            (1e308, "1.000e308"),
            (-5.0, "-5"),
            (0.12, "0.12"),
            (2.5e-5, "2.500e-5"),
            (9999.6, "1.000e4"),
            (1000.0, "1000"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
            (0.0, "0"),
        ];
        for (v, want) in cases {
            assert_eq!(short(v), want, "{v:e}");
        }
    }
}
