//! Collecting like terms one level into a sum: the rule of
//! [`Graph::add_node`] that sees `(u ± c₁·x) ± c₂·x = u ± (c₁ ± c₂)·x` and
//! `(u ± c₁) ± c₂ = u ± (c₁ ± c₂)` (constants are the terms of `1`), which
//! the recursions produce wherever one quantity is added in two places.

use super::{Graph, Id, Node};

/// A term `c·x` of a sum: its coefficient and what it multiplies (`None`
/// for a constant).
type Term = (f64, Option<Id>);

impl Graph {
    /// `id` as a term: `c·x` is `(c, x)`, a constant `c` is `(c, None)`,
    /// anything else `x` is `(1, x)`.
    fn term(&self, id: Id) -> Term {
        match self.node(id) {
            Node::Const(bits) => (f64::from_bits(bits), None),
            Node::Mul(c, x) => match self.constant(c) {
                Some(c) => (c, Some(x)),
                None => (1.0, Some(id)),
            },
            _ => (1.0, Some(id)),
        }
    }

    /// `k·x` for a term's coefficient and what it multiplies.
    fn make_term(&mut self, k: f64, x: Option<Id>) -> Id {
        match x {
            Some(x) => self.scale(k, x),
            None => self.constant_node(k),
        }
    }

    /// `s_sum·sum + s_term·term`, with its like terms collected, if `sum`
    /// is a sum or difference one of whose operands is like `term` (the
    /// same `x`, or both constants). `s_sum`, `s_term` are `±1`.
    pub(super) fn collect(&mut self, s_sum: f64, sum: Id, s_term: f64, term: Id) -> Option<Id> {
        let (u, v, s_v) = match self.node(sum) {
            Node::Add(u, v) => (u, v, 1.0),
            Node::Sub(u, v) => (u, v, -1.0),
            _ => return None,
        };
        let (ct, xt) = self.term(term);
        if xt == Some(sum) {
            return None;
        }
        // The operand like the term, with its sign in the sum, and the other.
        let (like, s_like, rest, s_rest) = if self.term(v).1 == xt {
            (v, s_v, u, 1.0)
        } else if self.term(u).1 == xt {
            (u, 1.0, v, s_v)
        } else {
            return None;
        };
        let (cl, _) = self.term(like);
        let k = s_sum * s_like * cl + s_term * ct;
        let s_rest = s_sum * s_rest;
        let combined = self.make_term(k, xt);
        Some(if s_rest > 0.0 {
            self.add_node(Node::Add(rest, combined))
        } else {
            self.add_node(Node::Sub(combined, rest))
        })
    }
}
