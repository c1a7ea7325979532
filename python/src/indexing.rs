//! numpy's indexing on a batch: which elements an index selects (`r[index]`) and the
//! assignment `r[index] = value` with numpy's broadcasting of the value to the selection.

use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyInt, PySlice, PyTuple};

use numpy::PyArrayMethods;

use crate::arrays::{Index, shape_text};

/// The flat positions (C order) that a numpy index (an int, a slice, an array of ints or
/// bools, a tuple of them) selects from an array of `shape`, and the shape of the selection:
/// numpy itself interprets the index, on an array of positions.
pub fn numpy_index(
    py: Python<'_>,
    shape: &[usize],
    index: &Bound<'_, PyAny>,
) -> PyResult<(Vec<usize>, Vec<usize>)> {
    // A slice or an int on one axis, without numpy.
    if let [len] = *shape {
        if let Ok(slice) = index.cast::<PySlice>() {
            let ind = slice.indices(len as isize)?;
            let picked = (0..ind.slicelength).map(|k| (ind.start + k as isize * ind.step) as usize).collect();
            return Ok((picked, vec![ind.slicelength]));
        }
        if index.is_instance_of::<PyInt>() && !index.is_instance_of::<PyBool>() {
            let i: i64 = index.extract()?;
            let at = if i < 0 { i + len as i64 } else { i };
            if !(0..len as i64).contains(&at) {
                return Err(PyIndexError::new_err(format!(
                    "index {i} is out of bounds for axis 0 with size {len}"
                )));
            }
            return Ok((vec![at as usize], Vec::new()));
        }
    }
    let np = py.import("numpy")?;
    let count: usize = shape.iter().product();
    let positions =
        np.getattr("arange")?.call1((count as i64,))?.call_method1("reshape", (PyTuple::new(py, shape)?,))?;
    let picked = positions.get_item(index).map_err(|e| {
        if e.is_instance_of::<PyIndexError>(py) { e } else { PyIndexError::new_err(e.to_string()) }
    })?;
    let picked = np.getattr("asarray")?.call1((picked, np.getattr("int64")?))?;
    let out_shape: Vec<usize> = picked.getattr("shape")?.extract()?;
    let flat = picked.call_method0("ravel")?;
    let flat = flat
        .cast::<numpy::PyArray1<i64>>()
        .map_err(|_| PyValueError::new_err("internal error: the index did not give integers"))?
        .readonly();
    Ok((flat.as_slice()?.iter().map(|&i| i as usize).collect(), out_shape))
}

/// `dst[index] = src` as numpy assigns, for a batch `dst` of `shape` and a value `src` of
/// `src_shape`: `src` is broadcast to the selection (leading axes of length 1 beyond its
/// rank dropped, then each axis equal or 1), and where a fancy index repeats a position the
/// last write stays. [`new`](Self::new) resolves the index (calling numpy) before the batch is
/// borrowed to be written, so a bad index or value changes nothing.
pub struct Assignment {
    picked: Vec<usize>,
    from: Index,
}

impl Assignment {
    pub fn new(
        py: Python<'_>,
        shape: &[usize],
        index: &Bound<'_, PyAny>,
        src_shape: &[usize],
    ) -> PyResult<Self> {
        let (picked, target) = numpy_index(py, shape, index)?;
        Ok(Assignment { from: assignment(src_shape, &target)?, picked })
    }

    pub fn write<T: Copy>(&self, dst: &mut [T], src: &[T]) {
        for (k, &at) in self.picked.iter().enumerate() {
            dst[at] = src[self.from.at(k)];
        }
    }
}

/// For each element of a selection of shape `target`, the element of a value of shape
/// `value` that numpy's assignment puts there.
fn assignment(value: &[usize], target: &[usize]) -> PyResult<Index> {
    let mut v = value;
    while v.len() > target.len() && v[0] == 1 {
        v = &v[1..];
    }
    let fits = v.len() <= target.len()
        && v.iter().zip(&target[target.len() - v.len()..]).all(|(&a, &b)| a == b || a == 1);
    if !fits {
        return Err(PyValueError::new_err(format!(
            "could not broadcast input array from shape {} into shape {}",
            shape_text(value),
            shape_text(target)
        )));
    }
    Ok(Index::new(v, target))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assignment_broadcasts_as_numpy() {
        let at = |v: &[usize], t: &[usize]| {
            let n: usize = t.iter().product();
            assignment(v, t).map(|i| (0..n).map(|k| i.at(k)).collect::<Vec<_>>()).ok()
        };
        assert_eq!(at(&[2], &[2]), Some(vec![0, 1]));
        assert_eq!(at(&[], &[3]), Some(vec![0, 0, 0]));
        assert_eq!(at(&[1, 1, 2], &[2]), Some(vec![0, 1]));
        assert_eq!(at(&[3], &[2, 3]), Some(vec![0, 1, 2, 0, 1, 2]));
        assert_eq!(at(&[2, 1], &[2, 3]), Some(vec![0, 0, 0, 1, 1, 1]));
        assert_eq!(at(&[3], &[]), None);
        assert_eq!(at(&[2], &[3]), None);
        assert_eq!(at(&[2, 2], &[2]), None);
    }
}
