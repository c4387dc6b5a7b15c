//! The arguments of one call, from Python: every state argument read as
//! `float64` values of one state or of a batch, with the checks the
//! package promises (shape, dtype, finite), each error naming the function,
//! the argument and the expected shape.

use numpy::{PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyFloat;

/// An integer of at most this magnitude converts to `float64` exactly.
const EXACT_INTEGER: f64 = 9_007_199_254_740_992.0; // 2^53

/// The values of one argument, borrowed from a contiguous `float64` array
/// or copied.
pub enum Values<'a, 'py> {
    /// One state of a contiguous `float64` numpy array, read in place
    /// while the GIL is held (no Python code runs until the call returns).
    Slice(&'a [f64]),
    /// A contiguous `float64` numpy array, read in place (borrowed, so
    /// that a batch can be read with the GIL released).
    Borrowed(PyReadonlyArrayDyn<'py, f64>),
    /// Anything else, converted.
    Owned(Vec<f64>),
}

impl Values<'_, '_> {
    /// The values, row-major.
    pub fn slice(&self) -> &[f64] {
        match self {
            Values::Slice(s) => s,
            // `read` only keeps a borrowed array that is C-contiguous.
            Values::Borrowed(a) => a.as_slice().unwrap_or(&[]),
            Values::Owned(v) => v,
        }
    }
}

/// One argument: its values and how many states it holds (`None` for one
/// state, `Some(b)` for a batch of `b`).
pub struct Argument<'a, 'py> {
    /// The argument's name.
    pub name: &'static str,
    /// The values, `states × per_state`, row-major.
    pub values: Values<'a, 'py>,
    /// `None`: one state; `Some(b)`: a batch of `b` states.
    pub batch: Option<usize>,
}

/// The Python spelling of a shape: `(6,)`, `(4, 4)`, `()`.
pub fn shape_text(dims: &[usize]) -> String {
    match dims {
        [] => "()".to_string(),
        [n] => format!("({n},)"),
        _ => format!("({})", dims.iter().map(usize::to_string).collect::<Vec<_>>().join(", ")),
    }
}

/// The shape of one state of an argument: a pose is 4×4, `lambda` one
/// number, everything else a vector of `len`.
pub fn state_dims(name: &str, len: usize) -> Vec<usize> {
    match name {
        "pose" => vec![4, 4],
        "lambda" | "dt" => vec![],
        _ => vec![len],
    }
}

/// What one state of `dims` and a batch of them look like, for messages.
fn expected(dims: &[usize]) -> String {
    let mut batch = vec![0usize];
    batch.extend_from_slice(dims);
    let batch = shape_text(&batch).replacen('0', "B", 1);
    format!("{} for one state or {batch} for a batch", shape_text(dims))
}

/// Reads argument `name` of `function`, of per-state shape `dims`.
pub fn read<'a, 'py>(
    function: &str,
    name: &'static str,
    dims: &[usize],
    obj: &'a Bound<'py, PyAny>,
) -> PyResult<Argument<'a, 'py>> {
    let py = obj.py();
    // The common cases without numpy's conversion: a float (lambda), a
    // contiguous float64 array.
    if dims.is_empty() {
        if let Ok(x) = obj.cast::<PyFloat>() {
            return finish(function, name, dims, &[], Values::Owned(vec![x.value()]));
        }
    }
    if let Ok(array) = obj.cast::<PyArrayDyn<f64>>() {
        // C order only: numpy's "contiguous" includes Fortran order, whose
        // memory is not row-major.
        let c_order = array.is_c_contiguous();
        if array.shape() == dims && c_order {
            // One state: read in place, without the borrow tracking a
            // batch needs (it is read with the GIL released).
            // SAFETY: one state is computed with the GIL held and no
            // Python code runs until the call returns, so nothing writes
            // the array while the slice is alive.
            if let Ok(values) = unsafe { array.as_slice() } {
                return finish(function, name, dims, dims, Values::Slice(values));
            }
        }
        let shape = array.shape().to_vec();
        let readonly = array.try_readonly().map_err(|e| PyValueError::new_err(format!("{function}: `{name}`: {e}")))?;
        let values = if c_order && readonly.as_slice().is_ok() {
            Values::Borrowed(readonly)
        } else {
            Values::Owned(readonly.as_array().iter().copied().collect())
        };
        return finish(function, name, dims, &shape, values);
    }
    let numpy = py.import("numpy")?;
    let array = numpy
        .call_method1("asarray", (obj,))
        .map_err(|e| PyTypeError::new_err(format!("{function}: `{name}` does not convert to a float64 array: {e}")))?;
    let array = array
        .cast_into::<numpy::PyUntypedArray>()
        .map_err(|_| PyTypeError::new_err(format!("{function}: `{name}` does not convert to a float64 array")))?;
    let dtype = array.dtype();
    let (kind, size) = (dtype.kind(), dtype.itemsize());
    let lossless = match kind {
        b'f' => size <= 8,
        b'i' | b'u' => true, // 64-bit integers are checked below, value by value
        _ => false,
    };
    if !lossless {
        let what = dtype.str().map(|s| s.to_string()).unwrap_or_else(|_| "?".to_string());
        return Err(PyTypeError::new_err(format!(
            "{function}: `{name}` has dtype {what}, which does not convert to float64 without loss \
             (floats, integers and lists of them do)"
        )));
    }
    let shape = array.shape().to_vec();
    let converted = array.call_method1("astype", ("float64",))?;
    let converted = converted
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| PyTypeError::new_err(format!("{function}: `{name}` does not convert to float64")))?;
    let values: Vec<f64> = converted.readonly().as_array().iter().copied().collect();
    if (kind == b'i' || kind == b'u') && size > 4 {
        if let Some(x) = values.iter().find(|x| x.abs() > EXACT_INTEGER) {
            return Err(PyTypeError::new_err(format!(
                "{function}: `{name}` holds the integer {x:e}, beyond 2^53, which float64 does not hold exactly"
            )));
        }
    }
    finish(function, name, dims, &shape, Values::Owned(values))
}

/// Checks the shape (one state of `dims`, or a batch of them) and that
/// every value is finite.
fn finish<'a, 'py>(
    function: &str,
    name: &'static str,
    dims: &[usize],
    shape: &[usize],
    values: Values<'a, 'py>,
) -> PyResult<Argument<'a, 'py>> {
    let batch = if shape == dims {
        None
    } else if shape.len() == dims.len() + 1 && shape[1..] == *dims {
        Some(shape[0])
    } else {
        return Err(PyValueError::new_err(format!(
            "{function}: `{name}` has shape {}; expected {}",
            shape_text(shape),
            expected(dims)
        )));
    };
    if !all_finite(values.slice()) {
        let k = values.slice().iter().position(|x| !x.is_finite()).unwrap_or(0);
        let per: usize = dims.iter().product::<usize>().max(1);
        let at = match batch {
            Some(_) => format!("state {}, entry {}", k / per, k % per),
            None => format!("entry {k}"),
        };
        return Err(PyValueError::new_err(format!(
            "{function}: `{name}` is not finite ({} at {at}); expected finite values of shape {}",
            values.slice()[k],
            expected(dims)
        )));
    }
    Ok(Argument { name, values, batch })
}

/// The number of states of a call: every argument one state (`None`), or
/// every argument a batch of the same size; anything else is a `ValueError`
/// naming the two arguments that differ (there is no broadcasting).
pub fn states<'b, 'a: 'b, 'py: 'b>(
    function: &str,
    args: impl IntoIterator<Item = &'b Argument<'a, 'py>>,
) -> PyResult<Option<usize>> {
    let mut args = args.into_iter();
    let Some(first) = args.next() else { return Ok(None) };
    for a in args {
        if a.batch != first.batch {
            let say = |b: Option<usize>| match b {
                None => "one state".to_string(),
                Some(b) => format!("a batch of {b}"),
            };
            return Err(PyValueError::new_err(format!(
                "{function}: `{}` is {} but `{}` is {}; every argument of one call has the same leading shape \
                 (no broadcasting)",
                first.name,
                say(first.batch),
                a.name,
                say(a.batch)
            )));
        }
    }
    Ok(first.batch)
}

/// Whether every value is finite (one pass that the compiler vectorises:
/// a value is not finite exactly when its exponent bits are all ones).
pub fn all_finite(values: &[f64]) -> bool {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    values.iter().fold(0u64, |bad, x| bad | u64::from(x.to_bits() & EXPONENT == EXPONENT)) == 0
}
