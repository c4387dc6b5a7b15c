//! Small dense linear algebra for 6×6 systems: Gaussian elimination with
//! partial pivoting, written out so the simulations need no extra crate.

/// A 6-vector.
pub type V6 = [f64; 6];
/// A 6×6 matrix, row-major.
pub type M6 = [[f64; 6]; 6];

/// Solves `a x = b` by Gaussian elimination with partial pivoting.
///
/// Returns `None` when a pivot is zero or not finite, or smaller than
/// `1e-14` times the largest entry of `a` (the matrix is singular to
/// working precision).
pub fn solve(a: &M6, b: &V6) -> Option<V6> {
    let mut m = *a;
    let mut x = *b;
    let scale = m.iter().flatten().fold(0.0_f64, |s, v| s.max(v.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    for col in 0..6 {
        let mut piv = col;
        for row in col + 1..6 {
            if m[row][col].abs() > m[piv][col].abs() {
                piv = row;
            }
        }
        let pivot = m[piv][col].abs();
        if pivot.is_nan() || pivot <= 1e-14 * scale {
            return None;
        }
        m.swap(col, piv);
        x.swap(col, piv);
        for row in col + 1..6 {
            let f = m[row][col] / m[col][col];
            if f != 0.0 {
                for k in col..6 {
                    m[row][k] -= f * m[col][k];
                }
                x[row] -= f * x[col];
            }
        }
    }
    for col in (0..6).rev() {
        let mut s = x[col];
        for k in col + 1..6 {
            s -= m[col][k] * x[k];
        }
        x[col] = s / m[col][col];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// `a x`.
pub fn mul(a: &M6, x: &V6) -> V6 {
    let mut y = [0.0; 6];
    for (yi, row) in y.iter_mut().zip(a) {
        *yi = row.iter().zip(x).map(|(r, v)| r * v).sum();
    }
    y
}

/// `x · y`.
pub fn dot(x: &V6, y: &V6) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}

/// The largest absolute entry of `x`.
pub fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_pivoting_system() {
        // A zero on the diagonal forces a row swap.
        let mut a = [[0.0; 6]; 6];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = 1.0 / (1.0 + i as f64 + j as f64) + if i == j { 1.0 } else { 0.0 };
            }
        }
        a[0][0] = 0.0;
        let x_true = [1.0, -2.0, 3.0, -4.0, 5.0, -6.0];
        let b = mul(&a, &x_true);
        let x = solve(&a, &b).unwrap();
        for (xi, ti) in x.iter().zip(&x_true) {
            assert!((xi - ti).abs() < 1e-12, "{xi} vs {ti}");
        }
    }

    #[test]
    fn rejects_a_singular_matrix() {
        let mut a = [[1.0; 6]; 6];
        a[0][0] = 2.0;
        assert!(solve(&a, &[1.0; 6]).is_none());
        assert!(solve(&[[0.0; 6]; 6], &[1.0; 6]).is_none());
    }
}
