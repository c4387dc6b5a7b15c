//! Angle sums, a graph-to-graph pass: the products of two rotations'
//! sines and cosines become the sine or cosine of the summed angle,
//!
//! - `cos a·cos b − sin a·sin b = cos(a + b)`,
//! - `cos a·sin b + sin a·cos b = sin(a + b)`,
//! - `cos a·cos b + sin a·sin b = cos(a − b)`,
//! - `sin a·cos b − cos a·sin b = sin(a − b)`,
//!
//! so that a chain of parallel joints (the UR10's 2, 3 and 4) costs one
//! addition per joint instead of a 2×2 rotation product, and its angles
//! (`q₂ + q₃`, `q₂ + q₃ + q₄`) are computed side by side with the joint
//! angles. Whether it pays depends on what else needs the single angles,
//! so [`crate::trace::trace`] keeps it only where it lowers the cost.

use super::{Graph, Id, Node};

/// Which of `sin` or `cos`, and of which angle.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Trig {
    Sin(Id),
    Cos(Id),
}

impl Graph {
    /// `Sin(a)` or `Cos(a)` as a [`Trig`].
    fn trig(&self, id: Id) -> Option<Trig> {
        match self.node(id) {
            Node::Sin(a) => Some(Trig::Sin(a)),
            Node::Cos(a) => Some(Trig::Cos(a)),
            _ => None,
        }
    }

    /// The two factors of a product of two sines or cosines.
    fn trig_product(&self, id: Id) -> Option<(Trig, Trig)> {
        match self.node(id) {
            Node::Mul(x, y) => Some((self.trig(x)?, self.trig(y)?)),
            _ => None,
        }
    }

    /// The angle-sum identity that `node` (with rebuilt children) is, if
    /// any: the new node, built through the simplifying constructors.
    fn angle_sum(&mut self, node: Node) -> Option<Id> {
        use Trig::{Cos, Sin};
        let (plus, l, r) = match node {
            Node::Add(l, r) => (true, l, r),
            Node::Sub(l, r) => (false, l, r),
            _ => return None,
        };
        let (p, q) = (self.trig_product(l)?, self.trig_product(r)?);
        // Both orders of each product's factors.
        let orders = |(x, y): (Trig, Trig)| [(x, y), (y, x)];
        for (p0, p1) in orders(p) {
            for (q0, q1) in orders(q) {
                let sum = match (plus, p0, p1, q0, q1) {
                    (false, Cos(a), Cos(b), Sin(c), Sin(d)) if (a, b) == (c, d) => Some((true, a, b, true)),
                    (true, Cos(a), Sin(b), Sin(c), Cos(d)) if (a, b) == (c, d) => Some((false, a, b, true)),
                    (true, Cos(a), Cos(b), Sin(c), Sin(d)) if (a, b) == (c, d) => Some((true, a, b, false)),
                    (false, Sin(a), Cos(b), Cos(c), Sin(d)) if (a, b) == (c, d) => Some((false, a, b, false)),
                    _ => None,
                };
                if let Some((cos, a, b, add)) = sum {
                    let angle = self.add_node(if add { Node::Add(a, b) } else { Node::Sub(a, b) });
                    return Some(self.add_node(if cos { Node::Cos(angle) } else { Node::Sin(angle) }));
                }
            }
        }
        None
    }

    /// `roots` rebuilt, children first, with every angle-sum identity of
    /// the module doc applied (so a rebuilt `cos(a + b)` takes part in the
    /// next one up the chain).
    pub fn fuse_angle_sums(&mut self, roots: &[Id]) -> Vec<Id> {
        self.rebuild(roots, |g, old, node| match node {
            Node::Const(_) | Node::Input { .. } => old,
            _ => g.angle_sum(node).unwrap_or_else(|| g.add_node(node)),
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::sym::{parse_sexpr, Graph};

    /// `from` with the angle sums fused is the node `to` builds.
    fn fuses_to(from: &str, to: &str) {
        let mut g = Graph::new();
        let mut names = vec!["a".to_string(), "b".to_string(), "c".to_string()];
        let f = parse_sexpr(&mut g, &mut names, from).unwrap();
        let fused = g.fuse_angle_sums(&[f])[0];
        let expected = parse_sexpr(&mut g, &mut names, to).unwrap();
        assert_eq!(fused, expected, "{from} fused is not {to}");
    }

    #[test]
    fn cos_of_a_sum() {
        fuses_to("(- (* (cos a) (cos b)) (* (sin a) (sin b)))", "(cos (+ a b))");
    }

    #[test]
    fn sin_of_a_sum_in_either_order() {
        fuses_to("(+ (* (cos a) (sin b)) (* (sin a) (cos b)))", "(sin (+ a b))");
        fuses_to("(+ (* (sin b) (cos a)) (* (cos b) (sin a)))", "(sin (+ a b))");
    }

    #[test]
    fn cos_and_sin_of_a_difference() {
        fuses_to("(+ (* (cos a) (cos b)) (* (sin a) (sin b)))", "(cos (- a b))");
        fuses_to("(- (* (sin a) (cos b)) (* (cos a) (sin b)))", "(sin (- a b))");
    }

    #[test]
    fn a_chain_of_three_rotations_is_one_angle() {
        let c_ab = "(- (* (cos a) (cos b)) (* (sin a) (sin b)))";
        let s_ab = "(+ (* (cos a) (sin b)) (* (sin a) (cos b)))";
        fuses_to(&format!("(- (* {c_ab} (cos c)) (* {s_ab} (sin c)))"), "(cos (+ (+ a b) c))");
    }

    #[test]
    fn the_difference_takes_its_sign_from_the_pattern() {
        // cos a·sin b − sin a·cos b = sin(b − a), not sin(a − b).
        fuses_to("(- (* (cos a) (sin b)) (* (sin a) (cos b)))", "(sin (- b a))");
    }

    #[test]
    fn other_products_are_left_alone() {
        // sin a·sin b − cos a·cos b is −cos(a + b): no rule makes it.
        fuses_to("(- (* (sin a) (sin b)) (* (cos a) (cos b)))", "(- (* (sin a) (sin b)) (* (cos a) (cos b)))");
        fuses_to("(- (* (cos a) (cos b)) (* (sin a) (sin c)))", "(- (* (cos a) (cos b)) (* (sin a) (sin c)))");
        fuses_to("(- (* (cos a) (cos b)) (* (sin a) b))", "(- (* (cos a) (cos b)) (* (sin a) b))");
    }

    #[test]
    fn the_fused_graph_computes_the_same_values() {
        let mut g = Graph::new();
        let mut names = vec!["a".to_string(), "b".to_string(), "c".to_string()];
        let src = "(* (+ (* (cos a) (sin b)) (* (sin a) (cos b))) (- (* (sin a) (cos c)) (* (cos a) (sin c))))";
        let f = parse_sexpr(&mut g, &mut names, src).unwrap();
        let fused = g.fuse_angle_sums(&[f])[0];
        let v = g.eval(&[&[0.3, -1.2, 2.1]]);
        let exact = (0.3f64 - 1.2).sin() * (0.3f64 - 2.1).sin();
        assert!((v[f.0 as usize] - exact).abs() < 1e-15 && (v[fused.0 as usize] - exact).abs() < 1e-15);
        assert!(g.op_count(&[fused]).arithmetic() < g.op_count(&[f]).arithmetic());
    }
}
