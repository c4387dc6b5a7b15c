//! Stage 4 for C99: print the same [`Schedule`]s as the Rust printer, as
//! a header `NAME.h` and a source `NAME.c`.
//!
//! - Every generated function becomes `void NAME_fn(const double q[N], …,
//!   double out[R][C])`: the arguments in the Rust order, then one
//!   caller-owned output array per returned array, row-major, in the Rust
//!   order (a Rust tuple gives one output per element). A Rust struct
//!   return (`all_terms`) becomes one pointer to a C struct with the same
//!   fields (`NAME_AllTerms *terms`), so one call fills every field.
//! - `float` variants are suffixed `_f32`.
//! - No allocation, no branches, no written globals: `const` locals, the
//!   angles' small local arrays (filled by the `sin_cos` helper), stores to
//!   the outputs.
//! - Expressions keep the Rust printer's evaluation order and grouping
//!   (the same minimal parentheses: `a − (b − c)` keeps its own), so a C
//!   compiler that does not contract or reassociate (no `-ffast-math`,
//!   `-ffp-contract=off`, which `-std=c99` implies for GCC) computes the
//!   same IEEE 754 values as the Rust code with the same `sin`/`cos`.
//!
//! `sin`/`cos` are by default kanegen's own branch-free polynomial, the
//! same as the Rust output's ([`CMath::Poly`], `static inline` helpers in
//! `NAME.c`: `NAME_sin_cos`, and `NAME_sin_cos_lanes` for the angles of
//! one SSE register side by side; no `-lm`), or `<math.h>`'s
//! ([`CMath::Libm`], link with `-lm`).

use super::{ModelConstants, Prec, Precision};
use crate::schedule::fused::{self, MulAdd};
use crate::schedule::{Name, Schedule, SinCos, Step};
use crate::sym::{Graph, Id, Node, OpCount};
use crate::trace::{Function, Returns, Shape};
pub use comments::ascii;
use comments::Words;
use std::cell::Cell;
use std::fmt::Write as _;

/// How the C output computes `sin` and `cos`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CMath {
    /// kanegen's branch-free Cody–Waite reduction and polynomial
    /// ([`crate::print::trig`]), as the Rust output's `sin_cos`: the same
    /// values, bit for bit; needs no `-lm`.
    Poly,
    /// `<math.h>`'s `sin`/`cos` (`sinf`/`cosf`); link with `-lm`.
    Libm,
}

/// What the two C files are called and what they contain.
#[derive(Clone, Copy, Debug)]
pub struct CLayout<'a> {
    /// The identifier prefix of every function, type and constant (`ur10`).
    pub prefix: &'a str,
    /// The header's file name, as the source includes it (`ur10.h`).
    pub header_file: &'a str,
    /// Also print the `float` variants, suffixed `_f32`.
    pub f32: bool,
    /// How `sin` and `cos` are computed.
    pub math: CMath,
    /// Write `a · b ± c` as `<math.h>`'s `fma(a, b, c)` ([`crate::schedule::fused`]).
    pub fma: bool,
    /// Comments in ASCII only ([`ascii`]); else the Rust docs' UTF-8 maths (`τ`, `q̈`, `⁰T`).
    pub ascii: bool,
}

/// The printed header and source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CFiles {
    /// `NAME.h`: constants, structs, prototypes.
    pub header: String,
    /// `NAME.c`: the definitions.
    pub source: String,
}

/// `name` made a C identifier: letters, digits and `_` kept (lower-cased),
/// anything else `_`, and a leading digit (or nothing at all) prefixed
/// with `robot_`.
pub fn identifier(name: &str) -> String {
    let mut id: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || c == '_' { c.to_ascii_lowercase() } else { '_' })
        .collect();
    if id.is_empty() || id.starts_with(|c: char| c.is_ascii_digit()) {
        id.insert_str(0, "robot_");
    }
    id
}

/// The C type of a precision.
fn ty(p: Precision) -> &'static str {
    match p {
        Precision::F64 => "double",
        Precision::F32 => "float",
    }
}

/// The function-name suffix of a precision.
fn suffix(p: Precision) -> &'static str {
    match p {
        Precision::F64 => "",
        Precision::F32 => "_f32",
    }
}

/// A C floating constant that reads back as the same value: the shortest
/// round-trip decimal (Rust's `{:?}`, always with a `.` or an exponent),
/// `f`-suffixed for `float`, with `-` in front of negative values (as the
/// Rust printer, `-0.0` prints as `0.0`). Non-finite values use `<math.h>`'s
/// `HUGE_VAL`/`NAN` and set `math_h`.
fn literal(p: Precision, v: f64, math_h: &Cell<bool>) -> String {
    let (finite, negative) = match p {
        Precision::F64 => (v.is_finite(), v.is_sign_negative() && v != 0.0),
        Precision::F32 => ((v as f32).is_finite(), (v as f32).is_sign_negative() && v != 0.0),
    };
    let sign = if negative { "-" } else { "" };
    if !finite {
        math_h.set(true);
        return match (v.is_nan(), p) {
            (true, Precision::F64) => "NAN".into(),
            (true, Precision::F32) => "(float)NAN".into(),
            (false, Precision::F64) => format!("{sign}HUGE_VAL"),
            (false, Precision::F32) => format!("{sign}HUGE_VALF"),
        };
    }
    match p {
        Precision::F64 => format!("{sign}{:?}", v.abs()),
        Precision::F32 => format!("{sign}{:?}f", (v as f32).abs()),
    }
}

/// Renders nodes as C expressions: a bound node by its name, any other
/// node inlined, with the Rust printer's parentheses.
struct Renderer<'a> {
    graph: &'a Graph,
    prec: Precision,
    args: &'a [&'a str],
    names: &'a [Option<Name>],
    prefix: &'a str,
    math: CMath,
    /// Whether sums with an inlined product are `fma(a, b, c)`.
    fma: bool,
    /// How many `sin_cos` results (`sc0`, `sc1`, …) and angle
    /// calls (`angles0`, `sin0`, `cos0`, …) this function has bound.
    pairs: Cell<usize>,
    /// Whether `<math.h>` is needed.
    math_h: &'a Cell<bool>,
}

impl Renderer<'_> {
    fn expr(&self, id: Id) -> (String, Prec) {
        match self.names[id.0 as usize] {
            Some(name) => (name.to_string(), Prec::Atom),
            None => self.definition(id),
        }
    }

    /// `−x`: a constant as its negated literal.
    fn negated(&self, id: Id) -> String {
        match (self.names[id.0 as usize], self.graph.node(id)) {
            (None, Node::Const(bits)) => literal(self.prec, -f64::from_bits(bits), self.math_h),
            _ => match self.expr(id) {
                (t, Prec::Atom) => format!("-{t}"),
                (t, _) => format!("-({t})"),
            },
        }
    }

    /// `fma(±a, b, ±c)` (`fmaf` in `float`), as the Rust printer's `mul_add`.
    fn mul_add(&self, m: MulAdd) -> String {
        self.math_h.set(true);
        let a = if m.negate_product { self.negated(m.a) } else { self.expr(m.a).0 };
        let c = if m.negate_addend { self.negated(m.c) } else { self.expr(m.c).0 };
        let f = if self.prec == Precision::F32 { "fmaf" } else { "fma" };
        format!("{f}({a}, {}, {c})", self.expr(m.b).0)
    }

    fn definition(&self, id: Id) -> (String, Prec) {
        if let Some(m) = self.fma.then(|| fused::mul_add(self.graph, self.names, id)).flatten() {
            return (self.mul_add(m), Prec::Atom);
        }
        let bin = |a: Id, b: Id, op: &str, p: Prec| {
            let l = match self.expr(a) {
                (t, q) if q < p => format!("({t})"),
                (t, _) => t,
            };
            // The right operand keeps its own grouping at equal precedence.
            let r = match self.expr(b) {
                (t, q) if q <= p => format!("({t})"),
                (t, _) => t,
            };
            (format!("{l} {op} {r}"), p)
        };
        match self.graph.node(id) {
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                let p = if v.is_sign_negative() && v != 0.0 { Prec::Unary } else { Prec::Atom };
                (literal(self.prec, v, self.math_h), p)
            }
            Node::Input { arg, index } => match self.args[arg as usize] {
                "pose" => (format!("pose[{}][{}]", index / 4, index % 4), Prec::Atom),
                a if crate::trace::is_scalar_arg(a) => (a.to_string(), Prec::Atom),
                a => (format!("{a}[{index}]"), Prec::Atom),
            },
            Node::Add(a, b) => bin(a, b, "+", Prec::Sum),
            Node::Sub(a, b) => bin(a, b, "-", Prec::Sum),
            Node::Mul(a, b) => bin(a, b, "*", Prec::Product),
            Node::Div(a, b) => bin(a, b, "/", Prec::Product),
            Node::Neg(a) => match self.expr(a) {
                (t, Prec::Atom) => (format!("-{t}"), Prec::Unary),
                (t, _) => (format!("-({t})"), Prec::Unary),
            },
            // Bound by their sin/cos step; reached only for a lone sin/cos.
            Node::Sin(a) => (self.trig(self.expr(a).0, "sin", "s"), Prec::Atom),
            Node::Cos(a) => (self.trig(self.expr(a).0, "cos", "c"), Prec::Atom),
            Node::Sign(a) => (format!("{}_sign{}({})", self.prefix, suffix(self.prec), self.expr(a).0), Prec::Atom),
            Node::Atan2(y, x) => (
                format!("{}_atan2{}({}, {})", self.prefix, suffix(self.prec), self.expr(y).0, self.expr(x).0),
                Prec::Atom,
            ),
            Node::Sqrt(a) => (format!("{}_sqrt{}({})", self.prefix, suffix(self.prec), self.expr(a).0), Prec::Atom),
        }
    }

    /// `sin(x)` or `cos(x)` alone: libm's function, or a member of the
    /// polynomial's result (`NAME_sin_cos(x).s`, as Rust's `sin_cos(x).0`).
    fn trig(&self, x: String, libm: &str, member: &str) -> String {
        match self.math {
            CMath::Libm => {
                self.math_h.set(true);
                format!("{libm}{}({x})", if self.prec == Precision::F32 { "f" } else { "" })
            }
            CMath::Poly => format!("{}_sin_cos{}({x}).{member}", self.prefix, suffix(self.prec)),
        }
    }

    /// The number of the next `sc{k}` result or `angles{k}` call.
    fn next_binding(&self) -> usize {
        let k = self.pairs.get();
        self.pairs.set(k + 1);
        k
    }

    /// The name of a `sin_cos` result, if it is used.
    fn bound(&self, id: Option<Id>) -> Option<Name> {
        id.and_then(|id| self.names[id.0 as usize])
    }

    /// One call of [`Schedule::angle_calls`], a `None` as a zero angle:
    /// `const double angles0[4] = {q[0], q[1], q[2], 0.0}; double sin0[4],
    /// cos0[4];`, one `NAME_sin_cos_lanes(angles0 + i, sin0 + i, cos0 + i);`
    /// per register, then `const double s1 = sin0[0];` for each used result.
    fn angles(&self, call: &[Option<SinCos>], out: &mut String) {
        let (t, n, lanes) = (ty(self.prec), call.len(), self.prec.sse_lanes());
        let k = self.next_binding();
        let zero = literal(self.prec, 0.0, self.math_h);
        let args: Vec<String> = call.iter().map(|a| a.map_or_else(|| zero.clone(), |a| self.expr(a.arg).0)).collect();
        let _ = writeln!(out, "    const {t} angles{k}[{n}] = {{{}}};", args.join(", "));
        let _ = writeln!(out, "    {t} sin{k}[{n}], cos{k}[{n}];");
        let helper = format!("{}_sin_cos_lanes{}", self.prefix, suffix(self.prec));
        for i in (0..n).step_by(lanes) {
            let _ = match i {
                0 => writeln!(out, "    {helper}(angles{k}, sin{k}, cos{k});"),
                i => writeln!(out, "    {helper}(angles{k} + {i}, sin{k} + {i}, cos{k} + {i});"),
            };
        }
        for (i, a) in call.iter().enumerate() {
            for (array, id) in a.iter().flat_map(|a| [("sin", a.sin), ("cos", a.cos)]) {
                if let Some(name) = self.bound(id) {
                    let _ = writeln!(out, "    const {t} {name} = {array}{k}[{i}];");
                }
            }
        }
    }

    /// The statements of one step, indented.
    fn step(&self, step: Step, out: &mut String) {
        let t = ty(self.prec);
        match step {
            Step::Let(id) => {
                let name = self.names[id.0 as usize].map(|n| n.to_string()).unwrap_or_default();
                let _ = writeln!(out, "    const {t} {name} = {};", self.definition(id).0);
            }
            Step::SinCos(SinCos { arg, sin, cos }) => {
                let x = self.expr(arg).0;
                match self.math {
                    CMath::Libm => {
                        for (f, member, id) in [("sin", "s", sin), ("cos", "c", cos)] {
                            if let Some(n) = self.bound(id) {
                                let _ = writeln!(out, "    const {t} {n} = {};", self.trig(x.clone(), f, member));
                            }
                        }
                    }
                    CMath::Poly => {
                        let k = self.next_binding();
                        let rt = math::result_type(self.prefix, self.prec);
                        let _ =
                            writeln!(out, "    const {rt} sc{k} = {}_sin_cos{}({x});", self.prefix, suffix(self.prec));
                        for (member, id) in [("s", sin), ("c", cos)] {
                            if let Some(n) = self.bound(id) {
                                let _ = writeln!(out, "    const {t} {n} = sc{k}.{member};");
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The C names of a function's outputs, one per returned array (a
/// struct return has one: the pointer to the struct).
fn output_names(f: Function, returns: &Returns) -> Vec<String> {
    let names: &[&str] = match f {
        Function::ForwardKinematics => &["t"],
        Function::Jacobian => &["jac"],
        Function::Torques | Function::KaneTorques | Function::TorquesWithPayload => &["tau"],
        Function::Gravity | Function::GravityWithPayload => &["g"],
        Function::MassMatrix | Function::MassMatrixWithPayload => &["m"],
        Function::Bias | Function::BiasWithPayload => &["b"],
        Function::ForwardDynamics | Function::ForwardDynamicsWithPayload => &["qdd"],
        Function::Regressor => &["y"],
        Function::BaseRegressor => &["yb"],
        Function::BaseParametersOf => &["base"],
        Function::TorquesDerivatives => &["tau", "dtau_dq", "dtau_dqd"],
        Function::ForwardDynamicsDerivatives => &["qdd", "dqdd_dq", "dqdd_dqd", "minv"],
        Function::MassMatrixInverse => &["minv"],
        Function::CoriolisMatrix => &["c"],
        Function::JacobianDot => &["jdot"],
        Function::JacobianDotQd => &["jdot_qd"],
        Function::FramePlacements => &["t"],
        Function::FrameJacobians => &["jac"],
        Function::FrameJacobiansDotV => &["jdot_v"],
        Function::AllTerms => &["terms"],
        Function::InverseKinematics => &["q", "reach"],
        Function::TaskSpaceInertia | Function::TaskSpaceInertiaDamped => &["inertia"],
        Function::TaskSpaceTerms => &["terms"],
        Function::Manipulability => &["w", "ratio"],
        Function::Integrate => &["q_next"],
        Function::Difference => &["v"],
        Function::CenterOfMass => &["com"],
        Function::CenterOfMassJacobian => &["jac_com"],
        Function::CentroidalMomentumMatrix => &["ag"],
        Function::CentroidalMomentumMatrixDotV => &["ag_dot_v"],
        Function::ContactDynamics => &["vd", "forces"],
        Function::ImpulseDynamics => &["v_after", "impulses"],
    };
    let wanted = match returns {
        Returns::Struct { .. } => 1,
        r => r.parts().len(),
    };
    if names.len() == wanted {
        names.iter().map(|n| n.to_string()).collect()
    } else {
        (0..wanted).map(|k| format!("out{k}")).collect()
    }
}

/// `name[n]` or `name[rows][cols]`.
fn declarator(name: &str, shape: Shape) -> String {
    match shape {
        Shape::Vector(n) => format!("{name}[{n}]"),
        Shape::Matrix(r, c) => format!("{name}[{r}][{c}]"),
        Shape::Stack(k, r, c) => format!("{name}[{k}][{r}][{c}]"),
        Shape::Scalar => format!("*{name}"),
    }
}

/// The C type of a struct return: `NAME_AllTerms`, `NAME_AllTerms_f32`.
fn struct_type(prefix: &str, name: &str, p: Precision) -> String {
    format!("{prefix}_{name}{}", suffix(p))
}

/// The prototype of one function, without the `;`.
fn prototype(s: &Schedule, prefix: &str, p: Precision) -> String {
    let f = s.traced.function;
    let t = ty(p);
    let param = |(a, n): (&&str, &usize)| match *a {
        // Not `const`: C before C23 does not convert `double (*)[4]` to `const double (*)[4]`.
        "pose" => format!("{t} pose[4][4]"),
        a if crate::trace::is_scalar_arg(a) => format!("{t} {a}"),
        a => format!("const {t} {a}[{n}]"),
    };
    let mut params: Vec<String> = f.args().iter().zip(&s.traced.arg_lens).map(param).collect();
    let outs = output_names(f, &s.traced.shape);
    match &s.traced.shape {
        Returns::Struct { name, .. } => params.push(format!("{} *{}", struct_type(prefix, name, p), outs[0])),
        r => params.extend(r.parts().iter().zip(&outs).map(|(shape, o)| format!("{t} {}", declarator(o, *shape)))),
    }
    format!("void {prefix}_{}{}({})", f.printed_name(), suffix(p), params.join(", "))
}

/// The lvalue of each scalar output, row-major, in the order of the
/// traced outputs.
fn lvalues(s: &Schedule) -> Vec<String> {
    let outs = output_names(s.traced.function, &s.traced.shape);
    let element = |base: &str, shape: Shape, k: usize| match shape {
        Shape::Vector(_) => format!("{base}[{k}]"),
        Shape::Matrix(_, c) => format!("{base}[{}][{}]", k / c, k % c),
        Shape::Stack(_, r, c) => format!("{base}[{}][{}][{}]", k / (r * c), (k % (r * c)) / c, k % c),
        Shape::Scalar => format!("*{base}"),
    };
    match &s.traced.shape {
        Returns::Struct { fields, .. } => fields
            .iter()
            .flat_map(|(field, shape)| {
                let base = format!("{}->{field}", outs[0]);
                (0..shape.len()).map(move |k| element(&base, *shape, k))
            })
            .collect(),
        r => r
            .parts()
            .iter()
            .zip(&outs)
            .flat_map(|(shape, o)| (0..shape.len()).map(move |k| element(o, *shape, k)))
            .collect(),
    }
}

/// One function's definition.
fn definition(s: &Schedule, layout: &CLayout, p: Precision, math_h: &Cell<bool>) -> String {
    let traced = s.traced;
    let args = traced.function.args();
    let r = Renderer {
        graph: &traced.graph,
        prec: p,
        args,
        names: &s.names,
        prefix: layout.prefix,
        math: layout.math,
        fma: layout.fma,
        pairs: Cell::new(0),
        math_h,
    };
    let mut out = format!("{}\n{{\n", prototype(s, layout.prefix, p));
    // An argument no output depends on (a gantry's forward kinematics
    // ignores nothing, but a locked tree may): silence -Wunused-parameter.
    for (k, a) in args.iter().enumerate() {
        let used = traced
            .graph
            .nodes()
            .iter()
            .zip(&s.live)
            .any(|(n, l)| *l && matches!(n, Node::Input { arg, .. } if *arg as usize == k));
        if !used {
            let _ = writeln!(out, "    (void){a};");
        }
    }
    // With the polynomial, the angles of the arguments are computed side
    // by side, as in the Rust output ([`crate::print::rust::function`]).
    let (before, calls, after) = s.batched(layout.math == CMath::Poly, p.sse_lanes());
    for step in before {
        r.step(*step, &mut out);
    }
    for call in &calls {
        r.angles(call, &mut out);
    }
    for step in after {
        r.step(*step, &mut out);
    }
    for (lv, o) in lvalues(s).iter().zip(&traced.outputs) {
        let _ = writeln!(out, "    {lv} = {};", r.expr(*o).0);
    }
    out.push_str("}\n");
    out
}

/// The header and source of a module: constants, then per precision the
/// struct types, prototypes and definitions.
pub fn files(robot: &str, model: &ModelConstants, schedules: &[Schedule], layout: CLayout) -> CFiles {
    let prefix = layout.prefix;
    let upper = prefix.to_ascii_uppercase();
    let words = Words { prefix, ascii: layout.ascii };
    let precisions: &[Precision] = if layout.f32 { &[Precision::F64, Precision::F32] } else { &[Precision::F64] };
    let op_counts: Vec<(Function, OpCount)> = schedules.iter().map(|s| (s.traced.function, s.ops)).collect();
    let (header_math, source_math) = (Cell::new(false), Cell::new(false));

    let mut decls = constants::declarations(model, prefix, &header_math);

    let mut bodies = String::new();
    let poly = layout.math == CMath::Poly && schedules.iter().any(|s| s.needs.sin_cos);
    // Only if called: clang warns of an unused `static inline` function.
    let lanes = layout.math == CMath::Poly && schedules.iter().any(Schedule::batches_angles);
    let sign = schedules.iter().any(|s| s.needs.sign);
    let atan2_sqrt = schedules.iter().any(|s| s.needs.atan2_sqrt);
    let near = ik_near::near(model, schedules);
    for &p in precisions {
        if poly {
            bodies.push('\n');
            bodies.push_str(&math::sin_cos(prefix, p));
        }
        if lanes {
            bodies.push('\n');
            bodies.push_str(&math::sin_cos_lanes(prefix, p));
        }
        if sign {
            bodies.push('\n');
            bodies.push_str(&math::sign(prefix, p));
        }
        if atan2_sqrt || near == Some(ik_near::Near::Numeric) {
            bodies.push('\n');
            bodies.push_str(&math::atan2_sqrt(prefix, p, atan2_sqrt));
        }
        let mut seen: Vec<&str> = Vec::new();
        for s in schedules {
            if let Returns::Struct { name, fields } = &s.traced.shape {
                if seen.contains(name) {
                    continue;
                }
                seen.push(name);
                let st = struct_type(prefix, name, p);
                let _ = writeln!(decls, "\n/* What `{prefix}_{}{}` fills: each field as the function of that name computes it. */\ntypedef struct {st} {{", s.traced.function.name(), suffix(p));
                for (field, shape) in fields {
                    let _ = writeln!(decls, "    {} {};", ty(p), declarator(field, *shape));
                }
                let _ = writeln!(decls, "}} {st};");
            }
        }
        for s in schedules {
            decls.push('\n');
            decls.push_str(&words.comment(s.traced.function.doc(), p));
            if s.needs.sign {
                decls.push_str(&words.comment(math::SIGN_DOC, p));
            }
            let _ = writeln!(decls, "/* Cost: {} (kanegen op count). */\n{};", s.ops, prototype(s, prefix, p));
            bodies.push('\n');
            bodies.push_str(&definition(s, &layout, p, &source_math));
        }
        if let Some(how) = near {
            ik_near::print(model, how, &words, p, (&mut decls, &mut bodies), &source_math);
        }
    }

    let guard = format!("KANEGEN_{upper}_H");
    let mut header = words.banner(robot, &op_counts);
    let _ = writeln!(header, "#ifndef {guard}\n#define {guard}\n");
    if header_math.get() {
        header.push_str("#include <math.h>\n\n");
    }
    header.push_str("#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n");
    header.push_str(&decls);
    let _ = writeln!(header, "\n#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {guard} */");

    let mut source = words.banner(robot, &op_counts);
    let _ = writeln!(source, "#include \"{}\"", layout.header_file);
    if source_math.get() {
        source.push_str("#include <math.h>\n");
    }
    if poly || atan2_sqrt || near == Some(ik_near::Near::Numeric) {
        source.push_str("#include <stdint.h>\n#include <string.h>\n");
    }
    source.push_str(&bodies);
    CFiles { header, source }
}

mod comments;
mod constants;
mod ik;
mod ik_near;
mod math;

#[cfg(test)]
mod tests;
