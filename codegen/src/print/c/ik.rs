//! `PREFIX_inverse_kinematics[_f32]`: the C face of the closed form. It
//! calls the traced `PREFIX_inverse_kinematics_closed_form` (every slot's
//! angles and reach flag), then does what the Rust output's kernel does
//! for it (`ik/kernel_body.rs`, `statuses`): a non-finite slot is zeroed
//! and unreachable, each revolute angle is shifted by the multiple of 2π
//! nearest 0 into its limits (else wrapped into [−π, π] and the slot is
//! outside the limits), and a valid slot equal to an earlier valid one
//! (revolute differences modulo 2π, to the kernel's tolerance) is a
//! duplicate. The values and statuses are the Rust output's. Its helpers
//! (`PREFIX_ik_shift`, `PREFIX_ik_wrap`, …) are printed before it by
//! [`super::ik_near::helpers`], which `_near` shares.

use super::{literal, suffix, ty, ModelConstants};
use crate::print::Precision;
use std::cell::Cell;
use std::fmt::Write;

/// The wrapper's prototype, without the `;`.
pub(super) fn prototype(prefix: &str, n: usize, p: Precision) -> String {
    let (t, sfx) = (ty(p), suffix(p));
    // `pose` is not modified, but not `const`: C before C23 does not convert `double (*)[4]` to
    // `const double (*)[4]`, so a caller's array would need a cast.
    format!("void {prefix}_inverse_kinematics{sfx}({t} pose[4][4], {t} q[8][{n}], int valid[8], int status[8])")
}

/// The comment over the prototype in the header.
pub(super) fn doc(slots: &str) -> String {
    format!(
        "Inverse kinematics in closed form: every joint vector that puts the tip at `pose` (row-major, as \
         forward_kinematics fills it; m; read, not written), one fixed branch per slot. status[k]: 0 valid, 1 unreachable (the angles \
         are the branch's closest approach, finite), 2 outside the limits (some angle fits no 2*pi shift; it is in \
         [-pi, pi]), 3 a duplicate of an earlier valid slot; valid[k] = (status[k] == 0). Each revolute angle is \
         shifted by the multiple of 2*pi nearest 0 into its limits. {slots}"
    )
}

/// The wrapper's definition (after [`super::ik_near::helpers`]).
pub(super) fn definition(prefix: &str, model: &ModelConstants, p: Precision, math_h: &Cell<bool>) -> String {
    let (t, sfx) = (ty(p), suffix(p));
    let n = model.joints.len();
    let lit = |v: f64| literal(p, v, math_h);
    let list = |f: &dyn Fn(usize) -> String| (0..n).map(f).collect::<Vec<_>>().join(", ");
    let lower = list(&|i| lit(model.joints[i].position[0]));
    let upper = list(&|i| lit(model.joints[i].position[1]));
    let revolute = list(&|i| i32::from(model.joints[i].revolute).to_string());
    let (half, zero) = (lit(0.5), lit(0.0));
    let tolerance = lit(match p {
        Precision::F64 => 1e-7,
        Precision::F32 => 1e-3,
    });
    let mut out = String::new();
    let _ = write!(
        out,
        "{proto}\n{{\n\
         \x20   static const {t} lower[{n}] = {{{lower}}};\n\
         \x20   static const {t} upper[{n}] = {{{upper}}};\n\
         \x20   static const int revolute[{n}] = {{{revolute}}};\n\
         \x20   {t} reach[8], d;\n\
         \x20   int k, j, i, same, finite, inside;\n\
         \x20   {prefix}_inverse_kinematics_closed_form{sfx}(pose, q, reach);\n\
         \x20   for (k = 0; k < 8; ++k) {{\n\
         \x20       finite = 1;\n\
         \x20       inside = 1;\n\
         \x20       for (i = 0; i < {n}; ++i) {{\n\
         \x20           /* x - x is 0 only for a finite x. */\n\
         \x20           if (!(q[k][i] - q[k][i] == {zero})) {{ q[k][i] = {zero}; finite = 0; }}\n\
         \x20           if (revolute[i]) inside &= {prefix}_ik_shift{sfx}(&q[k][i], lower[i], upper[i]);\n\
         \x20           else inside &= q[k][i] >= lower[i] && q[k][i] <= upper[i];\n\
         \x20       }}\n\
         \x20       status[k] = !(reach[k] >= {half}) || !finite ? 1 : (inside ? 0 : 2);\n\
         \x20   }}\n\
         \x20   for (k = 1; k < 8; ++k) {{\n\
         \x20       for (j = 0; j < k && status[k] == 0; ++j) {{\n\
         \x20           if (status[j] != 0) continue;\n\
         \x20           same = 1;\n\
         \x20           for (i = 0; i < {n}; ++i) {{\n\
         \x20               d = q[k][i] - q[j][i];\n\
         \x20               if (revolute[i]) d = {prefix}_ik_wrap{sfx}(d);\n\
         \x20               if (!(d <= {tolerance} && d >= -{tolerance})) same = 0;\n\
         \x20           }}\n\
         \x20           if (same) status[k] = 3;\n\
         \x20       }}\n\
         \x20       valid[k] = status[k] == 0;\n\
         \x20   }}\n\
         \x20   valid[0] = status[0] == 0;\n}}\n",
        proto = prototype(prefix, n, p),
    );
    out
}
