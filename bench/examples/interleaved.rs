//! frames and glam in one process, alternating: a steadier ratio than two criterion runs on a
//! machine whose speed drifts. Each round times 200,000 calls of one crate, then of the other,
//! over the same 1,024 inputs the criterion bench cycles through; 61 rounds.
//!
//! ```sh
//! cargo run --release --manifest-path bench/Cargo.toml --example interleaved            # all
//! cargo run --release --manifest-path bench/Cargo.toml --example interleaved -- slerp   # one
//! cargo run --release --manifest-path bench/Cargo.toml --example interleaved -- checked # glam given frames' checks
//! cargo run --release --manifest-path bench/Cargo.toml --example interleaved -- peers   # the other peers
//! ```
//!
//! It prints the ratio of the fastest rounds (min/min) and the median and quartiles of the
//! per-round ratios (frames' time over the peer's, glam's unless the row names another: below 1
//! is faster).

use std::hint::black_box;
use std::time::Instant;

const INPUTS: usize = 1024;

/// xorshift64*, as in `benches/peers.rs`.
fn rng() -> impl FnMut() -> f32 {
    let mut s = 1u64;
    move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        ((s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40) as f32) / 16_777_216.0 * 2.0 - 1.0
    }
}

fn ab<I>(name: &str, d: &[I], fr: impl Fn(&I), gl: impl Fn(&I)) {
    versus(name, "glam", d, fr, gl);
}

/// Hands `x` to `black_box`, for closures that return `()`.
fn sink<T>(x: T) {
    black_box(x);
}

/// frames against `peer`, alternating; the ratio is frames' time over the peer's.
#[inline(never)]
fn versus<I>(name: &str, peer: &str, d: &[I], fr: impl Fn(&I), gl: impl Fn(&I)) {
    const N: usize = 200_000;
    let time = |f: &dyn Fn(&I)| {
        let t0 = Instant::now();
        let mut i = 0;
        for _ in 0..N {
            i = (i + 1) & (INPUTS - 1);
            f(black_box(&d[i]));
        }
        t0.elapsed().as_secs_f64()
    };
    let (mut ratios, mut best_fr, mut best_gl) = (vec![], f64::MAX, f64::MAX);
    for _ in 0..61 {
        let (a, b) = (time(&fr), time(&gl));
        ratios.push(a / b);
        best_fr = best_fr.min(a);
        best_gl = best_gl.min(b);
    }
    ratios.sort_by(f64::total_cmp);
    let k = ratios.len();
    let ns = |t: f64| t / N as f64 * 1e9;
    println!(
        "{name:<22} {peer:<12} min/min {:.2}  median {:.2} (quartiles {:.2}–{:.2})  frames {:.2} ns, {:.2} ns",
        best_fr / best_gl,
        ratios[k / 2],
        ratios[k / 4],
        ratios[3 * k / 4],
        ns(best_fr),
        ns(best_gl)
    );
}

fn main() {
    let only: Vec<String> = std::env::args().skip(1).collect();
    let on = |s: &str| only.is_empty() || only.iter().any(|w| w == s);
    let mut f = rng();
    let mut unit = || loop {
        let v = [f(), f(), f()];
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 {
            return v.map(|c| c / n);
        }
    };
    let axes: Vec<([f32; 3], f32)> = (0..INPUTS).map(|_| (unit(), 0.0)).collect();
    let mut f = rng();
    let axes: Vec<([f32; 3], f32)> = axes.into_iter().map(|(u, _)| (u, f() * 3.0)).collect();
    let quat = |(u, a): ([f32; 3], f32)| {
        frames3d::Quat::try_from_axis_angle(frames3d::Vec3::from_array(u), a).unwrap()
    };
    let quats: Vec<(frames3d::Quat, frames3d::Quat, f32)> =
        (0..INPUTS).map(|i| (quat(axes[i]), quat(axes[(i + 7) % INPUTS]), f().abs())).collect();
    // Affine: rotation · scale in [1, 2] + shift; general: the same with a perspective row.
    let affine: Vec<[f32; 16]> = (0..INPUTS)
        .map(|i| {
            let r = quats[i].0.to_mat3().to_cols_array();
            let s = [1.0 + f().abs(), 1.0 + f().abs(), 1.0 + f().abs()];
            let t = [f() * 10.0, f() * 10.0, f() * 10.0];
            let c = |j: usize| [r[3 * j] * s[j], r[3 * j + 1] * s[j], r[3 * j + 2] * s[j], 0.0];
            let (c0, c1, c2) = (c(0), c(1), c(2));
            [
                c0[0], c0[1], c0[2], 0.0, c1[0], c1[1], c1[2], 0.0, c2[0], c2[1], c2[2], 0.0, t[0], t[1],
                t[2], 1.0,
            ]
        })
        .collect();
    let general: Vec<[f32; 16]> = affine
        .iter()
        .map(|m| {
            let mut m = *m;
            (m[3], m[7], m[11]) = (f() * 0.1, f() * 0.1, f() * 0.1);
            m
        })
        .collect();
    let fq = |q: &frames3d::Quat| glam::Quat::from_xyzw(q.x, q.y, q.z, q.w);

    if on("affine-inverse") {
        ab(
            "affine inverse",
            &affine,
            |m| {
                black_box(frames3d::Mat4::from_cols_array(m).try_inverse_affine().ok());
            },
            |m| {
                black_box(glam::Affine3A::from_mat4(glam::Mat4::from_cols_array(m)).inverse());
            },
        );
    }
    if on("mat4-inverse") {
        ab(
            "mat4 inverse",
            &general,
            |m| {
                black_box(frames3d::Mat4::from_cols_array(m).try_inverse().ok());
            },
            |m| {
                black_box(glam::Mat4::from_cols_array(m).inverse());
            },
        );
    }
    if on("mat3-inverse") {
        let m3: Vec<[f32; 9]> =
            general.iter().map(|m| [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]).collect();
        ab(
            "mat3 inverse",
            &m3,
            |m| {
                black_box(frames3d::Mat3::from_cols_array(m).try_inverse().ok());
            },
            |m| {
                black_box(glam::Mat3::from_cols_array(m).inverse());
            },
        );
    }
    if on("determinant") {
        let m3: Vec<[f32; 9]> =
            general.iter().map(|m| [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]).collect();
        ab(
            "mat3 determinant",
            &m3,
            |m| {
                black_box(frames3d::Mat3::from_cols_array(m).determinant());
            },
            |m| {
                black_box(glam::Mat3::from_cols_array(m).determinant());
            },
        );
        ab(
            "mat4 determinant",
            &general,
            |m| {
                black_box(frames3d::Mat4::from_cols_array(m).determinant());
            },
            |m| {
                black_box(glam::Mat4::from_cols_array(m).determinant());
            },
        );
    }
    if on("transpose") {
        ab(
            "mat4 transpose",
            &general,
            |m| {
                black_box(frames3d::Mat4::from_cols_array(m).transpose());
            },
            |m| {
                black_box(glam::Mat4::from_cols_array(m).transpose());
            },
        );
    }
    if on("mat4-multiply") {
        let pairs: Vec<([f32; 16], [f32; 16])> =
            (0..INPUTS).map(|i| (general[i], general[(i + 1) % INPUTS])).collect();
        ab(
            "mat4 multiply",
            &pairs,
            |(a, b)| sink(frames3d::Mat4::from_cols_array(a) * frames3d::Mat4::from_cols_array(b)),
            |(a, b)| sink(glam::Mat4::from_cols_array(a) * glam::Mat4::from_cols_array(b)),
        );
    }
    if on("mat4-vec4") {
        let mv: Vec<([f32; 16], [f32; 4])> = general.iter().map(|m| (*m, [m[1], m[6], m[11], 1.0])).collect();
        ab(
            "mat4 x vec4",
            &mv,
            |(m, v)| {
                black_box(frames3d::Mat4::from_cols_array(m) * frames3d::Vec4::from_array(*v));
            },
            |(m, v)| {
                black_box(glam::Mat4::from_cols_array(m) * glam::Vec4::from_array(*v));
            },
        );
    }
    if on("from-mat3") {
        let rots: Vec<[f32; 9]> = quats.iter().map(|q| q.0.to_mat3().to_cols_array()).collect();
        ab(
            "quat from mat3",
            &rots,
            |m| {
                black_box(frames3d::Quat::try_from_mat3(frames3d::Mat3::from_cols_array(m)).ok());
            },
            |m| {
                black_box(glam::Quat::from_mat3(&glam::Mat3::from_cols_array(m)));
            },
        );
    }
    if on("from-axis-angle") {
        ab(
            "quat from axis-angle",
            &axes,
            |(u, a)| {
                black_box(frames3d::Quat::try_from_axis_angle(frames3d::Vec3::from_array(*u), *a).ok());
            },
            |(u, a)| {
                black_box(glam::Quat::from_axis_angle(glam::Vec3::from_array(*u), *a));
            },
        );
    }
    if on("slerp") {
        ab(
            "quat slerp",
            &quats,
            |(a, b, t)| {
                black_box(a.slerp(*b, *t));
            },
            |(a, b, t)| {
                black_box(fq(a).slerp(fq(b), *t));
            },
        );
    }
    if on("lecture") {
        let params: Vec<([f32; 3], [f32; 3], f32)> =
            axes.iter().map(|(u, a)| ([f() * 5.0, f() * 5.0, f() * 5.0], *u, *a)).collect();
        ab(
            "lecture C = T R T^-1",
            &params,
            |(p, u, a)| {
                black_box(
                    frames3d::Transform::try_rotation_about(
                        frames3d::Vec3::from_array(*u),
                        *a,
                        frames3d::Point3::from_array(*p),
                    )
                    .ok(),
                );
            },
            |(p, u, a)| {
                let d = glam::Vec3::from_array(*p);
                black_box(
                    glam::Affine3A::from_translation(d)
                        * glam::Affine3A::from_axis_angle(glam::Vec3::from_array(*u), *a)
                        * glam::Affine3A::from_translation(-d),
                );
            },
        );
    }
    if on("transform") {
        let fr: Vec<(frames3d::Transform, frames3d::Transform)> = (0..INPUTS)
            .map(|i| {
                let t = |m: &[f32; 16]| {
                    frames3d::Transform::try_from_matrix(frames3d::Mat4::from_cols_array(m)).unwrap()
                };
                (t(&affine[i]), t(&affine[(i + 1) % INPUTS]))
            })
            .collect();
        let gl: Vec<(glam::Affine3A, glam::Affine3A)> = (0..INPUTS)
            .map(|i| {
                let t = |m: &[f32; 16]| glam::Affine3A::from_mat4(glam::Mat4::from_cols_array(m));
                (t(&affine[i]), t(&affine[(i + 1) % INPUTS]))
            })
            .collect();
        let both: Vec<_> = fr.into_iter().zip(gl).collect();
        ab(
            "transform inverse",
            &both,
            |(f, _)| {
                black_box(f.0.inverse());
            },
            |(_, g)| {
                black_box(g.0.inverse());
            },
        );
        ab(
            "transform compose",
            &both,
            |(f, _)| {
                black_box(f.0 * f.1);
            },
            |(_, g)| {
                black_box(g.0 * g.1);
            },
        );
        let points: Vec<_> = both.iter().map(|b| (*b, [f(), f(), f()])).collect();
        ab(
            "transform point",
            &points,
            |((f, _), p)| {
                black_box(f.0 * frames3d::Point3::from_array(*p));
            },
            |((_, g), p)| {
                black_box(g.0.transform_point3(glam::Vec3::from_array(*p)));
            },
        );
        ab(
            "transform vector",
            &points,
            |((f, _), v)| {
                black_box(f.0 * frames3d::Vec3::from_array(*v));
            },
            |((_, g), v)| {
                black_box(g.0.transform_vector3(glam::Vec3::from_array(*v)));
            },
        );
    }
    if on("mathbench") {
        mathbench_rows(&quats, &affine, &general);
    }
    if on("model") {
        // One model matrix from translation, axis-angle rotation and scale (the criterion
        // batch row composes 100,000), and the matrix alone from a ready quaternion.
        let params: Vec<([f32; 3], [f32; 3], f32, f32)> =
            axes.iter().map(|(u, a)| ([f() * 5.0, f() * 5.0, f() * 5.0], *u, *a, 1.0 + f().abs())).collect();
        ab(
            "model matrix",
            &params,
            |(t, u, a, s)| {
                let q = frames3d::Quat::try_from_axis_angle(frames3d::Vec3::from_array(*u), *a)
                    .unwrap_or_default();
                sink(frames3d::Mat4::from_scale_rotation_translation(
                    frames3d::Vec3::splat(*s),
                    q,
                    frames3d::Vec3::from_array(*t),
                ));
            },
            |(t, u, a, s)| {
                let q = glam::Quat::from_axis_angle(glam::Vec3::from_array(*u), *a);
                sink(glam::Mat4::from_scale_rotation_translation(
                    glam::Vec3::splat(*s),
                    q,
                    glam::Vec3::from_array(*t),
                ));
            },
        );
        let srt: Vec<(frames3d::Quat, [f32; 3], f32)> =
            quats.iter().zip(&params).map(|(q, p)| (q.0, p.0, p.3)).collect();
        ab(
            "scale-rotation-shift",
            &srt,
            |(q, t, s)| {
                sink(frames3d::Mat4::from_scale_rotation_translation(
                    frames3d::Vec3::splat(*s),
                    *q,
                    frames3d::Vec3::from_array(*t),
                ));
            },
            |(q, t, s)| {
                sink(glam::Mat4::from_scale_rotation_translation(
                    glam::Vec3::splat(*s),
                    fq(q),
                    glam::Vec3::from_array(*t),
                ));
            },
        );
    }
    // The same operations with glam given the checks frames makes, so that the two do the same
    // work: glam's own code (its formulas, or its checked `try_normalize`) plus frames' fast-path
    // tests, with an `Option` result. The distance from 1 here is how frames' code compares,
    // once the checks are counted on both sides.
    if on("checked") {
        let regular = first_test::<3>;
        let inverse3 = |x: glam::Vec3A, y: glam::Vec3A, z: glam::Vec3A| {
            let (t0, t1, t2) = (y.cross(z), z.cross(x), x.cross(y));
            let det = z.dot(t2);
            let f = x.length_squared() + y.length_squared() + z.length_squared();
            regular(det, f).then(|| {
                let r = glam::Vec3A::splat(det.recip());
                glam::Mat3A::from_cols(t0 * r, t1 * r, t2 * r).transpose()
            })
        };
        ab(
            "checked: affine inverse",
            &affine,
            |m| {
                black_box(frames3d::Mat4::from_cols_array(m).try_inverse_affine().ok());
            },
            |m| {
                let m = glam::Mat4::from_cols_array(m);
                let last = m.row(3) == glam::Vec4::W;
                let a = glam::Affine3A::from_mat4(m);
                let inv =
                    inverse3(a.matrix3.x_axis, a.matrix3.y_axis, a.matrix3.z_axis).and_then(|matrix3| {
                        let translation = -(matrix3 * a.translation);
                        (last && translation.is_finite()).then_some(glam::Affine3A { matrix3, translation })
                    });
                black_box(inv);
            },
        );
        // glam's inverse does not return the determinant it forms, so its user computes it
        // again for the test.
        ab(
            "checked: mat4 inverse",
            &general,
            |m| {
                black_box(frames3d::Mat4::from_cols_array(m).try_inverse().ok());
            },
            |m| {
                let m = glam::Mat4::from_cols_array(m);
                let f = m.x_axis.length_squared()
                    + m.y_axis.length_squared()
                    + m.z_axis.length_squared()
                    + m.w_axis.length_squared();
                black_box(first_test::<4>(m.determinant(), f).then(|| m.inverse()));
            },
        );
        let m3: Vec<[f32; 9]> =
            general.iter().map(|m| [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]).collect();
        ab(
            "checked: mat3 inverse",
            &m3,
            |m| {
                black_box(frames3d::Mat3::from_cols_array(m).try_inverse().ok());
            },
            |m| {
                let m = glam::Mat3::from_cols_array(m);
                black_box(inverse3(m.x_axis.into(), m.y_axis.into(), m.z_axis.into()).map(glam::Mat3::from));
            },
        );
        let rots: Vec<[f32; 9]> = quats.iter().map(|q| q.0.to_mat3().to_cols_array()).collect();
        ab(
            "checked: quat from mat3",
            &rots,
            |m| {
                black_box(frames3d::Quat::try_from_mat3(frames3d::Mat3::from_cols_array(m)).ok());
            },
            |m| {
                let m = glam::Mat3::from_cols_array(m);
                black_box((m.determinant() > 0.0).then(|| glam::Quat::from_mat3(&m)));
            },
        );
        ab(
            "checked: from axis-angle",
            &axes,
            |(u, a)| {
                black_box(frames3d::Quat::try_from_axis_angle(frames3d::Vec3::from_array(*u), *a).ok());
            },
            |(u, a)| {
                let q = glam::Vec3::from_array(*u).try_normalize().filter(|_| a.is_finite());
                black_box(q.map(|u| glam::Quat::from_axis_angle(u, *a)));
            },
        );
        let v: Vec<[f32; 3]> = affine.iter().map(|m| [m[12], m[13], m[14]]).collect();
        ab(
            "checked: vec3 normalize",
            &v,
            |v| {
                black_box(frames3d::Vec3::from_array(*v).try_normalize().ok());
            },
            |v| {
                black_box(glam::Vec3::from_array(*v).try_normalize());
            },
        );
        let regular64 = |det: f64, f: f64| {
            det * det
                > 2.0 * (8.0 * f64::EPSILON).powi(2) / 27.0 * (f * f * f) + f64::MIN_POSITIVE * 67_108_864.0
        };
        let inverse64 = |m: glam::DMat3| {
            let (x, y, z) = (m.x_axis, m.y_axis, m.z_axis);
            let (t0, t1, t2) = (y.cross(z), z.cross(x), x.cross(y));
            let det = z.dot(t2);
            let f = x.length_squared() + y.length_squared() + z.length_squared();
            regular64(det, f).then(|| {
                let r = glam::DVec3::splat(det.recip());
                glam::DMat3::from_cols(t0 * r, t1 * r, t2 * r).transpose()
            })
        };
        let wide = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
        let a64: Vec<[f64; 16]> = affine.iter().map(|m| wide(m).try_into().unwrap()).collect();
        ab(
            "checked: f64 affine inverse",
            &a64,
            |m| {
                black_box(frames3d::DMat4::from_cols_array(m).try_inverse_affine().ok());
            },
            |m| {
                let m = glam::DMat4::from_cols_array(m);
                let last = m.row(3) == glam::DVec4::W;
                let a = glam::DAffine3::from_mat4(m);
                let inv = inverse64(a.matrix3).and_then(|matrix3| {
                    let translation = -(matrix3 * a.translation);
                    (last && translation.is_finite()).then_some(glam::DAffine3 { matrix3, translation })
                });
                black_box(inv);
            },
        );
        let m64: Vec<[f64; 9]> = m3.iter().map(|m| wide(m).try_into().unwrap()).collect();
        ab(
            "checked: f64 mat3 inverse",
            &m64,
            |m| {
                black_box(frames3d::DMat3::from_cols_array(m).try_inverse().ok());
            },
            |m| {
                black_box(inverse64(glam::DMat3::from_cols_array(m)));
            },
        );
        let r64: Vec<[f64; 9]> = rots.iter().map(|m| wide(m).try_into().unwrap()).collect();
        ab(
            "checked: f64 quat from mat3",
            &r64,
            |m| {
                black_box(frames3d::DQuat::try_from_mat3(frames3d::DMat3::from_cols_array(m)).ok());
            },
            |m| {
                let m = glam::DMat3::from_cols_array(m);
                black_box((m.determinant() > 0.0).then(|| glam::DQuat::from_mat3(&m)));
            },
        );
        let v: Vec<[f64; 3]> = v.iter().map(|v| v.map(f64::from)).collect();
        ab(
            "checked: f64 normalize",
            &v,
            |v| {
                black_box(frames3d::DVec3::from_array(*v).try_normalize().ok());
            },
            |v| {
                black_box(glam::DVec3::from_array(*v).try_normalize());
            },
        );
    }
    // f64: the same inputs, widened.
    let wide = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
    if on("f64-affine-inverse") {
        let m: Vec<[f64; 16]> = affine.iter().map(|m| wide(m).try_into().unwrap()).collect();
        ab(
            "f64 affine inverse",
            &m,
            |m| {
                black_box(frames3d::DMat4::from_cols_array(m).try_inverse_affine().ok());
            },
            |m| {
                black_box(glam::DAffine3::from_mat4(glam::DMat4::from_cols_array(m)).inverse());
            },
        );
    }
    if on("f64-mat3-inverse") {
        let m3: Vec<[f64; 9]> = general
            .iter()
            .map(|m| wide(&[m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]).try_into().unwrap())
            .collect();
        ab(
            "f64 mat3 inverse",
            &m3,
            |m| {
                black_box(frames3d::DMat3::from_cols_array(m).try_inverse().ok());
            },
            |m| {
                black_box(glam::DMat3::from_cols_array(m).inverse());
            },
        );
    }
    if on("f64-from-mat3") {
        let rots: Vec<[f64; 9]> =
            quats.iter().map(|q| wide(&q.0.to_mat3().to_cols_array()).try_into().unwrap()).collect();
        ab(
            "f64 quat from mat3",
            &rots,
            |m| {
                black_box(frames3d::DQuat::try_from_mat3(frames3d::DMat3::from_cols_array(m)).ok());
            },
            |m| {
                black_box(glam::DQuat::from_mat3(&glam::DMat3::from_cols_array(m)));
            },
        );
    }
    if on("f64-slerp") {
        let dq = |q: &frames3d::Quat| q.cast::<f64>();
        let q64: Vec<(frames3d::DQuat, frames3d::DQuat, f64)> =
            quats.iter().map(|(a, b, t)| (dq(a), dq(b), f64::from(*t))).collect();
        let gq = |q: &frames3d::DQuat| glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w);
        ab(
            "f64 quat slerp",
            &q64,
            |(a, b, t)| {
                black_box(a.slerp(*b, *t));
            },
            |(a, b, t)| {
                black_box(gq(a).slerp(gq(b), *t));
            },
        );
    }
    if on("f64-slerp-batch") {
        // Sixteen pairs per call, results stored: `DQuat::slerp_arrays` against glam's slerp
        // in a loop (glam has no batch form); the times are per sixteen.
        type Block = ([[f64; 4]; 16], [[f64; 4]; 16], [f64; 16]);
        let q = |i: usize| &quats[i % INPUTS];
        let blocks: Vec<Block> = (0..INPUTS)
            .map(|k| {
                let p = |j: usize| q(16 * k + j);
                (
                    std::array::from_fn(|j| p(j).0.cast::<f64>().to_array()),
                    std::array::from_fn(|j| p(j).1.cast::<f64>().to_array()),
                    std::array::from_fn(|j| f64::from(p(j).2)),
                )
            })
            .collect();
        ab(
            "f64 slerp ×16 (batch)",
            &blocks,
            |(a, b, t)| {
                let mut dst = [[0.0; 4]; 16];
                frames3d::DQuat::slerp_arrays(a, b, t, &mut dst);
                sink(dst);
            },
            |(a, b, t)| {
                let mut dst = [glam::DQuat::IDENTITY; 16];
                for j in 0..16 {
                    dst[j] = glam::DQuat::from_array(a[j]).slerp(glam::DQuat::from_array(b[j]), t[j]);
                }
                sink(dst);
            },
        );
    }
    if on("f64-normalize") {
        let v: Vec<[f64; 3]> = affine.iter().map(|m| wide(&m[12..15]).try_into().unwrap()).collect();
        ab(
            "f64 vec3 normalize",
            &v,
            |v| {
                black_box(frames3d::DVec3::from_array(*v).try_normalize().ok());
            },
            |v| {
                black_box(glam::DVec3::from_array(*v).normalize());
            },
        );
    }
    if on("length") {
        // Lengths rescale only where the square under- or overflows: here, never.
        let v: Vec<[f32; 3]> = affine.iter().map(|m| m[12..15].try_into().unwrap()).collect();
        ab(
            "vec3 length",
            &v,
            |v| {
                black_box(frames3d::Vec3::from_array(*v).length());
            },
            |v| {
                black_box(glam::Vec3::from_array(*v).length());
            },
        );
    }
    if on("f64-from-axis-angle") {
        let a64: Vec<([f64; 3], f64)> =
            axes.iter().map(|(u, a)| (wide(u).try_into().unwrap(), f64::from(*a))).collect();
        ab(
            "f64 quat from axis-angle",
            &a64,
            |(u, a)| {
                black_box(frames3d::DQuat::try_from_axis_angle(frames3d::DVec3::from_array(*u), *a).ok());
            },
            |(u, a)| {
                black_box(glam::DQuat::from_axis_angle(glam::DVec3::from_array(*u), *a));
            },
        );
    }
    if on("f64-lecture") {
        let params: Vec<([f64; 3], [f64; 3], f64)> = axes
            .iter()
            .map(|(u, a)| {
                ([f() * 5.0, f() * 5.0, f() * 5.0].map(f64::from), wide(u).try_into().unwrap(), f64::from(*a))
            })
            .collect();
        ab(
            "f64 lecture C",
            &params,
            |(p, u, a)| {
                black_box(
                    frames3d::DTransform::try_rotation_about(
                        frames3d::DVec3::from_array(*u),
                        *a,
                        frames3d::DPoint3::from_array(*p),
                    )
                    .ok(),
                );
            },
            |(p, u, a)| {
                let d = glam::DVec3::from_array(*p);
                black_box(
                    glam::DAffine3::from_translation(d)
                        * glam::DAffine3::from_axis_angle(glam::DVec3::from_array(*u), *a)
                        * glam::DAffine3::from_translation(-d),
                );
            },
        );
    }
    if on("f64-mat4-multiply") {
        let m: Vec<([f64; 16], [f64; 16])> = (0..INPUTS)
            .map(|i| {
                (wide(&general[i]).try_into().unwrap(), wide(&general[(i + 1) % INPUTS]).try_into().unwrap())
            })
            .collect();
        ab(
            "f64 mat4 multiply",
            &m,
            |(a, b)| {
                black_box(frames3d::DMat4::from_cols_array(a) * frames3d::DMat4::from_cols_array(b));
            },
            |(a, b)| {
                black_box(glam::DMat4::from_cols_array(a) * glam::DMat4::from_cols_array(b));
            },
        );
    }
    if on("f64-mat4-inverse") {
        let m: Vec<[f64; 16]> = general.iter().map(|m| wide(m).try_into().unwrap()).collect();
        ab(
            "f64 mat4 inverse",
            &m,
            |m| {
                black_box(frames3d::DMat4::from_cols_array(m).try_inverse().ok());
            },
            |m| {
                black_box(glam::DMat4::from_cols_array(m).inverse());
            },
        );
    }
    // frames against the other peers, on the rows where one of them was ahead of frames in a
    // criterion run: whether that is the code or the run.
    if on("peers") {
        let m3: Vec<[f32; 9]> =
            general.iter().map(|m| [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]).collect();
        let na3 = |m: &[f32; 9]| nalgebra::Matrix3::<f32>::from_column_slice(m);
        let cg3 = |m: &[f32; 9]| -> cgmath::Matrix3<f32> { *<&cgmath::Matrix3<f32>>::from(m) };
        let fr3 = |m: &[f32; 9]| frames3d::Mat3::from_cols_array(m);
        let fr = |m: &[f32; 9]| sink(fr3(m).transpose());
        versus("mat3 transpose", "nalgebra", &m3, fr, |m| sink(na3(m).transpose()));
        versus("mat3 transpose", "cgmath", &m3, fr, |m| {
            sink(cgmath::Matrix::transpose(&cg3(m)));
        });
        versus("mat3 transpose", "ultraviolet", &m3, fr, |m| {
            sink(ultraviolet::Mat3::from(*m).transposed());
        });
        versus(
            "mat3 inverse",
            "nalgebra",
            &m3,
            |m| sink(fr3(m).try_inverse().ok()),
            |m| sink(na3(m).try_inverse()),
        );
        let mv: Vec<([f32; 16], [f32; 4])> = general.iter().map(|m| (*m, [m[1], m[6], m[11], 1.0])).collect();
        let cg4 = |m: &[f32; 16]| -> cgmath::Matrix4<f32> { *<&cgmath::Matrix4<f32>>::from(m) };
        let fr = |(m, v): &([f32; 16], [f32; 4])| {
            sink(frames3d::Mat4::from_cols_array(m) * frames3d::Vec4::from_array(*v));
        };
        versus("mat4 x vec4", "cgmath", &mv, fr, |(m, v)| sink(cg4(m) * cgmath::Vector4::from(*v)));
        versus("mat4 x vec4", "ultraviolet", &mv, fr, |(m, v)| {
            sink(ultraviolet::Mat4::from(*m) * ultraviolet::Vec4::from(*v));
        });
        let pairs: Vec<([f32; 16], [f32; 16])> =
            (0..INPUTS).map(|i| (general[i], general[(i + 1) % INPUTS])).collect();
        versus(
            "mat4 multiply",
            "cgmath",
            &pairs,
            |(a, b)| sink(frames3d::Mat4::from_cols_array(a) * frames3d::Mat4::from_cols_array(b)),
            |(a, b)| sink(cg4(a) * cg4(b)),
        );
        let vv: Vec<([f32; 3], [f32; 3])> = (0..INPUTS).map(|_| ([f(), f(), f()], [f(), f(), f()])).collect();
        let fr = |(a, b): &([f32; 3], [f32; 3])| {
            sink(frames3d::Vec3::from_array(*a).dot(frames3d::Vec3::from_array(*b)));
        };
        versus("vec3 dot", "ultraviolet", &vv, fr, |(a, b)| {
            sink(ultraviolet::Vec3::from(*a).dot(ultraviolet::Vec3::from(*b)));
        });
        let eu3 = |v: &[f32; 3]| euclid::default::Vector3D::new(v[0], v[1], v[2]);
        versus("vec3 dot", "euclid", &vv, fr, |(a, b)| sink(eu3(a).dot(eu3(b))));
        let qv: Vec<(frames3d::Quat, [f32; 3])> = quats.iter().map(|q| (q.0, [f(), f(), f()])).collect();
        let euq = |q: &frames3d::Quat| euclid::default::Rotation3D::quaternion(q.x, q.y, q.z, q.w);
        versus(
            "quat x vec3",
            "euclid",
            &qv,
            |(q, v)| sink(*q * frames3d::Vec3::from_array(*v)),
            |(q, v)| sink(euq(q).transform_vector3d(eu3(v))),
        );
        let fr = |(u, a): &([f32; 3], f32)| {
            sink(frames3d::Quat::try_from_axis_angle(frames3d::Vec3::from_array(*u), *a).ok());
        };
        versus("quat from axis-angle", "cgmath", &axes, fr, |(u, a)| {
            sink(<cgmath::Quaternion<f32> as cgmath::Rotation3>::from_axis_angle(
                cgmath::Vector3::from(*u),
                cgmath::Rad(*a),
            ));
        });
        versus("quat from axis-angle", "euclid", &axes, fr, |(u, a)| {
            sink(euclid::default::Rotation3D::around_axis(eu3(u), euclid::Angle::radians(*a)));
        });
        let naq = |q: &frames3d::Quat| {
            nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
        };
        let uvq = |q: &frames3d::Quat| ultraviolet::Rotor3::from_quaternion_array([q.x, q.y, q.z, q.w]);
        let fr = |(a, b, t): &(frames3d::Quat, frames3d::Quat, f32)| sink(a.slerp(*b, *t));
        versus("quat slerp", "nalgebra", &quats, fr, |(a, b, t)| {
            sink(naq(a).try_slerp(&naq(b), *t, 1e-6));
        });
        versus("quat slerp", "ultraviolet", &quats, fr, |(a, b, t)| {
            sink(ultraviolet::Slerp::slerp(&uvq(a), uvq(b), *t));
        });
        versus("quat slerp", "euclid", &quats, fr, |(a, b, t)| sink(euq(a).slerp(&euq(b), *t)));
        let m64: Vec<[f64; 9]> = m3.iter().map(|m| wide(m).try_into().unwrap()).collect();
        versus(
            "f64 mat3 inverse",
            "nalgebra",
            &m64,
            |m| sink(frames3d::DMat3::from_cols_array(m).try_inverse().ok()),
            |m| sink(nalgebra::Matrix3::<f64>::from_column_slice(m).try_inverse()),
        );
        let r64: Vec<[f64; 9]> =
            quats.iter().map(|q| wide(&q.0.to_mat3().to_cols_array()).try_into().unwrap()).collect();
        versus(
            "f64 quat from mat3",
            "nalgebra",
            &r64,
            |m| sink(frames3d::DQuat::try_from_mat3(frames3d::DMat3::from_cols_array(m)).ok()),
            |m| {
                let r = nalgebra::Rotation3::from_matrix_unchecked(
                    nalgebra::Matrix3::<f64>::from_column_slice(m),
                );
                sink(nalgebra::UnitQuaternion::from_rotation_matrix(&r));
            },
        );
        let q64: Vec<(frames3d::DQuat, frames3d::DQuat, f64)> =
            quats.iter().map(|(a, b, t)| (a.cast::<f64>(), b.cast::<f64>(), f64::from(*t))).collect();
        let naq = |q: &frames3d::DQuat| {
            nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
        };
        versus(
            "f64 quat slerp",
            "nalgebra",
            &q64,
            |(a, b, t)| sink(a.slerp(*b, *t)),
            |(a, b, t)| sink(naq(a).try_slerp(&naq(b), *t, 1e-6)),
        );
    }
    // The f64 rows where a criterion run put glam or another peer ahead of frames.
    if on("f64-more") {
        let m64: Vec<([f64; 16], [f64; 16])> = (0..INPUTS)
            .map(|i| {
                (wide(&general[i]).try_into().unwrap(), wide(&general[(i + 1) % INPUTS]).try_into().unwrap())
            })
            .collect();
        let cg = |m: &[f64; 16]| -> cgmath::Matrix4<f64> { *<&cgmath::Matrix4<f64>>::from(m) };
        let fr = |(a, b): &([f64; 16], [f64; 16])| {
            sink(frames3d::DMat4::from_cols_array(a) * frames3d::DMat4::from_cols_array(b))
        };
        versus("f64 mat4 multiply", "cgmath", &m64, fr, |(a, b)| sink(cg(a) * cg(b)));
        ab(
            "f64 mat4 determinant",
            &m64,
            |(a, _)| sink(frames3d::DMat4::from_cols_array(a).determinant()),
            |(a, _)| sink(glam::DMat4::from_cols_array(a).determinant()),
        );
        ab(
            "f64 mat4 x vec4",
            &m64,
            |(a, b)| sink(frames3d::DMat4::from_cols_array(a) * frames3d::DVec4::new(b[0], b[1], b[2], b[3])),
            |(a, b)| sink(glam::DMat4::from_cols_array(a) * glam::DVec4::new(b[0], b[1], b[2], b[3])),
        );
        let a64: Vec<[f64; 16]> = affine.iter().map(|m| wide(m).try_into().unwrap()).collect();
        let tr: Vec<((frames3d::DTransform, glam::DAffine3), [f64; 3])> = a64
            .iter()
            .map(|m| {
                let f = frames3d::DTransform::try_from_matrix(frames3d::DMat4::from_cols_array(m)).unwrap();
                let g = glam::DAffine3::from_mat4(glam::DMat4::from_cols_array(m));
                ((f, g), [m[12] * 0.1, m[13] * 0.2, m[14] * 0.3])
            })
            .collect();
        ab("f64 transform inverse", &tr, |((f, _), _)| sink(f.inverse()), |((_, g), _)| sink(g.inverse()));
        // The same maps as frames3d's `DAffine3`, glam's type's size (96 bytes, not 256).
        let af: Vec<((frames3d::DAffine3, glam::DAffine3), [f64; 3])> =
            tr.iter().map(|((f, g), p)| ((frames3d::DAffine3::from(*f), *g), *p)).collect();
        ab(
            "f64 affine point",
            &af,
            |((f, _), p)| sink(*f * frames3d::DPoint3::from_array(*p)),
            |((_, g), p)| sink(g.transform_point3(glam::DVec3::from_array(*p))),
        );
        ab(
            "f64 affine vector",
            &af,
            |((f, _), p)| sink(*f * frames3d::DVec3::from_array(*p)),
            |((_, g), p)| sink(g.transform_vector3(glam::DVec3::from_array(*p))),
        );
        let af2: Vec<((frames3d::DAffine3, glam::DAffine3), (frames3d::DAffine3, glam::DAffine3))> =
            (0..af.len()).map(|i| (af[i].0, af[(i + 1) % af.len()].0)).collect();
        ab("f64 affine multiply", &af2, |((a, _), (b, _))| sink(*a * *b), |((_, a), (_, b))| sink(*a * *b));
        ab(
            "f64 transform point",
            &tr,
            |((f, _), p)| sink(*f * frames3d::DPoint3::from_array(*p)),
            |((_, g), p)| sink(g.transform_point3(glam::DVec3::from_array(*p))),
        );
        let q64: Vec<(frames3d::DQuat, frames3d::DQuat)> =
            quats.iter().map(|(a, b, _)| (a.cast::<f64>(), b.cast::<f64>())).collect();
        let gq = |q: &frames3d::DQuat| glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w);
        let cq = |q: &frames3d::DQuat| cgmath::Quaternion::new(q.w, q.x, q.y, q.z);
        ab(
            "f64 quat to mat3",
            &q64,
            |(a, _)| sink(a.to_mat3()),
            |(a, _)| sink(glam::DMat3::from_quat(gq(a))),
        );
        versus(
            "f64 quat to mat3",
            "cgmath",
            &q64,
            |(a, _)| sink(a.to_mat3()),
            |(a, _)| sink(cgmath::Matrix3::from(cq(a))),
        );
        ab("f64 quat multiply", &q64, |(a, b)| sink(*a * *b), |(a, b)| sink(gq(a) * gq(b)));
        let ax64: Vec<([f64; 3], f64)> =
            axes.iter().map(|(u, a)| (wide(u).try_into().unwrap(), f64::from(*a))).collect();
        versus(
            "f64 quat from axis-angle",
            "nalgebra",
            &ax64,
            |(u, a)| sink(frames3d::DQuat::try_from_axis_angle(frames3d::DVec3::from_array(*u), *a).ok()),
            |(u, a)| {
                let axis = nalgebra::Unit::new_normalize(nalgebra::Vector3::from(*u));
                sink(nalgebra::UnitQuaternion::from_axis_angle(&axis, *a))
            },
        );
        versus("f64 quat multiply", "cgmath", &q64, |(a, b)| sink(*a * *b), |(a, b)| sink(cq(a) * cq(b)));
    }
}

/// The first part of frames3d's test of an `N`×`N` inverse (`scalar::adjugate_accurate`) for
/// glam: det² > 2·(2ᴺε)²/Nᴺ · fᴺ + 2²⁶·MIN_POSITIVE, `f` the sum of the squares of the
/// elements.
fn first_test<const N: i32>(det: f32, f: f32) -> bool {
    let r = f32::EPSILON * (1u32 << N) as f32;
    det * det > 2.0 * r * r / (N.pow(N as u32) as f32) * f.powi(N) + f32::MIN_POSITIVE * 67_108_864.0
}

/// mathbench-rs's way of measuring, in this harness: each crate's own values held in memory
/// (not built from arrays in the timed call), results stored; ×100 rows apply one value to a
/// hundred operands per call, the "return self" rows time moving a value in and out of
/// memory. One block of a hundred per input; times per hundred (or per move).
fn mathbench_rows(
    quats: &[(frames3d::Quat, frames3d::Quat, f32)],
    affine: &[[f32; 16]],
    general: &[[f32; 16]],
) {
    const K: usize = 100;
    let v3 = |i: usize| {
        let m = &general[i % INPUTS];
        [m[1] * 3.0, m[6] * 3.0, m[13]]
    };
    struct Block {
        fr: (frames3d::Mat3, frames3d::Mat4, frames3d::Quat, frames3d::Affine3A, frames3d::Transform),
        gl: (glam::Mat3, glam::Mat4, glam::Quat, glam::Affine3A),
        fv3: [frames3d::Vec3; K],
        gv3: [glam::Vec3; K],
        fp3: [frames3d::Point3; K],
        fv3a: [frames3d::Vec3A; K],
        fp3a: [frames3d::Point3A; K],
        gv3a: [glam::Vec3A; K],
        fv4: [frames3d::Vec4; K],
        gv4: [glam::Vec4; K],
    }
    let blocks: Vec<Block> = (0..INPUTS)
        .map(|i| {
            let (g, a) = (&general[i], &affine[i]);
            let m3 = [g[0], g[1], g[2], g[4], g[5], g[6], g[8], g[9], g[10]];
            let q = quats[i].0;
            let fa = frames3d::Affine3A::try_from_matrix(frames3d::Mat4::from_cols_array(a)).unwrap();
            let ft = frames3d::Transform::try_from_matrix(frames3d::Mat4::from_cols_array(a)).unwrap();
            let vs: [[f32; 3]; K] = std::array::from_fn(|j| v3(i * K + j));
            Block {
                fr: (frames3d::Mat3::from_cols_array(&m3), frames3d::Mat4::from_cols_array(g), q, fa, ft),
                gl: (
                    glam::Mat3::from_cols_array(&m3),
                    glam::Mat4::from_cols_array(g),
                    glam::Quat::from_xyzw(q.x, q.y, q.z, q.w),
                    glam::Affine3A::from_mat4(glam::Mat4::from_cols_array(a)),
                ),
                fv3: vs.map(frames3d::Vec3::from_array),
                gv3: vs.map(glam::Vec3::from_array),
                fp3: vs.map(frames3d::Point3::from_array),
                fv3a: vs.map(frames3d::Vec3A::from_array),
                fp3a: vs.map(frames3d::Point3A::from_array),
                gv3a: vs.map(glam::Vec3A::from_array),
                fv4: vs.map(|[x, y, z]| frames3d::Vec4::new(x, y, z, 1.0)),
                gv4: vs.map(|[x, y, z]| glam::Vec4::new(x, y, z, 1.0)),
            }
        })
        .collect();
    macro_rules! x100 {
        ($name:literal, $fr:expr, $gl:expr) => {
            ab(
                $name,
                &blocks,
                |b| sink(std::array::from_fn::<_, K, _>(|j| $fr(b, j))),
                |b| sink(std::array::from_fn::<_, K, _>(|j| $gl(b, j))),
            )
        };
    }
    x100!("mat3 x vec3 ×100", |b: &Block, j| b.fr.0 * b.fv3[j], |b: &Block, j| b.gl.0 * b.gv3[j]);
    x100!("mat4 x vec4 ×100", |b: &Block, j| b.fr.1 * b.fv4[j], |b: &Block, j| b.gl.1 * b.gv4[j]);
    x100!("quat x vec3 ×100", |b: &Block, j| b.fr.2 * b.fv3[j], |b: &Block, j| b.gl.2 * b.gv3[j]);
    x100!("affine point ×100", |b: &Block, j| b.fr.3 * b.fp3[j], |b: &Block, j| b
        .gl
        .3
        .transform_point3(b.gv3[j]));
    x100!("affine vector ×100", |b: &Block, j| b.fr.3 * b.fv3[j], |b: &Block, j| b
        .gl
        .3
        .transform_vector3(b.gv3[j]));
    x100!("Transform point ×100", |b: &Block, j| b.fr.4 * b.fp3[j], |b: &Block, j| b
        .gl
        .3
        .transform_point3(b.gv3[j]));
    x100!("Transform vector ×100", |b: &Block, j| b.fr.4 * b.fv3[j], |b: &Block, j| b
        .gl
        .3
        .transform_vector3(b.gv3[j]));
    // The register types against glam's Vec3A, as mathbench-rs's vector and transform rows.
    x100!("Vec3A affine point ×100", |b: &Block, j| b.fr.3 * b.fp3a[j], |b: &Block, j| b
        .gl
        .3
        .transform_point3a(b.gv3a[j]));
    x100!("Vec3A affine vector ×100", |b: &Block, j| b.fr.3 * b.fv3a[j], |b: &Block, j| b
        .gl
        .3
        .transform_vector3a(b.gv3a[j]));
    x100!(
        "Vec3A cross ×100",
        |b: &Block, j: usize| b.fv3a[j].cross(b.fv3a[(j + 1) % K]),
        |b: &Block, j: usize| b.gv3a[j].cross(b.gv3a[(j + 1) % K])
    );
    x100!(
        "Vec3A dot ×100",
        |b: &Block, j: usize| b.fv3a[j].dot(b.fv3a[(j + 1) % K]),
        |b: &Block, j: usize| b.gv3a[j].dot(b.gv3a[(j + 1) % K])
    );
    x100!(
        "Vec3A normalize ×100",
        |b: &Block, j: usize| b.fv3a[j].normalize_or_zero(),
        |b: &Block, j: usize| b.gv3a[j].normalize_or_zero()
    );
    // One call each, as mathbench-rs's vector3 rows.
    ab("Vec3A cross", &blocks, |b| sink(b.fv3a[0].cross(b.fv3a[1])), |b| sink(b.gv3a[0].cross(b.gv3a[1])));
    ab("Vec3A dot", &blocks, |b| sink(b.fv3a[0].dot(b.fv3a[1])), |b| sink(b.gv3a[0].dot(b.gv3a[1])));
    ab(
        "Vec3A normalize",
        &blocks,
        |b| sink(b.fv3a[0].normalize_or_zero()),
        |b| sink(b.gv3a[0].normalize_or_zero()),
    );
    ab("Vec3A return self", &blocks, |b| sink(black_box(b.fv3a[0])), |b| sink(black_box(b.gv3a[0])));
    ab("affine multiply", &blocks, |b| sink(b.fr.3 * b.fr.3), |b| sink(b.gl.3 * b.gl.3));
    ab("mat4 multiply (held)", &blocks, |b| sink(b.fr.1 * b.fr.1), |b| sink(b.gl.1 * b.gl.1));
    // Return self: the value read from memory and handed back through black_box.
    ab("vec3 return self", &blocks, |b| sink(black_box(b.fv3[0])), |b| sink(black_box(b.gv3[0])));
    ab("mat3 return self", &blocks, |b| sink(black_box(b.fr.0)), |b| sink(black_box(b.gl.0)));
    ab("mat4 return self", &blocks, |b| sink(black_box(b.fr.1)), |b| sink(black_box(b.gl.1)));
    ab("quat return self", &blocks, |b| sink(black_box(b.fr.2)), |b| sink(black_box(b.gl.2)));
    ab("affine return self", &blocks, |b| sink(black_box(b.fr.3)), |b| sink(black_box(b.gl.3)));
    ab("Transform return self", &blocks, |b| sink(black_box(b.fr.4)), |b| sink(black_box(b.gl.3)));
}
