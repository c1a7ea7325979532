//! `Rotation.align_vectors`: Wahba's problem by Davenport's q-method (the same solution as
//! scipy's Kabsch SVD), and scipy's exact alignment of a primary pair when a weight is
//! infinite or there is one pair.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyTuple};

use crate::arrays::{Floats, shape_text, to_numpy};
use crate::qmath::{self, Q};
use crate::rotation::Rotation;

type V = [f64; 3];

fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V, b: V) -> V {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn norm(a: V) -> f64 {
    dot(a, a).sqrt()
}

fn rotate(q: Q, v: V) -> V {
    qmath::dq(q).rotate_vector(frames3d::DVec3::new(v[0], v[1], v[2])).to_array()
}

/// Vectors of shape (3,) or (N, 3).
fn vectors(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<V>, Vec<usize>)> {
    let f = Floats::new(obj, name)?;
    let shape = f.shape().to_vec();
    if !(shape == [3] || shape.len() == 2 && shape[1] == 3) {
        return Err(PyValueError::new_err(format!(
            "Expected input `{name}` to have shape (3,) or (N, 3), got {}",
            shape_text(&shape)
        )));
    }
    let data = f.finite_f64s(name)?;
    Ok((data.as_chunks::<3>().0.to_vec(), shape))
}

pub fn align_vectors<'py>(
    py: Python<'py>,
    a: &Bound<'py, PyAny>,
    b: &Bound<'py, PyAny>,
    weights: Option<&Bound<'py, PyAny>>,
    return_sensitivity: bool,
) -> PyResult<Bound<'py, PyTuple>> {
    let (a, sa) = vectors(a, "a")?;
    let (b, sb) = vectors(b, "b")?;
    if sa != sb {
        return Err(PyValueError::new_err(format!(
            "Expected inputs `a` and `b` to have same shapes, got {} and {} respectively.",
            shape_text(&sa),
            shape_text(&sb)
        )));
    }
    let n = a.len();
    let w: Vec<f64> = match weights {
        Some(w) if !w.is_none() => {
            let f = Floats::new(w, "weights")?;
            if f.shape().len() != 1 {
                return Err(PyValueError::new_err(format!(
                    "Expected `weights` to be 1 dimensional, got shape {}.",
                    shape_text(f.shape())
                )));
            }
            let w = f.f64s().into_owned();
            if n > 1 && w.len() != n {
                return Err(PyValueError::new_err(format!(
                    "Expected `weights` to have number of values equal to number of input vectors, got {} values and {n} vectors.",
                    w.len()
                )));
            }
            if w.iter().any(|&x| x.is_nan() || x < 0.0) {
                return Err(PyValueError::new_err("`weights` may not contain negative values"));
            }
            w
        }
        _ => vec![1.0; n],
    };
    let infinite: Vec<usize> =
        if n == 1 { vec![0] } else { (0..n).filter(|&i| w[i] == f64::INFINITY).collect() };
    if infinite.len() > 1 {
        return Err(PyValueError::new_err("Only one infinite weight is allowed"));
    }
    let (q, rssd, sensitivity) = if let Some(&p) = infinite.first() {
        if return_sensitivity {
            return Err(PyValueError::new_err(
                "Cannot return sensitivity matrix with an infinite weight or one vector pair",
            ));
        }
        let (q, rssd) = primary(&a, &b, &w, p)?;
        (q, rssd, None)
    } else {
        let (q, rssd, s) = wahba(&a, &b, &w);
        (q, rssd, Some(s))
    };
    let r = Rotation::one(q).into_pyobject(py)?.into_any();
    let rssd = PyFloat::new(py, rssd).into_any();
    if return_sensitivity {
        let s = sensitivity.unwrap_or([[f64::NAN; 3]; 3]);
        let s = to_numpy(py, s.into_iter().flatten().collect(), &[3, 3])?;
        PyTuple::new(py, [r, rssd, s])
    } else {
        PyTuple::new(py, [r, rssd])
    }
}

/// The least-squares rotation, the root of the residual, and scipy's sensitivity matrix
/// `mean(w) / ζ · (κ I + B Bᵀ)` from the singular values of `B = Σ wᵢ aᵢ bᵢᵀ`.
fn wahba(a: &[V], b: &[V], w: &[f64]) -> (Q, f64, [[f64; 3]; 3]) {
    let mut m = [[0.0; 3]; 3];
    let mut total = 0.0;
    for ((ai, bi), &wi) in a.iter().zip(b).zip(w) {
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] += wi * ai[r] * bi[c];
            }
        }
        total += wi * (dot(*ai, *ai) + dot(*bi, *bi));
    }
    let (q, gain) = qmath::nearest_rotation(m);
    let rssd = (total - 2.0 * gain).max(0.0).sqrt();
    // Singular values: square roots of the eigenvalues of BᵀB, the last negative when
    // det B < 0 (the reflection Kabsch corrects).
    let mut btb = [[0.0; 4]; 4];
    for r in 0..3 {
        for c in 0..3 {
            btb[r][c] = (0..3).map(|k| m[k][r] * m[k][c]).sum();
        }
    }
    let mut s = eigenvalues3(btb).map(|x| x.max(0.0).sqrt());
    s.sort_by(|x, y| y.total_cmp(x));
    if frames3d::DMat3::from_rows(m).determinant() < 0.0 {
        s[2] = -s[2];
    }
    let zeta = (s[0] + s[1]) * (s[1] + s[2]) * (s[2] + s[0]);
    let kappa = s[0] * s[1] + s[1] * s[2] + s[2] * s[0];
    let mean_w = w.iter().sum::<f64>() / w.len() as f64;
    let mut sens = [[0.0; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            let bbt: f64 = (0..3).map(|k| m[r][k] * m[c][k]).sum();
            sens[r][c] = mean_w / zeta * (if r == c { kappa } else { 0.0 } + bbt);
        }
    }
    (q, rssd, sens)
}

/// The eigenvalues of a symmetric 3×3 matrix (held in the upper-left of a 4×4 whose last
/// row and column are zero).
fn eigenvalues3(m: [[f64; 4]; 4]) -> [f64; 3] {
    let (d, _) = qmath::jacobi(m);
    // The isolated zero of the 4th row stays at index 3.
    [d[0], d[1], d[2]]
}

/// The pair `p` aligned exactly (the shortest rotation taking `b[p]` to `a[p]`), then the
/// rotation about `a[p]` that best aligns the other pairs.
fn primary(a: &[V], b: &[V], w: &[f64], p: usize) -> PyResult<(Q, f64)> {
    let (na, nb) = (norm(a[p]), norm(b[p]));
    if na == 0.0 || nb == 0.0 {
        return Err(PyValueError::new_err("Cannot align zero length primary vectors"));
    }
    let ap = a[p].map(|x| x / na);
    let bp = b[p].map(|x| x / nb);
    let axis = cross(bp, ap);
    let angle = norm(axis).atan2(dot(ap, bp));
    let q_pri = if norm(axis) > 1e-300 && angle < std::f64::consts::PI - 1e-6 {
        let s = (angle / 2.0).sin() / norm(axis);
        [axis[0] * s, axis[1] * s, axis[2] * s, (angle / 2.0).cos()]
    } else if angle < 1.0 {
        qmath::IDENTITY
    } else {
        // Antiparallel (or nearly): half a turn about an axis perpendicular to `ap` and
        // `bp`, then the small remaining rotation.
        let i = (0..3).fold(0, |m, k| if bp[k].abs() < bp[m].abs() { k } else { m });
        let mut e = [0.0; 3];
        e[i] = 1.0;
        let perp = cross(bp, e);
        let perp = perp.map(|x| x / norm(perp));
        let flip = [perp[0], perp[1], perp[2], 0.0];
        let c = rotate(flip, bp);
        let axis = cross(c, ap);
        let angle = norm(axis).atan2(dot(ap, c));
        let fix = if norm(axis) > 0.0 {
            let s = (angle / 2.0).sin() / norm(axis);
            [axis[0] * s, axis[1] * s, axis[2] * s, (angle / 2.0).cos()]
        } else {
            qmath::IDENTITY
        };
        qmath::compose(fix, flip)
    };
    let (mut sin_sum, mut cos_sum) = (0.0, 0.0);
    for i in (0..a.len()).filter(|&i| i != p) {
        let c = rotate(q_pri, b[i]);
        sin_sum += w[i] * dot(cross(c, a[i]), ap);
        cos_sum += w[i] * (dot(c, a[i]) - dot(c, ap) * dot(a[i], ap));
    }
    let q = if a.len() == 1 {
        q_pri
    } else {
        let phi = sin_sum.atan2(cos_sum);
        qmath::compose(qmath::from_rotvec(ap.map(|x| x * phi)), q_pri)
    };
    let mut ssd = 0.0;
    for i in 0..a.len() {
        let wi = if i == p && (a.len() > 1 || w[p] == f64::INFINITY) { 0.0 } else { w[i] };
        let e = rotate(q, b[i]);
        ssd += wi * ((a[i][0] - e[0]).powi(2) + (a[i][1] - e[1]).powi(2) + (a[i][2] - e[2]).powi(2));
    }
    Ok((q, ssd.sqrt()))
}
