// The SIMD kernels are not part of the API: `Real` is the scalar and nothing else.
use frames3d::Real;

fn main() {
    let m = [[1.0f32, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    let _ = <f32 as Real>::mat4_inverse(m);
}
