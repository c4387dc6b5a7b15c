//! The geometric subproblems of IK-Geo (Elias & Wen, "IK-Geo: Unified
//! robot inverse kinematics using subproblem decomposition", arXiv
//! 2211.05737, §III), generic over [`Scalar`] and free of value-dependent
//! branches: every root is an `atan2`, every square root is
//! [`Scalar::sqrt`] (`√max(x, 0)`), so an unreachable case stays finite and
//! gives the closest approach. The rotation axis `k` is a structural
//! constant of the arm (a unit vector); `rot(k, θ)` turns by θ about it.
//!
//! Each subproblem that can fail returns its discriminant and the scale
//! it is compared at ([`reached`]).

use super::geometry::{cross, dot};
use crate::math::Vec3;
use crate::scalar::Scalar;

/// How far below zero a discriminant may fall, relative to its scale, and
/// still count as reached: `disc ≥ −REACH_EPSILON · scale`. Rounding puts
/// a pose on the boundary of the workspace (a straight elbow, computed by
/// forward kinematics) about 1e-16 of the scale to either side; 1e-10
/// accepts that with room, and a pose that far beyond the boundary is
/// missed by about `REACH_EPSILON / 4` of the lengths involved (0.03 nm
/// at 1 m), the closest approach the clamped square root gives.
pub const REACH_EPSILON: f64 = 1e-10;

/// A subproblem's two solutions `θ±` (rad, in `[−π, π]`), its discriminant
/// and the discriminant's scale.
#[derive(Clone, Debug)]
pub struct Pair<S> {
    /// `[θ+, θ−]`.
    pub theta: [S; 2],
    /// The discriminant: ≥ 0 where there is an exact solution.
    pub disc: S,
    /// The scale [`reached`] compares the discriminant at.
    pub scale: S,
}

/// `1` if `disc ≥ −REACH_EPSILON · scale`, else `0`, exactly, and `0` for
/// NaN, from [`Scalar::sign`] alone: with `s = sign(disc + ε·scale + τ)`,
/// `(s² + s)/2` is 1 for `s = 1` and 0 for `s ∈ {0, −1}` (NaN gives
/// `s = 0`). `τ` = [`TINY`] makes a boundary `disc + ε·scale = 0` (a free
/// angle: every coefficient 0) count as reached.
pub fn reached<S: Scalar>(disc: &S, scale: &S) -> S {
    let s = (disc.clone() + S::from_f64(REACH_EPSILON) * scale.clone() + S::from_f64(TINY)).sign();
    (s.clone() * s.clone() + s) * S::from_f64(0.5)
}

/// A positive number below any discriminant that matters and a normal
/// number in `f32` too (`f32::MIN_POSITIVE` is 1.2e-38).
pub const TINY: f64 = 1e-37;

/// A constant vector.
pub fn c<S: Scalar>(v: [f64; 3]) -> Vec3<S> {
    Vec3::constant(v)
}

/// Subproblem 1 (IK-Geo eq. 3, its least-squares form): the θ that turns
/// `p1` about `k` closest to `p2`,
///
/// `θ = atan2(kᵀ(p1⊥ × p2⊥), p1⊥ᵀp2⊥)`, with `p⊥ = p − k (kᵀp)` the part
/// perpendicular to `k` (IK-Geo writes `p1ᵀp2 − (kᵀp1)(kᵀp2)`, the same
/// number; projected first, a vector nearly along `k`, as at a wrist
/// singularity, keeps its small perpendicular part to full relative
/// precision instead of losing it in `1 − 1`).
///
/// Exact when `‖p1⊥‖ = ‖p2⊥‖`; 0 when either vector lies on the axis
/// (`atan2(0, 0) = 0`).
pub fn sp1<S: Scalar>(k: [f64; 3], p1: &Vec3<S>, p2: &Vec3<S>) -> S {
    let (y, x) = sp1_args(k, p1, p2);
    y.atan2(&x)
}

/// The arguments `(y, x)` of subproblem 1's `atan2` ([`sp1`]):
/// `(sin θ, cos θ)` times `‖p1⊥‖ ‖p2⊥‖ ≥ 0`, for combining θ with other
/// angles without a `sin`/`cos` of it.
pub fn sp1_args<S: Scalar>(k: [f64; 3], p1: &Vec3<S>, p2: &Vec3<S>) -> (S, S) {
    let kc = c::<S>(k);
    let (a, b) = (p1.sub(&kc.scale(&kc.dot(p1))), p2.sub(&kc.scale(&kc.dot(p2))));
    (kc.dot(&a.cross(&b)), a.dot(&b))
}

/// Subproblem 4 (IK-Geo eq. 8–10): the θ with `hᵀ rot(k, θ) p = d`.
///
/// With `rot(k, θ) p = k kᵀp + cos θ (p − k kᵀp) + sin θ (k × p)`:
/// `A cos θ + B sin θ = e`, `A = hᵀp − (hᵀk)(kᵀp)`, `B = hᵀ(k × p)`,
/// `e = d − (hᵀk)(kᵀp)`; so `θ = atan2(B, A) ± atan2(√(A² + B² − e²), e)`,
/// computed as one `atan2` each (the angle sum by its sine and cosine
/// times `A² + B²`), in `[−π, π]`. The discriminant is `A² + B² − e²`, at
/// scale `A² + B² + e²`; below zero the root is 0 and θ the closest
/// approach, `atan2(B, A)` or that plus π.
///
/// Each root's `(cos θ, sin θ)` comes from its `atan2` arguments, without
/// a `sin`/`cos` of θ ([`Turns`]).
pub fn sp4<S: Scalar>(h: &Vec3<S>, k: [f64; 3], p: &Vec3<S>, d: &S) -> Turns<S> {
    sp4_with_root(h, k, p, d, None)
}

/// Subproblem 4, with the root `√(A² + B² − e²)` given where it is known
/// better than by the difference (see [`super::parts::wrist`]; the
/// discriminant is then not used), else [`sp4`].
pub fn sp4_with_root<S: Scalar>(h: &Vec3<S>, k: [f64; 3], p: &Vec3<S>, d: &S, root: Option<&S>) -> Turns<S> {
    let kc = c::<S>(k);
    let hk_kp = h.dot(&kc) * kc.dot(p);
    let a = h.dot(p) - hk_kp.clone();
    let b = h.dot(&kc.cross(p));
    let e = d.clone() - hk_kp;
    let (aa, ee) = (a.clone() * a.clone() + b.clone() * b.clone(), e.clone() * e.clone());
    let disc = aa.clone() - ee.clone();
    let root = root.cloned().unwrap_or_else(|| disc.sqrt());
    let args = angle_args(&a, &b, &e, &root);
    // Both arguments' length is √((A² + B²)(e² + root²)).
    let scale = unit_scale(aa.clone() * (ee.clone() + root.clone() * root));
    let cos_sin = args.clone().map(|(y, x)| scale.apply(&y, &x));
    let theta = args.map(|(y, x)| y.atan2(&x));
    Turns { pair: Pair { theta, disc, scale: aa + ee }, cos_sin }
}

/// `atan2(B, A) ± atan2(root, e) = atan2(B e ± A root, A e ∓ B root)`: the
/// `(y, x)` arguments of both roots of subproblem 4.
fn angle_args<S: Scalar>(a: &S, b: &S, e: &S, root: &S) -> [(S, S); 2] {
    let (be, ar) = (b.clone() * e.clone(), a.clone() * root.clone());
    let (ae, br) = (a.clone() * e.clone(), b.clone() * root.clone());
    [(be.clone() + ar.clone(), ae.clone() - br.clone()), (be - ar, ae + br)]
}

/// [`sp4`] (or [`sp4_with_root`]) for `h` and `p` fixed vectors of the
/// arm, only `d` varying (the elbow's subproblem 3, the wrist's β): `A`
/// and `B` are numbers then, and so is `ρ² = A² + B²`, which is the
/// length² of the `atan2` arguments wherever the pair is reached (`e² +
/// root² = ρ²`). So `(cos θ, sin θ)` = arguments / ρ²: no `sqrt`, no
/// division. Where the pair is not reached (`root = 0`, `|e| > ρ`) the
/// pair is `|e|/ρ > 1` long: the slot is `Unreachable`, and its later
/// joints follow from that longer pair (finite).
///
/// `None` for `ρ² ≤ 1e-12`, where `A cos θ + B sin θ` hardly depends on θ
/// (no arm the classifier passes has that); [`sp4`] then.
pub fn sp4_fixed<S: Scalar>(h: [f64; 3], k: [f64; 3], p: [f64; 3], d: &S, root: Option<&S>) -> Option<Turns<S>> {
    let hk_kp = dot(h, k) * dot(k, p);
    let (a, b) = (dot(h, p) - hk_kp, dot(h, cross(k, p)));
    let rho2 = a * a + b * b;
    if rho2 <= 1e-12 {
        return None;
    }
    let e = d.clone() - S::from_f64(hk_kp);
    let ee = e.clone() * e.clone();
    let disc = S::from_f64(rho2) - ee.clone();
    let root = root.cloned().unwrap_or_else(|| disc.sqrt());
    let theta = angle_args(&S::from_f64(a), &S::from_f64(b), &e, &root).map(|(y, x)| y.atan2(&x));
    // The same arguments over ρ², with 1/ρ² folded into A and B.
    let cos_sin = angle_args(&S::from_f64(a / rho2), &S::from_f64(b / rho2), &e, &root).map(|(y, x)| (x, y));
    Some(Turns { pair: Pair { theta, disc, scale: S::from_f64(rho2) + ee }, cos_sin })
}

/// Subproblem 3 with `p1`, `p2` fixed vectors ([`sp3`], [`sp4_fixed`]).
pub fn sp3_fixed<S: Scalar>(k: [f64; 3], p1: [f64; 3], p2: [f64; 3], d_squared: &S) -> Turns<S> {
    let d = (S::from_f64(dot(p1, p1) + dot(p2, p2)) - d_squared.clone()) * S::from_f64(0.5);
    sp4_fixed(p2, k, p1, &d, None).unwrap_or_else(|| sp4(&c(p2), k, &c(p1), &d))
}

/// A subproblem's [`Pair`] with each root's `(cos θ, sin θ)`, from the
/// root's `atan2(y, x)` arguments scaled to unit length ([`unit()`]): one
/// `sqrt` and one division for the pair (folded away where the arm fixes
/// the scale, as in the elbow's subproblem 3), instead of a `sin` and a
/// `cos` that would wait for the `atan2`.
#[derive(Clone, Debug)]
pub struct Turns<S> {
    /// The roots, discriminant and scale.
    pub pair: Pair<S>,
    /// `[(cos θ+, sin θ+), (cos θ−, sin θ−)]`.
    pub cos_sin: [(S, S); 2],
}

/// `1/√n` for `n = x² + y²` of `atan2(y, x)`'s arguments, and whether
/// `n = 0`, without a branch ([`unit()`]).
struct UnitScale<S> {
    inv: S,
    zero: S,
}

/// With `s = sign n` (1, or 0 for `n = 0`): `inv = 1/√(n + 1 − s)`,
/// `zero = 1 − s`.
fn unit_scale<S: Scalar>(n: S) -> UnitScale<S> {
    let zero = S::one() - n.sign();
    UnitScale { inv: S::one() / (n + zero.clone()).sqrt(), zero }
}

impl<S: Scalar> UnitScale<S> {
    fn apply(&self, y: &S, x: &S) -> (S, S) {
        (x.clone() * self.inv.clone() + self.zero.clone(), y.clone() * self.inv.clone())
    }
}

/// `(cos θ, sin θ)` of `θ = atan2(y, x)` without a `sin` or `cos`: `(x,
/// y)/√(x² + y²)`, and `(1, 0)` for `(0, 0)`, as `atan2(0, 0) = 0` (the
/// `sign` of `x² + y²` selects it, so an underflowing `x² + y²` counts
/// as 0 too).
pub fn unit<S: Scalar>(y: &S, x: &S) -> (S, S) {
    unit_scale(x.clone() * x.clone() + y.clone() * y.clone()).apply(y, x)
}

/// Subproblem 3 (IK-Geo eq. 7), `‖rot(k, θ) p1 − p2‖ = d`, given `d²`:
/// with `‖rot(k, θ)p1 − p2‖² = ‖p1‖² + ‖p2‖² − 2 p2ᵀ rot(k, θ) p1`, it is
/// subproblem 4 with `h = p2`, `p = p1`, `d' = (‖p1‖² + ‖p2‖² − d²)/2`.
pub fn sp3<S: Scalar>(k: [f64; 3], p1: &Vec3<S>, p2: &Vec3<S>, d_squared: &S) -> Turns<S> {
    let d = (p1.dot(p1) + p2.dot(p2) - d_squared.clone()) * S::from_f64(0.5);
    sp4(p2, k, p1, &d)
}

/// `x` wrapped into `[−π, π]` without a branch: `atan2(sin x, cos x)`.
pub fn wrap<S: Scalar>(x: &S) -> S {
    x.sin().atan2(&x.cos())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ik::geometry::{dot, mat_vec, normalize, rotation};
    use crate::rng::SplitMix64;

    fn v(a: [f64; 3]) -> Vec3<f64> {
        Vec3(a)
    }

    #[test]
    fn sp1_recovers_the_angle() {
        let mut rng = SplitMix64::new(1);
        for _ in 0..1000 {
            let k = normalize(rng.array(1.0));
            let p1 = rng.array(1.0);
            let theta = rng.uniform(-3.1, 3.1);
            let p2 = mat_vec(&rotation(k, theta), p1);
            let got = sp1(k, &v(p1), &v(p2));
            assert!((got - theta).abs() < 1e-12, "{got} vs {theta}");
        }
    }

    #[test]
    fn sp4_and_sp3_find_both_roots_and_flag_the_unreachable() {
        let mut rng = SplitMix64::new(2);
        for _ in 0..1000 {
            let (k, h, p) = (normalize(rng.array(1.0)), rng.array(1.0), rng.array(1.0));
            let theta = rng.uniform(-3.1, 3.1);
            let d = dot(h, mat_vec(&rotation(k, theta), p));
            let pair = sp4(&v(h), k, &v(p), &d).pair;
            assert_eq!(reached(&pair.disc, &pair.scale), 1.0);
            for t in &pair.theta {
                let back = dot(h, mat_vec(&rotation(k, *t), p));
                assert!((back - d).abs() < 1e-12, "{back} vs {d}");
            }
            assert!(pair.theta.iter().any(|t| (t - theta).abs() < 1e-6));
            // SP3 with the same data.
            let (p1, p2) = (p, h);
            let dist2 = {
                let x = mat_vec(&rotation(k, theta), p1);
                (0..3).map(|i| (x[i] - p2[i]).powi(2)).sum::<f64>()
            };
            let pair = sp3(k, &v(p1), &v(p2), &dist2).pair;
            assert!(pair.theta.iter().any(|t| (t - theta).abs() < 1e-6));
            // Beyond reach: flagged, finite, the closest approach.
            let far = sp4(&v(h), k, &v(p), &(d.abs() + 10.0)).pair;
            assert_eq!(reached(&far.disc, &far.scale), 0.0);
            assert!(far.theta.iter().all(|t| t.is_finite()));
        }
    }

    #[test]
    fn reached_is_exactly_zero_or_one() {
        assert_eq!(reached(&0.0, &1.0), 1.0);
        assert_eq!(reached(&-0.5e-10, &1.0), 1.0);
        assert_eq!(reached(&-2e-10, &1.0), 0.0);
        assert_eq!(reached(&3.0, &1.0), 1.0);
        assert_eq!(reached(&0.0, &0.0), 1.0);
        assert_eq!(reached(&f64::NAN, &1.0), 0.0);
        assert!((wrap(&(3.0 * std::f64::consts::PI / 2.0)) + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }
}
