//! The page (`web/`): the cube on a `<canvas>` drawn with WebGL2 through the same
//! [`Renderer`] as the native program, the lecture's mouse and keys, the ticker, and the
//! playground, exported to JavaScript by wasm-bindgen. `web/app.js` forwards the DOM's events
//! and its animation frames here and shows what these functions return.

use std::time::Duration;

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, WebGl2RenderingContext, WebGlContextAttributes};

use crate::page::Params;
use crate::playground;
use crate::render::Renderer;
use crate::spin::{Button, KeyAction, Spin, Ticker};

/// What the page says where the browser has no WebGL2.
const NO_WEBGL2: &str = "This browser gives the page no WebGL2 context, so the cube cannot be drawn. \
Turn on hardware acceleration (or WebGL) in its settings, or use a browser with WebGL2; \
the program itself runs natively with `cargo run --release`.";

/// The spinning cube on a canvas.
#[wasm_bindgen]
pub struct Cube {
    renderer: Renderer,
    spin: Spin,
    ticker: Ticker,
    /// The time of the last frame, in the page's milliseconds.
    last: Option<f64>,
    /// The playground's model-view while it is shown instead of the spin.
    modelview: Option<[f32; 16]>,
    ticks: u32,
}

/// A drawing buffer's side as a size, at least 1.
fn positive(side: i32) -> u32 {
    u32::try_from(side).unwrap_or(0).max(1)
}

fn error(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

#[wasm_bindgen]
impl Cube {
    /// Draws on `canvas`, set up by the address's `query` (`location.search`). Fails with a
    /// message for the page when the query is bad or WebGL2 is missing.
    #[wasm_bindgen(constructor)]
    pub fn new(canvas: HtmlCanvasElement, query: &str) -> Result<Cube, JsError> {
        let params = Params::from_query(query).map_err(|e| error(format!("the address: {e}")))?;
        let (w, h) = params.size;
        canvas.set_width(w);
        canvas.set_height(h);
        let context = context(&canvas).ok_or_else(|| error(NO_WEBGL2))?;
        // The drawing buffer can be smaller than asked (a browser caps its size): the viewport
        // and the projection follow what it got.
        let (w, h) = (positive(context.drawing_buffer_width()), positive(context.drawing_buffer_height()));
        let gl = glow::Context::from_webgl2_context(context);
        // SAFETY: a WebGL context is current on the page's thread for as long as it lives.
        let mut renderer = unsafe { Renderer::new(gl, true, [1.0; 3]) }.map_err(error)?;
        renderer.reshape(w, h);
        let mut spin = Spin::with(params.angles, params.axis);
        spin.paused = params.paused;
        Ok(Cube { renderer, spin, ticker: Ticker::new(params.tps), last: None, modelview: None, ticks: 0 })
    }

    /// One animation frame at `now` (the page's clock, in milliseconds): the ticks due since
    /// the last frame, 2° each, then the picture. Returns the number of ticks.
    pub fn frame(&mut self, now: f64) -> u32 {
        let elapsed = self.last.map_or(0.0, |last| ((now - last) / 1e3).clamp(0.0, 60.0));
        self.last = Some(now);
        let due = self.ticker.advance(Duration::from_secs_f64(elapsed));
        match self.modelview {
            Some(m) => self.renderer.draw(m),
            None => {
                for _ in 0..due {
                    self.spin.tick();
                }
                if !self.spin.paused {
                    self.ticks = self.ticks.wrapping_add(due);
                }
                self.renderer.display(self.spin.theta);
            }
        }
        due
    }

    /// A mouse button went down on the canvas (the DOM's `MouseEvent.button`: 0 left,
    /// 1 middle, 2 right): the lecture's `mouse` chooses the axis, and the spin is shown again.
    pub fn mouse_down(&mut self, button: i16) {
        let button = match button {
            0 => Button::Left,
            1 => Button::Middle,
            2 => Button::Right,
            _ => return,
        };
        self.spin.mouse(button, true);
        self.modelview = None;
    }

    /// A key (the DOM's `KeyboardEvent.key`): x, y, z, space, r as in the native window.
    /// Returns whether the cube used it (q and Esc, which quit the native program, do not
    /// close a page).
    pub fn key(&mut self, key: &str) -> bool {
        let used = self.spin.key(key) == KeyAction::Changed;
        if used {
            self.modelview = None;
        }
        used
    }

    /// The three angles, in degrees.
    pub fn angles(&self) -> Vec<f32> {
        self.spin.theta.to_vec()
    }

    /// The spinning axis: `"x"`, `"y"` or `"z"`.
    pub fn axis(&self) -> String {
        ["x", "y", "z"][self.spin.axis].to_owned()
    }

    /// Whether the spin is paused.
    pub fn paused(&self) -> bool {
        self.spin.paused
    }

    /// The ticks taken since the start (for the page's rate check).
    pub fn ticks(&self) -> u32 {
        self.ticks
    }

    /// Whether the cube shows the playground's model-view instead of the spin.
    pub fn shows_playground(&self) -> bool {
        self.modelview.is_some()
    }

    /// Draws the cube with the run's model-view from now on, if the script parsed; a script
    /// that stopped at a bad line leaves the cube as it was. Returns whether it was applied.
    pub fn apply(&mut self, run: &PlaygroundRun) -> bool {
        match run.0.result() {
            Some(m) => {
                self.modelview = Some(m);
                true
            }
            None => false,
        }
    }

    /// Back to the spin, from the playground's model-view.
    pub fn spin_again(&mut self) {
        self.modelview = None;
    }
}

/// The canvas's WebGL2 context, as the native offscreen context is: no multisampling, a
/// depth buffer. The picture is kept after it is shown, so that the canvas reads back as what
/// is on the screen at any time (`toDataURL`, drawing it elsewhere, "save image"), not only
/// within the frame that drew it. `None` where the browser has no WebGL2.
fn context(canvas: &HtmlCanvasElement) -> Option<WebGl2RenderingContext> {
    let attributes = WebGlContextAttributes::new();
    attributes.set_antialias(false);
    attributes.set_depth(true);
    attributes.set_preserve_drawing_buffer(true);
    canvas
        .get_context_with_context_options("webgl2", &attributes)
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<WebGl2RenderingContext>().ok())
}

/// A run of the playground, for the page to show.
#[wasm_bindgen]
pub struct PlaygroundRun(playground::Run);

#[wasm_bindgen]
impl PlaygroundRun {
    /// Everything the script printed: the text `frames gl` prints.
    pub fn output(&self) -> String {
        self.0.output.clone()
    }

    /// The line that did not parse, as `frames gl` reports it (`line N: reason: text`).
    pub fn failure(&self) -> Option<String> {
        self.0.failure.as_ref().map(ToString::to_string)
    }

    /// That line's number.
    pub fn failure_line(&self) -> Option<usize> {
        self.0.failure.as_ref().map(|f| f.line)
    }

    /// The number of steps (lines with a command, up to a bad one).
    pub fn steps(&self) -> usize {
        self.0.steps.len()
    }

    /// Step `i`'s line number.
    pub fn step_line(&self, i: usize) -> usize {
        self.0.steps.get(i).map_or(0, |s| s.line)
    }

    /// Step `i`'s line as written.
    pub fn step_source(&self, i: usize) -> String {
        self.0.steps.get(i).map(|s| s.source.clone()).unwrap_or_default()
    }

    /// What step `i` printed.
    pub fn step_printed(&self, i: usize) -> String {
        self.0.steps.get(i).map(|s| s.printed.clone()).unwrap_or_default()
    }

    /// The GL error step `i` raised, by its GL name.
    pub fn step_error(&self, i: usize) -> Option<String> {
        self.0.steps.get(i).and_then(|s| s.error).map(|e| e.name().to_owned())
    }

    /// The matrix mode after step `i`.
    pub fn step_mode(&self, i: usize) -> String {
        self.0.steps.get(i).map(|s| s.mode.name().to_owned()).unwrap_or_default()
    }

    /// The current matrix after step `i`, row by row.
    pub fn step_matrix(&self, i: usize) -> String {
        self.0.steps.get(i).map(playground::Step::matrix_rows).unwrap_or_default()
    }
}

/// Runs a playground script on a fresh context.
#[wasm_bindgen]
pub fn run_playground(script: &str) -> PlaygroundRun {
    PlaygroundRun(playground::run(script))
}

/// The preset of the lecture's example (the 45° rotation about (1, 2, 3) through (4, 5, 6)).
#[wasm_bindgen]
pub fn preset_lecture() -> String {
    playground::LECTURE.to_owned()
}

/// The preset `Rx Ry Rz` of the cube's angles.
#[wasm_bindgen]
pub fn preset_display(cube: &Cube) -> String {
    playground::display_script(cube.spin.theta)
}

/// The preset of the alignment product's five factors.
#[wasm_bindgen]
pub fn preset_alignment() -> String {
    playground::alignment_script()
}
