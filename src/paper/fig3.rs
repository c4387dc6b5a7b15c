//! Fig. 3, inverse dynamics: the torques of a vertical lift of the hand ([`fig3`]).

use super::{start_pose, time, DURATION, RATE, SAMPLES};
use crate::csv;
use crate::error::Error;
use crate::linalg::{self, flatten, max_abs_diff, Lu, V6};
use crate::plot::{Figure, Panel, Series};
use kanegen_codegen::{algo, MultiBody};
use ur10_generated as ur10;

/// Fig. 3's lift height (m).
pub const LIFT_HEIGHT: f64 = 0.3;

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

/// Fig. 3, inverse dynamics: the flange rises [`LIFT_HEIGHT`] `= 0.3 m`
/// from the start pose and comes back down in 6 s with its orientation
/// fixed, `p_d(t) = p₀ + [0, 0, 0.3 m · s(t)]` ([`lift_profile`]). At every
/// 1 ms sample the joint motion is predicted from the previous sample and
/// corrected by Newton's method on the pose error, then differentiated by
/// resolved rate:
///
/// ```text
/// q ← q + q̇ h + ½ q̈ h²                                  (prediction, h = 1 ms)
/// q ← q + J(q)⁻¹ e,  e = [p_d − p(q); ½ Σᵢ rᵢ × r_dᵢ]     (until |e|∞ < 1e-15, ≤ 8 steps)
/// q̇ = J⁻¹ [ṗ_d; 0],  q̈ = J⁻¹ ([p̈_d; 0] − J̇ q̇)
/// ```
///
/// (`e` in m and rad, `rᵢ` the columns of the rotation; q̇ in rad/s, q̈ in
/// rad/s²; `J̇ q̇` exactly, by the generated `jacobian_dot_qd`). The torques `τ = M(q) q̈ + c(q, q̇) +
/// g(q)` (N·m) come from the generated inverse dynamics; forward
/// kinematics, Jacobian and torques are each compared with the recursive
/// reference.
///
/// # Errors
///
/// [`Error::NoConvergence`] when Newton's method leaves a residual above
/// 1e-12, [`Error::Singular`] when the Jacobian is singular.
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
        let bias = ur10::jacobian_dot_qd(&q, &qd);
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

    /// The picture: the torques of joints 1–3 and 4–6 (left), each panel
    /// scaled to its data, and their change from the start's static
    /// torque, the dynamic part (right). A torque limit is drawn as a
    /// dashed line only where [`limit_line_fits`]; the others are stated in
    /// the panel's note with the largest share `|τ|/limit` of its joints, so
    /// that a limit far off the data does not flatten it.
    pub fn figure(&self) -> Figure {
        let label = |i: usize| format!("joint {} ({})", i + 1, ur10::JOINT_NAMES[i]);
        let series = |i: usize, offset: f64| -> Vec<(f64, f64)> {
            self.t.iter().zip(&self.tau).map(|(t, tau)| (*t, tau[i] - offset)).collect()
        };
        let peaks = self.peak_torques();
        let with_limits = |joints: std::ops::Range<usize>, title: &str| {
            let mut lines: Vec<Series> = joints.clone().map(|i| Series::line(label(i), series(i, 0.0), i)).collect();
            let (lo, hi) = lines
                .iter()
                .flat_map(|s| &s.points)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
            let limits = limit_groups(joints.clone().map(|i| (i, ur10::TORQUE_LIMITS[i])));
            let mut off_scale = Vec::new();
            for (dash, (lim, group)) in limits.iter().enumerate() {
                let names = joint_list(group);
                // A limit of one joint in that joint's colour, a shared one in grey.
                let color = if group.len() == 1 { group[0] } else { 7 };
                let fits = [*lim, -*lim].map(|y| limit_line_fits(y, (lo, hi)));
                for (y, fits) in [*lim, -*lim].into_iter().zip(fits) {
                    if fits {
                        let text = format!("{}{} N·m limit ({names})", if y < 0.0 { '−' } else { '+' }, y.abs());
                        let line = Series::hline(text, y, (0.0, DURATION), color, dash);
                        lines.push(line);
                    }
                }
                match fits {
                    [false, false] => off_scale.push(format!("±{lim} N·m ({names})")),
                    [true, false] => off_scale.push(format!("−{lim} N·m ({names})")),
                    [false, true] => off_scale.push(format!("+{lim} N·m ({names})")),
                    [true, true] => {}
                }
            }
            let (share, worst) = joints
                .clone()
                .map(|i| (peaks[i] / ur10::TORQUE_LIMITS[i], i))
                .fold((0.0, joints.start), |a, b| if b.0 > a.0 { b } else { a });
            let share = format!("largest |τ|/limit: {:.0} % (joint {})", 100.0 * share, worst + 1);
            let note = if off_scale.is_empty() {
                share
            } else {
                format!("limits off scale: {}\n{share}", off_scale.join(", "))
            };
            Panel::new(title, "t (s)", "joint torque τ (N·m)", lines).with_note(note)
        };
        let change = |joints: std::ops::Range<usize>, title: &str| {
            let lines = joints.map(|i| Series::line(label(i), series(i, self.tau[0][i]), i)).collect();
            Panel::new(title, "t (s)", "τ(t) − τ(0) (N·m)", lines)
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

/// A limit line is drawn only when it widens the y span of the data by at
/// most this factor, so that the data keep at least 1/1.5 = 2/3 of the
/// panel's height.
pub const LIMIT_LINE_FACTOR: f64 = 1.5;

/// Whether a limit line at `y` may be drawn over data spanning `[lo, hi]`:
/// the span of `[lo, hi] ∪ {y}` is at most [`LIMIT_LINE_FACTOR`] · `(hi − lo)`.
/// Flat data (`hi ≤ lo`) get no limit line.
pub fn limit_line_fits(y: f64, (lo, hi): (f64, f64)) -> bool {
    let span = hi - lo;
    span > 0.0 && hi.max(y) - lo.min(y) <= LIMIT_LINE_FACTOR * span
}

/// The distinct limits of `(joint, limit)` pairs in first-seen order, each
/// with its joints (0-based).
pub(super) fn limit_groups(limits: impl Iterator<Item = (usize, f64)>) -> Vec<(f64, Vec<usize>)> {
    let mut groups: Vec<(f64, Vec<usize>)> = Vec::new();
    for (i, lim) in limits {
        match groups.iter_mut().find(|g| g.0 == lim) {
            Some(g) => g.1.push(i),
            None => groups.push((lim, vec![i])),
        }
    }
    groups
}

/// "joint 3", "joints 1, 2" (numbered from 1).
pub(super) fn joint_list(joints: &[usize]) -> String {
    let n: Vec<String> = joints.iter().map(|i| (i + 1).to_string()).collect();
    format!("joint{} {}", if n.len() == 1 { "" } else { "s" }, n.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_limit_line_is_drawn_only_near_the_data() {
        // Joints 1–3 of the lift: τ within −0.06…73.4 N·m.
        let data = (-0.06, 73.4);
        assert!(!limit_line_fits(150.0, data), "150 would double the span");
        assert!(!limit_line_fits(-330.0, data));
        assert!(limit_line_fits(100.0, data), "span 100.06 ≤ 1.5 · 73.46");
        assert!(!limit_line_fits(110.3, data), "span 110.36 > 110.19");
        // Inside the data's range always fits; flat data never get a line.
        assert!(limit_line_fits(30.0, data));
        assert!(!limit_line_fits(0.0, (0.0, 0.0)));
    }

    #[test]
    fn limits_are_grouped_by_value() {
        let g = limit_groups([(0, 330.0), (1, 330.0), (2, 150.0)].into_iter());
        assert_eq!(g, vec![(330.0, vec![0, 1]), (150.0, vec![2])]);
        assert_eq!(joint_list(&g[0].1), "joints 1, 2");
        assert_eq!(joint_list(&g[1].1), "joint 3");
    }
}
