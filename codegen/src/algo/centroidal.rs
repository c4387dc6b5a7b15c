//! Centroidal dynamics (Orin, Goswami & Lee, "Centroidal dynamics of a
//! humanoid robot", *Autonomous Robots* 35, 2013; Pinocchio's
//! `centerOfMass`, `jacobianCenterOfMass`, `ccrba` and `dccrba`), written
//! once for either root ([`crate::multibody::Root`]).
//!
//! Conventions: everything is in the *world* frame, about the centre of
//! mass `c`, rows `[linear; angular]`. For a fixed base the world is the
//! base frame (the frame `forward_kinematics` reports in); the welded base
//! link is not counted, as in Pinocchio's `centerOfMass` of a fixed-base
//! model. `m` is the total mass of the moving bodies (and, for a floating
//! base, of the base body); it must be positive
//! ([`total_mass`], the rows are not available otherwise).
//!
//! - `c(q)`: `c = (1/m) Σ_i m_i c_i` (m).
//! - The centroidal momentum `h_G = [m ċ; k_G] = A_G(q) v` (Orin et al.
//!   eq. 5): `k_G` the angular momentum about `c`, world axes. It is
//!   computed from the spatial momentum about the base origin in base axes
//!   `h_b = [f; n]`, which is the composite-rigid-body algorithm's:
//!   - column `i` of `h_b(v)` for joint `i` is the wrench `I^c_i S_i` of the
//!     composite inertia of its subtree, carried to the base by `X*` along
//!     the path (the CRBA's `F` of Featherstone, Table 6.2); for a floating
//!     base the six base columns are `I^c_0 e_k` (`I^c_0` the whole robot's
//!     inertia about the base origin), exactly the base rows of
//!     [`super::floating::mass_matrix`];
//!   - then `A_G = X*_{G←b} h_b` (Orin et al. eqs. 10–12, Pinocchio's
//!     `ccrba`, which does the same with world-frame composites):
//!     `[R f; R (n − c_b × f)]`, with `c_b = h^c_0 / m` the centre of mass in
//!     the base frame (the first moment of `I^c_0`), `R` the base orientation
//!     ([`super::floating::base_rotation`]; the identity for a fixed base).
//! - `J_com = (1/m)` × the linear rows of `A_G` (`ċ = J_com v`).
//! - `Ȧ_G v = ḣ_G` at `v̇ = 0`: the rate of change of the momentum about the
//!   moving centre of mass is the external wrench about it (Orin et al.
//!   eq. 14, `ḣ_G = A_G v̇ + Ȧ_G v`), and without gravity, at `v̇ = 0`, that
//!   is the base wrench `[f; n]` the Newton–Euler recursion returns for
//!   `(q, v, 0)`, carried to `c` and turned into world axes as above. One
//!   velocity-only RNEA pass (no gravity, no joint friction or armature),
//!   where Pinocchio's `dccrba` forms all of `Ȧ_G`.
//!
//! `v̇ = 0` is Pinocchio's: for a floating base the base part of `v̇` is the
//! spatial acceleration in base axes ([`super::floating`]). Joint friction
//! and rotor armature carry no momentum here (Pinocchio's `ccrba` has no
//! armature either).
//!
//! # Panics
//!
//! `q` must have [`MultiBody::nq`] elements and `v` [`MultiBody::nv`].

use super::{constant_inertia, floating, local_transforms, BodyMotion};
use crate::inertia::SpatialInertia;
use crate::math::{Mat3, Pose, Vec3};
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// The total mass `m` (kg) the centroidal rows divide by: the moving
/// bodies', and a floating base body's.
pub fn total_mass(mb: &MultiBody) -> f64 {
    let (inertias, base) = floating::grouped_with_base(mb);
    inertias.iter().fold(base.mass, |m, i| m + i.mass)
}

/// Whether the robot has the centroidal rows: a positive total mass.
pub fn has_mass(mb: &MultiBody) -> bool {
    total_mass(mb) > 0.0
}

/// The joints' part of `q` (after the base pose of a floating base).
fn joints<'a, S>(mb: &MultiBody, q: &'a [S]) -> &'a [S] {
    if mb.is_floating() {
        &q[7..]
    } else {
        q
    }
}

/// The joints' part of `v`.
fn joint_rates<'a, S>(mb: &MultiBody, v: &'a [S]) -> &'a [S] {
    if mb.is_floating() {
        &v[6..]
    } else {
        v
    }
}

/// Where the base frame is in the world, and the centre of mass in it.
struct Centroid<S> {
    /// The base orientation; `None` for a fixed base (the identity).
    rot: Option<Mat3<S>>,
    /// The base origin in the world (zero for a fixed base).
    origin: Vec3<S>,
    /// The centre of mass in the base frame, `c_b = h^c_0 / m` (m).
    com: Vec3<S>,
}

impl<S: Scalar> Centroid<S> {
    fn new(mb: &MultiBody, q: &[S], root: &SpatialInertia<S>) -> Self {
        let com = root.first_moment.scale(&S::from_f64(1.0 / total_mass(mb)));
        if mb.is_floating() {
            let origin = Vec3([q[0].clone(), q[1].clone(), q[2].clone()]);
            Centroid { rot: Some(floating::base_rotation(q)), origin, com }
        } else {
            Centroid { rot: None, origin: Vec3::zero(), com }
        }
    }

    /// A vector of base axes in world axes.
    fn to_world(&self, x: &Vec3<S>) -> Vec3<S> {
        self.rot.as_ref().map_or_else(|| x.clone(), |r| r.mul_vec(x))
    }

    /// The centre of mass in the world (m).
    fn world_com(&self) -> Vec3<S> {
        self.to_world(&self.com).add(&self.origin)
    }

    /// `X*_{G←k}`: from the frame of a body at `x` in the base frame to the
    /// centre of mass in world axes, `(R R_k, R (p_k − c_b))`.
    fn body_to_com(&self, x: &Pose<S>) -> Pose<S> {
        let d = x.trans.sub(&self.com);
        match &self.rot {
            Some(r) => Pose { rot: r.mul(&x.rot), trans: r.mul_vec(&d) },
            None => Pose { rot: x.rot.clone(), trans: d },
        }
    }

    /// A wrench or momentum `(n, f)` about the base origin in base axes as
    /// `[f; n]` about the centre of mass in world axes:
    /// `[R f; R (n − c_b × f)]`.
    fn at_com(&self, (n, f): &(Vec3<S>, Vec3<S>)) -> [S; 6] {
        let (f_w, n_w) = (self.to_world(f), self.to_world(&n.sub(&self.com.cross(f))));
        let [a, b, c] = f_w.0;
        let [d, e, g] = n_w.0;
        [a, b, c, d, e, g]
    }
}

/// The columns of `A_G` as `[f; n]` about the centre of mass in world axes,
/// one per unit velocity `e_k`, `k < NV`: for a floating base the base's six
/// from `I^c_0` ([`Centroid::at_com`] of `I^c_0 e_k`, the base rows of the
/// floating mass matrix), then each joint's `I^c_i S_i` taken to the centre
/// of mass by `X*`, in either of two ways ([`composes_poses`]):
///
/// - carried along the path up to the body `k` at the top of its branch (a
///   child of the base), then to the centre of mass in one step,
///   `X*_{G←k} = (R R_k, R (p_k − c_b))`, composed once per branch (carrying
///   to the base and then to `G` would turn every column twice): `Σ_i d_i`
///   wrench transforms, `d_i` the depth of body `i`;
/// - or with every body's `X*_{G←i} = X*_{G←parent} X*_i` composed once,
///   one transform per column: `n` transforms and `n − r` pose products
///   (`r` bodies on the base), cheaper for deep chains.
fn momentum_columns<S: Scalar>(
    mb: &MultiBody,
    qj: &[S],
    composite: &[SpatialInertia<S>],
    root: &SpatialInertia<S>,
    centroid: &Centroid<S>,
) -> Vec<[S; 6]> {
    let mut columns = Vec::with_capacity(mb.nv());
    if mb.is_floating() {
        for k in 0..6 {
            let unit = Vec3::constant(std::array::from_fn(|r| if r == k % 3 { 1.0 } else { 0.0 }));
            let w = if k < 3 { root.apply(&Vec3::zero(), &unit) } else { root.apply(&unit, &Vec3::zero()) };
            columns.push(centroid.at_com(&w));
        }
    }
    let x = local_transforms(mb, qj);
    let composed = composes_poses(mb);
    let mut to_com: Vec<Option<Pose<S>>> = vec![None; mb.dof()];
    for i in 0..mb.dof() {
        let s = mb.bodies[i].joint.subspace();
        let (mut n, mut f) = composite[i].apply(&s.angular(), &s.linear());
        let mut k = i;
        if composed {
            to_com[i] = Some(match mb.bodies[i].parent {
                Some(p) => to_com[p].as_ref().map_or_else(Pose::identity, |t| t.then(&x[i])),
                None => centroid.body_to_com(&x[i]),
            });
        } else {
            while let Some(p) = mb.bodies[k].parent {
                (n, f) = x[k].wrench_to_parent(&n, &f);
                k = p;
            }
        }
        let top = to_com[k].get_or_insert_with(|| centroid.body_to_com(&x[k]));
        let (n, f) = top.wrench_to_parent(&n, &f);
        let [a, b, c] = f.0;
        let [d, e, g] = n.0;
        columns.push([a, b, c, d, e, g]);
    }
    columns
}

/// Whether `momentum_columns` composes every body's pose to the centre of
/// mass rather than carrying each column up its branch: when the bodies sit
/// on average more than four levels below the top of their branch,
/// `Σ_i (d_i − 1) > 4 (n − r)`. Measured (operations of
/// `centroidal_momentum_matrix`, carried / composed): Solo12 floating
/// (ratio 1.5) 1,159 / 1,247, Solo12 fixed 554 / 634, the UR10 (3.0)
/// 358 / 370, the Unitree G1 floating (4.5) 5,415 / 3,848.
pub fn composes_poses(mb: &MultiBody) -> bool {
    let depth = |i: usize| mb.path_to(i).len();
    let below: usize = (0..mb.dof()).map(|i| depth(i) - 1).sum();
    let roots = mb.bodies.iter().filter(|b| b.parent.is_none()).count();
    below > 4 * (mb.dof() - roots)
}

/// The centre of mass `c(q)` in the world (m): `R c_b + p` for a floating
/// base, `c_b` for a fixed one.
pub fn center_of_mass<S: Scalar>(mb: &MultiBody, q: &[S]) -> [S; 3] {
    let (_, root) = floating::composites(mb, joints(mb, q));
    Centroid::new(mb, q, &root).world_com().0
}

/// The centroidal momentum matrix `A_G(q)`, `6 × NV`: `h_G = A_G v`, rows
/// `[m ċ; k_G]` (kg·m/s, kg·m²/s per unit velocity) in world axes about the
/// centre of mass (see the module documentation).
pub fn centroidal_momentum_matrix<S: Scalar>(mb: &MultiBody, q: &[S]) -> [Vec<S>; 6] {
    let qj = joints(mb, q);
    let (composite, root) = floating::composites(mb, qj);
    let centroid = Centroid::new(mb, q, &root);
    let mut ag: [Vec<S>; 6] = std::array::from_fn(|_| Vec::with_capacity(mb.nv()));
    for column in momentum_columns(mb, qj, &composite, &root, &centroid) {
        for (row, x) in ag.iter_mut().zip(column) {
            row.push(x);
        }
    }
    ag
}

/// The Jacobian of the centre of mass, `3 × NV`: `ċ = J_com v` (m/s per
/// unit velocity), world axes; the linear rows of [`centroidal_momentum_matrix`]
/// over `m`.
pub fn center_of_mass_jacobian<S: Scalar>(mb: &MultiBody, q: &[S]) -> [Vec<S>; 3] {
    let [a, b, c, ..] = centroidal_momentum_matrix(mb, q);
    let inv = S::from_f64(1.0 / total_mass(mb));
    [a, b, c].map(|row| row.into_iter().map(|x| x * inv.clone()).collect())
}

/// `Ȧ_G(q, v) v` (N, N·m: kg·m/s², kg·m²/s²), world axes about the centre
/// of mass: the rate of change of the centroidal momentum at `v̇ = 0`
/// without gravity ([`bias_wrench`] carried to the centre of mass).
pub fn centroidal_momentum_matrix_dot_v<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> [S; 6] {
    let (_, root) = floating::composites(mb, joints(mb, q));
    Centroid::new(mb, q, &root).at_com(&bias_wrench(mb, q, v))
}

/// The rate of change of the robot's momentum at `v̇ = 0`, without gravity,
/// as `(n, f)` about the base origin in base axes: the Newton–Euler
/// recursion's forward pass at zero acceleration (for a floating base the
/// base's spatial acceleration zero, so its origin's classical acceleration
/// is `ω × v`), each body's inertial wrench
/// ([`SpatialInertia::inertial_wrench`]) summed onto the base by `X*`, the
/// base body's own added. No friction, no armature.
pub fn bias_wrench<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> (Vec3<S>, Vec3<S>) {
    let (inertias, base) = floating::grouped_with_base(mb);
    let (qj, vj) = (joints(mb, q), joint_rates(mb, v));
    let still = BodyMotion {
        w: Vec3::zero(),
        wd: Vec3::zero(),
        v: Vec3::zero(),
        vd: Vec3::zero(),
        vc: Vec3::zero(),
        vcd: Vec3::zero(),
    };
    let root = if mb.is_floating() {
        let (lin, ang) =
            (Vec3([v[0].clone(), v[1].clone(), v[2].clone()]), Vec3([v[3].clone(), v[4].clone(), v[5].clone()]));
        BodyMotion { vd: ang.cross(&lin), w: ang, v: lin, ..still }
    } else {
        still
    };
    let x = local_transforms(mb, qj);
    let zeros = vec![S::zero(); mb.dof()];
    let motion = super::forward_pass_from(mb, &x, vj, &zeros, &root);
    let mut wrench: Vec<(Vec3<S>, Vec3<S>)> = inertias
        .iter()
        .zip(&motion)
        .map(|(inertia, m)| constant_inertia(inertia).inertial_wrench(&m.w, &m.wd, &m.vd))
        .collect();
    let mut total = if mb.is_floating() {
        constant_inertia(&base).inertial_wrench(&root.w, &root.wd, &root.vd)
    } else {
        (Vec3::zero(), Vec3::zero())
    };
    for i in (0..mb.dof()).rev() {
        let (n, f) = x[i].wrench_to_parent(&wrench[i].0, &wrench[i].1);
        let to = match mb.bodies[i].parent {
            Some(p) => &mut wrench[p],
            None => &mut total,
        };
        *to = (to.0.add(&n), to.1.add(&f));
    }
    total
}
