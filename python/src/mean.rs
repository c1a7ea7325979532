//! `Rotation.mean`: Markley's mean of all the rotations, or along some axes of the batch,
//! with weights broadcast to the batch (scipy's `mean(weights, axis)`).

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{Floats, Index, broadcast_shapes, shape_text};
use crate::qmath::{self, Q, V};
use crate::rigid::Rigid;

/// The axes of a batch of `shape` that `axis` names (None: all of them), positive, sorted
/// and without repeats.
fn reduced_axes(axis: Option<&Bound<'_, PyAny>>, shape: &[usize]) -> PyResult<Vec<usize>> {
    let d = shape.len() as isize;
    let given: Vec<isize> = match axis {
        None => return Ok((0..shape.len()).collect()),
        Some(a) if a.is_none() => return Ok((0..shape.len()).collect()),
        Some(a) => match a.extract::<isize>() {
            Ok(i) => vec![i],
            Err(_) => a
                .cast::<PyTuple>()
                .ok()
                .and_then(|t| t.extract::<Vec<isize>>().ok())
                .ok_or_else(|| PyValueError::new_err("`axis` must be None, int, or tuple of ints."))?,
        },
    };
    if given.iter().any(|&i| i < -d || i >= d) {
        let text = match given.as_slice() {
            [i] => format!("({i},)"),
            _ => format!("({})", given.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(", ")),
        };
        return Err(PyValueError::new_err(format!(
            "axis {text} is out of bounds for rotation with shape {}.",
            shape_text(shape)
        )));
    }
    let mut axes: Vec<usize> = given.iter().map(|&i| i.rem_euclid(d) as usize).collect();
    axes.sort_unstable();
    axes.dedup();
    Ok(axes)
}

/// The weights broadcast to the batch `shape`, scaled to at most 1 (the mean does not change
/// with their scale, and scaled so their sums cannot overflow); `None` without weights.
fn weights(w: Option<&Bound<'_, PyAny>>, shape: &[usize]) -> PyResult<Option<Vec<f64>>> {
    let Some(w) = w.filter(|w| !w.is_none()) else {
        return Ok(None);
    };
    let f = Floats::new(w, "weights")?;
    if broadcast_shapes(f.shape(), shape, "weights").ok().as_deref() != Some(shape) {
        return Err(PyValueError::new_err(format!(
            "Expected `weights` to be broadcastable to rotation shape, got shape {} for {} rotations.",
            shape_text(f.shape()),
            shape_text(shape)
        )));
    }
    let data = f.f64s();
    if data.iter().any(|&x| !x.is_finite() || x < 0.0) {
        return Err(PyValueError::new_err("`weights` must be non-negative and finite."));
    }
    let top = data.iter().fold(0.0f64, |a, &x| a.max(x));
    let scale = if top > 0.0 { 1.0 / top } else { 1.0 };
    let index = Index::new(f.shape(), shape);
    let total: usize = shape.iter().product();
    Ok(Some((0..total).map(|k| data[index.at(k)] * scale).collect()))
}

/// Where each element of a batch goes when the means are taken along some axes: the shape
/// left, each element's place in it, and each element's weight.
struct Groups {
    shape: Vec<usize>,
    place: Vec<usize>,
    weight: Vec<f64>,
}

impl Groups {
    fn new(
        shape: &[usize],
        w: Option<&Bound<'_, PyAny>>,
        axis: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Groups> {
        if shape.is_empty() {
            // One element: the mean of a batch of one (its weight checked), with no axis.
            if axis.is_some_and(|a| !a.is_none()) {
                return Err(PyValueError::new_err("A single rotation has no axis to take the mean along."));
            }
            let g = Groups::new(&[1], w, None)?;
            return Ok(Groups { shape: Vec::new(), ..g });
        }
        let axes = reduced_axes(axis, shape)?;
        let total: usize = shape.iter().product();
        let weight = weights(w, shape)?.unwrap_or_else(|| vec![1.0; total]);
        let kept: Vec<usize> = (0..shape.len()).filter(|i| !axes.contains(i)).collect();
        // An element's place: its coordinates along the kept axes, in C order.
        let mut strides = vec![0usize; shape.len()];
        let mut s = 1;
        for &i in kept.iter().rev() {
            strides[i] = s;
            s *= shape[i];
        }
        let mut place = Vec::with_capacity(total);
        let mut coords = vec![0usize; shape.len()];
        for _ in 0..total {
            place.push(coords.iter().zip(&strides).map(|(c, s)| c * s).sum());
            for i in (0..shape.len()).rev() {
                coords[i] += 1;
                if coords[i] < shape[i] {
                    break;
                }
                coords[i] = 0;
            }
        }
        Ok(Groups { shape: kept.iter().map(|&i| shape[i]).collect(), place, weight })
    }

    fn outputs(&self) -> usize {
        self.shape.iter().product()
    }
}

fn undefined() -> PyErr {
    PyValueError::new_err("`weights` are all zero, or no rotations: the mean is undefined.")
}

/// The mean of the rotations `q` (a batch of `shape`) along `axis`: a batch of the shape
/// that is left, one rotation when no axis is left.
pub fn mean(
    q: &[Q],
    shape: &[usize],
    w: Option<&Bound<'_, PyAny>>,
    axis: Option<&Bound<'_, PyAny>>,
) -> PyResult<(Vec<Q>, Vec<usize>)> {
    if q.is_empty() {
        return Err(PyValueError::new_err("Mean of an empty rotation set is undefined."));
    }
    let g = Groups::new(shape, w, axis)?;
    Ok((rotation_means(q, &g)?, g.shape))
}

/// The means of rigid motions (rotation, translation) along `axis`, as [`mean`] takes them:
/// the rotations' means and the translations' weighted means, the groups found once.
pub fn mean_rigid(
    parts: &[Rigid],
    shape: &[usize],
    w: Option<&Bound<'_, PyAny>>,
    axis: Option<&Bound<'_, PyAny>>,
) -> PyResult<(Vec<Rigid>, Vec<usize>)> {
    if parts.is_empty() {
        return Err(PyValueError::new_err("Mean of an empty rotation set is undefined."));
    }
    let g = Groups::new(shape, w, axis)?;
    let q: Vec<Q> = parts.iter().map(|p| p.0).collect();
    let v: Vec<V> = parts.iter().map(|p| p.1).collect();
    let means = rotation_means(&q, &g)?.into_iter().zip(vector_means(&v, &g)?).collect();
    Ok((means, g.shape))
}

/// Markley's mean of each group's rotations.
fn rotation_means(q: &[Q], g: &Groups) -> PyResult<Vec<Q>> {
    let mut sums = vec![[[0.0f64; 4]; 4]; g.outputs()];
    for (k, q) in q.iter().enumerate() {
        let (o, wk) = (g.place[k], g.weight[k]);
        for a in 0..4 {
            for b in 0..4 {
                sums[o][a][b] += wk * q[a] * q[b];
            }
        }
    }
    sums.into_iter()
        .map(|k| {
            // The trace is the weights' sum (the quaternions are unit): zero when all are, or
            // when an axis taken has no rotations.
            if k[0][0] + k[1][1] + k[2][2] + k[3][3] == 0.0 {
                return Err(undefined());
            }
            let (q, _) = qmath::top_eigenvector(k);
            qmath::normalize(q).ok_or_else(undefined)
        })
        .collect()
}

/// The weighted mean of each group's vectors.
fn vector_means(v: &[V], g: &Groups) -> PyResult<Vec<V>> {
    let sums = |scale: f64| {
        let mut sums = vec![([0.0f64; 3], 0.0f64); g.outputs()];
        for (k, v) in v.iter().enumerate() {
            let (s, total) = &mut sums[g.place[k]];
            for c in 0..3 {
                s[c] += g.weight[k] * (scale * v[c]);
            }
            *total += g.weight[k];
        }
        sums
    };
    let plain = sums(1.0);
    // A sum of vectors near the largest float may overflow, their mean cannot: those sums
    // again with every vector scaled by 2⁻⁶⁴ (exact), for the components that overflowed.
    let scaled =
        if plain.iter().all(|(s, _)| s.iter().all(|x| x.is_finite())) { None } else { Some(sums(TINY)) };
    plain
        .into_iter()
        .enumerate()
        .map(|(o, (s, total))| {
            if total <= 0.0 {
                return Err(undefined());
            }
            Ok(std::array::from_fn(|c| match &scaled {
                Some(scaled) if !s[c].is_finite() => scaled[o].0[c] / total / TINY,
                _ => s[c] / total,
            }))
        })
        .collect()
}

/// 2⁻⁶⁴.
const TINY: f64 = 1.0 / 18446744073709551616.0;
