//! Offscreen rendering with no display: EGL on a device (Mesa's software device where
//! there is no GPU), a surfaceless context and a framebuffer object.

use std::num::NonZeroU32;

use glow::HasContext;
use glutin::api::egl::{device::Device, display::Display};
use glutin::config::{ConfigSurfaceTypes, ConfigTemplateBuilder, GlConfig};
use glutin::context::{ContextApi, ContextAttributesBuilder, GlProfile, Version};
use glutin::display::GlDisplay;

use spincube::render::Renderer;

/// A surfaceless EGL context rendering into a `w × h` framebuffer object.
pub struct Offscreen {
    // Drop order: the renderer (GL objects) before the context.
    renderer: Renderer,
    fbo: glow::Framebuffer,
    renderbuffers: [glow::Renderbuffer; 2],
    _context: glutin::api::egl::context::PossiblyCurrentContext,
    _display: Display,
}

impl Offscreen {
    /// Creates the context and a framebuffer of `w × h`.
    pub fn new(w: NonZeroU32, h: NonZeroU32, background: [f32; 3]) -> Result<Self, String> {
        let devices = Device::query_devices().map_err(|e| format!("no EGL devices: {e}"))?;
        let mut last_error = String::from("no EGL device could make a context");
        for device in devices {
            match unsafe { Self::on_device(&device, w, h, background) } {
                Ok(o) => return Ok(o),
                Err(e) => last_error = e,
            }
        }
        Err(last_error)
    }

    unsafe fn on_device(
        device: &Device,
        w: NonZeroU32,
        h: NonZeroU32,
        background: [f32; 3],
    ) -> Result<Self, String> {
        unsafe {
            let display = Display::with_device(device, None).map_err(|e| format!("EGL display: {e}"))?;
            let template = ConfigTemplateBuilder::new()
                .with_surface_type(ConfigSurfaceTypes::empty())
                .with_alpha_size(8)
                .build();
            let config = display
                .find_configs(template)
                .map_err(|e| format!("EGL configs: {e}"))?
                .reduce(|a, b| if b.num_samples() < a.num_samples() { b } else { a })
                .ok_or("no EGL config")?;
            let attempts = [
                (ContextApi::OpenGl(Some(Version::new(3, 3))), false),
                (ContextApi::Gles(Some(Version::new(3, 0))), true),
            ];
            let mut error = String::new();
            for (api, gles) in attempts {
                let attrs = ContextAttributesBuilder::new()
                    .with_profile(GlProfile::Core)
                    .with_context_api(api)
                    .build(None);
                let context = match display.create_context(&config, &attrs) {
                    Ok(c) => c,
                    Err(e) => {
                        error = format!("EGL context: {e}");
                        continue;
                    }
                };
                let context = context.make_current_surfaceless().map_err(|e| format!("make current: {e}"))?;
                let gl = glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s));
                let fbo = gl.create_framebuffer()?;
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
                let colour = gl.create_renderbuffer()?;
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(colour));
                gl.renderbuffer_storage(glow::RENDERBUFFER, glow::RGBA8, w.get() as i32, h.get() as i32);
                gl.framebuffer_renderbuffer(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::RENDERBUFFER,
                    Some(colour),
                );
                let depth = gl.create_renderbuffer()?;
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(depth));
                gl.renderbuffer_storage(
                    glow::RENDERBUFFER,
                    glow::DEPTH_COMPONENT24,
                    w.get() as i32,
                    h.get() as i32,
                );
                gl.framebuffer_renderbuffer(
                    glow::FRAMEBUFFER,
                    glow::DEPTH_ATTACHMENT,
                    glow::RENDERBUFFER,
                    Some(depth),
                );
                if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE {
                    return Err("the offscreen framebuffer is incomplete".into());
                }
                let mut renderer = Renderer::new(gl, gles, background)?;
                renderer.reshape(w.get(), h.get());
                return Ok(Self {
                    renderer,
                    fbo,
                    renderbuffers: [colour, depth],
                    _context: context,
                    _display: display,
                });
            }
            Err(error)
        }
    }

    /// Renders one frame at the angles `theta` (degrees) and returns it as RGBA rows, top
    /// first.
    pub fn render(&mut self, theta: [f32; 3]) -> Vec<u8> {
        self.renderer.display(theta);
        self.renderer.read_pixels()
    }
}

impl Drop for Offscreen {
    fn drop(&mut self) {
        unsafe {
            let gl = self.renderer.gl();
            gl.delete_framebuffer(self.fbo);
            for rb in self.renderbuffers {
                gl.delete_renderbuffer(rb);
            }
        }
    }
}
