//! The accumulation and the weighted least squares of [`super`].

use super::lsq::{eigen, Normal};
use super::{IdentifyError, Problem};
use kanegen_codegen::algo;
// `sign(0) = 0`, exactly as the generated code and the recursions compute it.
use kanegen_codegen::scalar::sign;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The relative eigenvalue below which a direction of the scaled normal
/// matrix counts as unexcited: `λ_k < THRESHOLD · λ_max`, i.e. a condition
/// number of the scaled regressor above `1/√THRESHOLD = 10⁵`.
pub const THRESHOLD: f64 = 1e-10;

/// The samples are summed in this many slices, one thread each, whatever
/// the machine: the rounding of the sums, and so the result, does not
/// depend on the number of cores.
pub const SLICES: usize = 4;

/// The regressor row of joint `j` at one sample over every column
/// ([`Problem::columns`]: the base parameters, then `q̇_j`, `sign(q̇_j)` per
/// joint, filled whether or not friction is identified), and its
/// right-hand side `y_j = τ_j − known joint terms` (the description's
/// friction is known unless it is identified).
pub fn row(pb: &Problem, y: &[Vec<f64>], j: usize, qd: &[f64], tau: f64, qdd: &[f64], out: &mut [f64]) -> f64 {
    let nb = pb.base.len();
    for (o, v) in out[..nb].iter_mut().zip(pb.base.kept.iter().map(|k| y[j][*k])) {
        *o = v;
    }
    out[nb..].iter_mut().for_each(|v| *v = 0.0);
    let b = &pb.mb.bodies[j];
    let mut rhs = tau - b.armature * qdd[j];
    out[nb + 2 * j] = qd[j];
    out[nb + 2 * j + 1] = sign(qd[j]);
    if !pb.friction {
        rhs -= b.friction.viscous * qd[j] + b.friction.coulomb * sign(qd[j]);
    }
    rhs
}

/// The per-joint normal equations over every sample, on `threads` threads
/// (each sums its own slice of the samples; the sums are added), counting
/// done samples into `done`.
pub fn accumulate(pb: &Problem, threads: usize, done: &AtomicUsize) -> Vec<Normal> {
    let m = pb.data.t.len();
    let n = pb.mb.dof();
    let p = pb.columns();
    let chunk = m.div_ceil(threads.max(1)).max(1);
    let parts: Vec<Vec<Normal>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..m)
            .step_by(chunk)
            .map(|lo| {
                s.spawn(move || {
                    let mut normals = vec![Normal::new(p); n];
                    let (mut phi, mut scratch) = (vec![0.0; p], Vec::with_capacity(p));
                    for k in lo..(lo + chunk).min(m) {
                        let d = &pb.data;
                        let y = algo::regressor(&pb.mb, &d.q[k], &d.qd[k], &d.qdd[k]);
                        for j in 0..n {
                            let rhs = row(pb, &y, j, &d.qd[k], d.tau[k][j], &d.qdd[k], &mut phi);
                            normals[j].add(&phi, rhs, &mut scratch);
                        }
                        if (k - lo) % 4096 == 4095 {
                            done.fetch_add(4096, Ordering::Relaxed);
                        }
                    }
                    normals
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    });
    let mut total = vec![Normal::new(p); n];
    for part in &parts {
        for (t, x) in total.iter_mut().zip(part) {
            t.merge(x);
        }
    }
    total
}

/// A solved least squares.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The unknowns: the base parameters, then `F_v, F_c` per joint.
    pub theta: Vec<f64>,
    /// Their standard deviations.
    pub sigma: Vec<f64>,
    /// The condition number of the weighted, column-scaled regressor.
    pub condition: f64,
    /// Each joint's residual RMS (N·m or N) at `theta`.
    pub rms: Vec<f64>,
    /// Each joint's noise estimate `σ_j` from the ordinary least squares
    /// (the weights are `1/σ_j`).
    pub sigma_joint: Vec<f64>,
    /// The joint weights `w_j = 1/σ_j²` of the weighted solve (σ_j floored).
    pub weights: Vec<f64>,
}

/// An unexcited direction: the unknowns it mixes, and its eigenvalue
/// relative to the largest (0 for a column that is zero in every row).
pub type Unexcited = (Vec<usize>, f64);

/// A weighted solve: `θ`, the inverse normal matrix, the condition number.
type Weighted = (Vec<f64>, Vec<Vec<f64>>, f64);

/// Solves `Σ_j w_j A_j θ = Σ_j w_j b_j`, in the columns scaled to a unit
/// diagonal: `S = D A D` with `D = diag(1/√A_kk)`, `θ = D S⁻¹ D b`. Returns
/// `θ`, `D S⁻¹ D` (the inverse normal matrix) and `√(λ_max/λ_min)` of `S`,
/// or the unexcited directions (their eigenvector's components
/// `|v_k| ≥ ½ max|v|`, with the relative eigenvalue) as an error.
fn weighted(normals: &[Normal], w: &[f64]) -> Result<Weighted, Vec<Unexcited>> {
    let p = normals[0].p;
    let mut a = vec![vec![0.0; p]; p];
    let mut b = vec![0.0; p];
    for (normal, wj) in normals.iter().zip(w) {
        for (r, row) in normal.full().iter().enumerate() {
            for c in 0..p {
                a[r][c] += wj * row[c];
            }
            b[r] += wj * normal.b[r];
        }
    }
    // A column that is zero in every row is unexcited outright; the others
    // are judged by the eigenvalues of their scaled normal matrix.
    let live: Vec<usize> = (0..p).filter(|k| a[*k][*k] > 0.0).collect();
    let mut poor: Vec<Unexcited> = (0..p).filter(|k| !live.contains(k)).map(|k| (vec![k], 0.0)).collect();
    let d: Vec<f64> = live.iter().map(|&k| 1.0 / a[k][k].sqrt()).collect();
    let s: Vec<Vec<f64>> =
        (0..live.len()).map(|r| (0..live.len()).map(|c| d[r] * a[live[r]][live[c]] * d[c]).collect()).collect();
    let (values, vectors) = eigen(&s);
    let largest = values.last().copied().unwrap_or(0.0);
    poor.extend(values.iter().zip(&vectors).filter(|(l, _)| **l < THRESHOLD * largest).map(|(l, v)| {
        let top = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        ((0..live.len()).filter(|k| v[*k].abs() >= 0.5 * top).map(|k| live[k]).collect(), l / largest)
    }));
    if !poor.is_empty() {
        return Err(poor);
    }
    // S⁻¹ = V Λ⁻¹ Vᵀ; A⁻¹ = D S⁻¹ D.
    let inverse: Vec<Vec<f64>> = (0..p)
        .map(|r| {
            (0..p)
                .map(|c| d[r] * d[c] * values.iter().zip(&vectors).map(|(l, v)| v[r] * v[c] / l).sum::<f64>())
                .collect()
        })
        .collect();
    let theta = (0..p).map(|r| (0..p).map(|c| inverse[r][c] * b[c]).sum()).collect();
    Ok((theta, inverse, (largest / values[0]).sqrt()))
}

/// Gautier's weighted least squares: the ordinary least squares first,
/// each joint's `σ_j² = ‖r_j‖² / (M − P/N)` from its residuals (floored,
/// see the code), then the rows of joint j weighted by `1/σ_j`; the covariance is
/// `σ_w² (Σ_j A_j/σ_j²)⁻¹` with `σ_w² = Σ_j ‖r_j‖²/σ_j² / (N M − P)`.
pub fn solve(pb: &Problem, normals: &[Normal]) -> Result<Solution, IdentifyError> {
    let n = normals.len();
    let p = pb.unknowns();
    let m = normals[0].rows as f64;
    let reject = |poor: Vec<Unexcited>| pb.poorly_excited(&poor);
    let (ols, _, _) = weighted(normals, &vec![1.0; n]).map_err(reject)?;
    let dof_joint = (m - p as f64 / n as f64).max(1.0);
    // The residual from the normal equations, `c − 2 θᵀb + θᵀAθ`, cannot
    // resolve less than about 1e-12 of `c = Σ y²`: σ_j is floored there (an
    // RMS of 1e-6 of the joint's torque), and at 1e-4 of the largest σ_j,
    // so that no joint's rows weigh 1e8 times another's and drown it in
    // rounding (noise-free data would otherwise get arbitrary weights).
    let sigma_joint: Vec<f64> =
        normals.iter().map(|nj| (nj.residual(&ols).max(1e-12 * nj.c) / dof_joint).sqrt()).collect();
    let largest = sigma_joint.iter().fold(0.0_f64, |a, b| a.max(*b)).max(f64::MIN_POSITIVE);
    let w: Vec<f64> = sigma_joint.iter().map(|s| 1.0 / s.max(1e-4 * largest).powi(2)).collect();
    let (theta, inverse, condition) = weighted(normals, &w).map_err(reject)?;
    let weighted_ssr: f64 = normals.iter().zip(&w).map(|(nj, wj)| wj * nj.residual(&theta)).sum();
    let sigma_w2 = weighted_ssr / (n as f64 * m - p as f64).max(1.0);
    let sigma = (0..p).map(|k| (sigma_w2 * inverse[k][k]).max(0.0).sqrt()).collect();
    let rms = normals.iter().map(|nj| (nj.residual(&theta) / m).sqrt()).collect();
    Ok(Solution { theta, sigma, condition, rms, sigma_joint, weights: w })
}
