//! `kanegen._kanegen`, the extension module behind the `kanegen` Python
//! package: [`robot::Robot`] (any robot file's generated functions, numpy
//! in and out), [`identify::identify`] and [`generate`].

// pyo3 0.30's `multiple-pymethods` expands to a `target_os = "qnx"` cfg that rustc 1.95 does not know.
#![allow(unexpected_cfgs)]

mod args;
mod compiled;
mod engine;
mod identify;
mod layout;
mod output;
mod robot;
mod shim;
mod threads;

use kanegen_codegen::{Function, Lang};
use pyo3::prelude::*;
use robot::Robot;

pyo3::create_exception!(
    kanegen,
    KanegenError,
    pyo3::exceptions::PyValueError,
    "A robot file, option or identification that kanegen refuses; the message is the command line's (file:line: element: reason)."
);

pyo3::create_exception!(
    kanegen,
    KanegenNote,
    pyo3::exceptions::PyUserWarning,
    "A note about a robot file (an angle snapped to an exact right angle, a URDF joint friction taken), a UserWarning; `warnings.filterwarnings(\"ignore\", category=kanegen.KanegenNote)` silences them."
);

/// One method per row of the generator's table, under its Rust name, with
/// the row's arguments (`lambda` is `lambda_`, a keyword in Python), and
/// `out=` for the functions that return one array ([`robot::Robot::call`]).
/// `function_table()` lists the rows, so a test checks that none is missing.
macro_rules! methods {
    ($($name:ident($($arg:ident),*) => $f:ident;)*) => {
        #[pymethods]
        impl Robot {
            $(
                #[pyo3(signature = ($($arg),*, *, out = None))]
                fn $name<'py>(
                    &self,
                    py: Python<'py>,
                    $($arg: &Bound<'py, PyAny>,)*
                    out: Option<&Bound<'py, PyAny>>,
                ) -> PyResult<Bound<'py, PyAny>> {
                    self.call(py, Function::$f, &[$($arg),*], out)
                }
            )*
        }

        /// The method names and argument names defined above.
        const METHODS: &[(&str, &[&str])] = &[$((stringify!($name), &[$(stringify!($arg)),*])),*];
    };
}

methods! {
    forward_kinematics(q) => ForwardKinematics;
    jacobian(q) => Jacobian;
    torques(q, qd, qdd) => Torques;
    gravity(q) => Gravity;
    mass_matrix(q) => MassMatrix;
    bias(q, qd) => Bias;
    forward_dynamics(q, qd, tau) => ForwardDynamics;
    torques_derivatives(q, qd, qdd) => TorquesDerivatives;
    forward_dynamics_derivatives(q, qd, tau) => ForwardDynamicsDerivatives;
    mass_matrix_inverse(q) => MassMatrixInverse;
    coriolis_matrix(q, qd) => CoriolisMatrix;
    jacobian_dot(q, qd) => JacobianDot;
    jacobian_dot_qd(q, qd) => JacobianDotQd;
    all_terms(q, qd) => AllTerms;
    regressor(q, qd, qdd) => Regressor;
    base_regressor(q, qd, qdd) => BaseRegressor;
    base_parameters_of(pi) => BaseParametersOf;
    torques_with_payload(q, qd, qdd, payload) => TorquesWithPayload;
    gravity_with_payload(q, payload) => GravityWithPayload;
    mass_matrix_with_payload(q, payload) => MassMatrixWithPayload;
    bias_with_payload(q, qd, payload) => BiasWithPayload;
    forward_dynamics_with_payload(q, qd, tau, payload) => ForwardDynamicsWithPayload;
    task_space_inertia(q) => TaskSpaceInertia;
    task_space_inertia_damped(q, lambda_) => TaskSpaceInertiaDamped;
    task_space_terms(q, qd) => TaskSpaceTerms;
    manipulability(q) => Manipulability;
    inverse_kinematics(pose) => InverseKinematics;
    kane_torques(q, qd, qdd) => KaneTorques;
    frame_placements(q) => FramePlacements;
    frame_jacobians(q) => FrameJacobians;
    frame_jacobians_dot_v(q, qd) => FrameJacobiansDotV;
    integrate(q, qd, dt) => Integrate;
    difference(q0, q1) => Difference;
    center_of_mass(q) => CenterOfMass;
    center_of_mass_jacobian(q) => CenterOfMassJacobian;
    centroidal_momentum_matrix(q) => CentroidalMomentumMatrix;
    centroidal_momentum_matrix_dot_v(q, qd) => CentroidalMomentumMatrixDotV;
    contact_dynamics(q, qd, tau) => ContactDynamics;
    impulse_dynamics(q, qd) => ImpulseDynamics;
}

/// Functions as `(name, argument names)`.
type Signatures = Vec<(&'static str, Vec<&'static str>)>;

/// The generator's table: `(name, arguments)` of every function, and the
/// methods of `Robot` made for them (the same pairs, if none is missing).
#[pyfunction]
fn function_table() -> (Signatures, Signatures) {
    let table =
        Function::EVERY.iter().map(|f| (f.name(), f.args().iter().map(|a| layout::python_name(a)).collect())).collect();
    let methods = METHODS.iter().map(|(n, a)| (*n, a.to_vec())).collect();
    (table, methods)
}

/// The generated code of `robot` as a string: `lang="rust"` one module,
/// `lang="c"` the header then the source; `functions` a list of names
/// (default: every default function); `fma=True` fused multiply–adds
/// (`Config::fused_multiply_add`).
#[pyfunction]
#[pyo3(signature = (robot, lang="rust", functions=None, *, fma=false))]
fn generate(robot: &Robot, lang: &str, functions: Option<Vec<String>>, fma: bool) -> PyResult<String> {
    let lang = match lang {
        "rust" => Lang::Rust,
        "c" => Lang::C,
        other => return Err(KanegenError::new_err(format!("lang `{other}`: expected \"rust\" or \"c\""))),
    };
    let mut config = robot.config.clone().lang(lang).fused_multiply_add(fma);
    if let Some(names) = functions {
        let fs = names
            .iter()
            .map(|n| Function::from_name(n.trim()).ok_or_else(|| KanegenError::new_err(format!("no function `{n}`"))))
            .collect::<PyResult<Vec<_>>>()?;
        config = config.functions(&fs);
    }
    let g = config.generate().map_err(|e| KanegenError::new_err(e.to_string()))?;
    Ok(match g.header {
        Some(h) => format!("{h}\n{}", g.code),
        None => g.code,
    })
}

#[pymodule]
fn _kanegen(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Robot>()?;
    m.add_class::<identify::Identification>()?;
    m.add("KanegenError", m.py().get_type::<KanegenError>())?;
    m.add("KanegenNote", m.py().get_type::<KanegenNote>())?;
    m.add_function(wrap_pyfunction!(function_table, m)?)?;
    m.add_function(wrap_pyfunction!(generate, m)?)?;
    m.add_function(wrap_pyfunction!(identify::identify, m)?)?;
    m.add_function(wrap_pyfunction!(threads::set_threads, m)?)?;
    m.add_function(wrap_pyfunction!(threads::threads, m)?)?;
    m.add("IK_STATUS", ("valid", "unreachable", "outside_limits", "duplicate"))?;
    Ok(())
}
