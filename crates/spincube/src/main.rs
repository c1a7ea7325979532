//! The spinning cube of the lecture: three callbacks (display, idle, mouse) turned into a
//! program. The left, middle and right mouse buttons choose the axis; the cube spins 2° per
//! tick about it; the model-view matrix is set through `frames3d_gl` exactly as the lecture's
//! display callback sets it.
//!
//! `spincube --headless …` renders offscreen (EGL, no display) to a PNG or an animated GIF.
//!
//! The crates, and why: **winit** for the window and its events (the standard of the field;
//! X11 and Wayland on Linux, and Windows and macOS, behind one API), **glutin** for the GL
//! context (EGL, GLX, WGL or CGL, whichever the platform has, and EGL on a device for the
//! surfaceless offscreen context — the same crate for both modes), and **glow** for the GL
//! calls (thin, `unsafe`, no global state, GL 3.3 core or GLES 3 from one code path). The
//! window and the offscreen mode share `render.rs`; only the context differs. GLUT itself is
//! not used: its callbacks map directly onto winit's events (display → `RedrawRequested`,
//! mouse → `MouseInput`, idle → the ticker in `about_to_wait`).

mod headless;
mod images;
mod options;
mod out;
mod window;

use std::num::NonZeroU32;
use std::process::ExitCode;

pub use options::Options;

use crate::options::Output;
use spincube::spin::Spin;

fn headless(options: &Options) -> Result<(), String> {
    let (w, h) = options.size;
    let (nw, nh) = (NonZeroU32::new(w).ok_or("zero width")?, NonZeroU32::new(h).ok_or("zero height")?);
    let mut offscreen = headless::Offscreen::new(nw, nh, options.background)
        .map_err(|e| format!("cannot render offscreen: {e}"))?;
    match &options.output {
        Output::Png(path) => {
            let pixels = offscreen.render(options.angles);
            images::write_png(path, w, h, &pixels)?;
            out::line(&format!("wrote {} ({w}×{h}, angles {:?})", path.display(), options.angles));
        }
        Output::Gif { path, frames } => {
            let mut spin = Spin::with(options.angles, options.axis);
            let mut pictures = Vec::with_capacity(*frames as usize);
            for _ in 0..*frames {
                pictures.push(offscreen.render(spin.theta));
                spin.tick();
            }
            let delay = ((100.0 / options.tps.max(1) as f64).round() as u16).max(2);
            images::write_gif(path, w, h, &pictures, delay)?;
            out::line(&format!("wrote {} ({frames} frames, {w}×{h}, {delay} cs apart)", path.display()));
        }
        Output::Raw => {
            use std::io::Write;
            let mut stdout = std::io::stdout().lock();
            for &theta in &options.all_angles {
                let pixels = offscreen.render(theta);
                if let Err(e) = stdout.write_all(&pixels).and_then(|()| stdout.flush()) {
                    out::failed(&e);
                }
            }
        }
        Output::Bench(n) => {
            let mut spin = Spin::with(options.angles, options.axis);
            let mut times = Vec::with_capacity(*n as usize);
            for _ in 0..*n {
                let start = std::time::Instant::now();
                let pixels = offscreen.render(spin.theta);
                std::hint::black_box(&pixels);
                times.push(start.elapsed().as_secs_f64() * 1e3);
                spin.tick();
            }
            times.sort_by(f64::total_cmp);
            let median = times[times.len() / 2];
            let p90 = times[times.len() * 9 / 10];
            let mean = times.iter().sum::<f64>() / times.len() as f64;
            out::line(&format!(
                "{n} frames at {w}×{h} (render + read back): median {median:.2} ms, mean {mean:.2} ms, 90th percentile {p90:.2} ms"
            ));
        }
        Output::Window => unreachable!("headless always has an output"),
    }
    Ok(())
}

fn main() -> ExitCode {
    let options = match Options::parse_from(std::env::args_os()) {
        Ok(o) => o,
        Err(e) => {
            // --help and --version land here too, with status 0.
            if let Err(io) = e.print() {
                out::failed(&io);
            }
            return ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2));
        }
    };
    let result = if options.headless { headless(&options) } else { window::run(options) };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("spincube: {e}");
            ExitCode::FAILURE
        }
    }
}
