//! Stage 1 of the pipeline: run a recursion of [`crate::algo`] over
//! [`Sym`] inputs and record the expression graph of its outputs (stage 2,
//! simplification, happens in [`crate::sym`] as each node is inserted),
//! then fuse its angle sums where that costs less
//! ([`Graph::fuse_angle_sums`]).
//!
//! Every generated function is described once, by one row of the
//! `functions!` table in `trace/table.rs`: its Rust name, its arguments, its output shape
//! as a function of the degrees of freedom, its doc comment (equation and
//! units), the recursion to trace, and whether it is in the default set.
//! [`Function`], [`SPECS`], [`Function::ALL`] and [`Function::EVERY`] are
//! all derived from that one declaration, so a new function costs one row.

use crate::multibody::MultiBody;
use crate::sym::{Graph, Id, OpCount, Sym};
use std::cell::RefCell;
use std::rc::Rc;

/// How a function's outputs are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `[T; n]`.
    Vector(usize),
    /// `[[T; cols]; rows]`, row-major.
    Matrix(usize, usize),
    /// One `T` (`manipulability`'s two figures).
    Scalar,
    /// `[[[T; cols]; rows]; count]`: `count` matrices, each row-major (one
    /// per frame of `frame_placements` and `frame_jacobians`).
    Stack(usize, usize, usize),
}

impl Shape {
    /// The number of scalar outputs.
    pub fn len(self) -> usize {
        match self {
            Shape::Vector(n) => n,
            Shape::Matrix(rows, cols) => rows * cols,
            Shape::Scalar => 1,
            Shape::Stack(count, rows, cols) => count * rows * cols,
        }
    }

    /// Whether there are no outputs.
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// What a function returns: one array, a tuple of arrays, or a struct of
/// named arrays; the traced outputs fill the parts in order, each row-major.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Returns {
    /// One array.
    One(Shape),
    /// A tuple of arrays.
    Tuple(Vec<Shape>),
    /// A struct with one public array field per part.
    Struct {
        /// The struct's name.
        name: &'static str,
        /// The fields, in order.
        fields: Vec<(&'static str, Shape)>,
    },
}

impl Returns {
    /// The arrays, in order.
    pub fn parts(&self) -> Vec<Shape> {
        match self {
            Returns::One(s) => vec![*s],
            Returns::Tuple(parts) => parts.clone(),
            Returns::Struct { fields, .. } => fields.iter().map(|(_, s)| *s).collect(),
        }
    }

    /// The number of scalar outputs.
    pub fn len(&self) -> usize {
        self.parts().iter().map(|s| s.len()).sum()
    }

    /// Whether there are no outputs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The length of an argument for `dof` joints, by its name: the payload's
/// ten parameters, the ten standard parameters of every body (`pi`), a
/// pose's 16 (a row-major 4×4 matrix, `&[[T; 4]; 4]` in the printed code),
/// one scalar (`lambda`, a plain `T` in the printed code), or one value per
/// joint (`q`, `qd`, `qdd`, `tau`).
pub fn arg_len(arg: &str, dof: usize) -> usize {
    match arg {
        "payload" => 10,
        "pose" => 16,
        "lambda" | "dt" => 1,
        "pi" => 10 * dof,
        _ => dof,
    }
}

/// The length of an argument of `mb`'s functions: [`arg_len`] with the
/// sizes of a floating base ([`crate::multibody::Root`]): a configuration
/// (`q`, `q0`, `q1`) has [`MultiBody::nq`] values, a velocity or an
/// acceleration (`qd`, `qdd`) [`MultiBody::nv`], the actuated joints' `tau`
/// [`MultiBody::nu`], `dt` one. For a fixed base all are `mb.dof()`.
pub fn model_arg_len(arg: &str, mb: &MultiBody) -> usize {
    match arg {
        "q" | "q0" | "q1" => mb.nq(),
        "qd" | "qdd" => mb.nv(),
        "tau" => mb.nu(),
        "dt" => 1,
        _ => arg_len(arg, mb.dof()),
    }
}

/// Whether an argument is one scalar, a plain `T` in the printed code
/// (`lambda`, `dt`), rather than an array.
pub fn is_scalar_arg(arg: &str) -> bool {
    matches!(arg, "lambda" | "dt")
}

/// A recursion of [`crate::algo`] run over symbols: the robot and one
/// slice of [`arg_len`] symbols per argument (in the order of [`Spec::args`]) in,
/// the outputs out, row-major.
pub type Recursion = fn(&MultiBody, &[&[Sym]]) -> Vec<Sym>;

/// The same recursion over `f64` (the row's one expression, instantiated
/// for the other scalar).
pub type Reference = fn(&MultiBody, &[&[f64]]) -> Vec<f64>;

/// Everything kanegen knows about one generated function: one row of the table.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    /// The function this row describes.
    pub function: Function,
    /// The Rust name of the generated function (`"torques"`, …).
    pub name: &'static str,
    /// The argument names; each is a vector of [`arg_len`] values.
    pub args: &'static [&'static str],
    /// The output layout for the robot.
    pub shape: fn(&MultiBody) -> Returns,
    /// A one-paragraph doc comment: what it computes, the equation, units.
    pub doc: &'static str,
    /// The recursion traced to build it.
    pub recursion: Recursion,
    /// Other recursions of the same function (the same outputs by another
    /// algorithm): [`trace`] traces each and keeps the cheapest graph for
    /// the robot, the first on a tie.
    pub alternatives: &'static [Recursion],
    /// The same recursion over `f64`: the recursive reference.
    pub reference: Reference,
    /// Whether it is in the default set, [`Function::ALL`].
    pub default: bool,
    /// Whether it divides by the mass matrix's LDLᵀ pivots, so that
    /// [`crate::check::invertible_mass_matrix`] must pass first.
    pub inverts_mass_matrix: bool,
    /// Whether the module's `x4` batch (four states at once) has it too.
    pub batch: bool,
    /// Whether a robot can have it (inverse kinematics in closed form only
    /// for the arms of a closed-form family).
    pub available: fn(&MultiBody) -> bool,
}

/// Defines [`Function`] and [`SPECS`] from one row per function.
/// The description of every function, in the order of [`Function`]'s
/// variants (`SPECS[f as usize].function == f`).
pub static SPECS: [Spec; TABLE.len()] = TABLE;

/// How many functions are in the default set.
const DEFAULTS: usize = {
    let (mut i, mut k) = (0, 0);
    while i < TABLE.len() {
        if TABLE[i].default {
            k += 1;
        }
        i += 1;
    }
    k
};

/// The functions of the table, in table order: all of them, or only the defaults.
const fn select<const N: usize>(only_defaults: bool) -> [Function; N] {
    let mut out = [TABLE[0].function; N];
    let (mut i, mut k) = (0, 0);
    while i < TABLE.len() {
        if TABLE[i].default || !only_defaults {
            out[k] = TABLE[i].function;
            k += 1;
        }
        i += 1;
    }
    out
}

impl Function {
    /// The functions every generated module has, in emission order
    /// (the rows of the table in its default set).
    pub const ALL: [Function; DEFAULTS] = select(true);

    /// Every function kanegen can generate, the defaults first, then the
    /// ones generated only on request (`kane_torques`).
    pub const EVERY: [Function; TABLE.len()] = select(false);

    /// This function's row of the table.
    pub fn spec(self) -> &'static Spec {
        &SPECS[self as usize]
    }

    /// The Rust name of the function.
    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// The name its traced code is printed under: [`Function::name`], except
    /// for `inverse_kinematics`, whose traced closed form (the slots' angles
    /// and reach flags) is `inverse_kinematics_closed_form`, wrapped by the
    /// printed `inverse_kinematics` (limits, statuses).
    pub fn printed_name(self) -> &'static str {
        match self {
            Function::InverseKinematics => "inverse_kinematics_closed_form",
            _ => self.name(),
        }
    }

    /// The function with this Rust name (`"torques"`, `"mass_matrix"`, …).
    pub fn from_name(name: &str) -> Option<Function> {
        SPECS.iter().find(|s| s.name == name).map(|s| s.function)
    }

    /// The argument names, each a vector of N joint values.
    pub fn args(self) -> &'static [&'static str] {
        self.spec().args
    }

    /// A one-paragraph doc comment: what it computes, the equation, units.
    pub fn doc(self) -> &'static str {
        self.spec().doc
    }

    /// Whether generating it needs an invertible mass matrix.
    pub fn inverts_mass_matrix(self) -> bool {
        self.spec().inverts_mass_matrix
    }

    /// Whether it is one of the task-space functions (`task_space_*`,
    /// `manipulability`), whose rounding grows as `1/r²` near a singular
    /// pose (`r` = σ_min/σ_max of the scaled Jacobian, `docs/task-space.md`),
    /// so that a comparison at random poses must weigh it.
    pub fn task_space(self) -> bool {
        matches!(
            self,
            Function::TaskSpaceInertia
                | Function::TaskSpaceInertiaDamped
                | Function::TaskSpaceTerms
                | Function::Manipulability
        )
    }

    /// Whether the batch modules have it (`x4`: four `f64` states at once;
    /// `f32::x8`: eight `f32` states).
    pub fn batch(self) -> bool {
        self.spec().batch
    }

    /// Whether `mb` can have it (see [`Spec::available`]).
    pub fn available(self, mb: &MultiBody) -> bool {
        (self.spec().available)(mb)
    }

    /// The output layout for the robot.
    pub fn shape(self, mb: &MultiBody) -> Returns {
        (self.spec().shape)(mb)
    }

    /// The length of each argument for `dof` joints ([`arg_len`]).
    pub fn arg_lens(self, dof: usize) -> Vec<usize> {
        self.args().iter().map(|a| arg_len(a, dof)).collect()
    }

    /// The length of each argument for the robot `mb` ([`model_arg_len`]).
    pub fn arg_lens_of(self, mb: &MultiBody) -> Vec<usize> {
        self.args().iter().map(|a| model_arg_len(a, mb)).collect()
    }

    /// This function's arguments, picked by name from `values`, in the
    /// order of [`Function::args`].
    pub fn arguments<'a, T>(self, values: &Arguments<'a, T>) -> Vec<&'a [T]> {
        self.args()
            .iter()
            .map(|a| match *a {
                "q" => values.q,
                "qd" => values.qd,
                "qdd" => values.qdd,
                "tau" => values.tau,
                "payload" => values.payload,
                "pose" => values.pose,
                "lambda" | "dt" => values.lambda,
                // One configuration: `difference` is given it twice.
                "q0" | "q1" => values.q,
                _ => values.pi,
            })
            .collect()
    }

    /// The recursive reference over `f64`: the outputs, flat in the order
    /// of [`Function::shape`], for one slice per argument (in the order of
    /// [`Function::args`], each of `mb.dof()` values).
    pub fn reference(self, mb: &MultiBody, args: &[&[f64]]) -> Vec<f64> {
        (self.spec().reference)(mb, args)
    }
}

/// One value of every argument a function may take ([`Function::arguments`]).
#[derive(Clone, Copy, Debug)]
pub struct Arguments<'a, T> {
    /// Joint positions (rad; m).
    pub q: &'a [T],
    /// Joint velocities.
    pub qd: &'a [T],
    /// Joint accelerations.
    pub qdd: &'a [T],
    /// Joint torques (N·m; N).
    pub tau: &'a [T],
    /// A payload's ten parameters (tip frame).
    pub payload: &'a [T],
    /// Ten standard parameters per body.
    pub pi: &'a [T],
    /// A pose, the 16 entries of a row-major 4×4 matrix.
    pub pose: &'a [T],
    /// A damping `λ` (one value; `task_space_inertia_damped`).
    pub lambda: &'a [T],
}

impl std::fmt::Display for Function {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One function traced into a graph.
#[derive(Debug)]
pub struct Traced {
    /// Which function.
    pub function: Function,
    /// The expression graph (shared by all outputs).
    pub graph: Graph,
    /// The output nodes, row-major.
    pub outputs: Vec<Id>,
    /// The output layout.
    pub shape: Returns,
    /// Degrees of freedom (the length of a joint vector).
    pub dof: usize,
    /// The length of each argument ([`arg_len`]).
    pub arg_lens: Vec<usize>,
}

impl Traced {
    /// The operations needed to compute every output.
    pub fn op_count(&self) -> OpCount {
        self.graph.op_count(&self.outputs)
    }

    /// Evaluates the graph at the given arguments (one slice per argument,
    /// in the order of [`Function::args`]) and returns the outputs, row-major.
    pub fn eval(&self, args: &[&[f64]]) -> Vec<f64> {
        let values = self.graph.eval(args);
        self.outputs.iter().map(|id| values[id.0 as usize]).collect()
    }
}

/// Runs `function`'s recursion over symbols (the cheapest of its
/// [`Spec::alternatives`], if it has others).
pub fn trace(mb: &MultiBody, function: Function) -> Traced {
    let spec = function.spec();
    let n = mb.dof();
    let arg_lens = function.arg_lens_of(mb);
    let shape = (spec.shape)(mb);
    let cost = |(graph, outputs): &(Graph, Vec<Id>)| {
        let ops = graph.op_count(outputs);
        ops.arithmetic() + SIN_COS_COST * ops.sin_cos
    };
    let mut best = trace_recursion(mb, spec.recursion, &arg_lens);
    for recursion in spec.alternatives {
        let other = trace_recursion(mb, *recursion, &arg_lens);
        if cost(&other) < cost(&best) {
            best = other;
        }
    }
    let (mut graph, outputs) = best;
    debug_assert_eq!(outputs.len(), shape.len(), "{}: outputs do not fill its shape", spec.name);
    // Each field of a struct is decided alone, as the function of its name
    // is, so that `all_terms` stays bit for bit the functions it combines.
    let parts: Vec<usize> = match &shape {
        Returns::Struct { .. } => shape.parts().iter().map(|p| p.len()).collect(),
        _ => vec![outputs.len()],
    };
    let mut rest = outputs.as_slice();
    let mut fused = Vec::with_capacity(outputs.len());
    for len in parts {
        let (part, tail) = rest.split_at(len.min(rest.len()));
        rest = tail;
        fused.extend(fuse_angle_sums_if_cheaper(&mut graph, part.to_vec()));
    }
    fused.extend_from_slice(rest);
    Traced { function, graph, outputs: fused, shape, dof: n, arg_lens }
}

/// One recursion traced over symbols of the lengths `arg_lens`: its graph
/// and output nodes.
fn trace_recursion(mb: &MultiBody, recursion: Recursion, arg_lens: &[usize]) -> (Graph, Vec<Id>) {
    let g = Rc::new(RefCell::new(Graph::new()));
    let args: Vec<Vec<Sym>> = arg_lens
        .iter()
        .enumerate()
        .map(|(arg, len)| (0..*len).map(|i| Sym::input(&g, arg as u16, i as u16)).collect())
        .collect();
    let slices: Vec<&[Sym]> = args.iter().map(Vec::as_slice).collect();
    let values = recursion(mb, &slices);
    let outputs: Vec<Id> = values.iter().map(|v| v.id_in(&g)).collect();
    drop(values);
    drop(slices);
    drop(args);
    // Every symbol is dropped, so the graph has one owner left; clone it
    // otherwise rather than panic.
    let graph = Rc::try_unwrap(g).map_or_else(|g| g.borrow().clone(), RefCell::into_inner);
    (graph, outputs)
}

/// What one `sin_cos` costs against one arithmetic operation, for the
/// choice below: a pair of angles in one SSE register costs about 80
/// instructions, an operation about two.
const SIN_COS_COST: usize = 20;

/// `outputs` with the angle sums fused ([`Graph::fuse_angle_sums`]) where
/// that costs less, counting a `sin_cos` as [`SIN_COS_COST`] operations:
/// in the UR10's `forward_kinematics` the products of the parallel joints
/// 2–4 become two angle sums, with the same six angles. The recursions
/// (`torques`, `mass_matrix`, …) turn vectors one joint at a time and never
/// form the pattern; where a function needs the single angles as well, the
/// sums would only add angles, and the cost keeps it unfused.
fn fuse_angle_sums_if_cheaper(graph: &mut Graph, outputs: Vec<Id>) -> Vec<Id> {
    let cost = |ops: crate::sym::OpCount| ops.arithmetic() + SIN_COS_COST * ops.sin_cos;
    let fused = graph.fuse_angle_sums(&outputs);
    if cost(graph.op_count(&fused)) < cost(graph.op_count(&outputs)) {
        fused
    } else {
        outputs
    }
}

/// Traces each of `functions`, in order.
pub fn trace_all(mb: &MultiBody, functions: &[Function]) -> Vec<Traced> {
    functions.iter().map(|f| trace(mb, *f)).collect()
}

#[macro_use]
mod row_macro;
mod shapes;
mod table;
pub use table::Function;
use table::TABLE;

#[cfg(test)]
mod tests;
