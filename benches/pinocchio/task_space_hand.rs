//! Task-space dynamics of a 6-dof arm assembled by hand from joint-space
//! terms, the way a user of kanegen's existing functions writes it (issue 22):
//! `M⁻¹` and `J` in, two 6×6 products, a 6×6 Cholesky inverse, then the
//! products of the full set. Plain loops over arrays, no dependencies.
//!
//! Shared by `kanegen_check.rs` (checked against Pinocchio, timed in its
//! loop) and `benches/dynamics.rs` (criterion, `ur10/task_space_*/hand`).
#![allow(dead_code)]

/// The issue's `TaskSpaceTerms` for N = 6, by hand. Units: `inertia` kg,
/// kg·m, kg·m² (rows `[v; ω]`); `bias`, `gravity` N and N·m.
#[derive(Clone, Copy, Debug)]
pub struct Terms {
    /// Λ = (J M⁻¹ Jᵀ)⁻¹.
    pub inertia: [[f64; 6]; 6],
    /// Λ (J M⁻¹ b − J̇ q̇).
    pub bias: [f64; 6],
    /// Λ J M⁻¹ g.
    pub gravity: [f64; 6],
    /// J̄ = M⁻¹ Jᵀ Λ (N × 6).
    pub dynamically_consistent_inverse: [[f64; 6]; 6],
    /// I − Jᵀ J̄ᵀ (N × N).
    pub nullspace_projector: [[f64; 6]; 6],
    /// J, as given.
    pub jacobian: [[f64; 6]; 6],
}

type M6 = [[f64; 6]; 6];

/// `a · b`.
pub fn mul(a: &M6, b: &M6) -> M6 {
    let mut c = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            c[i][j] = (0..6).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// `a · bᵀ`.
pub fn mul_t(a: &M6, b: &M6) -> M6 {
    let mut c = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            c[i][j] = (0..6).map(|k| a[i][k] * b[j][k]).sum();
        }
    }
    c
}

/// `aᵀ · b`.
pub fn t_mul(a: &M6, b: &M6) -> M6 {
    let mut c = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            c[i][j] = (0..6).map(|k| a[k][i] * b[k][j]).sum();
        }
    }
    c
}

/// `a · x`.
pub fn mul_v(a: &M6, x: &[f64; 6]) -> [f64; 6] {
    a.map(|row| (0..6).map(|k| row[k] * x[k]).sum())
}

/// The inverse of a symmetric positive definite 6×6 matrix: Cholesky
/// `A = L Lᵀ` without pivoting, `W = L⁻¹`, then `A⁻¹ = Wᵀ W` (exactly
/// symmetric). Not finite when `A` is singular.
pub fn spd_inverse(a: &M6) -> M6 {
    let mut l = [[0.0; 6]; 6];
    let mut r = [0.0; 6]; // 1 / L[j][j]
    for j in 0..6 {
        let d = a[j][j] - (0..j).map(|k| l[j][k] * l[j][k]).sum::<f64>();
        r[j] = 1.0 / d.sqrt();
        l[j][j] = d * r[j];
        for i in j + 1..6 {
            l[i][j] = (a[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>()) * r[j];
        }
    }
    let mut w = [[0.0; 6]; 6];
    for c in 0..6 {
        w[c][c] = r[c];
        for i in c + 1..6 {
            w[i][c] = -(c..i).map(|k| l[i][k] * w[k][c]).sum::<f64>() * r[i];
        }
    }
    let mut x = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in i..6 {
            x[i][j] = (j..6).map(|k| w[k][i] * w[k][j]).sum();
            x[j][i] = x[i][j];
        }
    }
    x
}

/// Λ = (J M⁻¹ Jᵀ)⁻¹, with J M⁻¹.
pub fn inertia(minv: &M6, jacobian: &M6) -> (M6, M6) {
    let jminv = mul(jacobian, minv);
    (spd_inverse(&mul_t(&jminv, jacobian)), jminv)
}

/// The full set from `M⁻¹`, `J`, `b` (bias torques, friction included),
/// `g` (gravity torques) and `J̇ q̇`.
pub fn terms(minv: &M6, jacobian: &M6, b: &[f64; 6], g: &[f64; 6], jdqd: &[f64; 6]) -> Terms {
    let (lambda, jminv) = inertia(minv, jacobian);
    let jbar = t_mul(&jminv, &lambda); // (J M⁻¹)ᵀ Λ = M⁻¹ Jᵀ Λ
    let jt_jbart = t_mul(jacobian, &transpose(&jbar));
    let mut p = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            p[i][j] = f64::from(u8::from(i == j)) - jt_jbart[i][j];
        }
    }
    let a = mul_v(&jminv, b);
    let bias = mul_v(&lambda, &core::array::from_fn(|i| a[i] - jdqd[i]));
    let gravity = mul_v(&transpose(&jbar), g);
    Terms {
        inertia: lambda,
        bias,
        gravity,
        dynamically_consistent_inverse: jbar,
        nullspace_projector: p,
        jacobian: *jacobian,
    }
}

/// `aᵀ`.
pub fn transpose(a: &M6) -> M6 {
    core::array::from_fn(|i| core::array::from_fn(|j| a[j][i]))
}
