//! The inverse-kinematics kernel ([`super::kernel`]) over a [`MultiBody`],
//! in `f64`: numeric inverse kinematics on the recursive forward kinematics
//! and Jacobian of [`crate::algo`], and the statuses and nearest solution
//! of closed-form slots, for the command line and the tests.

use super::kernel::{self, DlsSettings, IK_SLOTS};
use crate::algo;
use crate::joint::JointModel;
use crate::multibody::MultiBody;

/// What [`solve_numeric`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct NumericSolution {
    /// The joint values (rad or m), within the limits; finite.
    pub q: Vec<f64>,
    /// Whether the residual reached the tolerance.
    pub converged: bool,
    /// The weighted pose residual (m; rad × [`DlsSettings::length_scale`]),
    /// NaN or ∞ for a pose that is not finite.
    pub residual: f64,
    /// The steps taken.
    pub iterations: u32,
}

/// Each joint's position limits `(lower, upper)` (rad or m), infinite where
/// the model gives none.
pub fn limits(mb: &MultiBody) -> (Vec<f64>, Vec<f64>) {
    mb.bodies.iter().map(|b| b.limits.position.map_or((f64::NEG_INFINITY, f64::INFINITY), |[l, u]| (l, u))).unzip()
}

/// Whether each joint is revolute (its angle may be shifted by 2π).
pub fn revolute(mb: &MultiBody) -> Vec<bool> {
    mb.bodies.iter().map(|b| matches!(b.joint, JointModel::Revolute { .. })).collect()
}

/// Numeric inverse kinematics ([`kernel::damped_least_squares`]) of the tip
/// `pose` (row-major 4×4 in the base frame, as
/// [`algo::forward_kinematics`] returns it) from `seed` (rad or m; missing
/// entries start at 0), over the recursive [`algo::forward_kinematics`] and
/// [`algo::jacobian`].
pub fn solve_numeric(mb: &MultiBody, pose: &[[f64; 4]; 4], seed: &[f64], settings: &DlsSettings) -> NumericSolution {
    let n = mb.dof();
    let (lower, upper) = limits(mb);
    let mut q: Vec<f64> = (0..n).map(|i| seed.get(i).copied().unwrap_or(0.0)).collect();
    let mut work = vec![0.0; 6 * n];
    let fk = |q: &[f64], out: &mut [[f64; 4]; 4]| *out = algo::forward_kinematics(mb, q);
    let jac = |q: &[f64], out: &mut [f64]| {
        for (row, values) in out.chunks_exact_mut(n).zip(algo::jacobian(mb, q)) {
            row.copy_from_slice(&values);
        }
    };
    let revolute = revolute(mb);
    let r = kernel::damped_least_squares(&fk, &jac, pose, &mut q, &lower, &upper, &revolute, &mut work, settings);
    NumericSolution { q, converged: r.converged, residual: r.residual, iterations: r.iterations }
}

/// The closed-form solver's raw output finished ([`kernel::statuses`] with
/// [`kernel::IK_DUPLICATE_TOLERANCE`]): `raw` holds the 8·n angles,
/// slot-major, then the 8 reach flags (1 reachable, 0 not); missing values
/// count as 0. Returns the 8 slots, shifted into the limits, and their
/// statuses ([`kernel::IK_VALID`] …).
pub fn finish(mb: &MultiBody, raw: &[f64]) -> (Vec<Vec<f64>>, [u8; 8]) {
    let n = mb.dof();
    let mut q = vec![0.0; IK_SLOTS * n];
    let count = q.len().min(raw.len());
    q[..count].copy_from_slice(&raw[..count]);
    let reach = raw.get(IK_SLOTS * n..).unwrap_or(&[]);
    let (lower, upper) = limits(mb);
    let mut status = [kernel::IK_UNREACHABLE; IK_SLOTS];
    let tolerance = kernel::IK_DUPLICATE_TOLERANCE;
    kernel::statuses(&mut q, n, reach, &lower, &upper, &revolute(mb), tolerance, &mut status);
    (q.chunks(n.max(1)).take(IK_SLOTS).map(<[f64]>::to_vec).collect(), status)
}

/// The valid slot nearest `seed` ([`kernel::nearest`]: each revolute angle
/// shifted by 2π toward the seed within the limits), or `None` if no slot is
/// valid. A slot of the wrong length counts as invalid.
pub fn nearest_of(mb: &MultiBody, q_slots: &[Vec<f64>], status: &[u8], seed: &[f64]) -> Option<Vec<f64>> {
    let n = mb.dof();
    let mut q = vec![0.0; IK_SLOTS * n];
    let mut usable = [kernel::IK_UNREACHABLE; IK_SLOTS];
    for (k, values) in q_slots.iter().enumerate().take(IK_SLOTS) {
        if values.len() == n {
            q[k * n..(k + 1) * n].copy_from_slice(values);
            usable[k] = status.get(k).copied().unwrap_or(kernel::IK_UNREACHABLE);
        }
    }
    let (lower, upper) = limits(mb);
    let mut out = vec![0.0; n];
    kernel::nearest(&q, n, &usable, seed, &lower, &upper, &revolute(mb), &mut out).then_some(out)
}
