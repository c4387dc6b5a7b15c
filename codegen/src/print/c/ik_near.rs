//! `PREFIX_inverse_kinematics_near[_f32]`: the C face of the Rust output's
//! `inverse_kinematics_near`, a port of the loops of `ik/kernel_body.rs`
//! that it calls, with the same algorithm, constants and order of
//! operations, so that the C answers are the Rust answers:
//!
//! - for an arm with a closed form, `nearest` (and its `near_seed`) over
//!   the slots of `PREFIX_inverse_kinematics`: each revolute angle of each
//!   valid slot shifted by the multiple of 2π nearest the seed within the
//!   limits, then the slot of least squared distance to the seed, the
//!   earliest on a tie;
//! - for any other arm, `damped_least_squares` with `DlsSettings::DEFAULT`
//!   (100 steps, tolerance 1e-10, `f32` 1e-5; L = 1 m/rad; λ₀² = 1e-9 m²)
//!   on `PREFIX_forward_kinematics` and `PREFIX_jacobian`: `pose_error`,
//!   the 6×6 `cholesky_solve`, the freezing of joints at their limits and
//!   the 2π shifts of the iterates.
//!
//! Also the shared helpers of the two C IK functions (the kernel's
//! `trunc`, `round`, `clamp`, `wrap_to_pi`, `shift_angle`): `trunc`
//! saturates at ±2⁶³ and gives 0 for NaN, as Rust's `as i64` does (a plain
//! C cast of such a value is undefined).

use super::{comments::Words, literal, suffix, ty, ModelConstants};
use crate::print::Precision;
use crate::schedule::Schedule;
use crate::trace::Function;
use std::cell::Cell;
use std::fmt::Write;

/// How `inverse_kinematics_near` solves, as the Rust printer decides
/// (`print/rust/ik.rs`): by the closed form if the module has it, else by
/// damped least squares if it has `forward_kinematics` and `jacobian`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Near {
    /// The nearest valid slot of `PREFIX_inverse_kinematics`.
    ClosedForm,
    /// Damped least squares.
    Numeric,
}

/// How this module's `inverse_kinematics_near` solves, `None` without one
/// (no IK for the model, or neither the closed form nor both of
/// `forward_kinematics` and `jacobian` among the schedules).
pub(super) fn near(model: &ModelConstants, schedules: &[Schedule]) -> Option<Near> {
    model.ik.as_ref()?;
    let has = |f: Function| schedules.iter().any(|s| s.traced.function == f);
    if has(Function::InverseKinematics) {
        Some(Near::ClosedForm)
    } else if has(Function::ForwardKinematics) && has(Function::Jacobian) {
        Some(Near::Numeric)
    } else {
        None
    }
}

/// Appends, for precision `p`, the IK prototypes with their comments to
/// `decls` and the helpers and definitions to `bodies`: those of
/// `inverse_kinematics` ([`super::ik`]) with a closed form, and `_near`'s.
pub(super) fn print(
    model: &ModelConstants,
    how: Near,
    words: &Words,
    p: Precision,
    (decls, bodies): (&mut String, &mut String),
    math_h: &Cell<bool>,
) {
    let (prefix, n) = (words.prefix, model.joints.len());
    bodies.push('\n');
    bodies.push_str(&helpers(prefix, p, math_h));
    if let (Near::ClosedForm, Some(ik)) = (how, &model.ik) {
        decls.push('\n');
        decls.push_str(&words.comment(&super::ik::doc(&ik.slots), p));
        let _ = writeln!(decls, "{};", super::ik::prototype(prefix, n, p));
        bodies.push('\n');
        bodies.push_str(&super::ik::definition(prefix, model, p, math_h));
    }
    decls.push('\n');
    decls.push_str(&words.comment(&doc(how, p), p));
    let _ = writeln!(decls, "{};", prototype(prefix, n, p));
    bodies.push('\n');
    bodies.push_str(&definition(prefix, model, how, p, math_h));
}

/// The prototype, without the `;`.
pub(super) fn prototype(prefix: &str, n: usize, p: Precision) -> String {
    let (t, sfx) = (ty(p), suffix(p));
    // `pose` is not `const` for the reason of `ik::prototype`.
    format!("int {prefix}_inverse_kinematics_near{sfx}({t} pose[4][4], const {t} seed[{n}], {t} q[{n}])")
}

/// The comment over the prototype in the header (code spans become C names).
pub(super) fn doc(how: Near, p: Precision) -> String {
    let common = "`pose` is the tip pose (row-major, as `forward_kinematics` fills it; m), read, not written; \
                  `seed` and the answer `q` are joint values (rad; m), and `q` may be `seed` itself. Returns 1 if \
                  a valid solution was found, else 0; `q` is written either way.";
    match how {
        Near::ClosedForm => format!(
            "The valid solution of `inverse_kinematics` nearest `seed`, as the Rust output's \
             inverse_kinematics_near: each revolute angle of each valid slot is shifted by the multiple of 2*pi \
             that brings it nearest the seed's within its limits, and the slot of least sum of squared \
             differences to the seed wins (the earliest on a tie, the earliest valid slot if the seed holds \
             NaN). {common} With no valid slot, `q` is `seed` and the result 0. No allocation; loops of fixed \
             counts."
        ),
        Near::Numeric => {
            let tolerance = match p {
                Precision::F64 => "1e-10",
                Precision::F32 => "1e-5",
            };
            format!(
                "Inverse kinematics by damped least squares on `forward_kinematics` and `jacobian`, seeded at \
                 `seed` (this arm has no closed form), as the Rust output's inverse_kinematics_near: each step \
                 dq = J^T (J J^T + lambda^2 I)^-1 e, with e = [p* - p; L 2 sin(theta/2) axis] (L = 1 m/rad) and \
                 lambda^2 = |e|^2 + 1e-9 m^2, solved by a 6x6 Cholesky; a joint at a limit that the step would \
                 push further out is frozen and the step solved again; each iterate is clamped into the limits \
                 (a revolute angle that fits shifted by 2*pi is shifted instead); at most 100 steps. {common} \
                 The result is 1 when the residual sqrt(|p* - p|^2 + L^2 |R* R^T - I|^2 / 2) is at most \
                 {tolerance}; else `q` is the last iterate (finite, within the limits). A non-finite seed entry \
                 starts at 0. No allocation; at most 100 steps of fixed-count loops."
            )
        }
    }
}

/// The static helpers of both C IK functions, printed once per precision
/// before them: each is used by `PREFIX_inverse_kinematics` or by the
/// numeric `_near` (clang warns of an unused static function).
pub(super) fn helpers(prefix: &str, p: Precision, math_h: &Cell<bool>) -> String {
    let (t, sfx) = (ty(p), suffix(p));
    let lit = |v: f64| literal(p, v, math_h);
    let (pi, tau) = (lit(std::f64::consts::PI), lit(std::f64::consts::TAU));
    let (half, one, zero) = (lit(0.5), lit(1.0), lit(0.0));
    // 2^63: `x as i64` saturates at i64::MAX, which is 2^63 again as a float.
    let big = lit(9_223_372_036_854_775_808.0);
    format!(
        "/* x rounded toward zero to a whole number: through long long (C99), saturating at +-2^63 and 0 for NaN,\n \
         * as Rust's `x as i64` (a plain cast of such a value is undefined in C). */\n\
         static {t} {prefix}_ik_trunc{sfx}({t} x)\n{{\n\
         \x20   if (x != x) return {zero};\n\
         \x20   if (x >= {big}) return {big};\n\
         \x20   if (x <= -{big}) return -{big};\n\
         \x20   return ({t})(long long)x;\n}}\n\n\
         /* x rounded to the nearest whole number, halves away from zero. */\n\
         static {t} {prefix}_ik_round{sfx}({t} x)\n{{\n\
         \x20   return {prefix}_ik_trunc{sfx}(x < {zero} ? x - {half} : x + {half});\n}}\n\n\
         /* x clamped into [lo, hi] (NaN unchanged). */\n\
         static {t} {prefix}_ik_clamp{sfx}({t} x, {t} lo, {t} hi)\n{{\n\
         \x20   return x < lo ? lo : (x > hi ? hi : x);\n}}\n\n\
         /* An angle (rad) wrapped into [-pi, pi]. */\n\
         static {t} {prefix}_ik_wrap{sfx}({t} x)\n{{\n\
         \x20   return (x >= -{pi} && x <= {pi}) ? x : x - {tau} * {prefix}_ik_round{sfx}(x / {tau});\n}}\n\n\
         /* x shifted by the multiple of 2*pi of least |m| into [lo, hi]: 1, or x wrapped into [-pi, pi]: 0. */\n\
         static int {prefix}_ik_shift{sfx}({t} *x, {t} lo, {t} hi)\n{{\n\
         \x20   {t} gap, direction, m, c;\n\
         \x20   int k;\n\
         \x20   if (*x >= lo && *x <= hi) return 1;\n\
         \x20   if (*x < lo) {{ gap = lo - *x; direction = {one}; }} else {{ gap = *x - hi; direction = -{one}; }}\n\
         \x20   /* m = ceil(gap / 2pi) */\n\
         \x20   m = {prefix}_ik_trunc{sfx}(gap / {tau});\n\
         \x20   m = m + (m < gap / {tau} ? {one} : {zero});\n\
         \x20   for (k = -1; k <= 1; ++k) {{\n\
         \x20       c = *x + direction * {tau} * (m + ({t})k);\n\
         \x20       if (m + ({t})k >= {one} && c >= lo && c <= hi) {{ *x = c; return 1; }}\n\
         \x20   }}\n\
         \x20   *x = {prefix}_ik_wrap{sfx}(*x);\n\
         \x20   return 0;\n}}\n"
    )
}

/// `static const` arrays of the limits and revolute flags, indented.
fn limits(model: &ModelConstants, p: Precision, math_h: &Cell<bool>) -> String {
    let (t, n) = (ty(p), model.joints.len());
    let lit = |v: f64| literal(p, v, math_h);
    let list = |f: &dyn Fn(usize) -> String| (0..n).map(f).collect::<Vec<_>>().join(", ");
    let lower = list(&|i| lit(model.joints[i].position[0]));
    let upper = list(&|i| lit(model.joints[i].position[1]));
    let revolute = list(&|i| i32::from(model.joints[i].revolute).to_string());
    format!(
        "    static const {t} lower[{n}] = {{{lower}}};\n\
         \x20   static const {t} upper[{n}] = {{{upper}}};\n\
         \x20   static const int revolute[{n}] = {{{revolute}}};\n"
    )
}

/// The helpers `_near` needs beyond [`helpers`] and its definition.
fn definition(prefix: &str, model: &ModelConstants, how: Near, p: Precision, math_h: &Cell<bool>) -> String {
    match how {
        Near::ClosedForm => closed_form(prefix, model, p, math_h),
        Near::Numeric => numeric(prefix, model, p, math_h),
    }
}

/// `nearest` and `near_seed` over `PREFIX_inverse_kinematics`'s slots.
fn closed_form(prefix: &str, model: &ModelConstants, p: Precision, math_h: &Cell<bool>) -> String {
    let (t, sfx, n) = (ty(p), suffix(p), model.joints.len());
    let lit = |v: f64| literal(p, v, math_h);
    let (tau, zero) = (lit(std::f64::consts::TAU), lit(0.0));
    let mut out = String::new();
    let _ = write!(
        out,
        "/* The value x + 2*pi*m (revolute) nearest seed among those in [lo, hi]; x itself for a prismatic joint,\n \
         * a non-finite seed, or when no shift fits (the kernel's near_seed). */\n\
         static {t} {prefix}_ik_near_seed{sfx}({t} x, {t} seed, {t} lo, {t} hi, int revolute)\n{{\n\
         \x20   {t} target, m, c, d, best = x, best_distance = {zero};\n\
         \x20   int k, have;\n\
         \x20   /* seed - seed is 0 only for a finite seed. */\n\
         \x20   if (!revolute || !(seed - seed == {zero})) return x;\n\
         \x20   target = {prefix}_ik_clamp{sfx}(seed, lo, hi);\n\
         \x20   m = {prefix}_ik_round{sfx}((target - x) / {tau});\n\
         \x20   /* `have` stands for the kernel's infinite first distance when x is outside the limits. */\n\
         \x20   have = lo <= x && x <= hi;\n\
         \x20   if (have) best_distance = x - target < {zero} ? target - x : x - target;\n\
         \x20   for (k = -1; k <= 1; ++k) {{\n\
         \x20       c = x + {tau} * (m + ({t})k);\n\
         \x20       d = c - target < {zero} ? target - c : c - target;\n\
         \x20       if (lo <= c && c <= hi && (!have || d < best_distance)) {{ best = c; best_distance = d; have = 1; }}\n\
         \x20   }}\n\
         \x20   return best;\n}}\n\n\
         {proto}\n{{\n\
         {limits}\
         \x20   {t} slots[8][{n}], distance, best_distance = {zero}, c;\n\
         \x20   int valid[8], status[8], k, i, best = -1;\n\
         \x20   {prefix}_inverse_kinematics{sfx}(pose, slots, valid, status);\n\
         \x20   for (k = 0; k < 8; ++k) {{\n\
         \x20       if (status[k] != 0) continue;\n\
         \x20       distance = {zero};\n\
         \x20       for (i = 0; i < {n}; ++i) {{\n\
         \x20           c = {prefix}_ik_near_seed{sfx}(slots[k][i], seed[i], lower[i], upper[i], revolute[i]);\n\
         \x20           distance += (c - seed[i]) * (c - seed[i]);\n\
         \x20       }}\n\
         \x20       /* The earliest on a tie; with a NaN distance (a NaN seed) the earliest valid slot. */\n\
         \x20       if (best < 0 || distance < best_distance) {{ best = k; best_distance = distance; }}\n\
         \x20   }}\n\
         \x20   if (best < 0) {{\n\
         \x20       for (i = 0; i < {n}; ++i) q[i] = seed[i];\n\
         \x20       return 0;\n\
         \x20   }}\n\
         \x20   for (i = 0; i < {n}; ++i)\n\
         \x20       q[i] = {prefix}_ik_near_seed{sfx}(slots[best][i], seed[i], lower[i], upper[i], revolute[i]);\n\
         \x20   return 1;\n}}\n",
        proto = prototype(prefix, n, p),
        limits = limits(model, p, math_h),
    );
    out
}

/// `pose_error`, `cholesky_solve`, `step` and `damped_least_squares`.
fn numeric(prefix: &str, model: &ModelConstants, p: Precision, math_h: &Cell<bool>) -> String {
    let (t, sfx, n) = (ty(p), suffix(p), model.joints.len());
    let lit = |v: f64| literal(p, v, math_h);
    let (half, one, zero, three) = (lit(0.5), lit(1.0), lit(0.0), lit(3.0));
    // `DlsSettings::DEFAULT` of the kernel.
    let tolerance = lit(match p {
        Precision::F64 => 1e-10,
        Precision::F32 => 1e-5,
    });
    let (scale, damping, steps) = (lit(1.0), lit(1e-9), 100);
    let sqrt = format!("{prefix}_sqrt{sfx}");
    let mut out = String::new();
    let _ = write!(
        out,
        "/* The weighted pose error e = [p* - p; L omega] (m) of the tip pose t against pose, omega = 2 sin(theta/2) axis\n \
         * of R* R^T; returns the squared residual |p* - p|^2 + L^2 |R* R^T - I|^2 / 2 (the kernel's pose_error). */\n\
         static {t} {prefix}_ik_pose_error{sfx}({t} pose[4][4], {t} t[4][4], {t} e[6])\n{{\n\
         \x20   const {t} scale = {scale};\n\
         \x20   {t} r[3][3], v[3], omega[3], column[3], position = {zero}, defect = {zero}, d, trace, cos_half;\n\
         \x20   int i, j, k;\n\
         \x20   for (i = 0; i < 3; ++i) {{\n\
         \x20       for (j = 0; j < 3; ++j) {{\n\
         \x20           r[i][j] = pose[i][0] * t[j][0] + pose[i][1] * t[j][1] + pose[i][2] * t[j][2];\n\
         \x20           d = i == j ? r[i][j] - {one} : r[i][j];\n\
         \x20           defect += d * d;\n\
         \x20       }}\n\
         \x20       e[i] = pose[i][3] - t[i][3];\n\
         \x20       position += e[i] * e[i];\n\
         \x20   }}\n\
         \x20   v[0] = {half} * (r[2][1] - r[1][2]);\n\
         \x20   v[1] = {half} * (r[0][2] - r[2][0]);\n\
         \x20   v[2] = {half} * (r[1][0] - r[0][1]);\n\
         \x20   trace = r[0][0] + r[1][1] + r[2][2];\n\
         \x20   cos_half = {half} * {sqrt}({one} + trace);\n\
         \x20   if (cos_half >= {half}) {{\n\
         \x20       for (i = 0; i < 3; ++i) omega[i] = v[i] / cos_half;\n\
         \x20   }} else {{\n\
         \x20       /* Beyond 120 degrees: the axis from the symmetric part's column of largest diagonal, along v. */\n\
         \x20       const {t} c = {half} * (trace - {one});\n\
         \x20       {t} norm, along, gain;\n\
         \x20       k = r[0][0] >= r[1][1] && r[0][0] >= r[2][2] ? 0 : (r[1][1] >= r[2][2] ? 1 : 2);\n\
         \x20       for (i = 0; i < 3; ++i) column[i] = {half} * (r[i][k] + r[k][i]);\n\
         \x20       column[k] -= c;\n\
         \x20       norm = {sqrt}(column[0] * column[0] + column[1] * column[1] + column[2] * column[2]);\n\
         \x20       along = column[0] * v[0] + column[1] * v[1] + column[2] * v[2];\n\
         \x20       gain = norm > {zero} ? {sqrt}({three} - trace) / norm : {zero};\n\
         \x20       gain = along < {zero} ? -gain : gain;\n\
         \x20       for (i = 0; i < 3; ++i) omega[i] = column[i] * gain;\n\
         \x20   }}\n\
         \x20   for (i = 0; i < 3; ++i) e[i + 3] = scale * omega[i];\n\
         \x20   return position + scale * scale * {half} * defect;\n}}\n\n\
         /* Solves a y = b for a symmetric positive definite 6x6 a (its lower triangle is read) by Cholesky, a = L L^T:\n \
         * 1, or 0 if a pivot is not positive (or NaN) (the kernel's cholesky_solve). */\n\
         static int {prefix}_ik_cholesky{sfx}({t} a[6][6], const {t} b[6], {t} y[6])\n{{\n\
         \x20   {t} l[6][6], d, s;\n\
         \x20   int i, j, k;\n\
         \x20   for (i = 0; i < 6; ++i)\n\
         \x20       for (j = 0; j < 6; ++j) l[i][j] = {zero};\n\
         \x20   for (j = 0; j < 6; ++j) {{\n\
         \x20       d = a[j][j];\n\
         \x20       for (k = 0; k < j; ++k) d -= l[j][k] * l[j][k];\n\
         \x20       if (d <= {zero} || d != d) return 0;\n\
         \x20       l[j][j] = {sqrt}(d);\n\
         \x20       for (i = j + 1; i < 6; ++i) {{\n\
         \x20           s = a[i][j];\n\
         \x20           for (k = 0; k < j; ++k) s -= l[i][k] * l[j][k];\n\
         \x20           l[i][j] = s / l[j][j];\n\
         \x20       }}\n\
         \x20   }}\n\
         \x20   for (i = 0; i < 6; ++i) {{\n\
         \x20       s = b[i];\n\
         \x20       for (k = 0; k < i; ++k) s -= l[i][k] * y[k];\n\
         \x20       y[i] = s / l[i][i];\n\
         \x20   }}\n\
         \x20   for (i = 5; i >= 0; --i) {{\n\
         \x20       s = y[i];\n\
         \x20       for (k = i + 1; k < 6; ++k) s -= l[k][i] * y[k];\n\
         \x20       y[i] = s / l[i][i];\n\
         \x20   }}\n\
         \x20   return 1;\n}}\n\n\
         /* Joint i's share of the step J^T y. */\n\
         static {t} {prefix}_ik_step{sfx}({t} jac[6][{n}], int i, const {t} y[6])\n{{\n\
         \x20   {t} d = {zero};\n\
         \x20   int r;\n\
         \x20   for (r = 0; r < 6; ++r) d += jac[r][i] * y[r];\n\
         \x20   return d;\n}}\n\n\
         {proto}\n{{\n\
         {limits}\
         \x20   const {t} scale = {scale}, damping = {damping};\n\
         \x20   {t} t[4][4], jac[6][{n}], a[6][6], e[6], y[6], r2, residual, s, d, x, shifted;\n\
         \x20   int iterations, converged, pass, frozen, finite, moves, fits, i, r, c;\n\
         \x20   for (i = 0; i < {n}; ++i)\n\
         \x20       q[i] = {prefix}_ik_clamp{sfx}(seed[i] - seed[i] == {zero} ? seed[i] : {zero}, lower[i], upper[i]);\n\
         \x20   for (iterations = 0;; ++iterations) {{\n\
         \x20       {prefix}_forward_kinematics{sfx}(q, t);\n\
         \x20       r2 = {prefix}_ik_pose_error{sfx}(pose, t, e);\n\
         \x20       residual = r2 != r2 ? r2 : {sqrt}(r2);\n\
         \x20       converged = residual <= {tolerance};\n\
         \x20       if (converged || !(residual - residual == {zero}) || iterations >= {steps}) return converged;\n\
         \x20       {prefix}_jacobian{sfx}(q, jac);\n\
         \x20       for (r = 3; r < 6; ++r)\n\
         \x20           for (i = 0; i < {n}; ++i) jac[r][i] *= scale;\n\
         \x20       /* A joint at a limit that the step pushes out (and no turn brings back) is frozen, its column\n\
         \x20        * zeroed, and the step solved again. */\n\
         \x20       for (pass = 0; pass <= {n}; ++pass) {{\n\
         \x20           for (r = 0; r < 6; ++r) {{\n\
         \x20               for (c = 0; c <= r; ++c) {{\n\
         \x20                   s = {zero};\n\
         \x20                   for (i = 0; i < {n}; ++i) s += jac[r][i] * jac[c][i];\n\
         \x20                   a[r][c] = s;\n\
         \x20               }}\n\
         \x20               a[r][r] += r2 + damping;\n\
         \x20           }}\n\
         \x20           if (!{prefix}_ik_cholesky{sfx}(a, e, y)) return converged;\n\
         \x20           frozen = 0;\n\
         \x20           for (i = 0; i < {n}; ++i) {{\n\
         \x20               d = {prefix}_ik_step{sfx}(jac, i, y);\n\
         \x20               x = q[i] + d;\n\
         \x20               fits = revolute[i] && {prefix}_ik_shift{sfx}(&x, lower[i], upper[i]);\n\
         \x20               if (((q[i] <= lower[i] && d < {zero}) || (q[i] >= upper[i] && d > {zero})) && !fits) {{\n\
         \x20                   for (r = 0; r < 6; ++r) jac[r][i] = {zero};\n\
         \x20                   frozen = 1;\n\
         \x20               }}\n\
         \x20           }}\n\
         \x20           if (!frozen) break;\n\
         \x20       }}\n\
         \x20       /* No finite step, or none at all (every joint frozen): stop here. */\n\
         \x20       finite = 1;\n\
         \x20       moves = 0;\n\
         \x20       for (i = 0; i < {n}; ++i) {{\n\
         \x20           d = {prefix}_ik_step{sfx}(jac, i, y);\n\
         \x20           if (!(d - d == {zero})) finite = 0;\n\
         \x20           if (d != {zero}) moves = 1;\n\
         \x20       }}\n\
         \x20       if (!finite || !moves) return converged;\n\
         \x20       for (i = 0; i < {n}; ++i) {{\n\
         \x20           x = q[i] + {prefix}_ik_step{sfx}(jac, i, y);\n\
         \x20           shifted = x;\n\
         \x20           fits = {prefix}_ik_shift{sfx}(&shifted, lower[i], upper[i]);\n\
         \x20           q[i] = fits && revolute[i] ? shifted : {prefix}_ik_clamp{sfx}(x, lower[i], upper[i]);\n\
         \x20       }}\n\
         \x20   }}\n}}\n",
        proto = prototype(prefix, n, p),
        limits = limits(model, p, math_h),
    );
    out
}
