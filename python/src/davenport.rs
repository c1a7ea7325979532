//! Davenport angles: rotations about up to three arbitrary axes, each orthogonal to the next
//! (scipy's `from_davenport` and `as_davenport`). Euler angles are the case of basis axes.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{Floats, Index, broadcast_shapes, shape_text};
use crate::qmath::{self, Q, V, cross, dot};
use crate::rotation::Rotation;

/// `"e"`/`"extrinsic"` → true, `"i"`/`"intrinsic"` → false.
pub fn extrinsic(order: &str) -> PyResult<bool> {
    match order {
        "e" | "extrinsic" => Ok(true),
        "i" | "intrinsic" => Ok(false),
        _ => Err(PyValueError::new_err(format!(
            "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/'intrinsic' for intrinsic sequences, got {order}"
        ))),
    }
}

/// Batches of `k` axes (shape (3,) for one, (..., k, 3)), each scaled to unit length and
/// checked orthogonal to the next: the batch shape, `k`, and the axes.
fn axes(obj: &Bound<'_, PyAny>, want: Option<usize>) -> PyResult<(Vec<usize>, usize, Vec<V>)> {
    let f = Floats::new(obj, "axes")?;
    let shape = f.shape();
    if shape.last() != Some(&3) {
        return Err(PyValueError::new_err("Axes must be vectors of length 3."));
    }
    let (batch, k) = if shape.len() == 1 {
        (Vec::new(), 1)
    } else {
        (shape[..shape.len() - 2].to_vec(), shape[shape.len() - 2])
    };
    match want {
        Some(w) if k != w => {
            return Err(PyValueError::new_err(format!("Expected {w} axes, got {}.", shape_text(shape))));
        }
        None if !(1..=3).contains(&k) => {
            return Err(PyValueError::new_err(format!("Expected up to 3 axes, got {k}")));
        }
        _ => {}
    }
    let data = f.finite_f64s("axes")?;
    let mut out = Vec::with_capacity(data.len() / 3);
    for a in data.as_chunks::<3>().0 {
        // Scaled first, so that no length under- or overflows.
        let m = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if m == 0.0 {
            return Err(crate::errors::DegenerateError::new_err("Axes must not be zero."));
        }
        let s = a.map(|x| x / m);
        let n = dot(s, s).sqrt();
        out.push(s.map(|x| x / n));
    }
    for set in out.chunks(k) {
        if set.windows(2).any(|p| dot(p[0], p[1]).abs() > 1e-7) {
            return Err(PyValueError::new_err("Consecutive axes must be orthogonal."));
        }
    }
    Ok((batch, k, out))
}

/// `from_davenport(axes, order, angles, degrees)`: the rotations (float32 like the angles).
pub fn from_davenport(
    axes_obj: &Bound<'_, PyAny>,
    order: &str,
    angles: &Bound<'_, PyAny>,
    degrees: bool,
) -> PyResult<Rotation> {
    let extrinsic = extrinsic(order)?;
    let (ab, k, axes) = axes(axes_obj, None)?;
    let f = Floats::new(angles, "angles")?;
    // A number is one angle (as numpy's atleast_1d makes it).
    let full: Vec<usize> = if f.shape().is_empty() { vec![1] } else { f.shape().to_vec() };
    if full.last() != Some(&k) {
        return Err(PyValueError::new_err(format!(
            "Expected `angles` to match number of axes, got {} angles and {k} axes.",
            shape_text(f.shape())
        )));
    }
    let angle_batch = &full[..full.len() - 1];
    let shape = broadcast_shapes(&ab, angle_batch, "axes and angles")?;
    let data = f.finite_f64s("angles")?;
    let (ia, iv) = (Index::new(&ab, &shape), Index::new(angle_batch, &shape));
    let total: usize = shape.iter().product();
    let q = (0..total)
        .map(|e| {
            let (set, theta) = (&axes[k * ia.at(e)..][..k], &data[k * iv.at(e)..][..k]);
            let mut q = qmath::IDENTITY;
            for (n, &t) in set.iter().zip(theta) {
                let t = if degrees { t.to_radians() } else { t };
                let e = qmath::from_rotvec(n.map(|x| x * t));
                q = if extrinsic { qmath::compose(e, q) } else { qmath::compose(q, e) };
            }
            qmath::normalize(q).unwrap_or(qmath::IDENTITY)
        })
        .collect();
    Ok(Rotation { q, shape, f32: f.is_f32() })
}

/// `as_davenport(axes, order, degrees)`: the angles of each rotation `q` (a batch of
/// `shape`) about three axes, scipy's ranges and gimbal-lock rule; with the shape of the
/// result and whether any was in gimbal lock.
pub fn as_davenport(
    q: &[Q],
    shape: &[usize],
    axes_obj: &Bound<'_, PyAny>,
    order: &str,
    degrees: bool,
) -> PyResult<(Vec<f64>, Vec<usize>, bool)> {
    let extrinsic = extrinsic(order)?;
    let (ab, _, axes) = axes(axes_obj, Some(3))?;
    let out_shape = broadcast_shapes(&ab, shape, "axes and rotations")?;
    let (ia, iq) = (Index::new(&ab, &out_shape), Index::new(shape, &out_shape));
    let total: usize = out_shape.iter().product();
    let mut locked_any = false;
    let mut out = Vec::with_capacity(3 * total);
    for e in 0..total {
        let set = &axes[3 * ia.at(e)..][..3];
        let (angles, locked) = angles(q[iq.at(e)], [set[0], set[1], set[2]], extrinsic);
        locked_any |= locked;
        out.extend(angles.map(|a| if degrees { a.to_degrees() } else { a }));
    }
    let mut full = out_shape;
    full.push(3);
    Ok((out, full, locked_any))
}

/// The Davenport angles of `q` about `n` (unit, each orthogonal to the next) by the general
/// form of Bernardes and Viollet's method (scipy's): the rotation turned by the angle λ
/// between the first and third axes about the second, then read as Euler angles are.
fn angles(q: Q, n: [V; 3], extrinsic: bool) -> ([f64; 3], bool) {
    // The method reads extrinsic angles; intrinsic ones are the axes and angles reversed.
    let [n1, mut n2, n3] = if extrinsic { n } else { [n[2], n[1], n[0]] };
    let mut n12 = cross(n1, n2);
    let mut lambda = dot(n3, n12).atan2(dot(n3, n1));
    // λ in [0, π]: the other solution's middle angle changes sign (scipy's choice).
    let flipped = lambda < 0.0;
    if flipped {
        n2 = n2.map(|x| -x);
        n12 = n12.map(|x| -x);
        lambda = -lambda;
    }
    let (s, c) = (lambda / 2.0).sin_cos();
    let turn = [s * n2[0], s * n2[1], s * n2[2], c];
    let t = qmath::compose(turn, q);
    let v = [t[0], t[1], t[2]];
    let (a, b, c, d) = (t[3], dot(v, n1), dot(v, n2), dot(v, n12));
    let (mut out, locked) = qmath::angles_of_halves(a, b, c, d, extrinsic);
    out[1] -= lambda;
    let mut out = out.map(qmath::wrap);
    if flipped {
        out[1] = -out[1];
    }
    (out, locked)
}
