//! Physical consistency of inertial parameters: whether a parameter set can
//! be a rigid robot's, checked before identified parameters are used.
//!
//! # The pseudo-inertia
//!
//! A body's ten standard parameters `[m, m·c, I]` (kg, kg·m, kg·m², `I`
//! about the link frame's origin; [`kanegen_codegen::parameters`]) are those
//! of some mass distribution exactly when its 4×4 pseudo-inertia
//!
//! `J = [[Σ, h], [hᵀ, m]]`, `Σ = ½ tr(I) 1₃ − I`, `h = m·c`
//!
//! (`Σ = ∫ x xᵀ dm`, the second moment) is positive semi-definite (Wensing,
//! Kim & Slotine, *Linear Matrix Inequalities for Physically Consistent
//! Inertial Parameter Identification*, RA-L 3(1), 2018, eq. 6 and Thm. 1).
//! That implies `m ≥ 0` and the triangle inequalities of the principal
//! moments. The test here scales `J` by `D⁻¹ J D⁻¹`, `D = √m_s diag(r_s,
//! r_s, r_s, 1)` with the body's own mass and length scale, and then by its
//! largest entry, so that no eigenvalue test overflows (a product of
//! inertia of 1e308 is judged, not turned into infinities).
//!
//! # The mass matrix
//!
//! A file with base parameters only cannot be judged body by body (the
//! base parameters do not determine the bodies). For it, M(q) must be
//! positive definite at [`POSES`] seeded poses within the joint limits:
//! necessary, not sufficient.

use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, MultiBody};
use nalgebra::{DMatrix, Matrix4, SymmetricEigen};

/// The number of seeded poses at which M(q) is checked.
pub const POSES: usize = 1000;

/// The seed of those poses.
pub const SEED: u64 = 0x6b61_6e65;

/// A scaled pseudo-inertia eigenvalue below `−TOLERANCE` (relative to the
/// scaled matrix's largest entry) is negative, not rounding.
pub const TOLERANCE: f64 = 1e-12;

/// Why a parameter set is not a physical robot's.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Inconsistency {
    /// A body's pseudo-inertia has a negative eigenvalue.
    #[error(
        "body `{body}`: its pseudo-inertia is not positive semi-definite (smallest eigenvalue {eigenvalue:.3e} of its scaled form): no mass distribution has these parameters"
    )]
    Body {
        /// The body (its joint's name).
        body: String,
        /// The smallest eigenvalue of the scaled pseudo-inertia.
        eigenvalue: f64,
    },
    /// A parameter is not a finite number.
    #[error("body `{body}`: parameter {index} is not finite ({value})")]
    NotFinite {
        /// The body.
        body: String,
        /// Which of its ten parameters (1-based).
        index: usize,
        /// Its value.
        value: f64,
    },
    /// M(q) is not positive definite at a pose.
    #[error(
        "the mass matrix is not positive definite at q = [{}] (pose {pose} of {POSES} seeded poses within the limits): smallest eigenvalue {eigenvalue:.4e}",
        format_pose(.q)
    )]
    Pose {
        /// The pose's index among the seeded poses (1-based).
        pose: usize,
        /// The pose (rad or m).
        q: Vec<f64>,
        /// M's smallest eigenvalue there (kg·m² or kg).
        eigenvalue: f64,
    },
    /// A joint's friction or armature is negative.
    #[error("joint `{joint}`: {what} {value:.4e} is negative")]
    Drive {
        /// The joint.
        joint: String,
        /// `viscous friction`, `Coulomb friction` or `armature`.
        what: &'static str,
        /// The value.
        value: f64,
    },
}

fn format_pose(q: &[f64]) -> String {
    q.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", ")
}

/// The pseudo-inertia `J` of ten standard parameters (see the module docs).
pub fn pseudo_inertia(p: &[f64]) -> Matrix4<f64> {
    let [m, hx, hy, hz, ixx, ixy, ixz, iyy, iyz, izz] = std::array::from_fn(|k| p[k]);
    let half = 0.5 * (ixx + iyy + izz);
    Matrix4::new(half - ixx, -ixy, -ixz, hx, -ixy, half - iyy, -iyz, hy, -ixz, -iyz, half - izz, hz, hx, hy, hz, m)
}

/// The ten standard parameters of a pseudo-inertia: `I = tr(Σ) 1₃ − Σ`.
pub fn parameters_of(j: &Matrix4<f64>) -> [f64; 10] {
    let trace = j[(0, 0)] + j[(1, 1)] + j[(2, 2)];
    [
        j[(3, 3)],
        j[(0, 3)],
        j[(1, 3)],
        j[(2, 3)],
        trace - j[(0, 0)],
        -j[(0, 1)],
        -j[(0, 2)],
        trace - j[(1, 1)],
        -j[(1, 2)],
        trace - j[(2, 2)],
    ]
}

/// A body's mass and length scale `(m_s, r_s)` from reference parameters
/// `p` (kg, m): `m_s = max(m, floor)`, `r_s = max(√(tr Σ / m), 0.01 m)`, the
/// RMS distance of the mass from the frame's origin. `floor` stands in for
/// a massless body's mass.
pub fn scale(p: &[f64], floor: f64) -> (f64, f64) {
    let m = p[0];
    let trace_sigma = 0.5 * (p[4] + p[7] + p[9]);
    let r = if m > 0.0 && trace_sigma > 0.0 { (trace_sigma / m).sqrt() } else { 0.0 };
    (if m.is_finite() { m.max(floor) } else { floor }, if r.is_finite() { r.max(0.01) } else { 0.01 })
}

/// `D = √m_s diag(r_s, r_s, r_s, 1)`, the scaling of a pseudo-inertia.
pub fn scaling((m, r): (f64, f64)) -> Matrix4<f64> {
    Matrix4::from_diagonal(&nalgebra::Vector4::new(r, r, r, 1.0)) * m.sqrt()
}

/// The smallest eigenvalue of `D⁻¹ J D⁻¹ / max|entry|` (1 for a zero
/// matrix's largest entry), overflow-free for any finite `J`; `None` if an
/// entry is not finite.
pub fn smallest_scaled_eigenvalue(j: &Matrix4<f64>, d: &Matrix4<f64>) -> Option<f64> {
    let dinv = Matrix4::from_diagonal(&d.diagonal().map(|x| 1.0 / x));
    // Scale each entry before multiplying, so that nothing overflows.
    let top = j.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    if !top.is_finite() {
        return None;
    }
    let unit = if top > 0.0 { j / top } else { *j };
    let scaled = dinv * unit * dinv;
    let top2 = scaled.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let scaled = if top2 > 0.0 && top2.is_finite() { scaled / top2 } else { scaled };
    if scaled.iter().any(|x| !x.is_finite()) {
        return None;
    }
    Some(SymmetricEigen::new(scaled).eigenvalues.min())
}

/// Checks every body's ten parameters in `pi` (10 per body of `mb`): finite
/// and a positive semi-definite pseudo-inertia. The first failure, in joint
/// order.
pub fn check_bodies(mb: &MultiBody, pi: &[f64]) -> Result<(), Inconsistency> {
    for (b, p) in mb.bodies.iter().zip(pi.chunks(10)) {
        if let Some(k) = p.iter().position(|x| !x.is_finite()) {
            return Err(Inconsistency::NotFinite { body: b.name.clone(), index: k + 1, value: p[k] });
        }
        let j = pseudo_inertia(p);
        let d = scaling(scale(p, 1e-6));
        match smallest_scaled_eigenvalue(&j, &d) {
            Some(e) if e >= -TOLERANCE => {}
            Some(e) => return Err(Inconsistency::Body { body: b.name.clone(), eigenvalue: e }),
            None => return Err(Inconsistency::NotFinite { body: b.name.clone(), index: 1, value: f64::NAN }),
        }
    }
    Ok(())
}

/// Checks that every joint's friction and armature are `≥ 0`.
pub fn check_drives(mb: &MultiBody) -> Result<(), Inconsistency> {
    for b in &mb.bodies {
        for (what, value) in [
            ("viscous friction", b.friction.viscous),
            ("Coulomb friction", b.friction.coulomb),
            ("armature", b.armature),
        ] {
            if value.is_nan() || value < 0.0 {
                return Err(Inconsistency::Drive { joint: b.name.clone(), what, value });
            }
        }
    }
    Ok(())
}

/// `count` seeded poses within the joint limits (uniform; `±π` for a joint
/// without position limits).
pub fn poses(mb: &MultiBody, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64::new(seed);
    (0..count)
        .map(|_| {
            mb.bodies
                .iter()
                .map(|b| {
                    let [lo, hi] = b.limits.position.unwrap_or([-std::f64::consts::PI, std::f64::consts::PI]);
                    rng.uniform(lo, hi)
                })
                .collect()
        })
        .collect()
}

/// M(q) of `mb`, symmetrised.
fn mass_matrix(mb: &MultiBody, q: &[f64]) -> DMatrix<f64> {
    let m = algo::mass_matrix(mb, q);
    let n = m.len();
    DMatrix::from_fn(n, n, |i, j| 0.5 * (m[i][j] + m[j][i]))
}

/// The smallest eigenvalue of a mass matrix `m` (kg·m² or kg), `−∞` if it
/// is not finite.
fn smallest_eigenvalue(m: DMatrix<f64>) -> f64 {
    if m.iter().any(|x| !x.is_finite()) {
        return f64::NEG_INFINITY;
    }
    SymmetricEigen::new(m).eigenvalues.min()
}

/// M(q)'s smallest eigenvalue (kg·m² or kg), `−∞` if M is not finite.
pub fn smallest_mass_eigenvalue(mb: &MultiBody, q: &[f64]) -> f64 {
    smallest_eigenvalue(mass_matrix(mb, q))
}

/// The poses of [`poses`]`(mb, count, seed)` at which M(q) is not
/// positive definite (its Cholesky factorisation fails), with M's smallest
/// eigenvalue there: `(1-based index, q, λ_min)`.
pub fn indefinite_poses(mb: &MultiBody, count: usize, seed: u64) -> Vec<(usize, Vec<f64>, f64)> {
    poses(mb, count, seed)
        .into_iter()
        .enumerate()
        .filter_map(|(k, q)| {
            // One M per pose: factorised, and only on failure decomposed.
            let m = mass_matrix(mb, &q);
            let definite = m.iter().all(|x| x.is_finite()) && m.clone().cholesky().is_some();
            (!definite).then(|| (k + 1, q, smallest_eigenvalue(m)))
        })
        .collect()
}

/// Checks that M(q) of `mb` is positive definite at the [`POSES`] seeded
/// poses; the first failure.
pub fn check_mass_matrix(mb: &MultiBody) -> Result<(), Inconsistency> {
    match indefinite_poses(mb, POSES, SEED).into_iter().next() {
        None => Ok(()),
        Some((pose, q, eigenvalue)) => Err(Inconsistency::Pose { pose, q, eigenvalue }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kanegen_codegen::parameters::standard_parameters;
    use kanegen_codegen::{Config, Robot};

    fn ur10() -> MultiBody {
        Config::new(Robot::ur10()).multibody().unwrap()
    }

    #[test]
    fn the_pseudo_inertia_round_trips() {
        let p = [2.0, 0.1, -0.2, 0.3, 0.5, 0.01, -0.02, 0.4, 0.03, 0.3];
        let back = parameters_of(&pseudo_inertia(&p));
        for k in 0..10 {
            assert!((back[k] - p[k]).abs() < 1e-15, "{k}: {} vs {}", back[k], p[k]);
        }
    }

    #[test]
    fn the_ur10_is_consistent_and_a_flipped_inertia_is_not() {
        let mb = ur10();
        let mut pi = standard_parameters(&mb);
        assert_eq!(check_bodies(&mb, &pi), Ok(()));
        assert_eq!(check_mass_matrix(&mb), Ok(()));
        assert_eq!(check_drives(&mb), Ok(()));
        // Wrist 3's Izz below |Ixx − Iyy| breaks a triangle inequality.
        pi[59] = -0.01;
        match check_bodies(&mb, &pi) {
            Err(Inconsistency::Body { body, eigenvalue }) => {
                assert_eq!(body, "wrist3");
                assert!(eigenvalue < -1e-6, "{eigenvalue}");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_huge_product_of_inertia_is_judged_not_overflowed() {
        let mb = ur10();
        let mut pi = standard_parameters(&mb);
        pi[15] = 1e308; // Ixy of the shoulder
        let e = check_bodies(&mb, &pi).unwrap_err();
        assert!(
            matches!(&e, Inconsistency::Body { body, eigenvalue } if body == "shoulder" && *eigenvalue < -0.1),
            "{e}"
        );
        pi[15] = f64::INFINITY;
        assert!(matches!(check_bodies(&mb, &pi), Err(Inconsistency::NotFinite { index: 6, .. })));
    }

    #[test]
    fn a_negative_mass_gives_an_indefinite_mass_matrix_at_a_named_pose() {
        let mb = ur10();
        let mut pi = standard_parameters(&mb);
        // The last body with a large negative inertia about its own axis.
        pi[59] = -1.0;
        let bad = mb.with_parameters(&pi).unwrap();
        let e = check_mass_matrix(&bad).unwrap_err();
        match &e {
            Inconsistency::Pose { pose, q, eigenvalue } => {
                assert_eq!(*pose, 1, "every pose fails");
                assert_eq!(q.len(), 6);
                // By interlacing λ_min ≤ M₆₆ = Izz6 + armature ≈ −1.
                let m = algo::mass_matrix(&bad, q);
                assert!(m[5][5] < -0.99 && m[5][5] > -1.01, "{}", m[5][5]);
                assert!(*eigenvalue <= m[5][5] + 1e-12, "{eigenvalue}");
            }
            other => panic!("{other:?}"),
        }
        assert!(e.to_string().starts_with("the mass matrix is not positive definite at q = ["), "{e}");
    }

    #[test]
    fn negative_friction_names_the_joint() {
        let mut mb = ur10();
        mb.bodies[2].friction.coulomb = -0.5;
        assert_eq!(
            check_drives(&mb).unwrap_err().to_string(),
            "joint `elbow`: Coulomb friction -5.0000e-1 is negative"
        );
    }
}
