//! Unit quaternions `[x, y, z, w]` (scalar last, scipy's order) and the rotation forms
//! scipy converts them to, on top of frames3d's `DQuat`. Where scipy fixes a convention (the
//! Euler angles' ranges and gimbal lock, the rotation vector's small-angle series, the
//! canonical sign) these functions follow it, so that results agree with scipy's.

use frames3d::{DMat3, DQuat};

use crate::fastmath::{atan2, sin_cos};
use crate::lanes::Real;

pub type Q = [f64; 4];

pub const IDENTITY: Q = [0.0, 0.0, 0.0, 1.0];

#[inline]
pub fn dq(q: Q) -> DQuat {
    DQuat::from_array(q)
}

/// A 3-vector of `f64`.
pub type V = [f64; 3];

pub fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: V, b: V) -> V {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The Hamilton product `p q` of `[x, y, z, w]` quaternions, in one lane or several, summed
/// as scipy sums it: `(p_w q_v + q_w p_v) + p_v × q_v` and `p_w q_w − p_v · q_v` term by term.
/// Its pairs cancel exactly where they should, so `r.inv() * r` is exactly the identity (the
/// order `p_w q_x + p_x q_w + …` leaves ulps of `s²` behind).
#[inline(always)]
pub fn product<F: Real>(p: [F; 4], q: [F; 4]) -> [F; 4] {
    let [px, py, pz, pw] = p;
    let [qx, qy, qz, qw] = q;
    [
        (pw * qx + qw * px) + (py * qz - pz * qy),
        (pw * qy + qw * py) + (pz * qx - px * qz),
        (pw * qz + qw * pz) + (px * qy - py * qx),
        pw * qw - px * qx - py * qy - pz * qz,
    ]
}

/// `p * q`: `q` first, then `p`.
#[inline]
pub fn compose(p: Q, q: Q) -> Q {
    (dq(p) * dq(q)).to_array()
}

/// The product of two unit quaternions scaled back to unit length, in one lane or several,
/// and whether a lane is special. Each product is off unit length by an ulp or two; a chain
/// that feeds its results back (`r = r * s * r`) squares that error each time round, until
/// the quaternions are no longer rotations (scipy normalises its products for the same
/// reason). Within 1e-6 of unit length, as every product of two of the package's unit
/// quaternions is, one Newton step for `1/|r|` leaves an error of `(|r|² − 1)²`, below
/// rounding, at the price of a multiplication; a lane further off is special, and
/// [`compose_unit`] divides by the root instead.
#[inline(always)]
pub fn unit_product<F: Real>(p: [F; 4], q: [F; 4]) -> ([F; 4], F::Mask) {
    let r = product(p, q);
    let n = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
    let s = F::splat(1.5) - F::splat(0.5) * n;
    let near = (n - F::splat(1.0)).abs().le(F::splat(1e-6));
    ([r[0] * s, r[1] * s, r[2] * s, r[3] * s], !near)
}

/// `p * q` as `Rotation.__mul__` gives it: [`unit_product`] of one pair, or the product
/// divided by its length where that is special.
#[inline]
pub fn compose_unit(p: Q, q: Q) -> Q {
    match unit_product(p, q) {
        (u, false) => u,
        _ => {
            let r = product(p, q);
            normalize(r).unwrap_or(r)
        }
    }
}

#[inline]
pub fn inverse(q: Q) -> Q {
    [-q[0], -q[1], -q[2], q[3]]
}

/// The rotation matrix, rows first (`m[row][col]`), in scipy's form and order of
/// operations: each diagonal element is `±x² ± y² ± z² + w²` rather than `1 − 2(y² + z²)`,
/// so that the rounding of `|q|² ≈ 1` scales the matrix instead of shifting its diagonal:
/// a quarter turn about an axis has exact zeros, as scipy's, where the other form leaves
/// `±2.2e-16`. The off-diagonal elements are the other form's, bit for bit.
#[inline]
pub fn to_rows(q: Q) -> [[f64; 3]; 3] {
    let [x, y, z, w] = q;
    let (x2, y2, z2, w2) = (x * x, y * y, z * z, w * w);
    let (xy, zw, xz, yw, yz, xw) = (x * y, z * w, x * z, y * w, y * z, x * w);
    [
        [x2 - y2 - z2 + w2, 2.0 * (xy - zw), 2.0 * (xz + yw)],
        [2.0 * (xy + zw), -x2 + y2 - z2 + w2, 2.0 * (yz - xw)],
        [2.0 * (xz - yw), 2.0 * (yz + xw), -x2 - y2 + z2 + w2],
    ]
}

/// The rotation matrix of [`to_rows`] as the library's matrix.
#[inline]
pub fn to_mat3(q: Q) -> frames3d::DMat3 {
    frames3d::DMat3::from_rows(to_rows(q))
}

/// `q` scaled to unit length; `None` if it is zero or not finite. Where `|q|²` is far from
/// under- and overflow, scipy's `q / |q|` with its order of operations (so its bits: the
/// same quaternions, matrices and angles from the same input); elsewhere the library's
/// `try_normalize`, which scales first.
#[inline]
pub fn normalize(q: Q) -> Option<Q> {
    match unit(q) {
        (u, false) => Some(u),
        _ => dq(q).try_normalize().ok().map(DQuat::to_array),
    }
}

/// scipy's `q / |q|`, in one lane or several; special where `|q|²` is not well inside the
/// normal range (zero, under- or overflowing, NaN), which [`normalize`] then takes.
#[inline(always)]
pub fn unit<F: Real>(q: [F; 4]) -> ([F; 4], F::Mask) {
    let n = ((q[0] * q[0] + q[1] * q[1]) + q[2] * q[2]) + q[3] * q[3];
    let s = n.sqrt();
    let inside = n.gt(F::splat(1e-290)) & F::splat(1e290).gt(n);
    ([q[0] / s, q[1] / s, q[2] / s, q[3] / s], !inside)
}

/// scipy's canonical sign: `w > 0`, or the first non-zero of `w, x, y, z` positive.
#[inline]
pub fn canonical(q: Q) -> Q {
    canonical_lanes(q)
}

/// The rotation angle in [0, π], in one lane or several.
#[inline(always)]
pub fn magnitude<F: Real>(q: [F; 4]) -> F {
    let s = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    F::splat(2.0) * atan2(s, q[3].abs())
}

/// `a` where `a > b`, else `b`.
#[inline(always)]
fn max<F: Real>(a: F, b: F) -> F {
    F::select(a.gt(b), a, b)
}

/// `-1` where `x < 0`, else `1`.
#[inline(always)]
fn sign_of_negative<F: Real>(x: F) -> F {
    F::select(F::splat(0.0).gt(x), F::splat(-1.0), F::splat(1.0))
}

/// Whether `x` is ±0.
#[inline(always)]
fn zero<F: Real>(x: F) -> F::Mask {
    x.abs().le(F::splat(0.0))
}

/// [`canonical`] in one lane or several: ±1 by selects for the first non-zero of w, x, y, z.
#[inline(always)]
pub fn canonical_lanes<F: Real>(q: [F; 4]) -> [F; 4] {
    let yz = F::select(zero(q[1]), sign_of_negative(q[2]), sign_of_negative(q[1]));
    let xyz = F::select(zero(q[0]), yz, sign_of_negative(q[0]));
    let sign = F::select(zero(q[3]), xyz, sign_of_negative(q[3]));
    q.map(|x| x * sign)
}

/// The rotation vector (axis × angle, angle in [0, π]), in one lane or several; the mask is
/// true where the quaternion must go the scalar way (not finite).
#[inline(always)]
pub fn to_rotvec_lanes<F: Real>(q: [F; 4]) -> ([F; 3], F::Mask) {
    let k = F::splat;
    let q = canonical_lanes(q);
    let s = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    let angle = k(2.0) * atan2(s, q[3]);
    // angle / sin(angle / 2), by its Taylor series where the quotient would lose digits.
    let a2 = angle * angle;
    let series = k(2.0) + a2 / k(12.0) + k(7.0) * a2 * a2 / k(2880.0);
    let (sin, _, beyond) = sin_cos(angle / k(2.0));
    let scale = F::select(angle.le(k(1e-3)), series, angle / sin);
    let finite = q.iter().fold(!beyond, |ok, x| ok & x.is_finite());
    ([scale * q[0], scale * q[1], scale * q[2]], !finite)
}

/// The rotation vector (axis × angle, angle in [0, π]).
pub fn to_rotvec(q: Q) -> [f64; 3] {
    match to_rotvec_lanes(q) {
        (v, false) => v,
        (_, true) => [f64::NAN; 3],
    }
}

/// The unit quaternion of a rotation vector, in one lane or several; the mask is true where
/// the vector must go the scalar way ([`from_rotvec`]: squares that would overflow, or an angle
/// beyond `sin_cos`'s bound).
#[inline(always)]
pub fn from_rotvec_lanes<F: Real>(v: [F; 3]) -> ([F; 4], F::Mask) {
    let k = F::splat;
    let m = max(max(v[0].abs(), v[1].abs()), v[2].abs());
    let angle = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let a2 = angle * angle;
    let series = k(0.5) - a2 / k(48.0) + a2 * a2 / k(3840.0);
    let (sin, cos, beyond) = sin_cos(angle / k(2.0));
    let scale = F::select(angle.le(k(1e-3)), series, sin / angle);
    ([v[0] * scale, v[1] * scale, v[2] * scale, cos], beyond | !m.le(k(1e150)))
}

/// The unit quaternion of a rotation vector.
pub fn from_rotvec(v: [f64; 3]) -> Q {
    if let (q, false) = from_rotvec_lanes(v) {
        return q;
    }
    // Squares that would overflow: the direction of the scaled vector and the half angle
    // `(m / 2) |v / m|`, which stays finite where the angle itself may not (|v| up to √3 times
    // the largest float); and angles beyond the polynomial's range, by the C library.
    let m = v.iter().fold(0.0f64, |a, &x| a.max(x.abs()));
    if m > 1e150 {
        let s = v.map(|x| x / m);
        let n = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
        let (sin, cos) = ((0.5 * m) * n).sin_cos();
        return [s[0] * sin / n, s[1] * sin / n, s[2] * sin / n, cos];
    }
    let angle = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let (sin, cos) = (angle / 2.0).sin_cos();
    [v[0] * sin / angle, v[1] * sin / angle, v[2] * sin / angle, cos]
}

/// `q` to the power `n`: the rotation about the same axis by `n` times the angle (in [0, π]).
pub fn power(q: Q, n: f64) -> Q {
    let r = to_rotvec(q);
    let v = r.map(|x| x * n);
    if v.iter().all(|x| x.is_finite()) {
        return from_rotvec(v);
    }
    // `θ n` overflows, but a quarter of it does not: the half angle's sine and cosine by the
    // double-angle formulas.
    let theta = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
    let (s, c) = ((0.25 * theta) * n).sin_cos();
    let k = 2.0 * s * c / theta;
    [r[0] * k, r[1] * k, r[2] * k, (c - s) * (c + s)]
}

/// The rotation by `angle` about axis number `axis` (0, 1, 2 for x, y, z).
#[inline]
pub fn elementary(axis: usize, angle: f64) -> Q {
    let (s, c) = (angle / 2.0).sin_cos();
    let mut q = [0.0, 0.0, 0.0, c];
    q[axis] = s;
    q
}

/// An Euler-angle sequence: axes 0..3 and whether they are intrinsic (upper case, rotating
/// axes) or extrinsic (lower case, fixed axes), as scipy writes them.
#[derive(Clone, Copy, Debug)]
pub struct Sequence {
    pub axes: [usize; 3],
    pub len: usize,
    pub intrinsic: bool,
}

impl Sequence {
    /// Parses `seq`; `Err` holds the message of scipy's `ValueError`.
    pub fn parse(seq: &str, exactly_three: bool) -> Result<Sequence, String> {
        let n = seq.chars().count();
        if exactly_three && n != 3 {
            return Err(format!("Expected 3 axes, got {seq}."));
        }
        if !(1..=3).contains(&n) {
            return Err(format!(
                "Expected axis specification to be a non-empty string of up to 3 characters, got {seq}"
            ));
        }
        let upper = seq.chars().all(|c| matches!(c, 'X' | 'Y' | 'Z'));
        let lower = seq.chars().all(|c| matches!(c, 'x' | 'y' | 'z'));
        if !upper && !lower {
            return Err(format!(
                "Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], got {seq}"
            ));
        }
        let mut axes = [0; 3];
        for (i, c) in seq.chars().enumerate() {
            axes[i] = match c.to_ascii_lowercase() {
                'x' => 0,
                'y' => 1,
                _ => 2,
            };
        }
        if (1..n).any(|i| axes[i] == axes[i - 1]) {
            return Err(format!("Expected consecutive axes to be different, got {seq}"));
        }
        Ok(Sequence { axes, len: n, intrinsic: upper })
    }

    /// The frames3d order of a three-axis intrinsic sequence.
    fn order(axes: [usize; 3]) -> frames3d::EulerOrder {
        use frames3d::EulerOrder as O;
        match axes {
            [0, 1, 2] => O::XYZ,
            [0, 2, 1] => O::XZY,
            [1, 0, 2] => O::YXZ,
            [1, 2, 0] => O::YZX,
            [2, 0, 1] => O::ZXY,
            [2, 1, 0] => O::ZYX,
            [0, 1, 0] => O::XYX,
            [0, 2, 0] => O::XZX,
            [1, 0, 1] => O::YXY,
            [1, 2, 1] => O::YZY,
            [2, 0, 2] => O::ZXZ,
            _ => O::ZYZ,
        }
    }

    /// The rotation of the angles (radians, `len` of them).
    pub fn rotation(self, angles: &[f64]) -> Q {
        if self.len == 3 {
            // Intrinsic a-b-c is the product R_a R_b R_c; extrinsic a-b-c is R_c R_b R_a.
            let (axes, [a, b, c]) = if self.intrinsic {
                (self.axes, [angles[0], angles[1], angles[2]])
            } else {
                ([self.axes[2], self.axes[1], self.axes[0]], [angles[2], angles[1], angles[0]])
            };
            return DQuat::from_euler(Self::order(axes), a, b, c).to_array();
        }
        let mut q = elementary(self.axes[0], angles[0]);
        for i in 1..self.len {
            let e = elementary(self.axes[i], angles[i]);
            q = if self.intrinsic { compose(q, e) } else { compose(e, q) };
        }
        q
    }

    /// The Euler angles of `q` in scipy's ranges (first and third in [−π, π], the second in
    /// [−π/2, π/2] or [0, π]); in gimbal lock the third is zero and the mask is true. In one
    /// lane or several ([`Real`]), with the same bits in each.
    ///
    /// The quaternion method of Bernardes and Viollet (2022), which scipy uses: the second
    /// angle from the lengths of two pairs of permuted components, the other two from their
    /// half-sum and half-difference.
    #[inline(always)]
    pub fn angles<F: Real>(self, q: [F; 4]) -> ([F; 3], F::Mask) {
        let k = F::splat;
        let extrinsic = !self.intrinsic;
        let [mut i, j, mut l] = self.axes;
        if !extrinsic {
            std::mem::swap(&mut i, &mut l);
        }
        let symmetric = i == l;
        if symmetric {
            l = 3 - i - j;
        }
        // The Levi-Civita symbol of (i, j, l): +1 for a cyclic order, −1 otherwise.
        let sign = ((i as i64 - j as i64) * (j as i64 - l as i64) * (l as i64 - i as i64) / 2) as f64;
        let (a, b, c, d) = if symmetric {
            (q[3], q[i], q[j], q[l] * k(sign))
        } else {
            (q[3] - q[j], q[i] + q[l] * k(sign), q[j] + q[3], q[l] * k(sign) - q[i])
        };
        let (mut angles, locked) = angles_of_halves(a, b, c, d, extrinsic);
        let third = if extrinsic { 2 } else { 0 };
        if !symmetric {
            angles[third] = angles[third] * k(sign);
            angles[1] = angles[1] - k(std::f64::consts::FRAC_PI_2);
        }
        // Not `angles.map(wrap)`: the one `map` of `wrap` that every sequence's loop shares
        // was left out of line, and its AVX operations with it (twice the time).
        ([wrap(angles[0]), wrap(angles[1]), wrap(angles[2])], locked)
    }
}

/// The last step of Bernardes and Viollet's method, shared by Euler and Davenport angles: the
/// angles `[first, middle, third]` (the first and third in the order of `extrinsic`) from its
/// four numbers, the half-sum `atan2(b, a)` and half-difference `atan2(d, c)` of the outer
/// angles, and the middle one from the lengths of the two pairs; and whether the middle angle
/// is within 1e-7 of 0 or π (gimbal lock: then the first angle takes it all, the third is
/// zero, as scipy does).
#[inline(always)]
pub fn angles_of_halves<F: Real>(a: F, b: F, c: F, d: F, extrinsic: bool) -> ([F; 3], F::Mask) {
    let k = F::splat;
    let half_sum = atan2(b, a);
    let half_diff = atan2(d, c);
    // a, b, c, d are at most 2 in size: the plain root neither overflows nor loses digits.
    let middle = k(2.0) * atan2((c * c + d * d).sqrt(), (a * a + b * b).sqrt());
    let (first, third) = if extrinsic { (0, 2) } else { (2, 0) };
    const EPS: f64 = 1e-7;
    let near_zero = middle.abs().le(k(EPS));
    let near_pi = (middle - k(std::f64::consts::PI)).abs().le(k(EPS));
    let locked = near_zero | near_pi;
    let mut angles = [k(0.0), middle, k(0.0)];
    angles[first] = half_sum - half_diff;
    angles[third] = half_sum + half_diff;
    let turn = if extrinsic { -1.0 } else { 1.0 };
    let all = F::select(near_zero, k(2.0) * half_sum, k(2.0) * half_diff * k(turn));
    angles[0] = F::select(locked, all, angles[0]);
    angles[2] = F::select(locked, k(0.0), angles[2]);
    (angles, locked)
}

/// `a` (in [−2π, 2π]) moved into [−π, π] as scipy's compiled backend does: shifted by a
/// turn only when outside, so that ±π stay as they are.
#[inline(always)]
pub fn wrap<F: Real>(a: F) -> F {
    use std::f64::consts::PI;
    let k = F::splat;
    let r = F::select(a.gt(k(PI)), a - k(2.0 * PI), a);
    F::select(k(-PI).gt(a), a + k(2.0 * PI), r)
}

/// The eigenvalues and eigenvectors (the columns of the second) of a symmetric 4×4 matrix,
/// by cyclic Jacobi rotations: accurate to rounding for every symmetric matrix.
pub fn jacobi(mut a: [[f64; 4]; 4]) -> ([f64; 4], [[f64; 4]; 4]) {
    let mut v = [[0.0; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..64 {
        let off: f64 =
            (0..4).flat_map(|p| ((p + 1)..4).map(move |q| (p, q))).map(|(p, q)| a[p][q] * a[p][q]).sum();
        let diag: f64 = (0..4).map(|p| a[p][p] * a[p][p]).sum();
        if off == 0.0 || off <= diag * 1e-36 {
            break;
        }
        for p in 0..4 {
            for q in (p + 1)..4 {
                if a[p][q] == 0.0 {
                    continue;
                }
                // The rotation that zeroes a[p][q], its tangent the smaller root.
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = if theta.is_finite() {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                } else {
                    0.0
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for r in 0..4 {
                    let (x, y) = (a[r][p], a[r][q]);
                    a[r][p] = c * x - s * y;
                    a[r][q] = s * x + c * y;
                }
                for r in 0..4 {
                    let (x, y) = (a[p][r], a[q][r]);
                    a[p][r] = c * x - s * y;
                    a[q][r] = s * x + c * y;
                }
                for row in &mut v {
                    let (x, y) = (row[p], row[q]);
                    row[p] = c * x - s * y;
                    row[q] = s * x + c * y;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2], a[3][3]], v)
}

/// The eigenvector of the largest eigenvalue of a symmetric 4×4 matrix, and that eigenvalue.
pub fn top_eigenvector(a: [[f64; 4]; 4]) -> ([f64; 4], f64) {
    let (d, v) = jacobi(a);
    // Ties go to the last (w) axis: with no information (a zero matrix) the identity.
    let best = (0..4).fold(3, |b, i| if d[i] > d[b] { i } else { b });
    ([v[0][best], v[1][best], v[2][best], v[3][best]], d[best])
}

/// The unit quaternion of the rotation `R` that maximises `tr(Rᵀ M)` — the rotation nearest
/// to `M` (rows first) in the Frobenius norm, the polar factor when `det M > 0` — and that
/// maximum (Davenport's q-method). `M = Σ wᵢ aᵢ bᵢᵀ` gives Wahba's solution: the rotation
/// taking the `bᵢ` closest to the `aᵢ`.
pub fn nearest_rotation(m: [[f64; 3]; 3]) -> (Q, f64) {
    // The gain tr(Rᵀ M) of R(q) is qᵀ K q with K built from M's symmetric part, its trace
    // and the axial vector of its antisymmetric part.
    let b = m;
    let sigma = b[0][0] + b[1][1] + b[2][2];
    let z = [b[2][1] - b[1][2], b[0][2] - b[2][0], b[1][0] - b[0][1]];
    let mut k = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            k[i][j] = b[i][j] + b[j][i] - if i == j { sigma } else { 0.0 };
        }
        k[i][3] = z[i];
        k[3][i] = z[i];
    }
    k[3][3] = sigma;
    let (q, gain) = top_eigenvector(k);
    (normalize(q).unwrap_or(IDENTITY), gain)
}

/// Whether `M Mᵀ` is the identity to scipy's tolerance (numpy's `isclose` with `atol=1e-12`
/// and its default `rtol=1e-5`): a matrix that passes is converted directly, one that does
/// not is replaced by the nearest rotation first. False where an entry is not finite.
#[inline(always)]
pub fn is_orthogonal<F: Real>(m: &[[F; 3]; 3]) -> F::Mask {
    let mut ok = F::splat(0.0).le(F::splat(0.0));
    for i in 0..3 {
        // (M Mᵀ)ᵢⱼ = (M Mᵀ)ⱼᵢ bit for bit (the products commute), so j ≥ i suffice.
        for j in i..3 {
            let g = m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
            let e = if i == j { 1.0 } else { 0.0 };
            // `le` is false for NaN.
            ok = ok & (g - F::splat(e)).abs().le(F::splat(1e-12 + 1e-5 * e));
        }
    }
    ok
}

/// The quaternion of a 3×3 matrix (rows first) as scipy's `from_matrix`: a matrix with a
/// non-positive determinant is refused; one that is not orthogonal is replaced by the nearest
/// rotation.
pub fn from_rows(m: [[f64; 3]; 3]) -> Result<Q, frames3d::Error> {
    if !m.iter().flatten().all(|x| x.is_finite()) {
        return Err(frames3d::Error::NonFinite);
    }
    let mat = DMat3::from_rows(m);
    if mat.determinant().is_nan() || mat.determinant() <= 0.0 {
        return Err(frames3d::Error::NotRotation);
    }
    if is_orthogonal(&m) { Ok(from_rotation_rows(m)) } else { Ok(nearest_rotation(m).0) }
}

/// [`from_rows`]' quick path in one lane or several: the quaternion, and a mask true where
/// the matrix must go the slow way (not finite, not orthogonal, not positive).
#[inline(always)]
pub fn from_rows_lanes<F: Real>(m: [[F; 3]; 3]) -> ([F; 4], F::Mask) {
    // No separate test of finiteness: each entry's square is in a diagonal element of M Mᵀ,
    // which an infinity or a NaN takes out of the tolerance.
    let sound = is_orthogonal(&m);
    // For an orthogonal matrix the determinant is ±1 to 1e-5: its sign is that of any
    // formula's, the library's included.
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let (q, overflow) = rotation_quat(m);
    (q, !(sound & det.gt(F::splat(0.0))) | overflow)
}

/// The unit quaternion of a rotation matrix (rows first). Entries beyond 1e154 (not a
/// rotation's) take the library's scaled normalisation; NaN where even that fails.
#[inline]
pub fn from_rotation_rows(m: [[f64; 3]; 3]) -> Q {
    match rotation_quat(m) {
        (q, false) => q,
        (q, true) => normalize(q).unwrap_or([f64::NAN; 4]),
    }
}

/// The unit quaternion of a rotation matrix (rows first), without branches: the four
/// candidates (each accurate when its component is the largest) are all formed and the one
/// whose component is largest is kept, as scipy does; a batch of random rotations then costs
/// no mispredicted branch. The mask is true where the squared length overflowed (then the
/// quaternion is not normalised).
#[inline(always)]
pub fn rotation_quat<F: Real>(m: [[F; 3]; 3]) -> ([F; 4], F::Mask) {
    let (one, two) = (F::splat(1.0), F::splat(2.0));
    let t = m[0][0] + m[1][1] + m[2][2];
    let c0 = [one - t + two * m[0][0], m[1][0] + m[0][1], m[2][0] + m[0][2], m[2][1] - m[1][2]];
    let c1 = [m[1][0] + m[0][1], one - t + two * m[1][1], m[2][1] + m[1][2], m[0][2] - m[2][0]];
    let c2 = [m[2][0] + m[0][2], m[2][1] + m[1][2], one - t + two * m[2][2], m[1][0] - m[0][1]];
    let c3 = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1], one + t];
    // argmax of (m00, m11, m22, t), the first on ties, by selects.
    let pick = |a: [F; 4], b: [F; 4], take_b: F::Mask| [0, 1, 2, 3].map(|i| F::select(take_b, b[i], a[i]));
    let b01 = m[1][1].gt(m[0][0]);
    let (q01, d01) = (pick(c0, c1, b01), F::select(b01, m[1][1], m[0][0]));
    let b2 = m[2][2].gt(d01);
    let (q012, d012) = (pick(q01, c2, b2), F::select(b2, m[2][2], d01));
    let q = pick(q012, c3, t.gt(d012));
    let n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    // The chosen component is at least 1 for finite input, so only squares that overflow
    // (entries beyond 1e154, not a rotation's) leave the quick path.
    let overflow = !n2.is_finite();
    let inv = one / n2.sqrt();
    let unit = q.map(|x| x * inv);
    ([0, 1, 2, 3].map(|i| F::select(overflow, q[i], unit[i])), overflow)
}

/// SplitMix64 and Box–Muller: normal deviates for `Rotation.random`, reproducible by seed.
pub struct Normals {
    state: u64,
    spare: Option<f64>,
}

impl Normals {
    pub fn new(seed: u64) -> Self {
        Normals { state: seed ^ 0x9E37_79B9_7F4A_7C15, spare: None }
    }

    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1].
    fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    pub fn next(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let (s, c) = (2.0 * std::f64::consts::PI * self.uniform()).sin_cos();
        self.spare = Some(r * s);
        r * c
    }

    /// A rotation uniform on SO(3): four normal deviates, normalised.
    pub fn rotation(&mut self) -> Q {
        loop {
            let q = [self.next(), self.next(), self.next(), self.next()];
            if let Some(u) = normalize(q) {
                return u;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rotation_of_a_rotation_is_itself() {
        let q = normalize([0.3, -0.2, 0.5, 0.7]).unwrap();
        let (n, gain) = nearest_rotation(to_rows(q));
        let d = (n[0] * q[0] + n[1] * q[1] + n[2] * q[2] + n[3] * q[3]).abs();
        assert!((d - 1.0).abs() < 1e-14, "{n:?} {q:?}");
        assert!((gain - 3.0).abs() < 1e-13);
    }

    #[test]
    fn euler_round_trip_every_sequence() {
        let q = normalize([0.1, 0.2, -0.3, 0.9]).unwrap();
        for seq in ["xyz", "XYZ", "zxz", "ZXZ", "yzy", "YXZ", "xzy", "ZYX"] {
            let s = Sequence::parse(seq, true).unwrap();
            let (angles, locked) = s.angles(q);
            assert!(!locked);
            let back = s.rotation(&angles);
            let d = (back[0] * q[0] + back[1] * q[1] + back[2] * q[2] + back[3] * q[3]).abs();
            assert!((d - 1.0).abs() < 1e-14, "{seq}: {angles:?}");
        }
    }
}
