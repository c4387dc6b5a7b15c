//! Small dense linear algebra, written out so the simulations need no extra
//! crate: one LU factorisation (Gaussian elimination with partial pivoting)
//! for any `N × N` matrix, giving both the solve and the determinant, and
//! the few vector helpers the experiments share.

use crate::number::max_or_nan;

/// A 6-vector.
pub type V6 = [f64; 6];
/// A 6×6 matrix, row-major.
pub type M6 = [[f64; 6]; 6];

/// The LU factorisation `P A = L U` of an `N × N` matrix by Gaussian
/// elimination with partial pivoting.
///
/// At step `c` the row with the largest `|a_rc|`, `r ≥ c`, is swapped into
/// row `c` (the first such row on ties) and `l_rc = a_rc / a_cc` times row
/// `c` is subtracted from every row `r > c` (rows with `l_rc = 0` are left
/// alone, and a zero pivot leaves its column as it is). `U` is upper
/// triangular, `L` unit lower triangular.
#[derive(Clone, Copy, Debug)]
pub struct Lu<const N: usize> {
    /// `U` on and above the diagonal, the multipliers `l_rc` of `L` below it.
    lu: [[f64; N]; N],
    /// The row swapped with row `c` at step `c`.
    swaps: [usize; N],
    /// The largest `|a_ij|` of the factored matrix.
    scale: f64,
}

impl<const N: usize> Lu<N> {
    /// Factors `a`. Never fails: whether `a` is singular is
    /// [`is_singular`](Self::is_singular)'s question.
    pub fn new(a: &[[f64; N]; N]) -> Self {
        let mut m = *a;
        let mut swaps = [0; N];
        let scale = max_abs(a.as_flattened());
        for c in 0..N {
            let p = (c..N).fold(c, |p, r| if m[r][c].abs() > m[p][c].abs() { r } else { p });
            swaps[c] = p;
            m.swap(c, p);
            if m[c][c] == 0.0 {
                continue;
            }
            for r in c + 1..N {
                let f = m[r][c] / m[c][c];
                m[r][c] = f;
                if f != 0.0 {
                    for k in c + 1..N {
                        m[r][k] -= f * m[c][k];
                    }
                }
            }
        }
        Lu { lu: m, swaps, scale }
    }

    /// `det A = (−1)^(row swaps) Π u_cc`, the product taken in pivot order;
    /// exactly 0 when a pivot is 0.
    pub fn det(&self) -> f64 {
        let mut d = 1.0;
        for c in 0..N {
            if self.swaps[c] != c {
                d = -d;
            }
            if self.lu[c][c] == 0.0 {
                return 0.0;
            }
            d *= self.lu[c][c];
        }
        d
    }

    /// Whether `A` is singular to working precision: its entries are not
    /// all finite, it is zero, or a pivot is NaN or at most `1e-14` times
    /// `A`'s largest absolute entry.
    pub fn is_singular(&self) -> bool {
        !(self.scale.is_finite() && self.scale > 0.0)
            || (0..N).any(|c| {
                let pivot = self.lu[c][c].abs();
                pivot.is_nan() || pivot <= 1e-14 * self.scale
            })
    }

    /// `x = A⁻¹ b` by forward and back substitution, unchecked: a singular
    /// `A` gives infinite or NaN entries.
    pub fn substitute(&self, b: &[f64; N]) -> [f64; N] {
        let mut x = *b;
        for c in 0..N {
            x.swap(c, self.swaps[c]);
        }
        for c in 0..N {
            for r in c + 1..N {
                let f = self.lu[r][c];
                if f != 0.0 {
                    x[r] -= f * x[c];
                }
            }
        }
        for c in (0..N).rev() {
            let mut s = x[c];
            for k in c + 1..N {
                s -= self.lu[c][k] * x[k];
            }
            x[c] = s / self.lu[c][c];
        }
        x
    }

    /// `x = A⁻¹ b`, or `None` when `A` [is singular](Self::is_singular) or
    /// an entry of `x` is not finite.
    pub fn solve(&self, b: &[f64; N]) -> Option<[f64; N]> {
        if self.is_singular() {
            return None;
        }
        let x = self.substitute(b);
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

/// Solves `a x = b` by [`Lu`]; `None` when `a` is singular to working
/// precision (see [`Lu::is_singular`]) or `x` is not finite.
pub fn solve<const N: usize>(a: &[[f64; N]; N], b: &[f64; N]) -> Option<[f64; N]> {
    Lu::new(a).solve(b)
}

/// `det a` by [`Lu`].
pub fn det<const N: usize>(a: &[[f64; N]; N]) -> f64 {
    Lu::new(a).det()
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

/// The Euclidean norm `‖x‖₂ = √(Σ xᵢ²)`.
pub fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The largest absolute entry `‖x‖∞ = maxᵢ |xᵢ|` (0 for an empty `x`; NaN
/// if any entry is NaN, so that a NaN never passes for a small value).
pub fn max_abs(x: &[f64]) -> f64 {
    max_or_nan(std::iter::once(0.0).chain(x.iter().map(|v| v.abs())))
}

/// The largest absolute difference `‖a − b‖∞ = maxᵢ |aᵢ − bᵢ|` (NaN if any
/// difference is NaN).
///
/// # Panics
///
/// When `a` and `b` differ in length.
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "max_abs_diff of slices of different lengths");
    max_abs(&a.iter().zip(b).map(|(x, y)| x - y).collect::<Vec<_>>())
}

/// The norm-wise relative difference `‖a − b‖∞ / ‖b‖∞`, or the absolute
/// difference `‖a − b‖∞` when `b` is zero.
///
/// # Panics
///
/// When `a` and `b` differ in length.
pub fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let (d, n) = (max_abs_diff(a, b), max_abs(b));
    if n == 0.0 {
        d
    } else {
        d / n
    }
}

/// The entries of a row-major matrix, row after row.
pub fn flatten<const R: usize, const C: usize>(m: &[[f64; C]; R]) -> Vec<f64> {
    m.as_flattened().to_vec()
}

/// Each component's largest absolute value over a series of 6-vectors,
/// `maxₖ |xₖᵢ|` (0 for an empty series; NaN for a component with a NaN).
pub fn peak_abs<'a>(series: impl IntoIterator<Item = &'a V6>) -> V6 {
    series.into_iter().fold([0.0; 6], |m, x| std::array::from_fn(|i| max_or_nan([m[i], x[i].abs()])))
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
        assert_eq!(det(&[[0.0; 6]; 6]), 0.0);
    }

    #[test]
    fn determinant_counts_the_row_swaps() {
        // det = 2·3·4 = 24 after two swaps: rows (2, 0, 1) of the diagonal.
        let a = [[0.0, 3.0, 0.0], [0.0, 0.0, 4.0], [2.0, 0.0, 0.0]];
        assert_eq!(det(&a), 24.0);
        let b = [[0.0, 1.0], [1.0, 0.0]];
        assert_eq!(det(&b), -1.0);
        assert_eq!(det(&[[2.0, 4.0], [1.0, 2.0]]), 0.0);
    }

    #[test]
    fn one_factorisation_solves_many_right_hand_sides() {
        let a = [[4.0, 1.0, 0.5], [1.0, 3.0, 0.25], [0.5, 0.25, 2.0]];
        let lu = Lu::new(&a);
        for b in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, -2.0, 3.0]] {
            let x = lu.solve(&b).unwrap();
            let r: Vec<f64> = (0..3).map(|i| (0..3).map(|j| a[i][j] * x[j]).sum::<f64>() - b[i]).collect();
            assert!(max_abs(&r) < 1e-15, "{r:?}");
        }
    }

    #[test]
    fn vector_helpers() {
        assert_eq!(max_abs_diff(&[1.0, -2.0], &[1.5, 1.0]), 3.0);
        assert_eq!(flatten(&[[1.0, 2.0], [3.0, 4.0]]), [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(norm(&[3.0, 4.0]), 5.0);
        let series = [[1.0, -2.0, 0.0, 0.0, 0.0, 0.0], [-3.0, 1.0, 0.0, 0.0, 0.0, 0.5]];
        assert_eq!(peak_abs(&series), [3.0, 2.0, 0.0, 0.0, 0.0, 0.5]);
        assert_eq!(max_abs(&[]), 0.0);
    }

    #[test]
    fn a_nan_is_never_a_small_deviation() {
        assert!(max_abs(&[1e-20, f64::NAN, 0.0]).is_nan());
        assert!(max_abs_diff(&[0.0, f64::NAN], &[0.0, 1.0]).is_nan());
        assert!(rel_diff(&[f64::NAN], &[1.0]).is_nan());
        let series = [[0.0; 6], [f64::NAN, 1.0, 0.0, 0.0, 0.0, 0.0], [2.0; 6]];
        let peak = peak_abs(&series);
        assert!(peak[0].is_nan() && peak[1..] == [2.0; 5], "{peak:?}");
    }
}
