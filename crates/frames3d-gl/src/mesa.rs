//! Mesa's `GLmatrix`: the matrix, its type flags, and the exact arithmetic of
//! `src/mesa/math/m_matrix.c`.
//!
//! The flags matter for the bits: Mesa multiplies with a 3×4 kernel (`matmul34`) while every
//! factor so far is known to be affine and with the full 4×4 kernel (`matmul4`) otherwise,
//! and the two differ in the sign of zero results. The flags are only recomputed from the
//! matrix contents when the matrix is analysed, which (without drawing) happens at
//! `glPushMatrix`. Everything here follows that file's order of operations in `f32`.

pub(crate) const FLAG_GENERAL: u32 = 0x1;
pub(crate) const FLAG_ROTATION: u32 = 0x2;
pub(crate) const FLAG_TRANSLATION: u32 = 0x4;
pub(crate) const FLAG_UNIFORM_SCALE: u32 = 0x8;
pub(crate) const FLAG_GENERAL_SCALE: u32 = 0x10;
const FLAG_GENERAL_3D: u32 = 0x20;
pub(crate) const FLAG_PERSPECTIVE: u32 = 0x40;
const FLAG_SINGULAR: u32 = 0x80;
const DIRTY_TYPE: u32 = 0x100;
const DIRTY_FLAGS: u32 = 0x200;
const DIRTY_INVERSE: u32 = 0x400;

const FLAGS_ANGLE_PRESERVING: u32 = FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE;
const FLAGS_GEOMETRY: u32 = FLAG_GENERAL
    | FLAG_ROTATION
    | FLAG_TRANSLATION
    | FLAG_UNIFORM_SCALE
    | FLAG_GENERAL_SCALE
    | FLAG_GENERAL_3D
    | FLAG_PERSPECTIVE
    | FLAG_SINGULAR;
const FLAGS_3D: u32 =
    FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE | FLAG_GENERAL_3D;
const DIRTY: u32 = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE;

pub(crate) const IDENTITY: [f32; 16] =
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];

/// Mesa's matrix types, in the order of its `inv_mat_tab`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    General,
    Identity,
    NoRot3d,
    Perspective,
    Rot2d,
    NoRot2d,
    Rot3d,
}

/// True if every geometry flag of `flags` is within `mask` (Mesa's `TEST_MAT_FLAGS`).
#[inline]
fn only(flags: u32, mask: u32) -> bool {
    FLAGS_GEOMETRY & !mask & flags == 0
}

/// One entry of a matrix stack, as Mesa keeps it (the inverse itself is never read back, so
/// only whether it exists is kept, through the singular flag).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct GlMatrix {
    pub(crate) m: [f32; 16],
    flags: u32,
    kind: Kind,
}

impl GlMatrix {
    /// `_math_matrix_ctr`: the identity with no flags.
    pub(crate) const fn new() -> Self {
        Self { m: IDENTITY, flags: 0, kind: Kind::Identity }
    }

    /// `_math_matrix_set_identity` (glLoadIdentity): keeps the geometry flags, as Mesa does.
    pub(crate) fn set_identity(&mut self) {
        self.m = IDENTITY;
        self.kind = Kind::Identity;
        self.flags &= !(DIRTY_FLAGS | DIRTY_TYPE | DIRTY_INVERSE);
    }

    /// `_math_matrix_loadf`.
    pub(crate) fn load(&mut self, m: &[f32; 16]) {
        self.m = *m;
        self.flags = FLAG_GENERAL | DIRTY;
    }

    /// `matrix_multf`: `self = self · m`, `m` having the properties `flags`.
    pub(crate) fn mul_with_flags(&mut self, m: &[f32; 16], flags: u32) {
        self.flags |= flags | DIRTY_TYPE | DIRTY_INVERSE;
        self.m = if only(self.flags, FLAGS_3D) { matmul34(&self.m, m) } else { matmul4(&self.m, m) };
    }

    /// `_math_matrix_mul_floats` (glMultMatrix).
    pub(crate) fn mul_floats(&mut self, m: &[f32; 16]) {
        self.flags |= FLAG_GENERAL | DIRTY_TYPE | DIRTY_INVERSE | DIRTY_FLAGS;
        self.m = matmul4(&self.m, m);
    }

    /// `_math_matrix_translate`.
    // `m[12] += …` would add in another order and change the bits.
    #[allow(clippy::assign_op_pattern)]
    pub(crate) fn translate(&mut self, x: f32, y: f32, z: f32) {
        let m = &mut self.m;
        m[12] = m[0] * x + m[4] * y + m[8] * z + m[12];
        m[13] = m[1] * x + m[5] * y + m[9] * z + m[13];
        m[14] = m[2] * x + m[6] * y + m[10] * z + m[14];
        m[15] = m[3] * x + m[7] * y + m[11] * z + m[15];
        self.flags |= FLAG_TRANSLATION | DIRTY_TYPE | DIRTY_INVERSE;
    }

    /// `_math_matrix_scale`.
    pub(crate) fn scale(&mut self, x: f32, y: f32, z: f32) {
        let m = &mut self.m;
        for i in 0..4 {
            m[i] *= x;
            m[4 + i] *= y;
            m[8 + i] *= z;
        }
        if (x - y).abs() < 1e-8 && (x - z).abs() < 1e-8 {
            self.flags |= FLAG_UNIFORM_SCALE;
        } else {
            self.flags |= FLAG_GENERAL_SCALE;
        }
        self.flags |= DIRTY_TYPE | DIRTY_INVERSE;
    }

    /// `_math_matrix_rotate`: `angle` in degrees, the axis as given.
    pub(crate) fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        // Degrees to radians in double, then the single-precision sine and cosine.
        let radians = (angle as f64 * core::f64::consts::PI / 180.0) as f32;
        let (s, c) = (radians.sin(), radians.cos());
        let mut m = IDENTITY;
        let at = |row: usize, col: usize| col * 4 + row;
        let mut optimized = false;
        if x == 0.0 {
            if y == 0.0 {
                if z != 0.0 {
                    optimized = true;
                    m[at(0, 0)] = c;
                    m[at(1, 1)] = c;
                    let s = if z < 0.0 { -s } else { s };
                    m[at(0, 1)] = -s;
                    m[at(1, 0)] = s;
                }
            } else if z == 0.0 {
                optimized = true;
                m[at(0, 0)] = c;
                m[at(2, 2)] = c;
                let s = if y < 0.0 { -s } else { s };
                m[at(0, 2)] = s;
                m[at(2, 0)] = -s;
            }
        } else if y == 0.0 && z == 0.0 {
            optimized = true;
            m[at(1, 1)] = c;
            m[at(2, 2)] = c;
            let s = if x < 0.0 { -s } else { s };
            m[at(1, 2)] = -s;
            m[at(2, 1)] = s;
        }
        if !optimized {
            let mag = (x * x + y * y + z * z).sqrt();
            if mag <= 1.0e-4 {
                return; // no rotation, and no flags either
            }
            let (x, y, z) = (x / mag, y / mag, z / mag);
            let (xx, yy, zz) = (x * x, y * y, z * z);
            let (xy, yz, zx) = (x * y, y * z, z * x);
            let (xs, ys, zs) = (x * s, y * s, z * s);
            let one_c = 1.0 - c;
            m[at(0, 0)] = (one_c * xx) + c;
            m[at(0, 1)] = (one_c * xy) - zs;
            m[at(0, 2)] = (one_c * zx) + ys;
            m[at(1, 0)] = (one_c * xy) + zs;
            m[at(1, 1)] = (one_c * yy) + c;
            m[at(1, 2)] = (one_c * yz) - xs;
            m[at(2, 0)] = (one_c * zx) - ys;
            m[at(2, 1)] = (one_c * yz) + xs;
            m[at(2, 2)] = (one_c * zz) + c;
        }
        self.mul_with_flags(&m, FLAG_ROTATION);
    }

    /// `_math_matrix_frustum`, on arguments already cast to `f32`.
    pub(crate) fn frustum(&mut self, l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) {
        let x = (2.0 * n) / (r - l);
        let y = (2.0 * n) / (t - b);
        let a = (r + l) / (r - l);
        let bb = (t + b) / (t - b);
        let c = -(f + n) / (f - n);
        let d = -(2.0 * f * n) / (f - n);
        let m = [x, 0.0, 0.0, 0.0, 0.0, y, 0.0, 0.0, a, bb, c, -1.0, 0.0, 0.0, d, 0.0];
        self.mul_with_flags(&m, FLAG_PERSPECTIVE);
    }

    /// `_math_matrix_ortho`, on arguments already cast to `f32`.
    pub(crate) fn ortho(&mut self, l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) {
        let mut m = [0.0f32; 16];
        m[0] = 2.0 / (r - l);
        m[12] = -(r + l) / (r - l);
        m[5] = 2.0 / (t - b);
        m[13] = -(t + b) / (t - b);
        m[10] = -2.0 / (f - n);
        m[14] = -(f + n) / (f - n);
        m[15] = 1.0;
        self.mul_with_flags(&m, FLAG_GENERAL_SCALE | FLAG_TRANSLATION);
    }

    /// `_math_matrix_push_copy`: the pushed matrix is analysed first, which can rewrite its
    /// flags; the copy carries them.
    pub(crate) fn analysed_copy(&mut self) -> Self {
        if self.flags & DIRTY != 0 {
            self.analyse();
        }
        *self
    }

    /// `_math_matrix_analyse`.
    fn analyse(&mut self) {
        if self.flags & DIRTY_TYPE != 0 {
            if self.flags & DIRTY_FLAGS != 0 {
                self.analyse_from_scratch();
            } else {
                self.analyse_from_flags();
            }
        }
        if self.flags & DIRTY_INVERSE != 0 {
            if self.invertible() {
                self.flags &= !FLAG_SINGULAR;
            } else {
                self.flags |= FLAG_SINGULAR;
            }
            self.flags &= !DIRTY_INVERSE;
        }
        self.flags &= !(DIRTY_FLAGS | DIRTY_TYPE);
    }

    fn analyse_from_scratch(&mut self) {
        let m = &self.m;
        let mut mask: u32 = 0;
        for (i, v) in m.iter().enumerate() {
            if *v == 0.0 {
                mask |= 1 << i;
            }
        }
        for (i, bit) in [(0, 16), (5, 21), (10, 26), (15, 31)] {
            if m[i] == 1.0 {
                mask |= 1 << bit;
            }
        }
        // Mesa's MASK_* constants: bit i set when m[i] == 0, bit i + 16 when m[i] == 1.
        let zeros = |idx: &[u32]| idx.iter().fold(0u32, |acc, i| acc | 1 << i);
        let ones = |idx: &[u32]| idx.iter().fold(0u32, |acc, i| acc | 1 << (i + 16));
        let no_trx = zeros(&[12, 13, 14]);
        let no_2d_scale = ones(&[0, 5]);
        let identity = ones(&[0, 5, 10, 15]) | zeros(&[1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14]);
        let no_rot_2d = ones(&[10, 15]) | zeros(&[1, 2, 3, 4, 6, 7, 8, 9, 11, 14]);
        let rot_2d = ones(&[10, 15]) | zeros(&[2, 3, 6, 7, 8, 9, 11, 14]);
        let no_rot_3d = ones(&[15]) | zeros(&[1, 2, 3, 4, 6, 7, 8, 9, 11]);
        let rot_3d = ones(&[15]) | zeros(&[3, 7, 11]);
        let perspective = zeros(&[1, 2, 3, 4, 6, 7, 12, 13, 15]);
        let sq = |v: f32| v * v;
        let tol = sq(1e-6);

        let mut flags = self.flags & !FLAGS_GEOMETRY;
        if mask & no_trx != no_trx {
            flags |= FLAG_TRANSLATION;
        }
        let kind;
        if mask == identity {
            kind = Kind::Identity;
        } else if mask & no_rot_2d == no_rot_2d {
            kind = Kind::NoRot2d;
            if mask & no_2d_scale != no_2d_scale {
                flags |= FLAG_GENERAL_SCALE;
            }
        } else if mask & rot_2d == rot_2d {
            let mm = m[0] * m[0] + m[1] * m[1];
            let m4m4 = m[4] * m[4] + m[5] * m[5];
            let mm4 = m[0] * m[4] + m[1] * m[5];
            kind = Kind::Rot2d;
            if sq(mm - 1.0) > tol || sq(m4m4 - 1.0) > tol {
                flags |= FLAG_GENERAL_SCALE;
            }
            flags |= if sq(mm4) > tol { FLAG_GENERAL_3D } else { FLAG_ROTATION };
        } else if mask & no_rot_3d == no_rot_3d {
            kind = Kind::NoRot3d;
            if sq(m[0] - m[5]) < tol && sq(m[0] - m[10]) < tol {
                if sq(m[0] - 1.0) > tol {
                    flags |= FLAG_UNIFORM_SCALE;
                }
            } else {
                flags |= FLAG_GENERAL_SCALE;
            }
        } else if mask & rot_3d == rot_3d {
            let dot3 = |a: usize, b: usize| m[a] * m[b] + m[a + 1] * m[b + 1] + m[a + 2] * m[b + 2];
            let (c1, c2, c3, d1) = (dot3(0, 0), dot3(4, 4), dot3(8, 8), dot3(0, 4));
            kind = Kind::Rot3d;
            if sq(c1 - c2) < tol && sq(c1 - c3) < tol {
                if sq(c1 - 1.0) > tol {
                    flags |= FLAG_UNIFORM_SCALE;
                }
            } else {
                flags |= FLAG_GENERAL_SCALE;
            }
            if sq(d1) < tol {
                // cp = m[0..3] × m[4..7] − m[8..11]
                let cp = [
                    m[1] * m[6] - m[2] * m[5] - m[8],
                    m[2] * m[4] - m[0] * m[6] - m[9],
                    m[0] * m[5] - m[1] * m[4] - m[10],
                ];
                let len2 = cp[0] * cp[0] + cp[1] * cp[1] + cp[2] * cp[2];
                flags |= if len2 < tol { FLAG_ROTATION } else { FLAG_GENERAL_3D };
            } else {
                flags |= FLAG_GENERAL_3D;
            }
        } else if mask & perspective == perspective && m[11] == -1.0 {
            kind = Kind::Perspective;
            flags |= FLAG_GENERAL;
        } else {
            kind = Kind::General;
            flags |= FLAG_GENERAL;
        }
        self.flags = flags;
        self.kind = kind;
    }

    fn analyse_from_flags(&mut self) {
        let m = &self.m;
        let f = self.flags;
        self.kind = if only(f, 0) {
            Kind::Identity
        } else if only(f, FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE) {
            if m[10] == 1.0 && m[14] == 0.0 { Kind::NoRot2d } else { Kind::NoRot3d }
        } else if only(f, FLAGS_3D) {
            if m[8] == 0.0 && m[9] == 0.0 && m[2] == 0.0 && m[6] == 0.0 && m[10] == 1.0 && m[14] == 0.0 {
                Kind::Rot2d
            } else {
                Kind::Rot3d
            }
        } else if m[4] == 0.0
            && m[12] == 0.0
            && m[1] == 0.0
            && m[13] == 0.0
            && m[2] == 0.0
            && m[6] == 0.0
            && m[3] == 0.0
            && m[7] == 0.0
            && m[11] == -1.0
            && m[15] == 0.0
        {
            Kind::Perspective
        } else {
            Kind::General
        };
    }

    /// Whether Mesa's inversion routine for this matrix's type succeeds (`matrix_invert`).
    fn invertible(&self) -> bool {
        let m = &self.m;
        match self.kind {
            Kind::Identity => true,
            Kind::General | Kind::Perspective => invertible_general(m),
            Kind::NoRot3d => !(m[0] == 0.0 || m[5] == 0.0 || m[10] == 0.0),
            Kind::NoRot2d => !(m[0] == 0.0 || m[5] == 0.0),
            Kind::Rot2d | Kind::Rot3d => {
                if !only(self.flags, FLAGS_ANGLE_PRESERVING) {
                    invertible_3d_general(m)
                } else if self.flags & FLAG_UNIFORM_SCALE != 0 {
                    m[0] * m[0] + m[4] * m[4] + m[8] * m[8] != 0.0
                } else {
                    true
                }
            }
        }
    }
}

/// `matmul4`: `a · b`, row by row, each sum left to right.
#[inline]
pub(crate) fn matmul4(a: &[f32; 16], b: &[f32; 16]) -> [f32; 16] {
    let mut p = [0.0f32; 16];
    for i in 0..4 {
        let (ai0, ai1, ai2, ai3) = (a[i], a[4 + i], a[8 + i], a[12 + i]);
        for j in 0..4 {
            p[4 * j + i] = ai0 * b[4 * j] + ai1 * b[4 * j + 1] + ai2 * b[4 * j + 2] + ai3 * b[4 * j + 3];
        }
    }
    p
}

/// `matmul34`: `a · b` for two affine matrices; the last row is set to `0 0 0 1`.
#[inline]
fn matmul34(a: &[f32; 16], b: &[f32; 16]) -> [f32; 16] {
    let mut p = [0.0f32; 16];
    for i in 0..3 {
        let (ai0, ai1, ai2, ai3) = (a[i], a[4 + i], a[8 + i], a[12 + i]);
        for j in 0..3 {
            p[4 * j + i] = ai0 * b[4 * j] + ai1 * b[4 * j + 1] + ai2 * b[4 * j + 2];
        }
        p[12 + i] = ai0 * b[12] + ai1 * b[13] + ai2 * b[14] + ai3;
    }
    p[15] = 1.0;
    p
}

/// The pivot checks of `invert_matrix_general` (Gaussian elimination with partial pivoting):
/// the same eliminations on the left half, so the same exact zeros.
fn invertible_general(m: &[f32; 16]) -> bool {
    let row = |r: usize| [m[r], m[4 + r], m[8 + r], m[12 + r]];
    let (mut r0, mut r1, mut r2, mut r3) = (row(0), row(1), row(2), row(3));
    if r3[0].abs() > r2[0].abs() {
        core::mem::swap(&mut r3, &mut r2);
    }
    if r2[0].abs() > r1[0].abs() {
        core::mem::swap(&mut r2, &mut r1);
    }
    if r1[0].abs() > r0[0].abs() {
        core::mem::swap(&mut r1, &mut r0);
    }
    if r0[0] == 0.0 {
        return false;
    }
    let (m1, m2, m3) = (r1[0] / r0[0], r2[0] / r0[0], r3[0] / r0[0]);
    for k in 1..4 {
        let s = r0[k];
        r1[k] -= m1 * s;
        r2[k] -= m2 * s;
        r3[k] -= m3 * s;
    }
    if r3[1].abs() > r2[1].abs() {
        core::mem::swap(&mut r3, &mut r2);
    }
    if r2[1].abs() > r1[1].abs() {
        core::mem::swap(&mut r2, &mut r1);
    }
    if r1[1] == 0.0 {
        return false;
    }
    let (m2, m3) = (r2[1] / r1[1], r3[1] / r1[1]);
    r2[2] -= m2 * r1[2];
    r3[2] -= m3 * r1[2];
    r2[3] -= m2 * r1[3];
    r3[3] -= m3 * r1[3];
    if r3[2].abs() > r2[2].abs() {
        core::mem::swap(&mut r3, &mut r2);
    }
    if r2[2] == 0.0 {
        return false;
    }
    let m3 = r3[2] / r2[2];
    r3[3] -= m3 * r2[3];
    r3[3] != 0.0
}

/// The determinant test of `invert_matrix_3d_general`, positive and negative terms summed apart.
fn invertible_3d_general(m: &[f32; 16]) -> bool {
    let a = |r: usize, c: usize| m[c * 4 + r];
    let (mut pos, mut neg) = (0.0f32, 0.0f32);
    let terms = [
        a(0, 0) * a(1, 1) * a(2, 2),
        a(1, 0) * a(2, 1) * a(0, 2),
        a(2, 0) * a(0, 1) * a(1, 2),
        -a(2, 0) * a(1, 1) * a(0, 2),
        -a(1, 0) * a(0, 1) * a(2, 2),
        -a(0, 0) * a(2, 1) * a(1, 2),
    ];
    for t in terms {
        if t >= 0.0 {
            pos += t;
        } else {
            neg += t;
        }
    }
    let det = pos + neg;
    // Mesa fails on `fabsf(det) < 1e-25F`, so a NaN determinant counts as invertible.
    det.abs() >= 1e-25 || det.is_nan()
}
