//! The renderer, shared by the window and the offscreen mode: a core-profile (or GLES 3)
//! shader program drawing the colour cube with the matrices the `frames3d_gl` context holds —
//! the fixed-function program ported the way `frames3d_gl` documents.

use glow::HasContext;

use frames3d_gl::Context;

use crate::cube;

const VERTEX_SHADER: &str = r#"
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 colour;
uniform mat4 u_projection;
uniform mat4 u_modelview;
out vec3 v_colour;
void main() {
    v_colour = colour;
    gl_Position = u_projection * (u_modelview * vec4(position, 1.0));
}
"#;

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
    u_projection: Option<glow::UniformLocation>,
    u_modelview: Option<glow::UniformLocation>,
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
            let u_projection = gl.get_uniform_location(program, "u_projection");
            let u_modelview = gl.get_uniform_location(program, "u_modelview");
            gl.enable(glow::DEPTH_TEST);
            Ok(Self {
                gl,
                program,
                vao,
                vbo,
                u_projection,
                u_modelview,
                matrices: Context::new(),
                background,
                size: (1, 1),
            })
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
        let (projection, modelview) = cube::matrices(&self.matrices);
        let [r, g, b] = self.background;
        unsafe {
            let gl = &self.gl;
            gl.clear_color(r, g, b, 1.0);
            // The lecture writes `glClear(GL_COLOR_BUFFER_BIT GL_DEPTH_BUFFER_BIT)`: the `|`
            // is missing there. Both buffers are cleared here.
            gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
            gl.use_program(Some(self.program));
            gl.uniform_matrix_4_f32_slice(self.u_projection.as_ref(), false, &projection);
            gl.uniform_matrix_4_f32_slice(self.u_modelview.as_ref(), false, &modelview);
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
            self.gl.delete_buffer(self.vbo);
            self.gl.delete_vertex_array(self.vao);
            self.gl.delete_program(self.program);
        }
    }
}
