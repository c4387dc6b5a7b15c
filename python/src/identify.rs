//! `kanegen.identify(robot, t, q, tau, ...)`: the command line's
//! identification (`kanegen identify`) on numpy arrays. The arrays are
//! written to a CSV in a temporary directory at full precision (17
//! significant digits, which read back to the same doubles), the command's
//! own code runs on it, and the result is the `identified.toml` it writes,
//! so the values are those of the CLI on the same data.

use crate::robot::Robot;
use crate::KanegenError;
use kanegen::identified::Identified;
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::fmt::Write;
use std::path::PathBuf;

/// What `identify` found: the base parameters (`names`, `values`,
/// `sigma_percent`), the friction per joint, the consistent fit's bodies,
/// and the command line's summary; `save(path)` writes the
/// `identified.toml` that `Robot(..., parameters=path)` reads.
#[pyclass(module = "kanegen", frozen)]
pub struct Identification {
    identified: Identified,
    toml: String,
    /// The command line's summary of the fit.
    #[pyo3(get)]
    summary: String,
}

#[pymethods]
impl Identification {
    /// The base parameters' names, in order.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.identified.base.iter().map(|b| b.name.clone()).collect()
    }

    /// The identified base parameters (kg, kg·m, kg·m²).
    #[getter]
    fn values(&self) -> Vec<f64> {
        self.identified.base.iter().map(|b| b.value).collect()
    }

    /// Each base parameter's relative standard deviation σ (%).
    #[getter]
    fn sigma_percent(&self) -> Vec<f64> {
        self.identified.base.iter().map(|b| b.sigma_percent).collect()
    }

    /// `(viscous, coulomb)` per joint (N·m·s/rad, N·m), if identified.
    #[getter]
    fn friction(&self) -> Vec<(String, f64, f64)> {
        self.identified.friction.iter().map(|f| (f.joint.clone(), f.viscous, f.coulomb)).collect()
    }

    /// `consistent` or `unconstrained`.
    #[getter]
    fn fit(&self) -> Option<String> {
        self.identified.fit.clone()
    }

    /// Each body's ten standard parameters from the consistent fit
    /// (`[m, mc_x, mc_y, mc_z, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]`, about the frame's origin).
    #[getter]
    fn bodies(&self) -> Vec<(String, Vec<f64>)> {
        self.identified.body.iter().map(|b| (b.joint.clone(), b.parameters().to_vec())).collect()
    }

    /// The `identified.toml` text.
    #[getter]
    fn toml(&self) -> String {
        self.toml.clone()
    }

    /// Writes the `identified.toml` (atomically: all or nothing).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        kanegen_codegen::write_atomic(&path, self.toml.as_bytes())
            .map_err(|e| KanegenError::new_err(format!("{}: {e}", path.display())))
    }

    fn __repr__(&self) -> String {
        format!(
            "Identification(robot={:?}, {} base parameters, fit={:?}, friction={})",
            self.identified.robot,
            self.identified.base.len(),
            self.identified.fit.as_deref().unwrap_or("?"),
            !self.identified.friction.is_empty()
        )
    }
}

/// Identifies `robot`'s base parameters (and with `friction`, each
/// joint's `F_v`, `F_c`) from a recording: `t` `(S,)` s, `q` `(S, N)`,
/// `tau` `(S, N)`; `qd`, `qdd` if measured (else fitted with `window`
/// samples, as the command line does). `unconstrained` skips the
/// consistent fit.
#[pyfunction]
#[pyo3(signature = (robot, t, q, tau, friction=true, qd=None, qdd=None, unconstrained=false, window=None))]
#[allow(clippy::too_many_arguments)]
pub fn identify(
    py: Python<'_>,
    robot: &Robot,
    t: PyReadonlyArray1<'_, f64>,
    q: PyReadonlyArray2<'_, f64>,
    tau: PyReadonlyArray2<'_, f64>,
    friction: bool,
    qd: Option<PyReadonlyArray2<'_, f64>>,
    qdd: Option<PyReadonlyArray2<'_, f64>>,
    unconstrained: bool,
    window: Option<usize>,
) -> PyResult<Identification> {
    let Some(path) = robot.path.clone() else {
        return Err(KanegenError::new_err(
            "identify: the robot must come from a file (Robot(\"ur10.toml\")), as `kanegen identify ROBOT` reads one",
        ));
    };
    let n = robot.mb.dof();
    let t = t.as_array();
    let samples = t.len();
    let mut columns: Vec<(String, Vec<f64>)> = vec![("t".into(), t.to_vec())];
    let mut add = |prefix: &str, a: Option<&PyReadonlyArray2<'_, f64>>| -> PyResult<()> {
        let Some(a) = a else { return Ok(()) };
        let a = a.as_array();
        if a.shape() != [samples, n] {
            return Err(PyValueError::new_err(format!(
                "identify: `{prefix}` has shape {:?}; expected ({samples}, {n}) (one row per sample of `t`)",
                a.shape()
            )));
        }
        for j in 0..n {
            columns.push((format!("{prefix}{}", j + 1), a.column(j).to_vec()));
        }
        Ok(())
    };
    add("q", Some(&q))?;
    add("qd", qd.as_ref())?;
    add("qdd", qdd.as_ref())?;
    add("tau", Some(&tau))?;
    let dir =
        tempfile::tempdir().map_err(|e| KanegenError::new_err(format!("identify: a temporary directory: {e}")))?;
    let data = dir.path().join("recording.csv");
    let mut csv = columns.iter().map(|(c, _)| c.as_str()).collect::<Vec<_>>().join(",");
    csv.push('\n');
    for k in 0..samples {
        let row: Vec<String> = columns.iter().map(|(_, v)| format!("{:?}", v[k])).collect();
        let _ = writeln!(csv, "{}", row.join(","));
    }
    std::fs::write(&data, csv).map_err(|e| KanegenError::new_err(format!("identify: {}: {e}", data.display())))?;
    let request = kanegen::identify::Request {
        robot: path,
        data,
        tip: robot.tip.clone(),
        lock: robot.lock.clone(),
        friction,
        unconstrained,
        out: Some(dir.path().join("identified.toml")),
        window,
    };
    let report = py
        .detach(|| kanegen::identify::run(&request))
        .map_err(|e| KanegenError::new_err(e.to_string().replace(&dir.path().display().to_string(), "<data>")))?;
    let toml = report.identified.to_toml().map_err(|e| KanegenError::new_err(e.to_string()))?;
    Ok(Identification { identified: report.identified, toml, summary: report.summary })
}
