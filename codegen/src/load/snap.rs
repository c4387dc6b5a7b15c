//! Snapping a loaded file's right angles. A rotation angle of the file (a
//! TOML or URDF `rpy`, a D-H `alpha` or `theta`) within the tolerance of a
//! multiple of π/2 is made exactly that multiple, and a joint axis within
//! the tolerance of a coordinate axis exactly that axis, so that the sines
//! and cosines the generator folds are exactly `0` and `±1` and cost no
//! operation. ROS files write right angles as decimals (`1.57079632679`);
//! kept as written, each leaves constants such as `4.9e-12` in the
//! generated code (the UR10 of example-robot-data: `forward_kinematics`
//! 134 operations as written, 96 snapped). The default tolerance is
//! [`ANGLE_TOLERANCE`], justified there. What was snapped is reported as a
//! [`WarningKind::Snapped`] notice per joint; a value a little further off
//! (`1.5708`, 3.7e-6 rad) as a [`WarningKind::RoundedRightAngle`] warning
//! that suggests the tolerance that would snap it. The inertial `rpy` of a
//! URDF link is not snapped: it only turns the link's inertia.

use super::{find_element, short, Format, Loaded, Warning, WarningKind};
use crate::description::Placement;
use crate::scalar::ANGLE_TOLERANCE;
use core::f64::consts::FRAC_PI_2;

/// The widest snapping tolerance accepted (rad, 5.7°): a wider one would
/// change the robot rather than round its numbers.
pub const MAX_SNAP_TOLERANCE: f64 = 0.1;

/// The distance (rad) from a non-zero multiple of π/2 within which a value
/// beyond the tolerance is warned about as a rounded right angle: π/2
/// rounded to 4 decimals or more (`1.5708`, 3.7e-6 rad; `3.1416`, 7.3e-6)
/// is caught, `1.571` (2.0e-4) is not. Such a value may also be a
/// calibrated angle, so it is kept and warned about, not snapped.
pub const ROUNDED_RIGHT_ANGLE: f64 = 1e-4;

/// How a robot file's angles are read ([`crate::Config::snap_angles`],
/// [`crate::Config::exact_angles`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Angles {
    /// Snap within this tolerance (rad); the default is [`ANGLE_TOLERANCE`].
    Snap(f64),
    /// Keep every number as written.
    Exact,
}

impl Default for Angles {
    fn default() -> Self {
        Angles::Snap(ANGLE_TOLERANCE)
    }
}

/// A snapping tolerance that cannot be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "angle-snapping tolerance (--snap-angles, Config::snap_angles) {} rad: {reason}; give a number of \
     radians from 0 to {MAX_SNAP_TOLERANCE} (the default is {ANGLE_TOLERANCE:e})",
    short(*.value)
)]
pub struct SnapToleranceError {
    /// The tolerance given (rad).
    pub value: f64,
    /// What is wrong with it.
    pub reason: &'static str,
}

impl Angles {
    /// Snapping within `tolerance` rad, if it is from 0 to
    /// [`MAX_SNAP_TOLERANCE`] (NaN, a negative or a wider one is an error).
    pub fn snap(tolerance: f64) -> Result<Angles, SnapToleranceError> {
        let reason = if tolerance.is_nan() {
            "not a number"
        } else if tolerance < 0.0 {
            "negative"
        } else if tolerance > MAX_SNAP_TOLERANCE {
            "wider than 0.1 rad (5.7°), which would change the robot rather than round its numbers"
        } else {
            return Ok(Angles::Snap(tolerance));
        };
        Err(SnapToleranceError { value: tolerance, reason })
    }
}

/// What the tolerance makes of one number (or axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Outcome<T> {
    /// Exact already, or not near a right angle (a coordinate axis).
    Kept,
    /// Snapped to `to`, `by` rad away.
    Snapped { to: T, by: f64 },
    /// Beyond the tolerance but within [`ROUNDED_RIGHT_ANGLE`] of `near`.
    Rounded { near: T, by: f64 },
}

/// `k·π/2` as `f64`, the value `exact_sin_cos` makes exactly 0 and ±1.
fn right_angle(k: f64) -> f64 {
    k * FRAC_PI_2
}

/// An angle (rad) snapped to the nearest multiple of π/2 within `tolerance`.
pub(crate) fn angle(value: f64, tolerance: f64) -> Outcome<f64> {
    if !value.is_finite() {
        return Outcome::Kept;
    }
    let k = (value / FRAC_PI_2).round();
    let exact = right_angle(k);
    let by = (value - exact).abs();
    if by <= f64::EPSILON * exact.abs() {
        Outcome::Kept
    } else if by <= tolerance {
        Outcome::Snapped { to: exact, by }
    } else if k != 0.0 && by <= ROUNDED_RIGHT_ANGLE {
        Outcome::Rounded { near: exact, by }
    } else {
        Outcome::Kept
    }
}

/// A joint axis snapped to the nearest coordinate axis `±e_k` within
/// `tolerance` (the angle between them, rad).
pub(crate) fn axis(a: [f64; 3], tolerance: f64) -> Outcome<[f64; 3]> {
    if a.iter().any(|x| !x.is_finite()) {
        return Outcome::Kept;
    }
    let k = (0..3).fold(0, |m, i| if a[i].abs() > a[m].abs() { i } else { m });
    if a[k] == 0.0 {
        return Outcome::Kept;
    }
    let off = (0..3).filter(|i| *i != k).map(|i| a[i] * a[i]).sum::<f64>().sqrt();
    let by = off.atan2(a[k].abs());
    let mut e = [0.0; 3];
    e[k] = a[k].signum();
    if off == 0.0 {
        Outcome::Kept
    } else if by <= tolerance {
        Outcome::Snapped { to: e, by }
    } else if by <= ROUNDED_RIGHT_ANGLE {
        Outcome::Rounded { near: e, by }
    } else {
        Outcome::Kept
    }
}

/// `k·π/2` written for people: `0`, `π/2`, `-π`, `3π/2`.
fn right_angle_name(v: f64) -> String {
    let k = (v / FRAC_PI_2).round() as i64;
    let sign = if k < 0 { "-" } else { "" };
    match k.unsigned_abs() {
        0 => "0".into(),
        1 => format!("{sign}π/2"),
        2 => format!("{sign}π"),
        n if n % 2 == 0 => format!("{sign}{}π", n / 2),
        n => format!("{sign}{n}π/2"),
    }
}

/// The smallest power of ten at least `by`, as `1e-5`.
fn power_of_ten_above(by: f64) -> String {
    format!("1e{}", by.log10().ceil() as i32)
}

/// Which number of a placement: its name in messages and the key or tag
/// its line starts with.
struct Number {
    name: &'static str,
    key: &'static str,
}

const RPY: [Number; 3] = [
    Number { name: "rpy roll", key: "origin" },
    Number { name: "rpy pitch", key: "origin" },
    Number { name: "rpy yaw", key: "origin" },
];
const ALPHA: Number = Number { name: "D-H alpha", key: "dh" };
const THETA: Number = Number { name: "D-H theta", key: "dh" };
const AXIS: Number = Number { name: "axis", key: "axis" };

/// Snaps `loaded`'s joint placements within `tolerance` rad, adding a
/// notice per snapped joint and a warning per rounded right angle.
pub(super) fn apply(loaded: &mut Loaded, tolerance: f64) {
    let mut warnings = Vec::new();
    for j in &mut loaded.description.joints {
        let mut snapped: Vec<String> = Vec::new();
        let mut rounded: Vec<(&Number, String)> = Vec::new();
        let mut one = |value: &mut f64, what: &'static Number| match angle(*value, tolerance) {
            Outcome::Kept => {}
            Outcome::Snapped { to, by } => {
                snapped.push(format!("{} {} → {} (by {} rad)", what.name, value, right_angle_name(to), short(by)));
                *value = to;
            }
            Outcome::Rounded { near, by } => {
                let text = format!("{} = {} is {} rad from {}", what.name, value, short(by), right_angle_name(near));
                rounded.push((what, text + &advice(by, tolerance)));
            }
        };
        match &mut j.placement {
            Placement::Dh(dh) => {
                one(&mut dh.alpha, &ALPHA);
                one(&mut dh.theta, &THETA);
            }
            Placement::Origin { rpy, axis: a, .. } => {
                for (value, what) in rpy.iter_mut().zip(&RPY) {
                    one(value, what);
                }
                match axis(*a, tolerance) {
                    Outcome::Kept => {}
                    Outcome::Snapped { to, by } => {
                        snapped.push(format!("axis {a:?} → {to:?} (by {} rad)", short(by)));
                        *a = to;
                    }
                    Outcome::Rounded { near, by } => {
                        let text = format!("axis {a:?} is {} rad from {near:?}", short(by));
                        rounded.push((&AXIS, text + &advice(by, tolerance)));
                    }
                }
            }
            Placement::Transform(_) => {}
        }
        let element = j.element();
        let joint_line = find_element(&loaded.source, loaded.format, &element);
        let line = |key: &str| joint_line.map(|l| key_line(&loaded.source, loaded.format, l, key));
        if !snapped.is_empty() {
            let key = if matches!(j.placement, Placement::Dh(_)) { "dh" } else { "origin" };
            let message = format!(
                "snapped to exact right angles: {}; `--exact-angles` (Config::exact_angles) keeps the numbers \
                 as written",
                snapped.join(", ")
            );
            let (file, element) = (loaded.file.clone(), element.clone());
            warnings.push(Warning { file, line: line(key), element, message, kind: WarningKind::Snapped });
        }
        for (what, message) in rounded {
            let (file, element) = (loaded.file.clone(), element.clone());
            let kind = WarningKind::RoundedRightAngle;
            warnings.push(Warning { file, line: line(what.key), element, message, kind });
        }
    }
    loaded.warnings.extend(warnings);
}

/// What a rounded right angle's warning suggests.
fn advice(by: f64, tolerance: f64) -> String {
    let wider = power_of_ten_above(by);
    format!(
        ", beyond the snapping tolerance ({tolerance:e} rad): kept as written; if it is a rounded right angle, \
         `--snap-angles {wider}` (Config::snap_angles({wider})) snaps it"
    )
}

/// The line of `key` (a TOML key such as `dh`, `origin`, `axis`, or the
/// URDF tag `<origin`, `<axis`) inside the joint found at `joint_line`,
/// else `joint_line`.
fn key_line(source: &str, format: Format, joint_line: usize, key: &str) -> usize {
    let lines: Vec<&str> = source.lines().collect();
    let start = joint_line.saturating_sub(1);
    match format {
        Format::Urdf => {
            let tag = if key == "axis" { "<axis" } else { "<origin" };
            for (i, l) in lines.iter().enumerate().skip(start) {
                if l.contains(tag) {
                    return i + 1;
                }
                if l.contains("</joint>") {
                    break;
                }
            }
        }
        Format::Toml => {
            // From the joint's `[[joint]]` header to the next table.
            let header = (0..=start.min(lines.len().saturating_sub(1)))
                .rev()
                .find(|i| lines[*i].trim_start().starts_with("[["))
                .unwrap_or(start);
            for (i, l) in lines.iter().enumerate().skip(header) {
                let t = l.trim_start();
                if i > header && t.starts_with('[') {
                    break;
                }
                if t.strip_prefix(key).is_some_and(|r| r.trim_start().starts_with('=')) {
                    return i + 1;
                }
            }
        }
    }
    joint_line
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // the rounded right angles are the point
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn ros_decimals_snap_and_a_rounded_right_angle_does_not() {
        let tol = ANGLE_TOLERANCE;
        for (written, exact) in
            [(1.57079632679, FRAC_PI_2), (-1.570796327, -FRAC_PI_2), (1.570796325, FRAC_PI_2), (3.14159265359, PI)]
        {
            let Outcome::Snapped { to, by } = angle(written, tol) else { panic!("{written} not snapped") };
            assert_eq!(to, exact);
            assert!((by - (written - exact).abs()).abs() < 1e-20 && by < 2e-9, "{written}: {by:e}");
        }
        let Outcome::Rounded { near, by } = angle(1.5708, tol) else { panic!("1.5708") };
        assert_eq!(near, FRAC_PI_2);
        assert!((by - 3.6732051e-6).abs() < 1e-12, "{by:e}");
        assert_eq!(power_of_ten_above(by), "1e-5");
        assert!(matches!(angle(1.5708, 1e-5), Outcome::Snapped { to, .. } if to == FRAC_PI_2));
        // Exact values, real angles, small angles near 0 and non-finite values are kept.
        for kept in [0.0, FRAC_PI_2, -PI, 3.0 * FRAC_PI_2, 0.3, 1.571, 2e-5, f64::NAN, f64::INFINITY] {
            assert_eq!(angle(kept, tol), Outcome::Kept, "{kept}");
        }
        assert_eq!(angle(4e-9, tol), Outcome::Snapped { to: 0.0, by: 4e-9 });
    }

    #[test]
    fn axes_snap_to_the_nearest_coordinate_axis() {
        let tol = ANGLE_TOLERANCE;
        let Outcome::Snapped { to, by } = axis([0.0, 2e-9, -1.0], tol) else { panic!() };
        assert_eq!(to, [0.0, 0.0, -1.0]);
        assert!((by - 2e-9).abs() < 1e-20);
        assert_eq!(axis([0.0, 0.0, 2.0], tol), Outcome::Kept);
        assert_eq!(axis([0.6, 0.0, 0.8], tol), Outcome::Kept);
        assert!(matches!(axis([1e-5, 1.0, 0.0], tol), Outcome::Rounded { near: [0.0, 1.0, 0.0], .. }));
    }

    #[test]
    fn tolerances_outside_0_to_0_1_rad_are_refused() {
        assert_eq!(Angles::snap(1e-5), Ok(Angles::Snap(1e-5)));
        assert_eq!(Angles::snap(0.0), Ok(Angles::Snap(0.0)));
        for (bad, reason) in [(-1e-6, "negative"), (f64::NAN, "not a number"), (0.2, "wider than 0.1 rad")] {
            let e = Angles::snap(bad).unwrap_err();
            assert!(e.reason.starts_with(reason), "{bad}: {e}");
            assert!(e.to_string().contains("from 0 to 0.1 (the default is 1e-8)"), "{e}");
        }
        assert!(Angles::snap(f64::INFINITY).is_err());
    }

    #[test]
    fn right_angles_are_named() {
        let names: Vec<String> = [0.0, FRAC_PI_2, -PI, 3.0 * FRAC_PI_2, -2.0 * PI].map(right_angle_name).into();
        assert_eq!(names, ["0", "π/2", "-π", "3π/2", "-2π"]);
    }
}
