//! The real window: winit for the window and its events, glutin for the GL context (EGL,
//! GLX or WGL, whichever the platform has), and the same renderer as the offscreen mode.

use std::num::NonZeroU32;
use std::time::Instant;

use glutin::config::{ConfigTemplateBuilder, GlConfig};
use glutin::context::{
    ContextApi, ContextAttributesBuilder, GlProfile, NotCurrentGlContext, PossiblyCurrentContext, Version,
};
use glutin::display::{GetGlDisplay, GlDisplay};
use glutin::surface::{GlSurface, Surface, SwapInterval, WindowSurface};
use glutin_winit::{DisplayBuilder, GlWindow};
use raw_window_handle::HasWindowHandle;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, KeyEvent, MouseButton, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key, NamedKey};
use winit::window::{Window, WindowId};

use crate::Options;
use spincube::render::Renderer;
use spincube::spin::{Button, KeyAction, Spin, Ticker};

struct Gl {
    // Drop order: GL objects, then the surface and context, then the window.
    renderer: Renderer,
    surface: Surface<WindowSurface>,
    context: PossiblyCurrentContext,
    window: Window,
}

struct App {
    options: Options,
    spin: Spin,
    ticker: Ticker,
    last: Instant,
    started: Instant,
    first_frame_logged: bool,
    ticks: u64,
    gl: Option<Gl>,
    error: Option<String>,
}

impl App {
    fn log(&self, line: &str) {
        if self.options.log {
            crate::out::line(line);
        }
    }

    fn create(&mut self, event_loop: &ActiveEventLoop) -> Result<Gl, String> {
        let (w, h) = self.options.size;
        let attributes = Window::default_attributes()
            .with_title(self.spin.describe())
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let template = ConfigTemplateBuilder::new().with_alpha_size(8).with_depth_size(24);
        let (window, config) = DisplayBuilder::new()
            .with_window_attributes(Some(attributes))
            .build(event_loop, template, |configs| {
                configs
                    .reduce(|a, b| if b.num_samples() < a.num_samples() { b } else { a })
                    .expect("glutin offers at least one config")
            })
            .map_err(|e| format!("no GL configuration for a window: {e}"))?;
        let window = window.ok_or("the window was not created")?;
        let handle = window.window_handle().map_err(|e| e.to_string())?.as_raw();
        let display = config.display();
        let core = ContextAttributesBuilder::new()
            .with_profile(GlProfile::Core)
            .with_context_api(ContextApi::OpenGl(Some(Version::new(3, 3))))
            .build(Some(handle));
        let es = ContextAttributesBuilder::new()
            .with_context_api(ContextApi::Gles(Some(Version::new(3, 0))))
            .build(Some(handle));
        let (context, gles) = unsafe {
            match display.create_context(&config, &core) {
                Ok(c) => (c, false),
                Err(_) => {
                    (display.create_context(&config, &es).map_err(|e| format!("no GL context: {e}"))?, true)
                }
            }
        };
        let surface_attributes =
            window.build_surface_attributes(Default::default()).map_err(|e| e.to_string())?;
        let surface = unsafe { display.create_window_surface(&config, &surface_attributes) }
            .map_err(|e| format!("no window surface: {e}"))?;
        let context =
            context.make_current(&surface).map_err(|e| format!("cannot make the context current: {e}"))?;
        // Vsync where the platform has it; ticks are timed separately anyway.
        let _ = surface.set_swap_interval(&context, SwapInterval::Wait(NonZeroU32::MIN));
        let gl = unsafe { glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s)) };
        let mut renderer = unsafe { Renderer::new(gl, gles, self.options.background)? };
        let size = window.inner_size();
        renderer.reshape(size.width, size.height);
        Ok(Gl { renderer, surface, context, window })
    }

    fn redraw(&mut self) {
        let now = Instant::now();
        let due = if self.options.per_frame { 1 } else { self.ticker.advance(now - self.last) };
        self.last = now;
        for _ in 0..due {
            self.spin.tick();
            self.ticks += 1;
            if self.ticks.is_multiple_of(30) {
                let [a, b, c] = self.spin.theta;
                self.log(&format!("tick {} theta {a} {b} {c}", self.ticks));
            }
        }
        let Some(gl) = self.gl.as_mut() else { return };
        gl.renderer.display(self.spin.theta);
        if let Err(e) = gl.surface.swap_buffers(&gl.context) {
            self.error = Some(format!("swap failed: {e}"));
        }
        if due > 0 {
            gl.window.set_title(&self.spin.describe());
        }
        if !self.first_frame_logged {
            self.first_frame_logged = true;
            let ms = self.started.elapsed().as_secs_f64() * 1e3;
            self.log(&format!("first frame after {ms:.1} ms"));
        }
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.gl.is_some() {
            return;
        }
        match self.create(event_loop) {
            Ok(gl) => {
                self.log(&format!("window {}", u64::from(gl.window.id())));
                self.log(&self.spin.describe());
                gl.window.request_redraw();
                self.gl = Some(gl);
                self.last = Instant::now();
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                if let Some(gl) = self.gl.as_mut()
                    && let (Some(w), Some(h)) = (NonZeroU32::new(size.width), NonZeroU32::new(size.height))
                {
                    gl.surface.resize(&gl.context, w, h);
                    gl.renderer.reshape(w.get(), h.get());
                    gl.window.request_redraw();
                }
            }
            WindowEvent::MouseInput { state, button, .. } => {
                let button = match button {
                    MouseButton::Left => Button::Left,
                    MouseButton::Middle => Button::Middle,
                    MouseButton::Right => Button::Right,
                    _ => return,
                };
                self.spin.mouse(button, state == ElementState::Pressed);
                if state == ElementState::Pressed {
                    self.log(&format!("button {button:?}: {}", self.spin.describe()));
                }
            }
            WindowEvent::KeyboardInput {
                event: KeyEvent { logical_key, state: ElementState::Pressed, .. },
                ..
            } => {
                let name = match &logical_key {
                    Key::Named(NamedKey::Escape) => "Escape".to_owned(),
                    Key::Named(NamedKey::Space) => " ".to_owned(),
                    Key::Character(c) => c.to_string(),
                    _ => return,
                };
                match self.spin.key(&name) {
                    KeyAction::Quit => event_loop.exit(),
                    KeyAction::Changed => self.log(&format!("key {name:?}: {}", self.spin.describe())),
                    KeyAction::None => {}
                }
            }
            WindowEvent::RedrawRequested => self.redraw(),
            _ => {}
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        let Some(gl) = self.gl.as_ref() else { return };
        if self.options.per_frame {
            // GLUT's idle callback: a tick per pass, as fast as frames come.
            event_loop.set_control_flow(ControlFlow::Poll);
            gl.window.request_redraw();
            return;
        }
        // Sleep until the next tick is due; draw then.
        let wait = self.ticker.until_next();
        if wait.is_zero() || self.last.elapsed() >= wait {
            gl.window.request_redraw();
            event_loop.set_control_flow(ControlFlow::Wait);
        } else {
            event_loop.set_control_flow(ControlFlow::WaitUntil(self.last + wait));
        }
    }
}

/// Opens the window and runs until it is closed. An error (no display, no GL) is returned
/// as one line of text.
pub fn run(options: Options) -> Result<(), String> {
    let started = Instant::now();
    let event_loop = EventLoop::new().map_err(|e| {
        format!("no display to open a window on ({e}); run with --headless to render offscreen")
    })?;
    let mut app = App {
        spin: Spin::with(options.angles, options.axis),
        ticker: Ticker::new(options.tps),
        last: Instant::now(),
        started,
        first_frame_logged: false,
        ticks: 0,
        gl: None,
        error: None,
        options,
    };
    event_loop.run_app(&mut app).map_err(|e| format!("the event loop failed: {e}"))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
