//! The base inertial parameters: the fewest combinations of the standard
//! parameters that the torques depend on, found numerically (Gautier,
//! *Numerical calculation of the base inertial parameters of robots*,
//! J. Robot. Syst. 8(4), 1991).
//!
//! The regressor `Y` ([`crate::algo::regressor`]) of `p = 10 · dof`
//! columns is evaluated at random states and stacked into `W`. Its columns
//! are taken base to tip (a column below `1e-12` of the largest column's
//! norm is rounding noise, a parameter that moves nothing), and within a body in Khalil's order of
//! preference (the inertias `Ixx, Ixy, Ixz, Iyy, Iyz, Izz`, then the first
//! moments `mx, my, mz`, then the mass `m`, so that the masses and first
//! moments are the ones regrouped, as in Khalil & Dombre §14.5): a column
//! that is (to a relative `1e-9`) a combination of the columns kept before
//! it is dependent, `W_d = W_b β_d`, and the others are kept. Then
//! for every state `Y π = Y_b (π_b + β π_d)`: the base parameters are
//! `π_B = K π`, with `K = [I β]` (columns permuted back), and the base
//! regressor `Y_b` is the kept columns of `Y`. The rank `NB` is the number
//! of kept columns. Coefficients below `1e-10` in magnitude are rounding
//! noise and are set to zero, so each base parameter names only the
//! standard parameters it stands for, e.g. `Izz2 + 0.3276*m3 + …`.
//!
//! The decision is numerical but stable: the states are drawn from a fixed
//! seed, twice as many rows as columns, and the stacked columns are
//! orthogonalised by modified Gram–Schmidt with one re-orthogonalisation.
//! `codegen/tests/parameters.rs` checks `Y π = Y_b K π` at fresh states and
//! random `π` on the UR10 and the fixture robots, and
//! `codegen/tests/random_robots.rs` on random ones.

use crate::algo::regressor;
use crate::multibody::MultiBody;
use crate::parameters::parameter_names;
use crate::rng::SplitMix64;
use crate::scalar::Scalar;

/// A column is dependent when what is left of it after removing its
/// projection on the kept columns is below this fraction of its norm.
const DEPENDENT: f64 = 1e-9;
/// A column whose norm is below this fraction of the largest column's is
/// rounding noise: the parameter moves nothing.
const ZERO: f64 = 1e-12;
/// A coefficient of `K` below this is rounding noise: zero; one this close
/// (relatively) to an integer is that integer.
const NOISE: f64 = 1e-10;
/// The order in which a body's parameters are preferred (kept first).
const ORDER: [usize; 10] = [4, 5, 6, 7, 8, 9, 1, 2, 3, 0];

/// `value` with rounding noise removed: zero below [`NOISE`], an integer
/// when within [`NOISE`] of one (relatively).
fn snapped(value: f64) -> f64 {
    let whole = value.round();
    if value.abs() < NOISE {
        0.0
    } else if (value - whole).abs() <= NOISE * whole.abs() {
        whole
    } else {
        value
    }
}

/// The base parameters of a model: which regressor columns are kept, and
/// the combination `K` of standard parameters each stands for.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameters {
    /// The kept columns of the regressor, ascending: `Y_b = Y[:, kept]`.
    pub kept: Vec<usize>,
    /// `K` (`NB` rows, `10 · dof` columns): `π_B = K π`.
    pub combination: Vec<Vec<f64>>,
    /// Each base parameter's name: its combination of standard parameters.
    pub names: Vec<String>,
    /// How clear the rank decision was: the smallest relative residual of
    /// a kept column and the largest of a dependent one (not counting
    /// columns that are zero). A wide gap between them (the UR10: ≥ 0.5
    /// against ≤ 4e-16) means the thresholds decided nothing close.
    pub margin: (f64, f64),
}

impl BaseParameters {
    /// The base parameters of `mb` (see the module documentation).
    pub fn of(mb: &MultiBody) -> BaseParameters {
        let n = mb.dof();
        let p = 10 * n;
        if n == 0 {
            return BaseParameters { kept: Vec::new(), combination: Vec::new(), names: Vec::new(), margin: (1.0, 0.0) };
        }
        let mut rng = SplitMix64::new(0x0001_de47_1f1c_a7e5);
        // Columns of the stacked regressor W, rows = samples × joints.
        let samples = (2 * p).div_ceil(n).max(4);
        let mut columns: Vec<Vec<f64>> = vec![Vec::with_capacity(samples * n); p];
        for _ in 0..samples {
            let q = rng.vec(n, std::f64::consts::PI);
            let qd = rng.vec(n, 2.0);
            let qdd = rng.vec(n, 5.0);
            for row in regressor(mb, &q, &qd, &qdd) {
                for (c, v) in columns.iter_mut().zip(row) {
                    c.push(v);
                }
            }
        }
        // Modified Gram–Schmidt over the columns in order: basis Q of the
        // kept columns and R with W_kept = Q R.
        let mut basis: Vec<Vec<f64>> = Vec::new();
        let mut r: Vec<Vec<f64>> = Vec::new(); // r[b] = column b of R (length b + 1)
        let mut kept: Vec<usize> = Vec::new();
        let mut dependent: Vec<(usize, Vec<f64>)> = Vec::new(); // (column, its coordinates on Q)
        let largest = columns.iter().map(|c| l2(c)).fold(0.0, f64::max);
        let mut margin = (f64::INFINITY, 0.0f64);
        for c in (0..n).flat_map(|body| ORDER.map(|k| 10 * body + k)) {
            let column = &columns[c];
            let norm = l2(column);
            let mut rest = column.clone();
            let mut coords = vec![0.0; basis.len()];
            for _ in 0..2 {
                for (b, qb) in basis.iter().enumerate() {
                    let d = dot(qb, &rest);
                    coords[b] += d;
                    rest.iter_mut().zip(qb).for_each(|(x, y)| *x -= d * y);
                }
            }
            let left = l2(&rest);
            if norm <= ZERO * largest {
                dependent.push((c, coords));
            } else if left <= DEPENDENT * norm {
                margin.1 = margin.1.max(left / norm);
                dependent.push((c, coords));
            } else {
                margin.0 = margin.0.min(left / norm);
                coords.push(left);
                basis.push(rest.iter().map(|x| x / left).collect());
                r.push(coords);
                kept.push(c);
            }
        }
        // β_d = R⁻¹ (Qᵀ W_d), by back substitution.
        let nb = kept.len();
        let mut combination: Vec<Vec<f64>> = (0..nb)
            .map(|b| {
                let mut row = vec![0.0; p];
                row[kept[b]] = 1.0;
                row
            })
            .collect();
        for (c, coords) in &dependent {
            let mut beta = vec![0.0; nb];
            for b in (0..coords.len().min(nb)).rev() {
                let s = coords[b] - (b + 1..nb).map(|k| r[k][b] * beta[k]).sum::<f64>();
                beta[b] = s / r[b][b];
            }
            for (b, value) in beta.into_iter().enumerate() {
                combination[b][*c] = snapped(value);
            }
        }
        // Kept columns ascending, each row of K with its column.
        let mut order: Vec<usize> = (0..nb).collect();
        order.sort_by_key(|b| kept[*b]);
        let kept: Vec<usize> = order.iter().map(|b| kept[*b]).collect();
        let combination: Vec<Vec<f64>> = order.iter().map(|b| combination[*b].clone()).collect();
        let standard = parameter_names(mb);
        let names = combination.iter().zip(&kept).map(|(row, k)| name(row, *k, &standard)).collect();
        BaseParameters { kept, combination, names, margin }
    }

    /// `NB`, the number of base parameters (the rank of the regressor).
    pub fn len(&self) -> usize {
        self.kept.len()
    }

    /// Whether there are none (a robot whose torques no parameter moves).
    pub fn is_empty(&self) -> bool {
        self.kept.is_empty()
    }

    /// `π_B = K π` for standard parameters `pi`.
    pub fn of_parameters(&self, pi: &[f64]) -> Vec<f64> {
        self.combination.iter().map(|row| row.iter().zip(pi).map(|(k, p)| k * p).sum()).collect()
    }

    /// `π_B = K π` over any scalar: each base parameter the sum of its
    /// standard parameters times their non-zero coefficients.
    pub fn project<S: Scalar>(&self, pi: &[S]) -> Vec<S> {
        self.combination
            .iter()
            .map(|row| {
                let mut terms = row.iter().zip(pi).filter(|(k, _)| **k != 0.0).map(|(k, p)| {
                    if *k == 1.0 {
                        p.clone()
                    } else {
                        S::from_f64(*k) * p.clone()
                    }
                });
                let first = terms.next().unwrap_or_else(S::zero);
                terms.fold(first, |acc, t| acc + t)
            })
            .collect()
    }

    /// Standard parameters with these base parameters: `π_B` in the kept
    /// entries, zero elsewhere (`K π = π_B` since `K` is the identity on the
    /// kept columns).
    pub fn standard_of(&self, base: &[f64]) -> Vec<f64> {
        let p = self.combination.first().map_or(0, Vec::len);
        let mut pi = vec![0.0; p];
        for (k, v) in self.kept.iter().zip(base) {
            pi[*k] = *v;
        }
        pi
    }

    /// The base regressor row from a regressor row: the kept columns.
    pub fn columns<T: Clone>(&self, row: &[T]) -> Vec<T> {
        self.kept.iter().map(|k| row[*k].clone()).collect()
    }
}

/// `Izz2 + 0.5723*mx3 - 0.3276*m3`: a row of `K` in words, its kept
/// parameter `kept` first.
fn name(row: &[f64], kept: usize, standard: &[String]) -> String {
    let mut out = String::new();
    let terms = std::iter::once(kept).chain((0..row.len()).filter(|k| *k != kept));
    for (k, c) in terms.map(|k| (k, &row[k])).filter(|(_, c)| **c != 0.0) {
        let (sign, mag) = if *c < 0.0 { ("-", -c) } else { ("+", *c) };
        let term = if mag == 1.0 { standard[k].clone() } else { format!("{}*{}", significant(mag), standard[k]) };
        if out.is_empty() {
            out = if sign == "-" { format!("-{term}") } else { term };
        } else {
            out += &format!(" {sign} {term}");
        }
    }
    out
}

/// A positive number to six significant digits, trailing zeros dropped.
fn significant(x: f64) -> String {
    let digits = (5 - x.log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn l2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}
