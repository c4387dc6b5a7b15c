//! Stage 1 of the pipeline: run a recursion of [`crate::algo`] over
//! [`Sym`] inputs and record the expression graph of its outputs.

use crate::algo;
use crate::sym::{Graph, Id, OpCount, Sym};
use crate::MultiBody;
use std::cell::RefCell;
use std::rc::Rc;

/// The functions kanegen generates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Function {
    /// `forward_kinematics(q) -> [[T; 4]; 4]`: base → tip, row-major.
    ForwardKinematics,
    /// `jacobian(q) -> [[T; N]; 6]`: rows `[v; ω]`, tip origin, base axes.
    Jacobian,
    /// `torques(q, qd, qdd) -> [T; N]`: inverse dynamics.
    Torques,
    /// `gravity(q) -> [T; N]`.
    Gravity,
    /// `mass_matrix(q) -> [[T; N]; N]`.
    MassMatrix,
    /// `bias(q, qd) -> [T; N]`: `C(q, q̇) q̇ + g(q)`.
    Bias,
    /// `forward_dynamics(q, qd, tau) -> [T; N]`.
    ForwardDynamics,
    /// `kane_torques(q, qd, qdd) -> [T; N]`: inverse dynamics by Kane's
    /// method (not emitted by default; for comparison).
    KaneTorques,
}

impl Function {
    /// The seven functions every generated module has, in emission order.
    pub const ALL: [Function; 7] = [
        Function::ForwardKinematics,
        Function::Jacobian,
        Function::Torques,
        Function::Gravity,
        Function::MassMatrix,
        Function::Bias,
        Function::ForwardDynamics,
    ];

    /// The Rust name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Function::ForwardKinematics => "forward_kinematics",
            Function::Jacobian => "jacobian",
            Function::Torques => "torques",
            Function::Gravity => "gravity",
            Function::MassMatrix => "mass_matrix",
            Function::Bias => "bias",
            Function::ForwardDynamics => "forward_dynamics",
            Function::KaneTorques => "kane_torques",
        }
    }

    /// The function with this Rust name (`"torques"`, `"mass_matrix"`, …).
    pub fn from_name(name: &str) -> Option<Function> {
        Function::ALL.into_iter().chain([Function::KaneTorques]).find(|f| f.name() == name)
    }

    /// The argument names, each a vector of N joint values.
    pub fn args(self) -> &'static [&'static str] {
        match self {
            Function::ForwardKinematics | Function::Jacobian | Function::Gravity | Function::MassMatrix => &["q"],
            Function::Bias => &["q", "qd"],
            Function::Torques | Function::KaneTorques => &["q", "qd", "qdd"],
            Function::ForwardDynamics => &["q", "qd", "tau"],
        }
    }

    /// A one-paragraph doc comment: what it computes, the equation, units.
    pub fn doc(self) -> &'static str {
        match self {
            Function::ForwardKinematics => {
                "Forward kinematics: the pose of the tip frame in the base frame, `⁰T_tip(q) = ⁰T_1 ⋯`, \
                 as a row-major homogeneous matrix (rotation; translation in m). `q` in rad (m for prismatic joints)."
            }
            Function::Jacobian => {
                "Geometric Jacobian of the tip: rows `[v; ω]` (m/s, rad/s per unit joint rate), origin at the tip, \
                 base-frame axes; column j is `[z_j × (p_tip − o_j); z_j]` for a revolute joint, `[z_j; 0]` for a prismatic one."
            }
            Function::Torques | Function::KaneTorques => {
                "Inverse dynamics: the joint torques `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (N·m; N for prismatic joints) \
                 that produce accelerations `qdd` (rad/s²) at positions `q` (rad) and velocities `qd` (rad/s)."
            }
            Function::Gravity => "Gravity torques `g(q) = τ(q, 0, 0)` (N·m): what holds the arm still at `q` (rad).",
            Function::MassMatrix => {
                "The joint-space mass matrix `M(q)` (kg·m²), symmetric positive definite: kinetic energy is `½ q̇ᵀ M q̇`."
            }
            Function::Bias => "The bias torques `b(q, q̇) = C(q, q̇) q̇ + g(q) = τ(q, q̇, 0)` (N·m).",
            Function::ForwardDynamics => {
                "Forward dynamics: the joint accelerations `q̈ = M(q)⁻¹ (τ − b(q, q̇))` (rad/s²), by a flat, \
                 pivot-free LDLᵀ solve of `M q̈ = τ − b`."
            }
        }
    }
}

/// How a function's outputs are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `[T; n]`.
    Vector(usize),
    /// `[[T; cols]; rows]`, row-major.
    Matrix(usize, usize),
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
    pub shape: Shape,
    /// Degrees of freedom (length of every argument).
    pub dof: usize,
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

/// Runs `function`'s recursion over symbols.
pub fn trace(mb: &MultiBody, function: Function) -> Traced {
    let n = mb.dof();
    let g = Rc::new(RefCell::new(Graph::new()));
    let args: Vec<Vec<Sym>> =
        (0..function.args().len()).map(|arg| (0..n).map(|i| Sym::input(&g, arg as u16, i as u16)).collect()).collect();
    let a = |k: usize| args[k].as_slice();
    let (values, shape): (Vec<Sym>, Shape) = match function {
        Function::ForwardKinematics => {
            (algo::forward_kinematics(mb, a(0)).into_iter().flatten().collect(), Shape::Matrix(4, 4))
        }
        Function::Jacobian => (algo::jacobian(mb, a(0)).into_iter().flatten().collect(), Shape::Matrix(6, n)),
        Function::Torques => (algo::rnea(mb, a(0), a(1), a(2)), Shape::Vector(n)),
        Function::KaneTorques => (algo::kane(mb, a(0), a(1), a(2)), Shape::Vector(n)),
        Function::Gravity => (algo::gravity(mb, a(0)), Shape::Vector(n)),
        Function::MassMatrix => (algo::mass_matrix(mb, a(0)).into_iter().flatten().collect(), Shape::Matrix(n, n)),
        Function::Bias => (algo::bias(mb, a(0), a(1)), Shape::Vector(n)),
        Function::ForwardDynamics => (algo::forward_dynamics(mb, a(0), a(1), a(2)), Shape::Vector(n)),
    };
    let outputs = values.iter().map(|v| v.id_in(&g)).collect();
    drop(values);
    drop(args);
    // Every symbol is dropped, so the graph has one owner left; clone it
    // otherwise rather than panic.
    let graph = Rc::try_unwrap(g).map_or_else(|g| g.borrow().clone(), RefCell::into_inner);
    Traced { function, graph, outputs, shape, dof: n }
}
