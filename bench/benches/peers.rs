//! frames against glam, nalgebra, cgmath, ultraviolet and euclid: the same operations on the
//! same random inputs, x86-64 baseline (no target-cpu=native), criterion.
//!
//! `cargo bench --manifest-path bench/Cargo.toml` runs the short setting (a few minutes on two
//! cores); `FRAMES_BENCH=full` runs longer measurements. `bench/report.py` turns criterion's
//! output into the table and chart of `docs/benchmarks.md`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{
    BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main, measurement::WallTime,
};

/// How many distinct inputs each single-operation bench cycles through.
const INPUTS: usize = 1024;

/// xorshift64*, so every crate sees the same numbers.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn f(&mut self) -> f32 {
        ((self.next() >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    }
    fn v3(&mut self) -> [f32; 3] {
        [self.f(), self.f(), self.f()]
    }
    fn axis(&mut self) -> [f32; 3] {
        loop {
            let v = self.v3();
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 {
                return v.map(|c| c / n);
            }
        }
    }
    /// A well-conditioned affine matrix: rotation · scale + shift, column-major.
    fn affine(&mut self) -> [f32; 16] {
        let q = frames::Quat::from_axis_angle(frames::Vec3::from_array(self.axis()), self.f() * 3.0).unwrap();
        let r = q.to_mat3().to_cols_array();
        let s = [1.0 + self.f().abs(), 1.0 + self.f().abs(), 1.0 + self.f().abs()];
        let t = self.v3().map(|c| c * 10.0);
        [
            r[0] * s[0],
            r[1] * s[0],
            r[2] * s[0],
            0.0,
            r[3] * s[1],
            r[4] * s[1],
            r[5] * s[1],
            0.0,
            r[6] * s[2],
            r[7] * s[2],
            r[8] * s[2],
            0.0,
            t[0],
            t[1],
            t[2],
            1.0,
        ]
    }
    /// A general invertible 4×4 (affine plus a perspective row).
    fn general(&mut self) -> [f32; 16] {
        let mut m = self.affine();
        m[3] = self.f() * 0.1;
        m[7] = self.f() * 0.1;
        m[11] = self.f() * 0.1;
        m
    }
}

/// A group with the short or the full measurement setting.
fn settings<'a>(c: &'a mut Criterion, name: &str) -> BenchmarkGroup<'a, WallTime> {
    let full = std::env::var("FRAMES_BENCH").is_ok_and(|v| v == "full");
    let mut g = c.benchmark_group(name);
    if full {
        g.warm_up_time(Duration::from_secs(2)).measurement_time(Duration::from_secs(5)).sample_size(100);
    } else {
        g.warm_up_time(Duration::from_millis(300))
            .measurement_time(Duration::from_millis(700))
            .sample_size(30);
    }
    g
}

/// Benches `op` over `inputs` cyclically under the name `crate_name`.
///
/// The result goes to `std::hint::black_box` and the routine returns `()`: criterion reads a
/// returned value back with volatile loads, one per scalar field, which costs sixteen loads
/// for a `[[f32; 4]; 4]` matrix but four for a matrix of SIMD vectors, and would bill that
/// difference to the operation.
fn run<I, O>(g: &mut BenchmarkGroup<'_, WallTime>, crate_name: &str, inputs: &[I], op: impl Fn(&I) -> O) {
    g.bench_function(crate_name, |b| {
        let mut i = 0usize;
        b.iter(|| {
            i = (i + 1) & (INPUTS - 1);
            black_box(op(black_box(&inputs[i])));
        })
    });
}

macro_rules! inputs {
    ($rng:ident, $n:expr, $f:expr) => {
        (0..$n).map(|_| $f(&mut $rng)).collect::<Vec<_>>()
    };
}

fn mat4(c: &mut Criterion) {
    let mut rng = Rng(1);
    let pairs: Vec<([f32; 16], [f32; 16])> = inputs!(rng, INPUTS, |r: &mut Rng| (r.general(), r.general()));
    let affines: Vec<[f32; 16]> = inputs!(rng, INPUTS, |r: &mut Rng| r.affine());
    let vecs: Vec<([f32; 16], [f32; 4])> =
        inputs!(rng, INPUTS, |r: &mut Rng| (r.general(), [r.f(), r.f(), r.f(), 1.0]));

    let fr = |m: &[f32; 16]| frames::Mat4::from_cols_array(*m);
    let gl = |m: &[f32; 16]| glam::Mat4::from_cols_array(m);
    let na = |m: &[f32; 16]| nalgebra::Matrix4::<f32>::from_column_slice(m);
    let cg = |m: &[f32; 16]| -> cgmath::Matrix4<f32> { *<&cgmath::Matrix4<f32>>::from(m) };
    let uv = |m: &[f32; 16]| ultraviolet::Mat4::from(*m);
    let eu = |m: &[f32; 16]| euclid::default::Transform3D::<f32>::from_array(*m);

    macro_rules! each {
        ($group:expr, $data:expr, |$x:ident| $($name:literal => $body:expr),* $(,)?) => {{
            let mut g = settings(c, $group);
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
        "frames" => fr(&p.0).inverse().ok(),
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
        "frames" => fr(&p.0) * frames::Vec4::from_array(p.1),
        "glam" => gl(&p.0) * glam::Vec4::from_array(p.1),
        "nalgebra" => na(&p.0) * nalgebra::Vector4::from_column_slice(&p.1),
        "cgmath" => cg(&p.0) * cgmath::Vector4::from(p.1),
        "ultraviolet" => uv(&p.0) * ultraviolet::Vec4::from(p.1),
    );
    each!("affine inverse", affines.clone(), |m|
        "frames" => fr(m).inverse_affine().ok(),
        "glam" => glam::Affine3A::from_mat4(gl(m)).inverse(),
        "nalgebra" => nalgebra::Affine3::from_matrix_unchecked(na(m)).inverse(),
        "cgmath" => cgmath::SquareMatrix::invert(&cg(m)),
        "ultraviolet" => uv(m).inversed(),
        "euclid" => eu(m).inverse(),
    );
}

fn mat3(c: &mut Criterion) {
    let mut rng = Rng(7);
    let lin = |r: &mut Rng| -> [f32; 9] {
        let m = r.general();
        [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]
    };
    let pairs: Vec<([f32; 9], [f32; 9])> = inputs!(rng, INPUTS, |r: &mut Rng| (lin(r), lin(r)));
    let fr = |m: &[f32; 9]| frames::Mat3::from_cols_array(*m);
    let gl = |m: &[f32; 9]| glam::Mat3::from_cols_array(m);
    let na = |m: &[f32; 9]| nalgebra::Matrix3::<f32>::from_column_slice(m);
    let cg = |m: &[f32; 9]| -> cgmath::Matrix3<f32> { *<&cgmath::Matrix3<f32>>::from(m) };
    let uv = |m: &[f32; 9]| ultraviolet::Mat3::from(*m);
    macro_rules! group {
        ($name:literal, |$p:ident| $fr:expr, $gl:expr, $na:expr, $cg:expr, $uv:expr) => {{
            let mut g = settings(c, $name);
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
        |p| fr(&p.0).inverse().ok(),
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

fn transforms(c: &mut Criterion) {
    let mut rng = Rng(2);
    let data: Vec<([f32; 16], [f32; 3])> = inputs!(rng, INPUTS, |r: &mut Rng| (r.affine(), r.v3()));
    let mut g = settings(c, "transform point");
    let fr: Vec<(frames::Transform, frames::Point3)> = data
        .iter()
        .map(|(m, p)| {
            (
                frames::Transform::from_matrix(frames::Mat4::from_cols_array(*m)).unwrap(),
                frames::Point3::from_array(*p),
            )
        })
        .collect();
    run(&mut g, "frames", &fr, |(t, p)| *t * *p);
    let gl: Vec<(glam::Affine3A, glam::Vec3)> = data
        .iter()
        .map(|(m, p)| (glam::Affine3A::from_mat4(glam::Mat4::from_cols_array(m)), glam::Vec3::from_array(*p)))
        .collect();
    run(&mut g, "glam", &gl, |(t, p)| t.transform_point3(*p));
    let na: Vec<(nalgebra::Matrix4<f32>, nalgebra::Point3<f32>)> = data
        .iter()
        .map(|(m, p)| (nalgebra::Matrix4::from_column_slice(m), nalgebra::Point3::from_slice(p)))
        .collect();
    run(&mut g, "nalgebra", &na, |(t, p)| t.transform_point(p));
    let cg: Vec<(cgmath::Matrix4<f32>, cgmath::Point3<f32>)> =
        data.iter().map(|(m, p)| (*<&cgmath::Matrix4<f32>>::from(m), cgmath::Point3::from(*p))).collect();
    run(&mut g, "cgmath", &cg, |(t, p)| cgmath::Transform::transform_point(t, *p));
    let uv: Vec<(ultraviolet::Mat4, ultraviolet::Vec3)> =
        data.iter().map(|(m, p)| (ultraviolet::Mat4::from(*m), ultraviolet::Vec3::from(*p))).collect();
    run(&mut g, "ultraviolet", &uv, |(t, p)| t.transform_point3(*p));
    let eu: Vec<(euclid::default::Transform3D<f32>, euclid::default::Point3D<f32>)> = data
        .iter()
        .map(|(m, p)| {
            (euclid::default::Transform3D::from_array(*m), euclid::default::Point3D::new(p[0], p[1], p[2]))
        })
        .collect();
    run(&mut g, "euclid", &eu, |(t, p)| t.transform_point3d(*p));
    g.finish();

    let mut g = settings(c, "transform vector");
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
    let mut g = settings(c, "transform inverse");
    run(&mut g, "frames", &fr, |(t, _)| t.inverse());
    run(&mut g, "glam", &gl, |(t, _)| t.inverse());
    let na_aff: Vec<nalgebra::Affine3<f32>> =
        na.iter().map(|(m, _)| nalgebra::Affine3::from_matrix_unchecked(*m)).collect();
    run(&mut g, "nalgebra", &na_aff, |t| t.inverse());
    run(&mut g, "euclid", &eu, |(t, _)| t.inverse());
    g.finish();

    let mut g = settings(c, "transform compose");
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

    let mut g = settings(c, "lecture C = T R T^-1");
    let params: Vec<([f32; 3], [f32; 3], f32)> =
        inputs!(rng, INPUTS, |r: &mut Rng| (r.v3(), r.axis(), r.f() * 3.0));
    run(&mut g, "frames", &params, |(p0, u, a)| {
        // the library's constructor for the lecture's C (closed form, with its inverse)
        frames::Transform::rotation_about(*a, frames::Vec3::from_array(*u), frames::Point3::from_array(*p0))
            .unwrap()
    });
    run(&mut g, "glam", &params, |(p0, u, a)| {
        let d = glam::Vec3::from_array(*p0);
        glam::Affine3A::from_translation(d)
            * glam::Affine3A::from_axis_angle(glam::Vec3::from_array(*u), *a)
            * glam::Affine3A::from_translation(-d)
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
        let d = ultraviolet::Vec3::from(*p0);
        let r = ultraviolet::Rotor3::from_angle_plane(
            *a,
            ultraviolet::Bivec3::from_normalized_axis(ultraviolet::Vec3::from(*u)),
        );
        ultraviolet::Mat4::from_translation(d)
            * r.into_matrix().into_homogeneous()
            * ultraviolet::Mat4::from_translation(-d)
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
type QuatInput = ([f32; 3], f32, [f32; 3], f32, [f32; 3], f32);

fn quats(c: &mut Criterion) {
    let mut rng = Rng(3);
    let data: Vec<QuatInput> = inputs!(rng, INPUTS, |r: &mut Rng| (
        r.axis(),
        r.f() * 3.0,
        r.axis(),
        r.f() * 3.0,
        r.v3(),
        r.f().abs()
    ));
    let fr: Vec<_> = data
        .iter()
        .map(|d| {
            let a = frames::Quat::from_axis_angle(frames::Vec3::from_array(d.0), d.1).unwrap();
            let b = frames::Quat::from_axis_angle(frames::Vec3::from_array(d.2), d.3).unwrap();
            (a, b, frames::Vec3::from_array(d.4), d.5, a.to_mat3())
        })
        .collect();
    let gl: Vec<_> = data
        .iter()
        .map(|d| {
            let a = glam::Quat::from_axis_angle(glam::Vec3::from_array(d.0), d.1);
            let b = glam::Quat::from_axis_angle(glam::Vec3::from_array(d.2), d.3);
            (a, b, glam::Vec3::from_array(d.4), d.5, glam::Mat3::from_quat(a))
        })
        .collect();
    let na: Vec<_> = data
        .iter()
        .map(|d| {
            let ax = |v: [f32; 3]| nalgebra::Unit::new_normalize(nalgebra::Vector3::from_column_slice(&v));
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
            let r = |v: [f32; 3], t: f32| {
                ultraviolet::Rotor3::from_angle_plane(
                    t,
                    ultraviolet::Bivec3::from_normalized_axis(ultraviolet::Vec3::from(v)),
                )
            };
            let a = r(d.0, d.1);
            (a, r(d.2, d.3), ultraviolet::Vec3::from(d.4), d.5, a.into_matrix())
        })
        .collect();
    let eu: Vec<_> = data
        .iter()
        .map(|d| {
            let r = |v: [f32; 3], t: f32| {
                euclid::default::Rotation3D::around_axis(
                    euclid::default::Vector3D::new(v[0], v[1], v[2]),
                    euclid::Angle::radians(t),
                )
            };
            (r(d.0, d.1), r(d.2, d.3), euclid::default::Vector3D::new(d.4[0], d.4[1], d.4[2]), d.5)
        })
        .collect();

    let mut g = settings(c, "quat multiply");
    run(&mut g, "frames", &fr, |d| d.0 * d.1);
    run(&mut g, "glam", &gl, |d| d.0 * d.1);
    run(&mut g, "nalgebra", &na, |d| d.0 * d.1);
    run(&mut g, "cgmath", &cg, |d| d.0 * d.1);
    run(&mut g, "ultraviolet", &uv, |d| d.0 * d.1);
    run(&mut g, "euclid", &eu, |d| d.1.then(&d.0));
    g.finish();

    let mut g = settings(c, "quat x vec3");
    run(&mut g, "frames", &fr, |d| d.0 * d.2);
    run(&mut g, "glam", &gl, |d| d.0 * d.2);
    run(&mut g, "nalgebra", &na, |d| d.0 * d.2);
    run(&mut g, "cgmath", &cg, |d| d.0 * d.2);
    run(&mut g, "ultraviolet", &uv, |d| d.0 * d.2);
    run(&mut g, "euclid", &eu, |d| d.0.transform_vector3d(d.2));
    g.finish();

    let mut g = settings(c, "quat from axis-angle");
    run(&mut g, "frames", &data, |d| frames::Quat::from_axis_angle(frames::Vec3::from_array(d.0), d.1).ok());
    run(&mut g, "glam", &data, |d| glam::Quat::from_axis_angle(glam::Vec3::from_array(d.0), d.1));
    run(&mut g, "nalgebra", &data, |d| {
        nalgebra::UnitQuaternion::from_axis_angle(
            &nalgebra::Unit::new_normalize(nalgebra::Vector3::from_column_slice(&d.0)),
            d.1,
        )
    });
    run(&mut g, "cgmath", &data, |d| {
        <cgmath::Quaternion<f32> as cgmath::Rotation3>::from_axis_angle(
            cgmath::Vector3::from(d.0),
            cgmath::Rad(d.1),
        )
    });
    run(&mut g, "ultraviolet", &data, |d| {
        ultraviolet::Rotor3::from_angle_plane(
            d.1,
            ultraviolet::Bivec3::from_normalized_axis(ultraviolet::Vec3::from(d.0)),
        )
    });
    run(&mut g, "euclid", &data, |d| {
        euclid::default::Rotation3D::around_axis(
            euclid::default::Vector3D::new(d.0[0], d.0[1], d.0[2]),
            euclid::Angle::radians(d.1),
        )
    });
    g.finish();

    let mut g = settings(c, "quat to mat3");
    run(&mut g, "frames", &fr, |d| d.0.to_mat3());
    run(&mut g, "glam", &gl, |d| glam::Mat3::from_quat(d.0));
    run(&mut g, "nalgebra", &na, |d| d.0.to_rotation_matrix());
    run(&mut g, "cgmath", &cg, |d| cgmath::Matrix3::from(d.0));
    run(&mut g, "ultraviolet", &uv, |d| d.0.into_matrix());
    run(&mut g, "euclid", &eu, |d| d.0.to_transform());
    g.finish();

    let mut g = settings(c, "quat from mat3");
    run(&mut g, "frames", &fr, |d| frames::Quat::from_mat3(d.4).ok());
    run(&mut g, "glam", &gl, |d| glam::Quat::from_mat3(&d.4));
    run(&mut g, "nalgebra", &na, |d| nalgebra::UnitQuaternion::from_rotation_matrix(&d.4));
    run(&mut g, "cgmath", &cg, |d| cgmath::Quaternion::from(d.4));
    run(&mut g, "ultraviolet", &uv, |d| d.4.into_rotor3());
    g.finish();

    let mut g = settings(c, "quat slerp");
    run(&mut g, "frames", &fr, |d| d.0.slerp(d.1, d.3));
    run(&mut g, "glam", &gl, |d| d.0.slerp(d.1, d.3));
    run(&mut g, "nalgebra", &na, |d| d.0.try_slerp(&d.1, d.3, 1e-6));
    run(&mut g, "cgmath", &cg, |d| d.0.slerp(d.1, d.3));
    run(&mut g, "ultraviolet", &uv, |d| ultraviolet::Slerp::slerp(&d.0, d.1, d.3));
    run(&mut g, "euclid", &eu, |d| d.0.slerp(&d.1, d.3));
    g.finish();
}

fn vectors(c: &mut Criterion) {
    let mut rng = Rng(4);
    let data: Vec<([f32; 3], [f32; 3])> = inputs!(rng, INPUTS, |r: &mut Rng| (r.v3(), r.v3()));
    let fr: Vec<_> =
        data.iter().map(|(a, b)| (frames::Vec3::from_array(*a), frames::Vec3::from_array(*b))).collect();
    let gl: Vec<_> =
        data.iter().map(|(a, b)| (glam::Vec3::from_array(*a), glam::Vec3::from_array(*b))).collect();
    let na: Vec<_> = data
        .iter()
        .map(|(a, b)| (nalgebra::Vector3::from_column_slice(a), nalgebra::Vector3::from_column_slice(b)))
        .collect();
    let cg: Vec<_> =
        data.iter().map(|(a, b)| (cgmath::Vector3::from(*a), cgmath::Vector3::from(*b))).collect();
    let uv: Vec<_> =
        data.iter().map(|(a, b)| (ultraviolet::Vec3::from(*a), ultraviolet::Vec3::from(*b))).collect();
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
            let mut g = settings(c, $name);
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
    vec_group!("vec3 normalize", |a, _b| fr: a.normalize().ok(), gl: a.normalize(), na: a.normalize(), cg: a.normalize(), uv: a.normalized(), eu: a.normalize());
}

fn batches(c: &mut Criterion) {
    let mut rng = Rng(5);
    let m = rng.affine();
    for n in [1_000usize, 1_000_000] {
        let points: Vec<[f32; 3]> = (0..n).map(|_| rng.v3()).collect();
        let mut out = vec![[0.0f32; 3]; n];
        let mut g = settings(c, &format!("transform {n} points"));
        g.throughput(Throughput::Bytes((n * 12) as u64));
        let t = frames::Transform::from_matrix(frames::Mat4::from_cols_array(m)).unwrap();
        g.bench_function("frames", |b| {
            b.iter(|| {
                t.transform_points(&points, &mut out);
                black_box(&out);
            })
        });
        g.bench_function("frames, point by point", |b| {
            b.iter(|| {
                for (o, p) in out.iter_mut().zip(&points) {
                    *o = (t * frames::Point3::from_array(*p)).to_array();
                }
                black_box(&out);
            })
        });
        let ga = glam::Affine3A::from_mat4(glam::Mat4::from_cols_array(&m));
        g.bench_function("glam", |b| {
            b.iter(|| {
                for (o, p) in out.iter_mut().zip(&points) {
                    *o = ga.transform_point3(glam::Vec3::from_array(*p)).to_array();
                }
                black_box(&out);
            })
        });
        g.bench_function("frames, rayon (2 threads)", |b| {
            b.iter(|| {
                t.par_transform_points(&points, &mut out);
                black_box(&out);
            })
        });
        // ultraviolet's wide types: eight points to structure-of-arrays and back.
        let col = |j: usize| {
            ultraviolet::Vec3x8::splat(ultraviolet::Vec3::new(m[4 * j], m[4 * j + 1], m[4 * j + 2]))
        };
        let um = ultraviolet::Mat3x8::new(col(0), col(1), col(2));
        let ut = ultraviolet::Vec3x8::splat(ultraviolet::Vec3::new(m[12], m[13], m[14]));
        g.bench_function("ultraviolet Vec3x8", |b| {
            b.iter(|| {
                // n is a multiple of 8
                for (s, d) in points.chunks_exact(8).zip(out.chunks_exact_mut(8)) {
                    let v: [ultraviolet::Vec3; 8] = core::array::from_fn(|k| ultraviolet::Vec3::from(s[k]));
                    let r: [ultraviolet::Vec3; 8] = (um * ultraviolet::Vec3x8::from(v) + ut).into();
                    for (o, p) in d.iter_mut().zip(r) {
                        *o = p.into();
                    }
                }
                black_box(&out);
            })
        });
        g.bench_function("memcpy (bandwidth)", |b| {
            b.iter(|| {
                out.copy_from_slice(&points);
                black_box(&out);
            })
        });
        g.finish();
    }

    let params: Vec<([f32; 3], [f32; 3], f32, f32)> =
        (0..100_000).map(|_| (rng.v3(), rng.axis(), rng.f() * 3.0, 1.0 + rng.f().abs())).collect();
    let mut g = settings(c, "compose 100000 model matrices");
    g.throughput(Throughput::Elements(100_000));
    let mut out_fr = vec![frames::Mat4::IDENTITY; params.len()];
    g.bench_function("frames", |b| {
        b.iter(|| {
            for (o, (t, u, a, s)) in out_fr.iter_mut().zip(&params) {
                let q = frames::Quat::from_axis_angle(frames::Vec3::from_array(*u), *a).unwrap_or_default();
                *o = frames::Mat4::from_scale_rotation_translation(
                    frames::Vec3::splat(*s),
                    q,
                    frames::Vec3::from_array(*t),
                );
            }
            black_box(&out_fr);
        })
    });
    let mut out_gl = vec![glam::Mat4::IDENTITY; params.len()];
    g.bench_function("glam", |b| {
        b.iter(|| {
            for (o, (t, u, a, s)) in out_gl.iter_mut().zip(&params) {
                let q = glam::Quat::from_axis_angle(glam::Vec3::from_array(*u), *a);
                *o = glam::Mat4::from_scale_rotation_translation(
                    glam::Vec3::splat(*s),
                    q,
                    glam::Vec3::from_array(*t),
                );
            }
            black_box(&out_gl);
        })
    });
    g.finish();
}

/// Two axis–angle pairs (the second pair's axis doubles as a point) and a parameter.
type F64QuatInput = ([f64; 3], f64, [f64; 3], f64, f64);

fn f64_ops(c: &mut Criterion) {
    let mut rng = Rng(6);
    let pairs: Vec<([f64; 16], [f64; 16])> =
        inputs!(rng, INPUTS, |r: &mut Rng| (r.general().map(f64::from), r.general().map(f64::from)));
    let mut g = settings(c, "f64 mat4 multiply");
    run(&mut g, "frames", &pairs, |p| {
        frames::DMat4::from_cols_array(p.0) * frames::DMat4::from_cols_array(p.1)
    });
    run(&mut g, "glam", &pairs, |p| glam::DMat4::from_cols_array(&p.0) * glam::DMat4::from_cols_array(&p.1));
    run(&mut g, "nalgebra", &pairs, |p| {
        nalgebra::Matrix4::<f64>::from_column_slice(&p.0) * nalgebra::Matrix4::<f64>::from_column_slice(&p.1)
    });
    g.finish();
    let mut g = settings(c, "f64 mat4 inverse");
    run(&mut g, "frames", &pairs, |p| frames::DMat4::from_cols_array(p.0).inverse().ok());
    run(&mut g, "glam", &pairs, |p| glam::DMat4::from_cols_array(&p.0).inverse());
    run(&mut g, "nalgebra", &pairs, |p| nalgebra::Matrix4::<f64>::from_column_slice(&p.0).try_inverse());
    g.finish();

    // The rest of the single operations in f64, against the peers with f64 types to hand
    // (glam's D types, nalgebra's generic ones), on the f32 inputs widened.
    let affines: Vec<[f64; 16]> = inputs!(rng, INPUTS, |r: &mut Rng| r.affine().map(f64::from));
    let mut g = settings(c, "f64 affine inverse");
    run(&mut g, "frames", &affines, |m| frames::DMat4::from_cols_array(*m).inverse_affine().ok());
    run(&mut g, "glam", &affines, |m| glam::DAffine3::from_mat4(glam::DMat4::from_cols_array(m)).inverse());
    run(&mut g, "nalgebra", &affines, |m| {
        nalgebra::Affine3::from_matrix_unchecked(nalgebra::Matrix4::<f64>::from_column_slice(m)).inverse()
    });
    g.finish();

    let m3: Vec<[f64; 9]> =
        pairs.iter().map(|(m, _)| [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]).collect();
    let mut g = settings(c, "f64 mat3 inverse");
    run(&mut g, "frames", &m3, |m| frames::DMat3::from_cols_array(*m).inverse().ok());
    run(&mut g, "glam", &m3, |m| glam::DMat3::from_cols_array(m).inverse());
    run(&mut g, "nalgebra", &m3, |m| nalgebra::Matrix3::<f64>::from_column_slice(m).try_inverse());
    g.finish();

    let points: Vec<([f64; 16], [f64; 3])> = affines.iter().map(|m| (*m, rng.v3().map(f64::from))).collect();
    let mut g = settings(c, "f64 transform point");
    let fr: Vec<_> = points
        .iter()
        .map(|(m, p)| {
            (
                frames::DTransform::from_matrix(frames::DMat4::from_cols_array(*m)).unwrap(),
                frames::DPoint3::from_array(*p),
            )
        })
        .collect();
    run(&mut g, "frames", &fr, |(t, p)| *t * *p);
    let gl: Vec<_> = points
        .iter()
        .map(|(m, p)| {
            (glam::DAffine3::from_mat4(glam::DMat4::from_cols_array(m)), glam::DVec3::from_array(*p))
        })
        .collect();
    run(&mut g, "glam", &gl, |(t, p)| t.transform_point3(*p));
    let na: Vec<_> = points
        .iter()
        .map(|(m, p)| (nalgebra::Matrix4::<f64>::from_column_slice(m), nalgebra::Point3::from_slice(p)))
        .collect();
    run(&mut g, "nalgebra", &na, |(t, p)| t.transform_point(p));
    g.finish();

    let quats: Vec<F64QuatInput> = inputs!(rng, INPUTS, |r: &mut Rng| (
        r.axis().map(f64::from),
        f64::from(r.f()) * 3.0,
        r.axis().map(f64::from),
        f64::from(r.f()) * 3.0,
        f64::from(r.f().abs())
    ));
    let fq: Vec<_> = quats
        .iter()
        .map(|d| {
            let q = |u: [f64; 3], a: f64| {
                frames::DQuat::from_axis_angle(frames::DVec3::from_array(u), a).unwrap()
            };
            (q(d.0, d.1), q(d.2, d.3), d.4)
        })
        .collect();
    let gq: Vec<_> = quats
        .iter()
        .map(|d| {
            let q = |u: [f64; 3], a: f64| glam::DQuat::from_axis_angle(glam::DVec3::from_array(u), a);
            (q(d.0, d.1), q(d.2, d.3), d.4)
        })
        .collect();
    let nq: Vec<_> = quats
        .iter()
        .map(|d| {
            let q = |u: [f64; 3], a: f64| {
                nalgebra::UnitQuaternion::from_axis_angle(
                    &nalgebra::Unit::new_normalize(nalgebra::Vector3::from(u)),
                    a,
                )
            };
            (q(d.0, d.1), q(d.2, d.3), d.4)
        })
        .collect();
    let mut g = settings(c, "f64 quat from axis-angle");
    run(&mut g, "frames", &quats, |d| {
        frames::DQuat::from_axis_angle(frames::DVec3::from_array(d.0), d.1).ok()
    });
    run(&mut g, "glam", &quats, |d| glam::DQuat::from_axis_angle(glam::DVec3::from_array(d.0), d.1));
    run(&mut g, "nalgebra", &quats, |d| {
        nalgebra::UnitQuaternion::from_axis_angle(
            &nalgebra::Unit::new_normalize(nalgebra::Vector3::from(d.0)),
            d.1,
        )
    });
    g.finish();
    let mut g = settings(c, "f64 quat multiply");
    run(&mut g, "frames", &fq, |d| d.0 * d.1);
    run(&mut g, "glam", &gq, |d| d.0 * d.1);
    run(&mut g, "nalgebra", &nq, |d| d.0 * d.1);
    g.finish();
    let mut g = settings(c, "f64 quat slerp");
    run(&mut g, "frames", &fq, |d| d.0.slerp(d.1, d.2));
    run(&mut g, "glam", &gq, |d| d.0.slerp(d.1, d.2));
    run(&mut g, "nalgebra", &nq, |d| d.0.try_slerp(&d.1, d.2, 1e-9));
    g.finish();
    let mut g = settings(c, "f64 quat from mat3");
    let fm: Vec<_> = fq.iter().map(|d| d.0.to_mat3()).collect();
    let gm: Vec<_> = gq.iter().map(|d| glam::DMat3::from_quat(d.0)).collect();
    let nm: Vec<_> = nq.iter().map(|d| d.0.to_rotation_matrix()).collect();
    run(&mut g, "frames", &fm, |m| frames::DQuat::from_mat3(*m).ok());
    run(&mut g, "glam", &gm, glam::DQuat::from_mat3);
    run(&mut g, "nalgebra", &nm, nalgebra::UnitQuaternion::from_rotation_matrix);
    g.finish();

    let mut g = settings(c, "f64 vec3 normalize");
    run(&mut g, "frames", &quats, |d| (frames::DVec3::from_array(d.0) * 3.0).normalize().ok());
    run(&mut g, "glam", &quats, |d| (glam::DVec3::from_array(d.0) * 3.0).normalize());
    run(&mut g, "nalgebra", &quats, |d| (nalgebra::Vector3::from(d.0) * 3.0).normalize());
    g.finish();

    let mut g = settings(c, "f64 lecture C = T R T^-1");
    run(&mut g, "frames", &quats, |d| {
        frames::DTransform::rotation_about(
            d.1,
            frames::DVec3::from_array(d.0),
            frames::DPoint3::from_array(d.2),
        )
        .unwrap()
    });
    run(&mut g, "glam", &quats, |d| {
        let p = glam::DVec3::from_array(d.2);
        glam::DAffine3::from_translation(p)
            * glam::DAffine3::from_axis_angle(glam::DVec3::from_array(d.0), d.1)
            * glam::DAffine3::from_translation(-p)
    });
    run(&mut g, "nalgebra", &quats, |d| {
        let p = nalgebra::Vector3::from(d.2);
        let axis = nalgebra::Unit::new_normalize(nalgebra::Vector3::from(d.0));
        nalgebra::Matrix4::new_translation(&p)
            * nalgebra::Rotation3::from_axis_angle(&axis, d.1).to_homogeneous()
            * nalgebra::Matrix4::new_translation(&-p)
    });
    g.finish();
}

criterion_group!(benches, mat4, mat3, transforms, quats, vectors, batches, f64_ops);
criterion_main!(benches);
