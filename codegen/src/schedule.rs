//! Stage 3 of the pipeline: schedule a traced function into plain data
//! that any printer (stage 4) can turn into code.
//!
//! The schedule decides *what* is computed and in which order, never how
//! it is spelled:
//!
//! - dead-code elimination: only nodes reachable from the outputs are live;
//! - use counts: a live node used once is inlined into its one user, a node
//!   used more than once is bound to a name (`let x3 = …` in Rust);
//! - children before parents: bindings follow the order of the arena,
//!   except that the angles below come first;
//! - `sin a` and `cos a` of one argument are bound together by one
//!   `sin_cos(a)` call, named `s{i+1}`, `c{i+1}` for joint variable `q[i]`
//!   (as in the paper), `s23`, `c23` for the first sum of `q[1]` and
//!   `q[2]` (`s2_3` with more than nine joints), and `sa{k}`, `ca{k}`
//!   otherwise;
//! - the `sin_cos` steps of the arguments and of their sums and
//!   differences come first, side by side, after the bindings of those
//!   sums ([`Schedule::argument_angles`] is their range): they depend on
//!   nothing else, so a printer may compute them together, in SIMD lanes
//!   (both printers do, grouped by [`Schedule::angle_calls`]). They are in the
//!   order the rest of the body first reads them, so that in pairs the
//!   angles needed first share a register and a lone last one (an odd
//!   count, padded) is the one needed last. The UR10's `mass_matrix` runs
//!   the CRBA from the tip and reads its angles `q₆, q₅, q₄, q₃, q₂`: in
//!   the registers `[q₅, q₆], [q₃, q₄], [q₂, 0]` (joint order within a
//!   register, [`Schedule::angle_calls`]) instead of `[q₂, q₃], [q₄, q₅], [q₆, 0]` it
//!   took 39.4 instead of 43.4 ns, and `jacobian_dot_qd` 44.3 instead of
//!   52.1; `jacobian` became slower, 30.4 instead of 29.1, and the other
//!   functions moved within the noise (one process, alternating, best of
//!   15 × 200,000 calls, 2026-12-16);
//! - which helpers (`sin_cos`, `sign`) the printed module must provide.
//!
//! It knows no language: names are identifiers valid in Rust and C alike,
//! and expressions stay nodes of the [`crate::sym::Graph`].

use crate::sym::{Id, Node, OpCount};
use crate::trace::Traced;

pub mod fused;
mod needs;
pub use needs::Needs;

/// The name of a bound node, the same in every printed language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Name {
    /// The `k`-th shared intermediate value: `x{k}`.
    Temp(usize),
    /// `sin q[i]`: `s{i+1}`, as in the paper.
    SinQ(u16),
    /// `cos q[i]`: `c{i+1}`.
    CosQ(u16),
    /// `sin(q[i] + q[j] + …)`, joint variables `i < j < …` as the bits of
    /// the mask: `s23` for `q[1] + q[2]` (the paper's `S23`), or `s2_3`
    /// when the robot has more than nine joints (`s23` is then joint 23's).
    SinSum(u64, bool),
    /// `cos(q[i] + q[j] + …)`: `c23` (or `c2_3`).
    CosSum(u64, bool),
    /// The sine of the `k`-th other angle: `sa{k}`.
    Sin(usize),
    /// The cosine of the `k`-th other angle: `ca{k}`.
    Cos(usize),
}

impl Name {
    /// `q[i] + q[j] + …`'s joints `i < j < …`, each once, as the bits of a
    /// mask, if `id` is such a sum.
    fn joint_sum(graph: &crate::sym::Graph, id: Id) -> Option<u64> {
        match graph.node(id) {
            Node::Input { arg: 0, index } if index < 64 => Some(1 << index),
            Node::Add(a, b) => {
                let (a, b) = (Self::joint_sum(graph, a)?, Self::joint_sum(graph, b)?);
                (a & b == 0).then_some(a | b)
            }
            _ => None,
        }
    }
}

/// The 1-based joints of a mask: `23`, or `2_3` if not `compact`.
fn joints(mask: u64, compact: bool) -> String {
    let joints: Vec<String> = (0..64).filter(|i| mask >> i & 1 == 1).map(|i| (i + 1).to_string()).collect();
    joints.join(if compact { "" } else { "_" })
}

impl std::fmt::Display for Name {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Name::Temp(k) => write!(f, "x{k}"),
            Name::SinQ(i) => write!(f, "s{}", i + 1),
            Name::CosQ(i) => write!(f, "c{}", i + 1),
            Name::SinSum(mask, compact) => write!(f, "s{}", joints(mask, compact)),
            Name::CosSum(mask, compact) => write!(f, "c{}", joints(mask, compact)),
            Name::Sin(k) => write!(f, "sa{k}"),
            Name::Cos(k) => write!(f, "ca{k}"),
        }
    }
}

/// One binding of the function body, in the order they are printed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// Bind this node to its name ([`Schedule::names`]).
    Let(Id),
    /// Bind `sin arg` and `cos arg` with one call.
    SinCos(SinCos),
}

impl Step {
    /// The `sin_cos` this step binds, if it binds one.
    pub fn as_sin_cos(&self) -> Option<SinCos> {
        match *self {
            Step::SinCos(a) => Some(a),
            Step::Let(_) => None,
        }
    }
}

/// One `sin_cos(arg)` call's bindings: either result may be unused
/// (`None`), and each used one has its name in [`Schedule::names`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SinCos {
    /// The angle.
    pub arg: Id,
    /// The `sin` node, if live.
    pub sin: Option<Id>,
    /// The `cos` node, if live.
    pub cos: Option<Id>,
}

/// A traced function, scheduled: what to bind, in which order, by which
/// name. Node-indexed vectors have one entry per node of `traced.graph`.
#[derive(Debug)]
pub struct Schedule<'t> {
    /// The function and its expression graph.
    pub traced: &'t Traced,
    /// Whether each node is reachable from an output.
    pub live: Vec<bool>,
    /// How often each node is used by live nodes and outputs.
    pub uses: Vec<usize>,
    /// The bindings, children before parents.
    pub steps: Vec<Step>,
    /// The name of each bound node; unnamed nodes are inlined.
    pub names: Vec<Option<Name>>,
    /// The helpers the printed function calls.
    pub needs: Needs,
    /// The operations the function costs.
    pub ops: OpCount,
    /// Which steps are the angles of arguments ([`Schedule::argument_angles`]).
    angles: std::ops::Range<usize>,
}

impl Schedule<'_> {
    /// The name of `id`, if it is bound.
    pub fn name(&self, id: Id) -> Option<Name> {
        self.names[id.0 as usize]
    }

    /// The [`steps`](Self::steps) that are `sin_cos` of an argument, or of
    /// a sum or difference of arguments (`q₂ + q₃`, from
    /// [`Graph::fuse_angle_sums`](crate::sym::Graph::fuse_angle_sums)):
    /// independent of each other and of everything but the bindings of
    /// those sums, which come before them, so they can be computed together.
    pub fn argument_angles(&self) -> std::ops::Range<usize> {
        self.angles.clone()
    }

    /// The [argument angles](Self::argument_angles) as the calls that
    /// compute them side by side (`sin_cos_all` in Rust and C), the same
    /// for every printer: at most [`ANGLES_PER_CALL`] angles per call, in
    /// registers of `lanes` angles, the last one padded with `None` (a
    /// zero angle whose results are unused). Which angles share a register
    /// is the steps' order (first read first); within each register they
    /// are put back in the graph's order (the joints'), which measured
    /// faster: the UR10's `mass_matrix` with `[q₅, q₆], [q₃, q₄], [q₂, 0]`
    /// took 39.0 ns, with `[q₆, q₅], [q₄, q₃], [q₂, 0]` 44.0, and with
    /// `[q₂, q₃], [q₄, q₅], [q₆, 0]` 43.4 (Rust, one process, alternating,
    /// best of 15 × 200,000 calls in each of four rounds, 2026-12-16). Why
    /// the lanes' order matters this much is the compiler's choice of which
    /// of the body's operations to pair; it is measured, not derived.
    pub fn angle_calls(&self, lanes: usize) -> Vec<AngleCall> {
        let lanes = lanes.max(1);
        let angles: Vec<SinCos> = self.steps[self.angles.clone()].iter().filter_map(Step::as_sin_cos).collect();
        angles
            .chunks(ANGLES_PER_CALL)
            .map(|call| {
                let mut call = call.to_vec();
                for register in call.chunks_mut(lanes) {
                    register.sort_by_key(|a| a.arg.0);
                }
                let mut call: Vec<Option<SinCos>> = call.into_iter().map(Some).collect();
                call.resize(call.len().div_ceil(lanes) * lanes, None);
                call
            })
            .collect()
    }

    /// Whether a printer that computes the argument angles side by side
    /// has any to batch: two or more.
    pub fn batches_angles(&self) -> bool {
        self.angles.len() >= 2
    }

    /// The body as a printer that computes the argument angles side by
    /// side prints it: the steps before the angles, the angles'
    /// [calls](Self::angle_calls), the steps after. With fewer than two
    /// such angles, or unless `batch`, there is nothing to batch: all the
    /// steps, no call.
    pub fn batched(&self, batch: bool, lanes: usize) -> (&[Step], Vec<AngleCall>, &[Step]) {
        let angles = self.angles.clone();
        if batch && self.batches_angles() {
            (&self.steps[..angles.start], self.angle_calls(lanes), &self.steps[angles.end..])
        } else {
            (&self.steps, Vec::new(), &[])
        }
    }
}

/// The angles of one `sin_cos_all` call ([`Schedule::angle_calls`]): a
/// `None` is a padding zero angle whose results are unused.
pub type AngleCall = Vec<Option<SinCos>>;

/// At most this many angles go to one call ([`Schedule::angle_calls`]),
/// so that the Rust `sin_cos_all`'s loop is always unrolled on x86-64
/// (checked in the compiled code by `codegen/tests/descriptions.rs`), and
/// its unrolled steps elsewhere cover every call (`benches/thumbv7em.rs`
/// checks a Cortex-M4F): a robot with more joints makes several calls. The
/// C takes the same groups.
pub const ANGLES_PER_CALL: usize = 8;

/// Whether `id` is an argument, or a sum or difference of arguments.
fn of_arguments(graph: &crate::sym::Graph, id: Id) -> bool {
    match graph.node(id) {
        Node::Input { .. } => true,
        Node::Add(a, b) | Node::Sub(a, b) => of_arguments(graph, a) && of_arguments(graph, b),
        _ => false,
    }
}

/// The `sin` and `cos` nodes of each angle, in order of first appearance.
fn trig_pairs(nodes: &[Node], live: &[bool]) -> Vec<(Id, Option<Id>, Option<Id>)> {
    let mut pairs: Vec<(Id, Option<Id>, Option<Id>)> = Vec::new();
    for (i, node) in nodes.iter().enumerate() {
        if let (true, Node::Sin(a) | Node::Cos(a)) = (live[i], node) {
            let slot = match pairs.iter().position(|(arg, _, _)| arg == a) {
                Some(k) => k,
                None => {
                    pairs.push((*a, None, None));
                    pairs.len() - 1
                }
            };
            if matches!(node, Node::Sin(_)) {
                pairs[slot].1 = Some(Id(i as u32));
            } else {
                pairs[slot].2 = Some(Id(i as u32));
            }
        }
    }
    pairs
}

/// Marks `id` and the sums and differences below it.
fn mark_sums(graph: &crate::sym::Graph, id: Id, marked: &mut [bool]) {
    if let Node::Add(a, b) | Node::Sub(a, b) = graph.node(id) {
        marked[id.0 as usize] = true;
        mark_sums(graph, a, marked);
        mark_sums(graph, b, marked);
    }
}

/// For each bound node, the position in `steps` of the first step that
/// reads it, directly or through the nodes inlined into that step
/// (`steps.len()` for the outputs, `usize::MAX` if none does).
fn first_reads(graph: &crate::sym::Graph, names: &[Option<Name>], steps: &[Step], outputs: &[Id]) -> Vec<usize> {
    let mut first = vec![usize::MAX; graph.nodes().len()];
    let mut stack: Vec<(usize, Id)> = Vec::new();
    for (k, step) in steps.iter().enumerate() {
        match *step {
            Step::Let(id) => stack.extend(graph.node(id).children().map(|c| (k, c))),
            Step::SinCos(a) => stack.push((k, a.arg)),
        }
    }
    stack.extend(outputs.iter().map(|o| (steps.len(), *o)));
    // Each unbound node is inlined into one reader, so it is walked once.
    while let Some((k, id)) = stack.pop() {
        if names[id.0 as usize].is_some() {
            first[id.0 as usize] = first[id.0 as usize].min(k);
        } else {
            stack.extend(graph.node(id).children().map(|c| (k, c)));
        }
    }
    first
}

/// Schedules one traced function.
pub fn schedule(traced: &Traced) -> Schedule<'_> {
    let graph = &traced.graph;
    let nodes = graph.nodes();
    let live = graph.live(&traced.outputs);
    let mut uses = vec![0usize; nodes.len()];
    for (i, node) in nodes.iter().enumerate() {
        if live[i] {
            for c in node.children() {
                uses[c.0 as usize] += 1;
            }
        }
    }
    for o in &traced.outputs {
        uses[o.0 as usize] += 1;
    }
    let pairs = trig_pairs(nodes, &live);
    let mut names: Vec<Option<Name>> = vec![None; nodes.len()];
    let mut steps = Vec::new();
    let uses_node = |f: fn(&Node) -> bool| nodes.iter().zip(&live).any(|(n, l)| *l && f(n));
    let mut needs = Needs {
        sign: uses_node(|n| matches!(n, Node::Sign(_))),
        atan2_sqrt: uses_node(|n| matches!(n, Node::Atan2(..) | Node::Sqrt(_))),
        ..Needs::default()
    };
    // One counter numbers both the temporaries and the other angles.
    let mut counter = 0usize;
    // The joint sets named so far: a second sum of the same joints (another
    // grouping, so other bits) gets an `sa{k}` name.
    let mut sums: Vec<u64> = Vec::new();
    for (i, node) in nodes.iter().enumerate() {
        let bind = live[i]
            && match node {
                Node::Const(_) | Node::Input { .. } => false,
                Node::Sin(_) | Node::Cos(_) => true,
                _ => uses[i] > 1,
            };
        if !bind || names[i].is_some() {
            continue;
        }
        if let Node::Sin(a) | Node::Cos(a) = node {
            needs.sin_cos = true;
            let (_, sin, cos) = pairs.iter().find(|(arg, _, _)| arg == a).copied().unwrap_or((*a, None, None));
            let (sn, cn) = match (graph.node(*a), Name::joint_sum(graph, *a)) {
                (Node::Input { arg: 0, index }, _) => (Name::SinQ(index), Name::CosQ(index)),
                (_, Some(mask)) if !sums.contains(&mask) => {
                    sums.push(mask);
                    (Name::SinSum(mask, traced.dof <= 9), Name::CosSum(mask, traced.dof <= 9))
                }
                _ => {
                    counter += 1;
                    (Name::Sin(counter - 1), Name::Cos(counter - 1))
                }
            };
            if let Some(sid) = sin {
                names[sid.0 as usize] = Some(sn);
            }
            if let Some(cid) = cos {
                names[cid.0 as usize] = Some(cn);
            }
            steps.push(Step::SinCos(SinCos { arg: *a, sin, cos }));
            continue;
        }
        names[i] = Some(Name::Temp(counter));
        counter += 1;
        steps.push(Step::Let(Id(i as u32)));
    }
    // The angles of arguments depend on nothing but the bound sums among
    // them: those sums first, then the angles, side by side.
    let angle = |s: &Step| s.as_sin_cos().filter(|a| of_arguments(graph, a.arg));
    let mut needed = vec![false; nodes.len()];
    for a in steps.iter().filter_map(angle) {
        mark_sums(graph, a.arg, &mut needed);
    }
    let sum = |s: &Step| matches!(s, Step::Let(id) if needed[id.0 as usize]);
    let (sums, rest): (Vec<Step>, Vec<Step>) = steps.into_iter().partition(sum);
    let mut angle_steps: Vec<SinCos> = rest.iter().filter_map(angle).collect();
    let rest: Vec<Step> = rest.into_iter().filter(|s| angle(s).is_none()).collect();
    // Needed first, computed first: in pairs, the angles read earliest share
    // a register, and a lone last one is the one read last.
    let first = first_reads(graph, &names, &rest, &traced.outputs);
    angle_steps.sort_by_key(|a| [a.sin, a.cos].into_iter().flatten().map(|id| first[id.0 as usize]).min());
    let angles = sums.len()..sums.len() + angle_steps.len();
    let steps: Vec<Step> = sums.into_iter().chain(angle_steps.into_iter().map(Step::SinCos)).chain(rest).collect();
    let ops = graph.op_count_of_live(&live);
    Schedule { traced, live, uses, steps, names, needs, ops, angles }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{parse_sexpr, Graph};
    use crate::trace::Function;
    use crate::trace::{Returns, Shape, Traced};

    /// A one-output "function" of `q` (`q0`, `q1`, `q2`) from an s-expression.
    fn traced(src: &str) -> Traced {
        let mut graph = Graph::new();
        let mut names = vec!["q0".to_string(), "q1".to_string(), "q2".to_string()];
        let out = parse_sexpr(&mut graph, &mut names, src).unwrap();
        Traced {
            function: Function::Gravity,
            graph,
            outputs: vec![out],
            shape: Returns::One(Shape::Vector(1)),
            dof: 3,
            arg_lens: vec![3],
        }
    }

    #[test]
    fn shared_nodes_are_bound_and_single_uses_inlined() {
        let t = traced("(* (+ q0 q1) (+ (+ q0 q1) (* q0 q1)))");
        let s = schedule(&t);
        let sum = Id(t.graph.nodes().iter().position(|n| *n == Node::Add(Id(0), Id(1))).unwrap() as u32);
        assert_eq!(s.steps, [Step::Let(sum)]);
        assert_eq!(s.name(sum), Some(Name::Temp(0)));
        assert_eq!(s.uses[sum.0 as usize], 2);
        assert!(!s.needs.sin_cos);
    }

    #[test]
    fn sin_and_cos_of_one_angle_are_one_step() {
        let t = traced("(+ (* (sin q1) (cos q1)) (cos (* q0 q1)))");
        let s = schedule(&t);
        let names: Vec<String> = s.names.iter().flatten().map(Name::to_string).collect();
        assert_eq!(names, ["s2", "c2", "ca0"]);
        assert!(matches!(
            s.steps[..],
            [Step::SinCos(SinCos { sin: Some(_), cos: Some(_), .. }), Step::SinCos(SinCos { sin: None, .. })]
        ));
        assert!(s.needs.sin_cos);
        assert_eq!(s.ops.sin_cos, 2);
        // Only `sin_cos(q1)` is of an argument; `cos(q0·q1)` is of a product.
        assert_eq!(s.argument_angles(), 0..1);
    }

    #[test]
    fn the_angles_of_arguments_come_first_and_are_counted() {
        let t = traced("(+ (cos (* q0 q1)) (* (sin q1) (cos q0)))");
        let s = schedule(&t);
        assert_eq!(s.argument_angles(), 0..2);
        assert!(matches!(s.steps[2], Step::SinCos(SinCos { sin: None, .. })));
    }

    #[test]
    fn sums_of_arguments_are_angles_after_their_bindings() {
        let t = traced("(* (* (sin (+ q0 q1)) (cos (+ q0 q1))) (+ (sin (* q0 q1)) (cos (+ (+ q0 q1) (* q0 q1)))))");
        let s = schedule(&t);
        // `let x0 = q0 + q1;`, then sin_cos of x0; not of x0 + q0·q1 (a
        // product is in it) nor of q0·q1, ...
        assert!(matches!(s.steps[0], Step::Let(_)));
        assert_eq!(s.argument_angles(), 1..2);
        let names: Vec<String> = s.names.iter().flatten().map(Name::to_string).collect();
        assert!(names.contains(&"s12".to_string()) && names.contains(&"c12".to_string()), "{names:?}");
        // ... while a difference of arguments is an argument angle, named `sa{k}`.
        let t = traced("(* (sin (+ q0 q1)) (cos (- q0 q1)))");
        let s = schedule(&t);
        assert_eq!(s.argument_angles(), 0..2);
        let names: Vec<String> = s.names.iter().flatten().map(Name::to_string).collect();
        assert_eq!(names, ["s12", "ca0"]);
    }

    #[test]
    fn the_angles_are_in_the_order_the_body_first_reads_them() {
        // sin q0 is made first, but only the output reads it; the shared
        // sum bound before it reads sin q1.
        let t = traced("(+ (sin q0) (* (+ (sin q1) q2) (+ (sin q1) q2)))");
        let s = schedule(&t);
        assert_eq!(s.argument_angles(), 0..2);
        let args: Vec<Node> = s.steps[..2].iter().filter_map(Step::as_sin_cos).map(|a| t.graph.node(a.arg)).collect();
        assert_eq!(args, [Node::Input { arg: 0, index: 1 }, Node::Input { arg: 0, index: 0 }]);
        // Each angle's first reader: the sum's binding (step 0 after the
        // angles) for sin q1, the output for sin q0.
        let rest = &s.steps[2..];
        let first = first_reads(&t.graph, &s.names, rest, &t.outputs);
        let sin = |i: u16| {
            t.graph
                .nodes()
                .iter()
                .position(|n| matches!(n, Node::Sin(a) if t.graph.node(*a) == Node::Input { arg: 0, index: i }))
                .unwrap()
        };
        assert_eq!((first[sin(1)], first[sin(0)]), (0, rest.len()));
    }

    #[test]
    fn angle_calls_pad_the_last_register_and_keep_joint_order_within_each() {
        // Read first: sin q2 (by the bound sum), then sin q0 and sin q1 (by the output).
        let t = traced("(+ (+ (sin q0) (sin q1)) (* (+ (sin q2) q0) (+ (sin q2) q0)))");
        let s = schedule(&t);
        let args = |call: &[Option<SinCos>]| -> Vec<Option<Node>> {
            call.iter().map(|a| a.map(|a| t.graph.node(a.arg))).collect()
        };
        let q = |index| Some(Node::Input { arg: 0, index });
        let calls = s.angle_calls(2);
        assert_eq!(calls.len(), 1);
        // Steps q2, q0, q1 (first read first); in registers [q0, q2], [q1, pad].
        assert_eq!(args(&calls[0]), [q(0), q(2), q(1), None]);
        assert_eq!(args(&s.angle_calls(4)[0]), [q(0), q(1), q(2), None]);
        assert_eq!(args(&s.angle_calls(1)[0]), [q(2), q(0), q(1)]);
    }

    #[test]
    fn angle_calls_hold_at_most_eight_angles() {
        // Nine angles of arguments: q0, q1, q2 and six sums and differences.
        let angles = ["q0", "q1", "q2", "(+ q0 q1)", "(- q0 q1)", "(+ q1 q2)", "(- q1 q2)", "(+ q0 q2)", "(- q0 q2)"];
        let sum = angles.iter().fold("0".to_string(), |acc, a| format!("(+ {acc} (sin {a}))"));
        let t = traced(&sum);
        let s = schedule(&t);
        assert_eq!(s.argument_angles().len(), 9);
        let lens = |lanes| s.angle_calls(lanes).iter().map(Vec::len).collect::<Vec<_>>();
        assert_eq!(lens(2), [8, 2]);
        assert_eq!(lens(4), [8, 4]);
        assert_eq!(s.angle_calls(2).concat().iter().flatten().count(), 9);
    }

    #[test]
    fn two_groupings_of_the_same_joints_get_different_names() {
        // q0 + (q1 + q2) and (q0 + q1) + q2: other nodes, other bits.
        let t = traced("(* (sin (+ q0 (+ q1 q2))) (sin (+ (+ q0 q1) q2)))");
        let s = schedule(&t);
        let names: Vec<String> = s.names.iter().flatten().map(Name::to_string).collect();
        assert_eq!(names.len(), 2);
        assert_ne!(names[0], names[1], "{names:?}");
        assert!(names.contains(&"s123".to_string()), "{names:?}");
    }

    #[test]
    fn sums_of_joints_are_named_by_their_joints() {
        assert_eq!(Name::SinSum(0b110, true).to_string(), "s23");
        assert_eq!(Name::CosSum(0b1110, true).to_string(), "c234");
        // With 23 joints or more, `s23` is joint 23's.
        assert_eq!(Name::SinSum(0b110, false).to_string(), "s2_3");
        assert_eq!(Name::SinSum(1 << 1 | 1 << 9, false).to_string(), "s2_10");
    }

    #[test]
    fn dead_nodes_are_not_scheduled() {
        let mut t = traced("(+ q0 q1)");
        let mut names = vec!["q0".to_string(), "q1".to_string()];
        parse_sexpr(&mut t.graph, &mut names, "(* (sin q0) (+ q0 q1))").unwrap();
        let s = schedule(&t);
        assert!(s.steps.is_empty());
        assert_eq!(s.live.iter().filter(|l| **l).count(), 3);
    }
}
