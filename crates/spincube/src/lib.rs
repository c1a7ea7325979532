//! The spinning cube's parts that every front end shares: the native window and offscreen
//! program (`src/main.rs`) and the page in a browser (`web.rs`, built for
//! `wasm32-unknown-unknown`, drawing with WebGL2).
//!
//! - [`cube`]: the book's colour cube and the lecture's `reshape` and `display` matrices,
//!   through `frames3d_gl`;
//! - [`render`]: the shader program that draws it (glow: GL 3.3 core, GLES 3 or WebGL2 from
//!   one code path);
//! - [`spin`]: the mouse, key and idle state machine, and the ticker that keeps the spin at a
//!   steady rate whatever the frame rate;
//! - [`values`]: the angles, sizes and colours read from the command line or the page's
//!   address; [`page`]: the page's address parameters;
//! - [`playground`]: the page's transformation playground, a script of OpenGL matrix calls
//!   run step by step with the `frames gl` language.

pub mod cube;
pub mod page;
pub mod playground;
pub mod render;
pub mod spin;
pub mod values;
#[cfg(target_arch = "wasm32")]
mod web;
