//! Exact derivatives for the recursions, written once over two scalars:
//! over `f64` by forward-mode dual numbers (the recursive reference), over
//! [`Sym`] by the derivative pass over the arena ([`Graph::tangent`],
//! [`Graph::jacobian`]), whose nodes are simplified and shared like any
//! other. A function to differentiate is evaluated in the scalar's
//! [`Differentiable::Tangent`]; whatever else it reads is lifted into it
//! with [`Differentiable::lift`] and held fixed.

use crate::scalar::Scalar;
use crate::sym::{Graph, Id, Sym};
use core::ops::{Add, Div, Mul, Neg, Sub};
use std::cell::RefCell;
use std::rc::Rc;

/// A scalar whose functions can be differentiated exactly.
pub trait Differentiable: Scalar {
    /// The scalar a function is evaluated in to be differentiated.
    type Tangent: Scalar;
    /// This value as a constant of the tangent scalar (held fixed).
    fn lift(&self) -> Self::Tangent;
    /// `f(x)` and its Jacobian `∂f/∂x`, a row per output, a column per
    /// element of `x`.
    fn jacobian<F: Fn(&[Self::Tangent]) -> Vec<Self::Tangent>>(f: F, x: &[Self]) -> (Vec<Self>, Vec<Vec<Self>>);
    /// `f(x)` and its directional derivative `(∂f/∂x) v`.
    fn jvp<F: Fn(&[Self::Tangent]) -> Vec<Self::Tangent>>(f: F, x: &[Self], v: &[Self]) -> (Vec<Self>, Vec<Self>);
    /// `f(x)` and its derivatives along each of `directions` (each of
    /// `x.len()` values): a row per output, a column per direction,
    /// `(∂f/∂x) d_k` in column `k`. With the unit vectors it is
    /// [`Differentiable::jacobian`]; with the columns of a chart's tangent
    /// map it is the Jacobian in the chart's coordinates (the tangent space
    /// of a floating base, [`crate::algo::floating::tangent_directions`]).
    /// `f` is evaluated once.
    fn jacobian_along<F: Fn(&[Self::Tangent]) -> Vec<Self::Tangent>>(
        f: F,
        x: &[Self],
        directions: &[Vec<Self>],
    ) -> (Vec<Self>, Vec<Vec<Self>>);
}

/// Lifts every element (see [`Differentiable::lift`]).
pub fn lift<S: Differentiable>(x: &[S]) -> Vec<S::Tangent> {
    x.iter().map(S::lift).collect()
}

/// A dual number `value + ε·tangent` with `ε² = 0`: forward-mode automatic
/// differentiation of any recursion over `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual {
    /// The value.
    pub value: f64,
    /// The derivative along the seeded direction.
    pub tangent: f64,
}

impl Add for Dual {
    type Output = Dual;
    fn add(self, o: Dual) -> Dual {
        Dual { value: self.value + o.value, tangent: self.tangent + o.tangent }
    }
}
impl Sub for Dual {
    type Output = Dual;
    fn sub(self, o: Dual) -> Dual {
        Dual { value: self.value - o.value, tangent: self.tangent - o.tangent }
    }
}
impl Mul for Dual {
    type Output = Dual;
    fn mul(self, o: Dual) -> Dual {
        Dual { value: self.value * o.value, tangent: self.tangent * o.value + self.value * o.tangent }
    }
}
impl Div for Dual {
    type Output = Dual;
    fn div(self, o: Dual) -> Dual {
        let value = self.value / o.value;
        Dual { value, tangent: (self.tangent - value * o.tangent) / o.value }
    }
}
impl Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        Dual { value: -self.value, tangent: -self.tangent }
    }
}
impl Scalar for Dual {
    fn from_f64(value: f64) -> Self {
        Dual { value, tangent: 0.0 }
    }
    fn sin(&self) -> Self {
        Dual { value: self.value.sin(), tangent: self.value.cos() * self.tangent }
    }
    fn cos(&self) -> Self {
        Dual { value: self.value.cos(), tangent: -self.value.sin() * self.tangent }
    }
    /// `d sign(x)/dx = 0` (away from 0, and taken so at 0).
    fn sign(&self) -> Self {
        Dual { value: crate::scalar::sign(self.value), tangent: 0.0 }
    }
    /// `d atan2(y, x) = (x dy − y dx)/(x² + y²)` (0 at the origin).
    fn atan2(&self, x: &Self) -> Self {
        let r2 = x.value * x.value + self.value * self.value;
        let num = x.value * self.tangent - self.value * x.tangent;
        Dual { value: crate::scalar::atan2(self.value, x.value), tangent: if r2 == 0.0 { 0.0 } else { num / r2 } }
    }
    /// `d√x = dx/(2√x)` (0 where `x ≤ 0`).
    fn sqrt(&self) -> Self {
        let value = crate::scalar::sqrt_positive(self.value);
        Dual { value, tangent: if value > 0.0 { self.tangent / (2.0 * value) } else { 0.0 } }
    }
}

impl Differentiable for f64 {
    type Tangent = Dual;
    fn lift(&self) -> Dual {
        Dual::from_f64(*self)
    }
    fn jacobian<F: Fn(&[Dual]) -> Vec<Dual>>(f: F, x: &[f64]) -> (Vec<f64>, Vec<Vec<f64>>) {
        let seeded = |k: usize| -> Vec<Dual> {
            x.iter().enumerate().map(|(i, v)| Dual { value: *v, tangent: if i == k { 1.0 } else { 0.0 } }).collect()
        };
        let columns: Vec<Vec<Dual>> = (0..x.len()).map(|k| f(&seeded(k))).collect();
        let value: Vec<f64> = match columns.first() {
            Some(c) => c.iter().map(|d| d.value).collect(),
            None => f(&lift(x)).iter().map(|d| d.value).collect(),
        };
        let rows = (0..value.len()).map(|r| columns.iter().map(|c| c[r].tangent).collect()).collect();
        (value, rows)
    }
    fn jvp<F: Fn(&[Dual]) -> Vec<Dual>>(f: F, x: &[f64], v: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let y = f(&x.iter().zip(v).map(|(x, v)| Dual { value: *x, tangent: *v }).collect::<Vec<_>>());
        (y.iter().map(|d| d.value).collect(), y.iter().map(|d| d.tangent).collect())
    }
    fn jacobian_along<F: Fn(&[Dual]) -> Vec<Dual>>(
        f: F,
        x: &[f64],
        directions: &[Vec<f64>],
    ) -> (Vec<f64>, Vec<Vec<f64>>) {
        let columns: Vec<(Vec<f64>, Vec<f64>)> = directions.iter().map(|d| Self::jvp(&f, x, d)).collect();
        let value: Vec<f64> = match columns.first() {
            Some((value, _)) => value.clone(),
            None => f(&lift(x)).iter().map(|d| d.value).collect(),
        };
        let rows = (0..value.len()).map(|r| columns.iter().map(|(_, c)| c[r]).collect()).collect();
        (value, rows)
    }
}

/// The graph the symbols live in (a new one if all are constants).
fn graph_of(x: &[Sym]) -> Rc<RefCell<Graph>> {
    x.iter().find_map(|s| s.graph().cloned()).unwrap_or_default()
}

/// Evaluates `f` on fresh inputs standing for `x`, so that whatever `f`
/// reads besides them is held fixed; returns the graph, the fresh input
/// nodes, the nodes of `x` and the outputs.
fn on_fresh_inputs<F: Fn(&[Sym]) -> Vec<Sym>>(f: F, x: &[Sym]) -> (Rc<RefCell<Graph>>, Vec<Id>, Vec<Id>, Vec<Id>) {
    let g = graph_of(x);
    let arg = g.borrow_mut().fresh_arg();
    let fresh: Vec<Sym> = (0..x.len()).map(|i| Sym::input(&g, arg, i as u16)).collect();
    let y: Vec<Id> = f(&fresh).iter().map(|s| s.id_in(&g)).collect();
    let fresh_ids = fresh.iter().map(|s| s.id_in(&g)).collect();
    let x_ids = x.iter().map(|s| s.id_in(&g)).collect();
    (g, fresh_ids, x_ids, y)
}

/// Puts `x` in place of the fresh inputs in `nodes`.
fn substituted(g: &Rc<RefCell<Graph>>, nodes: &[Id], fresh: &[Id], x: &[Id]) -> Vec<Sym> {
    let map: Vec<(Id, Id)> = fresh.iter().copied().zip(x.iter().copied()).collect();
    let ids = g.borrow_mut().substitute(nodes, &map);
    ids.into_iter().map(|id| Sym::from_id(id, g.clone())).collect()
}

impl Differentiable for Sym {
    type Tangent = Sym;
    fn lift(&self) -> Sym {
        self.clone()
    }
    fn jacobian<F: Fn(&[Sym]) -> Vec<Sym>>(f: F, x: &[Sym]) -> (Vec<Sym>, Vec<Vec<Sym>>) {
        let (g, fresh, x_ids, y) = on_fresh_inputs(f, x);
        let d = g.borrow_mut().jacobian(&y, &fresh);
        let value = substituted(&g, &y, &fresh, &x_ids);
        let rows = d.iter().map(|row| substituted(&g, row, &fresh, &x_ids)).collect();
        (value, rows)
    }
    fn jvp<F: Fn(&[Sym]) -> Vec<Sym>>(f: F, x: &[Sym], v: &[Sym]) -> (Vec<Sym>, Vec<Sym>) {
        let (g, fresh, x_ids, y) = on_fresh_inputs(f, x);
        let seeds: Vec<(Id, Id)> = fresh.iter().zip(v).map(|(f, v)| (*f, v.id_in(&g))).collect();
        let d = g.borrow_mut().tangent(&y, &seeds);
        (substituted(&g, &y, &fresh, &x_ids), substituted(&g, &d, &fresh, &x_ids))
    }
    fn jacobian_along<F: Fn(&[Sym]) -> Vec<Sym>>(
        f: F,
        x: &[Sym],
        directions: &[Vec<Sym>],
    ) -> (Vec<Sym>, Vec<Vec<Sym>>) {
        let (g, fresh, x_ids, y) = on_fresh_inputs(f, x);
        let mut all = y.clone();
        for dir in directions {
            // A zero entry of the direction seeds nothing.
            let seeds: Vec<(Id, Id)> = fresh
                .iter()
                .zip(dir)
                .filter(|(_, d)| !matches!(d, Sym::Const(c) if *c == 0.0))
                .map(|(f, d)| (*f, d.id_in(&g)))
                .collect();
            let d = g.borrow_mut().tangent(&y, &seeds);
            all.extend(d);
        }
        // One substitution for the values and every column.
        let all = substituted(&g, &all, &fresh, &x_ids);
        let (value, columns) = all.split_at(y.len());
        let rows =
            (0..y.len()).map(|r| (0..directions.len()).map(|k| columns[k * y.len() + r].clone()).collect()).collect();
        (value.to_vec(), rows)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `f(x, y) = sin(x)·y + x/y`, over any scalar.
    fn f<S: Scalar>(v: &[S]) -> Vec<S> {
        vec![v[0].sin() * v[1].clone() + v[0].clone() / v[1].clone(), v[0].clone() * v[0].clone()]
    }

    #[test]
    fn dual_numbers_give_the_exact_jacobian() {
        let (x, y) = (0.7f64, 1.9f64);
        let (value, jac) = f64::jacobian(f, &[x, y]);
        assert_eq!(value, f(&[x, y]));
        let want = [[x.cos() * y + 1.0 / y, x.sin() - x / (y * y)], [2.0 * x, 0.0]];
        for r in 0..2 {
            for c in 0..2 {
                assert!((jac[r][c] - want[r][c]).abs() < 1e-15, "({r}, {c})");
            }
        }
        let (_, d) = f64::jvp(f, &[x, y], &[0.5, -2.0]);
        assert!((d[0] - (0.5 * want[0][0] - 2.0 * want[0][1])).abs() < 1e-15);
    }

    #[test]
    fn symbolic_derivatives_equal_dual_ones_and_hold_captured_values_fixed() {
        let g = Rc::new(RefCell::new(Graph::new()));
        let (x, y) = (Sym::input(&g, 0, 0), Sym::input(&g, 0, 1));
        // d/dx of f(x, y) · y², with y² read from outside: held fixed.
        let outside = y.clone() * y.clone();
        let (value, jac) =
            Sym::jacobian(|v| f(v).into_iter().map(|e| e * outside.clone()).collect(), &[x.clone(), y.clone()]);
        let (_, d) = Sym::jvp(f, &[x, y], &[Sym::Const(1.0), Sym::Const(0.0)]);
        let ids: Vec<Id> = value.iter().chain(jac.iter().flatten()).chain(&d).map(|s| s.id_in(&g)).collect::<Vec<_>>();
        let at = [0.7, 1.9];
        let vals = g.borrow().eval(&[&at]);
        let (dv, dj) = f64::jacobian(|v| f(v).into_iter().map(|e| e * Dual::from_f64(at[1] * at[1])).collect(), &at);
        let want: Vec<f64> = dv.into_iter().chain(dj.into_iter().flatten()).collect();
        for (k, w) in want.iter().enumerate() {
            assert!((vals[ids[k].0 as usize] - w).abs() < 1e-14, "output {k}");
        }
        assert!((vals[ids[6].0 as usize] - (0.7f64.cos() * 1.9 + 1.0 / 1.9)).abs() < 1e-15);
    }

    #[test]
    fn derivatives_along_directions_are_the_jacobian_times_them() {
        let at = [0.7f64, 1.9];
        let dirs = [vec![1.0, 0.0], vec![0.5, -2.0], vec![0.0, 0.0]];
        let (value, jac) = f64::jacobian(f, &at);
        let (v, along) = f64::jacobian_along(f, &at, &dirs);
        assert_eq!(v, value);
        for r in 0..2 {
            for (k, d) in dirs.iter().enumerate() {
                let want = jac[r][0] * d[0] + jac[r][1] * d[1];
                assert!((along[r][k] - want).abs() < 1e-15, "({r}, {k})");
            }
        }
        // Over symbols, with a symbolic direction: the same numbers.
        let g = Rc::new(RefCell::new(Graph::new()));
        let (x, y) = (Sym::input(&g, 0, 0), Sym::input(&g, 0, 1));
        let sym_dirs = vec![vec![Sym::Const(1.0), Sym::Const(0.0)], vec![y.clone(), x.clone() * y.clone()]];
        let (_, rows) = Sym::jacobian_along(f, &[x, y], &sym_dirs);
        let ids: Vec<Id> = rows.iter().flatten().map(|s| s.id_in(&g)).collect();
        let vals = g.borrow().eval(&[&at]);
        let num_dirs = [vec![1.0, 0.0], vec![at[1], at[0] * at[1]]];
        let (_, want) = f64::jacobian_along(f, &at, &num_dirs);
        for (id, w) in ids.iter().zip(want.iter().flatten()) {
            assert!((vals[id.0 as usize] - w).abs() < 1e-14);
        }
    }
}
