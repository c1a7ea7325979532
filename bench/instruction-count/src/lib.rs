//! One exported function per operation, values in memory and results stored, for counting
//! each crate's instructions on aarch64 and x86-64 (`f_*` frames3d, `g_*` glam; `Transform` has no glam
//! counterpart: compare its rows with the `affine3a` ones). Kept one line each: not rustfmt'd.
use frames3d as f;

#[no_mangle] pub extern "C" fn f_mat4_mul_vec4(m: &f::Mat4, v: &f::Vec4, o: &mut f::Vec4) { *o = *m * *v }
#[no_mangle] pub extern "C" fn g_mat4_mul_vec4(m: &glam::Mat4, v: &glam::Vec4, o: &mut glam::Vec4) { *o = *m * *v }
#[no_mangle] pub extern "C" fn f_mat4_mul(a: &f::Mat4, b: &f::Mat4, o: &mut f::Mat4) { *o = *a * *b }
#[no_mangle] pub extern "C" fn g_mat4_mul(a: &glam::Mat4, b: &glam::Mat4, o: &mut glam::Mat4) { *o = *a * *b }
#[no_mangle] pub extern "C" fn f_mat4_point(m: &f::Mat4, p: &f::Point3, o: &mut f::Point3) { *o = m.transform_point(*p) }
#[no_mangle] pub extern "C" fn g_mat4_point(m: &glam::Mat4, p: &glam::Vec3, o: &mut glam::Vec3) { *o = m.transform_point3(*p) }
#[no_mangle] pub extern "C" fn f_mat4_vector(m: &f::Mat4, p: &f::Vec3, o: &mut f::Vec3) { *o = m.transform_vector(*p) }
#[no_mangle] pub extern "C" fn g_mat4_vector(m: &glam::Mat4, p: &glam::Vec3, o: &mut glam::Vec3) { *o = m.transform_vector3(*p) }
#[no_mangle] pub extern "C" fn f_quat_mul(a: &f::Quat, b: &f::Quat, o: &mut f::Quat) { *o = *a * *b }
#[no_mangle] pub extern "C" fn g_quat_mul(a: &glam::Quat, b: &glam::Quat, o: &mut glam::Quat) { *o = *a * *b }
#[no_mangle] pub extern "C" fn f_quat_conjugate(a: &f::Quat, o: &mut f::Quat) { *o = a.conjugate() }
#[no_mangle] pub extern "C" fn g_quat_conjugate(a: &glam::Quat, o: &mut glam::Quat) { *o = a.conjugate() }
#[no_mangle] pub extern "C" fn f_mat4_transpose(m: &f::Mat4, o: &mut f::Mat4) { *o = m.transpose() }
#[no_mangle] pub extern "C" fn g_mat4_transpose(m: &glam::Mat4, o: &mut glam::Mat4) { *o = m.transpose() }
#[no_mangle] pub extern "C" fn f_affine_mul(a: &f::Transform, b: &f::Transform, o: &mut f::Transform) { *o = *a * *b }
#[no_mangle] pub extern "C" fn f_transform_point(t: &f::Transform, p: &f::Point3, o: &mut f::Point3) { *o = t.transform_point(*p) }
#[no_mangle] pub extern "C" fn f_affine3a_mul(a: &f::Affine3A, b: &f::Affine3A, o: &mut f::Affine3A) { *o = *a * *b }
#[no_mangle] pub extern "C" fn g_affine3a_mul(a: &glam::Affine3A, b: &glam::Affine3A, o: &mut glam::Affine3A) { *o = *a * *b }
#[no_mangle] pub extern "C" fn f_affine3a_point(t: &f::Affine3A, p: &f::Point3, o: &mut f::Point3) { *o = t.transform_point(*p) }
#[no_mangle] pub extern "C" fn g_affine3a_point(t: &glam::Affine3A, p: &glam::Vec3, o: &mut glam::Vec3) { *o = t.transform_point3(*p) }
#[no_mangle] pub extern "C" fn f_vec3a_cross(a: &f::Vec3A, b: &f::Vec3A, o: &mut f::Vec3A) { *o = a.cross(*b) }
#[no_mangle] pub extern "C" fn g_vec3a_cross(a: &glam::Vec3A, b: &glam::Vec3A, o: &mut glam::Vec3A) { *o = a.cross(*b) }
#[no_mangle] pub extern "C" fn f_vec3a_dot(a: &f::Vec3A, b: &f::Vec3A, o: &mut f32) { *o = a.dot(*b) }
#[no_mangle] pub extern "C" fn g_vec3a_dot(a: &glam::Vec3A, b: &glam::Vec3A, o: &mut f32) { *o = a.dot(*b) }
#[no_mangle] pub extern "C" fn f_affine3a_point3a(t: &f::Affine3A, p: &f::Point3A, o: &mut f::Point3A) { *o = t.transform_point3a(*p) }
#[no_mangle] pub extern "C" fn g_affine3a_point3a(t: &glam::Affine3A, p: &glam::Vec3A, o: &mut glam::Vec3A) { *o = t.transform_point3a(*p) }
#[no_mangle] pub extern "C" fn f_affine3a_vector3a(t: &f::Affine3A, p: &f::Vec3A, o: &mut f::Vec3A) { *o = t.transform_vector3a(*p) }
#[no_mangle] pub extern "C" fn g_affine3a_vector3a(t: &glam::Affine3A, p: &glam::Vec3A, o: &mut glam::Vec3A) { *o = t.transform_vector3a(*p) }
#[no_mangle] pub extern "C" fn f_mat3_mul(a: &f::Mat3, b: &f::Mat3, o: &mut f::Mat3) { *o = *a * *b }
#[no_mangle] pub extern "C" fn g_mat3_mul(a: &glam::Mat3, b: &glam::Mat3, o: &mut glam::Mat3) { *o = *a * *b }
#[no_mangle] pub extern "C" fn f_mat3_mul_vec3(m: &f::Mat3, v: &f::Vec3, o: &mut f::Vec3) { *o = *m * *v }
#[no_mangle] pub extern "C" fn g_mat3_mul_vec3(m: &glam::Mat3, v: &glam::Vec3, o: &mut glam::Vec3) { *o = *m * *v }
#[no_mangle] pub extern "C" fn f_mat3_transpose(m: &f::Mat3, o: &mut f::Mat3) { *o = m.transpose() }
#[no_mangle] pub extern "C" fn g_mat3_transpose(m: &glam::Mat3, o: &mut glam::Mat3) { *o = m.transpose() }
#[no_mangle] pub extern "C" fn f_mat3_determinant(m: &f::Mat3, o: &mut f32) { *o = m.determinant() }
#[no_mangle] pub extern "C" fn g_mat3_determinant(m: &glam::Mat3, o: &mut f32) { *o = m.determinant() }
#[no_mangle] pub extern "C" fn f_mat4_determinant(m: &f::Mat4, o: &mut f32) { *o = m.determinant() }
#[no_mangle] pub extern "C" fn g_mat4_determinant(m: &glam::Mat4, o: &mut f32) { *o = m.determinant() }
#[no_mangle] pub extern "C" fn f_quat_mul_vec3(q: &f::Quat, v: &f::Vec3, o: &mut f::Vec3) { *o = *q * *v }
#[no_mangle] pub extern "C" fn g_quat_mul_vec3(q: &glam::Quat, v: &glam::Vec3, o: &mut glam::Vec3) { *o = *q * *v }
#[no_mangle] pub extern "C" fn f_vec3a_normalize_or_zero(v: &f::Vec3A, o: &mut f::Vec3A) { *o = v.normalize_or_zero() }
#[no_mangle] pub extern "C" fn g_vec3a_normalize_or_zero(v: &glam::Vec3A, o: &mut glam::Vec3A) { *o = v.normalize_or_zero() }
// The inverses: frames3d's checked ones (a fallback where they refuse) against glam's, which
// check nothing; their rare paths are calls out (`†` in count.sh's table).
#[no_mangle] pub extern "C" fn f_mat4_inverse(m: &f::Mat4, o: &mut f::Mat4) { *o = m.inverse_or(f::Mat4::ZERO) }
#[no_mangle] pub extern "C" fn g_mat4_inverse(m: &glam::Mat4, o: &mut glam::Mat4) { *o = m.inverse() }
#[no_mangle] pub extern "C" fn f_mat3_inverse(m: &f::Mat3, o: &mut f::Mat3) { *o = m.inverse_or(f::Mat3::ZERO) }
#[no_mangle] pub extern "C" fn g_mat3_inverse(m: &glam::Mat3, o: &mut glam::Mat3) { *o = m.inverse() }
#[no_mangle] pub extern "C" fn f_affine3a_inverse(a: &f::Affine3A, o: &mut f::Affine3A) { *o = a.try_inverse().unwrap_or(f::Affine3A::IDENTITY) }
#[no_mangle] pub extern "C" fn g_affine3a_inverse(a: &glam::Affine3A, o: &mut glam::Affine3A) { *o = a.inverse() }
// glam given frames3d's first test (as the `checked` rows of bench/examples/interleaved.rs): det²
// against the cube of the squares' sum, an `Option` result.
fn glam_inverse3(x: glam::Vec3A, y: glam::Vec3A, z: glam::Vec3A) -> Option<glam::Mat3A> {
    let (t0, t1, t2) = (y.cross(z), z.cross(x), x.cross(y));
    let det = z.dot(t2);
    let f = x.length_squared() + y.length_squared() + z.length_squared();
    let bound = 2.0 * (8.0 * f32::EPSILON).powi(2) / 27.0 * (f * f * f) + f32::MIN_POSITIVE * 67_108_864.0;
    (det * det > bound).then(|| {
        let r = glam::Vec3A::splat(det.recip());
        glam::Mat3A::from_cols(t0 * r, t1 * r, t2 * r).transpose()
    })
}
#[no_mangle] pub extern "C" fn g_mat3_inverse_checked(m: &glam::Mat3, o: &mut glam::Mat3) {
    *o = glam_inverse3(m.x_axis.into(), m.y_axis.into(), m.z_axis.into()).map_or(glam::Mat3::ZERO, glam::Mat3::from)
}
#[no_mangle] pub extern "C" fn g_affine3a_inverse_checked(a: &glam::Affine3A, o: &mut glam::Affine3A) {
    let inv = glam_inverse3(a.matrix3.x_axis, a.matrix3.y_axis, a.matrix3.z_axis).and_then(|matrix3| {
        let translation = -(matrix3 * a.translation);
        translation.is_finite().then_some(glam::Affine3A { matrix3, translation })
    });
    *o = inv.unwrap_or(glam::Affine3A::IDENTITY)
}
// A batch of n points: the loop's body is what counts (read it in the disassembly; the table's
// figure is the whole function, loop, alias check and tail).
#[no_mangle] pub unsafe extern "C" fn f_mat4_points(m: &f::Mat4, src: *const [f32; 3], dst: *mut [f32; 3], n: usize) { unsafe { m.transform_points(core::slice::from_raw_parts(src, n), core::slice::from_raw_parts_mut(dst, n)); } }
#[no_mangle] pub unsafe extern "C" fn g_mat4_points(m: &glam::Mat4, src: *const glam::Vec3, dst: *mut glam::Vec3, n: usize) { for (o, p) in unsafe { core::slice::from_raw_parts_mut(dst, n).iter_mut().zip(core::slice::from_raw_parts(src, n)) } { *o = m.transform_point3(*p) } }
// Quaternions: of a rotation matrix (frames3d's checked, normalised; glam's trusts the input) and slerp.
#[no_mangle] pub extern "C" fn f_quat_from_mat3(m: &f::Mat3, o: &mut f::Quat) { *o = f::Quat::try_from_mat3(*m).unwrap_or(f::Quat::IDENTITY) }
#[no_mangle] pub extern "C" fn g_quat_from_mat3(m: &glam::Mat3, o: &mut glam::Quat) { *o = glam::Quat::from_mat3(m) }
#[no_mangle] pub extern "C" fn f_quat_slerp(a: &f::Quat, b: &f::Quat, t: f32, o: &mut f::Quat) { *o = a.slerp(*b, t) }
#[no_mangle] pub extern "C" fn g_quat_slerp(a: &glam::Quat, b: &glam::Quat, t: f32, o: &mut glam::Quat) { *o = a.slerp(*b, t) }
#[no_mangle] pub extern "C" fn f_rotation_about(axis: &f::Vec3, angle: f32, p: &f::Point3, o: &mut f::Transform) { *o = f::Transform::try_rotation_about(*axis, angle, *p).unwrap_or(f::Transform::IDENTITY) }
