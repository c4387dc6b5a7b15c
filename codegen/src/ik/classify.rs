//! Which closed form an arm's inverse kinematics has, decided from the
//! model's structure at generation time: which axes are parallel, which
//! intersect, with the one tolerance [`ANGLE_TOLERANCE`] (rad, and the same
//! times the arm's reach for lengths). When the classification decides that
//! two axes are parallel or meet, the geometry the solver is built from is
//! made to satisfy it exactly ("snapped"), so an arm written with
//! `1.570796325` for π/2 gets the solver of the exact angle.

use super::geometry::{
    self, closest_points, dot, norm, parallel_measure, perpendicular, scale, snap_axis, snap_components, snap_rotation,
    Geometry, Reason, Solver,
};
use super::ANGLE_TOLERANCE;
use crate::multibody::MultiBody;

/// The closed-form family of an arm, or why it has none.
#[derive(Clone, Debug, PartialEq)]
pub enum Family {
    /// The UR family: axes 2, 3, 4 parallel; 1–2 and 5–6 intersect.
    ThreeParallel,
    /// Axes 4, 5, 6 meet in a point (Pieper) and axes 2, 3 are parallel.
    SphericalWrist,
    /// No closed form: the numeric solver, for the reason given.
    Numeric {
        /// Why no closed form applies.
        reason: String,
    },
}

/// How consecutive axes `i`, `i + 1` relate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// `‖h_i × h_{i+1}‖ ≤ ANGLE_TOLERANCE`.
    Parallel,
    /// Not parallel, and the lines are within `ANGLE_TOLERANCE · reach`.
    Intersecting,
    /// Neither.
    Skew,
}

/// What [`classify`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct Classification {
    /// The family.
    pub family: Family,
    /// `consecutive[i]` relates axes `i + 1` and `i + 2` (1-based joints);
    /// empty when there is no serial chain of revolute joints to look at.
    pub consecutive: Vec<Relation>,
    geometry: Option<Geometry>,
}

impl Classification {
    /// One line for stderr: the family, how it is solved, the slots.
    pub fn summary(&self) -> String {
        match &self.family {
            Family::ThreeParallel => "inverse kinematics: UR family (axes 2, 3, 4 parallel; 1–2 and 5–6 intersect), \
                 closed form, 8 solutions: slots k = shoulder + 2·elbow + 4·wrist"
                .to_string(),
            Family::SphericalWrist => "inverse kinematics: spherical wrist (axes 4, 5, 6 meet in a point; 2, 3 \
                 parallel), closed form, 8 solutions: slots k = shoulder + 2·elbow + 4·wrist"
                .to_string(),
            Family::Numeric { reason } => format!("inverse kinematics: numeric ({reason}): no closed form; `inverse_kinematics_near` solves by damped least squares"),
        }
    }

    /// A short name for a constant: `three_parallel`, `spherical_wrist`,
    /// `numeric`.
    pub fn name(&self) -> &'static str {
        match self.family {
            Family::ThreeParallel => "three_parallel",
            Family::SphericalWrist => "spherical_wrist",
            Family::Numeric { .. } => "numeric",
        }
    }

    /// The snapped geometry the closed form is built from; `None` for
    /// [`Family::Numeric`].
    pub fn geometry(&self) -> Option<&Geometry> {
        self.geometry.as_ref()
    }

    /// What each slot `k` of the closed form holds, for the generated docs.
    pub fn slot_doc(&self) -> String {
        let (family, chain) = match self.family {
            Family::ThreeParallel => (
                "UR family",
                "θ₁ from the offset of the plane axes 2–4 move in (subproblem 4), then θ₅ and θ₆ and the sum \
                 θ₂ + θ₃ + θ₄ from the rotation, then θ₃ and θ₂ from the position (subproblems 3 and 1), θ₄ last",
            ),
            Family::SphericalWrist => (
                "spherical wrist",
                "θ₁ from the wrist centre's offset from the plane of axes 2 and 3 (subproblem 4), then θ₃ and θ₂ \
                 from the wrist centre (subproblems 3 and 1), then θ₄, θ₅, θ₆ from the rotation left",
            ),
            Family::Numeric { .. } => return "no closed form: the numeric solver has no slots".to_string(),
        };
        format!(
            "{family}: {chain}. Slot k = shoulder + 2·elbow + 4·wrist, each bit the branch of one square root: \
             bit 0 (shoulder) takes θ₁ = φ + ψ (0) or φ − ψ (1) of subproblem 4's θ = atan2(B, A) ± atan2(√(A² + \
             B² − e²), e); bit 1 (elbow) likewise θ₃; bit 2 (wrist) likewise θ₅. A slot keeps its branch from pose \
             to pose. Angles are in [−π, π]. Where a root's argument is negative (the pose is out of reach) the \
             root is 0 and the slot holds the closest approach, with reach 0. At a wrist singularity (axis 6 turned \
             onto the first axis of its triple, joint 6 free) θ₆ is the atan2 of rounding noise, exactly 0 for \
             exact data, and joint 4 (or the sum θ₂ + θ₃ + θ₄) takes the rest; at a shoulder singularity (the point \
             joint 1 positions on axis 1) θ₁ is 0 likewise. Slots that differ in one bit coincide where that \
             branch's root is 0: bit 1 at a straight or folded elbow, bit 0 where the point joint 1 positions is \
             on the boundary of its reach (the cylinder of the shoulder offset about axis 1), bit 2 at a wrist \
             singularity (θ₅ then agrees, θ₄ and θ₆ may not)."
        )
    }
}

/// Classifies the arm from its structure: the path from the base to the
/// tip, its axes at home, which are parallel and which meet.
pub fn classify(mb: &MultiBody) -> Classification {
    let raw = match geometry::read(mb, ANGLE_TOLERANCE) {
        Ok(g) => g,
        Err(reason) => return numeric(reason, vec![]),
    };
    let g = snapped(raw);
    let consecutive = (1..g.dof()).map(|i| relation(&g, i, i + 1)).collect();
    let n = g.dof();
    if n != 6 {
        let reason = if n > 6 {
            format!("{n} joints: redundant, a pose leaves {} free", n - 6)
        } else {
            format!("{n} joints: fewer than 6, a pose asks more than they can give")
        };
        return numeric(reason, consecutive);
    }
    let three = match three_parallel(&g) {
        Ok(g) => return Classification { family: Family::ThreeParallel, consecutive, geometry: Some(g) },
        Err(why) => why,
    };
    match spherical_wrist(&g) {
        Ok(g) => Classification { family: Family::SphericalWrist, consecutive, geometry: Some(g) },
        Err(why) => numeric(format!("not the UR family: {three}; no spherical wrist: {why}"), consecutive),
    }
}

fn numeric(reason: Reason, consecutive: Vec<Relation>) -> Classification {
    Classification { family: Family::Numeric { reason }, consecutive, geometry: None }
}

/// The length tolerance: `ANGLE_TOLERANCE · reach` (m).
fn length_tolerance(g: &Geometry) -> f64 {
    ANGLE_TOLERANCE * g.reach
}

/// Axis components and point coordinates within tolerance of 0 set to 0.
fn snapped(mut g: Geometry) -> Geometry {
    let ltol = length_tolerance(&g);
    for h in &mut g.axes {
        *h = snap_axis(*h, ANGLE_TOLERANCE);
    }
    for p in &mut g.points {
        *p = snap_components(*p, ltol);
    }
    g.tip_position = snap_components(g.tip_position, ltol);
    g.tip_rotation = snap_rotation(g.tip_rotation, ANGLE_TOLERANCE);
    g
}

fn parallel(g: &Geometry, i: usize, j: usize) -> bool {
    parallel_measure(g.h(i), g.h(j)) <= ANGLE_TOLERANCE
}

/// Where axes `i` and `j` meet, if they are not parallel and do.
fn meet(g: &Geometry, i: usize, j: usize) -> Option<[f64; 3]> {
    if parallel(g, i, j) {
        return None;
    }
    let (a, b, distance) = closest_points(g.points[i - 1], g.h(i), g.points[j - 1], g.h(j));
    (distance <= length_tolerance(g)).then(|| snap_components(scale(geometry::add(a, b), 0.5), length_tolerance(g)))
}

fn relation(g: &Geometry, i: usize, j: usize) -> Relation {
    if parallel(g, i, j) {
        Relation::Parallel
    } else if meet(g, i, j).is_some() {
        Relation::Intersecting
    } else {
        Relation::Skew
    }
}

/// `h_j := ±h_i` exactly.
fn align(g: &mut Geometry, i: usize, j: usize) {
    let s = dot(g.h(i), g.h(j)).signum();
    g.axes[j - 1] = scale(g.h(i), s);
}

/// Whether the link from axis `i`'s point to the point after it has a
/// length perpendicular to `h` (the elbow's two links must).
fn has_length(g: &Geometry, link: usize, h: [f64; 3]) -> bool {
    norm(perpendicular(g.link(link), h)) > length_tolerance(g)
}

fn three_parallel(g: &Geometry) -> Result<Geometry, Reason> {
    if !(parallel(g, 2, 3) && parallel(g, 3, 4)) {
        return Err("axes 2, 3, 4 are not parallel".into());
    }
    let Some(c12) = meet(g, 1, 2) else { return Err("axes 1 and 2 do not intersect".into()) };
    let Some(c56) = meet(g, 5, 6) else { return Err("axes 5 and 6 do not intersect".into()) };
    if parallel(g, 2, 5) {
        return Err("axis 5 is parallel to axes 2, 3, 4".into());
    }
    let mut out = g.clone();
    align(&mut out, 2, 3);
    align(&mut out, 2, 4);
    (out.points[0], out.points[1]) = (c12, c12);
    (out.points[4], out.points[5]) = (c56, c56);
    if !(has_length(&out, 3, out.h(2)) && has_length(&out, 4, out.h(2))) {
        return Err("a link between the parallel axes 2, 3, 4 has no length across them".into());
    }
    out.solver = Some(Solver::ThreeParallel);
    Ok(out)
}

fn spherical_wrist(g: &Geometry) -> Result<Geometry, Reason> {
    let (Some(c45), Some(c56)) = (meet(g, 4, 5), meet(g, 5, 6)) else {
        return Err("axes 4, 5, 6 do not meet in a point".into());
    };
    if norm(geometry::sub(c45, c56)) > length_tolerance(g) {
        return Err("axes 4, 5, 6 do not meet in one point".into());
    }
    if !parallel(g, 2, 3) {
        return Err("axes 2 and 3 are not parallel (the case of axes 1, 2 intersecting without it is not \
                    implemented)"
            .into());
    }
    if parallel(g, 1, 2) {
        return Err("axes 1 and 2 are parallel".into());
    }
    let mut out = g.clone();
    align(&mut out, 2, 3);
    let centre = snap_components(scale(geometry::add(c45, c56), 0.5), length_tolerance(g));
    for i in 3..6 {
        out.points[i] = centre;
    }
    if let Some(c12) = meet(g, 1, 2) {
        (out.points[0], out.points[1]) = (c12, c12);
    }
    if !(has_length(&out, 3, out.h(2)) && has_length(&out, 4, out.h(2))) {
        return Err("a link between axes 2, 3 and the wrist centre has no length across them".into());
    }
    out.solver = Some(Solver::SphericalWrist);
    Ok(out)
}
