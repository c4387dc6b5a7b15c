//! Stage 2 of the pipeline, simplification, and the symbolic engine it
//! runs in: an expression graph stored as an arena.
//!
//! Nodes live in a `Vec<Node>` addressed by [`Id`]; children always come
//! before parents. Every insertion goes through [`Graph::add_node`], which
//! first simplifies (constant folding, 0/1 identities, negation folding,
//! exact trigonometry of constants) and then hash-conses: an equal node
//! already in the arena is returned instead of a new one, so every common
//! subexpression exists once. The `HashMap` is only ever looked up, never
//! iterated, so everything built from the graph is deterministic.
//!
//! [`Sym`] is the [`Scalar`](crate::scalar::Scalar) that traces the recursions into a graph.

use crate::scalar::exact_sin_cos;
use std::collections::HashMap;

mod angles;
mod collect;
mod count;
mod diff;
mod hasher;
mod sexpr;
mod symbol;
#[cfg(test)]
mod tests;

pub use count::OpCount;
pub use sexpr::parse_sexpr;
pub use symbol::Sym;

/// Index of a node in a [`Graph`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(pub u32);

/// One operation of the expression graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, stored as its bit pattern (so `Node` can be hashed).
    Const(u64),
    /// An input: the `index`-th element of argument `arg`.
    Input {
        /// Which argument (0 for `q`, 1 for `qd`, …).
        arg: u16,
        /// Element index.
        index: u16,
    },
    /// `a + b`.
    Add(Id, Id),
    /// `a − b`.
    Sub(Id, Id),
    /// `a · b`.
    Mul(Id, Id),
    /// `a / b`.
    Div(Id, Id),
    /// `−a`.
    Neg(Id),
    /// `sin a`.
    Sin(Id),
    /// `cos a`.
    Cos(Id),
    /// `sign a`: `1`, `−1`, or `0` for `±0` and NaN ([`Scalar::sign`](crate::scalar::Scalar::sign)).
    Sign(Id),
    /// `atan2(y, x)` of `(y, x)`, with `atan2(±0, ±0) = ±0` ([`Scalar::atan2`](crate::scalar::Scalar::atan2)).
    Atan2(Id, Id),
    /// `√max(a, 0)` ([`Scalar::sqrt`](crate::scalar::Scalar::sqrt)).
    Sqrt(Id),
}

impl Node {
    /// The constant's value, if this is one.
    pub fn constant(&self) -> Option<f64> {
        match self {
            Node::Const(bits) => Some(f64::from_bits(*bits)),
            _ => None,
        }
    }
    /// The children, in order.
    pub fn children(&self) -> impl Iterator<Item = Id> {
        let (a, b) = match *self {
            Node::Const(_) | Node::Input { .. } => (None, None),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) | Node::Atan2(a, b) => {
                (Some(a), Some(b))
            }
            Node::Neg(a) | Node::Sin(a) | Node::Cos(a) | Node::Sign(a) | Node::Sqrt(a) => (Some(a), None),
        };
        a.into_iter().chain(b)
    }

    /// The same operation over the children `f` maps them to.
    pub fn with_children(self, f: impl Fn(Id) -> Id) -> Node {
        match self {
            Node::Const(_) | Node::Input { .. } => self,
            Node::Add(a, b) => Node::Add(f(a), f(b)),
            Node::Sub(a, b) => Node::Sub(f(a), f(b)),
            Node::Mul(a, b) => Node::Mul(f(a), f(b)),
            Node::Div(a, b) => Node::Div(f(a), f(b)),
            Node::Neg(a) => Node::Neg(f(a)),
            Node::Sin(a) => Node::Sin(f(a)),
            Node::Cos(a) => Node::Cos(f(a)),
            Node::Sign(a) => Node::Sign(f(a)),
            Node::Atan2(a, b) => Node::Atan2(f(a), f(b)),
            Node::Sqrt(a) => Node::Sqrt(f(a)),
        }
    }
}

fn konst(v: f64) -> Node {
    // Fold −0 into +0 so that the two never make two nodes.
    Node::Const(if v == 0.0 { 0.0f64.to_bits() } else { v.to_bits() })
}

/// The expression arena.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    memo: HashMap<Node, Id, hasher::FxBuild>,
    /// Fresh arguments handed out so far ([`Graph::fresh_arg`]).
    fresh: u16,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// The nodes, children before parents.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The node behind an id.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.0 as usize]
    }

    /// The constant behind an id, if it is one.
    pub fn constant(&self, id: Id) -> Option<f64> {
        self.node(id).constant()
    }

    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let id = Id(u32::try_from(self.nodes.len()).expect("expression graph exceeds 2^32 nodes"));
        self.nodes.push(node);
        self.memo.insert(node, id);
        id
    }

    /// Inserts a constant.
    pub fn constant_node(&mut self, v: f64) -> Id {
        self.intern(konst(v))
    }

    /// Inserts an input.
    pub fn input(&mut self, arg: u16, index: u16) -> Id {
        self.intern(Node::Input { arg, index })
    }

    fn neg_of(&self, id: Id) -> Option<Id> {
        match self.node(id) {
            Node::Neg(a) => Some(a),
            _ => None,
        }
    }

    /// Simplifies `node` and inserts it (or finds its equal). The rules,
    /// applied until none fires:
    ///
    /// - constants fold (`sin`/`cos` exactly at multiples of π/2, `sign c`,
    ///   `atan2`, `√`);
    /// - `x + 0 = x`, `x − 0 = x`, `0 − x = −x`, `x − x = 0`, `x·0 = 0`,
    ///   `x·1 = x`, `x·(−1) = −x`, `0/x = 0`, `x/1 = x`, `x/c = (1/c)·x`;
    /// - negation: `−(−x) = x`, `x + (−y) = x − y`, `(−x) + y = y − x`,
    ///   `x − (−y) = x + y`, `(−x) − y = −(x + y)`, `(−x)·y = −(x·y)`,
    ///   `c·(−x) = (−c)·x`, `(−x)/y = −(x/y)`, `sin(−x) = −sin x`, `cos(−x) = cos x`;
    /// - `c₁·(c₂·x) = (c₁c₂)·x`, `c₁·x ± c₂·x = (c₁ ± c₂)·x`, and a negative
    ///   factor moves into the sign: `x + (−c)·y = x − c·y`, `x − (−c)·y = x + c·y`;
    /// - like terms one level into a sum: `(u ± c₁·x) ± c₂·x = u ± (c₁ ± c₂)·x`,
    ///   constants alike (`(u + c₁) + c₂ = u + (c₁ + c₂)`; `sym/collect.rs`);
    /// - `y − x = −(x − y)` when `x − y` is already in the graph;
    /// - `+` and `·` are commutative: constants go first, then lower ids.
    pub fn add_node(&mut self, node: Node) -> Id {
        use Node::*;
        let k = |g: &Graph, id: Id| g.constant(id);
        match node {
            Add(a, b) => match (k(self, a), k(self, b)) {
                (Some(x), Some(y)) => self.constant_node(x + y),
                (Some(0.0), _) => b,
                (_, Some(0.0)) => a,
                _ => {
                    if let Some(nb) = self.neg_of(b) {
                        return self.add_node(Sub(a, nb));
                    }
                    if let Some(na) = self.neg_of(a) {
                        return self.add_node(Sub(b, na));
                    }
                    if let Some(r) = self.collect(1.0, a, 1.0, b).or_else(|| self.collect(1.0, b, 1.0, a)) {
                        return r;
                    }
                    match (self.scaled(a), self.scaled(b)) {
                        (Some((c1, x)), Some((c2, y))) if x == y => return self.scale(c1 + c2, x),
                        (_, Some((c, y))) if c < 0.0 => {
                            let m = self.scale(-c, y);
                            return self.add_node(Sub(a, m));
                        }
                        (Some((c, x)), _) if c < 0.0 => {
                            let m = self.scale(-c, x);
                            return self.add_node(Sub(b, m));
                        }
                        _ => {}
                    }
                    let (a, b) = self.order(a, b);
                    self.intern(Add(a, b))
                }
            },
            Sub(a, b) => match (k(self, a), k(self, b)) {
                (Some(x), Some(y)) => self.constant_node(x - y),
                (_, Some(0.0)) => a,
                (Some(0.0), _) => self.add_node(Neg(b)),
                _ if a == b => self.constant_node(0.0),
                _ => {
                    if let Some(nb) = self.neg_of(b) {
                        return self.add_node(Add(a, nb));
                    }
                    if let Some(na) = self.neg_of(a) {
                        let s = self.add_node(Add(na, b));
                        return self.add_node(Neg(s));
                    }
                    if let Some(r) = self.collect(1.0, a, -1.0, b).or_else(|| self.collect(-1.0, b, 1.0, a)) {
                        return r;
                    }
                    match (self.scaled(a), self.scaled(b)) {
                        (Some((c1, x)), Some((c2, y))) if x == y => return self.scale(c1 - c2, x),
                        (_, Some((c, y))) if c < 0.0 => {
                            let m = self.scale(-c, y);
                            return self.add_node(Add(a, m));
                        }
                        _ => {}
                    }
                    if let Some(&d) = self.memo.get(&Sub(b, a)) {
                        return self.add_node(Neg(d));
                    }
                    self.intern(Sub(a, b))
                }
            },
            Mul(a, b) => {
                let (a, b) = self.order(a, b);
                match (k(self, a), k(self, b)) {
                    (Some(x), Some(y)) => self.constant_node(x * y),
                    (Some(0.0), _) => self.constant_node(0.0),
                    (Some(1.0), _) => b,
                    (Some(-1.0), _) => self.add_node(Neg(b)),
                    (Some(c), None) => {
                        if let Some(nb) = self.neg_of(b) {
                            let c = self.constant_node(-c);
                            return self.add_node(Mul(c, nb));
                        }
                        if let Mul(x, y) = self.node(b) {
                            if let Some(c2) = self.constant(x) {
                                let cc = self.constant_node(c * c2);
                                return self.add_node(Mul(cc, y));
                            }
                        }
                        self.intern(Mul(a, b))
                    }
                    _ => match (self.neg_of(a), self.neg_of(b)) {
                        (Some(na), Some(nb)) => self.add_node(Mul(na, nb)),
                        (Some(na), None) => {
                            let m = self.add_node(Mul(na, b));
                            self.add_node(Neg(m))
                        }
                        (None, Some(nb)) => {
                            let m = self.add_node(Mul(a, nb));
                            self.add_node(Neg(m))
                        }
                        (None, None) => self.intern(Mul(a, b)),
                    },
                }
            }
            Div(a, b) => match (k(self, a), k(self, b)) {
                (Some(x), Some(y)) => self.constant_node(x / y),
                (Some(0.0), _) => self.constant_node(0.0),
                (_, Some(c)) => {
                    let inv = self.constant_node(1.0 / c);
                    self.add_node(Mul(inv, a))
                }
                _ => {
                    if let Some(na) = self.neg_of(a) {
                        let d = self.add_node(Div(na, b));
                        return self.add_node(Neg(d));
                    }
                    self.intern(Div(a, b))
                }
            },
            Neg(a) => match self.node(a) {
                Const(_) => self.constant_node(-k(self, a).unwrap_or(0.0)),
                Neg(x) => x,
                _ => self.intern(Neg(a)),
            },
            Sin(a) => match self.node(a) {
                Const(_) => self.constant_node(exact_sin_cos(k(self, a).unwrap_or(0.0)).0),
                Neg(x) => {
                    let s = self.add_node(Sin(x));
                    self.add_node(Neg(s))
                }
                _ => self.intern(Sin(a)),
            },
            Cos(a) => match self.node(a) {
                Const(_) => self.constant_node(exact_sin_cos(k(self, a).unwrap_or(0.0)).1),
                Neg(x) => self.add_node(Cos(x)),
                _ => self.intern(Cos(a)),
            },
            // No `sign(−x) = −sign x`: at x = 0 it would print −0.
            Sign(a) => match k(self, a) {
                Some(c) => self.constant_node(crate::scalar::sign(c)),
                None => self.intern(Sign(a)),
            },
            // No `atan2(−y, x) = −atan2(y, x)`: at y = ±0, x < 0 it would swap ±π.
            Atan2(y, x) => match (k(self, y), k(self, x)) {
                (Some(a), Some(b)) => self.constant_node(crate::scalar::atan2(a, b)),
                _ => self.intern(Atan2(y, x)),
            },
            Sqrt(a) => match k(self, a) {
                Some(c) => self.constant_node(crate::scalar::sqrt_positive(c)),
                None => self.intern(Sqrt(a)),
            },
            Const(_) | Input { .. } => self.intern(node),
        }
    }

    /// `c·x` as `(c, x)`, if `id` is a product with a constant factor.
    fn scaled(&self, id: Id) -> Option<(f64, Id)> {
        match self.node(id) {
            Node::Mul(c, x) => self.constant(c).map(|c| (c, x)),
            _ => None,
        }
    }

    /// Inserts `c·x`.
    fn scale(&mut self, c: f64, x: Id) -> Id {
        let c = self.constant_node(c);
        self.add_node(Node::Mul(c, x))
    }

    /// Commutative operands: a constant first, otherwise the lower id first.
    fn order(&self, a: Id, b: Id) -> (Id, Id) {
        match (self.constant(a), self.constant(b)) {
            (None, Some(_)) => (b, a),
            (Some(_), None) => (a, b),
            _ => (a.min(b), a.max(b)),
        }
    }

    /// Evaluates every node; `inputs[arg][index]` supplies the inputs.
    /// Missing inputs evaluate to NaN.
    pub fn eval(&self, inputs: &[&[f64]]) -> Vec<f64> {
        let mut v: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let x = |id: Id| v[id.0 as usize];
            let value = match *node {
                Node::Const(bits) => f64::from_bits(bits),
                Node::Input { arg, index } => {
                    inputs.get(arg as usize).and_then(|a| a.get(index as usize)).copied().unwrap_or(f64::NAN)
                }
                Node::Add(a, b) => x(a) + x(b),
                Node::Sub(a, b) => x(a) - x(b),
                Node::Mul(a, b) => x(a) * x(b),
                Node::Div(a, b) => x(a) / x(b),
                Node::Neg(a) => -x(a),
                Node::Sin(a) => x(a).sin(),
                Node::Cos(a) => x(a).cos(),
                Node::Sign(a) => crate::scalar::sign(x(a)),
                Node::Atan2(a, b) => crate::scalar::atan2(x(a), x(b)),
                Node::Sqrt(a) => crate::scalar::sqrt_positive(x(a)),
            };
            v.push(value);
        }
        v
    }

    /// Marks the nodes reachable from `roots` (dead-code elimination).
    pub fn live(&self, roots: &[Id]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        for r in roots {
            live[r.0 as usize] = true;
        }
        for i in (0..self.nodes.len()).rev() {
            if live[i] {
                for c in self.nodes[i].children() {
                    live[c.0 as usize] = true;
                }
            }
        }
        live
    }

    /// Counts the operations needed to compute `roots`.
    pub fn op_count(&self, roots: &[Id]) -> OpCount {
        self.op_count_of_live(&self.live(roots))
    }

    /// Counts the operations of the nodes marked in `live` (as
    /// [`Graph::live`] marks them).
    pub fn op_count_of_live(&self, live: &[bool]) -> OpCount {
        let mut ops = OpCount::default();
        let mut trig_args: Vec<Id> = Vec::new();
        for (node, _) in self.nodes.iter().zip(live).filter(|(_, l)| **l) {
            match *node {
                Node::Add(..) | Node::Sub(..) => ops.add += 1,
                Node::Mul(..) => ops.mul += 1,
                Node::Div(..) => ops.div += 1,
                Node::Neg(..) => ops.neg += 1,
                Node::Sin(a) | Node::Cos(a) => {
                    if !trig_args.contains(&a) {
                        trig_args.push(a);
                        ops.sin_cos += 1;
                    }
                }
                Node::Sign(..) => ops.sign += 1,
                Node::Atan2(..) => ops.atan2 += 1,
                Node::Sqrt(..) => ops.sqrt += 1,
                Node::Const(_) | Node::Input { .. } => {}
            }
        }
        ops
    }
}
