//! The NEON kernels for `f32` on aarch64, where NEON is always present. Each computes the same
//! operations in the same order as the scalar reference (`super::scalar`), lane by lane, so the
//! results are bit-identical (tested in `super::tests`, run under qemu in CI): a product and
//! a sum are two instructions here (`fmul`, `fadd`), never a fused `fmla`, whose single
//! rounding would differ.
//!
//! The kernels are the products, the quaternion product and conjugate, (in [`inverse`]) the
//! determinant and the inverses, (in [`quat`]) the quaternion of a matrix and slerp, and (in
//! [`rotation`]) the rotation about a point; the batch loop is the scalar one, which LLVM
//! vectorises on aarch64.

use core::arch::aarch64::*;

pub(crate) mod inverse;
pub(crate) mod quat;
pub(crate) mod rotation;

/// The kernel overrides for `f32`, spliced into its `impl Kernels`.
macro_rules! kernels {
    () => {
        #[inline]
        fn mat4_mul_vec4(m: &[[f32; 4]; 4], v: [f32; 4]) -> [f32; 4] {
            // SAFETY: NEON is part of aarch64; the loads and stores are of [f32; 4].
            unsafe {
                let c = crate::kernels::neon_f32::load(m);
                crate::kernels::neon_f32::to_array(crate::kernels::neon_f32::column(&c, v))
            }
        }

        #[inline]
        fn mat4_mul(a: &[[f32; 4]; 4], b: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
            use crate::kernels::neon_f32::{column, load, to_array};
            // SAFETY: as above.
            unsafe {
                let c = load(a);
                [
                    to_array(column(&c, b[0])),
                    to_array(column(&c, b[1])),
                    to_array(column(&c, b[2])),
                    to_array(column(&c, b[3])),
                ]
            }
        }

        #[inline]
        fn mat4_affine_mul(a: &[[f32; 4]; 4], b: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
            use crate::kernels::neon_f32::{load, to_array};
            use core::arch::aarch64::*;
            // SAFETY: as above.
            unsafe {
                let (c, d) = (load(a), load(b));
                // `b`'s columns loaded whole and multiplied by lane (as `column`); the last row
                // is set, as in the scalar code: lane 3 replaced by 0 or 1.
                let lin = |v: float32x4_t| crate::kernels::neon_f32::by_lanes3(&c, v);
                let set_w = |v: float32x4_t, w: f32| vsetq_lane_f32::<3>(w, v);
                [
                    to_array(set_w(lin(d[0]), 0.0)),
                    to_array(set_w(lin(d[1]), 0.0)),
                    to_array(set_w(lin(d[2]), 0.0)),
                    to_array(set_w(vaddq_f32(lin(d[3]), c[3]), 1.0)),
                ]
            }
        }

        // Inlined before LLVM's scalar replacement runs: later, the caller's copy of the point
        // stayed on the stack (five more instructions than glam's).
        #[inline(always)]
        fn mat4_affine_point(m: &[[f32; 4]; 4], p: [f32; 3]) -> [f32; 3] {
            use crate::kernels::neon_f32::{linear, load, to_array};
            use core::arch::aarch64::*;
            // SAFETY: as above. The fourth lane holds row 3 and is dropped.
            unsafe {
                let c = load(m);
                let [x, y, z, _] = to_array(vaddq_f32(linear(&c, p), c[3]));
                [x, y, z]
            }
        }

        #[inline]
        fn mat4_linear(m: &[[f32; 4]; 4], v: [f32; 3]) -> [f32; 3] {
            use crate::kernels::neon_f32::{linear, load, to_array};
            // SAFETY: as above.
            unsafe {
                let [x, y, z, _] = to_array(linear(&load(m), v));
                [x, y, z]
            }
        }

        #[inline]
        fn mat4_inverse(m: [[f32; 4]; 4]) -> Result<[[f32; 4]; 4], crate::Error> {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::inverse::inverse(m) }
        }

        #[inline(always)]
        fn mat3_inverse(m: [[f32; 3]; 3]) -> Result<[[f32; 3]; 3], crate::Error> {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::inverse::mat3_inverse(m) }
        }

        #[inline]
        fn mat4_affine_inverse(m: [[f32; 4]; 4]) -> Result<crate::kernels::Columns4<f32>, crate::Error> {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::inverse::affine_inverse::<true>(m) }
        }

        #[inline]
        fn affine3a_inverse(m: [[f32; 4]; 4]) -> Result<crate::kernels::Columns4<f32>, crate::Error> {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::inverse::affine_inverse::<false>(m) }
        }

        #[inline]
        fn mat4_determinant(m: &[[f32; 4]; 4]) -> f32 {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::inverse::determinant(m) }
        }

        #[inline(always)]
        fn rotation_about(u: [f32; 3], s: f32, c: f32, d: [f32; 3]) -> Option<[[[f32; 4]; 4]; 2]> {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::rotation::rotation_about(u, s, c, d) }
        }

        #[inline(always)]
        fn quat_from_mat3(m: [[f32; 3]; 3]) -> Result<[f32; 4], crate::Error> {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::quat::quat_from_mat3(m) }
        }

        #[inline]
        fn quat_slerp(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::quat::quat_slerp(a, b, t) }
        }

        #[inline]
        fn quat_conjugate(q: [f32; 4]) -> [f32; 4] {
            use core::arch::aarch64::*;
            // SAFETY: NEON is part of aarch64; a load of [f32; 4]. One xor of the three sign
            // bits, as `-x` flips them.
            unsafe {
                let n = 0x8000_0000u32;
                let sign = vld1q_u32([n, n, n, 0].as_ptr());
                let v = vreinterpretq_u32_f32(vld1q_f32(q.as_ptr()));
                crate::kernels::neon_f32::to_array(vreinterpretq_f32_u32(veorq_u32(v, sign)))
            }
        }

        #[inline]
        fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
            // SAFETY: NEON is part of aarch64.
            unsafe { crate::kernels::neon_f32::quat_mul(a, b) }
        }

        #[inline]
        fn mat4_transpose(m: &[[f32; 4]; 4]) -> [[f32; 4]; 4] {
            use crate::kernels::neon_f32::to_array;
            use core::arch::aarch64::*;
            // SAFETY: NEON is part of aarch64; `vld4q_f32` reads the sixteen floats of `m`.
            unsafe {
                // De-interleaving loads: element k of each column goes to register k.
                let t = vld4q_f32(m.as_ptr().cast());
                [to_array(t.0), to_array(t.1), to_array(t.2), to_array(t.3)]
            }
        }
    };
}
pub(super) use kernels;

/// The four columns of a column-major matrix.
#[inline(always)]
pub(crate) unsafe fn load(m: &[[f32; 4]; 4]) -> [float32x4_t; 4] {
    // SAFETY: NEON is part of aarch64; loads of [f32; 4].
    unsafe {
        [
            vld1q_f32(m[0].as_ptr()),
            vld1q_f32(m[1].as_ptr()),
            vld1q_f32(m[2].as_ptr()),
            vld1q_f32(m[3].as_ptr()),
        ]
    }
}

/// Bytes of a table lookup (`vqtbl1q_u8`) that moves lanes `[a, b, c, d]` into place.
pub(crate) const fn lanes(l: [u8; 4]) -> [u8; 16] {
    let mut t = [0; 16];
    let mut i = 0;
    while i < 16 {
        t[i] = l[i / 4] * 4 + (i % 4) as u8;
        i += 1;
    }
    t
}

/// The lanes of `v` rearranged by a table of [`lanes`].
#[inline(always)]
pub(crate) unsafe fn permute(v: float32x4_t, table: &[u8; 16]) -> float32x4_t {
    // SAFETY: NEON is part of aarch64; a load of sixteen bytes.
    unsafe { vreinterpretq_f32_u8(vqtbl1q_u8(vreinterpretq_u8_f32(v), vld1q_u8(table.as_ptr()))) }
}

/// The 4×4 transpose: element j of each of `r` in result j (`trn1`/`trn2` on pairs of lanes,
/// then `zip` on pairs of pairs; results a caller does not use are not computed).
#[inline(always)]
pub(crate) unsafe fn transpose(r: [float32x4_t; 4]) -> [float32x4_t; 4] {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let pairs = |v: float32x4_t| vreinterpretq_f64_f32(v);
        let (e01, o01) = (pairs(vtrn1q_f32(r[0], r[1])), pairs(vtrn2q_f32(r[0], r[1])));
        let (e23, o23) = (pairs(vtrn1q_f32(r[2], r[3])), pairs(vtrn2q_f32(r[2], r[3])));
        [vzip1q_f64(e01, e23), vzip1q_f64(o01, o23), vzip2q_f64(e01, e23), vzip2q_f64(o01, o23)]
            .map(|v| vreinterpretq_f32_f64(v))
    }
}

/// The four lanes as an array.
#[inline(always)]
pub(crate) unsafe fn to_array(v: float32x4_t) -> [f32; 4] {
    // SAFETY: the same size, and any bits are valid f32s.
    unsafe { core::mem::transmute::<float32x4_t, [f32; 4]>(v) }
}

/// `(c₀·x + c₁·y) + c₂·z` on four lanes.
#[inline(always)]
pub(crate) unsafe fn linear(c: &[float32x4_t; 4], v: [f32; 3]) -> float32x4_t {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let s = vaddq_f32(vmulq_n_f32(c[0], v[0]), vmulq_n_f32(c[1], v[1]));
        vaddq_f32(s, vmulq_n_f32(c[2], v[2]))
    }
}

/// `((c₀·x + c₁·y) + c₂·z) + c₃·w` on four lanes: one column of a product. `v` is loaded as
/// one vector and multiplied by lane (`vmulq_n_f32` of its elements moved them through integer
/// registers: 42 instructions for a 4×4 product instead of 34).
#[inline(always)]
pub(crate) unsafe fn column(c: &[float32x4_t; 4], v: [f32; 4]) -> float32x4_t {
    // SAFETY: NEON is part of aarch64; a load of [f32; 4].
    unsafe {
        let v = vld1q_f32(v.as_ptr());
        vaddq_f32(by_lanes3(c, v), vmulq_laneq_f32::<3>(c[3], v))
    }
}

/// `(c₀·v₀ + c₁·v₁) + c₂·v₂` on four lanes, `v` in a register: a vector under the first
/// three columns, multiplied by lane.
#[inline(always)]
pub(crate) unsafe fn by_lanes3(c: &[float32x4_t; 4], v: float32x4_t) -> float32x4_t {
    // SAFETY: NEON is part of aarch64.
    unsafe {
        let s = vaddq_f32(vmulq_laneq_f32::<0>(c[0], v), vmulq_laneq_f32::<1>(c[1], v));
        vaddq_f32(s, vmulq_laneq_f32::<2>(c[2], v))
    }
}

/// The Hamilton product `[x, y, z, w]` as `scalar::quat_mul` sums it:
/// `((a_w·b + a_x·b₁) + a_y·b₂) + a_z·b₃` with `b₁ = (b_w, −b_z, b_y, −b_x)`,
/// `b₂ = (b_z, b_w, −b_x, −b_y)`, `b₃ = (−b_y, b_x, b_w, −b_z)`; adding a negated product is
/// the scalar code's subtraction, bit for bit.
#[inline(always)]
pub(crate) unsafe fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    // SAFETY: NEON is part of aarch64; loads of [f32; 4].
    unsafe {
        let (va, vb) = (vld1q_f32(a.as_ptr()), vld1q_f32(b.as_ptr()));
        let sign = |s: [u32; 4]| vld1q_u32(s.as_ptr());
        let flip =
            |v: float32x4_t, s: uint32x4_t| vreinterpretq_f32_u32(veorq_u32(vreinterpretq_u32_f32(v), s));
        let n = 0x8000_0000;
        let swapped = vrev64q_f32(vb); // (y, x, w, z)
        let halves = vextq_f32::<2>(vb, vb); // (z, w, x, y)
        let b1 = flip(vrev64q_f32(halves), sign([0, n, 0, n])); // (w, z, y, x)
        let b2 = flip(halves, sign([0, 0, n, n]));
        let b3 = flip(swapped, sign([n, 0, 0, n]));
        let s = vaddq_f32(vmulq_laneq_f32::<3>(vb, va), vmulq_laneq_f32::<0>(b1, va));
        let s = vaddq_f32(s, vmulq_laneq_f32::<1>(b2, va));
        to_array(vaddq_f32(s, vmulq_laneq_f32::<2>(b3, va)))
    }
}
