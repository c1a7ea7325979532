//! The inverses against an `f64` oracle, on `f32` matrices of every kind (raw bits, and small
//! integers times a common power of two, where dependent and nearly dependent columns are
//! common): never a panic; `Ok` only with finite elements and within the rustdoc's bound
//! (16·κ·ε of the exact inverse, relative, Frobenius norm) where κ < 1/(512ε); `Singular`
//! only where κ ≥ 1/(512ε) (the guarantee's other half); `Overflow` only where the inverse
//! is beyond f32; `NonFinite` only for non-finite input. The `f64` inverses: never a panic,
//! `Ok` only with finite elements.
#![no_main]

use frames3d::{DMat3, DMat4, Error, Mat3, Mat4};
use libfuzzer_sys::fuzz_target;
use nalgebra::DMatrix;

const EPS: f64 = f32::EPSILON as f64;

/// `N²` f32 elements from the bytes: raw bits (mode 0), or `i8/16 · 2ᵉ` with one `e` for the
/// whole matrix (mode 1).
fn elements(data: &[u8], n: usize) -> Option<Vec<f32>> {
    let (&mode, rest) = data.split_first()?;
    if mode % 2 == 0 {
        let v: Vec<f32> =
            rest.chunks_exact(4).take(n * n).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
        (v.len() == n * n).then_some(v)
    } else {
        let (&e, rest) = rest.split_first()?;
        let e = i32::from(e) - 150;
        let scale = 2f64.powi(e);
        let v: Vec<f32> =
            rest.iter().take(n * n).map(|&b| (f64::from(b as i8) / 16.0 * scale) as f32).collect();
        (v.len() == n * n).then_some(v)
    }
}

/// `(κ_F, A⁻¹)` in f64 (LU, refined once), or `None` where the oracle finds A singular or
/// cannot tell (κ beyond 10¹²: its own error would then be near what is checked).
fn oracle(a: &[f32], n: usize) -> Option<(f64, DMatrix<f64>)> {
    let m = DMatrix::from_iterator(n, n, a.iter().map(|&v| f64::from(v)));
    let x = m.clone().lu().try_inverse()?;
    // Refined only where the LU itself finds κ small: for a nearly singular matrix the
    // rounded residual makes the "refined" inverse garbage (once, one of κ ≈ 20 for κ = 10¹⁷).
    let trusted = |x: &DMatrix<f64>| {
        let kappa = m.norm() * x.norm();
        (kappa.is_finite() && kappa < 1e12 && x.iter().all(|v| v.is_finite())).then_some(kappa)
    };
    trusted(&x)?;
    let x = &x + &x * (DMatrix::identity(n, n) - &m * &x);
    Some((trusted(&x)?, x))
}

fn check(a: &[f32], n: usize, got: Result<Vec<f32>, Error>) {
    if a.iter().any(|v| !v.is_finite()) {
        assert_eq!(got, Err(Error::NonFinite), "{a:?}");
        return;
    }
    let limit = 1.0 / (512.0 * EPS);
    match (&got, oracle(a, n)) {
        (Ok(x), Some((kappa, exact))) => {
            assert!(x.iter().all(|v| v.is_finite()), "{a:?}: {x:?}");
            let (mut num, mut den) = (0.0, 0.0);
            for (g, w) in x.iter().zip(exact.iter()) {
                num += (f64::from(*g) - w).powi(2);
                den += w * w;
            }
            let err = (num / den).sqrt();
            // Elements of the inverse that are subnormal in f32 lose their relative precision;
            // allow for that absolute rounding.
            let floor = f64::from(f32::MIN_POSITIVE) * (n * n) as f64 / den.sqrt();
            if kappa < limit {
                assert!(err <= 16.0 * kappa * EPS + floor, "{a:?}: κ {kappa:e}, error {err:e}");
            }
        }
        (Ok(x), None) => assert!(x.iter().all(|v| v.is_finite()), "{a:?}: {x:?}"),
        (Err(Error::Singular), Some((kappa, _))) => {
            assert!(kappa >= limit, "{a:?}: Singular with κ {kappa:e}")
        }
        (Err(Error::Overflow), Some((_, exact))) => {
            let largest = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(largest > f64::from(f32::MAX) * 0.5, "{a:?}: Overflow with largest {largest:e}");
        }
        (Err(Error::Singular | Error::Overflow), None) => {}
        (Err(e), _) => panic!("{a:?}: unexpected {e:?}"),
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, data)) = data.split_first() else { return };
    match which % 4 {
        0 => {
            let Some(a) = elements(data, 3) else { return };
            let m = Mat3::from_cols_array(&a.clone().try_into().unwrap());
            check(&a, 3, m.try_inverse().map(|x| x.to_cols_array().to_vec()));
        }
        1 => {
            let Some(a) = elements(data, 4) else { return };
            let m = Mat4::from_cols_array(&a.clone().try_into().unwrap());
            check(&a, 4, m.try_inverse().map(|x| x.to_cols_array().to_vec()));
        }
        2 => {
            // Affine: the last row forced to (0, 0, 0, 1) for half the inputs.
            let Some(mut a) = elements(data, 4) else { return };
            if which & 4 == 0 {
                (a[3], a[7], a[11], a[15]) = (0.0, 0.0, 0.0, 1.0);
            }
            let got = Mat4::from_cols_array(&a.clone().try_into().unwrap()).try_inverse_affine();
            let affine = a[3] == 0.0 && a[7] == 0.0 && a[11] == 0.0 && a[15] == 1.0;
            if a.iter().all(|v| v.is_finite()) && !affine {
                assert_eq!(got, Err(Error::NotAffine), "{a:?}");
            } else {
                check(&a, 4, got.map(|x| x.to_cols_array().to_vec()));
            }
        }
        _ => {
            // f64, from the same f32 elements widened and scaled far beyond f32's range.
            let Some(a) = elements(data, 4) else { return };
            let s = 2f64.powi(i32::from(which >> 2) * 16 - 1000);
            let a64: Vec<f64> = a.iter().map(|&v| f64::from(v) * s).collect();
            if let Ok(x) = DMat4::from_cols_array(&a64.clone().try_into().unwrap()).try_inverse() {
                assert!(x.to_cols_array().iter().all(|v| v.is_finite()), "{a64:?}");
            }
            let a3 = [a64[0], a64[1], a64[2], a64[4], a64[5], a64[6], a64[8], a64[9], a64[10]];
            if let Ok(x) = DMat3::from_cols_array(&a3).try_inverse() {
                assert!(x.to_cols_array().iter().all(|v| v.is_finite()), "{a3:?}");
            }
        }
    }
});
