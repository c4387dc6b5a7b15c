//! Hints printed after a fit: residuals that show a pattern the model
//! left out.
//!
//! Without `--friction`, the description's friction is subtracted. If the
//! arm has more (or other) friction, joint j's residual `r_j` correlates
//! with `q̇_j` or `sign(q̇_j)`. The correlation `ρ = (r·u) / (‖r‖ ‖u‖)` comes
//! from the normal equations alone, whose extra columns hold `u` ([`super::
//! Problem::columns`]): `r·u = b_u − A_{u,·} θ`, `‖r‖² = c − 2θᵀb + θᵀAθ`,
//! `‖u‖² = A_uu`. White noise gives `|ρ| ≈ 1/√M`; a hint needs
//! `|ρ| ≥` [`CORRELATION`].

use super::lsq::Normal;
use super::Problem;

/// The smallest `|ρ|` that earns a hint.
pub const CORRELATION: f64 = 0.2;

/// The correlation of joint `j`'s residual at `theta` with column `u` of
/// its normal equations `normal` (over every column).
pub fn correlation(normal: &Normal, theta: &[f64], u: usize) -> f64 {
    let full = normal.full();
    let p = theta.len();
    let ru = normal.b[u] - (0..p).map(|c| full[u][c] * theta[c]).sum::<f64>();
    let rr = normal.leading(p).residual(theta);
    let uu = full[u][u];
    if rr > 0.0 && uu > 0.0 {
        ru / (rr * uu).sqrt()
    } else {
        0.0
    }
}

/// Joint ranges as `1–3, 5`.
fn ranges(joints: &[usize]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut k = 0;
    while k < joints.len() {
        let start = joints[k];
        while k + 1 < joints.len() && joints[k + 1] == joints[k] + 1 {
            k += 1;
        }
        parts.push(if joints[k] == start {
            format!("{}", start + 1)
        } else {
            format!("{}–{}", start + 1, joints[k] + 1)
        });
        k += 1;
    }
    parts.join(", ")
}

/// The hint of a fit without `--friction`, or nothing: the joints whose
/// residuals correlate with `sign(q̇)` or `q̇`.
pub fn friction(pb: &Problem, all: &[Normal], theta: &[f64]) -> String {
    let nb = pb.base.len();
    let mut out = String::new();
    for (offset, what) in [(1, "sign(qd)"), (0, "qd")] {
        let joints: Vec<usize> = (0..pb.mb.dof())
            .filter(|&j| correlation(&all[j], theta, nb + 2 * j + offset).abs() >= CORRELATION)
            .collect();
        if !joints.is_empty() {
            let rho: Vec<String> =
                joints.iter().map(|&j| format!("{:.2}", correlation(&all[j], theta, nb + 2 * j + offset))).collect();
            out.push_str(&format!(
                "hint: the residuals correlate with {what} on joint{} {} (ρ = {}): try --friction\n",
                if joints.len() > 1 { "s" } else { "" },
                ranges(&joints),
                rho.join(", ")
            ));
            break;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_ranges_are_compact() {
        assert_eq!(ranges(&[0, 1, 2, 4]), "1–3, 5");
        assert_eq!(ranges(&[3]), "4");
    }

    #[test]
    fn a_residual_along_a_column_correlates_fully() {
        // One unknown (column 0 = 1) and an extra column u = (1, −1, 1, −1):
        // y = 2 + 0.5 u leaves the residual 0.5 u at θ = 2.
        let mut n = Normal::new(2);
        let mut scratch = Vec::new();
        for u in [1.0, -1.0, 1.0, -1.0] {
            n.add(&[1.0, u], 2.0 + 0.5 * u, &mut scratch);
        }
        assert!((correlation(&n, &[2.0], 1) - 1.0).abs() < 1e-12);
        let mut clean = Normal::new(2);
        for u in [1.0, -1.0, 1.0, -1.0] {
            clean.add(&[1.0, u], 2.001, &mut scratch);
        }
        assert!(correlation(&clean, &[2.0], 1).abs() < 1e-9);
    }
}
