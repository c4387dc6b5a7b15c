//! `kanegen.Robot`: a robot file loaded once, its generated functions as
//! methods under their Rust names, on the reference or the compiled engine.

use crate::args::{self, Argument};
use crate::compiled::{self, Library};
use crate::engine::Engine;
use crate::layout::{Layout, MAX_ARGS};
use crate::output;
use crate::KanegenError;
use kanegen_codegen::{ik, Config, Function, MultiBody};
use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::exceptions::{PyAttributeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

/// The longest output of one state kept on the stack (values): zeroing the
/// buffer costs an instruction per value or two, so it is kept small (the
/// UR10's `torques` took 8,200 instructions more per call with 1,024).
const STACK_OUTPUTS: usize = 64;

/// Said once per process: no compiler was found.
static NO_COMPILER_SAID: AtomicBool = AtomicBool::new(false);

/// A robot: its model, the functions it has, and the engine that computes them.
#[pyclass(module = "kanegen", frozen)]
pub struct Robot {
    pub(crate) config: Config,
    pub(crate) mb: Arc<MultiBody>,
    /// The functions the robot has, in table order.
    functions: Vec<Function>,
    /// Whether `functions` is the subset asked for by `Robot(…, functions=[…])`.
    chosen: bool,
    /// Each function's layout, by [`Function`] (`None`: the robot does not have it).
    layouts: Vec<Option<Layout>>,
    /// The file, if loaded from one.
    pub(crate) path: Option<PathBuf>,
    /// `JOINT=VALUE` locks, as the command line writes them.
    pub(crate) lock: Vec<String>,
    /// The tip asked for.
    pub(crate) tip: Option<String>,
    /// What the generated source depends on ([`compiled::Inputs::identity`]).
    identity: Vec<u8>,
    /// The compiled library, once compiled.
    library: OnceLock<Arc<Library>>,
}

/// The error of a failed load, with the command line's message.
fn failed(e: impl std::fmt::Display) -> PyErr {
    KanegenError::new_err(e.to_string())
}

/// `available` narrowed to the functions named in `only` (in table order),
/// or all of them; an unknown or unavailable name is an error naming it.
fn chosen_functions(mb: &MultiBody, available: Vec<Function>, only: Option<&[String]>) -> PyResult<Vec<Function>> {
    let Some(names) = only else { return Ok(available) };
    let mut wanted = Vec::new();
    for name in names {
        let f = Function::from_name(name).ok_or_else(|| {
            let every: Vec<&str> = available.iter().map(|f| f.name()).collect();
            failed(format!("functions: unknown function `{name}` (robot `{}` has {})", mb.name, every.join(", ")))
        })?;
        if !available.contains(&f) {
            return Err(failed(format!("functions: robot `{}` does not have `{name}`", mb.name)));
        }
        wanted.push(f);
    }
    Ok(available.into_iter().filter(|f| wanted.contains(f)).collect())
}

/// The functions `mb` has (`kane_torques` only from the described links).
fn functions_of(mb: &MultiBody, parameters: bool) -> Vec<Function> {
    let closed = ik::classify(mb).geometry().is_some();
    Function::EVERY
        .iter()
        .copied()
        .filter(|f| match f {
            Function::InverseKinematics => closed && f.available(mb),
            Function::KaneTorques => !parameters && f.available(mb),
            _ => f.available(mb),
        })
        .collect()
}

impl Robot {
    #[allow(clippy::too_many_arguments)]
    fn build(
        py: Python<'_>,
        config: Config,
        path: Option<PathBuf>,
        tip: Option<String>,
        lock: Vec<String>,
        identity: Vec<u8>,
        parameters: bool,
        only: Option<&[String]>,
    ) -> PyResult<Robot> {
        let warnings = py.import("warnings")?;
        for w in config.warnings() {
            let text = format!("{}: {w}", w.label());
            if w.label() == "note" {
                warnings.call_method1("warn", (text, py.get_type::<crate::KanegenNote>()))?;
            } else {
                warnings.call_method1("warn", (text,))?;
            }
        }
        let mb = config.multibody().map_err(failed)?;
        let functions = chosen_functions(&mb, functions_of(&mb, parameters), only)?;
        let chosen = only.is_some();
        let mut layouts = vec![None; Function::EVERY.len()];
        for &f in &functions {
            layouts[f as usize] = Some(Layout::of(f, &mb));
        }
        Ok(Robot {
            config,
            mb: Arc::new(mb),
            functions,
            chosen,
            layouts,
            path,
            lock,
            tip,
            identity,
            library: OnceLock::new(),
        })
    }

    fn current_engine(&self) -> Engine {
        match self.library.get() {
            Some(lib) => Engine::Compiled(lib.clone()),
            None => Engine::Reference,
        }
    }

    /// Calls `f` on the Python arguments `objs` (in the order of
    /// [`Function::args`]); with `out` (a function of one array only), the
    /// result is written into that C-contiguous, writeable float64 array of
    /// the result's shape, and `out` is returned.
    pub(crate) fn call<'py>(
        &self,
        py: Python<'py>,
        f: Function,
        objs: &[&Bound<'py, PyAny>],
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let Some(Some(layout)) = self.layouts.get(f as usize) else {
            return Err(PyAttributeError::new_err(format!("{}: {}", f.name(), self.why_not(f))));
        };
        let name = f.name();
        let mut read: [Option<Argument<'_, 'py>>; MAX_ARGS] = [None, None, None, None];
        for (k, (arg, obj)) in layout.args.iter().zip(objs).enumerate().take(MAX_ARGS) {
            read[k] = Some(args::read(name, arg.name, &arg.dims, obj)?);
        }
        let read = &read[..layout.args.len().min(MAX_ARGS)];
        let batch = args::states(name, read.iter().flatten())?;
        let mut slices: [&[f64]; MAX_ARGS] = [&[]; MAX_ARGS];
        for (s, a) in slices.iter_mut().zip(read.iter().flatten()) {
            *s = a.values.slice();
        }
        let slices = &slices[..read.len()];
        let engine = self.current_engine();
        let mb: &MultiBody = &self.mb;
        let out_len = layout.out_len;
        let target = out.map(|t| output::Target::of(name, layout, batch, t)).transpose()?;
        let Some(b) = batch else {
            // One state: the outputs on the stack (on the heap past
            // STACK_OUTPUTS), then into numpy's arrays, or copied into `out`
            // (written last: one state's arguments are read in place, and
            // `out` may be one of them).
            let (mut stack, mut heap) = ([0.0; STACK_OUTPUTS], Vec::new());
            let one: &mut [f64] = if out_len <= STACK_OUTPUTS {
                &mut stack[..out_len]
            } else {
                heap.resize(out_len, 0.0);
                &mut heap
            };
            engine.eval(mb, f, slices, one);
            return match target {
                Some(mut target) => {
                    target.values().copy_from_slice(one);
                    output::check_finite(name, None, out_len, one)?;
                    Ok(target.into_any())
                }
                None => {
                    output::check_finite(name, None, out_len, one)?;
                    output::build_one(py, layout, one)
                }
            };
        };
        let lens: Vec<usize> = layout.args.iter().map(|a| a.len).collect();
        let eval = |engine: &Engine, mb: &MultiBody, x: &[&[f64]], out: &mut [f64]| engine.eval(mb, f, x, out);
        match target {
            Some(mut target) => {
                let values = target.values();
                py.detach(|| run_batch(&engine, mb, b, &lens, slices, out_len, values, eval));
                output::check_finite(name, batch, out_len, values)?;
                Ok(target.into_any())
            }
            None => {
                let out = self.run(py, batch, &lens, slices, out_len, eval);
                output::check_finite(name, batch, out_len, &out)?;
                output::build(py, layout, batch, out)
            }
        }
    }

    /// Runs `eval` on every state (releasing the GIL for a batch).
    fn run(
        &self,
        py: Python<'_>,
        batch: Option<usize>,
        lens: &[usize],
        slices: &[&[f64]],
        out_len: usize,
        eval: impl Fn(&Engine, &MultiBody, &[&[f64]], &mut [f64]) + Send + Sync,
    ) -> Vec<f64> {
        let engine = self.current_engine();
        let mb: &MultiBody = &self.mb;
        match batch {
            None => {
                let mut out = vec![0.0; out_len];
                eval(&engine, mb, slices, &mut out);
                out
            }
            Some(b) => py.detach(|| {
                let mut out = vec![0.0; b * out_len];
                run_batch(&engine, mb, b, lens, slices, out_len, &mut out, eval);
                out
            }),
        }
    }

    fn why_not(&self, f: Function) -> String {
        if self.chosen && functions_of(&self.mb, false).contains(&f) {
            return "not among the functions the robot was loaded with (`Robot(…, functions=[…])`)".into();
        }
        match f {
            Function::InverseKinematics => {
                format!("{}; `inverse_kinematics_near` solves it numerically", ik::classify(&self.mb).summary())
            }
            Function::KaneTorques => "computed from the described links, not from identified parameters".into(),
            Function::FramePlacements | Function::FrameJacobians | Function::FrameJacobiansDotV => {
                "the robot was loaded without frames: `Robot(path, frames=[\"link\", …])`".into()
            }
            Function::Integrate | Function::Difference => {
                "only for a floating base: `Robot(path, floating_base=True)` (docs/floating-base.md)".into()
            }
            Function::ContactDynamics | Function::ImpulseDynamics => {
                "only for a floating base with contacts: `Robot(path, floating_base=True, contacts=[\"foot\", …])` \
                 (docs/contacts.md)"
                    .into()
            }
            _ => format!("the robot `{}` does not have it (see `Robot.functions`)", self.mb.name),
        }
    }
}

/// `eval` on every state of a batch of `b` into `out` (`b × out_len`
/// values): consecutive blocks of states, taken in turn by this thread and
/// the others ([`crate::threads::for_batch`]); each state is computed as its
/// single call computes it, so the bits do not depend on the number of
/// threads.
#[allow(clippy::too_many_arguments)]
fn run_batch(
    engine: &Engine,
    mb: &MultiBody,
    b: usize,
    lens: &[usize],
    slices: &[&[f64]],
    out_len: usize,
    out: &mut [f64],
    eval: impl Fn(&Engine, &MultiBody, &[&[f64]], &mut [f64]) + Send + Sync,
) {
    let threads = crate::threads::for_batch(b);
    let per_block = b.div_ceil(threads);
    let one = |x: &[&[f64]], o: &mut [f64]| eval(engine, mb, x, o);
    let blocks = std::sync::Mutex::new(out.chunks_mut((per_block * out_len).max(1)).enumerate());
    let drain = || loop {
        let next = blocks.lock().unwrap_or_else(std::sync::PoisonError::into_inner).next();
        let Some((t, block)) = next else { break };
        eval_block(block, t * per_block, slices, lens, out_len, &one);
    };
    std::thread::scope(|scope| {
        for _ in 1..threads {
            // A thread the system refuses leaves its blocks to the others.
            let _ = std::thread::Builder::new().spawn_scoped(scope, drain);
        }
        drain();
    });
}

/// `eval` on the states `first..` of a batch, one per `out_len` values of
/// `block`: each argument's state `k` is `all[k·len..(k+1)·len]`.
fn eval_block(
    block: &mut [f64],
    first: usize,
    slices: &[&[f64]],
    lens: &[usize],
    out_len: usize,
    eval: &(impl Fn(&[&[f64]], &mut [f64]) + Sync),
) {
    let mut state: Vec<&[f64]> = slices.to_vec();
    for (i, chunk) in block.chunks_exact_mut(out_len.max(1)).enumerate() {
        let k = first + i;
        for (s, (all, len)) in state.iter_mut().zip(slices.iter().zip(lens)) {
            *s = &all[k * len..(k + 1) * len];
        }
        eval(&state, chunk);
    }
}

/// The bytes that name what a robot's source is generated from.
fn identity(py: Python<'_>, source: &str, tip: &Option<String>, lock: &[String], extra: &str) -> PyResult<Vec<u8>> {
    let module = py.import("kanegen._kanegen")?;
    let file: String = module.getattr("__file__")?.extract()?;
    // The extension's path, size and modification time: any rebuild or
    // reinstall changes them (so its generator's output is never assumed),
    // and reading them costs nothing at start.
    let meta = std::fs::metadata(&file).map_err(|e| failed(format!("{file}: {e}")))?;
    let modified = meta.modified().ok().and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok());
    let mut id = format!("extension={file}\nsize={}\nmodified={modified:?}\n", meta.len()).into_bytes();
    id.extend_from_slice(source.as_bytes());
    id.extend_from_slice(format!("\ntip={tip:?}\nlock={lock:?}\n{extra}").as_bytes());
    Ok(id)
}

#[pymethods]
impl Robot {
    /// A robot from a `.toml` or `.urdf` file: `tip` (the link whose
    /// frame forward kinematics and the Jacobian report), `lock` (joint →
    /// position, rad or m: turned into fixed joints; a mimic joint must be
    /// locked), `parameters` (an `identified.toml` of `kanegen.identify`),
    /// `friction` (False leaves joint friction out), `strict` (URDF
    /// warnings become errors), `snap_angles` (the tolerance, rad, within
    /// which an angle is snapped to a multiple of π/2; default 1e-8),
    /// `exact_angles` (keep the file's numbers as written), `compile`
    /// (compile the generated C now), `frames` (links whose placements,
    /// Jacobians and `J̇ q̇` `frame_placements`, `frame_jacobians` and
    /// `frame_jacobians_dot_v` return, in order), `floating_base` (the
    /// base floats: `q` is `[x, y, z, qx, qy, qz, qw, joints…]`, `qd` the
    /// base twist in base axes then the joint rates, docs/floating-base.md),
    /// `contacts` (links whose origins are point contacts, for
    /// `contact_dynamics` and `impulse_dynamics`; a floating base only) and
    /// `baumgarte` (the contacts' velocity gain K_d, 1/s, default 0), and
    /// `functions` (names: only these, so that `compile` compiles only
    /// them; default every function the robot has).
    #[new]
    #[pyo3(signature = (path, tip=None, lock=None, parameters=None, friction=true, strict=false, snap_angles=None, exact_angles=false, compile=false, frames=None, floating_base=false, contacts=None, baumgarte=None, functions=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        path: PathBuf,
        tip: Option<String>,
        lock: Option<Bound<'_, PyDict>>,
        parameters: Option<PathBuf>,
        friction: bool,
        strict: bool,
        snap_angles: Option<f64>,
        exact_angles: bool,
        compile: bool,
        frames: Option<Vec<String>>,
        floating_base: bool,
        contacts: Option<Vec<String>>,
        baumgarte: Option<f64>,
        functions: Option<Vec<String>>,
    ) -> PyResult<Robot> {
        let mut config = Config::from_file(&path)
            .strict(strict)
            .joint_friction(friction)
            .exact_angles(exact_angles)
            .floating_base(floating_base);
        let frames = frames.unwrap_or_default();
        config = config.frames(&frames.iter().map(String::as_str).collect::<Vec<_>>());
        let contacts = contacts.unwrap_or_default();
        if !contacts.is_empty() {
            config = config.contacts(&contacts.iter().map(String::as_str).collect::<Vec<_>>());
        }
        if let Some(kd) = baumgarte {
            config = config.baumgarte(kd);
        }
        if let Some(tolerance) = snap_angles {
            config = config.snap_angles(tolerance);
        }
        if let Some(tip) = &tip {
            config = config.tip(tip);
        }
        let mut locks = Vec::new();
        if let Some(lock) = lock {
            for (joint, value) in lock.iter() {
                let joint: String = joint.extract()?;
                let text = match value.extract::<f64>() {
                    Ok(v) => format!("{joint}={v:?}"),
                    Err(_) => format!("{joint}={}", value.extract::<String>()?),
                };
                let (j, v) = kanegen::lock::parse_lock(&text).map_err(failed)?;
                config = config.lock(&j, v);
                locks.push(text);
            }
        }
        let bytes = std::fs::read(&path).unwrap_or_default();
        let mut extra =
            format!("friction={friction}\nstrict={strict}\nsnap_angles={snap_angles:?}\nexact_angles={exact_angles}\n");
        if !frames.is_empty() {
            extra.push_str(&format!("frames={frames:?}\n"));
        }
        extra.push_str(&format!(
            "floating_base={floating_base}\ncontacts={contacts:?}\nbaumgarte={baumgarte:?}\nfunctions={functions:?}\n"
        ));
        if let Some(file) = &parameters {
            let mb = config.multibody().map_err(failed)?;
            let (_, model) = kanegen::identified::load(file, &mb, tip.as_deref(), &locks, false).map_err(failed)?;
            config = config.parameters(model.standard.clone());
            if let Some(f) = model.friction {
                config = config.friction(f);
            }
            extra.push_str(&format!("parameters={:?}\n", model.standard));
        }
        let id = identity(py, &String::from_utf8_lossy(&bytes), &tip, &locks, &extra)?;
        let robot = Robot::build(py, config, Some(path), tip, locks, id, parameters.is_some(), functions.as_deref())?;
        if compile {
            robot.compile_now(py)?;
        }
        Ok(robot)
    }

    /// The UR10 of the paper (D-H, `docs/ur10-model.md`).
    #[staticmethod]
    #[pyo3(signature = (compile=false))]
    fn ur10(py: Python<'_>, compile: bool) -> PyResult<Robot> {
        let config = Config::new(kanegen_codegen::Robot::ur10());
        let id = identity(py, "builtin ur10", &None, &[], "")?;
        let robot = Robot::build(py, config, None, None, Vec::new(), id, false, None)?;
        if compile {
            robot.compile_now(py)?;
        }
        Ok(robot)
    }

    /// Generates the robot's C, compiles it into a shared library in the
    /// user cache (or takes it from there) and computes with it from now
    /// on. Without a C compiler, warns once and stays on the reference
    /// engine. Returns `self.engine_info`.
    fn compile<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.compile_now(py)?;
        self.engine_info(py)
    }

    /// `"reference"` or `"compiled"`.
    #[getter]
    fn engine(&self) -> &'static str {
        self.current_engine().name()
    }

    /// The engine: its name, and for the compiled one the library, whether
    /// this start compiled it, the seconds it took and the compiler.
    #[getter]
    fn engine_info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("engine", self.current_engine().name())?;
        if let Some(lib) = self.library.get() {
            d.set_item("library", lib.path.display().to_string())?;
            d.set_item("compiled", lib.compiled)?;
            d.set_item("seconds", lib.seconds)?;
            d.set_item("compiler", lib.compiler.clone())?;
        }
        Ok(d)
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.mb.name.clone()
    }

    /// The number of moving joints.
    #[getter]
    fn dof(&self) -> usize {
        self.mb.dof()
    }

    /// Whether the base floats (`Robot(path, floating_base=True)`).
    #[getter]
    fn floating_base(&self) -> bool {
        self.mb.is_floating()
    }

    /// The length of `q`: `7 + dof` for a floating base, else `dof`.
    #[getter]
    fn nq(&self) -> usize {
        self.mb.nq()
    }

    /// The length of `qd`, `qdd` and `torques`: `6 + dof` for a floating base, else `dof`.
    #[getter]
    fn nv(&self) -> usize {
        self.mb.nv()
    }

    /// The length of `tau` in `forward_dynamics`: the actuated joints, `dof`.
    #[getter]
    fn nu(&self) -> usize {
        self.mb.nu()
    }

    /// The contacts' link names (`Robot(…, contacts=[…])`), in order.
    #[getter]
    fn contact_names(&self) -> Vec<String> {
        self.mb.contacts.iter().map(|c| c.name.clone()).collect()
    }

    /// The moving joints' names, in order.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.mb.bodies.iter().map(|b| b.name.clone()).collect()
    }

    /// `(N, 2)`: each joint's lower and upper position limit (rad; m), ±inf where none.
    #[getter]
    fn position_limits<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let (lo, hi) = ik::numeric::limits(&self.mb);
        let flat: Vec<f64> = lo.iter().zip(&hi).flat_map(|(l, h)| [*l, *h]).collect();
        Array2::from_shape_vec((self.mb.dof(), 2), flat).unwrap_or_default().into_pyarray(py)
    }

    /// `(N,)`: each joint's velocity limit (rad/s; m/s), inf where none.
    #[getter]
    fn velocity_limits<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        let v: Vec<f64> = self.mb.bodies.iter().map(|b| b.limits.velocity.unwrap_or(f64::INFINITY)).collect();
        numpy::PyArray1::from_vec(py, v)
    }

    /// `(N,)`: each joint's torque limit (N·m; N), inf where none.
    #[getter]
    fn torque_limits<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        let v: Vec<f64> = self.mb.bodies.iter().map(|b| b.limits.torque.unwrap_or(f64::INFINITY)).collect();
        numpy::PyArray1::from_vec(py, v)
    }

    /// `(10 N,)`: the standard inertial parameters of every moving body, ten
    /// per body (`[m, m c_x, m c_y, m c_z, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]`, kg,
    /// kg·m, kg·m² about the body frame's origin): `regressor(q, qd, qdd) @
    /// parameters == torques(q, qd, qdd)` without friction and armature.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        numpy::PyArray1::from_vec(py, kanegen_codegen::parameters::standard_parameters(&self.mb))
    }

    /// The number of base parameters (the columns of `base_regressor`).
    #[getter]
    fn num_base_parameters(&self) -> usize {
        kanegen_codegen::parameters::base::BaseParameters::of(&self.mb).len()
    }

    /// The base parameters' names (each a combination of standard parameters).
    #[getter]
    fn base_parameter_names(&self) -> Vec<String> {
        kanegen_codegen::parameters::base::BaseParameters::of(&self.mb).names
    }

    /// The inverse-kinematics family (`IK_FAMILY` of the generated module).
    #[getter]
    fn ik_family(&self) -> &'static str {
        ik::classify(&self.mb).name()
    }

    /// How its inverse kinematics is solved, in words.
    #[getter]
    fn ik_summary(&self) -> String {
        ik::classify(&self.mb).summary()
    }

    /// The functions this robot has, in the generator's table order.
    #[getter]
    fn functions(&self) -> Vec<&'static str> {
        self.functions.iter().map(|f| f.name()).collect()
    }

    /// The doc of a function: what it computes, the equation, units.
    fn doc(&self, function: &str) -> PyResult<&'static str> {
        Function::from_name(function)
            .map(Function::doc)
            .ok_or_else(|| PyValueError::new_err(format!("no function `{function}`")))
    }

    /// The valid joint vector nearest `q` that puts the tip at `pose`, and
    /// whether there is one (`q` itself if not): the nearest closed-form
    /// solution, or damped least squares from `q` for an arm without a
    /// closed form, as the generated `inverse_kinematics_near`.
    fn inverse_kinematics_near<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.mb.dof();
        let name = "inverse_kinematics_near";
        let read = [args::read(name, "pose", &[4, 4], pose)?, args::read(name, "q", &[n], q)?];
        let batch = args::states(name, &read)?;
        let slices: Vec<&[f64]> = read.iter().map(|a| a.values.slice()).collect();
        let out = self.run(py, batch, &[16, n], &slices, n + 1, |engine, mb, x, out| {
            let (q, found) = out.split_at_mut(n);
            found[0] = f64::from(u8::from(engine.near(mb, x[0], x[1], q)));
        });
        output::near(py, n, batch, out)
    }

    fn __repr__(&self) -> String {
        let from = self.path.as_ref().map_or_else(|| "built in".to_string(), |p| p.display().to_string());
        format!(
            "Robot({:?}, dof={}, from {from}, engine={})",
            self.mb.name,
            self.mb.dof(),
            self.current_engine().name()
        )
    }
}

impl Robot {
    fn compile_now(&self, py: Python<'_>) -> PyResult<()> {
        if self.library.get().is_some() {
            return Ok(());
        }
        let inputs = compiled::Inputs {
            config: &self.config,
            mb: &self.mb,
            functions: &self.functions,
            identity: self.identity.clone(),
        };
        match py.detach(|| compiled::load_or_compile(&inputs)) {
            Ok(lib) => {
                let _ = self.library.set(Arc::new(lib));
                Ok(())
            }
            Err(e @ compiled::CompileError::NoCompiler(_)) => {
                if !NO_COMPILER_SAID.swap(true, Ordering::Relaxed) {
                    py.import("warnings")?.call_method1("warn", (format!("kanegen: {e}"),))?;
                }
                Ok(())
            }
            Err(e) => Err(KanegenError::new_err(format!("compile: {e}"))),
        }
    }
}
