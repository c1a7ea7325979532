//! `Rotation.align_vectors`: Wahba's problem by the singular value decomposition of
//! `B = Σ wᵢ aᵢ bᵢᵀ` (Kabsch, as scipy), and scipy's exact alignment of a primary pair when a
//! weight is infinite or there is one pair.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyTuple};

use crate::arrays::{Floats, shape_text, to_numpy};
use crate::batch;
use crate::qmath::{self, Q, V, cross, dot};
use crate::rotation::Rotation;

/// The length, right wherever it is representable (the library's rescaling where the square
/// under- or overflows).
fn norm(a: V) -> f64 {
    frames3d::DVec3::from_array(a).length()
}

/// `x · 2^k`, exact unless the result is subnormal (`2^k` itself may not be a float).
fn times_pow2(x: f64, k: i32) -> f64 {
    x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2)
}

/// The exponent that brings the largest of `x` near 1 where it is so large or so small that
/// products of three such numbers leave the range (0 otherwise, and for zeros).
fn extreme_exponent(x: impl Iterator<Item = f64>) -> i32 {
    let m = x.filter(|x| x.is_finite()).fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || (1e-100..=1e100).contains(&m) { 0 } else { m.log2().floor() as i32 }
}

/// `√(Σ wᵢ |aᵢ − R bᵢ|²)` over the pairs but `skip`, at every scale: the differences taken on
/// vectors brought near 1 by one power of two, the weights relative to the largest.
fn residual(a: &[V], b: &[V], w: &[f64], q: Q, skip: Option<usize>) -> f64 {
    let k = extreme_exponent(a.iter().chain(b).flatten().copied());
    let wmax = w.iter().enumerate().filter(|&(i, _)| Some(i) != skip).fold(0.0f64, |m, (_, &x)| m.max(x));
    if wmax == 0.0 {
        return 0.0;
    }
    let mut sum = 0.0;
    for i in (0..a.len()).filter(|&i| Some(i) != skip) {
        let e = rotate(q, b[i].map(|x| times_pow2(x, -k)));
        let d = [0, 1, 2].map(|c| times_pow2(a[i][c], -k) - e[c]);
        sum += w[i] / wmax * dot(d, d);
    }
    times_pow2(sum.sqrt() * wmax.sqrt(), k)
}

fn rotate(q: Q, v: V) -> V {
    qmath::dq(q).rotate_vector(frames3d::DVec3::new(v[0], v[1], v[2])).to_array()
}

/// Vectors of shape (3,) or (N, 3).
fn vectors(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<V>, Vec<usize>)> {
    let f = Floats::new(obj, name)?;
    let shape = f.shape().to_vec();
    if !(shape == [3] || shape.len() == 2 && shape[1] == 3) {
        // scipy's two messages: one input of the wrong shape, or a batch of them (no
        // broadcasting here).
        let whose =
            if shape.len() > 2 { "inputs `a` and `b`".to_string() } else { format!("input `{name}`") };
        return Err(PyValueError::new_err(format!(
            "Expected {whose} to have shape (3,) or (N, 3), got {} for `{name}`.",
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
    if !infinite.is_empty() && return_sensitivity {
        return Err(PyValueError::new_err(
            "Cannot return sensitivity matrix with an infinite weight or one vector pair",
        ));
    }
    // Vectors or weights so large or small that `Σ wᵢ aᵢ bᵢᵀ` or the squares would leave the
    // range: the rotation of the vectors and weights each scaled by a power of two (it is the
    // same rotation), the residual at every scale, the sensitivity scaled back.
    let (ka, kb, kw) = (
        extreme_exponent(a.iter().flatten().copied()),
        extreme_exponent(b.iter().flatten().copied()),
        extreme_exponent(w.iter().copied()),
    );
    let solve = |a: &[V], b: &[V], w: &[f64]| match infinite.first() {
        Some(&p) => primary(a, b, w, p).map(|(q, rssd)| (q, rssd, None)),
        None => Ok(wahba(a, b, w)).map(|(q, rssd, s)| (q, rssd, Some(s))),
    };
    let (q, rssd, sensitivity) = if (ka, kb, kw) == (0, 0, 0) {
        solve(&a, &b, &w)?
    } else {
        let scaled = |v: &[V], k: i32| v.iter().map(|v| v.map(|x| times_pow2(x, -k))).collect::<Vec<_>>();
        let ws: Vec<f64> = w.iter().map(|&x| times_pow2(x, -kw)).collect();
        let (q, _, s) = solve(&scaled(&a, ka), &scaled(&b, kb), &ws)?;
        // The primary pair's own residual is not counted where it is aligned exactly.
        let skip = infinite.first().and_then(|&p| primary_skip(n, &w, p));
        let s = s.map(|s| s.map(|row| row.map(|x| times_pow2(x, -ka - kb))));
        (q, residual(&a, &b, &w, q, skip), s)
    };
    if !rssd.is_finite() {
        return Err(crate::errors::FloatOverflowError::new_err(
            "the residual of these vectors is beyond the largest float",
        ));
    }
    if return_sensitivity && sensitivity.is_some_and(|s| !batch::all_finite(s.as_flattened())) {
        return Err(crate::errors::FloatOverflowError::new_err(
            "the sensitivity of these vectors is beyond the largest float (or infinite: they do not \
             determine the rotation)",
        ));
    }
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
    // Signed singular values: the last negative when det B < 0 (the reflection Kabsch
    // corrects).
    let (q, gain, s) = kabsch(m).unwrap_or_else(|| {
        // B of rank 0 or 1 (the vectors all parallel): any rotation about them is as good;
        // the q-method picks one.
        let (q, gain) = qmath::nearest_rotation(m);
        let mut btb = [[0.0; 4]; 4];
        for r in 0..3 {
            for c in 0..3 {
                btb[r][c] = (0..3).map(|k| m[k][r] * m[k][c]).sum();
            }
        }
        let (d, _) = qmath::jacobi(btb);
        // The isolated zero of the 4th row stays at index 3.
        let mut s = [d[0], d[1], d[2]].map(|x| x.max(0.0).sqrt());
        s.sort_by(|x, y| y.total_cmp(x));
        if frames3d::DMat3::from_rows(m).determinant() < 0.0 {
            s[2] = -s[2];
        }
        (q, gain, s)
    });
    let rssd = (total - 2.0 * gain).max(0.0).sqrt();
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

/// The rotation `R` maximising `tr(Rᵀ B)` (`B` rows first), that maximum, and `B`'s signed
/// singular values, largest first, by one-sided Jacobi rotations of `B`'s columns: unlike
/// an eigenvector of the q-method's `K`, whose entries mix `B`'s, it keeps what a weight a
/// million million times smaller says about the rotation about a heavy pair. `None` when
/// `B` has rank below 2 (the rotation is not determined).
fn kabsch(m: [[f64; 3]; 3]) -> Option<(Q, f64, [f64; 3])> {
    // Columns of B V, turned until orthogonal; V accumulates the turns.
    let mut w: [V; 3] = [0, 1, 2].map(|c| [m[0][c], m[1][c], m[2][c]]);
    let mut v: [V; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..30 {
        let mut turned = false;
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let (alpha, beta, gamma) = (dot(w[i], w[i]), dot(w[j], w[j]), dot(w[i], w[j]));
            if gamma == 0.0 || gamma.abs() <= f64::EPSILON * (alpha.sqrt() * beta.sqrt()) {
                continue;
            }
            turned = true;
            let zeta = (beta - alpha) / (2.0 * gamma);
            // tan of the turn, the smaller root of t² + 2ζt − 1 (ζ² overflows only where
            // t is 1/2ζ to rounding); `hypot` would raise the wheel's glibc floor to 2.35.
            let t = if zeta.abs() > 1e150 {
                0.5 / zeta
            } else {
                zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt())
            };
            let c = 1.0 / (1.0 + t * t).sqrt();
            let s = c * t;
            for x in [&mut w, &mut v] {
                let (xi, xj) = (x[i], x[j]);
                x[i] = [0, 1, 2].map(|k| c * xi[k] - s * xj[k]);
                x[j] = [0, 1, 2].map(|k| s * xi[k] + c * xj[k]);
            }
        }
        if !turned {
            break;
        }
    }
    let mut order = [0, 1, 2];
    order.sort_by(|&x, &y| dot(w[y], w[y]).total_cmp(&dot(w[x], w[x])));
    let [w0, w1, w2] = order.map(|k| w[k]);
    let [v0, v1, v2] = order.map(|k| v[k]);
    let (s0, s1) = (norm(w0), norm(w1));
    if !(s1 > 0.0 && s1.is_finite() && s0.is_finite()) {
        return None;
    }
    let (u0, u1) = (w0.map(|x| x / s0), w1.map(|x| x / s1));
    let u2 = cross(u0, u1);
    // R = u0 v0ᵀ + u1 v1ᵀ + det(V) (u0 × u1) v2ᵀ: the third singular vector pair's sign
    // as Kabsch's correction leaves it, whatever the sign of w2.
    let det_v = dot(cross(v0, v1), v2).signum();
    let r: [[f64; 3]; 3] = [0, 1, 2]
        .map(|row| [0, 1, 2].map(|col| u0[row] * v0[col] + u1[row] * v1[col] + det_v * u2[row] * v2[col]));
    let s2 = det_v * dot(w2, u2);
    Some((qmath::from_rotation_rows(r), s0 + s1 + s2, [s0, s1, s2]))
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
    Ok((q, residual(a, b, w, q, primary_skip(a.len(), w, p))))
}

/// The pair whose residual is not counted when `p` is aligned exactly: `p` itself, but where
/// it is the only pair and its weight is finite (scipy's rule).
fn primary_skip(n: usize, w: &[f64], p: usize) -> Option<usize> {
    (n > 1 || w[p] == f64::INFINITY).then_some(p)
}
