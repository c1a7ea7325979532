//! numpy arrays in and out: float32 or float64 in any strides, borrowed when contiguous,
//! converted (once, by numpy) when they are lists or integers.

use std::borrow::Cow;

use numpy::{Element, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt};

/// Arrays this small are copied rather than borrowed.
const SMALL: usize = 64;

/// An input array of floats, as numpy gave it.
pub enum Floats<'py> {
    F64(PyReadonlyArrayDyn<'py, f64>),
    F32(PyReadonlyArrayDyn<'py, f32>),
    /// A short list or tuple of numbers (or of such lists), read without numpy: a call on
    /// one point or one quaternion must not pay for `numpy.asarray`.
    Short(Vec<f64>, Vec<usize>),
}

/// A Python float or int (not a bool) as `f64`; `None` for anything else.
fn number(x: &Bound<'_, PyAny>) -> Option<f64> {
    let plain = x.is_instance_of::<PyFloat>()
        || (x.is_instance_of::<PyInt>() && !x.is_instance_of::<pyo3::types::PyBool>());
    if plain { x.extract::<f64>().ok() } else { None }
}

/// The numbers of a flat list or tuple of at most 16 Python floats or ints, or of a list of
/// such lists of equal length (up to 16 of them); `None` for anything else.
fn short_sequence(obj: &Bound<'_, PyAny>) -> Option<(Vec<f64>, Vec<usize>)> {
    fn items<'py>(obj: &Bound<'py, PyAny>) -> Option<Vec<Bound<'py, PyAny>>> {
        if let Ok(t) = obj.cast::<pyo3::types::PyTuple>() {
            (t.len() <= 16).then(|| t.iter().collect())
        } else if let Ok(l) = obj.cast::<pyo3::types::PyList>() {
            (l.len() <= 16).then(|| l.iter().collect())
        } else {
            None
        }
    }
    let outer = items(obj)?;
    if let Some(flat) = outer.iter().map(number).collect::<Option<Vec<f64>>>() {
        let n = flat.len();
        return Some((flat, vec![n]));
    }
    let mut data = Vec::new();
    let mut width = None;
    for row in &outer {
        let row = items(row)?;
        if *width.get_or_insert(row.len()) != row.len() {
            return None;
        }
        for x in &row {
            data.push(number(x)?);
        }
    }
    Some((data, vec![outer.len(), width.unwrap_or(0)]))
}

/// `obj` as one float64 vector when it is one plainly: a float64 array of shape (3,) or a
/// list or tuple of three Python floats or ints; `None` for anything else (which
/// [`Floats::new`] then reads, or refuses).
pub fn one_vector(obj: &Bound<'_, PyAny>) -> Option<[f64; 3]> {
    if let Ok(a) = obj.cast::<numpy::PyArray1<f64>>() {
        // SAFETY: the GIL is held and the three are copied at once (as in `Floats::new`).
        return match unsafe { a.as_slice() } {
            Ok(&[x, y, z]) => Some([x, y, z]),
            _ => None,
        };
    }
    let item = |x: Bound<'_, PyAny>| number(&x);
    if let Ok(t) = obj.cast::<pyo3::types::PyTuple>() {
        return if t.len() == 3 {
            Some([item(t.get_item(0).ok()?)?, item(t.get_item(1).ok()?)?, item(t.get_item(2).ok()?)?])
        } else {
            None
        };
    }
    if let Ok(l) = obj.cast::<pyo3::types::PyList>() {
        return if l.len() == 3 {
            Some([item(l.get_item(0).ok()?)?, item(l.get_item(1).ok()?)?, item(l.get_item(2).ok()?)?])
        } else {
            None
        };
    }
    None
}

impl<'py> Floats<'py> {
    /// `obj` as an array of floats: float32 and float64 arrays as they are, anything else
    /// (lists, tuples, integers, other dtypes) through `numpy.asarray(obj, float64)`.
    pub fn new(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
            if a.len() <= SMALL {
                // SAFETY: the GIL is held and the elements are copied at once, so nothing
                // can write the array while it is read (numpy's borrow registry, which costs
                // more than the copy, is for borrows that outlive the GIL).
                // `as_slice` takes Fortran order too: only a C-ordered array is its slice.
                let data = match unsafe { a.as_slice() } {
                    Ok(s) if a.is_c_contiguous() => s.to_vec(),
                    _ => unsafe { a.as_array() }.iter().copied().collect(),
                };
                return Ok(Floats::Short(data, a.shape().to_vec()));
            }
            return Ok(Floats::F64(a.readonly()));
        }
        if let Ok(a) = obj.cast::<PyArrayDyn<f32>>() {
            return Ok(Floats::F32(a.readonly()));
        }
        if let Some((data, shape)) = short_sequence(obj) {
            return Ok(Floats::Short(data, shape));
        }
        let py = obj.py();
        let np = py.import("numpy")?;
        let asarray = np.getattr("asarray")?;
        let not_numbers =
            |e: PyErr| PyValueError::new_err(format!("`{name}` must be an array of numbers: {e}"));
        // Read once as numpy reads it, then cast: complex numbers would lose their imaginary
        // parts to the cast (numpy only warns).
        let array = asarray.call1((obj,)).map_err(not_numbers)?;
        let kind: String = array.getattr("dtype")?.getattr("kind")?.extract()?;
        if kind == "c" {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "`{name}` must hold real numbers, got complex ones"
            )));
        }
        let converted = asarray.call1((array, np.getattr("float64")?)).map_err(not_numbers)?;
        match converted.cast_into::<PyArrayDyn<f64>>() {
            Ok(a) => Ok(Floats::F64(a.readonly())),
            Err(_) => Err(PyValueError::new_err(format!("`{name}` must be an array of numbers"))),
        }
    }

    pub fn shape(&self) -> &[usize] {
        match self {
            Floats::F64(a) => a.shape(),
            Floats::F32(a) => a.shape(),
            Floats::Short(_, shape) => shape,
        }
    }

    pub fn is_f32(&self) -> bool {
        matches!(self, Floats::F32(_))
    }

    /// The elements in C order as `f64`, borrowed when they already are.
    pub fn f64s(&self) -> Cow<'_, [f64]> {
        match self {
            Floats::F64(a) => c_order(a),
            Floats::F32(a) => Cow::Owned(a.as_array().iter().map(|&x| f64::from(x)).collect()),
            Floats::Short(data, _) => Cow::Borrowed(data),
        }
    }

    /// The elements as [`f64s`](Self::f64s), refused with `NonFiniteError` if any is
    /// infinite or NaN.
    pub fn finite_f64s(&self, name: &str) -> PyResult<Cow<'_, [f64]>> {
        let data = self.f64s();
        if data.iter().all(|x| x.is_finite()) {
            Ok(data)
        } else {
            Err(crate::errors::NonFiniteError::new_err(format!("Found non-finite values in `{name}`.")))
        }
    }

    /// The elements in C order as `f32`, rounded when they are `f64`.
    pub fn f32s(&self) -> Cow<'_, [f32]> {
        match self {
            Floats::F32(a) => c_order(a),
            Floats::F64(a) => Cow::Owned(a.as_array().iter().map(|&x| x as f32).collect()),
            Floats::Short(data, _) => Cow::Owned(data.iter().map(|&x| x as f32).collect()),
        }
    }
}

fn c_order<'a, T: Element + Copy>(a: &'a PyReadonlyArrayDyn<'_, T>) -> Cow<'a, [T]> {
    // numpy's `as_slice` gives a Fortran-ordered array's memory as well, in the wrong order
    // for us: only a C-ordered one is borrowed.
    if a.is_c_contiguous()
        && let Ok(s) = a.as_slice()
    {
        return Cow::Borrowed(s);
    }
    let view = a.as_array();
    let Some(last) = view.ndim().checked_sub(1) else { return Cow::Owned(view.iter().copied().collect()) };
    // Rows that are contiguous (a reversed or sliced batch of vectors) are copied whole: the
    // element-by-element walk costs 20 ns a vector.
    let mut out = Vec::with_capacity(view.len());
    for row in view.lanes(numpy::ndarray::Axis(last)) {
        match row.as_slice() {
            Some(s) => out.extend_from_slice(s),
            None => out.extend(row.iter().copied()),
        }
    }
    Cow::Owned(out)
}

/// Row-major `N × N` matrices, one after another in `data`, as arrays of rows.
pub fn matrices<const N: usize>(data: &[f64]) -> &[[[f64; N]; N]] {
    data.as_chunks::<N>().0.as_chunks::<N>().0
}

/// Checks that `shape` ends in `tail` (for instance `[3]` for vectors, `[3, 3]` for
/// matrices) and returns the batch shape before it.
pub fn batch_shape<'a>(shape: &'a [usize], tail: &[usize], name: &str) -> PyResult<&'a [usize]> {
    if shape.len() >= tail.len() && shape[shape.len() - tail.len()..] == *tail {
        Ok(&shape[..shape.len() - tail.len()])
    } else {
        let want = tail.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ");
        Err(PyValueError::new_err(format!(
            "Expected `{name}` to have shape {} or (..., {want}), got {}",
            shape_text(tail),
            shape_text(shape)
        )))
    }
}

/// The batch shape of a constructor's ``num`` or ``shape`` (an int or a tuple of ints), as
/// scipy takes them: neither gives a single element (shape ``()``), ``num`` gives ``(num,)``.
/// `conjunction` is the word scipy's message uses ("or" for `Rotation`, "and" for
/// `RigidTransform`).
pub fn num_or_shape(
    num: Option<usize>,
    shape: Option<&Bound<'_, PyAny>>,
    conjunction: &str,
) -> PyResult<Vec<usize>> {
    let bad = || PyValueError::new_err("`shape` must be an int or a tuple of ints");
    match (num, shape) {
        (Some(_), Some(_)) => {
            Err(PyValueError::new_err(format!("Only one of `num` {conjunction} `shape` can be specified.")))
        }
        (Some(n), None) => Ok(vec![n]),
        (None, None) => Ok(Vec::new()),
        (None, Some(s)) => match s.extract::<usize>() {
            Ok(n) => Ok(vec![n]),
            Err(_) => s.extract::<Vec<usize>>().map_err(|_| bad()),
        },
    }
}

/// The exponent of `x ** n` (a number, or an array of one element with no dimension), as
/// scipy takes it; `pow`'s modulus is refused.
pub fn exponent(n: &Bound<'_, PyAny>, modulus: Option<&Bound<'_, PyAny>>, what: &str) -> PyResult<f64> {
    if modulus.is_some_and(|m| !m.is_none()) {
        return Err(pyo3::exceptions::PyNotImplementedError::new_err(format!(
            "modulus not supported for {what}"
        )));
    }
    if n.cast::<numpy::PyUntypedArray>().is_ok_and(|a| a.ndim() > 0) {
        return Err(PyValueError::new_err("Array exponent must be a scalar"));
    }
    let n = scalar(n, "n")?;
    if !n.is_finite() {
        return Err(crate::errors::NonFiniteError::new_err("the exponent is not finite"));
    }
    Ok(n)
}

/// The shape of batches joined along their first axis (a single element counts as one):
/// every batch's axes after the first must be the same.
pub fn concatenated_shape<'a>(
    shapes: impl Iterator<Item = &'a [usize]> + Clone,
    what: &str,
) -> PyResult<Vec<usize>> {
    let rest = |s: &'a [usize]| if s.len() > 1 { &s[1..] } else { &[][..] };
    let tail = shapes.clone().map(rest).find(|t| !t.is_empty()).unwrap_or_default();
    if shapes.clone().any(|s| rest(s) != tail) {
        return Err(PyValueError::new_err(format!(
            "all {what} must have the same shape after the first axis"
        )));
    }
    let mut shape = vec![shapes.map(|s| s.first().copied().unwrap_or(1)).sum()];
    shape.extend_from_slice(tail);
    Ok(shape)
}

/// One object of the class `T`, or an iterable of them, as a list (`concatenate`'s argument);
/// anything else in it is a `TypeError` naming the class (`what`).
pub fn instances<'py, T: pyo3::PyClass>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Vec<Bound<'py, T>>> {
    if let Ok(one) = obj.cast::<T>() {
        return Ok(vec![one.clone()]);
    }
    obj.try_iter()?
        .map(|item| {
            item?.cast_into::<T>().map_err(|_| {
                pyo3::exceptions::PyTypeError::new_err(format!("input must contain {what} objects only"))
            })
        })
        .collect()
}

/// A shape as Python prints a tuple.
pub fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!("({})", shape.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ")),
    }
}

/// A new numpy array of `shape` holding `data` (C order), without copying it.
pub fn to_numpy<'py, T: Element>(
    py: Python<'py>,
    data: Vec<T>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    if let [n] = shape
        && *n == data.len()
        && data.len() <= SMALL
    {
        // Small results are copied into a fresh array: cheaper than handing numpy the
        // vector (which takes a container object).
        return Ok(numpy::PyArray1::from_slice(py, &data).into_any());
    }
    let array = numpy::ndarray::Array::from_shape_vec(numpy::ndarray::IxDyn(shape), data)
        .map_err(|e| PyValueError::new_err(format!("internal shape error: {e}")))?;
    Ok(PyArrayDyn::from_owned_array(py, array).into_any())
}

/// `data` (computed in `f64`) as a numpy array of `shape`, in float32 when `f32` is set.
pub fn to_numpy_as<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    shape: &[usize],
    f32: bool,
) -> PyResult<Bound<'py, PyAny>> {
    if f32 { to_numpy(py, crate::batch::map(&data, |x| x as f32), shape) } else { to_numpy(py, data, shape) }
}

/// A Python float or int (never a bool or an array) as `f64`.
pub fn scalar(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    if obj.is_instance_of::<PyFloat>() || obj.is_instance_of::<PyInt>() {
        return obj.extract::<f64>();
    }
    let floats = Floats::new(obj, name)?;
    if floats.shape().iter().product::<usize>() == 1 && floats.shape().len() <= 1 {
        Ok(floats.f64s()[0])
    } else {
        Err(PyValueError::new_err(format!(
            "Expected `{name}` to be a number, got an array of shape {}",
            shape_text(floats.shape())
        )))
    }
}

/// The output shape of numpy's broadcasting of two batch shapes.
pub fn broadcast_shapes(a: &[usize], b: &[usize], what: &str) -> PyResult<Vec<usize>> {
    let n = a.len().max(b.len());
    let mut out = vec![0; n];
    for i in 0..n {
        let da = if i + a.len() >= n { a[i + a.len() - n] } else { 1 };
        let db = if i + b.len() >= n { b[i + b.len() - n] } else { 1 };
        out[i] = match (da, db) {
            (x, y) if x == y => x,
            (1, y) => y,
            (x, 1) => x,
            _ => {
                return Err(PyValueError::new_err(format!(
                    "Cannot broadcast {what} (operands could not be broadcast together). Expected broadcastable shapes in both {what}, got {} and {}.",
                    shape_text(a),
                    shape_text(b)
                )));
            }
        };
    }
    Ok(out)
}

/// For each element of the broadcast shape `out` (C order), the index into an operand of
/// shape `a`. The common cases (same shape, one element) take no table.
pub enum Index {
    Same,
    One,
    Table(Vec<usize>),
}

impl Index {
    pub fn new(a: &[usize], out: &[usize]) -> Index {
        let count: usize = a.iter().product();
        let total: usize = out.iter().product();
        // `a` broadcasts to `out`: with as many elements it can differ only by leading ones.
        if count == total {
            return Index::Same;
        }
        if count == 1 {
            return Index::One;
        }
        // Strides of `a` aligned to `out`'s axes, zero where `a` is broadcast.
        let offset = out.len() - a.len();
        let mut strides = vec![0; out.len()];
        let mut s = 1;
        for i in (0..a.len()).rev() {
            if a[i] != 1 {
                strides[i + offset] = s;
            }
            s *= a[i];
        }
        let mut table = Vec::with_capacity(total);
        let mut counter = vec![0; out.len()];
        let mut idx = 0;
        for _ in 0..total {
            table.push(idx);
            for ax in (0..out.len()).rev() {
                counter[ax] += 1;
                idx += strides[ax];
                if counter[ax] < out[ax] {
                    break;
                }
                idx -= strides[ax] * counter[ax];
                counter[ax] = 0;
            }
        }
        Index::Table(table)
    }

    #[inline]
    pub fn at(&self, k: usize) -> usize {
        match self {
            Index::Same => k,
            Index::One => 0,
            Index::Table(t) => t[k],
        }
    }
}
