//! `kanegen.identify(robot, t, q, tau, ...)`: the command line's
//! identification (`kanegen identify`) on numpy arrays. The arrays are
//! written to a CSV in a temporary directory by the command line's table
//! writer (each number the shortest text that reads back to it), the command's
//! own code runs on it, and the result is the `identified.toml` it writes,
//! so the values are those of the CLI on the same data.

use crate::robot::Robot;
use crate::KanegenError;
use kanegen::identified::Identified;
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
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
    // The recording as `kanegen identify` reads it: `t`, then each block of
    // joint columns, by the command line's own table writer.
    let mut columns = vec!["t".to_string()];
    let mut blocks: Vec<numpy::ndarray::ArrayView2<'_, f64>> = Vec::new();
    for (prefix, a) in [("q", Some(&q)), ("qd", qd.as_ref()), ("qdd", qdd.as_ref()), ("tau", Some(&tau))] {
        let Some(a) = a else { continue };
        let a = a.as_array();
        if a.shape() != [samples, n] {
            return Err(PyValueError::new_err(format!(
                "identify: `{prefix}` has shape {:?}; expected ({samples}, {n}) (one row per sample of `t`)",
                a.shape()
            )));
        }
        columns.extend(kanegen::csv::numbered(prefix, n));
        blocks.push(a);
    }
    let rows: Vec<Vec<f64>> = (0..samples)
        .map(|k| std::iter::once(t[k]).chain(blocks.iter().flat_map(|b| b.row(k).to_vec())).collect())
        .collect();
    let dir =
        tempfile::tempdir().map_err(|e| KanegenError::new_err(format!("identify: a temporary directory: {e}")))?;
    let data = dir.path().join("recording.csv");
    let csv = kanegen::csv::format(&columns, &rows);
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
