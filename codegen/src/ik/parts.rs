//! The steps both closed-form families share, generic over [`Scalar`]:
//! reading the pose, the first joint from a plane offset, the elbow of two
//! parallel axes, and three rotations in a row (a wrist). Angles are the
//! joints' motion angles `θ` of the [product-of-exponentials
//! form](super::geometry).

use super::geometry::{any_perpendicular, dot, perpendicular, scale, transpose, Geometry};
use super::subproblems::{c, reached, sp1, sp1_args, sp3, sp4, sp4_with_root, wrap, Pair};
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
    Mat3::axis_angle(h, S::from_f64(sign) * theta.sin(), theta.cos())
}

/// Joint 1 from the offset of the plane the parallel axes move in:
/// `h_2ᵀ rot(h_1, −θ_1) x = d`, subproblem 4 about `−h_1` (because
/// `rot(−h, θ) = rot(h, −θ)`), with `x` the point the parallel joints must
/// reach, relative to `o_1`, and `d = h_2ᵀ(p_23 + p_34 + …)`: rotations
/// about `h_2` leave `h_2ᵀ` alone. `theta[b]` is the shoulder branch `b`.
pub fn first_joint<S: Scalar>(h1: [f64; 3], h2: [f64; 3], x: &Vec3<S>, d: f64) -> Pair<S> {
    sp4(&c(h2), h1.map(|v| -v), x, &S::from_f64(d))
}

/// Joints 3 and 2 of two parallel axes (`h_3 = ±h_2`):
/// `rot(h_2, θ_2)(p_23 + rot(h_3, θ_3) p_34) = v`, in the plane
/// perpendicular to `h_2`. Subproblem 3 gives θ₃ (`‖a + rot(h_3, θ_3) b‖ =
/// ‖v‖` with `a`, `b`, `v` the parts of `p_23`, `p_34`, `v` perpendicular
/// to `h_2`), subproblem 1 then θ₂ for each. Returns θ₃'s pair (the elbow
/// branch) and the `(y, x)` of each θ₂ = `atan2(y, x)` ([`sp1_args`]).
pub fn elbow<S: Scalar>(
    h2: [f64; 3],
    h3: [f64; 3],
    p23: [f64; 3],
    p34: [f64; 3],
    v: &Vec3<S>,
) -> (Pair<S>, [(S, S); 2]) {
    let (a, b) = (perpendicular(p23, h2), perpendicular(p34, h2));
    let hv = c::<S>(h2).dot(v);
    let v_perp = v.sub(&c::<S>(h2).scale(&hv));
    let elbow = sp3(h3, &c(b), &c(scale(a, -1.0)), &v_perp.dot(&v_perp));
    let theta2 = elbow.theta.clone().map(|t3| {
        let arm = c::<S>(a).add(&rot(h3, &t3, 1.0).mul_vec(&c(b)));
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
pub fn wrist<S: Scalar>(ha: [f64; 3], hb: [f64; 3], hc: [f64; 3], r: &Mat3<S>) -> ([[S; 3]; 2], Option<Pair<S>>) {
    let w = r.mul_vec(&c(hc));
    let d = c::<S>(ha).dot(&w);
    let precise = dot(ha, hb).abs() <= ANGLE_TOLERANCE && dot(hc, hb).abs() <= ANGLE_TOLERANCE;
    let (betas, pair) = if precise {
        let cross = c::<S>(ha).cross(&w);
        (sp4_with_root(&c(ha), hb, &c(hc), &d, &cross.dot(&cross).sqrt()), None)
    } else {
        let pair = sp4(&c(ha), hb, &c(hc), &d);
        (pair.theta.clone(), Some(pair))
    };
    let rt_ha = r.tr_mul_vec(&c(ha));
    let v = any_perpendicular(ha);
    let solutions = betas.map(|beta| {
        let gamma = sp1(hc, &rt_ha, &rot(hb, &beta, -1.0).mul_vec(&c(ha)));
        let nv = r.mul_vec(&rot(hc, &gamma, -1.0).mul_vec(&rot(hb, &beta, -1.0).mul_vec(&c(v))));
        let alpha = c::<S>(ha).dot(&c::<S>(v).cross(&nv)).atan2(&c::<S>(v).dot(&nv));
        [alpha, beta, gamma]
    });
    (solutions, pair)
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
