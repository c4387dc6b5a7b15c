//! The paper's three experiments (its Figs. 2, 3 and 5), computed with the
//! generated UR10 functions of [`ur10_generated`] and checked along the way
//! against the recursive reference of [`kanegen_codegen::algo`]. All three
//! start from [`START_POSE_DEG`] and are sampled at [`RATE`] for
//! [`DURATION`].
//!
//! * [`fig2()`]: constant joint velocities 2, 3, 3, 7, 23, 4 °/s for 6 s;
//!   flange path at 1 kHz.
//! * [`fig3()`]: the flange rises 0.3 m and comes back down in 6 s
//!   ([`lift_profile`]) with its orientation fixed; joint motion by
//!   resolved rate with a Newton differential-kinematics correction at every
//!   sample; torques from the generated inverse dynamics.
//! * [`fig5()`]: the paper's constant torques on top of gravity compensation
//!   with viscous damping [`DAMPING`], and the gravity-free undamped case;
//!   fixed-step RK4 with the work and the dissipated energy integrated as
//!   extra states, so the energy balance is exact to integration accuracy.
//! * [`run`] runs all three, writes the files and returns the [`Report`]
//!   whose [`summary`](Report::summary) `kanegen paper` prints.

mod fig2;
mod fig3;
mod fig5;
mod report;

pub use fig2::{fig2, Fig2, DRINKING_VELOCITIES_DEG};
pub use fig3::{fig3, lift_profile, limit_line_fits, Fig3, LIFT_HEIGHT, LIMIT_LINE_FACTOR};
pub use fig5::{
    fig5, fig5_figure, EnergyBalance, Fig5, Fig5Case, DAMPING, ENVELOPE_WINDOW, FREE_SUBSTEPS, PAPER_TORQUES,
    WRIST_SYMLOG_DECADE,
};
pub use report::{run, Report};

use crate::error::Error;
use crate::linalg::V6;
use kanegen_codegen::{Config, MultiBody, Robot};

/// Degrees to radians.
pub const DEG: f64 = std::f64::consts::PI / 180.0;
/// Sample rate of every experiment (Hz).
pub const RATE: f64 = 1000.0;
/// Duration of every experiment (s).
pub const DURATION: f64 = 6.0;
/// Number of samples, both ends included.
pub const SAMPLES: usize = 6001;

/// The start pose of Figs. 2, 3 and 5 (degrees): the hand 0.77 m in front of
/// the base (+x, where the seated patient is) and 0.25 m above the mounting
/// surface, the elbow up and the wrist 21° away from its singularity
/// (q5 = ±180°) so that the 138° turn of joint 5 in Fig. 2 ends 21° from the
/// other one (q5 = 0). See `docs/paper.md`.
pub const START_POSE_DEG: [f64; 6] = [0.0, -120.0, -90.0, -180.0, -159.0, 0.0];

/// The start pose in radians.
pub fn start_pose() -> V6 {
    START_POSE_DEG.map(|d| d * DEG)
}

/// Sample `k`'s time (s).
pub fn time(k: usize) -> f64 {
    k as f64 / RATE
}

/// The UR10's multibody model.
pub fn model() -> Result<MultiBody, Error> {
    Ok(Config::new(Robot::ur10()).multibody()?)
}
