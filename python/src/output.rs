//! A call's flat outputs as Python values: one float64 array per part, of
//! the Rust shape (with a leading `B` for a batch), a tuple for several
//! parts in Rust's order, a `types.SimpleNamespace` with the Rust field
//! names for a struct, a float for a scalar of one state.

use crate::layout::{Kind, Layout, Part};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{IntoPyArray, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyFloat, PyTuple};

/// `types.SimpleNamespace`, looked up once.
static NAMESPACE: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

/// A `types.SimpleNamespace` of `fields`.
fn namespace<'py>(py: Python<'py>, fields: &[(&str, Bound<'py, PyAny>)]) -> PyResult<Bound<'py, PyAny>> {
    let ns = NAMESPACE.get_or_try_init(py, || py.import("types")?.getattr("SimpleNamespace").map(Bound::unbind))?;
    let kwargs = PyDict::new(py);
    for (name, value) in fields {
        kwargs.set_item(*name, value)?;
    }
    ns.bind(py).call((), Some(&kwargs))
}

/// Refuses a non-finite output (an input far too large, say), naming the
/// state: no NaN is reported as a number.
pub fn check_finite(name: &str, batch: Option<usize>, out_len: usize, out: &[f64]) -> PyResult<()> {
    if crate::args::all_finite(out) {
        return Ok(());
    }
    let k = out.iter().position(|x| !x.is_finite()).unwrap_or(0);
    let at = match batch {
        Some(_) => format!("state {}, output {}", k / out_len.max(1), k % out_len.max(1)),
        None => format!("output {k}"),
    };
    Err(PyValueError::new_err(format!(
        "{name}: the result is not finite ({} at {at}): the inputs are finite but too large for this model",
        out[k]
    )))
}

/// One state's part as a float64 array (a float for a scalar), in
/// numpy's own memory.
fn one<'py>(py: Python<'py>, dims: &[usize], values: &[f64]) -> Bound<'py, PyAny> {
    if dims.is_empty() {
        return PyFloat::new(py, values[0]).into_any();
    }
    // SAFETY: every element of the new array is written before it is returned.
    let a = unsafe { numpy::PyArray::<f64, IxDyn>::new(py, IxDyn(dims), false) };
    // SAFETY: the array is new, C-contiguous and not shared yet.
    if let Ok(slice) = unsafe { a.as_slice_mut() } {
        slice.copy_from_slice(values);
    }
    a.into_any()
}

/// A batch's part: `values` holds `b × len` values, moved into the array.
fn many<'py, T: numpy::Element>(
    py: Python<'py>,
    b: usize,
    dims: &[usize],
    values: Vec<T>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut shape = vec![b];
    shape.extend_from_slice(dims);
    let a = ArrayD::from_shape_vec(IxDyn(&shape), values).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(a.into_pyarray(py).into_any())
}

/// The values of part `p` of every state.
fn gather(out: &[f64], out_len: usize, p: &Part) -> Vec<f64> {
    out.chunks_exact(out_len.max(1)).flat_map(|s| s[p.start..p.start + p.len].iter().copied()).collect()
}

/// Part `p` of the outputs `out` (one state, or `batch` of them).
fn part<'py>(py: Python<'py>, l: &Layout, p: &Part, batch: Option<usize>, out: &[f64]) -> PyResult<Bound<'py, PyAny>> {
    match (l.kind, p.name, batch) {
        (Kind::Ik, "valid", _) | (Kind::Ik, "status", _) => {
            let values = gather(out, l.out_len, p);
            let b = batch.unwrap_or(1);
            let dims: &[usize] = if batch.is_some() { &p.dims } else { &[] };
            let shape = if batch.is_some() { b } else { p.len };
            if p.name == "valid" {
                many(py, shape, dims, values.iter().map(|v| *v != 0.0).collect::<Vec<bool>>())
            } else {
                many(py, shape, dims, values.iter().map(|v| *v as u8).collect::<Vec<u8>>())
            }
        }
        (_, _, None) => Ok(one(py, &p.dims, &out[p.start..p.start + p.len])),
        (_, _, Some(b)) => many(py, b, &p.dims, gather(out, l.out_len, p)),
    }
}

/// The Python value of one state's flat outputs.
pub fn build_one<'py>(py: Python<'py>, l: &Layout, out: &[f64]) -> PyResult<Bound<'py, PyAny>> {
    match l.kind {
        Kind::One => Ok(one(py, &l.parts[0].dims, out)),
        _ => build(py, l, None, out.to_vec()),
    }
}

/// The Python value of the flat outputs `out` (one state, or `batch` of them).
pub fn build<'py>(py: Python<'py>, l: &Layout, batch: Option<usize>, out: Vec<f64>) -> PyResult<Bound<'py, PyAny>> {
    match l.kind {
        Kind::One => match batch {
            None => Ok(one(py, &l.parts[0].dims, &out)),
            Some(b) => many(py, b, &l.parts[0].dims, out),
        },
        Kind::Tuple => {
            let items = l.parts.iter().map(|p| part(py, l, p, batch, &out)).collect::<PyResult<Vec<_>>>()?;
            Ok(PyTuple::new(py, items)?.into_any())
        }
        Kind::Struct | Kind::Ik => {
            let items =
                l.parts.iter().map(|p| Ok((p.name, part(py, l, p, batch, &out)?))).collect::<PyResult<Vec<_>>>()?;
            namespace(py, &items)
        }
    }
}

/// `inverse_kinematics_near`'s outputs: `(q, found)`, `q` of `(N,)` or
/// `(B, N)`, `found` a bool or a `(B,)` bool array.
pub fn near<'py>(py: Python<'py>, n: usize, batch: Option<usize>, out: Vec<f64>) -> PyResult<Bound<'py, PyAny>> {
    let q_part = Part { name: "q", dims: vec![n], start: 0, len: n };
    let found_part = Part { name: "found", dims: vec![], start: n, len: 1 };
    let found: Vec<bool> = gather(&out, n + 1, &found_part).iter().map(|v| *v != 0.0).collect();
    let (q, found) = match batch {
        None => (one(py, &[n], &out[..n]), pyo3::types::PyBool::new(py, found[0]).to_owned().into_any()),
        Some(b) => (many(py, b, &[n], gather(&out, n + 1, &q_part))?, many(py, b, &[], found)?),
    };
    Ok(PyTuple::new(py, [q, found])?.into_any())
}

/// A caller's array that a function of one array writes its result into
/// (`out=`), borrowed for writing for the call (numpy's borrow checking
/// refuses one that shares memory with a batch argument).
pub struct Target<'py> {
    array: numpy::PyReadwriteArrayDyn<'py, f64>,
}

impl<'py> Target<'py> {
    /// `obj` as the target of function `name` (layout `l`, `batch` states):
    /// a float64 numpy array of exactly the result's shape, C-contiguous
    /// and writeable; anything else is a `TypeError` (not such an array, or
    /// a function of several parts) or a `ValueError` (shape, order,
    /// read-only or shared memory), naming the function.
    pub fn of(name: &str, l: &Layout, batch: Option<usize>, obj: &Bound<'py, PyAny>) -> PyResult<Self> {
        let returns = match l.kind {
            Kind::One => None,
            Kind::Tuple => Some("a tuple"),
            Kind::Struct | Kind::Ik => Some("an object of several arrays"),
        };
        if let Some(returns) = returns {
            return Err(PyTypeError::new_err(format!(
                "{name}: `out` is only for functions that return one array; {name} returns {returns}"
            )));
        }
        let array = obj
            .cast::<numpy::PyArrayDyn<f64>>()
            .map_err(|_| PyTypeError::new_err(format!("{name}: `out` must be a numpy array of dtype float64")))?;
        let mut shape: Vec<usize> = batch.into_iter().collect();
        shape.extend_from_slice(&l.parts[0].dims);
        if array.shape() != shape.as_slice() {
            return Err(PyValueError::new_err(format!(
                "{name}: `out` has shape {}; expected {}",
                crate::args::shape_text(array.shape()),
                crate::args::shape_text(&shape)
            )));
        }
        if !array.is_c_contiguous() {
            return Err(PyValueError::new_err(format!("{name}: `out` must be C-contiguous")));
        }
        let array = array.try_readwrite().map_err(|e| {
            PyValueError::new_err(format!(
                "{name}: `out` cannot be written ({e}): it must be writeable and share no memory with an argument"
            ))
        })?;
        Ok(Target { array })
    }

    /// The array's values, row-major.
    pub fn values(&mut self) -> &mut [f64] {
        // `of` checked that the array is C-contiguous.
        self.array.as_slice_mut().unwrap_or_default()
    }

    /// The array itself, returned to Python (its write borrow released).
    pub fn into_any(self) -> Bound<'py, PyAny> {
        let array: Bound<'py, numpy::PyArrayDyn<f64>> = (**self.array).clone();
        drop(self.array);
        array.into_any()
    }
}
