// The point batches for both precisions, included like `suite.rs`; `uv::Vec3x` and
// `uv::Mat3x` are ultraviolet's wide types of `LANES` lanes, named `UV_WIDE` in the table.

/// Transforming 1,000 and 1,000,000 points by one affine transform.
pub fn points(c: &mut Criterion, rng: &mut Rng) {
    let m = w(rng.affine());
    for n in [1_000usize, 1_000_000] {
        let points: Vec<[R; 3]> = (0..n).map(|_| w(rng.v3())).collect();
        let mut out = vec![[0.0; 3]; n];
        let mut g = settings(c, &format!("{PREFIX}transform {n} points"));
        g.throughput(Throughput::Bytes((n * 3 * size_of::<R>()) as u64));
        let t = fr::Transform::try_from_matrix(fr::Mat4::from_cols_array(&m)).unwrap();
        g.bench_function("frames", |b| {
            b.iter(|| {
                t.transform_points(&points, &mut out);
                black_box(&out);
            })
        });
        g.bench_function("frames, point by point", |b| {
            b.iter(|| {
                for (o, p) in out.iter_mut().zip(&points) {
                    *o = (t * fr::Point3::from_array(*p)).to_array();
                }
                black_box(&out);
            })
        });
        let ga = gl::Affine::from_mat4(gl::Mat4::from_cols_array(&m));
        g.bench_function("glam", |b| {
            b.iter(|| {
                for (o, p) in out.iter_mut().zip(&points) {
                    *o = ga.transform_point3(gl::Vec3::from_array(*p)).to_array();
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
        // ultraviolet's wide types: LANES points to structure-of-arrays and back.
        let col = |j: usize| uv::Vec3x::splat(uv::Vec3::new(m[4 * j], m[4 * j + 1], m[4 * j + 2]));
        let um = uv::Mat3x::new(col(0), col(1), col(2));
        let ut = uv::Vec3x::splat(uv::Vec3::new(m[12], m[13], m[14]));
        g.bench_function(UV_WIDE, |b| {
            b.iter(|| {
                // n is a multiple of LANES
                for (s, d) in points.chunks_exact(LANES).zip(out.chunks_exact_mut(LANES)) {
                    let v: [uv::Vec3; LANES] = core::array::from_fn(|k| uv::Vec3::from(s[k]));
                    let r: [uv::Vec3; LANES] = (um * uv::Vec3x::from(v) + ut).into();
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
}
