//! Every rejected input has a file under `tests/data/bad/`, and each gives a
//! typed error naming the file, the line, the element and the reason —
//! never a panic.
use kanegen_codegen::{Config, Error};
use std::path::PathBuf;

fn bad(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad").join(file)
}

/// Generates from `file` and checks the error's location and words.
fn rejects(file: &str, line: Option<usize>, element: &str, reason: &str) {
    let err = Config::from_file(bad(file)).generate().expect_err(file);
    let Error::Load(e) = &err else { panic!("{file}: expected a LoadError, got {err:?}") };
    let msg = err.to_string();
    eprintln!("{msg}");
    assert!(e.file.ends_with(file), "{msg}");
    assert_eq!(e.line, line, "{file}: line; message: {msg}");
    assert_eq!(e.element, element, "{msg}");
    assert!(e.reason.contains(reason), "{file}: `{}` should contain `{reason}`", e.reason);
    if let Some(l) = line {
        assert!(msg.starts_with(&format!("{}:{l}: {element}: ", e.file.display())), "{msg}");
        assert_eq!(msg.matches(element).count(), 1, "the element is named once: {msg}");
    }
}

#[test]
fn floating_planar_and_spherical_joints() {
    // A `floating` joint is the floating base only at the root, with a zero origin.
    rejects(
        "floating.urdf",
        Some(10),
        "joint `j1`",
        "supported only at the root, as the floating base: its `<origin>` must be zero",
    );
    rejects("floating_not_root.urdf", Some(17), "joint `j2`", "its parent link `l1` is itself moved by a joint");
    rejects("planar.urdf", Some(10), "joint `j1`", "planar joints are not supported");
    rejects("spherical.urdf", Some(10), "joint `j1`", "spherical joints are not supported");
}

#[test]
fn mimic_joints_unless_locked() {
    rejects("mimic.urdf", Some(17), "joint `j2`", "mimic joints are not supported unless locked");
    let locked = Config::from_file(bad("mimic.urdf")).lock("j2", 0.5).tip("l2").multibody().unwrap();
    assert_eq!(locked.dof(), 1);
}

#[test]
fn loops_several_roots_and_missing_links() {
    rejects("loop.urdf", Some(2), "robot", "the links form a loop");
    rejects("several_roots.urdf", Some(7), "link `other_root`", "several roots");
    rejects("duplicate_link.urdf", Some(4), "link `l1`", "the link name is used twice");
    rejects("missing_link.urdf", Some(17), "joint `j2`", "names a missing child link `l3`");
    rejects("missing_parent.toml", Some(10), "joint `j2`", "names a missing parent link `nowhere`");
}

#[test]
fn bad_mass_properties() {
    rejects("negative_mass.urdf", Some(4), "link `l1`", "mass must be ≥ 0 kg, got -1");
    rejects("not_psd.urdf", Some(4), "link `l1`", "is not positive semi-definite");
    rejects("triangle.urdf", Some(4), "link `l1`", "breaks the triangle inequality");
    rejects("negative_mass.toml", Some(10), "link `j2`", "mass must be ≥ 0 kg, got -2");
    rejects("nonfinite.toml", Some(10), "joint `j2`", "link.mass is not finite (NaN)");
    // Gravity is located at its line; the field names the component.
    let err = Config::from_file(bad("nonfinite_gravity.toml")).generate().unwrap_err();
    let Error::Load(e) = &err else { panic!("{err:?}") };
    assert_eq!(
        (e.line, e.element.as_str(), e.reason.as_str()),
        (Some(2), "gravity", "gravity[2] is not finite (-inf)")
    );
}

#[test]
fn bad_friction_and_armature() {
    rejects("negative_friction.toml", Some(11), "joint `j2`", "friction.viscous must be ≥ 0, got -1.5");
    rejects("negative_coulomb.toml", Some(11), "joint `j2`", "friction.coulomb must be ≥ 0, got -0.25");
    rejects("negative_armature.toml", Some(11), "joint `j2`", "armature must be ≥ 0, got -0.1");
    rejects("nonfinite_friction.toml", Some(11), "joint `j2`", "friction.coulomb is not finite (NaN)");
    rejects("nonfinite_armature.toml", Some(11), "joint `j2`", "armature is not finite (inf)");
    rejects("unknown_friction_key.toml", Some(15), "TOML", "unknown field `stiction`, expected `viscous` or `coulomb`");
    // URDF `<dynamics damping friction>` are the viscous and Coulomb friction.
    rejects("negative_damping.urdf", Some(17), "joint `j2`", "friction.viscous must be ≥ 0, got -0.5");
    rejects("nonfinite_friction.urdf", Some(23), "joint `j2`", "`<dynamics friction>` is not finite (NaN)");
}

#[test]
fn zero_length_axis() {
    rejects("zero_axis.urdf", Some(10), "joint `j1`", "axis [0.0, 0.0, 0.0] has zero length");
}

#[test]
fn malformed_files_name_the_line() {
    rejects("malformed.urdf", Some(5), "XML", "Unexpected token inside opening tag: < (column 5)");
    // Truncated: the end of the file, where the document stops.
    rejects("truncated.urdf", Some(16), "XML", "Unexpected end of stream: still inside the root element");
    rejects("not_nested.urdf", Some(13), "XML", "Unexpected closing tag: robot != link (column 8)");
    rejects("malformed.toml", Some(11), "TOML", "");
    rejects("unknown_field.toml", Some(12), "TOML", "unknown field `lenght`");
    rejects("unknown_type.toml", Some(11), "TOML", "unknown joint type `floating`");
    rejects("bad_angle.toml", Some(9), "joint `j2`", "`quarter turn` is not an angle");
    rejects("dh_and_origin.toml", Some(9), "joint `j2`", "give either `dh` or `origin`, not both");
    rejects("duplicate.toml", Some(4), "joint `j1`", "the joint name is used twice");
}

#[test]
fn urdf_serde_errors_name_the_line_and_element() {
    // What urdf-rs reports as `missing field 'mass'`, `duplicate field`,
    // `invalid float literal`, `Wrong vector element count`, without a line.
    rejects("misspelt_mass.urdf", Some(5), "link `l1`", "`<inertial>` has no `<mass>`");
    rejects("missing_child.urdf", Some(17), "joint `j2`", "`<joint>` has no `<child>`");
    rejects("duplicate_child.urdf", Some(20), "joint `j2`", "`<child>` is given twice in `<joint>`");
    rejects("bad_float.urdf", Some(5), "link `l1`", "`<mass value>`: `1.0kg` is not a number");
    rejects("vector_count.urdf", Some(20), "joint `j2`", "`<origin xyz>`: expected 3 numbers, found 2 in `0 0.2`");
    // Only the joint types kanegen accepts are listed.
    let types = "unknown joint type `revolutee`: expected `revolute`, `continuous`, `prismatic` or `fixed`";
    rejects("unknown_joint_type.urdf", Some(17), "joint `j2`", types);
}

#[test]
fn visual_and_collision_errors_name_the_line_and_link() {
    // urdf-rs reads `<visual>`, `<collision>` and `<material>` too, and
    // refused these without a line (`Wrong vector element count`, `invalid
    // float literal`, `missing field`, an enum's `Expected token`).
    rejects("visual_box_count.urdf", Some(6), "link `l1`", "`<box size>`: expected 3 numbers, found 2 in `1 2`");
    rejects("visual_bad_float.urdf", Some(6), "link `l1`", "`<origin xyz>`: `0,5` is not a number");
    let no_shape = "`<geometry>` holds no shape: expected one of box, cylinder, capsule, sphere or mesh";
    rejects("visual_no_shape.urdf", Some(7), "link `l1`", no_shape);
    rejects("visual_cylinder.urdf", Some(6), "link `l1`", "`<cylinder>` has no `length`");
    rejects("material_rgba.urdf", Some(5), "robot", "`<color rgba>`: expected 4 numbers, found 3 in `0 0 1`");
}

#[test]
fn several_moving_leaves_are_refused_at_a_leaf() {
    let leaves = "is one of 2 moving leaf links [\"l2\", \"l3\"]: name one as the tip (`--tip LINK`, `Config::tip`)";
    rejects("two_leaves.urdf", Some(10), "link `l3`", leaves);
    assert_eq!(Config::from_file(bad("two_leaves.urdf")).tip("l3").multibody().unwrap().dof(), 3);
    // A TOML link named in its joint's `link = { name = … }` is found there.
    let hand = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots/two_finger_hand.toml");
    let err = Config::from_file(hand).generate().unwrap_err();
    let Error::Load(e) = &err else { panic!("{err:?}") };
    assert_eq!((e.line, e.element.as_str()), (Some(61), "link `right_tip`"), "{err}");
}

#[test]
fn unknown_urdf_elements_are_refused_in_strict_mode() {
    let err = Config::from_file(bad("unknown_element.urdf")).strict(true).generate().unwrap_err();
    let Error::Load(e) = &err else { panic!("{err:?}") };
    assert_eq!((e.line, e.element.as_str()), (Some(21), "joint `j2`"), "{err}");
    assert!(
        e.reason.starts_with("unknown element `<axsi>` in `<joint>` (a joint holds origin, parent, child, axis"),
        "{err}"
    );
    assert!(e.reason.ends_with("(refused in strict mode)"), "{err}");
    // Without strict mode it is a warning, and the robot generates.
    let config = Config::from_file(bad("unknown_element.urdf"));
    assert_eq!(config.warnings().len(), 1);
    assert!(config.generate().is_ok());
}

#[test]
fn non_finite_and_implausible_numbers() {
    rejects("nonfinite_limit.urdf", Some(22), "joint `j2`", "`<limit lower>` is not finite (NaN)");
    rejects("infinite_limit.urdf", Some(15), "joint `j1`", "`<limit upper>` is not finite (inf)");
    rejects("nonfinite_limit.toml", Some(10), "joint `j2`", "velocity limit is invalid: inf is not finite");
    // Squared, 1e308 overflows: the check scales the tensor first.
    rejects("huge_product_of_inertia.urdf", Some(4), "link `l1`", "inertia is not positive semi-definite");
    rejects("huge_mass.urdf", Some(4), "link `l1`", "link.mass = 1e308 kg is beyond the plausibility bound of 1e6 kg");
    rejects("huge_mass.toml", Some(4), "link `j1`", "link.mass = 1e7 kg is beyond the plausibility bound of 1e6 kg");
    rejects(
        "far_origin.urdf",
        Some(17),
        "joint `j2`",
        "origin.xyz[2] = 1e308 m is beyond the plausibility bound of 1e3 m",
    );
    let reason = "origin.rpy[1] = 1e308 rad is beyond the plausibility bound of 1e3 rad";
    rejects("huge_rpy.urdf", Some(17), "joint `j2`", reason);
}

#[test]
fn constants_that_overflow_f32() {
    // Viscous friction of 1e39 N·m·s/rad is finite in f64 but not in f32.
    let reason = "cannot hold the constant 1e39 of `torques` (beyond f32::MAX = 3.4e38)";
    rejects("f32_overflow.toml", None, "f32 module", reason);
    // Without the f32 module the same robot generates.
    let code = Config::from_file(bad("f32_overflow.toml")).f32(false).generate().unwrap().code;
    assert!(code.contains(" 1000000000000000000000000000000000000000.0 * qd[1]"), "the f64 code holds 1e39");
    // A robot built in code gets the typed problem.
    use kanegen_codegen::{load::load, Problem};
    let description = load(&bad("f32_overflow.toml")).unwrap().description;
    let err = Config::from_description(description).generate().unwrap_err();
    let Error::Description(d) = &err else { panic!("{err:?}") };
    assert_eq!(d.problem, Problem::F32Overflow { function: "torques", value: 1e39 });
}

#[test]
fn singular_mass_matrix_only_for_forward_dynamics() {
    rejects("singular.urdf", Some(15), "joint `j2`", "the mass matrix is singular");
    // Without forward dynamics the same robot is fine.
    let code = Config::from_file(bad("singular.urdf"))
        .functions(&[kanegen_codegen::Function::Torques, kanegen_codegen::Function::ForwardKinematics])
        .generate()
        .unwrap()
        .code;
    assert!(code.contains("pub fn torques(q: &[f64; 2]"));
    // Every function that divides by M is refused on it, not only forward dynamics.
    use kanegen_codegen::Function;
    for f in [Function::MassMatrixInverse, Function::ForwardDynamicsDerivatives] {
        let err = Config::from_file(bad("singular.urdf")).functions(&[f]).generate().unwrap_err().to_string();
        assert!(err.contains("the mass matrix is singular"), "{f}: {err}");
    }
    let inverting: Vec<&str> = Function::EVERY.iter().filter(|f| f.inverts_mass_matrix()).map(|f| f.name()).collect();
    assert_eq!(
        inverting,
        [
            "forward_dynamics",
            "forward_dynamics_derivatives",
            "mass_matrix_inverse",
            "forward_dynamics_with_payload",
            "task_space_inertia",
            "task_space_inertia_damped",
            "task_space_terms",
            "contact_dynamics",
            "impulse_dynamics"
        ]
    );
}

#[test]
fn unknown_extension_and_missing_file() {
    let err = Config::from_file("robot.yaml").generate().unwrap_err().to_string();
    assert!(err.contains("robot.yaml: file: unknown format"), "{err}");
    let err = Config::from_file("no/such/robot.urdf").generate().unwrap_err().to_string();
    assert!(err.starts_with("no/such/robot.urdf: file: "), "{err}");
}

#[test]
fn bad_lock_and_tip() {
    let hand = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots/two_finger_hand.toml");
    let err = Config::from_file(&hand).lock("thumb", 0.0).tip("left_tip").generate().unwrap_err().to_string();
    assert!(err.contains("joint `thumb`: cannot be locked: no joint has this name"), "{err}");
    let err = Config::from_file(&hand).tip("elbow").generate().unwrap_err().to_string();
    assert!(err.contains("link `elbow`: cannot be the tip: no link has this name"), "{err}");
}

#[test]
fn a_lock_outside_the_limits_prints_four_figures() {
    let robots = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots");
    for (file, joint, line) in [("ur10.toml", "wrist3", 45), ("ur10.urdf", "wrist_3_joint", 96)] {
        let err = Config::from_file(robots.join(file)).lock(joint, 1e308).generate().unwrap_err();
        let Error::Load(e) = &err else { panic!("{file}: expected a LoadError, got {err:?}") };
        assert_eq!(e.line, Some(line), "{file}: {err}");
        assert_eq!(e.element, format!("joint `{joint}`"));
        assert_eq!(e.reason, "cannot be locked at 1.000e308: outside its position limits [-6.283, 6.283]", "{file}");
    }
}

#[test]
fn description_errors_are_typed() {
    use kanegen_codegen::{DescriptionError, Fault, LinkError, Problem};
    let mut d = kanegen_codegen::Description::from(&kanegen_codegen::Robot::ur10());
    d.joints[2].link.mass = -3.0;
    let err = Config::from_description(d.clone()).multibody().unwrap_err();
    let Error::Description(DescriptionError { element, problem }) = &err else { panic!("{err:?}") };
    assert_eq!(element, "link `elbow`");
    assert_eq!(*problem, Problem::Invalid(Fault::Link(LinkError::NegativeMass(-3.0))));
    assert_eq!(err.to_string(), "link `elbow`: mass must be ≥ 0 kg, got -3");
    d.joints[2].link.mass = 4.27;
    d.joints[0].limits.velocity = Some(-1.0);
    let err = Config::from_description(d).multibody().unwrap_err();
    let Error::Description(DescriptionError { element, problem: Problem::Invalid(Fault::Limit(l)) }) = &err else {
        panic!("{err:?}")
    };
    assert_eq!((element.as_str(), l.field), ("joint `base`", "velocity"));
}

#[test]
fn the_debug_form_is_the_message_so_unwrap_in_a_build_script_reads_well() {
    let err = Config::from_file(bad("floating.urdf")).generate().unwrap_err();
    assert_eq!(format!("{err:?}"), err.to_string());
    // What `.unwrap()` in a build script prints.
    let panic = std::panic::catch_unwind(|| Config::from_file(bad("floating.urdf")).generate().unwrap()).unwrap_err();
    let msg = panic.downcast_ref::<String>().expect("a formatted panic message");
    assert!(msg.starts_with("called `Result::unwrap()` on an `Err` value: "), "{msg}");
    assert!(msg.contains("floating.urdf:10: joint `j1`: a `floating` joint is supported only at the root"), "{msg}");
    assert!(!msg.contains("LoadError") && !msg.contains("line: Some"), "{msg}");
}
