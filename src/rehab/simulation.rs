//! The closed loop: the UR10 with the patient's arm on its flange under the
//! impedance controller, RK4 at 1 kHz ([`simulate`]).

use super::impedance::{self, Reference, TRANSLATIONAL_STIFFNESS};
use super::{start_pose, task_space_terms, Case, RehabError, Settings, DRINKING_VELOCITIES_DEG, DURATION};
use super::{PASSIVE_BOUND_FACTOR, PATIENT_ARM_MASS, PREFERRED_OFFSET, RATE, SETTLE_TIME};
use crate::integrate::rk4_step;
use crate::linalg::{self, V6};
use crate::paper::DEG;
use kanegen_codegen::{algo, MultiBody};
use ur10_generated as ur10;

/// The patient's arm as a payload: a point mass at the flange origin.
const PAYLOAD: [f64; 10] = [PATIENT_ARM_MASS, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];

/// `x = [q (rad); q̇ (rad/s); W_c; W_p; D_f (J)]`.
type State = [f64; 15];

/// One case's record at the 1 kHz ticks.
#[derive(Clone, Debug)]
pub struct Run {
    /// The patient.
    pub case: Case,
    /// Tick times (s).
    pub t: Vec<f64>,
    /// Joint positions (rad).
    pub q: Vec<V6>,
    /// Joint velocities (rad/s).
    pub qd: Vec<V6>,
    /// The controller's torques, held from this tick to the next (N·m).
    pub tau: Vec<V6>,
    /// Flange position (m).
    pub p: Vec<[f64; 3]>,
    /// The robot's reference position (m).
    pub p_d: Vec<[f64; 3]>,
    /// The patient's preferred position (m).
    pub p_pref: Vec<[f64; 3]>,
    /// Pose error `[p − p_d; δφ]` (m, rad).
    pub error: Vec<V6>,
    /// The interaction force on the flange (N): the patient's force plus
    /// the arm's weight and inertia `m (g − a)`.
    pub force: Vec<[f64; 3]>,
    /// The controller's work `∫ τᵀ q̇ dt` since t = 0 (J).
    pub work_controller: Vec<f64>,
    /// The patient's work `∫ F_p · v dt` (spring-damper or constant force;
    /// the arm's weight and inertia are in the stored energy) (J).
    pub work_patient: Vec<f64>,
    /// Joint friction loss `∫ q̇ᵀ τ_f dt` (J).
    pub friction: Vec<f64>,
    /// Kinetic energy of robot and arm, ½ q̇ᵀ M_payload q̇ (J).
    pub kinetic: Vec<f64>,
    /// Potential energy of robot and arm (J, up to a constant).
    pub potential: Vec<f64>,
}

/// The reference at time `t` (s): the drinking motion's flange pose,
/// twist and acceleration, and `q_d` (rad).
pub fn reference(t: f64) -> (Reference, V6) {
    let (q0, w) = (start_pose(), DRINKING_VELOCITIES_DEG.map(|d| d * DEG));
    let qd: V6 = std::array::from_fn(|i| q0[i] + w[i] * t);
    let r = Reference {
        pose: ur10::forward_kinematics(&qd),
        twist: linalg::mul(&ur10::jacobian(&qd), &w),
        acceleration: ur10::jacobian_dot_qd(&qd, &w),
    };
    (r, qd)
}

fn position(m: &[[f64; 4]; 4]) -> [f64; 3] {
    [m[0][3], m[1][3], m[2][3]]
}

/// The plant at `x` with the held torque `tau`: the patient's force F_p
/// (N), the flange velocity (m/s), q̈ (rad/s²) and the friction torque τ_f
/// (N·m; `bias − C q̇ − g` of the robot alone).
struct Plant {
    force: [f64; 3],
    v: [f64; 3],
    qdd: V6,
    friction: V6,
    jac: [[f64; 6]; 6],
}

fn plant(case: Case, x: &State, t: f64, tau: &V6) -> Plant {
    let q: V6 = std::array::from_fn(|i| x[i]);
    let qd: V6 = std::array::from_fn(|i| x[6 + i]);
    let (r, _) = reference(t);
    let jac = ur10::jacobian(&q);
    let twist = linalg::mul(&jac, &qd);
    let p = position(&ur10::forward_kinematics(&q));
    let v = [twist[0], twist[1], twist[2]];
    let p_pref: [f64; 3] = std::array::from_fn(|i| r.pose[i][3] + PREFERRED_OFFSET[i]);
    let v_pref = [r.twist[0], r.twist[1], r.twist[2]];
    let force = case.patient_force(&p, &v, &p_pref, &v_pref);
    let total: V6 = std::array::from_fn(|j| tau[j] + (0..3).map(|i| jac[i][j] * force[i]).sum::<f64>());
    let qdd = ur10::forward_dynamics_with_payload(&q, &qd, &total, &PAYLOAD);
    let (b, g, cqd) = (ur10::bias(&q, &qd), ur10::gravity(&q), linalg::mul(&ur10::coriolis_matrix(&q, &qd), &qd));
    let friction = std::array::from_fn(|i| b[i] - cqd[i] - g[i]);
    Plant { force, v, qdd, friction, jac }
}

/// `ẋ = [q̇; q̈; τᵀ q̇; F_p · v; q̇ᵀ τ_f]`.
fn rate(case: Case, x: &State, t: f64, tau: &V6) -> Result<State, RehabError> {
    let s = plant(case, x, t, tau);
    if !s.qdd.iter().all(|v| v.is_finite()) {
        return Err(RehabError::Singular { case: case.name(), what: "the forward dynamics", t });
    }
    let qd: V6 = std::array::from_fn(|i| x[6 + i]);
    let mut d = [0.0; 15];
    d[..6].copy_from_slice(&qd);
    d[6..12].copy_from_slice(&s.qdd);
    d[12] = linalg::dot(tau, &qd);
    d[13] = (0..3).map(|i| s.force[i] * s.v[i]).sum();
    d[14] = linalg::dot(&s.friction, &qd);
    Ok(d)
}

/// Simulates one patient over `settings.duration` at 1 kHz: the robot
/// starts on the path, moving with it (`q = q₀`, `q̇ = ω`), and the arm's
/// weight and the patient's force act from t = 0. At each tick the
/// controller ([`impedance::control`]) computes τ from the measured state;
/// τ is held over the following 1 ms RK4 step ([`rk4_step`]), whose stages
/// evaluate the patient and the generated `forward_dynamics_with_payload`.
/// The potential energy is the recursive reference's
/// (`algo::potential_energy`) plus `−m g · p` for the arm.
pub fn simulate(mb: &MultiBody, case: Case, settings: &Settings) -> Result<Run, RehabError> {
    let duration = settings.duration;
    if !(duration > 0.0 && duration <= DURATION) {
        return Err(RehabError::Duration { duration });
    }
    let steps = (duration * RATE).round() as usize;
    let h = 1.0 / RATE;
    let gravity = mb.gravity;
    let mut x: State = [0.0; 15];
    x[..6].copy_from_slice(&start_pose());
    x[6..12].copy_from_slice(&DRINKING_VELOCITIES_DEG.map(|d| d * DEG));
    let mut run = Run {
        case,
        t: vec![],
        q: vec![],
        qd: vec![],
        tau: vec![],
        p: vec![],
        p_d: vec![],
        p_pref: vec![],
        error: vec![],
        force: vec![],
        work_controller: vec![],
        work_patient: vec![],
        friction: vec![],
        kinetic: vec![],
        potential: vec![],
    };
    for k in 0..=steps {
        let t = k as f64 / RATE;
        let q: V6 = std::array::from_fn(|i| x[i]);
        let qd: V6 = std::array::from_fn(|i| x[6 + i]);
        let singular = |what| RehabError::Singular { case: case.name(), what, t };
        let (r, _) = reference(t);
        let pose = ur10::forward_kinematics(&q);
        let tau =
            impedance::control(&task_space_terms(&q, &qd), &pose, &qd, &r).ok_or(singular("the task-space inertia"))?;
        // The interaction force at the tick: F_p + m (g − a), a = J_v q̈ + (J̇ q̇)_v.
        let s = plant(case, &x, t, &tau);
        let jdqd = ur10::jacobian_dot_qd(&q, &qd);
        let a: [f64; 3] = std::array::from_fn(|i| linalg::dot(&s.jac[i], &s.qdd) + jdqd[i]);
        let p = position(&pose);
        run.force.push(std::array::from_fn(|i| s.force[i] + PATIENT_ARM_MASS * (gravity[i] - a[i])));
        let m = ur10::mass_matrix_with_payload(&q, &PAYLOAD);
        run.kinetic.push(0.5 * linalg::dot(&qd, &linalg::mul(&m, &qd)));
        let arm: f64 = (0..3).map(|i| -PATIENT_ARM_MASS * gravity[i] * p[i]).sum();
        run.potential.push(algo::potential_energy(mb, &q[..]) + arm);
        run.t.push(t);
        run.q.push(q);
        run.qd.push(qd);
        run.tau.push(tau);
        run.p.push(p);
        run.p_d.push(position(&r.pose));
        run.p_pref.push(std::array::from_fn(|i| r.pose[i][3] + PREFERRED_OFFSET[i]));
        run.error.push(impedance::pose_error(&pose, &r.pose));
        run.work_controller.push(x[12]);
        run.work_patient.push(x[13]);
        run.friction.push(x[14]);
        if k < steps {
            x = rk4_step(|x, ts| rate(case, x, ts, &tau), &x, t, h)?;
        }
    }
    Ok(run)
}

/// The energy account over a run: the work put in against the energy
/// stored and lost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyAccount {
    /// The largest |W_c + W_p − (ΔT + ΔV + D_f)| over the ticks (J).
    pub residual: f64,
    /// The largest |W_c| + |W_p| over the ticks (J): the work scale.
    pub work: f64,
}

impl EnergyAccount {
    /// The residual relative to the work scale.
    pub fn relative(&self) -> f64 {
        self.residual / self.work
    }
}

fn norm3(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

impl Run {
    /// `W_c + W_p − (ΔT + ΔV + D_f)` at tick `k` (J).
    pub fn imbalance(&self, k: usize) -> f64 {
        let stored = self.kinetic[k] - self.kinetic[0] + self.potential[k] - self.potential[0];
        self.work_controller[k] + self.work_patient[k] - stored - self.friction[k]
    }

    /// The energy account over the run.
    pub fn energy(&self) -> EnergyAccount {
        let n = self.t.len();
        let residual = (0..n).map(|k| self.imbalance(k).abs()).fold(0.0, f64::max);
        let work = (0..n).map(|k| self.work_controller[k].abs() + self.work_patient[k].abs()).fold(0.0, f64::max);
        EnergyAccount { residual, work }
    }

    /// |p − p_d| at tick `k` (m).
    pub fn tracking_error(&self, k: usize) -> f64 {
        norm3(&[self.error[k][0], self.error[k][1], self.error[k][2]])
    }

    /// |δφ| at tick `k` (rad).
    pub fn orientation_error(&self, k: usize) -> f64 {
        norm3(&[self.error[k][3], self.error[k][4], self.error[k][5]])
    }

    /// The error the stiffness gives for the interaction force at tick
    /// `k`: |F| / K_t (m).
    pub fn expected_error(&self, k: usize) -> f64 {
        norm3(&self.force[k]) / TRANSLATIONAL_STIFFNESS
    }

    /// The largest |p − p_d| (m) and the largest |δφ| (rad).
    pub fn max_errors(&self) -> (f64, f64) {
        let n = self.t.len();
        let e = (0..n).map(|k| self.tracking_error(k)).fold(0.0, f64::max);
        (e, (0..n).map(|k| self.orientation_error(k)).fold(0.0, f64::max))
    }

    /// The largest |F| (N).
    pub fn peak_force(&self) -> f64 {
        self.force.iter().map(norm3).fold(0.0, f64::max)
    }

    /// The passive case's bound on |p − p_d| (m):
    /// [`PASSIVE_BOUND_FACTOR`] × max |F| / K_t. A critically damped
    /// mode driven by a force |F| ≤ F_max from rest does not overshoot
    /// F_max / k (its impulse response is positive, of integral 1/k); the
    /// factor allows for Λ(q) changing along the path and the coupling
    /// between the translational and rotational modes.
    pub fn passive_bound(&self) -> f64 {
        PASSIVE_BOUND_FACTOR * self.peak_force() / TRANSLATIONAL_STIFFNESS
    }

    /// After [`SETTLE_TIME`]: the largest |(p − p_d) − F / K_t| / (|F| / K_t),
    /// how far the deflection is from the stiffness' quasi-static K⁻¹ F.
    pub fn yield_deviation(&self) -> f64 {
        (0..self.t.len())
            .filter(|k| self.t[*k] >= SETTLE_TIME)
            .map(|k| {
                let f = &self.force[k];
                let d: [f64; 3] = std::array::from_fn(|i| self.error[k][i] - f[i] / TRANSLATIONAL_STIFFNESS);
                norm3(&d) / (norm3(f) / TRANSLATIONAL_STIFFNESS)
            })
            .fold(0.0, f64::max)
    }

    /// Peak |τ| of each joint (N·m).
    pub fn peak_torques(&self) -> V6 {
        linalg::peak_abs(&self.tau)
    }
}
