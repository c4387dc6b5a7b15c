//! The least-squares machinery of [`super`]: normal equations accumulated
//! row by row (one set per joint), and the symmetric eigenproblem they are
//! solved and judged by.

/// The normal equations of one joint's rows `φᵀ θ ≈ y`: `A = Σ φ φᵀ`,
/// `b = Σ φ y`, `c = Σ y²`, over `rows` rows. Only the upper triangle of
/// `A` is accumulated ([`Normal::full`] mirrors it).
#[derive(Clone, Debug)]
pub struct Normal {
    /// The number of unknowns.
    pub p: usize,
    /// `A`, row-major `p × p`, upper triangle.
    pub a: Vec<f64>,
    /// `b`.
    pub b: Vec<f64>,
    /// `c`.
    pub c: f64,
    /// The rows added.
    pub rows: usize,
}

impl Normal {
    /// No rows yet.
    pub fn new(p: usize) -> Normal {
        Normal { p, a: vec![0.0; p * p], b: vec![0.0; p], c: 0.0, rows: 0 }
    }

    /// Adds one row. `nonzero` is a scratch buffer; only the entries of `phi`
    /// that are not zero are multiplied (the regressor is block-triangular).
    pub fn add(&mut self, phi: &[f64], y: f64, nonzero: &mut Vec<usize>) {
        nonzero.clear();
        nonzero.extend((0..self.p).filter(|&k| phi[k] != 0.0));
        for (n, &r) in nonzero.iter().enumerate() {
            let pr = phi[r];
            let row = &mut self.a[r * self.p..(r + 1) * self.p];
            for &c in &nonzero[n..] {
                row[c] += pr * phi[c];
            }
            self.b[r] += pr * y;
        }
        self.c += y * y;
        self.rows += 1;
    }

    /// Adds another set of the same size (from another thread's rows).
    pub fn merge(&mut self, other: &Normal) {
        self.a.iter_mut().zip(&other.a).for_each(|(x, y)| *x += y);
        self.b.iter_mut().zip(&other.b).for_each(|(x, y)| *x += y);
        self.c += other.c;
        self.rows += other.rows;
    }

    /// The normal equations of the first `p` unknowns alone (the others
    /// held at zero): the leading block of `A` and `b`.
    pub fn leading(&self, p: usize) -> Normal {
        let mut a = vec![0.0; p * p];
        for r in 0..p {
            a[r * p..(r + 1) * p].copy_from_slice(&self.a[r * self.p..r * self.p + p]);
        }
        Normal { p, a, b: self.b[..p].to_vec(), c: self.c, rows: self.rows }
    }

    /// `A` with both triangles, as rows.
    pub fn full(&self) -> Vec<Vec<f64>> {
        let p = self.p;
        (0..p).map(|r| (0..p).map(|c| if c >= r { self.a[r * p + c] } else { self.a[c * p + r] }).collect()).collect()
    }

    /// The residual sum of squares `Σ (y − φᵀθ)² = c − 2 θᵀb + θᵀAθ`.
    pub fn residual(&self, theta: &[f64]) -> f64 {
        let a = self.full();
        let quad: f64 = (0..self.p).map(|r| theta[r] * (0..self.p).map(|c| a[r][c] * theta[c]).sum::<f64>()).sum();
        let lin: f64 = theta.iter().zip(&self.b).map(|(t, b)| t * b).sum();
        (self.c - 2.0 * lin + quad).max(0.0)
    }
}

/// The eigenvalues (ascending) and unit eigenvectors (`vectors[k]` for
/// `values[k]`) of a symmetric matrix, by cyclic Jacobi rotations (to
/// rounding: the sweeps stop when the off-diagonal part is below
/// `1e-15` of the norm).
pub fn eigen(m: &[Vec<f64>]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = m.len();
    let mut a: Vec<Vec<f64>> = m.to_vec();
    let mut v: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect()).collect();
    let norm: f64 = a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for _ in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |j| *j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum();
        if off.sqrt() <= 1e-15 * norm {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if a[p][q] == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|x, y| a[*x][*x].total_cmp(&a[*y][*y]));
    let values = order.iter().map(|k| a[*k][*k]).collect();
    let vectors = order.iter().map(|k| (0..n).map(|i| v[i][*k]).collect()).collect();
    (values, vectors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigen_decomposes_a_symmetric_matrix() {
        let m = vec![vec![4.0, 1.0, 0.5], vec![1.0, 3.0, -0.2], vec![0.5, -0.2, 1.0]];
        let (values, vectors) = eigen(&m);
        assert!(values[0] <= values[1] && values[1] <= values[2]);
        for (l, v) in values.iter().zip(&vectors) {
            for i in 0..3 {
                let mv: f64 = (0..3).map(|j| m[i][j] * v[j]).sum();
                assert!((mv - l * v[i]).abs() < 1e-13, "{mv} vs {}", l * v[i]);
            }
        }
        // The trace is kept.
        assert!((values.iter().sum::<f64>() - 8.0).abs() < 1e-13);
    }

    #[test]
    fn normal_equations_give_the_residual() {
        let mut n = Normal::new(2);
        let mut scratch = Vec::new();
        // y = 2 x + 1 with residuals ±0.5.
        for (x, y) in [(0.0, 1.5), (1.0, 2.5), (2.0, 5.5), (3.0, 6.5)] {
            n.add(&[1.0, x], y, &mut scratch);
        }
        let exact = [1.0, 2.0];
        assert!((n.residual(&exact) - 1.0).abs() < 1e-12, "{}", n.residual(&exact));
        assert_eq!(n.full()[1][0], n.full()[0][1]);
    }
}
