//! Fig. 2, kinematics: the drinking task's flange path ([`fig2`]).

use super::{start_pose, time, DEG, SAMPLES};
use crate::csv;
use crate::linalg::{self, flatten, max_abs_diff, V6};
use crate::plot::{Figure, Panel, Series};
use kanegen_codegen::{algo, MultiBody};
use ur10_generated as ur10;

/// The drinking task's joint velocities ω (°/s), Table I's "θ" column.
pub const DRINKING_VELOCITIES_DEG: [f64; 6] = [2.0, 3.0, 3.0, 7.0, 23.0, 4.0];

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

/// Fig. 2, kinematics: the drinking task's constant joint velocities ω =
/// [`DRINKING_VELOCITIES_DEG`] for 6 s from the start pose,
/// `q(t) = q₀ + ω t` (rad), and the flange path `p(t)` (m, base frame)
/// from the generated forward kinematics at 1 kHz. Along the way the
/// generated forward kinematics is compared with the recursive reference,
/// and `|det J(q)|` is tracked to see how near the motion comes to a
/// singularity.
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

    /// The picture: three projections, each with the path's start (green)
    /// and end (red) marked, and x, y, z against time.
    pub fn figure(&self) -> Figure {
        let proj = |a: usize, b: usize, title: &str, xl: &str, yl: &str| {
            let pts = self.p.iter().map(|p| (p[a], p[b])).collect::<Vec<_>>();
            let (start, end) = (pts[0], pts[pts.len() - 1]);
            let series = vec![
                Series::line("flange path", pts, 0),
                Series::marker("start (t = 0)", start, 2),
                Series::marker(format!("end (t = {} s)", self.t[self.t.len() - 1]), end, 3),
            ];
            Panel::new(title, xl, yl, series).with_equal_aspect()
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
                Panel::new("flange position against time", "t (s)", "position (m)", time_series),
            ],
            size: (1400, 1050),
        }
    }
}
