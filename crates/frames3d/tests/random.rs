//! The `rand` feature, tested statistically (fixed seeds, so the verdicts are reproducible;
//! each bound is five standard errors or a Kolmogorov–Smirnov critical value at 0.1 %):
//! unit vectors uniform on the sphere, rotations uniform on SO(3).
#![cfg(feature = "rand")]

use frames3d::random::{UniformRotation, UnitSphere};
use frames3d::{DMat3, DQuat, DVec3, Mat3, Quat, Transform, Vec3};
use rand::{Rng, SeedableRng, rngs::StdRng};

const N: usize = 100_000;

/// Moments of points that should be uniform on the sphere: every mean near 0, every
/// `E[xᵢ²]` near 1/3, every `E[xᵢxⱼ]` near 0.
fn assert_uniform_on_sphere(points: &[[f64; 3]]) {
    let n = points.len() as f64;
    let se = |var: f64| 5.0 * (var / n).sqrt();
    for i in 0..3 {
        let mean = points.iter().map(|p| p[i]).sum::<f64>() / n;
        assert!(mean.abs() < se(1.0 / 3.0), "mean of {i}: {mean}");
        let sq = points.iter().map(|p| p[i] * p[i]).sum::<f64>() / n;
        assert!((sq - 1.0 / 3.0).abs() < se(4.0 / 45.0), "E[x{i}²] = {sq}");
        let j = (i + 1) % 3;
        let cross = points.iter().map(|p| p[i] * p[j]).sum::<f64>() / n;
        assert!(cross.abs() < se(1.0 / 15.0), "E[x{i}x{j}] = {cross}");
    }
    // Octants: each 1/8 of the points (chi-square with 7 degrees of freedom, 0.1 % level 24.3).
    let mut counts = [0usize; 8];
    for p in points {
        counts[usize::from(p[0] > 0.0) | usize::from(p[1] > 0.0) << 1 | usize::from(p[2] > 0.0) << 2] += 1;
    }
    let e = n / 8.0;
    let chi2: f64 = counts.iter().map(|&c| (c as f64 - e).powi(2) / e).sum();
    assert!(chi2 < 24.3, "octants {counts:?}, χ² {chi2}");
}

#[test]
fn unit_vectors_are_uniform_on_the_sphere() {
    let mut rng = StdRng::seed_from_u64(1);
    let v: Vec<DVec3> = (0..N).map(|_| rng.sample(UnitSphere)).collect();
    assert!(v.iter().all(|v| (v.length() - 1.0).abs() < 4.0 * f64::EPSILON));
    assert_uniform_on_sphere(&v.iter().map(|v| v.to_array()).collect::<Vec<_>>());
    let v: Vec<Vec3> = (0..N).map(|_| rng.sample(UnitSphere)).collect();
    assert!(v.iter().all(|v| (v.length() - 1.0).abs() < 4.0 * f32::EPSILON));
    assert_uniform_on_sphere(&v.iter().map(|v| v.to_array().map(f64::from)).collect::<Vec<_>>());
}

#[test]
fn rotations_are_uniform_on_so3() {
    let mut rng = StdRng::seed_from_u64(2);
    let q: Vec<DQuat> = (0..N).map(|_| rng.sample(UniformRotation)).collect();
    assert!(q.iter().all(|q| (q.length() - 1.0).abs() < 4.0 * f64::EPSILON));
    // The rotation angle θ = 2·acos|w| has the Haar density (1 − cos θ)/π on [0, π], so the
    // distribution function (θ − sin θ)/π; Kolmogorov–Smirnov, 0.1 % critical value 1.95/√n.
    let mut theta: Vec<f64> = q.iter().map(|q| 2.0 * q.w.abs().min(1.0).acos()).collect();
    theta.sort_by(f64::total_cmp);
    let n = theta.len() as f64;
    let d = theta
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            let f = (t - t.sin()) / core::f64::consts::PI;
            (f - i as f64 / n).abs().max(((i + 1) as f64 / n - f).abs())
        })
        .fold(0.0, f64::max);
    assert!(d < 1.95 / n.sqrt(), "KS statistic {d}");
    // A fixed direction, rotated, is uniform on the sphere; so are the matrices' columns.
    assert_uniform_on_sphere(&q.iter().map(|q| (*q * DVec3::Z).to_array()).collect::<Vec<_>>());
    let m: Vec<DMat3> = (0..N).map(|_| rng.sample(UniformRotation)).collect();
    assert_uniform_on_sphere(&m.iter().map(|m| m.col(0).to_array()).collect::<Vec<_>>());
    // Each a rotation: orthonormal with determinant 1.
    for m in m.iter().take(1000) {
        assert!((m.determinant() - 1.0).abs() < 1e-12);
        assert!((m.transpose() * *m - DMat3::IDENTITY).to_cols_array().iter().all(|v| v.abs() < 1e-12));
    }
}

#[test]
fn f32_rotations_and_transforms() {
    let mut rng = StdRng::seed_from_u64(3);
    let q: Vec<Quat> = (0..N).map(|_| rng.random()).collect();
    assert!(q.iter().all(|q| (q.length() - 1.0).abs() < 4.0 * f32::EPSILON));
    assert_uniform_on_sphere(&q.iter().map(|q| (*q * Vec3::X).to_array().map(f64::from)).collect::<Vec<_>>());
    let t: Transform = rng.sample(UniformRotation);
    let m: Mat3 = t.matrix().to_mat3();
    assert!((m.determinant() - 1.0).abs() < 1e-5);
}
