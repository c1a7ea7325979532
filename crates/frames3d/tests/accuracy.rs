//! Error bounds of the fast paths that are not bit-identical to a slower formula: measured
//! against the same computation in f64 (or in closed form), over many random inputs. The
//! bounds are stated in units of `f32::EPSILON` (the spacing of f32 at 1, "ulps of 1") and
//! are also given in the rustdoc of each function.

use frames3d::{DQuat, DVec3, Quat, Vec3};

/// xorshift64*: the same inputs every run.
struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn unit_quat(&mut self) -> DQuat {
        loop {
            let q = DQuat::from_wxyz(self.f(), self.f(), self.f(), self.f());
            if q.length() > 0.1 {
                return q.try_normalize().unwrap();
            }
        }
    }
}

fn err(a: Quat, b: DQuat) -> f64 {
    let d = [a.w as f64 - b.w, a.x as f64 - b.x, a.y as f64 - b.y, a.z as f64 - b.z];
    d.iter().fold(0.0f64, |m, x| m.max(x.abs())) / f32::EPSILON as f64
}

/// `Quat::from_mat3` (one normalisation of the largest-term candidate): within 2 ulps of 1
/// of the same matrix's quaternion computed in f64, at every angle up to 180°.
#[test]
fn quaternion_from_matrix_is_within_two_ulps() {
    let mut rng = Rng(11);
    let mut worst = 0.0f64;
    for _ in 0..200_000 {
        let q = rng.unit_quat();
        let m32 = q.cast::<f32>().to_mat3();
        let exact = DQuat::try_from_mat3(m32.cast::<f64>()).unwrap();
        worst = worst.max(err(Quat::try_from_mat3(m32).unwrap(), exact));
    }
    println!("from_mat3: worst {worst:.2} ulps of 1");
    assert!(worst <= 2.0, "from_mat3 error {worst} ulps");
}

/// `Quat::slerp` (the sinc series): within 2 ulps of 1 of slerp in f64 by the textbook
/// formula `(sin((1−t)θ) a + sin(tθ) b) / sin θ`, for angles from 1e-3 to 180°.
#[test]
fn slerp_is_within_two_ulps() {
    let mut rng = Rng(12);
    let mut worst = 0.0f64;
    for i in 0..100_000 {
        let a = rng.unit_quat().cast::<f32>();
        // b at a chosen angle from a, so small angles are covered too.
        let angle =
            if i % 2 == 0 { 10f64.powf(-3.0 * rng.f().abs()) } else { rng.f().abs() * std::f64::consts::PI };
        let axis = DVec3::new(rng.f(), rng.f(), rng.f());
        let Ok(step) = DQuat::try_from_axis_angle(axis, angle) else { continue };
        let b = (step * a.cast::<f64>()).cast::<f32>();
        let t = rng.f().abs() as f32;
        // The f32 inputs are unit only to rounding; the reference takes them exactly unit.
        let (a64, b64) = (a.cast::<f64>().try_normalize().unwrap(), b.cast::<f64>().try_normalize().unwrap());
        let b64 = if a64.dot(b64) < 0.0 { -b64 } else { b64 };
        let theta = a64.dot(b64).clamp(-1.0, 1.0).acos();
        let exact = if theta < 1e-9 {
            a64
        } else {
            let (wa, wb) =
                (((1.0 - t as f64) * theta).sin() / theta.sin(), (t as f64 * theta).sin() / theta.sin());
            (a64 * wa + b64 * wb).try_normalize().unwrap()
        };
        worst = worst.max(err(a.slerp(b, t), exact));
    }
    println!("slerp: worst {worst:.2} ulps of 1");
    assert!(worst <= 2.0, "slerp error {worst} ulps");
}

/// `DQuat::slerp` (its own f64 arctangent and the sinc series) against the same formula
/// with the platform's `atan2` and `sin`, `(sin((1−t)θ) a + sin(tθ) b) / sin θ` normalised with
/// `θ = 2·atan2(|a − b|, |a + b|)`: within 3 ulps of 1 in f64 (measured 2.00, the same as
/// with the platform's `atan2` and Horner's scheme, which slerp used before), angles 1e-6 to 180°.
#[test]
fn f64_slerp_agrees_with_the_libm_formula() {
    let mut rng = Rng(13);
    let mut worst = 0.0f64;
    for i in 0..100_000 {
        let a = rng.unit_quat();
        let angle =
            if i % 2 == 0 { 10f64.powf(-6.0 * rng.f().abs()) } else { rng.f().abs() * std::f64::consts::PI };
        let Ok(step) = DQuat::try_from_axis_angle(DVec3::new(rng.f(), rng.f(), rng.f()), angle) else {
            continue;
        };
        let b = step * a;
        let t = rng.f().abs();
        let (lm, lp) = ((a - b).length(), (a + b).length());
        let (b, (lm, lp)) = if lm <= lp { (b, (lm, lp)) } else { (-b, (lp, lm)) };
        let theta = 2.0 * lm.atan2(lp);
        let exact = if theta == 0.0 {
            a
        } else {
            (a * ((1.0 - t) * theta).sin() + b * (t * theta).sin()).try_normalize().unwrap()
        };
        let got = a.slerp(b, t);
        let d = [got.w - exact.w, got.x - exact.x, got.y - exact.y, got.z - exact.z];
        worst = worst.max(d.iter().fold(0.0f64, |m, x| m.max(x.abs())) / f64::EPSILON);
    }
    println!("f64 slerp: worst {worst:.2} ulps of 1 from the libm formula");
    assert!(worst <= 3.0, "f64 slerp differs by {worst} ulps");
}

/// The lecture's C in closed form agrees with the product T(p0) R T(−p0) to a few ulps of
/// the translation's size.
#[test]
fn rotation_about_matches_the_product_form() {
    let mut rng = Rng(13);
    for _ in 0..10_000 {
        let axis = Vec3::new(rng.f() as f32, rng.f() as f32, rng.f() as f32 + 2.0);
        let p0 = frames3d::Point3::new(rng.f() as f32 * 10.0, rng.f() as f32 * 10.0, rng.f() as f32 * 10.0);
        let angle = rng.f() as f32 * 3.0;
        let d = p0.to_vector();
        let product = frames3d::Transform::translation(d)
            * frames3d::Transform::try_from_axis_angle(axis, angle).unwrap()
            * frames3d::Transform::translation(-d);
        let closed = frames3d::Transform::try_rotation_about(axis, angle, p0).unwrap();
        for (a, b) in closed.matrix().to_cols_array().iter().zip(&product.matrix().to_cols_array()) {
            assert!((a - b).abs() <= 4.0 * f32::EPSILON * 10.0, "{a} vs {b}");
        }
        for (a, b) in
            closed.inverse_matrix().to_cols_array().iter().zip(&product.inverse_matrix().to_cols_array())
        {
            assert!((a - b).abs() <= 4.0 * f32::EPSILON * 10.0, "{a} vs {b}");
        }
    }
}
