//! The simplification rules of [`Graph::add_node`], one line each, and
//! the engine's evaluation and counting.

use super::*;

/// Both sides are built in one graph through the simplifying
/// constructors; a rule holds when they hash-cons to the same node.
fn rewrites_to(from: &str, to: &str) {
    let mut g = Graph::new();
    let mut names = Vec::new();
    let a = parse_sexpr(&mut g, &mut names, from).unwrap();
    let b = parse_sexpr(&mut g, &mut names, to).unwrap();
    assert_eq!(a, b, "`{from}` should simplify to `{to}`; graph: {:?}", g.nodes());
}

macro_rules! rules {
    ($($name:ident: $from:literal => $to:literal,)*) => {
        $( #[test] fn $name() { rewrites_to($from, $to); } )*
    };
}

rules! {
    mul_one: "(* x 1)" => "x",
    mul_one_left: "(* 1 x)" => "x",
    mul_zero: "(* x 0)" => "0",
    mul_minus_one: "(* x -1)" => "(neg x)",
    add_zero: "(+ x 0)" => "x",
    add_zero_left: "(+ 0 x)" => "x",
    sub_zero: "(- x 0)" => "x",
    zero_sub: "(- 0 x)" => "(neg x)",
    sub_self: "(- x x)" => "0",
    neg_neg: "(neg (neg x))" => "x",
    add_neg: "(+ x (neg y))" => "(- x y)",
    neg_add: "(+ (neg x) y)" => "(- y x)",
    sub_neg: "(- x (neg y))" => "(+ x y)",
    neg_sub: "(- (neg x) y)" => "(neg (+ x y))",
    mul_neg: "(* (neg x) y)" => "(neg (* x y))",
    mul_neg_neg: "(* (neg x) (neg y))" => "(* x y)",
    const_mul_neg: "(* 2 (neg x))" => "(* -2 x)",
    const_mul_const_mul: "(* 2 (* 3 x))" => "(* 6 x)",
    add_commutes: "(+ y x)" => "(+ x y)",
    mul_commutes: "(* y x)" => "(* x y)",
    mul_const_first: "(* x 3)" => "(* 3 x)",
    fold_add: "(+ 2 3)" => "5",
    fold_mul: "(* 2 3.5)" => "7",
    div_one: "(/ x 1)" => "x",
    div_const: "(/ x 4)" => "(* 0.25 x)",
    zero_div: "(/ 0 x)" => "0",
    div_neg: "(/ (neg x) y)" => "(neg (/ x y))",
    cos_half_pi_exact: "(cos 1.5707963267948966)" => "0",
    sin_half_pi_exact: "(sin 1.5707963267948966)" => "1",
    sin_pi_exact: "(sin 3.141592653589793)" => "0",
    cos_minus_half_pi: "(cos -1.5707963267948966)" => "0",
    sin_neg: "(sin (neg x))" => "(neg (sin x))",
    cos_neg: "(cos (neg x))" => "(cos x)",
    collect_terms: "(+ (* 2 x) (* 3 x))" => "(* 5 x)",
    collect_terms_sub: "(- (* 2 x) (* 3 x))" => "(* -1 x)",
    negative_factor_add: "(+ x (* -2 y))" => "(- x (* 2 y))",
    negative_factor_add_left: "(+ (* -2 y) x)" => "(- x (* 2 y))",
    negative_factor_sub: "(- x (* -2 y))" => "(+ x (* 2 y))",
    shared_subexpression: "(+ (* x y) (* x y))" => "(+ (* y x) (* x y))",
    collect_one_level: "(+ (+ y (* 2 x)) (* 3 x))" => "(+ y (* 5 x))",
    collect_one_level_left: "(+ (* 3 x) (+ (* 2 x) y))" => "(+ y (* 5 x))",
    collect_one_level_sub: "(- (- y (* 2 x)) (* 3 x))" => "(- y (* 5 x))",
    collect_from_subtrahend: "(- (* 3 x) (+ y (* 2 x)))" => "(- x y)",
    collect_plain_term: "(+ (- y x) (* 3 x))" => "(+ y (* 2 x))",
    collect_constants: "(+ 2 (+ 3 x))" => "(+ 5 x)",
    collect_constants_sub: "(- (- 7 x) 3)" => "(- 4 x)",
    collect_to_cancellation: "(- (+ y (* 2 x)) (* 2 x))" => "y",
}

#[test]
fn reversed_difference_is_the_negated_one() {
    let mut g = Graph::new();
    let mut names = Vec::new();
    let first = parse_sexpr(&mut g, &mut names, "(- x y)").unwrap();
    let second = parse_sexpr(&mut g, &mut names, "(- y x)").unwrap();
    assert_eq!(g.node(second), Node::Neg(first));
    // Without the other difference in the graph, a difference stays one.
    let mut h = Graph::new();
    let alone = parse_sexpr(&mut h, &mut Vec::new(), "(- y x)").unwrap();
    assert!(matches!(h.node(alone), Node::Sub(..)));
}

#[test]
fn hash_consing_shares_nodes() {
    let mut g = Graph::new();
    let mut names = Vec::new();
    let before = parse_sexpr(&mut g, &mut names, "(* (sin x) (cos x))").unwrap();
    let n = g.nodes().len();
    let again = parse_sexpr(&mut g, &mut names, "(* (cos x) (sin x))").unwrap();
    assert_eq!(before, again);
    assert_eq!(g.nodes().len(), n);
}

#[test]
fn eval_and_op_count() {
    let mut g = Graph::new();
    let mut names = Vec::new();
    let e = parse_sexpr(&mut g, &mut names, "(+ (* (sin x) (cos x)) (/ y (neg x)))").unwrap();
    let v = g.eval(&[&[0.7, 2.0]]);
    let want = 0.7f64.sin() * 0.7f64.cos() + 2.0 / -0.7;
    assert!((v[e.0 as usize] - want).abs() < 1e-15);
    let ops = g.op_count(&[e]);
    assert_eq!(ops, OpCount { add: 1, mul: 1, neg: 1, div: 1, sin_cos: 1, sign: 0, sqrt: 0, atan2: 0, fma: 0 });
    assert_eq!(ops.to_string(), "1 mul, 1 add, 1 neg, 1 div, 0 sqrt, 1 sin_cos");
}

#[test]
fn sign_folds_constants_evaluates_branch_free_and_is_counted() {
    let mut g = Graph::new();
    let mut names = Vec::new();
    for (src, want) in [("(sign 2.5)", 1.0), ("(sign -0.1)", -1.0), ("(sign 0)", 0.0)] {
        let id = parse_sexpr(&mut g, &mut names, src).unwrap();
        assert_eq!(g.constant(id).map(f64::to_bits), Some(f64::to_bits(want)), "{src}");
    }
    let e = parse_sexpr(&mut g, &mut names, "(* 3 (sign x))").unwrap();
    let again = parse_sexpr(&mut g, &mut names, "(* (sign x) 3)").unwrap();
    assert_eq!(e, again, "sign x is hash-consed");
    for (x, want) in [(0.7, 3.0f64), (-2.0, -3.0), (0.0, 0.0), (-0.0, 0.0), (f64::NAN, 0.0)] {
        let v = g.eval(&[&[x]])[e.0 as usize];
        assert_eq!(v.to_bits(), want.to_bits(), "3·sign({x})");
    }
    let ops = g.op_count(&[e]);
    assert_eq!(ops, OpCount { mul: 1, sign: 1, ..OpCount::default() });
    assert_eq!(ops.to_string(), "1 mul, 0 add, 0 neg, 0 div, 0 sqrt, 0 sin_cos, 1 sign");
}
