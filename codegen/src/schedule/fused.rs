//! Fused multiply–adds ([`Config::fused_multiply_add`](crate::Config::fused_multiply_add)):
//! which sums a printer writes as one `fma(a, b, c)`, `a · b + c` rounded
//! once (IEEE 754 `fusedMultiplyAdd`). One rule for every printer, so the
//! Rust and the C functions stay the same bit for bit.
//!
//! A sum or difference fuses with a product that is inlined into it (used
//! once, so not bound to a name: fusing a bound product would compute it
//! twice):
//!
//! | node | fused |
//! |---|---|
//! | `a·b + c`, `c + a·b` | `fma(a, b, c)` |
//! | `a·b − c` | `fma(a, b, −c)` |
//! | `c − a·b` | `fma(−a, b, c)` |
//!
//! The left operand is tried first. Negation is exact, so each form is
//! `a · b ± c` with one rounding. The graph is unchanged: the rule is how
//! the schedule's nodes are spelled, and [`count`] how many it fuses.

use super::{Name, Schedule};
use crate::sym::{Graph, Id, Node};

/// `fma(±a, b, ±c)`: a sum written as one fused multiply–add.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MulAdd {
    /// The product's left factor.
    pub a: Id,
    /// The product's right factor.
    pub b: Id,
    /// The addend.
    pub c: Id,
    /// Whether the product is subtracted (`c − a·b`: `a` is negated).
    pub negate_product: bool,
    /// Whether the addend is subtracted (`a·b − c`).
    pub negate_addend: bool,
}

/// The fused form of node `id`, if it has one: `id` a sum or difference
/// of which an operand is a product not bound to a name.
pub fn mul_add(graph: &Graph, names: &[Option<Name>], id: Id) -> Option<MulAdd> {
    let product = |x: Id| match graph.node(x) {
        Node::Mul(a, b) if names[x.0 as usize].is_none() => Some((a, b)),
        _ => None,
    };
    let form = |(a, b): (Id, Id), c: Id, negate_product: bool, negate_addend: bool| MulAdd {
        a,
        b,
        c,
        negate_product,
        negate_addend,
    };
    match graph.node(id) {
        Node::Add(l, r) => match (product(l), product(r)) {
            (Some(p), _) => Some(form(p, r, false, false)),
            (None, Some(p)) => Some(form(p, l, false, false)),
            (None, None) => None,
        },
        Node::Sub(l, r) => match (product(l), product(r)) {
            (Some(p), _) => Some(form(p, r, false, true)),
            (None, Some(p)) => Some(form(p, l, true, false)),
            (None, None) => None,
        },
        _ => None,
    }
}

/// How many of the schedule's live sums the rule fuses: each saves one
/// rounding and one instruction (an add and a mul become one FMA).
pub fn count(schedule: &Schedule) -> usize {
    let graph = &schedule.traced.graph;
    (0..graph.nodes().len())
        .filter(|&i| schedule.live[i] && mul_add(graph, &schedule.names, Id(i as u32)).is_some())
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::parse_sexpr;

    /// The graph of `src` (symbols `a`, `b`, … are `q[0]`, `q[1]`, …) and its root.
    fn graph(src: &str) -> (Graph, Id) {
        let mut g = Graph::new();
        let root = parse_sexpr(&mut g, &mut Vec::new(), src).unwrap();
        (g, root)
    }

    #[test]
    fn an_inlined_product_fuses_into_its_sum_and_a_bound_one_does_not() {
        let (g, root) = graph("(- (+ a (* b c)) (* d e))");
        let mut names = vec![None; g.nodes().len()];
        let Node::Sub(sum, p2) = g.node(root) else { panic!("a difference") };
        let input = |index| Node::Input { arg: 0, index };
        let fused = |names: &[Option<Name>], id| mul_add(&g, names, id);
        let d = fused(&names, root).unwrap();
        assert_eq!((d.c, d.negate_product, d.negate_addend), (sum, true, false));
        assert_eq!([g.node(d.a), g.node(d.b)], [input(3), input(4)]);
        let Some(MulAdd { c, negate_product: false, negate_addend: false, .. }) = fused(&names, sum) else {
            panic!("a + b·c fuses")
        };
        assert_eq!(g.node(c), input(0));
        assert_eq!(fused(&names, p2), None, "a product alone is not a sum");
        // A bound product is computed once and read by name: not fused.
        names[p2.0 as usize] = Some(Name::Temp(0));
        assert_eq!(fused(&names, root), None);
    }

    #[test]
    fn a_product_on_the_left_is_fused_first_and_subtracts_the_addend() {
        let (g, root) = graph("(- (* a b) (* c d))");
        let names = vec![None; g.nodes().len()];
        let Node::Sub(_, r) = g.node(root) else { panic!("a difference") };
        let fused = mul_add(&g, &names, root).unwrap();
        assert_eq!((fused.c, fused.negate_product, fused.negate_addend), (r, false, true));
        assert_eq!([g.node(fused.a), g.node(fused.b)], [0, 1].map(|index| Node::Input { arg: 0, index }));
    }
}
