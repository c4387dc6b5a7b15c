//! Fig. 5, forward dynamics: joint velocities under the paper's constant torques ([`fig5`]).

use super::fig3::{joint_list, limit_groups};
use super::{start_pose, time, RATE, SAMPLES};
use crate::csv;
use crate::error::Error;
use crate::integrate::rk4_step;
use crate::linalg::{self, max_abs_diff, V6};
use crate::plot::{Figure, Panel, Series};
use kanegen_codegen::{algo, MultiBody};
use ur10_generated as ur10;

/// The paper's constant joint torques τ_paper for Fig. 5 (N·m).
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
    /// Smallest q̇ of each joint over the RK4 steps from sample `k − 1` to
    /// sample `k`, both included (rad/s; `qd[0]` at `k = 0`).
    pub qd_low: Vec<V6>,
    /// Largest q̇ of each joint over the same steps (rad/s).
    pub qd_high: Vec<V6>,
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

/// The integrated state `x = [q (rad); q̇ (rad/s); W (J); D (J)]`.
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
            // Without gravity: q̈ = M⁻¹ (τ − C(q, q̇) q̇), with the generated
            // inverse mass matrix and Coriolis matrix.
            let (minv, c) = (ur10::mass_matrix_inverse(q), ur10::coriolis_matrix(q, qd));
            let cqd = linalg::mul(&c, qd);
            let rhs: V6 = std::array::from_fn(|i| PAPER_TORQUES[i] - cqd[i]);
            let qdd = linalg::mul(&minv, &rhs);
            qdd.iter().all(|v| v.is_finite()).then_some((PAPER_TORQUES, PAPER_TORQUES, qdd))
        }
    }
}

/// The state's time derivative `ẋ = [q̇; q̈; τ_drive · q̇; q̇ᵀ B q̇]` at `x`
/// (`t` only names the time in the error).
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

/// Fig. 5, forward dynamics: the paper's constant torques [`PAPER_TORQUES`]
/// on the arm at rest in the start pose, in one of two runs ([`Fig5Case`]):
///
/// ```text
/// Damped: M(q) q̈ + c(q, q̇) + g(q) = τ_paper + g(q) − B q̇   (gravity compensated, damped)
/// Free:   M(q) q̈ + c(q, q̇)        = τ_paper               (no gravity, no damping)
/// ```
///
/// (N·m; B = [`DAMPING`] in N·m·s/rad). The damped run solves for q̈ with
/// the generated `forward_dynamics`; the free run as
/// `q̈ = M⁻¹ (τ − C(q, q̇) q̇)` with the generated `mass_matrix_inverse` and
/// `coriolis_matrix`, so its energy balance checks those two too. Both are
/// integrated for 6 s by fixed-step
/// RK4 ([`rk4_step`]) with `substeps` steps per 1 ms sample. The work
/// `W = ∫ τ_drive · q̇ dt` and the dissipated energy `D = ∫ q̇ᵀ B q̇ dt` (J)
/// are two more states integrated by the same RK4 stages, so the energy
/// balance `W = ΔT + ΔV + D` ([`EnergyBalance`]) holds to integration
/// accuracy. The potential energy `V` comes from the recursive reference
/// (`algo::potential_energy`; the generated crate has no such function),
/// the kinetic energy `T = ½ q̇ᵀ M(q) q̇` from the generated mass matrix.
///
/// # Errors
///
/// [`Error::Singular`] when the mass matrix is singular or q̈ is not finite.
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
        qd_low: vec![],
        qd_high: vec![],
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
        let qd_of = |x: &State| -> V6 { std::array::from_fn(|i| x[6 + i]) };
        let (mut low, mut high) = (qd_of(&x), qd_of(&x));
        if k > 0 {
            for s in 0..substeps {
                let ts = time(k - 1) + s as f64 * h;
                x = rk4_step(|x, t| rate(case, x, t), &x, ts, h)?;
                let v = qd_of(&x);
                low = std::array::from_fn(|i| low[i].min(v[i]));
                high = std::array::from_fn(|i| high[i].max(v[i]));
            }
        }
        let q: V6 = std::array::from_fn(|i| x[i]);
        let qd = qd_of(&x);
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
        out.qd_low.push(low);
        out.qd_high.push(high);
        out.tau.push(tau);
        out.work.push(x[12]);
        out.dissipated.push(x[13]);
        out.kinetic.push(kinetic);
        out.potential.push(potential);
    }
    Ok(out)
}

/// A Fig. 5 run's energy account at one sample: the work the drive torque
/// has done since t = 0, against the energy stored and dissipated since.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyBalance {
    /// `W = ∫ τ_drive · q̇ dt` since t = 0 (J).
    pub work: f64,
    /// `ΔT + ΔV + D`: the change of kinetic and potential energy since
    /// t = 0 plus the energy dissipated by the damping (J).
    pub stored_and_dissipated: f64,
}

impl EnergyBalance {
    /// The imbalance `W − (ΔT + ΔV + D)` (J); 0 up to integration error.
    pub fn imbalance(&self) -> f64 {
        self.work - self.stored_and_dissipated
    }

    /// The relative imbalance `(W − (ΔT + ΔV + D)) / W`.
    pub fn relative(&self) -> f64 {
        self.imbalance() / self.work
    }
}

impl Fig5 {
    /// The energy account at sample `k`.
    pub fn energy_balance_at(&self, k: usize) -> EnergyBalance {
        let stored = self.kinetic[k] - self.kinetic[0] + self.potential[k] - self.potential[0];
        EnergyBalance { work: self.work[k], stored_and_dissipated: stored + self.dissipated[k] }
    }

    /// The relative energy balance `(W − (ΔT + ΔV + D)) / W` at the end of
    /// the run.
    pub fn energy_balance(&self) -> f64 {
        self.energy_balance_at(self.t.len() - 1).relative()
    }

    /// The absolute imbalance `W − (ΔT + ΔV + D)` at sample `k` (J).
    pub fn imbalance(&self, k: usize) -> f64 {
        self.energy_balance_at(k).imbalance()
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

    /// The envelope of joint `joint`'s speed |q̇| (rad/s) as a staircase:
    /// for each run of `window` sample intervals, the largest |q̇| over all
    /// RK4 steps in it (from [`qd_low`](Self::qd_low) and
    /// [`qd_high`](Self::qd_high)), held over its time span (s): the points
    /// `(t_start, peak), (t_end, peak)` of each run in turn. A last, shorter
    /// run is kept.
    pub fn speed_envelope(&self, joint: usize, window: usize) -> Vec<(f64, f64)> {
        let window = window.max(1);
        let speed = |k: usize| self.qd_low[k][joint].abs().max(self.qd_high[k][joint].abs());
        (1..self.t.len())
            .step_by(window)
            .flat_map(|k0| {
                let k1 = (k0 + window).min(self.t.len());
                let peak = (k0..k1).map(speed).fold(0.0, f64::max);
                [(self.t[k0 - 1], peak), (self.t[k1 - 1], peak)]
            })
            .collect()
    }
}

/// The window of Fig. 5 (B)'s speed envelope (samples of 1 ms).
pub const ENVELOPE_WINDOW: usize = 50;

/// The symmetric log axis of Fig. 5 (A), joints 4–6: linear for
/// |q̇| ≤ 10⁻¹ rad/s, logarithmic beyond ([`crate::plot::Scale::SymLog`]),
/// so that wrists 1, 2 and 3, settling near 1, 5 and 50 rad/s, are each
/// apart from the others and from their π rad/s limit, and the decade
/// below wrist 1 leaves room for the legend.
pub const WRIST_SYMLOG_DECADE: i32 = -1;

/// The velocity limits of `joints` against the largest |q̇| of each in
/// `run`: a dashed line per distinct limit that lies within the data's
/// range (in one colour when the limit is one joint's, grey when shared),
/// and a note that names the joints that exceed it, or the limits off the
/// scale.
fn velocity_limits(run: &Fig5, joints: std::ops::Range<usize>) -> (Vec<Series>, String) {
    let peak = run.peak_velocities();
    let top = joints.clone().map(|i| peak[i]).fold(0.0, f64::max);
    let (t0, t1) = (run.t[0], run.t[run.t.len() - 1]);
    let groups = limit_groups(joints.map(|i| (i, ur10::VELOCITY_LIMITS[i])));
    let (mut lines, mut notes, mut off) = (Vec::new(), Vec::new(), Vec::new());
    for (dash, (lim, group)) in groups.iter().enumerate() {
        let names = joint_list(group);
        let value = rad_per_s(*lim);
        if *lim <= top {
            let colour = if group.len() == 1 { group[0] } else { 7 };
            lines.push(Series::hline(format!("{value} limit ({names})"), *lim, (t0, t1), colour, dash));
            let over: Vec<usize> = group.iter().copied().filter(|i| peak[*i] >= *lim).collect();
            let peaks: Vec<String> = over.iter().map(|i| format!("{:.1}", peak[*i])).collect();
            if !over.is_empty() {
                let verb = if over.len() == 1 { "exceeds" } else { "exceed" };
                let (list, peaks) = (joint_list(&over), peaks.join(", "));
                notes.push(format!("{list} {verb} the {value} limit (peaks {peaks} rad/s)"));
            }
        } else {
            off.push(format!("{value} ({names})"));
        }
    }
    if !off.is_empty() {
        notes.push(format!("limits off scale: {}", off.join(", ")));
    }
    (lines, notes.join("\n"))
}

/// `v` rad/s, written `π rad/s` when it is π.
fn rad_per_s(v: f64) -> String {
    if (v - std::f64::consts::PI).abs() < 1e-9 {
        "π rad/s".into()
    } else {
        format!("{v:.3} rad/s")
    }
}

/// Fig. 5's picture: joints 1–3 and 4–6 of the damped run (A), their
/// velocities at the 1 kHz samples (joints 4–6 on a symmetric log axis,
/// [`WRIST_SYMLOG_DECADE`], with their π rad/s limit drawn and the joints
/// that exceed it named), and of the free run (B), whose wrist 3 turns at
/// up to 14 kHz so that its 1 kHz samples alias: there the envelope of
/// |q̇| ([`Fig5::speed_envelope`], [`ENVELOPE_WINDOW`]) from every 5 µs RK4
/// step, on a log scale.
pub fn fig5_figure(damped: &Fig5, free: &Fig5) -> Figure {
    let label = |i: usize| format!("joint {} ({})", i + 1, ur10::JOINT_NAMES[i]);
    let a = |joints: std::ops::Range<usize>| {
        let title = format!("(A) τ = τₚₐₚₑᵣ + g(q) − B·dq/dt, gravity: joints {}–{}", joints.start + 1, joints.end);
        let (limits, note) = velocity_limits(damped, joints.clone());
        let mut lines: Vec<Series> = joints
            .clone()
            .map(|i| Series::line(label(i), damped.t.iter().zip(&damped.qd).map(|(t, v)| (*t, v[i])).collect(), i))
            .collect();
        lines.extend(limits);
        if joints.start >= 3 {
            Panel::new(title, "t (s)", "dq/dt (rad/s), log scale above 0.1", lines)
                .with_note(note)
                .with_symlog_y(WRIST_SYMLOG_DECADE)
        } else {
            Panel::new(title, "t (s)", "joint velocity dq/dt (rad/s)", lines).with_note(note)
        }
    };
    let step_us = 1e6 / (RATE * free.substeps as f64);
    let b = |joints: std::ops::Range<usize>| {
        let title = format!("(B) τ = τₚₐₚₑᵣ, no gravity, no damping: joints {}–{}", joints.start + 1, joints.end);
        let lines =
            joints.map(|i| Series::line(label(i), free.speed_envelope(i, ENVELOPE_WINDOW), i)).collect::<Vec<_>>();
        Panel::new(title, "t (s)", "peak |dq/dt| (rad/s), log scale", lines)
            .with_log_y()
            .with_note(format!("envelope: largest |dq/dt| per {ENVELOPE_WINDOW} ms over all {step_us} µs RK4 steps"))
    };
    Figure {
        title: "Fig. 5: joint velocities under constant torques 20, 20, 15, 10, 5, 5 N·m (RK4)".into(),
        rows: 2,
        cols: 2,
        panels: vec![a(0..3), a(3..6), b(0..3), b(3..6)],
        size: (1400, 1050),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A run of `n` samples with q̇ = 0 at the samples and, for joint 1, the
    /// extremes `lows` and `highs` between them.
    fn run(lows: &[f64], highs: &[f64]) -> Fig5 {
        let n = lows.len();
        let row = |v: f64| -> V6 { [v, 0.0, 0.0, 0.0, 0.0, 0.0] };
        Fig5 {
            case: Fig5Case::Free,
            substeps: 1,
            t: (0..n).map(time).collect(),
            q: vec![[0.0; 6]; n],
            qd: vec![[0.0; 6]; n],
            qd_low: lows.iter().map(|v| row(*v)).collect(),
            qd_high: highs.iter().map(|v| row(*v)).collect(),
            tau: vec![[0.0; 6]; n],
            work: vec![0.0; n],
            dissipated: vec![0.0; n],
            kinetic: vec![0.0; n],
            potential: vec![0.0; n],
            qdd_deviation: 0.0,
            kinetic_deviation: 0.0,
        }
    }

    #[test]
    fn the_envelope_holds_the_largest_speed_of_each_window() {
        // Samples 0…5: windows of 2 intervals are (0, 2], (2, 4], (4, 5].
        let r = run(&[0.0, -1.0, -4.0, 0.0, -0.5, -2.0], &[0.0, 3.0, 1.0, 2.5, 0.5, 0.0]);
        let e = r.speed_envelope(0, 2);
        assert_eq!(e, [(0.0, 4.0), (0.002, 4.0), (0.002, 2.5), (0.004, 2.5), (0.004, 2.0), (0.005, 2.0)]);
        // The other joints stand still; a window of 0 counts as 1.
        assert!(r.speed_envelope(3, 2).iter().all(|p| p.1 == 0.0));
        assert_eq!(r.speed_envelope(0, 0).len(), 10);
    }
}
