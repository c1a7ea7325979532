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
        let q = frames3d::Quat::try_from_axis_angle(frames3d::Vec3::from_array(self.axis()), self.f() * 3.0)
            .unwrap();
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
        g.warm_up_time(Duration::from_millis(200))
            .measurement_time(Duration::from_millis(400))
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

fn batches(c: &mut Criterion) {
    let mut rng = Rng(5);
    single::points(c, &mut rng);
    double::points(c, &mut Rng(5));
    let params: Vec<([f32; 3], [f32; 3], f32, f32)> =
        (0..100_000).map(|_| (rng.v3(), rng.axis(), rng.f() * 3.0, 1.0 + rng.f().abs())).collect();
    let mut g = settings(c, "compose 100000 model matrices");
    g.throughput(Throughput::Elements(100_000));
    let mut out_fr = vec![frames3d::Mat4::IDENTITY; params.len()];
    g.bench_function("frames", |b| {
        b.iter(|| {
            for (o, (t, u, a, s)) in out_fr.iter_mut().zip(&params) {
                let q = frames3d::Quat::try_from_axis_angle(frames3d::Vec3::from_array(*u), *a)
                    .unwrap_or_default();
                *o = frames3d::Mat4::from_scale_rotation_translation(
                    frames3d::Vec3::splat(*s),
                    q,
                    frames3d::Vec3::from_array(*t),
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

/// The f32 single operations (`suite.rs`).
mod single {
    #![allow(clippy::useless_conversion)]
    use super::*;
    type R = f32;
    const PREFIX: &str = "";
    mod fr {
        pub use frames3d::{Mat3, Mat4, Point3, Quat, Transform, Vec3, Vec4};
    }
    mod gl {
        pub use glam::{Affine3A as Affine, Mat3, Mat4, Quat, Vec3, Vec4};
    }
    mod uv {
        pub use ultraviolet::{Bivec3, Mat3, Mat3x8 as Mat3x, Mat4, Rotor3, Vec3, Vec3x8 as Vec3x, Vec4};
    }
    const LANES: usize = 8;
    const UV_WIDE: &str = "ultraviolet Vec3x8";
    fn w<const N: usize>(a: [f32; N]) -> [R; N] {
        a
    }
    fn wf(x: f32) -> R {
        x
    }
    include!("common/suite.rs");
    include!("common/points.rs");
}

/// The same in f64: the same inputs, widened.
mod double {
    use super::*;
    type R = f64;
    const PREFIX: &str = "f64 ";
    mod fr {
        pub use frames3d::{
            DMat3 as Mat3, DMat4 as Mat4, DPoint3 as Point3, DQuat as Quat, DTransform as Transform,
            DVec3 as Vec3, DVec4 as Vec4,
        };
    }
    mod gl {
        pub use glam::{
            DAffine3 as Affine, DMat3 as Mat3, DMat4 as Mat4, DQuat as Quat, DVec3 as Vec3, DVec4 as Vec4,
        };
    }
    mod uv {
        pub use ultraviolet::{
            DBivec3 as Bivec3, DMat3 as Mat3, DMat3x4 as Mat3x, DMat4 as Mat4, DRotor3 as Rotor3,
            DVec3 as Vec3, DVec3x4 as Vec3x, DVec4 as Vec4,
        };
    }
    const LANES: usize = 4;
    const UV_WIDE: &str = "ultraviolet DVec3x4";
    fn w<const N: usize>(a: [f32; N]) -> [R; N] {
        a.map(R::from)
    }
    fn wf(x: f32) -> R {
        R::from(x)
    }
    include!("common/suite.rs");
    include!("common/points.rs");
}

criterion_group!(
    benches,
    single::mat4,
    single::mat3,
    single::transforms,
    single::quats,
    single::vectors,
    batches,
    double::mat4,
    double::mat3,
    double::transforms,
    double::quats,
    double::vectors
);
criterion_main!(benches);
