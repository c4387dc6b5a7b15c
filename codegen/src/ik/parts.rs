//! The steps both closed-form families share, generic over [`Scalar`]:
//! reading the pose, the first joint from a plane offset, the elbow of two
//! parallel axes, and three rotations in a row (a wrist). Angles are the
//! joints' motion angles `θ` of the [product-of-exponentials
//! form](super::geometry).

use super::geometry::{any_perpendicular, dot, perpendicular, scale, transpose, Geometry};
use super::subproblems::{c, reached, sp1_args, sp3_fixed, sp4, sp4_fixed, sp4_with_root, unit, wrap, Pair, Turns};
use super::ANGLE_TOLERANCE;
use crate::math::{Mat3, Vec3};
use crate::scalar::Scalar;

/// The pose the solver is asked for, split, and the last joint's rotation.
pub struct Target<S> {
    /// `R_06 = R_0T R_Mᵀ`: the rotation of all six joints together.
    pub r06: Mat3<S>,
    /// `p_0T − o_1 − R_06 p_6T`: the point `o_6` relative to `o_1` (m).
    pub from_o1: Vec3<S>,
}

/// Splits the 16 entries of a row-major 4×4 pose into [`Target`]. The
/// rotation is used as given: only its products with fixed vectors enter.
pub fn target<S: Scalar>(g: &Geometry, pose: &[S]) -> Target<S> {
    let rot = Mat3(std::array::from_fn(|i| std::array::from_fn(|j| pose[4 * i + j].clone())));
    let pos = Vec3([pose[3].clone(), pose[7].clone(), pose[11].clone()]);
    let r06 = rot.mul(&Mat3::constant(transpose(&g.tip_rotation)));
    let n = g.dof();
    let from_o1 = pos.sub(&c(g.points[0])).sub(&r06.mul_vec(&c(g.link(n + 1))));
    Target { r06, from_o1 }
}

/// `rot(h, θ)`, or `rot(h, −θ) = rot(h, θ)ᵀ` for `sign = −1`.
pub fn rot<S: Scalar>(h: [f64; 3], theta: &S, sign: f64) -> Mat3<S> {
    rot_cs(h, &(theta.cos(), theta.sin()), sign)
}

/// [`rot`] of the angle whose `(cos θ, sin θ)` is given.
pub fn rot_cs<S: Scalar>(h: [f64; 3], (cos, sin): &(S, S), sign: f64) -> Mat3<S> {
    Mat3::axis_angle(h, S::from_f64(sign) * sin.clone(), cos.clone())
}

/// Joint 1 from the offset of the plane the parallel axes move in:
/// `h_2ᵀ rot(h_1, −θ_1) x = d`, subproblem 4 about `−h_1` (because
/// `rot(−h, θ) = rot(h, −θ)`), with `x` the point the parallel joints must
/// reach, relative to `o_1`, and `d = h_2ᵀ(p_23 + p_34 + …)`: rotations
/// about `h_2` leave `h_2ᵀ` alone. `theta[b]` is the shoulder branch `b`.
pub fn first_joint<S: Scalar>(h1: [f64; 3], h2: [f64; 3], x: &Vec3<S>, d: f64) -> Turns<S> {
    sp4(&c(h2), h1.map(|v| -v), x, &S::from_f64(d))
}

/// Joints 3 and 2 of two parallel axes (`h_3 = ±h_2`):
/// `rot(h_2, θ_2)(p_23 + rot(h_3, θ_3) p_34) = v`, in the plane
/// perpendicular to `h_2`. Subproblem 3 gives θ₃ (`‖a + rot(h_3, θ_3) b‖ =
/// ‖v‖` with `a`, `b`, `v` the parts of `p_23`, `p_34`, `v` perpendicular
/// to `h_2`), subproblem 1 then θ₂ for each. Returns θ₃'s pair (the elbow
/// branch, with each θ₃'s `(cos, sin)`: [`Turns`]) and the `(y, x)` of
/// each θ₂ = `atan2(y, x)` ([`sp1_args`]).
pub fn elbow<S: Scalar>(
    h2: [f64; 3],
    h3: [f64; 3],
    p23: [f64; 3],
    p34: [f64; 3],
    v: &Vec3<S>,
) -> (Turns<S>, [(S, S); 2]) {
    let (a, b) = (perpendicular(p23, h2), perpendicular(p34, h2));
    let hv = c::<S>(h2).dot(v);
    let v_perp = v.sub(&c::<S>(h2).scale(&hv));
    let elbow = sp3_fixed(h3, b, scale(a, -1.0), &v_perp.dot(&v_perp));
    let theta2 = elbow.cos_sin.clone().map(|cs3| {
        let arm = c::<S>(a).add(&rot_cs(h3, &cs3, 1.0).mul_vec(&c(b)));
        sp1_args(h2, &arm, &v_perp)
    });
    (elbow, theta2)
}

/// Three rotations in a row, `rot(h_a, α) rot(h_b, β) rot(h_c, γ) = R`
/// (consecutive axes not parallel), two solutions `[α, β, γ]`.
///
/// - β by subproblem 4: `h_aᵀ rot(h_b, β) h_c = h_aᵀ w`, `w = R h_c`.
///   When `h_b ⊥ h_a` and `h_b ⊥ h_c` (`precise`), the root
///   `√(A² + B² − e²)` equals `‖h_a × w‖` (Lagrange's identity, since `w`
///   is `rot(h_b, β) h_c` turned about `h_a`), which keeps every digit of
///   a small sin β where the difference would keep half: at a wrist
///   singularity β is then right to rounding, not to 1e-8.
/// - γ by subproblem 1: `rot(h_c, γ) Rᵀh_a = rot(h_b, −β) h_a`.
/// - α by subproblem 1 on what is left, `rot(h_a, α) = R rot(h_c, −γ)
///   rot(h_b, −β)`, applied to a fixed `v ⊥ h_a`: so α takes whatever γ
///   leaves, and at a singularity (`h_c` turned onto `h_a`, γ free; γ is
///   then the `atan2` of rounding noise, exactly 0 when that noise is 0)
///   the three still reproduce `R`.
///
/// Returns the two solutions and, unless `precise`, the discriminant.
pub fn wrist<S: Scalar>(ha: [f64; 3], hb: [f64; 3], hc: [f64; 3], r: &Mat3<S>) -> ([Wrist<S>; 2], Option<Pair<S>>) {
    let w = r.mul_vec(&c(hc));
    let d = c::<S>(ha).dot(&w);
    let precise = dot(ha, hb).abs() <= ANGLE_TOLERANCE && dot(hc, hb).abs() <= ANGLE_TOLERANCE;
    let root = precise.then(|| {
        let cross = c::<S>(ha).cross(&w);
        cross.dot(&cross).sqrt()
    });
    let turns = sp4_fixed(ha, hb, hc, &d, root.as_ref())
        .unwrap_or_else(|| sp4_with_root(&c(ha), hb, &c(hc), &d, root.as_ref()));
    let rt_ha = r.tr_mul_vec(&c(ha));
    let v = any_perpendicular(ha);
    let Turns { pair, cos_sin } = turns;
    let solutions = std::array::from_fn(|i| {
        let (beta, cs_beta) = (pair.theta[i].clone(), &cos_sin[i]);
        let undo_beta = rot_cs(hb, cs_beta, -1.0);
        let (y, x) = sp1_args(hc, &rt_ha, &undo_beta.mul_vec(&c(ha)));
        let gamma = y.atan2(&x);
        let nv = r.mul_vec(&rot_cs(hc, &unit(&y, &x), -1.0).mul_vec(&undo_beta.mul_vec(&c(v))));
        let alpha_args = (c::<S>(v).dot(&nv), c::<S>(ha).dot(&c::<S>(v).cross(&nv)));
        let alpha = alpha_args.1.atan2(&alpha_args.0);
        Wrist { angles: [alpha, beta, gamma], alpha_args }
    });
    (solutions, (!precise).then_some(pair))
}

/// One solution of [`wrist`]: `[α, β, γ]`, and `(x, y)` with `α =
/// atan2(y, x)`: `(cos α, sin α)`, since `x² + y² = 1 − (h_aᵀ n)²` for the
/// unit vector `n = rot(h_a, α) v` that `R` turns `v` into, and `h_aᵀ n = 0`
/// to rounding where `R` is a rotation (α takes what γ leaves). A rotation
/// off by δ gives a pair off unit length by O(δ), as it gives angles off by
/// O(δ).
pub struct Wrist<S> {
    /// `[α, β, γ]` (rad).
    pub angles: [S; 3],
    /// `(x, y)`, α's `atan2` arguments.
    pub alpha_args: (S, S),
}

/// `q = θ − offset` in `[−π, π]`: θ itself (an `atan2` output) when the
/// offset is 0, else wrapped ([`wrap`]).
pub fn joint_angle<S: Scalar>(theta: S, offset: f64) -> S {
    if offset == 0.0 {
        theta
    } else {
        wrap(&(theta - S::from_f64(offset)))
    }
}

/// `(a + ib)(c + id)`: angles added as `(cos, sin)` pairs of any positive
/// scale, `(x, y)`.
pub fn turn<S: Scalar>(a: &(S, S), b: &(S, S)) -> (S, S) {
    let ((ax, ay), (bx, by)) = (a.clone(), b.clone());
    (ax.clone() * bx.clone() - ay.clone() * by.clone(), ax * by + ay * bx)
}

/// 1 if every pair's discriminant is reached ([`reached`]), else 0.
pub fn all_reached<S: Scalar>(pairs: &[&Pair<S>]) -> S {
    pairs.iter().fold(S::one(), |acc, p| acc * reached(&p.disc, &p.scale))
}
