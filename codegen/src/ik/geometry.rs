//! The arm's geometry in product-of-exponentials form (IK-Geo's, Elias &
//! Wen, arXiv 2211.05737, §II), read from the [`MultiBody`] at generation
//! time, in `f64`.
//!
//! With `θ_i = q_i + offset_i` the angle of joint i's motion, `h_i` its unit
//! axis and `o_i` a point on it, both in the base frame at `θ = 0` (the
//! *home* configuration), and `M` the tip's pose at home,
//!
//! `T_0T(θ) = exp(h_1, o_1, θ_1) ⋯ exp(h_N, o_N, θ_N) · M`,
//!
//! so `R_0T = rot(h_1, θ_1) ⋯ rot(h_N, θ_N) R_M` and
//! `p_0T = o_1 + R_01 p_12 + R_02 p_23 + ⋯ + R_0N p_NT` with
//! `p_{i−1,i} = o_i − o_{i−1}`, `p_NT = p_M − o_N` and
//! `R_0i = rot(h_1, θ_1) ⋯ rot(h_i, θ_i)`. The points `o_i` are free along
//! each axis; the classification ([`super::classify()`]) moves them to where
//! axes meet, so that `p_12 = 0`, `p_56 = 0`, … hold exactly.

use crate::joint::JointModel;
use crate::math::Iso;
use crate::multibody::MultiBody;

/// An arm's joint axes and points in the base frame at home, and its tip.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// The unit axis `h_i` of each joint, base frame, at home.
    pub axes: Vec<[f64; 3]>,
    /// A point `o_i` on each axis (m), base frame, at home.
    pub points: Vec<[f64; 3]>,
    /// The tip's rotation at home, `R_M` (row-major).
    pub tip_rotation: [[f64; 3]; 3],
    /// The tip's position at home, `p_M` (m).
    pub tip_position: [f64; 3],
    /// `offset_i`: the joint's motion is by `θ_i = q_i + offset_i` (rad).
    pub offsets: Vec<f64>,
    /// The joints' names, base to tip.
    pub names: Vec<String>,
    /// The arm's reach (m): the length of the polyline from joint 1's
    /// point through the joint frames' origins to the tip at home, an
    /// upper bound of how far the tip gets from axis 1's point; at least
    /// 1e-3 m. Lengths are compared with `ANGLE_TOLERANCE · reach`.
    pub reach: f64,
    /// Which closed form the geometry is snapped for; `None` as read.
    pub solver: Option<Solver>,
}

/// Which closed form a [`Geometry`] is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solver {
    /// The UR family ([`super::Family::ThreeParallel`]).
    ThreeParallel,
    /// The spherical wrist ([`super::Family::SphericalWrist`]).
    SphericalWrist,
}

impl Geometry {
    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.axes.len()
    }

    /// `p_{i−1,i} = o_i − o_{i−1}` for joint `i` in `1..=N` (`o_0` is the
    /// base origin), and `p_NT = p_M − o_N` for `i = N + 1` (m).
    pub fn link(&self, i: usize) -> [f64; 3] {
        let to = if i == self.dof() + 1 { self.tip_position } else { self.points[i - 1] };
        let from = if i == 1 { [0.0; 3] } else { self.points[i - 2] };
        sub(to, from)
    }

    /// The axis of joint `i` (1-based).
    pub fn h(&self, i: usize) -> [f64; 3] {
        self.axes[i - 1]
    }

    /// Forward kinematics in this form, for tests and checks: the tip's
    /// rotation and position at joint positions `q` (rad).
    pub fn forward(&self, q: &[f64]) -> ([[f64; 3]; 3], [f64; 3]) {
        let mut r = crate::math::IDENTITY;
        let mut p = self.link(1);
        for i in 0..self.dof() {
            r = mat_mul(&r, &rotation(self.axes[i], q[i] + self.offsets[i]));
            p = add(p, mat_vec(&r, self.link(i + 2)));
        }
        (mat_mul(&r, &self.tip_rotation), p)
    }

    /// How far joint positions `q` (rad) are from the closed form's elbow
    /// and wrist singularities, as sines (1 far, 0 singular): the elbow's
    /// is the sine of the angle between the two links across the parallel
    /// axes 2 and 3 (0 when the elbow is straight or folded: two slots
    /// coincide); the wrist's is `‖h_a × rot(h_5, θ_5) h_6‖`, with `h_a`
    /// the first axis of the wrist's triple (`h_2` for the UR family, `h_4`
    /// for the spherical wrist), 0 when joint 6 turns about the same line
    /// as the triple's first joint. `None` without a solver.
    pub fn singularity_sines(&self, q: &[f64]) -> Option<[f64; 2]> {
        let first = match self.solver? {
            Solver::ThreeParallel => 2,
            Solver::SphericalWrist => 4,
        };
        let theta = |i: usize| q[i - 1] + self.offsets[i - 1];
        let (h2, h3) = (self.h(2), self.h(3));
        let a = perpendicular(self.link(3), h2);
        let b = mat_vec(&rotation(h3, theta(3)), perpendicular(self.link(4), h2));
        let elbow = dot(h2, cross(a, b)).abs() / (norm(a) * norm(b));
        let w = mat_vec(&rotation(self.h(5), theta(5)), self.h(6));
        Some([elbow, norm(cross(self.h(first), w))])
    }
}

/// Why an arm has no [`Geometry`] of a closed-form family.
pub type Reason = String;

/// The geometry of the serial chain from the base to the tip at home, or
/// why there is none: a joint off the path, a prismatic joint.
///
/// Each fixed rotation of the chain (a joint's origin, the tip's frame) and
/// each joint axis, in its own frame, is snapped first: entries within
/// `tol` (rad) of 0 become 0 ([`snap_rotation`], [`snap_axis`]). That is
/// where a URDF's `1.570796325` enters, so the chain composed from the
/// snapped pieces is the chain of the exact angle, to the last bit, and
/// its positions with it. The solver then solves that exact arm; forward
/// kinematics of the file as written differs from it by the rounding the
/// file made (1.8e-9 rad for `1.570796325`, 2e-9 m at 1 m).
pub fn read(mb: &MultiBody, tol: f64) -> Result<Geometry, Reason> {
    let path = mb.path_to(mb.tip.0);
    if let Some(off) = (0..mb.dof()).find(|i| !path.contains(i)) {
        return Err(format!("joint `{}` is not on the path from the base to the tip", mb.bodies[off].name));
    }
    let mut frames: Vec<Iso> = Vec::with_capacity(mb.dof());
    let (mut axes, mut points, mut offsets, mut names) = (vec![], vec![], vec![], vec![]);
    for (i, b) in mb.bodies.iter().enumerate() {
        let axis = match b.joint {
            JointModel::Revolute { axis } => axis,
            JointModel::Prismatic { .. } => {
                return Err(format!("joint {} (`{}`) is prismatic", i + 1, b.name));
            }
        };
        // At home the motion is the identity: the body frame is the joint frame.
        let origin = Iso { rot: snap_rotation(b.origin.rot, tol), trans: b.origin.trans };
        let frame = match b.parent {
            Some(p) => frames[p].then(&origin),
            None => origin,
        };
        axes.push(normalize(frame.rotate(snap_axis(axis, tol))));
        points.push(frame.trans);
        offsets.push(b.offset);
        names.push(b.name.clone());
        frames.push(frame);
    }
    let tip_frame = Iso { rot: snap_rotation(mb.tip.1.rot, tol), trans: mb.tip.1.trans };
    let tip = frames.get(mb.tip.0).map_or(Iso::IDENTITY, |f| f.then(&tip_frame));
    let mut length = 0.0;
    for i in 1..points.len() {
        length += norm(sub(points[i], points[i - 1]));
    }
    if let Some(last) = points.last() {
        length += norm(sub(tip.trans, *last));
    }
    Ok(Geometry {
        axes,
        points,
        tip_rotation: tip.rot,
        tip_position: tip.trans,
        offsets,
        names,
        reach: length.max(1e-3),
        solver: None,
    })
}

/// Sets every component of `v` within `tol` of 0 to 0.
pub fn snap_components(v: [f64; 3], tol: f64) -> [f64; 3] {
    v.map(|x| if x.abs() <= tol { 0.0 } else { x })
}

/// A unit axis with its components within `tol` of 0 set to 0, normalised
/// again (an axis written with `1.570796325` becomes exactly `±e_k`).
pub fn snap_axis(h: [f64; 3], tol: f64) -> [f64; 3] {
    normalize(snap_components(h, tol))
}

/// A rotation with entries within `tol` of 0 set to 0 and each column
/// that had one normalised again.
pub fn snap_rotation(r: [[f64; 3]; 3], tol: f64) -> [[f64; 3]; 3] {
    let mut out = r;
    for c in 0..3 {
        let col = snap_components([r[0][c], r[1][c], r[2][c]], tol);
        let col = if col == [r[0][c], r[1][c], r[2][c]] { col } else { normalize(col) };
        for (row, x) in out.iter_mut().zip(col) {
            row[c] = x;
        }
    }
    out
}

/// `‖a × b‖` for unit axes: the sine of the angle between them.
pub fn parallel_measure(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(cross(a, b))
}

/// The closest points of the lines `(pa, a)` and `(pb, b)` (unit, not
/// parallel) and the distance between them (m).
pub fn closest_points(pa: [f64; 3], a: [f64; 3], pb: [f64; 3], b: [f64; 3]) -> ([f64; 3], [f64; 3], f64) {
    // pa + s a and pb + t b with (pa + s a − pb − t b) ⊥ a, b.
    let w = sub(pa, pb);
    let (ab, aw, bw) = (dot(a, b), dot(a, w), dot(b, w));
    let den = 1.0 - ab * ab;
    let s = (ab * bw - aw) / den;
    let t = (bw - ab * aw) / den;
    let (x, y) = (add(pa, scale(a, s)), add(pb, scale(b, t)));
    (x, y, norm(sub(x, y)))
}

/// The distance of point `x` from the line `(p, h)` (unit `h`), m.
pub fn point_line_distance(x: [f64; 3], p: [f64; 3], h: [f64; 3]) -> f64 {
    norm(cross(sub(x, p), h))
}

/// `rot(h, θ)` by Rodrigues' formula (unit `h`).
pub fn rotation(h: [f64; 3], theta: f64) -> [[f64; 3]; 3] {
    crate::math::Mat3::axis_angle(h, theta.sin(), theta.cos()).0
}

/// `a + b`.
pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] + b[i])
}
/// `a − b`.
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] - b[i])
}
/// `s a`.
pub fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    a.map(|x| x * s)
}
/// `a · b`.
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// `a × b`.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
/// `‖a‖`.
pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
/// `a / ‖a‖` (`a` itself if it is 0).
pub fn normalize(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    if n == 0.0 {
        a
    } else {
        scale(a, 1.0 / n)
    }
}
/// `a − h (h · a)`: the part of `a` perpendicular to the unit `h`.
pub fn perpendicular(a: [f64; 3], h: [f64; 3]) -> [f64; 3] {
    sub(a, scale(h, dot(h, a)))
}
/// `A b`.
pub fn mat_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| dot(m[i], v))
}
/// `A B`.
pub fn mat_mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}
/// `Aᵀ`.
pub fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}
/// A unit vector perpendicular to the unit `h` (the coordinate axis least
/// aligned with `h`, made perpendicular).
pub fn any_perpendicular(h: [f64; 3]) -> [f64; 3] {
    let k = (0..3).min_by(|a, b| h[*a].abs().total_cmp(&h[*b].abs())).unwrap_or(0);
    let mut e = [0.0; 3];
    e[k] = 1.0;
    normalize(perpendicular(e, h))
}
