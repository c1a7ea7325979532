//! The colour cube of the book (section 4.4, `colorcube`) and the matrices of the lecture's
//! `reshape` and `display` callbacks, computed through `frames3d_gl`.

use frames3d_gl::{self as gl, Context, MatrixMode};

/// The eight vertices, numbered as in the book.
pub const VERTICES: [[f32; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// The six faces, each a polygon of four vertex numbers, as the book's `colorcube` draws them.
pub const FACES: [[usize; 4]; 6] =
    [[0, 3, 2, 1], [2, 3, 7, 6], [0, 4, 7, 3], [1, 2, 6, 5], [4, 5, 6, 7], [0, 1, 5, 4]];

/// A vertex's colour: its coordinates mapped from −1…1 to 0…1 (0 black, 1 red, 2 yellow,
/// 3 green, 4 blue, 5 magenta, 6 white, 7 cyan).
pub fn colour(vertex: usize) -> [f32; 3] {
    VERTICES[vertex].map(|c| (c + 1.0) / 2.0)
}

/// The faces as triangles, position then colour per vertex: each polygon `a b c d` as the
/// fan `a b c`, `a c d`, the way OpenGL splits a `GL_POLYGON`.
pub fn triangles() -> Vec<[f32; 6]> {
    let mut out = Vec::with_capacity(36);
    for [a, b, c, d] in FACES {
        for v in [a, b, c, a, c, d] {
            let [x, y, z] = VERTICES[v];
            let [r, g, bl] = colour(v);
            out.push([x, y, z, r, g, bl]);
        }
    }
    out
}

/// The lecture's `reshape`: `glOrtho(−2, 2, −2h/w, 2h/w, −10, 10)` when `w ≤ h`, else
/// `glOrtho(−2w/h, 2w/h, −2, 2, −10, 10)`, on the projection stack of `ctx`. The quotients
/// are those of the C program: `(GLfloat)` sizes in a `double` expression.
pub fn reshape(ctx: &mut Context, w: u32, h: u32) {
    let (w, h) = (w.max(1) as f32 as f64, h.max(1) as f32 as f64);
    ctx.matrix_mode(gl::PROJECTION).expect("GL_PROJECTION is a valid mode");
    ctx.load_identity();
    let r = if w <= h {
        ctx.ortho(-2.0, 2.0, -2.0 * h / w, 2.0 * h / w, -10.0, 10.0)
    } else {
        ctx.ortho(-2.0 * w / h, 2.0 * w / h, -2.0, 2.0, -10.0, 10.0)
    };
    r.expect("the reshape's ortho is never degenerate");
    ctx.matrix_mode(gl::MODELVIEW).expect("GL_MODELVIEW is a valid mode");
}

/// The lecture's `display`: `glLoadIdentity(); glRotatef(θ0, 1,0,0); glRotatef(θ1, 0,1,0);
/// glRotatef(θ2, 0,0,1)` on the model-view stack of `ctx`.
pub fn display(ctx: &mut Context, theta: [f32; 3]) {
    ctx.matrix_mode(gl::MODELVIEW).expect("GL_MODELVIEW is a valid mode");
    ctx.load_identity();
    ctx.rotate(theta[0], 1.0, 0.0, 0.0);
    ctx.rotate(theta[1], 0.0, 1.0, 0.0);
    ctx.rotate(theta[2], 0.0, 0.0, 1.0);
}

/// The projection and model-view matrices for a frame (column-major, ready for
/// `glUniformMatrix4fv(…, GL_FALSE, …)`).
pub fn matrices(ctx: &Context) -> ([f32; 16], [f32; 16]) {
    (ctx.get_matrix(MatrixMode::Projection), ctx.get_matrix(MatrixMode::ModelView))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_are_the_books() {
        let names = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
            [0.0, 1.0, 1.0],
        ];
        for (v, c) in names.iter().enumerate() {
            assert_eq!(colour(v), *c, "vertex {v}");
        }
    }

    #[test]
    fn faces_are_outward_and_cover_the_cube() {
        // Each face's vertices run counter-clockwise seen from outside: the normal by the
        // right-hand rule points away from the centre.
        for f in FACES {
            let p = f.map(|v| frames3d::Vec3::from_array(VERTICES[v]));
            let n = (p[1] - p[0]).cross(p[2] - p[1]);
            let centre = (p[0] + p[1] + p[2] + p[3]) * 0.25;
            assert!(n.dot(centre) > 0.0, "face {f:?}");
        }
        let mut used = [0; 8];
        for f in FACES {
            for v in f {
                used[v] += 1;
            }
        }
        assert_eq!(used, [3; 8]);
        assert_eq!(triangles().len(), 36);
    }

    #[test]
    fn reshape_keeps_the_aspect() {
        let mut ctx = Context::new();
        reshape(&mut ctx, 400, 200);
        let (p, _) = matrices(&ctx);
        assert_eq!((p[0], p[5]), (0.25, 0.5)); // x from −4…4, y from −2…2
        reshape(&mut ctx, 200, 400);
        let (p, _) = matrices(&ctx);
        assert_eq!((p[0], p[5]), (0.5, 0.25));
        assert_eq!(ctx.current_mode(), MatrixMode::ModelView);
    }

    #[test]
    fn display_is_rx_ry_rz() {
        let mut ctx = Context::new();
        display(&mut ctx, [90.0, 0.0, 0.0]);
        let (_, m) = matrices(&ctx);
        assert_eq!((m[6], m[9]), (1.0, -1.0)); // y → z
    }
}
