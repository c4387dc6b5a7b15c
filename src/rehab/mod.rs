//! `kanegen rehab`: the paper's drinking motion done *with* a patient, the
//! UR10 under Cartesian impedance control (issue 22; `docs/rehab.md`).
//!
//! * **Path.** The reference is the flange pose along the paper's drinking
//!   motion ([`crate::paper::fig2()`]): `q_d(t) = q₀ + ω t` from
//!   [`start_pose`] with ω = [`DRINKING_VELOCITIES_DEG`], through the
//!   generated forward kinematics; its twist `J(q_d) ω` and acceleration
//!   `J̇(q_d, ω) ω` are exact. The controller sees only this Cartesian
//!   reference, never `q_d`.
//! * **Controller** ([`impedance`]): `τ = Jᵀ (Λ ẍ_d + bias − K e − D ė)`
//!   at 1 kHz (zero-order hold between ticks), K from
//!   [`TRANSLATIONAL_STIFFNESS`] and [`ROTATIONAL_STIFFNESS`], D from the
//!   double diagonalisation of (Λ, K) with ζ = [`DAMPING_RATIO`]. Λ, bias
//!   and J come from [`task_space_terms`] only.
//! * **Patient** ([`Case`]): an arm of [`PATIENT_ARM_MASS`] on the flange,
//!   plus a spring-damper towards the patient's preferred path (the
//!   robot's, shifted by [`PREFERRED_OFFSET`]), or nothing more (passive),
//!   or a constant force [`RESISTING_FORCE`] (resisting).
//! * **Plant** ([`simulation`]): the generated `*_with_payload` dynamics
//!   with the arm as a point mass at the flange, RK4 at 1 kHz; the
//!   controller's and the patient's work and the friction loss are extra
//!   RK4 states, so the energy balance closes to integration accuracy.

mod figure;
pub mod impedance;
mod report;
pub mod simulation;

pub use impedance::{DAMPING_RATIO, ROTATIONAL_STIFFNESS, TRANSLATIONAL_STIFFNESS};
pub use report::{csv_name, run, Report, FIGURE_STEM, SUMMARY_FILE};
pub use simulation::{simulate, EnergyAccount, Run};
// The generated task-space terms (Λ, bias, J̄, the projector, J) of the UR10.
pub use crate::ur10::{task_space_terms, TaskSpaceTerms};

pub use crate::paper::{start_pose, DRINKING_VELOCITIES_DEG};

/// Control and integration rate (Hz): one controller tick and one RK4 step
/// per 1 ms.
pub const RATE: f64 = 1000.0;
/// Duration of the whole drinking motion (s), as in the paper.
pub const DURATION: f64 = 6.0;

/// The patient's forearm and hand on the flange (kg), a point mass at the
/// flange origin.
pub const PATIENT_ARM_MASS: f64 = 2.0;
/// The patient's stiffness towards the preferred path (N/m), nominal case.
pub const PATIENT_STIFFNESS: f64 = 150.0;
/// The patient's damping relative to the preferred path (N·s/m), nominal case.
pub const PATIENT_DAMPING: f64 = 15.0;
/// The patient's preferred path is the robot's shifted by this (m, base
/// axes): 4 cm along +x, towards the seated patient.
pub const PREFERRED_OFFSET: [f64; 3] = [0.04, 0.0, 0.0];
/// The resisting patient's constant force on the flange (N, base axes):
/// 15 N down, against the lift.
pub const RESISTING_FORCE: [f64; 3] = [0.0, 0.0, -15.0];

/// After this time (s) the start transient (the arm's weight and the
/// patient's pull applied at t = 0) has settled: the deflection is compared
/// with K⁻¹ F from then on.
pub const SETTLE_TIME: f64 = 1.0;
/// The passive patient's bound: |p − p_d| ≤ this × max |F| / K_t (see
/// [`Run::passive_bound`]).
pub const PASSIVE_BOUND_FACTOR: f64 = 1.1;
/// The resisting case's deflection must be K⁻¹ F within this (relative).
pub const YIELD_TOLERANCE: f64 = 0.10;

/// The three patients.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// The arm's mass plus a spring-damper towards the preferred path.
    Nominal,
    /// The arm's mass only.
    Passive,
    /// The arm's mass plus [`RESISTING_FORCE`].
    Resisting,
}

impl Case {
    /// All three, in the order of the outputs.
    pub const ALL: [Case; 3] = [Case::Nominal, Case::Passive, Case::Resisting];

    /// The file-name and legend name.
    pub fn name(self) -> &'static str {
        match self {
            Case::Nominal => "nominal",
            Case::Passive => "passive",
            Case::Resisting => "resisting",
        }
    }

    /// The patient's force on the flange besides the arm's weight and
    /// inertia (N), at flange position `p` and velocity `v` with the
    /// preferred position `p_pref` and velocity `v_pref` (m, m/s).
    pub fn patient_force(self, p: &[f64; 3], v: &[f64; 3], p_pref: &[f64; 3], v_pref: &[f64; 3]) -> [f64; 3] {
        match self {
            Case::Nominal => {
                std::array::from_fn(|i| PATIENT_STIFFNESS * (p_pref[i] - p[i]) + PATIENT_DAMPING * (v_pref[i] - v[i]))
            }
            Case::Passive => [0.0; 3],
            Case::Resisting => RESISTING_FORCE,
        }
    }
}

/// What to simulate: the motion's length (s; the command runs [`DURATION`],
/// tests may run a slice).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Simulated time (s), > 0 and at most [`DURATION`].
    pub duration: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { duration: DURATION }
    }
}

/// Why the experiment failed.
#[derive(Debug, thiserror::Error)]
pub enum RehabError {
    /// A duration outside (0, 6] s.
    #[error("rehab: duration {duration} s is outside (0, {DURATION}] s")]
    Duration {
        /// The duration asked for (s).
        duration: f64,
    },
    /// Λ or the forward dynamics lost meaning (a singular pose, or the
    /// state diverged).
    #[error("rehab ({case}): {what} is singular or not finite at t = {t} s")]
    Singular {
        /// The case.
        case: &'static str,
        /// Which quantity.
        what: &'static str,
        /// When (s).
        t: f64,
    },
}
