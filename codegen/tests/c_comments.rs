//! The C output's comments: pure ASCII by default, in C's names, and the
//! names under `Config::prefix`.
use kanegen_codegen::{Config, Function, Lang, Robot};

/// The UR10's C files with every function a fixed base has, `double` and
/// `float` (with two frames, so that the frame functions are among them).
fn ur10_c(config: impl FnOnce(Config) -> Config) -> (String, String) {
    let every: Vec<Function> = Function::EVERY
        .into_iter()
        .filter(|f| {
            !matches!(
                f,
                Function::Integrate | Function::Difference | Function::ContactDynamics | Function::ImpulseDynamics
            )
        })
        .collect();
    let ur10 = Config::new(Robot::ur10()).lang(Lang::C).frames(&["elbow", "wrist3"]);
    let generated = config(ur10.functions(&every)).generate().unwrap();
    (generated.header.unwrap(), generated.code)
}

/// The text of every comment line of `c` (`/* … */` or ` * …`).
fn comments(c: &str) -> Vec<&str> {
    c.lines().filter(|l| l.starts_with("/*") || l.starts_with(" *")).collect()
}

#[test]
fn the_default_c_output_is_pure_ascii() {
    let (header, source) = ur10_c(|c| c);
    for (file, text) in [("ur10.h", &header), ("ur10.c", &source)] {
        let bad: Vec<&str> = text.lines().filter(|l| !l.is_ascii()).collect();
        assert!(bad.is_empty(), "{file}: {} lines not ASCII, e.g. {:?}", bad.len(), bad.first());
    }
    assert!(header.contains("`tau = M(q) qdd + C(q, qd) qd + g(q)` (N m; N for prismatic joints)"), "{header}");
    // The frame functions' docs name the C constant of the frames.
    assert!(header.contains("#define UR10_NUM_FRAMES 2"), "{header}");
    assert!(header.contains("each frame of `ur10_frame_names`"), "{header}");
    // Asked for, the comments keep the Rust docs' maths; only comments change.
    let (unicode, unicode_source) = ur10_c(|c| c.ascii_comments(false));
    let non_ascii = comments(&unicode).iter().filter(|l| !l.is_ascii()).count();
    assert!(non_ascii >= 20, "only {non_ascii} comment lines keep UTF-8");
    assert!(unicode.contains("`τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (N·m; N for prismatic joints)"));
    let code =
        |h: &str| h.lines().filter(|l| !l.starts_with("/*") && !l.starts_with(" *")).collect::<Vec<_>>().join("\n");
    assert_eq!(code(&unicode), code(&header), "the declarations do not depend on the comments");
    assert_eq!(code(&unicode_source), code(&source));
}

#[test]
fn header_comments_use_c_names() {
    let (header, _) = ur10_c(|c| c);
    for rust in ["`PARAMETERS`", "`NUM_BASE_PARAMETERS`", "`BASE_PARAMETERS`", "`BASE_PARAMETER_NAMES`", "`torques`"] {
        assert!(!header.contains(rust), "the header still names {rust}");
    }
    for c in [
        "(`ur10_parameters` gives `ur10_torques` without friction and armature;",
        "the `UR10_NUM_BASE_PARAMETERS` independent columns of `ur10_regressor`",
        "`tau = Y_b * ur10_base_parameters_of(pi)` for every `pi` (`ur10_base_parameters` for the model's own)",
        "each the combination `ur10_base_parameter_names` names",
        // Among the float functions, the float function's name.
        "`ur10_mass_matrix_f32` with a rigid payload at the tip",
    ] {
        assert!(header.contains(c), "the header lacks {c:?}");
    }
}

#[test]
fn prefix_names_everything_and_must_be_a_c_identifier() {
    let generated = Config::new(Robot::ur10()).lang(Lang::C).prefix("ur10_left").generate().unwrap();
    let header = generated.header.unwrap();
    assert_eq!(generated.name, "ur10_left");
    for want in [
        "#ifndef KANEGEN_UR10_LEFT_H",
        "#define UR10_LEFT_DOF 6",
        "static const double ur10_left_parameters[10 * UR10_LEFT_DOF]",
        "#define UR10_LEFT_NUM_BASE_PARAMETERS 36",
        "void ur10_left_torques(const double q[6], const double qd[6], const double qdd[6], double tau[6]);",
        "(`ur10_left_parameters` gives `ur10_left_torques`",
    ] {
        assert!(header.contains(want), "header lacks {want:?}");
    }
    assert!(!header.contains(" ur10_torques") && !header.contains("UR10_DOF"), "an unprefixed name is left");
    assert!(generated.code.starts_with("/* @generated") && generated.code.contains("#include \"ur10_left.h\""));
    for (prefix, reason) in [
        ("", "it is empty"),
        ("2arm", "it starts with a digit"),
        ("_arm", "it starts with `_` (reserved in C at file scope)"),
        ("ur10-a", "`-` is not an ASCII letter, digit or `_`"),
        ("bras_é", "`é` is not an ASCII letter, digit or `_`"),
    ] {
        let e = Config::new(Robot::ur10()).lang(Lang::C).prefix(prefix).generate().unwrap_err().to_string();
        assert_eq!(
            e,
            format!("C prefix `{prefix}`: {reason}; use ASCII letters, digits and `_`, starting with a letter")
        );
    }
}
