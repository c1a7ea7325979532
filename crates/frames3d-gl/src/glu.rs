//! GLU's `gluPerspective` and `gluLookAt` (`libutil/project.c`), in their own precisions.

/// The matrix `gluPerspective` multiplies in (column-major, `f64`), or `None` where GLU
/// returns without doing anything.
pub(super) fn perspective(fovy: f64, aspect: f64, z_near: f64, z_far: f64) -> Option<[f64; 16]> {
    let radians = fovy / 2.0 * core::f64::consts::PI / 180.0;
    let delta_z = z_far - z_near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cotangent = radians.cos() / sine;
    let mut m = [0.0f64; 16];
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * z_near * z_far / delta_z;
    Some(m)
}

/// GLU's `normalize`: the length is taken in `double` and rounded back; a zero vector stays.
fn normalize(v: &mut [f32; 3]) {
    let r = ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt() as f32;
    if r == 0.0 {
        return;
    }
    for x in v.iter_mut() {
        *x /= r;
    }
}

fn cross(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The rotation `gluLookAt` passes to `glMultMatrixf` (column-major).
pub(super) fn look_at_rotation(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> [f32; 16] {
    let mut forward = [(center[0] - eye[0]) as f32, (center[1] - eye[1]) as f32, (center[2] - eye[2]) as f32];
    let up = [up[0] as f32, up[1] as f32, up[2] as f32];
    normalize(&mut forward);
    let mut side = cross(&forward, &up);
    normalize(&mut side);
    let up = cross(&side, &forward);
    let mut m = super::mesa::IDENTITY;
    // m[col][row] in GLU's 4×4 array: rows are side, up, −forward.
    for i in 0..3 {
        m[4 * i] = side[i];
        m[4 * i + 1] = up[i];
        m[4 * i + 2] = -forward[i];
    }
    m
}
