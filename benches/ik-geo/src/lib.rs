//! The UR10 in [`ik_geo`] (IK-Geo, Elias & Wen, arXiv 2211.05737), next to
//! kanegen's generated closed form (`ur10_generated`), on the same poses.
//!
//! - [`IkGeoUr10`]: ik-geo's `three_parallel_two_intersecting` solver set up
//!   with the UR10's geometry in product-of-exponentials form, derived from
//!   the standard D-H table of `robots/ur10.toml` ([`UR10_DH`]) by
//!   [`poe_from_dh`], plus the constant tool rotation that turns ik-geo's
//!   end frame into kanegen's D-H frame 6.
//! - [`random_configurations`] and [`poses`]: the seeded benchmark set, joint
//!   angles uniform in [−π, π] (rad), poses from
//!   `ur10_generated::forward_kinematics`.
//! - [`pose_error`] and [`angle_distance`]: what the accuracy check measures.
//!
//! See `README.md` beside this crate and `docs/ik-benchmark.md`.
pub mod accuracy;

use ik_geo::inverse_kinematics::auxiliary::{Kinematics, Matrix3x7};
use ik_geo::nalgebra::{Matrix3, Matrix3x6, Vector3, Vector6};
use ik_geo::robot::{IKSolver, Robot};

/// A row-major homogeneous transform (rotation; translation in m), as
/// `ur10_generated::forward_kinematics` returns it.
pub type Pose = [[f64; 4]; 4];

/// Joint angles of the UR10 (rad).
pub type Joints = [f64; 6];

/// The UR10's standard D-H table, `[a (m), alpha (rad), d (m)]` per joint,
/// every `theta` offset 0: the numbers of `robots/ur10.toml`
/// (`Robot::ur10()`). The test `ik_geo_fk_matches_kanegen` checks that the
/// arm built from it is the generated crate's arm.
pub const UR10_DH: [[f64; 3]; 6] = [
    [0.0, core::f64::consts::FRAC_PI_2, 0.1273],
    [-0.612, 0.0, 0.0],
    [-0.5723, 0.0, 0.0],
    [0.0, core::f64::consts::FRAC_PI_2, 0.163941],
    [0.0, -core::f64::consts::FRAC_PI_2, 0.1157],
    [0.0, 0.0, 0.0922],
];

/// How many poses the benchmark, the instruction count and the accuracy
/// check use.
pub const NUM_POSES: usize = 1000;

/// The seed of the benchmark set (a fixed constant, so every run and every
/// solver sees the same poses).
pub const SEED: u64 = 0x5EED_0020;

/// `A · B` of two homogeneous transforms.
#[must_use]
pub fn mat_mul(a: &Pose, b: &Pose) -> Pose {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// The standard D-H link transform `Rz(theta) Tz(d) Tx(a) Rx(alpha)`
/// (m, rad).
#[must_use]
pub fn dh_transform(a: f64, alpha: f64, d: f64, theta: f64) -> Pose {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    [[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0.0, sa, ca, d], [0.0, 0.0, 0.0, 1.0]]
}

/// The product-of-exponentials form ik-geo takes, from a standard D-H
/// table at q = 0 (every `theta` offset 0):
///
/// - `H` (3×6): joint i's unit axis in the base frame, `z` of D-H frame
///   i − 1;
/// - `P` (3×7, m): `p_01 = 0` (joint 1's axis passes through the base
///   origin), `p_{i,i+1} = o_i − o_{i−1}` between the origins of D-H frames
///   i − 1 and i (each on its joint's axis), and `p_6T = o_6 − o_5`;
/// - `R_6T`: the rotation of D-H frame 6 at q = 0. ik-geo's end frame is the
///   base frame carried along by the joint rotations, so kanegen's pose
///   `(R, p)` is ik-geo's `(R · R_6Tᵀ, p)`.
///
/// With these, `Π rot(h_i, q_i) · R_6T` and ik-geo's position are the D-H
/// chain's for every q (the joint angles are the same numbers: D-H rotates
/// about `z_{i−1}`, which is `h_i` carried along).
#[must_use]
pub fn poe_from_dh(dh: &[[f64; 3]; 6]) -> (Matrix3x6<f64>, Matrix3x7<f64>, Matrix3<f64>) {
    let mut t = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    let mut h = Matrix3x6::zeros();
    let mut p = Matrix3x7::zeros();
    for (i, &[a, alpha, d]) in dh.iter().enumerate() {
        let origin = Vector3::new(t[0][3], t[1][3], t[2][3]);
        h.set_column(i, &Vector3::new(t[0][2], t[1][2], t[2][2]));
        t = mat_mul(&t, &dh_transform(a, alpha, d, 0.0));
        let next = Vector3::new(t[0][3], t[1][3], t[2][3]);
        p.set_column(i + 1, &(next - origin));
    }
    let r_6t = Matrix3::from_fn(|i, j| t[i][j]);
    (h, p, r_6t)
}

/// ik-geo's UR-family solver ("three parallel axes, two intersecting":
/// axes 2, 3, 4 parallel, closed form, up to 8 solutions) on the UR10,
/// taking and giving kanegen's poses and joint angles.
pub struct IkGeoUr10 {
    robot: Robot,
    kinematics: Kinematics<6, 7>,
    r_6t: Matrix3<f64>,
}

impl Default for IkGeoUr10 {
    fn default() -> Self {
        Self::new()
    }
}

impl IkGeoUr10 {
    /// The solver built from [`UR10_DH`].
    #[must_use]
    pub fn new() -> Self {
        let (h, p, r_6t) = poe_from_dh(&UR10_DH);
        let robot = ik_geo::robot::three_parallel_two_intersecting(h, p);
        Self { robot, kinematics: Kinematics { h, p }, r_6t }
    }

    /// ik-geo's all-solutions call on kanegen's pose of D-H frame 6: each
    /// solution (rad) with its least-squares flag (`true`: the pose is not
    /// reached by that branch and the angles only minimise the error).
    /// ik-geo returns 8 entries when every branch reaches, fewer when a
    /// subproblem has no exact solution (one least-squares entry instead of
    /// two).
    #[must_use]
    pub fn solve(&self, pose: &Pose) -> Vec<(Vector6<f64>, bool)> {
        let r = Matrix3::from_fn(|i, j| pose[i][j]) * self.r_6t.transpose();
        let t = Vector3::new(pose[0][3], pose[1][3], pose[2][3]);
        self.robot.ik(r, t)
    }

    /// ik-geo's own forward kinematics, turned into kanegen's frame 6.
    #[must_use]
    pub fn forward_kinematics(&self, q: &Joints) -> Pose {
        let (r, t) = self.kinematics.forward_kinematics(&Vector6::from_row_slice(q));
        let r = r * self.r_6t;
        let mut pose = [[0.0, 0.0, 0.0, 0.0], [0.0; 4], [0.0; 4], [0.0, 0.0, 0.0, 1.0]];
        for i in 0..3 {
            for j in 0..3 {
                pose[i][j] = r[(i, j)];
            }
            pose[i][3] = t[i];
        }
        pose
    }
}

/// SplitMix64 (Steele, Lea and Flood 2014): a small seeded generator, so
/// the benchmark set needs no dependency and is the same on every machine.
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi), 53 random bits.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }
}

/// `n` joint vectors, every angle uniform in [−π, π) rad, from `seed`.
#[must_use]
pub fn random_configurations(n: usize, seed: u64) -> Vec<Joints> {
    let mut rng = SplitMix64(seed);
    let pi = core::f64::consts::PI;
    (0..n).map(|_| core::array::from_fn(|_| rng.uniform(-pi, pi))).collect()
}

/// kanegen's forward kinematics of each configuration: the poses both
/// solvers are given.
#[must_use]
pub fn poses(qs: &[Joints]) -> Vec<Pose> {
    qs.iter().map(ur10_generated::forward_kinematics).collect()
}

/// The largest absolute difference between two poses over the nine
/// rotation entries (dimensionless, ≈ rad for small errors) and the three
/// translation entries (m). Infinite if either holds a NaN.
#[must_use]
pub fn pose_error(a: &Pose, b: &Pose) -> f64 {
    (0..3).flat_map(|i| (0..4).map(move |j| nan_to_inf((a[i][j] - b[i][j]).abs()))).fold(0.0, f64::max)
}

/// NaN as +∞, so a NaN never passes for a small error under `f64::max`.
fn nan_to_inf(x: f64) -> f64 {
    if x.is_nan() {
        f64::INFINITY
    } else {
        x
    }
}

/// The largest joint-angle difference (rad) of two configurations, each
/// difference taken modulo 2π into [−π, π]. Infinite if either holds a NaN.
#[must_use]
pub fn angle_distance(a: &Joints, b: &Joints) -> f64 {
    let tau = core::f64::consts::TAU;
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let d = (x - y).rem_euclid(tau);
            nan_to_inf(d.min(tau - d))
        })
        .fold(0.0, f64::max)
}

/// The benchmark's unit of work for ik-geo: every solution of every pose.
/// Returns the number of exact (not least-squares) solutions, so the work
/// cannot be optimised away.
#[inline(never)]
#[must_use]
pub fn solve_all_ik_geo(solver: &IkGeoUr10, poses: &[Pose]) -> usize {
    poses.iter().map(|p| solver.solve(p).iter().filter(|(_, ls)| !ls).count()).sum()
}

/// The benchmark's unit of work for kanegen's `inverse_kinematics`
/// (closed form, then limits and statuses): every slot of every pose.
/// Returns the number of valid slots.
#[inline(never)]
#[must_use]
pub fn solve_all_kanegen(poses: &[Pose]) -> usize {
    poses.iter().map(|p| ur10_generated::inverse_kinematics(p).valid.iter().filter(|v| **v).count()).sum()
}

/// The same for the raw `inverse_kinematics_closed_form` (the 8 slots and
/// their reach flags, before limits and statuses). Returns the number of
/// reached slots (flag ≥ 0.5, as `inverse_kinematics` reads them).
#[inline(never)]
#[must_use]
pub fn solve_all_kanegen_closed_form(poses: &[Pose]) -> usize {
    poses
        .iter()
        .map(|p| ur10_generated::inverse_kinematics_closed_form(p).1.iter().filter(|r| **r >= 0.5).count())
        .sum()
}
