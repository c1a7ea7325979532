// The single-operation benches, written once for both precisions: `benches/peers.rs` includes
// this file in `single` (f32) and in `double` (f64), each of which names the crates' types of
// its precision `fr::`, `gl::` and `uv::`, the float `R`, the group-name `PREFIX` and `w`/`wf`,
// which widen the f32 random inputs to `R`.

pub fn mat4(c: &mut Criterion) {
    let mut rng = Rng(1);
    let pairs: Vec<([R; 16], [R; 16])> = inputs!(rng, INPUTS, |r: &mut Rng| (w(r.general()), w(r.general())));
    let affines: Vec<[R; 16]> = inputs!(rng, INPUTS, |r: &mut Rng| w(r.affine()));
    let vecs: Vec<([R; 16], [R; 4])> =
        inputs!(rng, INPUTS, |r: &mut Rng| (w(r.general()), [wf(r.f()), wf(r.f()), wf(r.f()), 1.0]));

    let fr = |m: &[R; 16]| fr::Mat4::from_cols_array(m);
    let gl = |m: &[R; 16]| gl::Mat4::from_cols_array(m);
    let na = |m: &[R; 16]| nalgebra::Matrix4::<R>::from_column_slice(m);
    let cg = |m: &[R; 16]| -> cgmath::Matrix4<R> { *<&cgmath::Matrix4<R>>::from(m) };
    let uv = |m: &[R; 16]| uv::Mat4::from(*m);
    let eu = |m: &[R; 16]| euclid::default::Transform3D::<R>::from_array(*m);

    macro_rules! each {
        ($group:expr, $data:expr, |$x:ident| $($name:literal => $body:expr),* $(,)?) => {{
            let mut g = settings(c, &format!("{PREFIX}{}", $group));
            $(
                {
                    let data: Vec<_> = $data;
                    run(&mut g, $name, &data, |$x| $body);
                }
            )*
            g.finish();
        }};
    }

    each!("mat4 multiply", pairs.clone(), |p|
        "frames" => fr(&p.0) * fr(&p.1),
        "glam" => gl(&p.0) * gl(&p.1),
        "nalgebra" => na(&p.0) * na(&p.1),
        "cgmath" => cg(&p.0) * cg(&p.1),
        "ultraviolet" => uv(&p.0) * uv(&p.1),
        "euclid" => eu(&p.1).then(&eu(&p.0)),
    );
    each!("mat4 inverse", pairs.clone(), |p|
        "frames" => fr(&p.0).try_inverse().ok(),
        "glam" => gl(&p.0).inverse(),
        "nalgebra" => na(&p.0).try_inverse(),
        "cgmath" => cgmath::SquareMatrix::invert(&cg(&p.0)),
        "ultraviolet" => uv(&p.0).inversed(),
        "euclid" => eu(&p.0).inverse(),
    );
    each!("mat4 transpose", pairs.clone(), |p|
        "frames" => fr(&p.0).transpose(),
        "glam" => gl(&p.0).transpose(),
        "nalgebra" => na(&p.0).transpose(),
        "cgmath" => cgmath::Matrix::transpose(&cg(&p.0)),
        "ultraviolet" => uv(&p.0).transposed(),
    );
    each!("mat4 determinant", pairs.clone(), |p|
        "frames" => fr(&p.0).determinant(),
        "glam" => gl(&p.0).determinant(),
        "nalgebra" => na(&p.0).determinant(),
        "cgmath" => cgmath::SquareMatrix::determinant(&cg(&p.0)),
        "ultraviolet" => uv(&p.0).determinant(),
        "euclid" => eu(&p.0).determinant(),
    );
    each!("mat4 x vec4", vecs.clone(), |p|
        "frames" => fr(&p.0) * fr::Vec4::from_array(p.1),
        "glam" => gl(&p.0) * gl::Vec4::from_array(p.1),
        "nalgebra" => na(&p.0) * nalgebra::Vector4::from_column_slice(&p.1),
        "cgmath" => cg(&p.0) * cgmath::Vector4::from(p.1),
        "ultraviolet" => uv(&p.0) * uv::Vec4::from(p.1),
    );
    each!("affine inverse", affines.clone(), |m|
        "frames" => fr(m).try_inverse_affine().ok(),
        "glam" => gl::Affine::from_mat4(gl(m)).inverse(),
        "nalgebra" => nalgebra::Affine3::from_matrix_unchecked(na(m)).inverse(),
        "cgmath" => cgmath::SquareMatrix::invert(&cg(m)),
        "ultraviolet" => uv(m).inversed(),
        "euclid" => eu(m).inverse(),
    );
}

pub fn mat3(c: &mut Criterion) {
    let mut rng = Rng(7);
    let lin = |r: &mut Rng| -> [R; 9] {
        let m = w(r.general());
        [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]
    };
    let pairs: Vec<([R; 9], [R; 9])> = inputs!(rng, INPUTS, |r: &mut Rng| (lin(r), lin(r)));
    let fr = |m: &[R; 9]| fr::Mat3::from_cols_array(m);
    let gl = |m: &[R; 9]| gl::Mat3::from_cols_array(m);
    let na = |m: &[R; 9]| nalgebra::Matrix3::<R>::from_column_slice(m);
    let cg = |m: &[R; 9]| -> cgmath::Matrix3<R> { *<&cgmath::Matrix3<R>>::from(m) };
    let uv = |m: &[R; 9]| uv::Mat3::from(*m);
    macro_rules! group {
        ($name:literal, |$p:ident| $fr:expr, $gl:expr, $na:expr, $cg:expr, $uv:expr) => {{
            let mut g = settings(c, &format!("{PREFIX}{}", $name));
            run(&mut g, "frames", &pairs, |$p| $fr);
            run(&mut g, "glam", &pairs, |$p| $gl);
            run(&mut g, "nalgebra", &pairs, |$p| $na);
            run(&mut g, "cgmath", &pairs, |$p| $cg);
            run(&mut g, "ultraviolet", &pairs, |$p| $uv);
            g.finish();
        }};
    }
    group!(
        "mat3 multiply",
        |p| fr(&p.0) * fr(&p.1),
        gl(&p.0) * gl(&p.1),
        na(&p.0) * na(&p.1),
        cg(&p.0) * cg(&p.1),
        uv(&p.0) * uv(&p.1)
    );
    group!(
        "mat3 inverse",
        |p| fr(&p.0).try_inverse().ok(),
        gl(&p.0).inverse(),
        na(&p.0).try_inverse(),
        cgmath::SquareMatrix::invert(&cg(&p.0)),
        uv(&p.0).inversed()
    );
    group!(
        "mat3 transpose",
        |p| fr(&p.0).transpose(),
        gl(&p.0).transpose(),
        na(&p.0).transpose(),
        cgmath::Matrix::transpose(&cg(&p.0)),
        uv(&p.0).transposed()
    );
    group!(
        "mat3 determinant",
        |p| fr(&p.0).determinant(),
        gl(&p.0).determinant(),
        na(&p.0).determinant(),
        cgmath::SquareMatrix::determinant(&cg(&p.0)),
        uv(&p.0).determinant()
    );
}

pub fn transforms(c: &mut Criterion) {
    let mut rng = Rng(2);
    let data: Vec<([R; 16], [R; 3])> = inputs!(rng, INPUTS, |r: &mut Rng| (w(r.affine()), w(r.v3())));
    let mut g = settings(c, &format!("{PREFIX}transform point"));
    let fr: Vec<(fr::Transform, fr::Point3)> = data
        .iter()
        .map(|(m, p)| {
            (fr::Transform::try_from_matrix(fr::Mat4::from_cols_array(m)).unwrap(), fr::Point3::from_array(*p))
        })
        .collect();
    run(&mut g, "frames", &fr, |(t, p)| *t * *p);
    let gl: Vec<(gl::Affine, gl::Vec3)> = data
        .iter()
        .map(|(m, p)| (gl::Affine::from_mat4(gl::Mat4::from_cols_array(m)), gl::Vec3::from_array(*p)))
        .collect();
    run(&mut g, "glam", &gl, |(t, p)| t.transform_point3(*p));
    let na: Vec<(nalgebra::Matrix4<R>, nalgebra::Point3<R>)> = data
        .iter()
        .map(|(m, p)| (nalgebra::Matrix4::from_column_slice(m), nalgebra::Point3::from_slice(p)))
        .collect();
    run(&mut g, "nalgebra", &na, |(t, p)| t.transform_point(p));
    let cg: Vec<(cgmath::Matrix4<R>, cgmath::Point3<R>)> =
        data.iter().map(|(m, p)| (*<&cgmath::Matrix4<R>>::from(m), cgmath::Point3::from(*p))).collect();
    run(&mut g, "cgmath", &cg, |(t, p)| cgmath::Transform::transform_point(t, *p));
    let uv: Vec<(uv::Mat4, uv::Vec3)> =
        data.iter().map(|(m, p)| (uv::Mat4::from(*m), uv::Vec3::from(*p))).collect();
    run(&mut g, "ultraviolet", &uv, |(t, p)| t.transform_point3(*p));
    let eu: Vec<(euclid::default::Transform3D<R>, euclid::default::Point3D<R>)> = data
        .iter()
        .map(|(m, p)| {
            (euclid::default::Transform3D::from_array(*m), euclid::default::Point3D::new(p[0], p[1], p[2]))
        })
        .collect();
    run(&mut g, "euclid", &eu, |(t, p)| t.transform_point3d(*p));
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}transform vector"));
    run(&mut g, "frames", &fr, |(t, p)| *t * p.to_vector());
    run(&mut g, "glam", &gl, |(t, p)| t.transform_vector3(*p));
    run(&mut g, "nalgebra", &na, |(t, p)| t.transform_vector(&p.coords));
    run(&mut g, "cgmath", &cg, |(t, p)| {
        cgmath::Transform::transform_vector(t, cgmath::Vector3::new(p.x, p.y, p.z))
    });
    run(&mut g, "ultraviolet", &uv, |(t, p)| t.transform_vec3(*p));
    run(&mut g, "euclid", &eu, |(t, p)| t.transform_vector3d(p.to_vector()));
    g.finish();

    // frames' `Transform` carries its inverse (built with it, kept exact), so inverting one
    // is a swap and composing two is two products; glam's `Affine3A` stores one matrix.
    let mut g = settings(c, &format!("{PREFIX}transform inverse"));
    run(&mut g, "frames", &fr, |(t, _)| t.inverse());
    run(&mut g, "glam", &gl, |(t, _)| t.inverse());
    let na_aff: Vec<nalgebra::Affine3<R>> =
        na.iter().map(|(m, _)| nalgebra::Affine3::from_matrix_unchecked(*m)).collect();
    run(&mut g, "nalgebra", &na_aff, |t| t.inverse());
    run(&mut g, "euclid", &eu, |(t, _)| t.inverse());
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}transform compose"));
    let next = |i: usize| (i + 1) & (INPUTS - 1);
    let fr2: Vec<_> = (0..INPUTS).map(|i| (fr[i].0, fr[next(i)].0)).collect();
    run(&mut g, "frames", &fr2, |(a, b)| *a * *b);
    let gl2: Vec<_> = (0..INPUTS).map(|i| (gl[i].0, gl[next(i)].0)).collect();
    run(&mut g, "glam", &gl2, |(a, b)| *a * *b);
    let na2: Vec<_> = (0..INPUTS).map(|i| (na_aff[i], na_aff[next(i)])).collect();
    run(&mut g, "nalgebra", &na2, |(a, b)| a * b);
    let cg2: Vec<_> = (0..INPUTS).map(|i| (cg[i].0, cg[next(i)].0)).collect();
    run(&mut g, "cgmath", &cg2, |(a, b)| a * b);
    let uv2: Vec<_> = (0..INPUTS).map(|i| (uv[i].0, uv[next(i)].0)).collect();
    run(&mut g, "ultraviolet", &uv2, |(a, b)| *a * *b);
    let eu2: Vec<_> = (0..INPUTS).map(|i| (eu[i].0, eu[next(i)].0)).collect();
    run(&mut g, "euclid", &eu2, |(a, b)| b.then(a));
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}lecture C = T R T^-1"));
    let params: Vec<([R; 3], [R; 3], R)> =
        inputs!(rng, INPUTS, |r: &mut Rng| (w(r.v3()), w(r.axis()), wf(r.f()) * 3.0));
    run(&mut g, "frames", &params, |(p0, u, a)| {
        // the library's constructor for the lecture's C (closed form, with its inverse)
        fr::Transform::try_rotation_about(fr::Vec3::from_array(*u), *a, fr::Point3::from_array(*p0)).unwrap()
    });
    run(&mut g, "glam", &params, |(p0, u, a)| {
        let d = gl::Vec3::from_array(*p0);
        gl::Affine::from_translation(d)
            * gl::Affine::from_axis_angle(gl::Vec3::from_array(*u), *a)
            * gl::Affine::from_translation(-d)
    });
    run(&mut g, "nalgebra", &params, |(p0, u, a)| {
        let d = nalgebra::Vector3::from_column_slice(p0);
        let axis = nalgebra::Unit::new_normalize(nalgebra::Vector3::from_column_slice(u));
        nalgebra::Matrix4::new_translation(&d)
            * nalgebra::Rotation3::from_axis_angle(&axis, *a).to_homogeneous()
            * nalgebra::Matrix4::new_translation(&-d)
    });
    run(&mut g, "cgmath", &params, |(p0, u, a)| {
        let d = cgmath::Vector3::from(*p0);
        cgmath::Matrix4::from_translation(d)
            * cgmath::Matrix4::from_axis_angle(cgmath::Vector3::from(*u), cgmath::Rad(*a))
            * cgmath::Matrix4::from_translation(-d)
    });
    run(&mut g, "ultraviolet", &params, |(p0, u, a)| {
        let d = uv::Vec3::from(*p0);
        let r = uv::Rotor3::from_angle_plane(*a, uv::Bivec3::from_normalized_axis(uv::Vec3::from(*u)));
        uv::Mat4::from_translation(d) * r.into_matrix().into_homogeneous() * uv::Mat4::from_translation(-d)
    });
    run(&mut g, "euclid", &params, |(p0, u, a)| {
        let d = euclid::default::Vector3D::new(p0[0], p0[1], p0[2]);
        let r = euclid::default::Transform3D::rotation(u[0], u[1], u[2], euclid::Angle::radians(*a));
        euclid::default::Transform3D::translation(-d.x, -d.y, -d.z)
            .then(&r)
            .then(&euclid::default::Transform3D::translation(d.x, d.y, d.z))
    });
    g.finish();
}

/// Two axis–angle pairs, a vector and an interpolation parameter.
type QuatInput = ([R; 3], R, [R; 3], R, [R; 3], R);

pub fn quats(c: &mut Criterion) {
    let mut rng = Rng(3);
    let data: Vec<QuatInput> = inputs!(rng, INPUTS, |r: &mut Rng| (
        w(r.axis()),
        wf(r.f()) * 3.0,
        w(r.axis()),
        wf(r.f()) * 3.0,
        w(r.v3()),
        wf(r.f()).abs()
    ));
    let fr: Vec<_> = data
        .iter()
        .map(|d| {
            let a = fr::Quat::try_from_axis_angle(fr::Vec3::from_array(d.0), d.1).unwrap();
            let b = fr::Quat::try_from_axis_angle(fr::Vec3::from_array(d.2), d.3).unwrap();
            (a, b, fr::Vec3::from_array(d.4), d.5, a.to_mat3())
        })
        .collect();
    let gl: Vec<_> = data
        .iter()
        .map(|d| {
            let a = gl::Quat::from_axis_angle(gl::Vec3::from_array(d.0), d.1);
            let b = gl::Quat::from_axis_angle(gl::Vec3::from_array(d.2), d.3);
            (a, b, gl::Vec3::from_array(d.4), d.5, gl::Mat3::from_quat(a))
        })
        .collect();
    let na: Vec<_> = data
        .iter()
        .map(|d| {
            let ax = |v: [R; 3]| nalgebra::Unit::new_normalize(nalgebra::Vector3::from_column_slice(&v));
            let a = nalgebra::UnitQuaternion::from_axis_angle(&ax(d.0), d.1);
            let b = nalgebra::UnitQuaternion::from_axis_angle(&ax(d.2), d.3);
            (a, b, nalgebra::Vector3::from_column_slice(&d.4), d.5, a.to_rotation_matrix())
        })
        .collect();
    let cg: Vec<_> = data
        .iter()
        .map(|d| {
            use cgmath::Rotation3;
            let a = cgmath::Quaternion::from_axis_angle(cgmath::Vector3::from(d.0), cgmath::Rad(d.1));
            let b = cgmath::Quaternion::from_axis_angle(cgmath::Vector3::from(d.2), cgmath::Rad(d.3));
            (a, b, cgmath::Vector3::from(d.4), d.5, cgmath::Matrix3::from(a))
        })
        .collect();
    let uv: Vec<_> = data
        .iter()
        .map(|d| {
            let r = |v: [R; 3], t: R| {
                uv::Rotor3::from_angle_plane(t, uv::Bivec3::from_normalized_axis(uv::Vec3::from(v)))
            };
            let a = r(d.0, d.1);
            (a, r(d.2, d.3), uv::Vec3::from(d.4), d.5, a.into_matrix())
        })
        .collect();
    let eu: Vec<_> = data
        .iter()
        .map(|d| {
            let r = |v: [R; 3], t: R| {
                euclid::default::Rotation3D::around_axis(
                    euclid::default::Vector3D::new(v[0], v[1], v[2]),
                    euclid::Angle::radians(t),
                )
            };
            (r(d.0, d.1), r(d.2, d.3), euclid::default::Vector3D::new(d.4[0], d.4[1], d.4[2]), d.5)
        })
        .collect();

    let mut g = settings(c, &format!("{PREFIX}quat multiply"));
    run(&mut g, "frames", &fr, |d| d.0 * d.1);
    run(&mut g, "glam", &gl, |d| d.0 * d.1);
    run(&mut g, "nalgebra", &na, |d| d.0 * d.1);
    run(&mut g, "cgmath", &cg, |d| d.0 * d.1);
    run(&mut g, "ultraviolet", &uv, |d| d.0 * d.1);
    run(&mut g, "euclid", &eu, |d| d.1.then(&d.0));
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}quat x vec3"));
    run(&mut g, "frames", &fr, |d| d.0 * d.2);
    run(&mut g, "glam", &gl, |d| d.0 * d.2);
    run(&mut g, "nalgebra", &na, |d| d.0 * d.2);
    run(&mut g, "cgmath", &cg, |d| d.0 * d.2);
    run(&mut g, "ultraviolet", &uv, |d| d.0 * d.2);
    run(&mut g, "euclid", &eu, |d| d.0.transform_vector3d(d.2));
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}quat from axis-angle"));
    run(&mut g, "frames", &data, |d| fr::Quat::try_from_axis_angle(fr::Vec3::from_array(d.0), d.1).ok());
    run(&mut g, "glam", &data, |d| gl::Quat::from_axis_angle(gl::Vec3::from_array(d.0), d.1));
    run(&mut g, "nalgebra", &data, |d| {
        nalgebra::UnitQuaternion::from_axis_angle(
            &nalgebra::Unit::new_normalize(nalgebra::Vector3::from_column_slice(&d.0)),
            d.1,
        )
    });
    run(&mut g, "cgmath", &data, |d| {
        <cgmath::Quaternion<R> as cgmath::Rotation3>::from_axis_angle(
            cgmath::Vector3::from(d.0),
            cgmath::Rad(d.1),
        )
    });
    run(&mut g, "ultraviolet", &data, |d| {
        uv::Rotor3::from_angle_plane(d.1, uv::Bivec3::from_normalized_axis(uv::Vec3::from(d.0)))
    });
    run(&mut g, "euclid", &data, |d| {
        euclid::default::Rotation3D::around_axis(
            euclid::default::Vector3D::new(d.0[0], d.0[1], d.0[2]),
            euclid::Angle::radians(d.1),
        )
    });
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}quat to mat3"));
    run(&mut g, "frames", &fr, |d| d.0.to_mat3());
    run(&mut g, "glam", &gl, |d| gl::Mat3::from_quat(d.0));
    run(&mut g, "nalgebra", &na, |d| d.0.to_rotation_matrix());
    run(&mut g, "cgmath", &cg, |d| cgmath::Matrix3::from(d.0));
    run(&mut g, "ultraviolet", &uv, |d| d.0.into_matrix());
    run(&mut g, "euclid", &eu, |d| d.0.to_transform());
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}quat from mat3"));
    run(&mut g, "frames", &fr, |d| fr::Quat::try_from_mat3(d.4).ok());
    run(&mut g, "glam", &gl, |d| gl::Quat::from_mat3(&d.4));
    run(&mut g, "nalgebra", &na, |d| nalgebra::UnitQuaternion::from_rotation_matrix(&d.4));
    run(&mut g, "cgmath", &cg, |d| cgmath::Quaternion::from(d.4));
    run(&mut g, "ultraviolet", &uv, |d| d.4.into_rotor3());
    g.finish();

    let mut g = settings(c, &format!("{PREFIX}quat slerp"));
    run(&mut g, "frames", &fr, |d| d.0.slerp(d.1, d.3));
    run(&mut g, "glam", &gl, |d| d.0.slerp(d.1, d.3));
    run(&mut g, "nalgebra", &na, |d| d.0.try_slerp(&d.1, d.3, 1e-6));
    run(&mut g, "cgmath", &cg, |d| d.0.slerp(d.1, d.3));
    run(&mut g, "ultraviolet", &uv, |d| ultraviolet::Slerp::slerp(&d.0, d.1, d.3));
    run(&mut g, "euclid", &eu, |d| d.0.slerp(&d.1, d.3));
    g.finish();
}

pub fn vectors(c: &mut Criterion) {
    let mut rng = Rng(4);
    let data: Vec<([R; 3], [R; 3])> = inputs!(rng, INPUTS, |r: &mut Rng| (w(r.v3()), w(r.v3())));
    let fr: Vec<_> = data.iter().map(|(a, b)| (fr::Vec3::from_array(*a), fr::Vec3::from_array(*b))).collect();
    let gl: Vec<_> = data.iter().map(|(a, b)| (gl::Vec3::from_array(*a), gl::Vec3::from_array(*b))).collect();
    let na: Vec<_> = data
        .iter()
        .map(|(a, b)| (nalgebra::Vector3::from_column_slice(a), nalgebra::Vector3::from_column_slice(b)))
        .collect();
    let cg: Vec<_> =
        data.iter().map(|(a, b)| (cgmath::Vector3::from(*a), cgmath::Vector3::from(*b))).collect();
    let uv: Vec<_> = data.iter().map(|(a, b)| (uv::Vec3::from(*a), uv::Vec3::from(*b))).collect();
    let eu: Vec<_> = data
        .iter()
        .map(|(a, b)| {
            (
                euclid::default::Vector3D::new(a[0], a[1], a[2]),
                euclid::default::Vector3D::new(b[0], b[1], b[2]),
            )
        })
        .collect();
    use cgmath::InnerSpace;
    macro_rules! vec_group {
        ($name:literal, |$a:ident, $b:ident| fr: $f:expr, gl: $g:expr, na: $n:expr, cg: $c:expr, uv: $u:expr, eu: $e:expr) => {{
            let mut g = settings(c, &format!("{PREFIX}{}", $name));
            run(&mut g, "frames", &fr, |&($a, $b)| $f);
            run(&mut g, "glam", &gl, |&($a, $b)| $g);
            run(&mut g, "nalgebra", &na, |($a, $b)| $n);
            run(&mut g, "cgmath", &cg, |&($a, $b)| $c);
            run(&mut g, "ultraviolet", &uv, |&($a, $b)| $u);
            run(&mut g, "euclid", &eu, |&($a, $b)| $e);
            g.finish();
        }};
    }
    vec_group!("vec3 dot", |a, b| fr: a.dot(b), gl: a.dot(b), na: a.dot(b), cg: a.dot(b), uv: a.dot(b), eu: a.dot(b));
    vec_group!("vec3 cross", |a, b| fr: a.cross(b), gl: a.cross(b), na: a.cross(b), cg: a.cross(b), uv: a.cross(b), eu: a.cross(b));
    vec_group!("vec3 length", |a, _b| fr: a.length(), gl: a.length(), na: a.norm(), cg: a.magnitude(), uv: a.mag(), eu: a.length());
    vec_group!("vec3 normalize", |a, _b| fr: a.try_normalize().ok(), gl: a.normalize(), na: a.normalize(), cg: a.normalize(), uv: a.normalized(), eu: a.normalize());
}
