use super::*;
use crate::print::JointConstants;
use crate::sym::parse_sexpr;

/// Symbols `a`, `b`, `c`, … are `q[0]`, `q[1]`, `q[2]`, … in order of
/// first use; the expression is built through the simplifying
/// constructors, then printed with nothing bound.
fn prints_as(from: &str, rust: &str) {
    let mut g = Graph::new();
    let mut names = Vec::new();
    let id = parse_sexpr(&mut g, &mut names, from).unwrap();
    let r = ExprRenderer::new(&g, Precision::F64, &["q"], &vec![None; g.nodes().len()]);
    let want: TokenStream = rust.parse().unwrap();
    assert_eq!(r.expr(id).0.to_string(), want.to_string(), "`{from}` should print as `{rust}`");
}

macro_rules! rules {
    ($($name:ident: $from:literal => $to:literal,)*) => {
        $( #[test] fn $name() { prints_as($from, $to); } )*
    };
}

rules! {
    sub_of_sub_keeps_parens: "(- a (- b c))" => "q[0] - (q[1] - q[2])",
    sub_then_sub_needs_none: "(- (- a b) c)" => "q[0] - q[1] - q[2]",
    add_of_add_keeps_parens: "(+ a (+ b c))" => "q[0] + (q[1] + q[2])",
    sub_of_add_keeps_parens: "(- a (+ b c))" => "q[0] - (q[1] + q[2])",
    sum_times: "(* (+ a b) c)" => "(q[0] + q[1]) * q[2]",
    times_sum: "(* a (- b c))" => "q[0] * (q[1] - q[2])",
    product_plus_needs_none: "(+ (* a b) c)" => "q[0] * q[1] + q[2]",
    product_of_product_keeps_parens: "(* a (* b c))" => "q[0] * (q[1] * q[2])",
    div_of_product_keeps_parens: "(/ a (* b c))" => "q[0] / (q[1] * q[2])",
    product_over_needs_none: "(/ (* a b) c)" => "q[0] * q[1] / q[2]",
    neg_of_product: "(neg (* a b))" => "-(q[0] * q[1])",
    neg_of_sum: "(neg (- a b))" => "-(q[0] - q[1])",
    neg_of_input: "(neg a)" => "-q[0]",
    negative_constant_factor: "(* -2 a)" => "-2.0 * q[0]",
    negative_constant_subtrahend: "(- a -0.5)" => "q[0] - -0.5",
    negative_constant_term: "(+ a -0.5)" => "-0.5 + q[0]",
    constant: "(* 0.25 a)" => "0.25 * q[0]",
    times_neg_is_neg_times: "(* a (neg b))" => "-(q[0] * q[1])",
    lone_cos: "(cos a)" => "sin_cos(q[0]).1",
}

#[test]
fn missing_limits_print_as_infinities() {
    let j = JointConstants {
        name: "j1",
        position: [f64::NEG_INFINITY, f64::INFINITY],
        velocity: 2.5,
        torque: 1e3,
        revolute: true,
    };
    let model = ModelConstants {
        joints: vec![j],
        parameters: vec![0.5; 10],
        base_parameters: vec![0.25],
        base_names: vec!["Izz1 + 0.5*m1".into()],
        ik: None,
        frames: vec![],
        floating_base: false,
        contacts: vec![],
        baumgarte_kd: 0.0,
    };
    let text = format(constants(&model)).unwrap();
    assert!(text.contains("pub const NUM_BASE_PARAMETERS: usize = 1;"), "{text}");
    assert!(text.contains(r#"BASE_PARAMETER_NAMES: [&str; 1] = ["Izz1 + 0.5*m1"];"#), "{text}");
    assert!(text.contains("BASE_PARAMETERS: [f64; 1] = [0.25];"), "{text}");
    assert!(text.contains("pub const DOF: usize = 1;"), "{text}");
    assert!(text.contains(r#"JOINT_NAMES: [&str; 1] = ["j1"];"#), "{text}");
    assert!(text.contains("[[<f64>::NEG_INFINITY, <f64>::INFINITY]]"), "{text}");
    assert!(text.contains("VELOCITY_LIMITS: [f64; 1] = [2.5];"), "{text}");
    assert!(text.contains("TORQUE_LIMITS: [f64; 1] = [1000.0];"), "{text}");
}

#[test]
fn literals_round_trip() {
    assert_eq!(Precision::F64.literal_tokens(0.1).to_string(), "0.1");
    assert_eq!(Precision::F32.literal_tokens(0.1).to_string(), "0.1");
    assert_eq!(Precision::F64.literal_tokens(-1.5).to_string(), "- 1.5");
    assert_eq!(Precision::F64.literal_tokens(-0.0).to_string(), "0.0");
    assert_eq!(Precision::F32.literal_tokens(1e300).to_string(), "< f32 > :: INFINITY");
}
