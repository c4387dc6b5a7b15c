//! The shapes and the availability tests the rows of [`super::table`]
//! name: what a function returns for a robot, and whether the robot has it.

use super::{Returns, Shape};
use crate::multibody::MultiBody;

/// `[T; NV]` (`NV = N` for a fixed base).
pub(super) fn vector(mb: &MultiBody) -> Returns {
    Returns::One(Shape::Vector(mb.nv()))
}

/// `[[T; NV]; NV]`.
pub(super) fn square(mb: &MultiBody) -> Returns {
    Returns::One(Shape::Matrix(mb.nv(), mb.nv()))
}

/// `[[T; n]; m]` of `(rows, cols)`.
pub(super) fn matrix(rows: usize, cols: usize) -> Returns {
    Returns::One(Shape::Matrix(rows, cols))
}

/// The number of frames of the frame functions ([`MultiBody::frames`]).
pub(super) fn frames(mb: &MultiBody) -> usize {
    mb.frames.len()
}

/// Whether frames were asked for ([`crate::Config::frames`]), on either root.
pub(super) fn has_frames(mb: &MultiBody) -> bool {
    !mb.frames.is_empty()
}

/// Every robot has the function, a floating base too.
pub(super) fn always(_: &MultiBody) -> bool {
    true
}

/// Only a fixed-base robot has the function: it is not written for a
/// floating base yet ([`crate::multibody::Root`]).
pub(super) fn fixed_base(mb: &MultiBody) -> bool {
    !mb.is_floating()
}

/// Only a floating-base robot has it (`integrate`, `difference`).
pub(super) fn floating_base(mb: &MultiBody) -> bool {
    mb.is_floating()
}

/// The outputs of a matrix-valued recursion, row-major.
pub(super) fn flat<T, R: IntoIterator<Item = T>>(rows: impl IntoIterator<Item = R>) -> Vec<T> {
    rows.into_iter().flatten().collect()
}
