//! The accuracy check both solvers go through: on the benchmark set, every
//! solution a solver calls valid must reproduce the pose under kanegen's
//! forward kinematics, and the configuration the pose came from must be
//! among them.
use crate::{angle_distance, pose_error, Joints, Pose};

/// What [`check`] measured over a set of poses.
#[derive(Debug, Clone, PartialEq)]
pub struct Accuracy {
    /// Poses checked.
    pub poses: usize,
    /// Valid solutions returned over all poses.
    pub valid: usize,
    /// Solutions returned but not called valid (ik-geo: least squares;
    /// kanegen: unreachable or duplicate slots).
    pub invalid: usize,
    /// The worst [`pose_error`] of `forward_kinematics(solution)` against
    /// its pose, over every valid solution (m, and rotation entries).
    pub worst_pose_error: f64,
    /// The median over poses of the worst valid solution's pose error.
    pub median_pose_error: f64,
    /// The worst, over poses, of the distance (rad, modulo 2π) from the
    /// configuration the pose was made from to the nearest valid solution.
    pub worst_round_trip: f64,
    /// Poses whose nearest valid solution is farther than 1e-9 rad from
    /// the original configuration (or that have no valid solution).
    pub missed: usize,
}

impl Accuracy {
    /// Valid solutions per pose, on average.
    #[must_use]
    pub fn mean_valid(&self) -> f64 {
        self.valid as f64 / self.poses as f64
    }
}

/// Checks `solve` (a pose to its `(solution, valid)` list) on the poses
/// `poses[i] = forward_kinematics(qs[i])`.
pub fn check(qs: &[Joints], poses: &[Pose], mut solve: impl FnMut(&Pose) -> Vec<(Joints, bool)>) -> Accuracy {
    let mut acc = Accuracy {
        poses: poses.len(),
        valid: 0,
        invalid: 0,
        worst_pose_error: 0.0,
        median_pose_error: 0.0,
        worst_round_trip: 0.0,
        missed: 0,
    };
    let mut per_pose = Vec::with_capacity(poses.len());
    for (q, pose) in qs.iter().zip(poses) {
        let mut worst = 0.0f64;
        let mut nearest = f64::INFINITY;
        for (sol, valid) in solve(pose) {
            if !valid {
                acc.invalid += 1;
                continue;
            }
            acc.valid += 1;
            worst = worst.max(pose_error(&ur10_generated::forward_kinematics(&sol), pose));
            nearest = nearest.min(angle_distance(&sol, q));
        }
        per_pose.push(worst);
        acc.worst_pose_error = acc.worst_pose_error.max(worst);
        acc.worst_round_trip = acc.worst_round_trip.max(nearest);
        if nearest.is_nan() || nearest > 1e-9 {
            acc.missed += 1;
        }
    }
    per_pose.sort_by(f64::total_cmp);
    acc.median_pose_error = per_pose.get(per_pose.len() / 2).copied().unwrap_or(0.0);
    acc
}

impl core::fmt::Display for Accuracy {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{} poses: {:.3} valid solutions per pose ({} valid, {} not); pose error of the valid ones \
             worst {:.2e}, median of the per-pose worst {:.2e}; original q found to {:.2e} rad at worst, \
             missed (> 1e-9 rad) {}",
            self.poses,
            self.mean_valid(),
            self.valid,
            self.invalid,
            self.worst_pose_error,
            self.median_pose_error,
            self.worst_round_trip,
            self.missed
        )
    }
}
