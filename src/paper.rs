//! The paper's three experiments (its Figs. 2, 3 and 5), computed with the
//! generated UR10 functions of [`ur10_generated`] and checked along the way
//! against the recursive reference of [`kanegen_codegen::algo`].
//!
//! * [`fig2`]: constant joint velocities 2, 3, 3, 7, 23, 4 °/s for 6 s from
//!   [`START_POSE_DEG`]; flange path at 1 kHz.
//! * [`fig3`]: the flange rises 0.3 m and comes back down in 6 s
//!   ([`lift_profile`]) with its orientation fixed; joint motion by
//!   resolved rate with a Newton differential-kinematics correction at every
//!   sample; torques from the generated inverse dynamics.
//! * [`fig5`]: the paper's constant torques on top of gravity compensation
//!   with viscous damping [`DAMPING`], and the gravity-free undamped case;
//!   fixed-step RK4 with the work and the dissipated energy integrated as
//!   extra states, so the energy balance is exact to integration accuracy.

use crate::csv;
use crate::error::Error;
use crate::linalg::{self, flatten, max_abs_diff, Lu, V6};
use crate::plot::{self, Figure, Legend, Panel, Series, Style};
use kanegen_codegen::{algo, MultiBody, Robot};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use ur10_generated as ur10;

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

/// The drinking task's joint velocities (°/s), Table I's "θ" column.
pub const DRINKING_VELOCITIES_DEG: [f64; 6] = [2.0, 3.0, 3.0, 7.0, 23.0, 4.0];

/// Fig. 3's lift height (m).
pub const LIFT_HEIGHT: f64 = 0.3;

/// The paper's constant joint torques for Fig. 5 (N·m).
pub const PAPER_TORQUES: [f64; 6] = [20.0, 20.0, 15.0, 10.0, 5.0, 5.0];

/// Fig. 5's viscous joint damping B (N·m·s/rad, diagonal). Joints 1–3 get
/// twice their torque, so they settle at 0.5 rad/s (29 °/s); the wrists
/// get the largest damping whose time constant `M_ii / B_ii` (about 3.4,
/// 4.9 and 3.5 ms for wrists 3, 2 and 1) RK4 at 1 kHz still resolves, so
/// they settle at 1, 5 and 50 rad/s: the paper's 5 N·m is far more than a
/// wrist with a 0.00034 kg·m² axial inertia needs.
pub const DAMPING: [f64; 6] = [40.0, 40.0, 30.0, 10.0, 1.0, 0.1];

/// RK4 steps per 1 ms sample in the gravity-free undamped run (see
/// [`fig5`]): 200, i.e. a 5 µs step.
pub const FREE_SUBSTEPS: usize = 200;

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
    Robot::ur10().multibody().map_err(|e| Error::Model(e.into()))
}

// ---------------------------------------------------------------- Fig. 2

/// Fig. 2's result.
#[derive(Clone, Debug)]
pub struct Fig2 {
    /// Sample times (s).
    pub t: Vec<f64>,
    /// Joint positions (rad).
    pub q: Vec<V6>,
    /// Flange position in the base frame (m).
    pub p: Vec<[f64; 3]>,
    /// `max |T_generated − T_reference|` over all samples and entries.
    pub fk_deviation: f64,
    /// Smallest |det J| along the path (0 at a singularity; 0.24 at UR's home pose).
    pub min_abs_det: f64,
}

/// Fig. 2: constant joint velocities from the start pose.
pub fn fig2(mb: &MultiBody) -> Fig2 {
    let q0 = start_pose();
    let w = DRINKING_VELOCITIES_DEG.map(|d| d * DEG);
    let mut out = Fig2 { t: vec![], q: vec![], p: vec![], fk_deviation: 0.0, min_abs_det: f64::INFINITY };
    for k in 0..SAMPLES {
        let t = time(k);
        let q: V6 = std::array::from_fn(|i| q0[i] + w[i] * t);
        let tf = ur10::forward_kinematics(&q);
        let r = algo::forward_kinematics(mb, &q[..]);
        out.fk_deviation = out.fk_deviation.max(max_abs_diff(&flatten(&tf), &flatten(&r)));
        out.min_abs_det = out.min_abs_det.min(linalg::det(&ur10::jacobian(&q)).abs());
        out.t.push(t);
        out.q.push(q);
        out.p.push([tf[0][3], tf[1][3], tf[2][3]]);
    }
    out
}

impl Fig2 {
    /// `t,q1..q6,x,y,z`.
    pub fn csv(&self) -> String {
        let mut cols = vec!["t".to_string()];
        cols.extend(csv::numbered("q", 6));
        cols.extend(["x", "y", "z"].map(String::from));
        let rows: Vec<Vec<f64>> =
            (0..self.t.len()).map(|k| std::iter::once(self.t[k]).chain(self.q[k]).chain(self.p[k]).collect()).collect();
        csv::format(&cols, &rows)
    }

    /// Length of the flange path (m).
    pub fn path_length(&self) -> f64 {
        self.p.windows(2).map(|w| (0..3).map(|i| (w[1][i] - w[0][i]).powi(2)).sum::<f64>().sqrt()).sum()
    }

    /// The picture: three projections and x, y, z against time.
    pub fn figure(&self) -> Figure {
        let proj = |a: usize, b: usize, title: &str, xl: &str, yl: &str| {
            let pts = self.p.iter().map(|p| (p[a], p[b])).collect::<Vec<_>>();
            let start = pts[0];
            Panel {
                title: title.into(),
                x_label: xl.into(),
                y_label: yl.into(),
                series: vec![Series::line("flange path", pts, 0), Series::marker("start (t = 0)", start, 3)],
                equal_aspect: true,
                legend: Legend::UpperRight,
            }
        };
        let axis = ["x", "y", "z"];
        let time_series = (0..3)
            .map(|i| Series::line(axis[i], self.t.iter().zip(&self.p).map(|(t, p)| (*t, p[i])).collect(), i))
            .collect();
        Figure {
            title: "Fig. 2: flange path of the drinking task (joint rates 2, 3, 3, 7, 23, 4 °/s, 6 s)".into(),
            rows: 2,
            cols: 2,
            panels: vec![
                proj(0, 1, "top view (x–y)", "x (m)", "y (m)"),
                proj(0, 2, "side view (x–z)", "x (m)", "z (m)"),
                proj(1, 2, "front view (y–z)", "y (m)", "z (m)"),
                Panel {
                    title: "flange position against time".into(),
                    x_label: "t (s)".into(),
                    y_label: "position (m)".into(),
                    series: time_series,
                    equal_aspect: false,
                    legend: Legend::MiddleRight,
                },
            ],
            size: (1400, 1050),
        }
    }
}

// ---------------------------------------------------------------- Fig. 3

/// The lift's time law: height fraction `s(t)` and its first two time
/// derivatives. Minimum jerk up over 0–3 s, `s = 10u³ − 15u⁴ + 6u⁵` with
/// `u = t/3`, and the mirror image down over 3–6 s; zero velocity and
/// acceleration at 0, 3 and 6 s, so the motion is C² (the jerk flips sign
/// at the top).
pub fn lift_profile(t: f64) -> (f64, f64, f64) {
    let half = DURATION / 2.0;
    let (u, sign) = if t <= half { (t / half, 1.0) } else { ((DURATION - t) / half, -1.0) };
    let u = u.clamp(0.0, 1.0);
    let s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    let ds = 30.0 * u * u * (1.0 - u) * (1.0 - u) / half;
    let dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (half * half);
    (s, sign * ds, dds)
}

/// Fig. 3's result.
#[derive(Clone, Debug)]
pub struct Fig3 {
    /// Sample times (s).
    pub t: Vec<f64>,
    /// Joint positions (rad).
    pub q: Vec<V6>,
    /// Joint velocities (rad/s).
    pub qd: Vec<V6>,
    /// Joint accelerations (rad/s²).
    pub qdd: Vec<V6>,
    /// Joint torques from the generated inverse dynamics (N·m).
    pub tau: Vec<V6>,
    /// Flange height above its start (m), from the forward kinematics of `q`.
    pub lift: Vec<f64>,
    /// Largest flange position error |p_desired − p(q)| (m).
    pub position_error: f64,
    /// Largest orientation error |½ Σ rᵢ × r_dᵢ| (rad, the sine of the angle).
    pub orientation_error: f64,
    /// Largest twist error |J q̇ − [ṗ_desired; 0]|∞ (m/s, rad/s).
    pub velocity_error: f64,
    /// Most Newton iterations needed at one sample.
    pub newton_iterations: usize,
    /// Smallest |det J| along the motion.
    pub min_abs_det: f64,
    /// Largest |T_generated − T_reference| (forward kinematics).
    pub fk_deviation: f64,
    /// Largest |J_generated − J_reference|.
    pub jacobian_deviation: f64,
    /// Largest |τ_generated − τ_rnea| (N·m).
    pub torque_deviation: f64,
}

/// The orientation error `½ Σ rᵢ × r_dᵢ` between the rotations of `t` and
/// `td` (columns `rᵢ`); for small errors it is the rotation vector taking
/// `t`'s orientation to `td`'s.
fn orientation_error(t: &[[f64; 4]; 4], td: &[[f64; 4]; 4]) -> [f64; 3] {
    let mut e = [0.0; 3];
    for c in 0..3 {
        let r = [t[0][c], t[1][c], t[2][c]];
        let d = [td[0][c], td[1][c], td[2][c]];
        e[0] += 0.5 * (r[1] * d[2] - r[2] * d[1]);
        e[1] += 0.5 * (r[2] * d[0] - r[0] * d[2]);
        e[2] += 0.5 * (r[0] * d[1] - r[1] * d[0]);
    }
    e
}

/// `J̇(q, q̇) q̇` by a central finite difference of the generated Jacobian
/// along `q̇`: `(J(q + εq̇) − J(q − εq̇)) q̇ / 2ε` with `ε|q̇|∞ = 1e-5` rad
/// (truncation and rounding errors both about 1e-10 relative).
pub fn jdot_qd(q: &V6, qd: &V6) -> V6 {
    let n = linalg::max_abs(qd);
    if n == 0.0 {
        return [0.0; 6];
    }
    let eps = 1e-5 / n;
    let qp: V6 = std::array::from_fn(|i| q[i] + eps * qd[i]);
    let qm: V6 = std::array::from_fn(|i| q[i] - eps * qd[i]);
    let (jp, jm) = (ur10::jacobian(&qp), ur10::jacobian(&qm));
    let (vp, vm) = (linalg::mul(&jp, qd), linalg::mul(&jm, qd));
    std::array::from_fn(|i| (vp[i] - vm[i]) / (2.0 * eps))
}

/// Fig. 3: the vertical lift from the start pose.
pub fn fig3(mb: &MultiBody) -> Result<Fig3, Error> {
    let q0 = start_pose();
    let t0 = ur10::forward_kinematics(&q0);
    let p0 = [t0[0][3], t0[1][3], t0[2][3]];
    let mut out = Fig3 {
        t: vec![],
        q: vec![],
        qd: vec![],
        qdd: vec![],
        tau: vec![],
        lift: vec![],
        position_error: 0.0,
        orientation_error: 0.0,
        velocity_error: 0.0,
        newton_iterations: 0,
        min_abs_det: f64::INFINITY,
        fk_deviation: 0.0,
        jacobian_deviation: 0.0,
        torque_deviation: 0.0,
    };
    let h = 1.0 / RATE;
    let mut q = q0;
    for k in 0..SAMPLES {
        let t = time(k);
        let (s, ds, dds) = lift_profile(t);
        let pd = [p0[0], p0[1], p0[2] + LIFT_HEIGHT * s];
        let mut td = t0;
        td[2][3] = pd[2];
        // Resolved-rate prediction from the previous sample ...
        if k > 0 {
            let (qd, qdd) = (out.qd[k - 1], out.qdd[k - 1]);
            q = std::array::from_fn(|i| q[i] + qd[i] * h + 0.5 * qdd[i] * h * h);
        }
        // ... corrected by Newton's method on the pose error.
        let mut iterations = 0;
        loop {
            let tf = ur10::forward_kinematics(&q);
            let eo = orientation_error(&tf, &td);
            let e = [pd[0] - tf[0][3], pd[1] - tf[1][3], pd[2] - tf[2][3], eo[0], eo[1], eo[2]];
            let residual = linalg::max_abs(&e);
            if residual < 1e-15 || iterations == 8 {
                if residual > 1e-12 {
                    return Err(Error::NoConvergence { t, residual });
                }
                break;
            }
            let dq = linalg::solve(&ur10::jacobian(&q), &e).ok_or(Error::Singular { what: "the Jacobian", t })?;
            q = std::array::from_fn(|i| q[i] + dq[i]);
            iterations += 1;
            if linalg::max_abs(&dq) < 1e-15 {
                break;
            }
        }
        out.newton_iterations = out.newton_iterations.max(iterations);
        let j = ur10::jacobian(&q);
        let lu = Lu::new(&j);
        out.min_abs_det = out.min_abs_det.min(lu.det().abs());
        let xd = [0.0, 0.0, LIFT_HEIGHT * ds, 0.0, 0.0, 0.0];
        let qd = lu.solve(&xd).ok_or(Error::Singular { what: "the Jacobian", t })?;
        let bias = jdot_qd(&q, &qd);
        let rhs: V6 = std::array::from_fn(|i| if i == 2 { LIFT_HEIGHT * dds } else { 0.0 } - bias[i]);
        let qdd = lu.solve(&rhs).ok_or(Error::Singular { what: "the Jacobian", t })?;
        let tau = ur10::torques(&q, &qd, &qdd);

        // Tracking errors of the final sample.
        let tf = ur10::forward_kinematics(&q);
        let pe = [pd[0] - tf[0][3], pd[1] - tf[1][3], pd[2] - tf[2][3]];
        out.position_error = out.position_error.max(linalg::norm(&pe));
        out.orientation_error = out.orientation_error.max(linalg::norm(&orientation_error(&tf, &td)));
        out.velocity_error = out.velocity_error.max(max_abs_diff(&linalg::mul(&j, &qd), &xd));
        // Generated against the recursive reference.
        out.fk_deviation =
            out.fk_deviation.max(max_abs_diff(&flatten(&tf), &flatten(&algo::forward_kinematics(mb, &q[..]))));
        let jr = algo::jacobian(mb, &q[..]);
        for (row, rrow) in j.iter().zip(&jr) {
            out.jacobian_deviation = out.jacobian_deviation.max(max_abs_diff(row, rrow));
        }
        out.torque_deviation = out.torque_deviation.max(max_abs_diff(&tau, &algo::rnea(mb, &q[..], &qd[..], &qdd[..])));

        out.t.push(t);
        out.q.push(q);
        out.qd.push(qd);
        out.qdd.push(qdd);
        out.tau.push(tau);
        out.lift.push(tf[2][3] - p0[2]);
    }
    Ok(out)
}

impl Fig3 {
    /// `t,q1..q6,qd1..qd6,qdd1..qdd6,tau1..tau6`.
    pub fn csv(&self) -> String {
        let mut cols = vec!["t".to_string()];
        for p in ["q", "qd", "qdd", "tau"] {
            cols.extend(csv::numbered(p, 6));
        }
        let rows: Vec<Vec<f64>> = (0..self.t.len())
            .map(|k| {
                std::iter::once(self.t[k])
                    .chain(self.q[k])
                    .chain(self.qd[k])
                    .chain(self.qdd[k])
                    .chain(self.tau[k])
                    .collect()
            })
            .collect();
        csv::format(&cols, &rows)
    }

    /// Peak |τ| of each joint (N·m).
    pub fn peak_torques(&self) -> V6 {
        linalg::peak_abs(&self.tau)
    }

    /// The picture: joints 1–3 and 4–6 with the torque limits (left), and
    /// the change from the start's static torque, to show the dynamic part
    /// the limits' scale hides (right).
    pub fn figure(&self) -> Figure {
        let label = |i: usize| format!("joint {} ({})", i + 1, ur10::JOINT_NAMES[i]);
        let with_limits = |joints: std::ops::Range<usize>, title: &str| {
            let mut series: Vec<Series> = joints
                .clone()
                .map(|i| Series::line(label(i), self.t.iter().zip(&self.tau).map(|(t, tau)| (*t, tau[i])).collect(), i))
                .collect();
            let mut seen = Vec::new();
            for i in joints {
                let lim = ur10::TORQUE_LIMITS[i];
                let legend = !seen.contains(&lim);
                seen.push(lim);
                let text = format!("±{lim} N·m limit");
                series.push(Series::hline(text.clone(), lim, 0.0, DURATION, 7, legend));
                series.push(Series::hline(text, -lim, 0.0, DURATION, 7, false));
            }
            Panel {
                title: title.into(),
                x_label: "t (s)".into(),
                y_label: "joint torque τ (N·m)".into(),
                series,
                equal_aspect: false,
                legend: Legend::LowerRight,
            }
        };
        let change = |joints: std::ops::Range<usize>, title: &str| Panel {
            title: title.into(),
            x_label: "t (s)".into(),
            y_label: "τ(t) − τ(0) (N·m)".into(),
            series: joints
                .map(|i| {
                    let pts = self.t.iter().zip(&self.tau).map(|(t, tau)| (*t, tau[i] - self.tau[0][i])).collect();
                    Series::line(label(i), pts, i)
                })
                .collect(),
            equal_aspect: false,
            legend: Legend::UpperRight,
        };
        Figure {
            title: format!(
                "Fig. 3: torques to lift the hand {LIFT_HEIGHT} m and lower it again in {DURATION} s (orientation fixed)"
            ),
            rows: 2,
            cols: 2,
            panels: vec![
                with_limits(0..3, "(A) joints 1–3"),
                change(0..3, "(A′) joints 1–3: change from t = 0"),
                with_limits(3..6, "(B) joints 4–6"),
                change(3..6, "(B′) joints 4–6: change from t = 0"),
            ],
            size: (1500, 1050),
        }
    }
}

// ---------------------------------------------------------------- Fig. 5

/// Which Fig. 5 run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fig5Case {
    /// `τ = τ_paper + g(q) − B q̇` under gravity.
    Damped,
    /// `τ = τ_paper`, no gravity, no damping.
    Free,
}

/// One Fig. 5 run.
#[derive(Clone, Debug)]
pub struct Fig5 {
    /// Which run.
    pub case: Fig5Case,
    /// RK4 steps per 1 ms sample.
    pub substeps: usize,
    /// Sample times (s).
    pub t: Vec<f64>,
    /// Joint positions (rad).
    pub q: Vec<V6>,
    /// Joint velocities (rad/s).
    pub qd: Vec<V6>,
    /// Total applied joint torque, damping included (N·m).
    pub tau: Vec<V6>,
    /// Work done by the drive torque `τ_paper (+ g(q))` since t = 0 (J).
    pub work: Vec<f64>,
    /// Energy dissipated by the damping since t = 0 (J).
    pub dissipated: Vec<f64>,
    /// Kinetic energy ½ q̇ᵀ M(q) q̇ (J).
    pub kinetic: Vec<f64>,
    /// Potential energy (J; 0 in the gravity-free run).
    pub potential: Vec<f64>,
    /// Largest ‖q̈_generated − q̈_reference‖∞ / ‖q̈_reference‖∞ at the samples.
    pub qdd_deviation: f64,
    /// Largest |T_generated − T_reference| / T_reference.
    pub kinetic_deviation: f64,
}

/// State: q, q̇, work, dissipated energy.
type State = [f64; 14];

/// The drive torque (what does the work), the total applied torque and q̈.
fn dynamics(case: Fig5Case, q: &V6, qd: &V6) -> Option<(V6, V6, V6)> {
    match case {
        Fig5Case::Damped => {
            let g = ur10::gravity(q);
            let drive: V6 = std::array::from_fn(|i| PAPER_TORQUES[i] + g[i]);
            let tau: V6 = std::array::from_fn(|i| drive[i] - DAMPING[i] * qd[i]);
            let qdd = ur10::forward_dynamics(q, qd, &tau);
            qdd.iter().all(|v| v.is_finite()).then_some((drive, tau, qdd))
        }
        Fig5Case::Free => {
            let (m, b, g) = (ur10::mass_matrix(q), ur10::bias(q, qd), ur10::gravity(q));
            let rhs: V6 = std::array::from_fn(|i| PAPER_TORQUES[i] - (b[i] - g[i]));
            let qdd = linalg::solve(&m, &rhs)?;
            Some((PAPER_TORQUES, PAPER_TORQUES, qdd))
        }
    }
}

/// The state's time derivative.
fn rate(case: Fig5Case, x: &State, t: f64) -> Result<State, Error> {
    let q: V6 = std::array::from_fn(|i| x[i]);
    let qd: V6 = std::array::from_fn(|i| x[6 + i]);
    let (drive, _, qdd) = dynamics(case, &q, &qd).ok_or(Error::Singular { what: "the mass matrix", t })?;
    let mut d = [0.0; 14];
    d[..6].copy_from_slice(&qd);
    d[6..12].copy_from_slice(&qdd);
    d[12] = linalg::dot(&drive, &qd);
    d[13] = if case == Fig5Case::Damped { (0..6).map(|i| DAMPING[i] * qd[i] * qd[i]).sum() } else { 0.0 };
    Ok(d)
}

fn axpy(x: &State, a: f64, k: &State) -> State {
    std::array::from_fn(|i| x[i] + a * k[i])
}

/// The recursive reference's q̈ for the same case.
fn reference_qdd(mb: &MultiBody, case: Fig5Case, q: &V6, qd: &V6, tau: &V6) -> Vec<f64> {
    match case {
        Fig5Case::Damped => algo::forward_dynamics(mb, &q[..], &qd[..], &tau[..]),
        Fig5Case::Free => {
            let (b, g) = (algo::bias(mb, &q[..], &qd[..]), algo::gravity(mb, &q[..]));
            let rhs: Vec<f64> = (0..6).map(|i| tau[i] - (b[i] - g[i])).collect();
            algo::ldlt_solve(&algo::mass_matrix(mb, &q[..]), &rhs)
        }
    }
}

/// Fig. 5: fixed-step RK4 from the start pose at rest, `substeps` steps per
/// 1 ms sample, 6 s. The work and dissipation integrals are state
/// variables integrated by the same RK4 stages. The potential energy comes
/// from the recursive reference (`algo::potential_energy`; the generated
/// crate has no such function), the kinetic energy from the generated mass
/// matrix.
pub fn fig5(mb: &MultiBody, case: Fig5Case, substeps: usize) -> Result<Fig5, Error> {
    let substeps = substeps.max(1);
    let h = 1.0 / (RATE * substeps as f64);
    let mut x: State = [0.0; 14];
    x[..6].copy_from_slice(&start_pose());
    let mut out = Fig5 {
        case,
        substeps,
        t: vec![],
        q: vec![],
        qd: vec![],
        tau: vec![],
        work: vec![],
        dissipated: vec![],
        kinetic: vec![],
        potential: vec![],
        qdd_deviation: 0.0,
        kinetic_deviation: 0.0,
    };
    for k in 0..SAMPLES {
        let t = time(k);
        if k > 0 {
            for s in 0..substeps {
                let ts = time(k - 1) + s as f64 * h;
                let k1 = rate(case, &x, ts)?;
                let k2 = rate(case, &axpy(&x, h / 2.0, &k1), ts + h / 2.0)?;
                let k3 = rate(case, &axpy(&x, h / 2.0, &k2), ts + h / 2.0)?;
                let k4 = rate(case, &axpy(&x, h, &k3), ts + h)?;
                x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            }
        }
        let q: V6 = std::array::from_fn(|i| x[i]);
        let qd: V6 = std::array::from_fn(|i| x[6 + i]);
        let (_, tau, qdd) = dynamics(case, &q, &qd).ok_or(Error::Singular { what: "the mass matrix", t })?;
        let m = ur10::mass_matrix(&q);
        let kinetic = 0.5 * linalg::dot(&qd, &linalg::mul(&m, &qd));
        let potential = if case == Fig5Case::Damped { algo::potential_energy(mb, &q[..]) } else { 0.0 };
        let r = reference_qdd(mb, case, &q, &qd, &tau);
        out.qdd_deviation = out.qdd_deviation.max(max_abs_diff(&qdd, &r) / linalg::max_abs(&r).max(f64::MIN_POSITIVE));
        if kinetic > 0.0 {
            let kr = algo::kinetic_energy(mb, &q[..], &qd[..]);
            out.kinetic_deviation = out.kinetic_deviation.max((kinetic - kr).abs() / kr);
        }
        out.t.push(t);
        out.q.push(q);
        out.qd.push(qd);
        out.tau.push(tau);
        out.work.push(x[12]);
        out.dissipated.push(x[13]);
        out.kinetic.push(kinetic);
        out.potential.push(potential);
    }
    Ok(out)
}

impl Fig5 {
    /// The energy balance `(W − (ΔT + ΔV + D)) / W` at the end of the run.
    pub fn energy_balance(&self) -> f64 {
        let n = self.t.len() - 1;
        let w = self.work[n];
        let de = self.kinetic[n] - self.kinetic[0] + self.potential[n] - self.potential[0];
        (w - (de + self.dissipated[n])) / w
    }

    /// The absolute imbalance `W − (ΔT + ΔV + D)` at sample `k` (J).
    pub fn imbalance(&self, k: usize) -> f64 {
        let de = self.kinetic[k] - self.kinetic[0] + self.potential[k] - self.potential[0];
        self.work[k] - (de + self.dissipated[k])
    }

    /// Peak |q̇| of each joint (rad/s).
    pub fn peak_velocities(&self) -> V6 {
        linalg::peak_abs(&self.qd)
    }

    /// `t,q1..q6,qd1..qd6,tau1..tau6,work,dissipated,kinetic,potential`.
    pub fn csv(&self) -> String {
        let mut cols = vec!["t".to_string()];
        for p in ["q", "qd", "tau"] {
            cols.extend(csv::numbered(p, 6));
        }
        cols.extend(["work", "dissipated", "kinetic", "potential"].map(String::from));
        let rows: Vec<Vec<f64>> = (0..self.t.len())
            .map(|k| {
                std::iter::once(self.t[k])
                    .chain(self.q[k])
                    .chain(self.qd[k])
                    .chain(self.tau[k])
                    .chain([self.work[k], self.dissipated[k], self.kinetic[k], self.potential[k]])
                    .collect()
            })
            .collect();
        csv::format(&cols, &rows)
    }

    fn panels(&self, name: &str, style: Style) -> Vec<Panel> {
        let panel = |joints: std::ops::Range<usize>, title: String| Panel {
            title,
            x_label: "t (s)".into(),
            y_label: "joint velocity (rad/s)".into(),
            series: joints
                .map(|i| {
                    let pts = self.t.iter().zip(&self.qd).map(|(t, v)| (*t, v[i])).collect();
                    Series::line(format!("joint {} ({})", i + 1, ur10::JOINT_NAMES[i]), pts, i).styled(style)
                })
                .collect(),
            equal_aspect: false,
            legend: Legend::LowerRight,
        };
        vec![panel(0..3, format!("{name}: joints 1–3")), panel(3..6, format!("{name}: joints 4–6"))]
    }
}

/// Fig. 5's picture: both runs, joints 1–3 and 4–6.
pub fn fig5_figure(damped: &Fig5, free: &Fig5) -> Figure {
    let mut panels = damped.panels("(A) τ = τ_paper + g(q) − B·dq/dt, gravity", Style::Line);
    panels.extend(free.panels("(B) τ = τ_paper, no gravity, no damping", Style::Thin));
    Figure {
        title: "Fig. 5: joint velocities under constant torques 20, 20, 15, 10, 5, 5 N·m (RK4)".into(),
        rows: 2,
        cols: 2,
        panels,
        size: (1400, 1050),
    }
}

// ---------------------------------------------------------------- all

/// `1.23e-15`, or `0 (identical)`.
fn sci(v: f64) -> String {
    if v == 0.0 {
        "0 (identical)".into()
    } else {
        format!("{v:.2e}")
    }
}

/// Everything `kanegen paper` computes.
#[derive(Clone, Debug)]
pub struct Report {
    /// Fig. 2.
    pub fig2: Fig2,
    /// Fig. 3.
    pub fig3: Fig3,
    /// Fig. 5 with gravity compensation and damping (1 kHz RK4).
    pub fig5: Fig5,
    /// Fig. 5 without gravity and damping ([`FREE_SUBSTEPS`] per sample).
    pub fig5_free: Fig5,
    /// The free run's energy balance with plain 1 kHz RK4, for comparison.
    pub fig5_free_1khz_balance: f64,
    /// The files written.
    pub files: Vec<PathBuf>,
}

/// Runs the three experiments and writes their CSV, SVG and PNG files into
/// `out` (created if needed).
pub fn run(out: &Path) -> Result<Report, Error> {
    std::fs::create_dir_all(out).map_err(Error::io(out))?;
    let mb = model()?;
    let fig2 = fig2(&mb);
    let fig3 = fig3(&mb)?;
    let fig5_damped = fig5(&mb, Fig5Case::Damped, 1)?;
    let fig5_free = fig5(&mb, Fig5Case::Free, FREE_SUBSTEPS)?;
    let fig5_free_1khz_balance = fig5(&mb, Fig5Case::Free, 1)?.energy_balance();

    let mut files = Vec::new();
    let mut write_csv = |name: &str, text: String| -> Result<(), Error> {
        let path = out.join(name);
        csv::write_atomic(&path, text.as_bytes()).map_err(Error::io(&path))?;
        files.push(path);
        Ok(())
    };
    write_csv("fig2_flange_path.csv", fig2.csv())?;
    write_csv("fig3_torques.csv", fig3.csv())?;
    write_csv("fig5_velocities.csv", fig5_damped.csv())?;
    write_csv("fig5_velocities_free.csv", fig5_free.csv())?;
    files.extend(plot::write(&fig2.figure(), out, "fig2_flange_path")?);
    files.extend(plot::write(&fig3.figure(), out, "fig3_torques")?);
    files.extend(plot::write(&fig5_figure(&fig5_damped, &fig5_free), out, "fig5_velocities")?);
    Ok(Report { fig2, fig3, fig5: fig5_damped, fig5_free, fig5_free_1khz_balance, files })
}

impl Report {
    /// The summary table `kanegen paper` prints.
    pub fn summary(&self) -> String {
        let mut s = String::new();
        let (f2, f3, f5, ff) = (&self.fig2, &self.fig3, &self.fig5, &self.fig5_free);
        let n = f2.p.len() - 1;
        let _ = writeln!(s, "UR10 (generated code), {} samples at {RATE} Hz over {DURATION} s", SAMPLES);
        let _ = writeln!(s, "start pose q0 = {:?} deg", START_POSE_DEG);
        let _ = writeln!(s);
        let _ = writeln!(s, "Fig. 2  kinematics (drinking task, 2, 3, 3, 7, 23, 4 deg/s)");
        let _ = writeln!(
            s,
            "  flange start ({:.4}, {:.4}, {:.4}) m -> end ({:.4}, {:.4}, {:.4}) m, path {:.4} m",
            f2.p[0][0],
            f2.p[0][1],
            f2.p[0][2],
            f2.p[n][0],
            f2.p[n][1],
            f2.p[n][2],
            f2.path_length()
        );
        let _ = writeln!(s, "  min |det J| along the path (home: 0.24)   {:.4}", f2.min_abs_det);
        let _ = writeln!(s, "  max |FK generated - reference|            {}", sci(f2.fk_deviation));
        let _ = writeln!(s);
        let _ = writeln!(s, "Fig. 3  inverse dynamics (lift {LIFT_HEIGHT} m and back in {DURATION} s, minimum jerk)");
        let _ = writeln!(s, "  max position tracking error               {:.2e} m", f3.position_error);
        let _ = writeln!(s, "  max orientation tracking error            {:.2e} rad", f3.orientation_error);
        let _ = writeln!(s, "  max twist error |J qd - xdot|             {:.2e}", f3.velocity_error);
        let _ = writeln!(s, "  Newton iterations per sample (max)        {}", f3.newton_iterations);
        let _ = writeln!(s, "  min |det J| along the motion              {:.4}", f3.min_abs_det);
        let _ = writeln!(s, "  max |FK generated - reference|            {}", sci(f3.fk_deviation));
        let _ = writeln!(s, "  max |J generated - reference|             {}", sci(f3.jacobian_deviation));
        let _ = writeln!(s, "  max |tau generated - RNEA reference|      {} N·m", sci(f3.torque_deviation));
        let _ = writeln!(s, "  joint  name      peak |tau| (N·m)  limit (N·m)  margin (N·m)  margin (%)");
        let peaks = f3.peak_torques();
        for i in 0..6 {
            let lim = ur10::TORQUE_LIMITS[i];
            let _ = writeln!(
                s,
                "  {:<5}  {:<8}  {:>16.3}  {:>11.0}  {:>12.3}  {:>9.1}",
                i + 1,
                ur10::JOINT_NAMES[i],
                peaks[i],
                lim,
                lim - peaks[i],
                100.0 * (lim - peaks[i]) / lim
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "Fig. 5  forward dynamics (tau = 20, 20, 15, 10, 5, 5 N·m, RK4, {DURATION} s)");
        let _ = writeln!(
            s,
            "  run                          step    work W (J)   dT+dV+D (J)   (W-(dT+dV+D))/W   max qdd dev (rel)"
        );
        for (name, r) in [("(A) + g(q) - B qd, gravity", f5), ("(B) no gravity, no damping", ff)] {
            let k = r.t.len() - 1;
            let lhs = r.kinetic[k] - r.kinetic[0] + r.potential[k] - r.potential[0] + r.dissipated[k];
            let _ = writeln!(
                s,
                "  {:<27}  {:>4}us  {:>12.4}  {:>12.4}  {:>+16.2e}  {:>16.2e}",
                name,
                (1e6 / (RATE * r.substeps as f64)).round(),
                r.work[k],
                lhs,
                r.energy_balance(),
                r.qdd_deviation
            );
        }
        let _ = writeln!(
            s,
            "  (B) with a 1 ms step instead: balance {:+.2e} (wrist 3 reaches {:.0} rad/s; 1 kHz cannot resolve it)",
            self.fig5_free_1khz_balance,
            ff.peak_velocities()[5]
        );
        for (name, r) in [("(A)", f5), ("(B)", ff)] {
            let n = r.t.len() - 1;
            let _ = writeln!(
                s,
                "  {name} imbalance W-(dT+dV+D): {:+.3e} J at 50 ms, {:+.3e} J at 6 s (drift in between {:.1e} J)",
                r.imbalance(50),
                r.imbalance(n),
                (r.imbalance(n) - r.imbalance(50)).abs()
            );
        }
        let _ = writeln!(s, "  damping B = {:?} N·m·s/rad", DAMPING);
        let _ = writeln!(
            s,
            "  max |T generated - reference| / T: (A) {}, (B) {}",
            sci(f5.kinetic_deviation),
            sci(ff.kinetic_deviation)
        );
        let _ = writeln!(s, "  joint  final qd (A) (rad/s)  peak |qd| (A)  velocity limit  peak |qd| (B)");
        let (pa, pb) = (f5.peak_velocities(), ff.peak_velocities());
        let k = f5.t.len() - 1;
        for i in 0..6 {
            let _ = writeln!(
                s,
                "  {:<5}  {:>20.4}  {:>13.4}  {:>14.3}  {:>13.1}",
                i + 1,
                f5.qd[k][i],
                pa[i],
                ur10::VELOCITY_LIMITS[i],
                pb[i]
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "files:");
        for f in &self.files {
            let _ = writeln!(s, "  {}", f.display());
        }
        s
    }
}
