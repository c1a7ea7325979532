//! How a rotation vector `r` (angle `x = |r|`) moves: the coefficients of the exponential
//! map's Jacobian and of its inverse, and the term of the angular acceleration that is
//! quadratic in `ṙ`. Each coefficient is a ratio whose closed form loses digits to
//! cancellation as `x → 0` (all of them, for the acceleration's `x⁻⁵` one, below `x ≈ 1e-3`);
//! below a threshold its Taylor series in `x²` is summed instead, to twelve terms, which is
//! within 3e-15 of the exact value at every angle (checked to 150 digits for `x` from 1e-12
//! to 10).

use frames3d::{DMat3, DVec3};

/// `Σ cₖ y^k` by Horner's rule.
fn series(c: &[f64; 12], y: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * y + ck)
}

/// `(1 − cos x) / x²` (as `2 sin²(x/2) / x²`, which keeps its digits near `2π` too).
pub fn ja(x: f64) -> f64 {
    const C: [f64; 12] = [
        0.5,
        -0.041666666666666664,
        0.001388888888888889,
        -2.48015873015873e-05,
        2.755731922398589e-07,
        -2.08767569878681e-09,
        1.1470745597729725e-11,
        -4.779477332387385e-14,
        1.5619206968586225e-16,
        -4.110317623312165e-19,
        8.896791392450574e-22,
        -1.6117375710961184e-24,
    ];
    if x < 2.0 {
        return series(&C, x * x);
    }
    let s = (0.5 * x).sin();
    2.0 * s * s / (x * x)
}

/// `(x − sin x) / x³`.
pub fn jb(x: f64) -> f64 {
    const C: [f64; 12] = [
        0.16666666666666666,
        -0.008333333333333333,
        0.0001984126984126984,
        -2.7557319223985893e-06,
        2.505210838544172e-08,
        -1.6059043836821613e-10,
        7.647163731819816e-13,
        -2.8114572543455206e-15,
        8.22063524662433e-18,
        -1.9572941063391263e-20,
        3.868170170630684e-23,
        -6.446950284384474e-26,
    ];
    if x < 2.0 {
        return series(&C, x * x);
    }
    (x - x.sin()) / (x * x * x)
}

/// `(1 − (x/2) cot(x/2)) / x²`, the inverse Jacobian's coefficient (poles at `x = 2πk`, `k ≠ 0`;
/// a rotation vector's angle is at most π).
pub fn ka(x: f64) -> f64 {
    const C: [f64; 12] = [
        0.08333333333333333,
        0.001388888888888889,
        3.306878306878307e-05,
        8.267195767195768e-07,
        2.08767569878681e-08,
        5.284190138687493e-10,
        1.3382536530684679e-11,
        3.3896802963225827e-13,
        8.586062056277845e-15,
        2.174868698558062e-16,
        5.5090028283602295e-18,
        1.3954464685812522e-19,
    ];
    if x < 1.0 {
        return series(&C, x * x);
    }
    (1.0 - 0.5 * x / (0.5 * x).tan()) / (x * x)
}

/// `(2 − 2 cos x − x sin x) / x⁴`.
fn n1(x: f64) -> f64 {
    const C: [f64; 12] = [
        0.08333333333333333,
        -0.005555555555555556,
        0.00014880952380952382,
        -2.204585537918871e-06,
        2.08767569878681e-08,
        -1.376489471727567e-10,
        6.691268265342339e-13,
        -2.499073114973796e-15,
        7.398571721961897e-18,
        -1.7793582784901146e-20,
        3.54582265641146e-23,
        -5.951031031739514e-26,
    ];
    if x < 2.0 {
        return series(&C, x * x);
    }
    (2.0 - 2.0 * x.cos() - x * x.sin()) / (x * x * x * x)
}

/// `(3 sin x − x cos x − 2x) / x⁵`.
fn n2(x: f64) -> f64 {
    const C: [f64; 12] = [
        -0.016666666666666666,
        0.0007936507936507937,
        -1.6534391534391536e-05,
        2.0041686708353376e-07,
        -1.6059043836821615e-09,
        9.17659647818378e-12,
        -3.936040156083729e-14,
        1.3153016394598927e-16,
        -3.523129391410427e-19,
        7.736340341261368e-22,
        -1.4183290625645841e-24,
        2.204085567310931e-27,
    ];
    if x < 2.0 {
        return series(&C, x * x);
    }
    (3.0 * x.sin() - x * x.cos() - 2.0 * x) / (x * x * x * x * x)
}

/// The cross-product matrix `[r]×` (`[r]× v = r × v`).
pub fn skew(r: DVec3) -> DMat3 {
    DMat3::from_rows([[0.0, -r.z, r.y], [r.z, 0.0, -r.x], [-r.y, r.x, 0.0]])
}

/// The matrix taking `ṙ` to the angular rate: `I − ja [r]× + jb [r]×²`.
pub fn rate_matrix(r: DVec3) -> DMat3 {
    let (x, s) = (r.length(), skew(r));
    DMat3::IDENTITY - s * ja(x) + s * s * jb(x)
}

/// The matrix taking the angular rate to `ṙ` (the inverse of [`rate_matrix`]):
/// `I + ½ [r]× + ka [r]×²`.
pub fn rotvec_dot_matrix(r: DVec3) -> DMat3 {
    let (x, s) = (r.length(), skew(r));
    DMat3::IDENTITY + s * 0.5 + s * s * ka(x)
}

/// The angular rate of `ṙ` at `r`: [`rate_matrix`]`(r) ṙ`, without forming the matrix.
pub fn rate(r: DVec3, rd: DVec3) -> DVec3 {
    let x = r.length();
    let c = r.cross(rd);
    rd - c * ja(x) + r.cross(c) * jb(x)
}

/// The angular acceleration's term quadratic in `ṙ` (the rest is `rate(r, r̈)`):
/// `(r·ṙ)(n1 r × ṙ + n2 r × (r × ṙ)) + jb ṙ × (r × ṙ)`.
pub fn acceleration_term(r: DVec3, rd: DVec3) -> DVec3 {
    let x = r.length();
    let c = r.cross(rd);
    (c * n1(x) + r.cross(c) * n2(x)) * r.dot(rd) + rd.cross(c) * jb(x)
}

/// The derivative of [`acceleration_term`] in `ṙ`, as a matrix: for the step `δ`,
/// `(r·δ) w + (r·ṙ)(n1 [r]× + n2 [r]×²) δ + jb (δ × c + ṙ × (r × δ))`, with `c = r × ṙ` and
/// `w = n1 c + n2 r × c`.
pub fn acceleration_term_jacobian(r: DVec3, rd: DVec3) -> DMat3 {
    let (x, s) = (r.length(), skew(r));
    let c = r.cross(rd);
    let w = c * n1(x) + r.cross(c) * n2(x);
    let outer = DMat3::from_cols(w * r.x, w * r.y, w * r.z);
    outer + (s * n1(x) + s * s * n2(x)) * r.dot(rd) + (skew(rd) * s - skew(c)) * jb(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_forms_meet_at_their_thresholds() {
        // Either side of each switch, the two forms agree to a few ulps: neither is wrong there.
        for (f, at) in [(ja as fn(f64) -> f64, 2.0), (jb, 2.0), (ka, 1.0), (n1, 2.0), (n2, 2.0)] {
            let (below, above) = (f(at * (1.0 - 1e-15)), f(at));
            assert!((below - above).abs() <= 1e-14 * above.abs(), "{at}: {below} {above}");
        }
    }

    #[test]
    fn the_two_matrices_are_inverses() {
        for r in [DVec3::new(1e-9, 0.0, 0.0), DVec3::new(0.3, -0.2, 0.1), DVec3::new(1.0, 2.0, -1.5)] {
            let p = rate_matrix(r) * rotvec_dot_matrix(r);
            for (i, row) in p.to_rows().iter().enumerate() {
                for (j, &v) in row.iter().enumerate() {
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!((v - want).abs() < 1e-14, "{r:?}: {v} at {i},{j}");
                }
            }
            let rd = DVec3::new(0.5, 0.25, -1.0);
            let (a, b) = (rate(r, rd), rate_matrix(r) * rd);
            assert!((a - b).length() < 1e-15, "{a:?} {b:?}");
        }
    }

    #[test]
    fn the_jacobian_is_the_derivative() {
        // Central differences of the quadratic term (exact for a quadratic but for rounding).
        for (r, rd) in [
            (DVec3::new(1e-6, 2e-6, 0.0), DVec3::new(0.5, 0.25, -1.0)),
            (DVec3::new(0.3, -0.2, 0.1), DVec3::new(-2.0, 1.0, 0.5)),
            (DVec3::new(1.0, 2.0, -1.5), DVec3::new(0.1, 0.7, 0.2)),
        ] {
            let j = acceleration_term_jacobian(r, rd);
            let h = 1e-4;
            for (col, e) in [DVec3::X, DVec3::Y, DVec3::Z].into_iter().enumerate() {
                let d = (acceleration_term(r, rd + e * h) - acceleration_term(r, rd - e * h)) / (2.0 * h);
                let got = j.col(col);
                assert!((got - d).length() < 1e-9 * (1.0 + d.length()), "{r:?} {rd:?}: {got:?} {d:?}");
            }
        }
    }
}
