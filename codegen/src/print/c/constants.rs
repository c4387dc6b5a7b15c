//! The C header's constants: the joints' names and limits and the
//! inertial parameters, as the Rust module's constants.

use super::comments::string_literal;
use super::{literal, ModelConstants, Precision};
use std::cell::Cell;
use std::fmt::Write as _;

/// The constants' declarations, each after its comment; sets `math_h` if a
/// value needs `<math.h>` (`HUGE_VAL`).
pub(super) fn declarations(model: &ModelConstants, prefix: &str, math_h: &Cell<bool>) -> String {
    let joints = &model.joints;
    let upper = prefix.to_ascii_uppercase();
    let n = joints.len();
    let mut decls = String::new();
    let _ =
        writeln!(decls, "/* Number of moving joints: the length of every joint vector. */\n#define {upper}_DOF {n}\n");
    if model.floating_base {
        let _ = writeln!(
            decls,
            "/* A floating base (Pinocchio's free-flyer conventions): q = [x, y, z, qx, qy, qz, qw, joints...], the \
             base origin in the world (m), its unit quaternion (not normalised), the joints; v = [v; w, joint rates], \
             the base twist in base axes; torques give the base wrench [f; n] in base axes first. Derivatives with respect \
             to q are in the tangent space (NV columns, column j = d/de f(integrate(q, e e_j, 1)) at e = 0, as \
             Pinocchio's); forward_dynamics_derivatives' minv is dvdot/dtau, the NU joint columns of M^-1 (NV x NU); \
             coriolis_matrix is Pinocchio's computeCoriolisMatrix; jacobian_dot and jacobian_dot_qd are along the \
             motion, world axes, without gravity. */\n\
             #define {upper}_NQ {}\n#define {upper}_NV {}\n#define {upper}_NU {n}\n",
            n + 7,
            n + 6
        );
    }
    let names: Vec<String> = joints.iter().map(|j| string_literal(j.name)).collect();
    let _ = writeln!(
    decls,
    "/* The joint names, in the order of every joint vector. */\nstatic const char *const {prefix}_joint_names[{upper}_DOF] = {{{}}};",
    names.join(", ")
);
    let lit = |v: f64| literal(Precision::F64, v, math_h);
    let pos: Vec<String> =
        joints.iter().map(|j| format!("{{{}, {}}}", lit(j.position[0]), lit(j.position[1]))).collect();
    let vel: Vec<String> = joints.iter().map(|j| lit(j.velocity)).collect();
    let tor: Vec<String> = joints.iter().map(|j| lit(j.torque)).collect();
    let _ = writeln!(
        decls,
        "/* Position limits [lower, upper] (rad; m for prismatic joints); infinite where none is given. */\n\
     static const double {prefix}_position_limits[{upper}_DOF][2] = {{{}}};\n\
     /* Velocity limits, max |qd| (rad/s; m/s); infinite where none is given. */\n\
     static const double {prefix}_velocity_limits[{upper}_DOF] = {{{}}};\n\
     /* Torque limits, max |tau| (N m; N); infinite where none is given. */\n\
     static const double {prefix}_torque_limits[{upper}_DOF] = {{{}}};",
        pos.join(", "),
        vel.join(", "),
        tor.join(", ")
    );
    let list = |v: &[f64]| v.iter().map(|x| lit(*x)).collect::<Vec<_>>().join(", ");
    let nb = model.base_parameters.len();
    let base_names: Vec<String> = model.base_names.iter().map(|b| string_literal(b)).collect();
    let _ = writeln!(
        decls,
        "\n/* The standard inertial parameters, ten per body in joint order: [m, m cx, m cy, m cz, Ixx, Ixy, Ixz, \
     Iyy, Iyz, Izz] (kg, kg m, kg m^2) about the origin of the link's frame, in its axes. */\n\
     static const double {prefix}_parameters[10 * {upper}_DOF] = {{{}}};\n\
     /* The number of base parameters: the rank of the regressor. */\n#define {upper}_NUM_BASE_PARAMETERS {nb}\n\
     /* The model's base parameters. */\n\
     static const double {prefix}_base_parameters[{upper}_NUM_BASE_PARAMETERS] = {{{}}};\n\
     /* The combination of standard parameters each base parameter stands for. */\n\
     static const char *const {prefix}_base_parameter_names[{upper}_NUM_BASE_PARAMETERS] = {{{}}};",
        list(&model.parameters),
        list(&model.base_parameters),
        base_names.join(", ")
    );
    if !model.frames.is_empty() {
        let names: Vec<String> = model.frames.iter().map(|f| string_literal(f)).collect();
        let _ = writeln!(
            decls,
            "\n/* The number of frames of the frame functions. */\n#define {upper}_NUM_FRAMES {}\n\
             /* The links whose frames the frame functions report, in the order of their results. */\n\
             static const char *const {prefix}_frame_names[{upper}_NUM_FRAMES] = {{{}}};",
            names.len(),
            names.join(", ")
        );
    }
    if !model.contacts.is_empty() {
        let names: Vec<String> = model.contacts.iter().map(|f| string_literal(f)).collect();
        let _ = writeln!(
            decls,
            "\n/* The number of point contacts of contact_dynamics (its forces are [C][3], world axes, N). */\n\
             #define {upper}_NUM_CONTACTS {}\n\
             /* The links at whose frame origins contact_dynamics holds a point contact, in the order of its forces. */\n\
             static const char *const {prefix}_contact_names[{upper}_NUM_CONTACTS] = {{{}}};\n\
             /* The Baumgarte velocity gain K_d (1/s) of contact_dynamics: J_c vd + Jdot_c v = -K_d J_c v. */\n\
             #define {upper}_BAUMGARTE_KD {}",
            names.len(),
            names.join(", "),
            literal(Precision::F64, model.baumgarte_kd, math_h)
        );
    }
    decls
}
