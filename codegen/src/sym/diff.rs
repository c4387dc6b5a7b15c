//! Graph-to-graph passes for derivatives: forward-mode differentiation
//! over the arena, and substitution. Every node they make goes through
//! [`Graph::add_node`], so derivatives are simplified and shared like any
//! other expression.

use super::{Graph, Id, Node};

/// The first argument number [`Graph::fresh_arg`] hands out, far above the
/// arguments of any generated function.
const FRESH_BASE: u16 = 0x8000;

impl Graph {
    /// A new argument number, never used before in this graph: the inputs
    /// of a function to be differentiated, before [`Graph::substitute`]
    /// puts the real arguments in their place.
    ///
    /// # Panics
    ///
    /// After 32,768 fresh arguments in one graph (a kanegen bug: every
    /// function to generate asks for a handful).
    pub fn fresh_arg(&mut self) -> u16 {
        let arg = FRESH_BASE.checked_add(self.fresh).expect("more than 32768 fresh arguments in one graph");
        self.fresh += 1;
        arg
    }

    /// The directional derivative of every root (forward mode): with
    /// `seeds` giving the tangent `ẋ` of each input node `x` (every other
    /// input is held fixed), returns `ṙ = Σ_x ∂r/∂x · ẋ` for each root `r`.
    /// The chain rule, node by node in arena order (children first):
    /// `(a ± b)˙ = ȧ ± ḃ`, `(ab)˙ = ȧb + aḃ`, `(a/b)˙ = (ȧ − (a/b)ḃ)/b`,
    /// `(−a)˙ = −ȧ`, `(sin a)˙ = cos a · ȧ`, `(cos a)˙ = −sin a · ȧ`,
    /// `(sign a)˙ = 0` (the derivative away from 0, taken so at 0 too),
    /// `(atan2(y, x))˙ = (x ẏ − y ẋ)/(x² + y²)`, `(√a)˙ = ȧ/(2√a)`.
    pub fn tangent(&mut self, roots: &[Id], seeds: &[(Id, Id)]) -> Vec<Id> {
        debug_assert!(seeds.iter().all(|(x, _)| matches!(self.node(*x), Node::Input { .. })), "seeds must be inputs");
        let end = roots.iter().map(|r| r.0 as usize + 1).max().unwrap_or(0);
        let live = self.live(roots);
        let mut t: Vec<Option<Id>> = vec![None; end];
        for i in 0..end {
            if !live[i] {
                continue;
            }
            let id = Id(i as u32);
            let d = |t: &[Option<Id>], a: Id| t[a.0 as usize];
            t[i] = match self.nodes[i] {
                Node::Const(_) | Node::Sign(_) => None,
                Node::Input { .. } => seeds.iter().find(|(x, _)| *x == id).map(|(_, v)| *v),
                Node::Add(a, b) => self.sum(d(&t, a), d(&t, b), false),
                Node::Sub(a, b) => self.sum(d(&t, a), d(&t, b), true),
                Node::Neg(a) => d(&t, a).map(|da| self.add_node(Node::Neg(da))),
                Node::Mul(a, b) => {
                    let left = d(&t, a).map(|da| self.add_node(Node::Mul(da, b)));
                    let right = d(&t, b).map(|db| self.add_node(Node::Mul(a, db)));
                    self.sum(left, right, false)
                }
                Node::Div(a, b) => {
                    let db = d(&t, b).map(|db| self.add_node(Node::Mul(id, db)));
                    self.sum(d(&t, a), db, true).map(|n| self.add_node(Node::Div(n, b)))
                }
                Node::Sin(a) => d(&t, a).map(|da| {
                    let c = self.add_node(Node::Cos(a));
                    self.add_node(Node::Mul(c, da))
                }),
                Node::Cos(a) => d(&t, a).map(|da| {
                    let s = self.add_node(Node::Sin(a));
                    let m = self.add_node(Node::Mul(s, da));
                    self.add_node(Node::Neg(m))
                }),
                Node::Atan2(y, x) => {
                    let dy = d(&t, y).map(|dy| self.add_node(Node::Mul(x, dy)));
                    let dx = d(&t, x).map(|dx| self.add_node(Node::Mul(y, dx)));
                    self.sum(dy, dx, true).map(|n| {
                        let (xx, yy) = (self.add_node(Node::Mul(x, x)), self.add_node(Node::Mul(y, y)));
                        let r2 = self.add_node(Node::Add(xx, yy));
                        self.add_node(Node::Div(n, r2))
                    })
                }
                Node::Sqrt(a) => d(&t, a).map(|da| {
                    let two = self.constant_node(2.0);
                    let den = self.add_node(Node::Mul(two, id));
                    self.add_node(Node::Div(da, den))
                }),
            };
        }
        roots.iter().map(|r| t[r.0 as usize].unwrap_or_else(|| self.constant_node(0.0))).collect()
    }

    /// `a ± b` of two optional tangents (`None` is zero).
    fn sum(&mut self, a: Option<Id>, b: Option<Id>, minus: bool) -> Option<Id> {
        match (a, b) {
            (None, None) => None,
            (Some(a), None) => Some(a),
            (None, Some(b)) if minus => Some(self.add_node(Node::Neg(b))),
            (None, Some(b)) => Some(b),
            (Some(a), Some(b)) => Some(self.add_node(if minus { Node::Sub(a, b) } else { Node::Add(a, b) })),
        }
    }

    /// The Jacobian `∂roots/∂wrt`, row per root, column per input node of
    /// `wrt` (the other inputs held fixed): one [`Graph::tangent`] per column.
    pub fn jacobian(&mut self, roots: &[Id], wrt: &[Id]) -> Vec<Vec<Id>> {
        let one = self.constant_node(1.0);
        let columns: Vec<Vec<Id>> = wrt.iter().map(|x| self.tangent(roots, &[(*x, one)])).collect();
        (0..roots.len()).map(|r| columns.iter().map(|c| c[r]).collect()).collect()
    }

    /// `roots` with each input node `from` replaced by the node `to`, for
    /// every pair of `map`, rebuilt through the simplifying constructors.
    pub fn substitute(&mut self, roots: &[Id], map: &[(Id, Id)]) -> Vec<Id> {
        debug_assert!(map.iter().all(|(x, _)| matches!(self.node(*x), Node::Input { .. })), "only inputs are replaced");
        self.rebuild(roots, |g, old, node| match node {
            Node::Const(_) => old,
            Node::Input { .. } => map.iter().find(|(x, _)| *x == old).map_or(old, |(_, to)| *to),
            _ => g.add_node(node),
        })
    }

    /// `roots` rebuilt children first: `build` gets each live node's old id
    /// and the node over its children's new ids, and returns its new id.
    /// The graph-to-graph passes ([`Graph::substitute`],
    /// [`Graph::fuse_angle_sums`]) are this with their own `build`.
    pub(crate) fn rebuild(&mut self, roots: &[Id], mut build: impl FnMut(&mut Graph, Id, Node) -> Id) -> Vec<Id> {
        let end = roots.iter().map(|r| r.0 as usize + 1).max().unwrap_or(0);
        let live = self.live(roots);
        let mut new: Vec<Id> = (0..end as u32).map(Id).collect();
        for i in 0..end {
            if live[i] {
                let node = self.nodes[i].with_children(|a| new[a.0 as usize]);
                new[i] = build(self, Id(i as u32), node);
            }
        }
        roots.iter().map(|r| new[r.0 as usize]).collect()
    }
}

#[cfg(test)]
mod tests {
    use crate::sym::{parse_sexpr, Graph};

    /// `d/dx from` simplifies to `to`: both sides built in one graph.
    fn derives_to(from: &str, to: &str) {
        let mut g = Graph::new();
        let mut names = vec!["x".to_string(), "y".to_string()];
        let f = parse_sexpr(&mut g, &mut names, from).unwrap();
        let x = g.input(0, 0);
        let d = g.jacobian(&[f], &[x])[0][0];
        let want = parse_sexpr(&mut g, &mut names, to).unwrap();
        assert_eq!(d, want, "d/dx `{from}` should be `{to}`; graph: {:?}", g.nodes());
    }

    macro_rules! rules {
        ($($name:ident: $from:literal => $to:literal,)*) => {
            $( #[test] fn $name() { derives_to($from, $to); } )*
        };
    }

    rules! {
        of_x: "x" => "1",
        of_other_input: "y" => "0",
        of_constant: "3" => "0",
        of_sum: "(+ x y)" => "1",
        of_difference: "(- y x)" => "-1",
        of_scaled: "(* 3 x)" => "3",
        of_product: "(* x y)" => "y",
        of_square: "(* x x)" => "(+ x x)",
        of_quotient: "(/ y x)" => "(/ (neg (* (/ y x) 1)) x)",
        of_negation: "(neg x)" => "-1",
        of_sine: "(sin x)" => "(cos x)",
        of_cosine: "(cos x)" => "(neg (sin x))",
        of_sign: "(sign x)" => "0",
        of_viscous_and_coulomb: "(+ (* 2 x) (* 3 (sign x)))" => "2",
        chain_rule: "(sin (* 2 x))" => "(* (cos (* 2 x)) 2)",
        product_rule_trig: "(* (sin x) (cos x))" => "(- (* (cos x) (cos x)) (* (sin x) (sin x)))",
    }

    #[test]
    fn substitute_replaces_inputs_and_simplifies() {
        let mut g = Graph::new();
        let mut names = vec!["x".to_string(), "y".to_string()];
        let f = parse_sexpr(&mut g, &mut names, "(+ (* x y) (sin x))").unwrap();
        let (x, zero) = (g.input(0, 0), g.constant_node(0.0));
        let got = g.substitute(&[f], &[(x, zero)])[0];
        assert_eq!(g.constant(got), Some(0.0), "x = 0 makes x·y + sin x vanish");
    }

    #[test]
    fn tangent_matches_central_difference() {
        let mut g = Graph::new();
        let mut names = vec!["x".to_string(), "y".to_string()];
        let f = parse_sexpr(&mut g, &mut names, "(/ (* (sin x) (cos y)) (+ 2 (* x y)))").unwrap();
        let (x, y) = (g.input(0, 0), g.input(0, 1));
        let (vx, vy) = (g.constant_node(0.3), g.constant_node(-0.7));
        let d = g.tangent(&[f], &[(x, vx), (y, vy)])[0];
        let at = |g: &Graph, p: [f64; 2], id| g.eval(&[&p])[id as usize];
        let (p, h) = ([0.4, 1.1], 1e-6);
        let fd =
            (at(&g, [p[0] + 0.3 * h, p[1] - 0.7 * h], f.0) - at(&g, [p[0] - 0.3 * h, p[1] + 0.7 * h], f.0)) / (2.0 * h);
        let exact = at(&g, p, d.0);
        assert!((exact - fd).abs() < 1e-9, "{exact} vs {fd}");
    }
}
