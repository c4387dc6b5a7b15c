use super::comments::string_literal;
use super::*;
use crate::print::JointConstants;
use crate::schedule::schedule;
use crate::sym::parse_sexpr;
use crate::trace::Traced;

/// Symbols `a`, `b`, `c`, … are `q[0]`, `q[1]`, `q[2]`, … in order of
/// first use; printed with nothing bound. The same cases as the Rust
/// printer's tests, with the same parentheses.
fn prints_as(from: &str, c: &str) {
    printed(from, c, false);
}

/// As [`prints_as`], with fused multiply–adds on: the Rust printer's cases.
fn prints_fused_as(from: &str, c: &str) {
    printed(from, c, true);
}

fn printed(from: &str, c: &str, fma: bool) {
    let mut g = Graph::new();
    let mut names = Vec::new();
    let id = parse_sexpr(&mut g, &mut names, from).unwrap();
    let unbound = vec![None; g.nodes().len()];
    let math_h = Cell::new(false);
    let r = Renderer {
        graph: &g,
        prec: Precision::F64,
        args: &["q"],
        names: &unbound,
        prefix: "arm",
        math: CMath::Libm,
        fma,
        pairs: Cell::new(0),
        math_h: &math_h,
    };
    assert_eq!(r.expr(id).0, c, "`{from}` should print as `{c}`");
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
    fused_product_plus: "(+ (* a b) c)" => "fma(q[0], q[1], q[2])",
    fused_plus_product: "(+ c (* a b))" => "fma(q[1], q[2], q[0])",
    fused_product_minus: "(- (* a b) c)" => "fma(q[0], q[1], -q[2])",
    fused_minus_product: "(- c (* a b))" => "fma(-q[1], q[2], q[0])",
    fused_minus_constant: "(- (* a b) 0.5)" => "fma(q[0], q[1], -0.5)",
    fused_constant_minus: "(- 2 (* 3 a))" => "fma(-3.0, q[0], 2.0)",
    fused_nested: "(+ (* a b) (* c (+ (* a c) b)))" => "fma(q[0], q[1], q[2] * fma(q[0], q[2], q[1]))",
    fused_minus_sum: "(- (* a b) (+ c a))" => "fma(q[0], q[1], -(q[0] + q[2]))",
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
    lone_cos: "(cos a)" => "cos(q[0])",
}

#[test]
fn literals_round_trip() {
    let m = Cell::new(false);
    assert_eq!(literal(Precision::F64, 0.1, &m), "0.1");
    assert_eq!(literal(Precision::F32, 0.1, &m), "0.1f");
    assert_eq!(literal(Precision::F64, -1.5, &m), "-1.5");
    assert_eq!(literal(Precision::F64, -0.0, &m), "0.0");
    assert_eq!(literal(Precision::F64, 1e300, &m), "1e300");
    assert_eq!(literal(Precision::F64, 1000.0, &m), "1000.0");
    assert_eq!(literal(Precision::F64, 1.0 / 3.0, &m).parse::<f64>().unwrap(), 1.0 / 3.0);
    assert!(!m.get(), "finite literals need no <math.h>");
    assert_eq!(literal(Precision::F32, 1e300, &m), "HUGE_VALF");
    assert!(m.get());
    assert_eq!(literal(Precision::F64, f64::NEG_INFINITY, &m), "-HUGE_VAL");
}

#[test]
fn identifiers() {
    assert_eq!(identifier("ur10"), "ur10");
    assert_eq!(identifier("UR10e-arm v2"), "ur10e_arm_v2");
    assert_eq!(identifier("6dof"), "robot_6dof");
    assert_eq!(identifier(""), "robot_");
}

#[test]
fn strings_are_escaped() {
    assert_eq!(string_literal(r#"a"b\c"#), r#""a\"b\\c""#);
    assert_eq!(string_literal("é"), r#""\303\251""#);
}

/// A two-joint "robot" with one function of `q` from an s-expression.
fn traced(src: &str, function: Function, shape: Returns) -> Traced {
    traced_dof(src, function, shape, 2)
}

/// [`traced`] with `dof` joints, `q0` … `q{dof-1}`.
fn traced_dof(src: &str, function: Function, shape: Returns, dof: usize) -> Traced {
    let mut graph = Graph::new();
    let mut names: Vec<String> = (0..dof).map(|i| format!("q{i}")).collect();
    let out = parse_sexpr(&mut graph, &mut names, src).unwrap();
    let outputs = vec![out; shape.len()];
    Traced { function, graph, outputs, shape, dof, arg_lens: function.arg_lens(dof) }
}

/// The C source with `math`, `double` and `float`, of `t` for a robot of
/// its joints (limits ±1, one base parameter).
fn source(t: &Traced, math: CMath) -> String {
    c_files(t, math).source
}

/// The C files of [`source`].
fn c_files(t: &Traced, math: CMath) -> CFiles {
    c_files_with_frames(t, math, &[])
}

/// [`c_files`] of a robot with the frames `frames`.
fn c_files_with_frames(t: &Traced, math: CMath, frames: &[&'static str]) -> CFiles {
    const NAMES: [&str; 3] = ["j1", "j2", "j3"];
    let joints = NAMES[..t.dof]
        .iter()
        .map(|name| JointConstants { name, position: [-1.0, 1.0], velocity: 2.0, torque: 3.0, revolute: true })
        .collect();
    let model = ModelConstants {
        joints,
        parameters: vec![1.0; 10 * t.dof],
        base_parameters: vec![2.0],
        base_names: vec!["Izz1".into()],
        ik: None,
        frames: frames.to_vec(),
        floating_base: false,
        contacts: vec![],
        baumgarte_kd: 0.0,
    };
    let layout = CLayout { prefix: "arm", header_file: "arm.h", f32: true, math, fma: false, ascii: true };
    files("arm", &model, &[schedule(t)], layout)
}

#[test]
fn layout_of_the_files() {
    let t = traced("(* (sin q1) (+ (cos q1) q1))", Function::Gravity, Returns::One(Shape::Vector(2)));
    // An output that depends on no argument: `(void)` silences -Wunused-parameter.
    let b = traced("(* 1.5 2)", Function::Bias, Returns::One(Shape::Vector(2)));
    let s = [schedule(&t), schedule(&b)];
    let joints = ModelConstants {
        joints: vec![
            JointConstants { name: "j1", position: [-1.0, 1.0], velocity: 2.0, torque: 3.0, revolute: true },
            JointConstants {
                name: "j2",
                position: [f64::NEG_INFINITY, f64::INFINITY],
                velocity: 2.0,
                torque: 3.0,
                revolute: true,
            },
        ],
        parameters: vec![1.0; 20],
        base_parameters: vec![2.0, 0.5],
        base_names: vec!["Izz1".into(), "m2 + 0.5*mx2".into()],
        ik: None,
        frames: vec![],
        floating_base: false,
        contacts: vec![],
        baumgarte_kd: 0.0,
    };
    let layout = CLayout { prefix: "arm", header_file: "arm.h", f32: true, math: CMath::Libm, fma: false, ascii: true };
    let files = files("arm", &joints, &s, layout);
    let poly = super::files("arm", &joints, &s, CLayout { math: CMath::Poly, ..layout });
    let h = &files.header;
    for want in [
        "#ifndef KANEGEN_ARM_H",
        "#include <math.h>",
        "extern \"C\" {",
        "#define ARM_DOF 2",
        "#define ARM_NUM_BASE_PARAMETERS 2",
        "static const double arm_base_parameters[ARM_NUM_BASE_PARAMETERS] = {2.0, 0.5};",
        "static const char *const arm_base_parameter_names[ARM_NUM_BASE_PARAMETERS] = {\"Izz1\", \"m2 + 0.5*mx2\"};",
        "static const char *const arm_joint_names[ARM_DOF] = {\"j1\", \"j2\"};",
        "static const double arm_position_limits[ARM_DOF][2] = {{-1.0, 1.0}, {-HUGE_VAL, HUGE_VAL}};",
        "void arm_gravity(const double q[2], double g[2]);",
        "void arm_gravity_f32(const float q[2], float g[2]);",
    ] {
        assert!(h.contains(want), "header lacks `{want}`:\n{h}");
    }
    let c = &files.source;
    for want in [
        "#include \"arm.h\"",
        "void arm_gravity(const double q[2], double g[2])\n{\n    const double s2 = sin(q[1]);\n    \
         const double c2 = cos(q[1]);\n    const double x0 = s2 * (q[1] + c2);\n    g[0] = x0;\n    g[1] = x0;\n}",
        "    const float s2 = sinf(q[1]);",
        "void arm_bias(const double q[2], const double qd[2], double b[2])\n{\n    (void)q;\n    (void)qd;\n    \
         b[0] = 3.0;\n",
        "    b[1] = 3.0f;\n}",
    ] {
        assert!(c.contains(want), "source lacks `{want}`:\n{c}");
    }
    assert!(!c.contains("arm_sin_cos"), "the libm build has no polynomial helper");
    // The default: the polynomial, one helper per precision, no <math.h> in the source.
    let c = &poly.source;
    for want in [
        "#include <stdint.h>\n#include <string.h>\n",
        "static inline arm_SinCos arm_sin_cos(double x)\n",
        "static inline arm_SinCos_f32 arm_sin_cos_f32(float x)\n",
        "    const arm_SinCos sc0 = arm_sin_cos(q[1]);\n    const double s2 = sc0.s;\n    const double c2 = sc0.c;\n",
        "    const float t = x * 0.63661975f + 12582912.0f;\n",
    ] {
        assert!(c.contains(want), "source lacks `{want}`:\n{c}");
    }
    // One angle: nothing to batch, so no (unused) batch helper.
    assert!(!c.contains("sin_cos_lanes"), "{c}");
    assert!(!c.contains("<math.h>"));
}

#[test]
fn the_angles_of_arguments_are_one_batched_call() {
    // sin q1 is read first (by the shared product), cos q0 by the output.
    let t =
        traced("(+ (cos q0) (* (* (sin q1) q0) (* (sin q1) q0)))", Function::Gravity, Returns::One(Shape::Vector(2)));
    let c = source(&t, CMath::Poly);
    for want in [
        "static inline void arm_sin_cos_lanes(const double x[2], double s[2], double c[2])\n",
        "static inline void arm_sin_cos_lanes_f32(const float x[4], float s[4], float c[4])\n",
        "    for (i = 0; i < 2; ++i) {\n",
        // One register of two, in joint order; only the used results bound.
        "    const double angles0[2] = {q[0], q[1]};\n    double sin0[2], cos0[2];\n    \
         arm_sin_cos_lanes(angles0, sin0, cos0);\n    const double c1 = cos0[0];\n    const double s2 = sin0[1];\n",
        // Four floats to a register: padded with zero angles.
        "    const float angles0[4] = {q[0], q[1], 0.0f, 0.0f};\n",
    ] {
        assert!(c.contains(want), "source lacks `{want}`:\n{c}");
    }
    // With libm, one call per used result, no batch.
    let libm = source(&t, CMath::Libm);
    assert!(!libm.contains("sin_cos_lanes") && libm.contains("    const double c1 = cos(q[0]);\n"), "{libm}");
}

#[test]
fn more_than_eight_angles_make_two_calls() {
    // Three joints, nine angles of arguments: q0, q1, q2 and six sums and differences.
    let angles = ["q0", "q1", "q2", "(+ q0 q1)", "(- q0 q1)", "(+ q1 q2)", "(- q1 q2)", "(+ q0 q2)", "(- q0 q2)"];
    let sum = angles.iter().fold("0".to_string(), |acc, a| format!("(+ {acc} (sin {a}))"));
    let t = traced_dof(&sum, Function::Gravity, Returns::One(Shape::Vector(3)), 3);
    assert_eq!(schedule(&t).argument_angles().len(), 9, "nine angles of arguments");
    let c = source(&t, CMath::Poly);
    for want in [
        "    double sin0[8], cos0[8];\n",
        "    arm_sin_cos_lanes(angles0 + 6, sin0 + 6, cos0 + 6);\n",
        "    double sin1[2], cos1[2];\n    arm_sin_cos_lanes(angles1, sin1, cos1);\n",
        "    float sin1[4], cos1[4];\n    arm_sin_cos_lanes_f32(angles1, sin1, cos1);\n",
    ] {
        assert!(c.contains(want), "source lacks `{want}`:\n{c}");
    }
    assert!(!c.contains("angles0 + 8"), "{c}");
}

#[test]
fn comments_are_spelt_in_ascii() {
    assert_eq!(ascii("τ = M(q) q̈ + C(q, q̇) q̇"), "tau = M(q) qdd + C(q, qd) qd");
    assert_eq!(ascii("⁰T_tip = ⁰T_1 ⋯, M⁻¹, LDLᵀ"), "^0T_tip = ^0T_1 ..., M^-1, LDL^T");
    assert_eq!(ascii("N·m·s/rad, kg·m², Y_b · π"), "N m s/rad, kg m^2, Y_b * pi");
    assert_eq!(ascii("J̇ q̇, [p̈; ω̇], ẍ, Ṁ"), "Jdot qd, [pddot; omega_dot], xddot, Mdot");
    assert_eq!(ascii("ċ = J_com q̇, ḣ_G = Ȧ_G q̇"), "cdot = J_com qd, hdot_G = Adot_G qd");
    assert_eq!(ascii("½ ∂τ/∂q, Σ_k, −1, Newton–Euler"), "1/2 dtau/dq, sum_k, -1, Newton-Euler");
    assert_eq!(
        ascii("Λ, J̄ = M⁻¹ Jᵀ Λ, λ² ≠ 0, σ_min, √, τ₀, I₃, m³"),
        "Lambda, Jbar = M^-1 J^T Lambda, lambda^2 != 0, sigma_min, sqrt, tau0, I3, m^3"
    );
    // A character of no doc: its code point, so the output stays ASCII.
    assert_eq!(ascii("bras_é"), "bras_U+00E9");
    // Every character of every doc has a spelling of its own.
    let docs = Function::EVERY.iter().map(|f| f.doc()).chain([math::SIGN_DOC]);
    for doc in docs {
        let spelt = ascii(doc);
        assert!(spelt.is_ascii() && !spelt.contains("U+"), "{doc}\n-> {spelt}");
    }
}

#[test]
fn comments_use_c_names() {
    let words = comments::Words { prefix: "arm", ascii: false };
    let doc = "`PARAMETERS` gives `torques`; `NUM_BASE_PARAMETERS` columns of `regressor`: `τ = Y_b · \
               base_parameters_of(π)`, `DOF`, `q`, `JOINT_NAMES`, `BASE_PARAMETER_NAMES`, torques";
    assert_eq!(
        words.doc(doc, Precision::F64),
        "`arm_parameters` gives `arm_torques`; `ARM_NUM_BASE_PARAMETERS` columns of `arm_regressor`: `τ = Y_b · \
         arm_base_parameters_of(π)`, `ARM_DOF`, `q`, `arm_joint_names`, `arm_base_parameter_names`, torques"
    );
    let ascii_words = comments::Words { ascii: true, ..words };
    assert_eq!(ascii_words.doc("`torques` is `τ`", Precision::F32), "`arm_torques_f32` is `tau`");
    // The names the comments use are the ones the header declares.
    let t = traced("(* (sin q1) q0)", Function::Gravity, Returns::One(Shape::Vector(2)));
    let header = c_files_with_frames(&t, CMath::Poly, &["palm", "tip"]).header;
    assert!(header.contains("static const char *const arm_frame_names[ARM_NUM_FRAMES] = {\"palm\", \"tip\"};"));
    assert!(!c_files(&t, CMath::Poly).header.contains("FRAMES"), "no frames, no frame constants");
    // (The contact constants are declared with contacts only: codegen/tests/contact_dynamics.rs checks them.)
    let contact = ["NUM_CONTACTS", "CONTACT_NAMES", "BAUMGARTE_KD"];
    for (rust, _) in comments::CONSTANTS.into_iter().filter(|(r, _)| !contact.contains(r)) {
        let c = words.constant(rust).unwrap();
        let declared = header.contains(&format!(" {c}[")) || header.contains(&format!("#define {c} "));
        assert!(declared, "{rust}: `{c}` is not declared:\n{header}");
    }
}

#[test]
fn inverse_kinematics_near_is_declared_where_the_rust_module_has_it() {
    use crate::{Config, Lang, Robot};
    let c = |config: Config| config.lang(Lang::C).generate().unwrap();
    let ur10 = c(Config::new(Robot::ur10()));
    let header = ur10.header.unwrap();
    for want in [
        "void ur10_inverse_kinematics(double pose[4][4], double q[8][6], int valid[8], int status[8]);",
        "int ur10_inverse_kinematics_near(double pose[4][4], const double seed[6], double q[6]);",
        "int ur10_inverse_kinematics_near_f32(float pose[4][4], const float seed[6], float q[6]);",
        "/* The valid solution of `ur10_inverse_kinematics` nearest `seed`",
        "/* The valid solution of `ur10_inverse_kinematics_f32` nearest `seed`",
    ] {
        assert!(header.contains(want), "the UR10 header lacks {want:?}");
    }
    assert!(ur10
        .code
        .contains("int ur10_inverse_kinematics_near(double pose[4][4], const double seed[6], double q[6])\n{"));
    // No closed form: damped least squares on the C forward kinematics and Jacobian.
    let panda = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/panda.toml");
    let numeric = c(Config::from_file(panda));
    let header = numeric.header.unwrap();
    for want in [
        "int panda_inverse_kinematics_near(double pose[4][4], const double seed[7], double q[7]);",
        "int panda_inverse_kinematics_near_f32(float pose[4][4], const float seed[7], float q[7]);",
        "/* Inverse kinematics by damped least squares on `panda_forward_kinematics` and `panda_jacobian`",
        "is at most 1e-10;",
        "is at most 1e-5;",
    ] {
        assert!(header.contains(want), "the Panda header lacks {want:?}");
    }
    assert!(!header.contains("panda_inverse_kinematics("), "the Panda has no closed form");
    for want in ["    const double scale = 1.0, damping = 1e-9;\n", "iterations >= 100) return converged;"] {
        assert!(numeric.code.contains(want), "the Panda source lacks {want:?}");
    }
    // As in Rust: without forward kinematics and Jacobian, or without IK, no `_near`.
    let bare = c(Config::from_file(panda).functions(&[Function::Torques]));
    assert!(!bare.header.unwrap().contains("inverse_kinematics"));
    let off = c(Config::new(Robot::ur10()).inverse_kinematics(false));
    assert!(!off.header.unwrap().contains("inverse_kinematics"));
}
