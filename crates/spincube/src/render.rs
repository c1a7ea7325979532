//! The renderer, shared by the window and the offscreen mode: a core-profile (or GLES 3)
//! shader program drawing the colour cube with the matrices the `frames3d_gl` context holds —
//! the fixed-function program ported the way `frames3d_gl` documents.

use glow::HasContext;

use frames3d::Mat4;
use frames3d_gl::Context;

use crate::cube;

// The matrices arrive in one std140 uniform block. The model-view goes in as its affine parts
// (what a `Transform` or glam's `Affine3A` holds): a `mat3` and a `vec3`, the two member types
// that std140 pads, so their bytes come from `to_std140`.
const VERTEX_SHADER: &str = r#"
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 colour;
layout(std140) uniform Matrices {
    mat4 projection;
    mat3 linear;
    vec3 translation;
};
out vec3 v_colour;
void main() {
    v_colour = colour;
    gl_Position = projection * vec4(linear * position + translation, 1.0);
}
"#;

/// The block's binding point.
const MATRICES_BINDING: u32 = 0;

const FRAGMENT_SHADER: &str = r#"
in vec3 v_colour;
out vec4 frag_colour;
void main() {
    frag_colour = vec4(v_colour, 1.0);
}
"#;

/// Draws the cube into whatever framebuffer is bound.
pub struct Renderer {
    gl: glow::Context,
    program: glow::Program,
    vao: glow::VertexArray,
    vbo: glow::Buffer,
    /// The uniform buffer behind the `Matrices` block.
    ubo: glow::Buffer,
    /// The OpenGL matrix state, as the C program's GL context held it.
    matrices: Context,
    background: [f32; 3],
    size: (u32, u32),
}

impl Renderer {
    /// Compiles the shaders and uploads the cube. `gles` selects GLSL ES 3.00 instead of
    /// GLSL 3.30 core.
    ///
    /// # Safety
    /// The GL context behind `gl` must be current on this thread.
    pub unsafe fn new(gl: glow::Context, gles: bool, background: [f32; 3]) -> Result<Self, String> {
        let header = if gles { "#version 300 es\nprecision mediump float;\n" } else { "#version 330 core\n" };
        unsafe {
            let program = gl.create_program()?;
            let mut shaders = Vec::new();
            for (kind, source) in
                [(glow::VERTEX_SHADER, VERTEX_SHADER), (glow::FRAGMENT_SHADER, FRAGMENT_SHADER)]
            {
                let shader = gl.create_shader(kind)?;
                gl.shader_source(shader, &format!("{header}{source}"));
                gl.compile_shader(shader);
                if !gl.get_shader_compile_status(shader) {
                    return Err(format!("shader did not compile: {}", gl.get_shader_info_log(shader)));
                }
                gl.attach_shader(program, shader);
                shaders.push(shader);
            }
            gl.link_program(program);
            if !gl.get_program_link_status(program) {
                return Err(format!("shaders did not link: {}", gl.get_program_info_log(program)));
            }
            for s in shaders {
                gl.detach_shader(program, s);
                gl.delete_shader(s);
            }
            let vertices: Vec<f32> = cube::triangles().into_iter().flatten().collect();
            let bytes: Vec<u8> = vertices.iter().flat_map(|v| v.to_ne_bytes()).collect();
            let vao = gl.create_vertex_array()?;
            gl.bind_vertex_array(Some(vao));
            let vbo = gl.create_buffer()?;
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
            gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
            let stride = 6 * 4;
            gl.vertex_attrib_pointer_f32(0, 3, glow::FLOAT, false, stride, 0);
            gl.enable_vertex_attrib_array(0);
            gl.vertex_attrib_pointer_f32(1, 3, glow::FLOAT, false, stride, 3 * 4);
            gl.enable_vertex_attrib_array(1);
            let block = gl
                .get_uniform_block_index(program, "Matrices")
                .ok_or("the shader program has no uniform block `Matrices`")?;
            gl.uniform_block_binding(program, block, MATRICES_BINDING);
            // std140 puts the block's last member at 112..124; implementations round the
            // block's size up to 128 (Mesa) or not (ANGLE). The buffer holds the whole struct.
            let size =
                gl.get_active_uniform_block_parameter_i32(program, block, glow::UNIFORM_BLOCK_DATA_SIZE);
            if !usize::try_from(size)
                .is_ok_and(|s| (MatricesBlock::DATA_END..=size_of::<MatricesBlock>()).contains(&s))
            {
                return Err(format!(
                    "the `Matrices` block is {size} bytes, its std140 layout {}",
                    size_of::<MatricesBlock>()
                ));
            }
            let ubo = gl.create_buffer()?;
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(ubo));
            gl.buffer_data_size(glow::UNIFORM_BUFFER, size_of::<MatricesBlock>() as i32, glow::DYNAMIC_DRAW);
            gl.bind_buffer_base(glow::UNIFORM_BUFFER, MATRICES_BINDING, Some(ubo));
            gl.enable(glow::DEPTH_TEST);
            Ok(Self { gl, program, vao, vbo, ubo, matrices: Context::new(), background, size: (1, 1) })
        }
    }

    /// The GL function table, for the offscreen framebuffer.
    pub fn gl(&self) -> &glow::Context {
        &self.gl
    }

    /// The lecture's `reshape`: the viewport follows the size, the projection keeps the
    /// cube's aspect.
    pub fn reshape(&mut self, w: u32, h: u32) {
        self.size = (w.max(1), h.max(1));
        unsafe { self.gl.viewport(0, 0, self.size.0 as i32, self.size.1 as i32) };
        cube::reshape(&mut self.matrices, self.size.0, self.size.1);
    }

    /// The lecture's `display`: clear, set the model-view matrix from the angles, draw.
    pub fn display(&mut self, theta: [f32; 3]) {
        cube::display(&mut self.matrices, theta);
        let (_, modelview) = cube::matrices(&self.matrices);
        self.draw(modelview);
    }

    /// Clears and draws the cube with a model-view matrix of the caller's (column-major, as
    /// `glLoadMatrixf` takes it) under the `reshape` projection: the playground's result.
    pub fn draw(&mut self, modelview: [f32; 16]) {
        let (projection, _) = cube::matrices(&self.matrices);
        let block = MatricesBlock::new(projection, modelview);
        let [r, g, b] = self.background;
        unsafe {
            let gl = &self.gl;
            gl.clear_color(r, g, b, 1.0);
            // The lecture writes `glClear(GL_COLOR_BUFFER_BIT GL_DEPTH_BUFFER_BIT)`: the `|`
            // is missing there. Both buffers are cleared here.
            gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
            gl.use_program(Some(self.program));
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(self.ubo));
            gl.buffer_sub_data_u8_slice(glow::UNIFORM_BUFFER, 0, block.as_bytes());
            gl.bind_vertex_array(Some(self.vao));
            gl.draw_arrays(glow::TRIANGLES, 0, 36);
        }
    }

    /// Reads the bound framebuffer back as RGBA rows, top row first.
    pub fn read_pixels(&self) -> Vec<u8> {
        let (w, h) = self.size;
        let mut buf = vec![0u8; (w * h * 4) as usize];
        unsafe {
            self.gl.finish();
            self.gl.read_pixels(
                0,
                0,
                w as i32,
                h as i32,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelPackData::Slice(Some(&mut buf)),
            );
        }
        let row = (w * 4) as usize;
        let mut flipped = Vec::with_capacity(buf.len());
        for r in (0..h as usize).rev() {
            flipped.extend_from_slice(&buf[r * row..(r + 1) * row]);
        }
        flipped
    }
}

impl Drop for Renderer {
    fn drop(&mut self) {
        unsafe {
            self.gl.delete_buffer(self.ubo);
            self.gl.delete_buffer(self.vbo);
            self.gl.delete_vertex_array(self.vao);
            self.gl.delete_program(self.program);
        }
    }
}

/// The `Matrices` uniform block in std140 layout: `projection` at byte 0, `linear` at 64 (three
/// columns of 16 bytes), `translation` at 112, 128 bytes in all.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
struct MatricesBlock {
    projection: [f32; 16],
    linear: [[f32; 4]; 3],
    translation: [f32; 4],
}

impl MatricesBlock {
    /// Where the last member, the `vec3` translation, ends.
    const DATA_END: usize = 112 + 12;

    /// The block for column-major projection and model-view matrices. An affine model-view
    /// (the cube's `display` only rotates) goes in as its parts, its last row dropped; any
    /// other (a playground's `perspective` in model-view mode, say) is folded into the
    /// projection, `P·M`, with the identity as the parts, which draws the same picture.
    fn new(projection: [f32; 16], modelview: [f32; 16]) -> Self {
        let modelview = Mat4::from_cols_array(&modelview);
        if !modelview.is_affine() {
            let folded = Mat4::from_cols_array(&projection) * modelview;
            return Self {
                projection: folded.to_cols_array(),
                linear: Mat4::IDENTITY.to_mat3().to_std140(),
                translation: Mat4::IDENTITY.translation_part().to_std140(),
            };
        }
        Self {
            projection,
            linear: modelview.to_mat3().to_std140(),
            translation: modelview.translation_part().to_std140(),
        }
    }

    fn as_bytes(&self) -> &[u8] {
        bytemuck::bytes_of(self)
    }
}

// SAFETY: `#[repr(C)]`, fields of `f32` arrays only, 32 floats with no padding (checked below):
// every bit pattern is a valid value, and zero is one.
unsafe impl bytemuck::Zeroable for MatricesBlock {}
unsafe impl bytemuck::Pod for MatricesBlock {}
const _: () = assert!(size_of::<MatricesBlock>() == 32 * 4);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_block_holds_the_modelview_as_std140_parts() {
        let mut ctx = Context::new();
        cube::reshape(&mut ctx, 200, 100);
        cube::display(&mut ctx, [30.0, 45.0, 60.0]);
        let (projection, modelview) = cube::matrices(&ctx);
        let block = MatricesBlock::new(projection, modelview);
        let floats: &[f32] = bytemuck::cast_slice(block.as_bytes());
        assert_eq!(floats[..16], projection);
        for c in 0..3 {
            // Each column of the 3×3 part at 64 + 16c bytes, padded with zero.
            assert_eq!(floats[16 + 4 * c..19 + 4 * c], modelview[4 * c..4 * c + 3]);
            assert_eq!(floats[19 + 4 * c], 0.0);
        }
        assert_eq!(floats[28..31], modelview[12..15]);
    }

    #[test]
    fn a_projective_modelview_is_folded_into_the_projection() {
        let mut ctx = Context::new();
        cube::reshape(&mut ctx, 100, 100);
        ctx.perspective(60.0, 1.0, 1.0, 10.0); // on the model-view stack
        let (projection, modelview) = cube::matrices(&ctx);
        let block = MatricesBlock::new(projection, modelview);
        let expected = Mat4::from_cols_array(&projection) * Mat4::from_cols_array(&modelview);
        assert_eq!(block.projection, expected.to_cols_array());
        assert_eq!(block.linear, [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]);
        assert_eq!(block.translation, [0.0; 4]);
    }
}
