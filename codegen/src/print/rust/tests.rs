use super::*;
use crate::print::JointConstants;
use crate::sym::parse_sexpr;
use crate::sym::Graph;

/// Symbols `a`, `b`, `c`, … are `q[0]`, `q[1]`, `q[2]`, … in order of
/// first use; the expression is built through the simplifying
/// constructors, then printed with nothing bound.
fn prints_as(from: &str, rust: &str) {
    printed(from, rust, false);
}

/// As [`prints_as`], with fused multiply–adds on.
fn prints_fused_as(from: &str, rust: &str) {
    printed(from, rust, true);
}

fn printed(from: &str, rust: &str, fma: bool) {
    let mut g = Graph::new();
    let mut names = Vec::new();
    let id = parse_sexpr(&mut g, &mut names, from).unwrap();
    let bound = vec![None; g.nodes().len()];
    let r = ExprRenderer::new(&g, Precision::F64, &["q"], &bound).fused(fma);
    assert_eq!(r.expr(id), rust, "`{from}` should print as `{rust}`");
}

macro_rules! rules {
    ($($name:ident: $from:literal => $to:literal,)*) => {
        $( #[test] fn $name() { prints_as($from, $to); } )*
    };
}

macro_rules! fused_rules {
    ($($name:ident: $from:literal => $to:literal,)*) => {
        $( #[test] fn $name() { prints_fused_as($from, $to); } )*
    };
}

fused_rules! {
    fused_product_plus: "(+ (* a b) c)" => "mul_add(q[0], q[1], q[2])",
    fused_plus_product: "(+ c (* a b))" => "mul_add(q[1], q[2], q[0])",
    fused_product_minus: "(- (* a b) c)" => "mul_add(q[0], q[1], -q[2])",
    fused_minus_product: "(- c (* a b))" => "mul_add(-q[1], q[2], q[0])",
    fused_minus_constant: "(- (* a b) 0.5)" => "mul_add(q[0], q[1], -0.5)",
    fused_constant_minus: "(- 2 (* 3 a))" => "mul_add(-3.0, q[0], 2.0)",
    fused_nested: "(+ (* a b) (* c (+ (* a c) b)))" => "mul_add(q[0], q[1], q[2] * mul_add(q[0], q[2], q[1]))",
    fused_minus_sum: "(- (* a b) (+ c a))" => "mul_add(q[0], q[1], -(q[0] + q[2]))",
    fused_off_without_product: "(+ (/ a b) c)" => "q[0] / q[1] + q[2]",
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
    let text = format(Printed { tokens: constants(&model), texts: Texts::default() }).unwrap();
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

#[test]
fn literals_as_text() {
    assert_eq!(Precision::F64.literal_text(0.1), "0.1");
    assert_eq!(Precision::F64.literal_text(-1.5), "-1.5");
    assert_eq!(Precision::F64.literal_text(-0.0), "0.0");
    assert_eq!(Precision::F64.literal_text(2.0), "2.0");
    assert_eq!(Precision::F64.literal_text(f64::NEG_INFINITY), "<f64>::NEG_INFINITY");
    assert_eq!(Precision::F32.literal_text(1e300), "<f32>::INFINITY");
    assert_eq!(Precision::F32.literal_text(0.1), "0.1");
}

/// Short statements become one placeholder per run; a long one is lexed
/// and formatted; a returned matrix too wide for a line is broken row by
/// row; the splice puts each run back at its placeholder's indentation,
/// the same text as formatting everything.
#[test]
fn runs_of_short_statements_are_spliced_back() {
    let long = format!("let x2 = {};", vec!["x0"; 30].join(" + "));
    let stmts = ["let x0 = q[0] * q[1];", "let x1 = -x0;", long.as_str(), "let x3 = x2 / x1;"];
    let row = |k: usize| Nest::Array((0..8).map(|j| Nest::Leaf(format!("x{} * -0.000001", (k + j) % 4))).collect());
    let ret = Nest::Array(vec![row(0), row(1)]);
    let print = |mut texts: Texts| {
        let mut body = texts.body();
        for s in stmts {
            body.statement(s).unwrap();
        }
        body.tail(&ret, || ret.tokens()).unwrap();
        let body = body.finish();
        format(Printed { tokens: quote!(fn f(q: &[f64; 2]) -> [[f64; 8]; 2] { #body }), texts }).unwrap()
    };
    let (file, want) = (print(Texts::default()), print(Texts::formatted_only()));
    assert_eq!(file, want);
    assert!(
        file.starts_with(
            "fn f(q: &[f64; 2]) -> [[f64; 8]; 2] {\n    let x0 = q[0] * q[1];\n    let x1 = -x0;\n    let x2 = x0"
        ),
        "{file}"
    );
    assert!(file.contains("    [\n        [\n            x0 * -0.000001,\n"), "{file}");
    assert!(!file.contains("__kanegen_text"), "{file}");
}

/// The module with short statements written as text is the module with
/// every statement formatted, byte for byte: `f64`, `f32` (one level
/// deeper) and `x4`, in a wrapping module (the deepest indentation).
#[test]
fn spliced_equals_formatted() {
    let config = crate::Config::new(crate::Robot::ur10()).module("arm").nalgebra(true);
    let spliced = config.generate_printed(None, true).unwrap().code;
    let formatted = config.generate_printed(None, false).unwrap().code;
    assert!(spliced.contains("            let x0 = "), "f32 or x4 bodies in the wrapping module");
    assert!(spliced == formatted, "the spliced module differs from the formatted one");
}
