//! # frames3d-gl
//!
//! The fixed-function matrix state of OpenGL 1.x/2.1, bit for bit with Mesa, on top of
//! [`frames3d`]'s matrices.
//!
//! A [`Context`] holds what `glMatrixMode`, `glLoadIdentity`, `glTranslatef`, `glRotatef`,
//! `glPushMatrix` … act on: the model-view, projection and texture matrix stacks (and the eight
//! `GL_MATRIXi_ARB` program matrix stacks Mesa has in compatibility contexts), the current
//! mode, and the pending error. There is no global state; make as many contexts as you like.
//!
//! Every computation is done in `f32` in the order Mesa does it (`src/mesa/main/matrix.c`,
//! `src/mesa/math/m_matrix.c`, and GLU's `project.c` for [`Context::perspective`] and
//! [`Context::look_at`]), including the choice between Mesa's 3×4 and 4×4 multiplication
//! kernels, so the matrices read back with [`Context::get_matrix`] are identical to what
//! `glGetFloatv` returns from Mesa, down to the sign of zero. The test suite replays scripts
//! through both and compares the bits.
//!
//! ## The lecture's example program
//!
//! ```
//! use frames3d_gl::{self as gl, Context};
//!
//! let mut ctx = Context::new();
//! ctx.matrix_mode(gl::MODELVIEW)?;
//! ctx.load_identity();
//! ctx.translate(4.0, 5.0, 6.0);
//! ctx.rotate(45.0, 1.0, 2.0, 3.0);
//! ctx.translate(-4.0, -5.0, -6.0);
//! // "OpenGL concatenates the three matrices into the single matrix C = T R T⁻¹":
//! let c = ctx.current_mat4();
//! let fixed = c.transform_point(frames3d::Point3::new(4.0, 5.0, 6.0));
//! assert!((fixed - frames3d::Point3::new(4.0, 5.0, 6.0)).length() < 1e-5);
//! # Ok::<(), gl::GlError>(())
//! ```
//!
//! ## Errors
//!
//! A call that OpenGL rejects returns the error *and* records it as the pending error, which
//! stays until [`Context::get_error`] reads it (only the first is kept, as in Mesa). A rejected
//! call changes nothing.
//!
//! ```
//! use frames3d_gl::{self as gl, Context, GlError};
//! let mut ctx = Context::new();
//! assert_eq!(ctx.pop_matrix(), Err(GlError::StackUnderflow));
//! assert_eq!(ctx.matrix_mode(0x1234), Err(GlError::InvalidEnum)); // not recorded: one is pending
//! assert_eq!(ctx.get_error(), gl::STACK_UNDERFLOW);
//! assert_eq!(ctx.get_error(), gl::NO_ERROR);
//! ```
//!
//! ## Porting an OpenGL 1.x program to a core-profile context
//!
//! Core-profile OpenGL (and WebGL, Vulkan, Metal) dropped the matrix stack. Keep the calls,
//! pointed at a [`Context`], and hand the result to your shader as a uniform:
//!
//! ```
//! use frames3d_gl::{self as gl, Context};
//! let mut ctx = Context::new();
//! ctx.matrix_mode(gl::PROJECTION)?;
//! ctx.load_identity();
//! ctx.ortho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0)?;
//! ctx.matrix_mode(gl::MODELVIEW)?;
//! ctx.load_identity();
//! ctx.rotate(30.0, 0.0, 0.0, 1.0);
//!
//! // Column-major, exactly what glGetFloatv would give: upload it with transpose = GL_FALSE,
//! //   glUniformMatrix4fv(location, 1, GL_FALSE, mvp.as_ptr());
//! // and in GLSL: gl_Position = u_mvp * vec4(position, 1.0);
//! let projection = ctx.get_matrix(gl::MatrixMode::Projection);
//! let modelview = ctx.get_matrix(gl::MatrixMode::ModelView);
//! let mvp: [f32; 16] = gl::multiply(&projection, &modelview);
//! assert_eq!(mvp.len(), 16);
//! # Ok::<(), gl::GlError>(())
//! ```
//!
//! Three things to keep in mind: angles here are in degrees, as in OpenGL (the rest of the
//! crate uses radians); the array is column-major, so pass `GL_FALSE` for `transpose` (or use
//! [`Mat4::to_cols_array`](frames3d::Matrix4::to_cols_array) on your own matrices); and normals
//! want the inverse transpose of the model-view's upper 3×3, which
//! [`Affine::transform_normal`](frames3d::Affine::transform_normal) computes for you.

#![deny(missing_docs)]
#![warn(clippy::all)]
#![warn(clippy::must_use_candidate)]

mod glu;
mod mesa;
pub mod script;

use core::fmt;

use mesa::GlMatrix;

use frames3d::Mat4;

/// `GL_NO_ERROR`.
///
/// ```
/// assert_eq!(frames3d_gl::NO_ERROR, 0);
/// ```
pub const NO_ERROR: u32 = 0;
/// `GL_INVALID_ENUM`.
///
/// ```
/// assert_eq!(frames3d_gl::INVALID_ENUM, 0x0500);
/// ```
pub const INVALID_ENUM: u32 = 0x0500;
/// `GL_INVALID_VALUE`.
///
/// ```
/// assert_eq!(frames3d_gl::INVALID_VALUE, 0x0501);
/// ```
pub const INVALID_VALUE: u32 = 0x0501;
/// `GL_STACK_OVERFLOW`.
///
/// ```
/// assert_eq!(frames3d_gl::STACK_OVERFLOW, 0x0503);
/// ```
pub const STACK_OVERFLOW: u32 = 0x0503;
/// `GL_STACK_UNDERFLOW`.
///
/// ```
/// assert_eq!(frames3d_gl::STACK_UNDERFLOW, 0x0504);
/// ```
pub const STACK_UNDERFLOW: u32 = 0x0504;
/// `GL_MODELVIEW`.
///
/// ```
/// assert_eq!(frames3d_gl::MODELVIEW, 0x1700);
/// ```
pub const MODELVIEW: u32 = 0x1700;
/// `GL_PROJECTION`.
///
/// ```
/// assert_eq!(frames3d_gl::PROJECTION, 0x1701);
/// ```
pub const PROJECTION: u32 = 0x1701;
/// `GL_TEXTURE`.
///
/// ```
/// assert_eq!(frames3d_gl::TEXTURE, 0x1702);
/// ```
pub const TEXTURE: u32 = 0x1702;
/// `GL_TEXTURE0`; `glMatrixMode(GL_TEXTUREi)` is accepted and ignored by Mesa.
///
/// ```
/// assert_eq!(frames3d_gl::TEXTURE0, 0x84C0);
/// ```
pub const TEXTURE0: u32 = 0x84C0;
/// `GL_MATRIX0_ARB`, the first of the eight program matrices.
///
/// ```
/// assert_eq!(frames3d_gl::MATRIX0_ARB, 0x88C0);
/// ```
pub const MATRIX0_ARB: u32 = 0x88C0;

/// The texture units Mesa's software drivers report (`GL_MAX_TEXTURE_COORDS`).
const MAX_TEXTURE_COORD_UNITS: u32 = 8;
/// Mesa's `MAX_PROGRAM_MATRICES`.
const PROGRAM_MATRICES: usize = 8;

/// An OpenGL error.
///
/// ```
/// use frames3d_gl::GlError;
/// assert_eq!(GlError::StackOverflow.code(), 0x0503);
/// assert_eq!(GlError::StackOverflow.to_string(), "GL_STACK_OVERFLOW");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlError {
    /// `GL_INVALID_ENUM`: an enum argument is not one of the accepted values.
    InvalidEnum,
    /// `GL_INVALID_VALUE`: a numeric argument is out of range.
    InvalidValue,
    /// `GL_STACK_OVERFLOW`: a push onto a full stack.
    StackOverflow,
    /// `GL_STACK_UNDERFLOW`: a pop from a stack holding one matrix.
    StackUnderflow,
}

impl GlError {
    /// The GL enum value.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::GlError::InvalidEnum.code(), frames3d_gl::INVALID_ENUM);
    /// ```
    #[must_use]
    pub const fn code(self) -> u32 {
        match self {
            GlError::InvalidEnum => INVALID_ENUM,
            GlError::InvalidValue => INVALID_VALUE,
            GlError::StackOverflow => STACK_OVERFLOW,
            GlError::StackUnderflow => STACK_UNDERFLOW,
        }
    }

    /// The GL name, such as `"GL_INVALID_VALUE"`.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::GlError::InvalidValue.name(), "GL_INVALID_VALUE");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            GlError::InvalidEnum => "GL_INVALID_ENUM",
            GlError::InvalidValue => "GL_INVALID_VALUE",
            GlError::StackOverflow => "GL_STACK_OVERFLOW",
            GlError::StackUnderflow => "GL_STACK_UNDERFLOW",
        }
    }

    /// The error of a GL code, or `None` for `GL_NO_ERROR` and unknown codes.
    ///
    /// ```
    /// use frames3d_gl::GlError;
    /// assert_eq!(GlError::from_code(0x0504), Some(GlError::StackUnderflow));
    /// assert_eq!(GlError::from_code(0), None);
    /// ```
    #[must_use]
    pub const fn from_code(code: u32) -> Option<Self> {
        match code {
            INVALID_ENUM => Some(GlError::InvalidEnum),
            INVALID_VALUE => Some(GlError::InvalidValue),
            STACK_OVERFLOW => Some(GlError::StackOverflow),
            STACK_UNDERFLOW => Some(GlError::StackUnderflow),
            _ => None,
        }
    }
}

impl fmt::Display for GlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::error::Error for GlError {}

/// The name of a GL error code, `"GL_NO_ERROR"` for 0.
///
/// ```
/// assert_eq!(frames3d_gl::error_name(0), "GL_NO_ERROR");
/// assert_eq!(frames3d_gl::error_name(0x0500), "GL_INVALID_ENUM");
/// ```
#[must_use]
pub fn error_name(code: u32) -> &'static str {
    GlError::from_code(code).map_or(if code == 0 { "GL_NO_ERROR" } else { "GL_UNKNOWN_ERROR" }, GlError::name)
}

/// A matrix stack of the context.
///
/// ```
/// use frames3d_gl::{self as gl, MatrixMode};
/// assert_eq!(MatrixMode::from_enum(gl::PROJECTION), Some(MatrixMode::Projection));
/// assert_eq!(MatrixMode::Program(3).to_enum(), gl::MATRIX0_ARB + 3);
/// assert_eq!(MatrixMode::ModelView.name(), "modelview");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MatrixMode {
    /// `GL_MODELVIEW`.
    ModelView,
    /// `GL_PROJECTION`.
    Projection,
    /// `GL_TEXTURE` (texture unit 0).
    Texture,
    /// `GL_MATRIXi_ARB`, `i` in `0..8`.
    Program(u8),
}

impl MatrixMode {
    /// The mode of a `glMatrixMode` enum, or `None` if the enum names no stack.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::MatrixMode::from_enum(0x1700), Some(frames3d_gl::MatrixMode::ModelView));
    /// assert_eq!(frames3d_gl::MatrixMode::from_enum(0x1703), None);
    /// ```
    #[must_use]
    pub const fn from_enum(mode: u32) -> Option<Self> {
        match mode {
            MODELVIEW => Some(MatrixMode::ModelView),
            PROJECTION => Some(MatrixMode::Projection),
            TEXTURE => Some(MatrixMode::Texture),
            m if m >= MATRIX0_ARB && m < MATRIX0_ARB + PROGRAM_MATRICES as u32 => {
                Some(MatrixMode::Program((m - MATRIX0_ARB) as u8))
            }
            _ => None,
        }
    }

    /// The GL enum.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::MatrixMode::Texture.to_enum(), frames3d_gl::TEXTURE);
    /// ```
    #[must_use]
    pub const fn to_enum(self) -> u32 {
        match self {
            MatrixMode::ModelView => MODELVIEW,
            MatrixMode::Projection => PROJECTION,
            MatrixMode::Texture => TEXTURE,
            MatrixMode::Program(i) => MATRIX0_ARB + i as u32,
        }
    }

    /// A short lower-case name: `modelview`, `projection`, `texture`, `matrix0` … `matrix7`.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::MatrixMode::Program(7).name(), "matrix7");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        const PROGRAM: [&str; PROGRAM_MATRICES] =
            ["matrix0", "matrix1", "matrix2", "matrix3", "matrix4", "matrix5", "matrix6", "matrix7"];
        match self {
            MatrixMode::ModelView => "modelview",
            MatrixMode::Projection => "projection",
            MatrixMode::Texture => "texture",
            MatrixMode::Program(i) => PROGRAM[i as usize % PROGRAM_MATRICES],
        }
    }
}

/// The maximum depth of each stack (`GL_MAX_*_STACK_DEPTH`).
///
/// The default is what Mesa reports: model-view 32, projection 32, texture 10, program
/// matrices 4. The specification's minimums are 32, 2, 2 and 1.
///
/// ```
/// use frames3d_gl::{Context, StackLimits};
/// let small = StackLimits { projection: 2, ..StackLimits::default() };
/// let ctx = Context::with_limits(small).unwrap();
/// assert_eq!(ctx.max_stack_depth(frames3d_gl::MatrixMode::Projection), 2);
/// assert!(Context::with_limits(StackLimits { modelview: 16, ..StackLimits::default() }).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StackLimits {
    /// `GL_MAX_MODELVIEW_STACK_DEPTH`, at least 32.
    pub modelview: usize,
    /// `GL_MAX_PROJECTION_STACK_DEPTH`, at least 2.
    pub projection: usize,
    /// `GL_MAX_TEXTURE_STACK_DEPTH`, at least 2.
    pub texture: usize,
    /// `GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB`, at least 1.
    pub program: usize,
}

impl StackLimits {
    /// The specification's minimums: 32, 2, 2, 1.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::StackLimits::MINIMUM.projection, 2);
    /// ```
    pub const MINIMUM: Self = Self { modelview: 32, projection: 2, texture: 2, program: 1 };
    /// Mesa's depths: 32, 32, 10, 4.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::StackLimits::MESA.texture, 10);
    /// ```
    pub const MESA: Self = Self { modelview: 32, projection: 32, texture: 10, program: 4 };
}

impl Default for StackLimits {
    fn default() -> Self {
        Self::MESA
    }
}

/// A stack limit below the specification's minimum.
///
/// ```
/// use frames3d_gl::{Context, StackLimits};
/// let err = Context::with_limits(StackLimits { texture: 1, ..StackLimits::MESA }).unwrap_err();
/// assert_eq!(err.to_string(), "texture stack depth 1 is below the minimum 2");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LimitError {
    /// Which stack.
    pub stack: &'static str,
    /// The depth asked for.
    pub depth: usize,
    /// The minimum.
    pub minimum: usize,
}

impl fmt::Display for LimitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} stack depth {} is below the minimum {}", self.stack, self.depth, self.minimum)
    }
}

impl std::error::Error for LimitError {}

#[derive(Clone, Debug)]
struct Stack {
    /// Bottom first; never empty.
    entries: Vec<GlMatrix>,
    max_depth: usize,
}

impl Stack {
    fn new(max_depth: usize) -> Self {
        Self { entries: vec![GlMatrix::new()], max_depth }
    }

    fn top(&self) -> &GlMatrix {
        self.entries.last().expect("a matrix stack is never empty")
    }

    fn top_mut(&mut self) -> &mut GlMatrix {
        self.entries.last_mut().expect("a matrix stack is never empty")
    }
}

/// The fixed-function matrix state of one OpenGL context.
///
/// The methods are the GL calls, named without the `gl` prefix and the type suffix: `f32`
/// arguments for the `…f` entry points, and `…_d` methods taking `f64` for the `…d` ones
/// (which OpenGL casts to `f32`). [`frustum`](Self::frustum) and [`ortho`](Self::ortho) take
/// `f64`, as in OpenGL; [`perspective`](Self::perspective) and [`look_at`](Self::look_at) are
/// GLU's `gluPerspective` and `gluLookAt`.
///
/// ```
/// use frames3d_gl::{self as gl, Context, MatrixMode};
/// let mut ctx = Context::new();
/// ctx.translate(1.0, 2.0, 3.0);
/// ctx.push_matrix()?;
/// ctx.scale(2.0, 2.0, 2.0);
/// assert_eq!(ctx.stack_depth(MatrixMode::ModelView), 2);
/// ctx.pop_matrix()?;
/// assert_eq!(ctx.get_matrix(MatrixMode::ModelView)[12..15], [1.0, 2.0, 3.0]);
/// # Ok::<(), gl::GlError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Context {
    modelview: Stack,
    projection: Stack,
    texture: Stack,
    program: [Stack; PROGRAM_MATRICES],
    /// The `GL_MATRIX_MODE` value.
    mode_enum: u32,
    mode: MatrixMode,
    error: Option<GlError>,
}

impl Default for Context {
    fn default() -> Self {
        Self::new()
    }
}

impl Context {
    /// A fresh context: every matrix the identity, mode `GL_MODELVIEW`, no error, Mesa's
    /// stack depths.
    ///
    /// ```
    /// let ctx = frames3d_gl::Context::new();
    /// assert_eq!(ctx.current_matrix(), frames3d::Mat4::IDENTITY.to_cols_array());
    /// ```
    #[must_use]
    pub fn new() -> Self {
        Self::build(StackLimits::MESA)
    }

    /// A fresh context with other stack depths, each at least the specification's minimum.
    ///
    /// ```
    /// use frames3d_gl::{Context, MatrixMode, StackLimits};
    /// let ctx = Context::with_limits(StackLimits::MINIMUM).unwrap();
    /// assert_eq!(ctx.max_stack_depth(MatrixMode::Texture), 2);
    /// ```
    pub fn with_limits(limits: StackLimits) -> Result<Self, LimitError> {
        let checks = [
            ("modelview", limits.modelview, StackLimits::MINIMUM.modelview),
            ("projection", limits.projection, StackLimits::MINIMUM.projection),
            ("texture", limits.texture, StackLimits::MINIMUM.texture),
            ("program matrix", limits.program, StackLimits::MINIMUM.program),
        ];
        for (stack, depth, minimum) in checks {
            if depth < minimum {
                return Err(LimitError { stack, depth, minimum });
            }
        }
        Ok(Self::build(limits))
    }

    fn build(limits: StackLimits) -> Self {
        Self {
            modelview: Stack::new(limits.modelview),
            projection: Stack::new(limits.projection),
            texture: Stack::new(limits.texture),
            program: core::array::from_fn(|_| Stack::new(limits.program)),
            mode_enum: MODELVIEW,
            mode: MatrixMode::ModelView,
            error: None,
        }
    }

    fn stack(&self, mode: MatrixMode) -> &Stack {
        match mode {
            MatrixMode::ModelView => &self.modelview,
            MatrixMode::Projection => &self.projection,
            MatrixMode::Texture => &self.texture,
            MatrixMode::Program(i) => &self.program[i as usize % PROGRAM_MATRICES],
        }
    }

    fn current_stack(&mut self) -> &mut Stack {
        match self.mode {
            MatrixMode::ModelView => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture,
            MatrixMode::Program(i) => &mut self.program[i as usize % PROGRAM_MATRICES],
        }
    }

    fn top(&mut self) -> &mut GlMatrix {
        self.current_stack().top_mut()
    }

    /// Records `e` unless an error is already pending (`_mesa_error`), and returns it.
    fn fail(&mut self, e: GlError) -> Result<(), GlError> {
        if self.error.is_none() {
            self.error = Some(e);
        }
        Err(e)
    }

    /// `glGetError`: the pending error's code (`NO_ERROR` if none), which is then cleared.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// assert_eq!(ctx.get_error(), frames3d_gl::NO_ERROR);
    /// ```
    pub fn get_error(&mut self) -> u32 {
        self.error.take().map_or(NO_ERROR, GlError::code)
    }

    /// The pending error, without clearing it.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// let _ = ctx.pop_matrix();
    /// assert_eq!(ctx.pending_error(), Some(frames3d_gl::GlError::StackUnderflow));
    /// ```
    #[must_use]
    pub fn pending_error(&self) -> Option<GlError> {
        self.error
    }

    /// `glMatrixMode(mode)`: choose the stack the other calls act on.
    ///
    /// Accepts `GL_MODELVIEW`, `GL_PROJECTION`, `GL_TEXTURE` and `GL_MATRIX0_ARB` …
    /// `GL_MATRIX7_ARB`; anything else is `GL_INVALID_ENUM`, except that, like Mesa,
    /// `GL_TEXTURE0` … `GL_TEXTURE7` are accepted and ignored, and setting the current mode
    /// again is a no-op.
    ///
    /// ```
    /// use frames3d_gl::{self as gl, Context, GlError};
    /// let mut ctx = Context::new();
    /// ctx.matrix_mode(gl::PROJECTION)?;
    /// assert_eq!(ctx.matrix_mode_enum(), gl::PROJECTION);
    /// assert_eq!(ctx.matrix_mode(0), Err(GlError::InvalidEnum));
    /// assert_eq!(ctx.matrix_mode_enum(), gl::PROJECTION); // unchanged
    /// # Ok::<(), GlError>(())
    /// ```
    pub fn matrix_mode(&mut self, mode: u32) -> Result<(), GlError> {
        if self.mode_enum == mode && mode != TEXTURE {
            return Ok(());
        }
        if (TEXTURE0..TEXTURE0 + MAX_TEXTURE_COORD_UNITS).contains(&mode) {
            return Ok(());
        }
        match MatrixMode::from_enum(mode) {
            Some(m) => {
                self.mode = m;
                self.mode_enum = mode;
                Ok(())
            }
            None => self.fail(GlError::InvalidEnum),
        }
    }

    /// The current mode (`glGetIntegerv(GL_MATRIX_MODE)`), as a [`MatrixMode`].
    ///
    /// ```
    /// assert_eq!(frames3d_gl::Context::new().current_mode(), frames3d_gl::MatrixMode::ModelView);
    /// ```
    #[must_use]
    pub fn current_mode(&self) -> MatrixMode {
        self.mode
    }

    /// The current mode as its GL enum.
    ///
    /// ```
    /// assert_eq!(frames3d_gl::Context::new().matrix_mode_enum(), frames3d_gl::MODELVIEW);
    /// ```
    #[must_use]
    pub fn matrix_mode_enum(&self) -> u32 {
        self.mode_enum
    }

    /// `glLoadIdentity()`.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.translate(1.0, 0.0, 0.0);
    /// ctx.load_identity();
    /// assert_eq!(ctx.current_mat4(), frames3d::Mat4::IDENTITY);
    /// ```
    pub fn load_identity(&mut self) {
        self.top().set_identity();
    }

    /// `glLoadMatrixf(m)`, `m` column-major. Loading the matrix already there changes nothing.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// let m: [f32; 16] = core::array::from_fn(|i| i as f32);
    /// ctx.load_matrix(&m);
    /// assert_eq!(ctx.current_matrix(), m);
    /// ```
    pub fn load_matrix(&mut self, m: &[f32; 16]) {
        let top = self.top();
        // Mesa compares the bytes: -0.0 differs from 0.0 here.
        if m.iter().zip(top.m.iter()).any(|(a, b)| a.to_bits() != b.to_bits()) {
            top.load(m);
        }
    }

    /// `glLoadMatrixd(m)`: each element cast to `f32`, then [`load_matrix`](Self::load_matrix).
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.load_matrix_d(&[0.1; 16]);
    /// assert_eq!(ctx.current_matrix(), [0.1f32; 16]);
    /// ```
    pub fn load_matrix_d(&mut self, m: &[f64; 16]) {
        self.load_matrix(&m.map(|v| v as f32));
    }

    /// `glMultMatrixf(m)`: the current matrix becomes `current · m`. Multiplying by the exact
    /// identity changes nothing (not even Mesa's internal flags).
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// let t = frames3d::Mat4::from_translation(frames3d::Vec3::new(1.0, 2.0, 3.0));
    /// ctx.mult_matrix(&t.to_cols_array());
    /// assert_eq!(ctx.current_mat4(), t);
    /// ```
    pub fn mult_matrix(&mut self, m: &[f32; 16]) {
        if *m == mesa::IDENTITY {
            return;
        }
        self.top().mul_floats(m);
    }

    /// `glMultMatrixd(m)`: each element cast to `f32`, then [`mult_matrix`](Self::mult_matrix).
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.mult_matrix_d(&frames3d::DMat4::from_scale(frames3d::DVec3::splat(2.0)).to_cols_array());
    /// assert_eq!(ctx.current_matrix()[0], 2.0);
    /// ```
    pub fn mult_matrix_d(&mut self, m: &[f64; 16]) {
        self.mult_matrix(&m.map(|v| v as f32));
    }

    /// `glTranslatef(x, y, z)`.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.translate(1.0, 2.0, 3.0);
    /// assert_eq!(ctx.current_matrix()[12..15], [1.0, 2.0, 3.0]);
    /// ```
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        self.top().translate(x, y, z);
    }

    /// `glTranslated(x, y, z)`: cast to `f32`.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.translate_d(0.1, 0.0, 0.0);
    /// assert_eq!(ctx.current_matrix()[12], 0.1f32);
    /// ```
    pub fn translate_d(&mut self, x: f64, y: f64, z: f64) {
        self.translate(x as f32, y as f32, z as f32);
    }

    /// `glRotatef(angle, x, y, z)`: `angle` in degrees, counter-clockwise about the axis
    /// `(x, y, z)`, which need not be unit length. An angle of exactly 0, or an axis shorter
    /// than `1e-4` (Mesa's threshold), leaves the matrix as it is.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.rotate(90.0, 0.0, 0.0, 1.0);
    /// let m = ctx.current_matrix();
    /// assert_eq!((m[1], m[4]), (1.0, -1.0)); // x → y
    /// ```
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        if angle != 0.0 {
            self.top().rotate(angle, x, y, z);
        }
    }

    /// `glRotated(angle, x, y, z)`: cast to `f32`.
    ///
    /// ```
    /// let mut a = frames3d_gl::Context::new();
    /// let mut b = frames3d_gl::Context::new();
    /// a.rotate_d(30.0, 1.0, 1.0, 0.0);
    /// b.rotate(30.0, 1.0, 1.0, 0.0);
    /// assert_eq!(a.current_matrix(), b.current_matrix());
    /// ```
    pub fn rotate_d(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        self.rotate(angle as f32, x as f32, y as f32, z as f32);
    }

    /// `glScalef(x, y, z)`.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.scale(2.0, 3.0, 4.0);
    /// let m = ctx.current_matrix();
    /// assert_eq!((m[0], m[5], m[10]), (2.0, 3.0, 4.0));
    /// ```
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        self.top().scale(x, y, z);
    }

    /// `glScaled(x, y, z)`: cast to `f32`.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.scale_d(0.5, 0.5, 0.5);
    /// assert_eq!(ctx.current_matrix()[0], 0.5);
    /// ```
    pub fn scale_d(&mut self, x: f64, y: f64, z: f64) {
        self.scale(x as f32, y as f32, z as f32);
    }

    /// `glPushMatrix()`: duplicate the top of the current stack; `GL_STACK_OVERFLOW` when the
    /// stack is full.
    ///
    /// ```
    /// use frames3d_gl::{Context, GlError};
    /// let mut ctx = Context::new();
    /// for _ in 1..32 { ctx.push_matrix()?; }
    /// assert_eq!(ctx.push_matrix(), Err(GlError::StackOverflow));
    /// # Ok::<(), GlError>(())
    /// ```
    pub fn push_matrix(&mut self) -> Result<(), GlError> {
        let stack = self.current_stack();
        if stack.entries.len() >= stack.max_depth {
            return self.fail(GlError::StackOverflow);
        }
        let copy = stack.top_mut().analysed_copy();
        stack.entries.push(copy);
        Ok(())
    }

    /// `glPopMatrix()`: discard the top of the current stack; `GL_STACK_UNDERFLOW` when it holds
    /// only one matrix.
    ///
    /// ```
    /// use frames3d_gl::{Context, GlError};
    /// let mut ctx = Context::new();
    /// assert_eq!(ctx.pop_matrix(), Err(GlError::StackUnderflow));
    /// ```
    pub fn pop_matrix(&mut self) -> Result<(), GlError> {
        let stack = self.current_stack();
        if stack.entries.len() <= 1 {
            return self.fail(GlError::StackUnderflow);
        }
        stack.entries.pop();
        Ok(())
    }

    /// `glFrustum(l, r, b, t, n, f)`. The arguments are cast to `f32` first (as Mesa does),
    /// then `n ≤ 0`, `f ≤ 0`, `n = f`, `l = r` or `b = t` is `GL_INVALID_VALUE`.
    ///
    /// ```
    /// use frames3d_gl::{Context, GlError};
    /// let mut ctx = Context::new();
    /// ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)?;
    /// assert_eq!(ctx.current_matrix()[11], -1.0);
    /// assert_eq!(ctx.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0), Err(GlError::InvalidValue));
    /// # Ok::<(), GlError>(())
    /// ```
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<(), GlError> {
        let [l, r, b, t, n, f] = [l, r, b, t, n, f].map(|v| v as f32);
        if n <= 0.0 || f <= 0.0 || n == f || l == r || t == b {
            return self.fail(GlError::InvalidValue);
        }
        self.top().frustum(l, r, b, t, n, f);
        Ok(())
    }

    /// `glOrtho(l, r, b, t, n, f)`. The arguments are cast to `f32` first, then `l = r`,
    /// `b = t` or `n = f` is `GL_INVALID_VALUE`.
    ///
    /// ```
    /// use frames3d_gl::{Context, GlError};
    /// let mut ctx = Context::new();
    /// ctx.ortho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0)?;
    /// assert_eq!(ctx.current_matrix()[0], 0.5);
    /// // 1 and 1 + 1e-9 differ as f64 but not as f32:
    /// assert_eq!(ctx.ortho(1.0, 1.0 + 1e-9, -1.0, 1.0, -1.0, 1.0), Err(GlError::InvalidValue));
    /// # Ok::<(), GlError>(())
    /// ```
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<(), GlError> {
        let [l, r, b, t, n, f] = [l, r, b, t, n, f].map(|v| v as f32);
        if l == r || b == t || n == f {
            return self.fail(GlError::InvalidValue);
        }
        self.top().ortho(l, r, b, t, n, f);
        Ok(())
    }

    /// `gluPerspective(fovy, aspect, near, far)`, `fovy` in degrees.
    ///
    /// Like GLU, it computes the matrix in `f64` and multiplies it in with `glMultMatrixd`;
    /// and like GLU it silently does nothing when `far = near`, `aspect = 0` or
    /// `sin(fovy/2) = 0` — GLU raises no GL error.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.perspective(90.0, 1.0, 1.0, 3.0);
    /// let m = ctx.current_matrix();
    /// assert_eq!((m[10], m[11], m[14]), (-2.0, -1.0, -3.0));
    /// ctx.perspective(90.0, 0.0, 1.0, 3.0); // degenerate: no change
    /// assert_eq!(ctx.current_matrix(), m);
    /// ```
    pub fn perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        if let Some(m) = glu::perspective(fovy, aspect, near, far) {
            self.mult_matrix_d(&m);
        }
    }

    /// `gluLookAt(eye, center, up)`.
    ///
    /// GLU's arithmetic: the view direction and up vector in `f32`, a `glMultMatrixf` of the
    /// rotation, then `glTranslated(−eye)`. Degenerate input is not an error in GLU: with
    /// `eye = center` or `up` parallel to the view, the rotation part becomes zero, and that
    /// is what you get here too.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.look_at([0.0, 0.0, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(ctx.current_matrix()[14], -5.0);
    /// ```
    pub fn look_at(&mut self, eye: [f64; 3], center: [f64; 3], up: [f64; 3]) {
        let m = glu::look_at_rotation(eye, center, up);
        self.mult_matrix(&m);
        self.translate_d(-eye[0], -eye[1], -eye[2]);
    }

    /// The top matrix of a stack, column-major, as `glGetFloatv(GL_MODELVIEW_MATRIX)` etc.
    /// return it.
    ///
    /// ```
    /// use frames3d_gl::{Context, MatrixMode};
    /// assert_eq!(Context::new().get_matrix(MatrixMode::Texture), frames3d::Mat4::IDENTITY.to_cols_array());
    /// ```
    #[must_use]
    pub fn get_matrix(&self, mode: MatrixMode) -> [f32; 16] {
        self.stack(mode).top().m
    }

    /// The top matrix of the current stack, column-major.
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.scale(2.0, 2.0, 2.0);
    /// assert_eq!(ctx.current_matrix()[0], 2.0);
    /// ```
    #[must_use]
    pub fn current_matrix(&self) -> [f32; 16] {
        self.get_matrix(self.mode)
    }

    /// The top matrix of the current stack as a [`Mat4`].
    ///
    /// ```
    /// let mut ctx = frames3d_gl::Context::new();
    /// ctx.translate(1.0, 2.0, 3.0);
    /// assert_eq!(ctx.current_mat4(), frames3d::Mat4::from_translation(frames3d::Vec3::new(1.0, 2.0, 3.0)));
    /// ```
    #[must_use]
    pub fn current_mat4(&self) -> Mat4 {
        Mat4::from_cols_array(&self.current_matrix())
    }

    /// How many matrices a stack holds (`GL_MODELVIEW_STACK_DEPTH` etc.), at least 1.
    ///
    /// ```
    /// use frames3d_gl::{Context, MatrixMode};
    /// assert_eq!(Context::new().stack_depth(MatrixMode::Projection), 1);
    /// ```
    #[must_use]
    pub fn stack_depth(&self, mode: MatrixMode) -> usize {
        self.stack(mode).entries.len()
    }

    /// The most matrices a stack can hold (`GL_MAX_MODELVIEW_STACK_DEPTH` etc.).
    ///
    /// ```
    /// use frames3d_gl::{Context, MatrixMode};
    /// assert_eq!(Context::new().max_stack_depth(MatrixMode::ModelView), 32);
    /// ```
    #[must_use]
    pub fn max_stack_depth(&self, mode: MatrixMode) -> usize {
        self.stack(mode).max_depth
    }
}

/// The product `a · b` of two column-major matrices, with Mesa's 4×4 kernel (the arithmetic
/// of `glMultMatrixf`).
///
/// ```
/// let i = frames3d::Mat4::IDENTITY.to_cols_array();
/// let t = frames3d::Mat4::from_translation(frames3d::Vec3::X).to_cols_array();
/// assert_eq!(frames3d_gl::multiply(&i, &t), t);
/// ```
#[must_use]
pub fn multiply(a: &[f32; 16], b: &[f32; 16]) -> [f32; 16] {
    mesa::matmul4(a, b)
}

/// The package README's examples, run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
