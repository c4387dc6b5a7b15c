//! Analytic inverse kinematics: which closed form an arm has
//! ([`classify()`]), and every solution of it for a pose ([`closed_form`]),
//! written once over [`Scalar`] with no branch on a value, so that it runs
//! over `f64` as the reference and traces over [`crate::sym::Sym`] into
//! flat generated code.
//!
//! The method is IK-Geo's (Elias & Wen, "IK-Geo: Unified robot inverse
//! kinematics using subproblem decomposition", arXiv 2211.05737): the arm
//! is written in product-of-exponentials form ([`geometry`]), classified by
//! which of its axes are parallel or meet, and solved by geometric
//! subproblems ([`subproblems`]) in a fixed order per family
//! ([`three_parallel`], [`spherical_wrist`]).
//!
//! # Tolerance
//!
//! One tolerance decides the structure: [`ANGLE_TOLERANCE`] = 1e-8 rad for
//! directions (`‖h_i × h_j‖ ≤ 1e-8`: parallel), and the same relative to
//! the arm's reach for lengths (`1e-8 · reach`: 10 nm at 1 m; two lines
//! that close meet). It is far below anything physical (a machined arm is
//! good to microns), and far above rounding: it catches URDF decimals
//! such as `1.570796325` (1.8e-9 rad from π/2) and `1.57079632679`
//! (4.9e-12), so such a file gets the solver of the exact angle. It is
//! [`crate::scalar::ANGLE_TOLERANCE`], the tolerance the loader snaps a
//! file's right angles with, so the two agree on what is exact.

pub mod classify;
pub mod geometry;
pub mod kernel;
pub mod numeric;
pub mod parts;
pub mod spherical_wrist;
pub mod subproblems;
#[cfg(test)]
mod tests;
pub mod three_parallel;

pub use classify::{classify, Classification, Family, Relation};
pub use geometry::{Geometry, Solver};
pub use subproblems::REACH_EPSILON;

use crate::scalar::Scalar;

/// The structural tolerance (rad; times the arm's reach, m, for lengths),
/// the one the loader snaps a file's angles with.
/// See [the module docs](self#tolerance).
pub use crate::scalar::ANGLE_TOLERANCE;

/// The number of solution slots of every closed form.
pub const SLOTS: usize = 8;

/// Every closed-form solution for a tip pose.
///
/// `pose` is the 16 entries of the row-major 4×4 homogeneous matrix of the
/// tip in the base frame, as [`crate::algo::forward_kinematics`] returns it
/// (m). The result is `8·N` joint angles, slot-major (slot 0's `N` angles,
/// then slot 1's, …), each in `[−π, π]` (rad), followed by 8 reach
/// indicators: exactly 1 where every discriminant of the slot is `≥
/// −REACH_EPSILON · scale` ([`subproblems::reached`]), else exactly 0 (the
/// slot then holds the closest approach, finite; for a NaN in the pose's
/// rotation or position the indicators are 0). The bottom row of the pose
/// is not read. What slot k means:
/// [`Classification::slot_doc`].
///
/// The rotation is used as given, even if it is not orthonormal: the
/// solver reads only its products with fixed vectors (where the wrist's
/// axes point) and subproblem 1 fits angles in the least-squares sense,
/// so a rotation off by δ gives angles off by O(δ), and their forward
/// kinematics is the nearest pose the arm can take in that sense, not
/// the matrix given.
///
/// No value-dependent branch: the branches are the model's structure
/// (which family), so over [`crate::sym::Sym`] this traces one flat
/// expression graph. For a `geometry` with no solver (as read, not
/// classified) every output is 0.
pub fn closed_form<S: Scalar>(geometry: &Geometry, pose: &[S]) -> Vec<S> {
    match geometry.solver {
        Some(Solver::ThreeParallel) if geometry.dof() == 6 => three_parallel::solve(geometry, pose),
        Some(Solver::SphericalWrist) if geometry.dof() == 6 => spherical_wrist::solve(geometry, pose),
        _ => vec![S::zero(); SLOTS * (geometry.dof() + 1)],
    }
}
