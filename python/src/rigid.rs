//! A rigid transform as a rotation and a translation, and its forms of scipy's
//! `RigidTransform`: exponential coordinates (a twist of se(3), `[ω, ρ]`) and unit dual
//! quaternions (`[q, ½ t q]`).

use frames3d::{DTransform, DVec3};
use pyo3::prelude::*;

use crate::errors;
use crate::qmath::{self, Q, V, cross, dot};
use crate::rotvec;

/// A rigid motion `x ↦ R(q) x + t`, `q` a unit quaternion.
pub type Rigid = (Q, V);

/// The rotation and the translation of `t`; `NotRotationError` (naming element `i`) when its
/// linear part is not a rotation to scipy's tolerance.
pub fn parts(t: &DTransform, i: usize) -> PyResult<Rigid> {
    let r = t.matrix().to_rows();
    let m = [0, 1, 2].map(|row| [r[row][0], r[row][1], r[row][2]]);
    if !qmath::is_orthogonal(&m) || frames3d::DMat3::from_rows(m).determinant() <= 0.0 {
        return Err(errors::NotRotationError::new_err(format!(
            "transform {i} is not rigid: its linear part is not a rotation"
        )));
    }
    Ok((qmath::from_rotation_rows(m), [r[0][3], r[1][3], r[2][3]]))
}

/// The transform (with its exact inverse) of a rigid motion.
pub fn transform((q, t): Rigid, i: usize) -> PyResult<DTransform> {
    DTransform::try_from_rotation_translation(qmath::dq(q), DVec3::new(t[0], t[1], t[2])).map_err(|e| {
        // Every caller checked its input: a part that is not finite overflowed on the way.
        let e = if e == frames3d::Error::NonFinite { frames3d::Error::Overflow } else { e };
        errors::library(e, &format!("transform {i}"))
    })
}

/// `a + s b`.
fn add_scaled(a: V, s: f64, b: V) -> V {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

/// `V(ω) v = v + k1 ω × v + k2 ω × (ω × v)`, the map from a twist's `ρ` to the translation
/// (`inverse`: its inverse, `v − ½ ω × v + k ω × (ω × v)`), with the coefficients of
/// [`rotvec`], accurate at every angle.
fn translation_map(w: V, v: V, inverse: bool) -> V {
    let a = dot(w, w).sqrt();
    let (k1, k2) = if inverse { (-0.5, rotvec::ka(a)) } else { (rotvec::ja(a), rotvec::jb(a)) };
    let wv = cross(w, v);
    add_scaled(add_scaled(v, k1, wv), k2, cross(w, wv))
}

/// The rigid motion of exponential coordinates `[ω, ρ]`: the rotation of the rotation vector
/// `ω`, the translation `V(ω) ρ`.
pub fn from_exp(xi: [f64; 6]) -> Rigid {
    let w = [xi[0], xi[1], xi[2]];
    (qmath::from_rotvec(w), translation_map(w, [xi[3], xi[4], xi[5]], false))
}

/// The exponential coordinates of a rigid motion (`ω` of angle in [0, π]).
pub fn to_exp((q, t): Rigid) -> [f64; 6] {
    let w = qmath::to_rotvec(q);
    let r = translation_map(w, t, true);
    [w[0], w[1], w[2], r[0], r[1], r[2]]
}

/// The rigid motion of a dual quaternion `[real, dual]` (`[x, y, z, w]` each, or
/// `[w, x, y, z]` when `scalar_first`), first made unit as scipy does: the real part scaled
/// to unit length (the identity if it is zero), the dual part scaled alike and made
/// orthogonal to it.
pub fn from_dual(d: [f64; 8], scalar_first: bool) -> Rigid {
    let pick = |p: &[f64]| if scalar_first { [p[1], p[2], p[3], p[0]] } else { [p[0], p[1], p[2], p[3]] };
    let (mut real, mut dual) = (pick(&d[..4]), pick(&d[4..]));
    let n = real.iter().map(|x| x * x).sum::<f64>().sqrt();
    if n == 0.0 {
        real = qmath::IDENTITY;
    } else {
        real = real.map(|x| x / n);
        dual = dual.map(|x| x / n);
    }
    let along: f64 = real.iter().zip(&dual).map(|(a, b)| a * b).sum();
    let dual = [0, 1, 2, 3].map(|k| dual[k] - along * real[k]);
    let q = qmath::normalize(real).unwrap_or(qmath::IDENTITY);
    // t = 2 dual q*.
    let t = qmath::compose(dual, qmath::inverse(q));
    (q, [2.0 * t[0], 2.0 * t[1], 2.0 * t[2]])
}

/// The unit dual quaternion `[q, ½ (t, 0) q]` of a rigid motion.
pub fn to_dual((q, t): Rigid, scalar_first: bool) -> [f64; 8] {
    let d = qmath::compose([t[0], t[1], t[2], 0.0], q).map(|x| 0.5 * x);
    let order = |p: Q| if scalar_first { [p[3], p[0], p[1], p[2]] } else { p };
    let (a, b) = (order(q), order(d));
    [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]
}

/// `m` raised to the power `n`: the motion along the same screw, `n` times as far.
pub fn power(m: Rigid, n: f64) -> Rigid {
    from_exp(to_exp(m).map(|x| x * n))
}
