//! The narrow scalar trait every recursion is written over.
//!
//! The algorithms in [`crate::algo`] are written once, generic over
//! [`Scalar`]. Run over `f64` they are the recursive reference
//! implementation; run over [`crate::sym::Sym`] they trace an expression
//! graph that is simplified and emitted as Rust. The trait asks only for
//! arithmetic, `sin`, `cos`, `sign` and constants, so a symbol type can
//! implement it (nalgebra's `RealField` would demand comparisons a symbol
//! cannot answer).

use core::ops::{Add, Div, Mul, Neg, Sub};

/// Arithmetic, trigonometry and constants: all a recursion may ask of a scalar.
///
/// Implementations must not be asked to compare values: the recursions
/// branch on the model's structure (joint kind, axis), never on a scalar.
pub trait Scalar:
    Clone + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// A structural constant of the model (a length, a mass, 0, 1, …).
    fn from_f64(value: f64) -> Self;
    /// Sine (argument in radians).
    fn sin(&self) -> Self;
    /// Cosine (argument in radians).
    fn cos(&self) -> Self;
    /// The sign, without a branch: `1` for `x > 0`, `−1` for `x < 0`, and
    /// `0` for `±0` and NaN (Coulomb friction `F_c·sign(q̇)` vanishes at
    /// `q̇ = 0` exactly). Its derivative is taken to be `0` everywhere.
    fn sign(&self) -> Self;
    /// The four-quadrant arc tangent `atan2(self, x)` of `self = y` (rad, in
    /// `[−π, π]`), with `atan2(±0, ±0) = ±0` (a free angle at a singular pose
    /// is taken to be 0, never π; [`atan2`]). Used by inverse kinematics only.
    fn atan2(&self, x: &Self) -> Self;
    /// The square root of the positive part, `√max(x, 0)` ([`sqrt_positive`]):
    /// `0` for `x < 0` (a discriminant just below zero by rounding), NaN for
    /// NaN. Used by inverse kinematics only.
    fn sqrt(&self) -> Self;

    /// `0`.
    fn zero() -> Self {
        Self::from_f64(0.0)
    }
    /// `1`.
    fn one() -> Self {
        Self::from_f64(1.0)
    }
}

impl Scalar for f64 {
    fn from_f64(value: f64) -> Self {
        value
    }
    fn sin(&self) -> Self {
        f64::sin(*self)
    }
    fn cos(&self) -> Self {
        f64::cos(*self)
    }
    fn sign(&self) -> Self {
        sign(*self)
    }
    fn atan2(&self, x: &Self) -> Self {
        atan2(*self, *x)
    }
    fn sqrt(&self) -> Self {
        sqrt_positive(*self)
    }
}

/// `atan2(y, x)` as [`Scalar::atan2`] defines it: `f64::atan2`, except that
/// `atan2(±0, ±0)` is `±0` (`f64::atan2(0, −0)` is π).
pub fn atan2(y: f64, x: f64) -> f64 {
    if x == 0.0 && y == 0.0 {
        y
    } else {
        y.atan2(x)
    }
}

/// `√max(x, 0)` as [`Scalar::sqrt`] defines it: `0` for `x < 0`, NaN for NaN.
pub fn sqrt_positive(x: f64) -> f64 {
    if x < 0.0 {
        0.0
    } else {
        x.sqrt()
    }
}

/// `sign x` as [`Scalar::sign`] defines it, computed as the generated code
/// computes it: `(x > 0) − (x < 0)`, two comparisons and no branch.
pub fn sign(x: f64) -> f64 {
    f64::from(i32::from(x > 0.0) - i32::from(x < 0.0))
}

/// The structural angle tolerance (rad), one for the whole generator: a
/// robot file's rotation angle within it of a multiple of π/2, or axis
/// within it of a coordinate axis, is snapped to the exact value when the
/// file is loaded ([`crate::load::Angles`]), and inverse kinematics
/// classifies axes by it ([`crate::ik#tolerance`]; times the arm's reach
/// for lengths).
///
/// Why 1e-8 rad: it is far below anything physical (an arm 1 m long turned
/// by 1e-8 rad moves its tip 10 nm; machined arms are good to microns, and
/// their URDFs to 0.1 mm), and far above `f64` rounding (`π/2` in `f64` is
/// 6.1e-17 off). It catches the decimals ROS files write for right angles:
/// `1.57079632679` (4.9e-12 rad off π/2), `-1.570796327` (2.1e-10),
/// `1.570796325` (1.8e-9), `3.14159265359` (2.1e-13); not `1.5708`
/// (3.7e-6), which the loader warns about instead.
pub const ANGLE_TOLERANCE: f64 = 1e-8;

/// Sine and cosine of a *structural constant* (a D-H twist, an `rpy` angle,
/// a locked joint's position), exact at multiples of π/2.
///
/// `f64::cos(π/2)` is `6.1e-17`, not `0`; in a symbolic expansion that
/// turns every structural zero of the model into work. An angle within
/// `1e-12` rad of a multiple of π/2 is taken to be exactly that multiple,
/// so its sine and cosine are exactly `0` or `±1`. This tolerance is only
/// that of rounding (`3*pi/2` computed in `f64`); a file's decimals are
/// snapped, at [`ANGLE_TOLERANCE`], when it is loaded, or kept as written
/// ([`crate::Config::exact_angles`]).
pub fn exact_sin_cos(angle: f64) -> (f64, f64) {
    let quarter = angle / core::f64::consts::FRAC_PI_2;
    let k = quarter.round();
    if (quarter - k).abs() * core::f64::consts::FRAC_PI_2 < 1e-12 {
        match (k as i64).rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        }
    } else {
        (angle.sin(), angle.cos())
    }
}

#[cfg(test)]
mod tests {
    use super::{atan2, exact_sin_cos, sign, sqrt_positive};
    use core::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn exact_at_quarter_turns() {
        assert_eq!(exact_sin_cos(0.0), (0.0, 1.0));
        assert_eq!(exact_sin_cos(FRAC_PI_2), (1.0, 0.0));
        assert_eq!(exact_sin_cos(-FRAC_PI_2), (-1.0, 0.0));
        assert_eq!(exact_sin_cos(PI), (0.0, -1.0));
        assert_eq!(exact_sin_cos(3.0 * FRAC_PI_2), (-1.0, 0.0));
        let (s, c) = exact_sin_cos(0.3);
        assert_eq!((s, c), (0.3f64.sin(), 0.3f64.cos()));
    }

    #[test]
    fn sign_is_zero_at_zero_and_nan() {
        let bits = |x: f64| sign(x).to_bits();
        assert_eq!(bits(0.0), 0.0f64.to_bits());
        assert_eq!(bits(-0.0), 0.0f64.to_bits());
        assert_eq!(bits(f64::NAN), 0.0f64.to_bits());
        assert_eq!(sign(1e-300), 1.0);
        assert_eq!(sign(-1e-300), -1.0);
        assert_eq!(sign(f64::INFINITY), 1.0);
        assert_eq!(sign(f64::NEG_INFINITY), -1.0);
        assert_eq!(sign(-3.5), -1.0);
    }

    #[test]
    fn atan2_is_zero_at_the_origin_and_sqrt_clamps() {
        assert_eq!(atan2(0.0, -0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(atan2(-0.0, -0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(atan2(0.0, -1.0), PI);
        assert_eq!(atan2(1.0, 1.0), 1.0f64.atan2(1.0));
        assert_eq!(sqrt_positive(-1e-18), 0.0);
        assert_eq!(sqrt_positive(4.0), 2.0);
        assert!(sqrt_positive(f64::NAN).is_nan());
    }
}
