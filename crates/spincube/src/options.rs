//! The command line, parsed by clap: every value is checked where it is read, and a rejected
//! one is named with the range or the forms that are accepted.

use std::path::PathBuf;

use clap::{Parser, ValueEnum};

use spincube::values::{angles, colour, size};

const IN_THE_WINDOW: &str = "\
In the window:
  left / middle / right mouse button   spin about x / y / z (the lecture's mouse callback)
  x, y, z                              the same from the keyboard
  space                                pause and resume
  r                                    reset the angles
  q, Esc                               quit
  the title shows the axis and the angles

Examples:
  spincube                                             open a window
  spincube --headless --out cube.png                   one frame, offscreen
  spincube --headless --frames 180 --gif cube.gif      an animation, offscreen";

/// The axis about which the cube spins.
#[derive(Clone, Copy, Debug, PartialEq, ValueEnum)]
enum Axis {
    #[value(alias = "0")]
    X,
    #[value(alias = "1")]
    Y,
    #[value(alias = "2")]
    Z,
}

/// The lecture's spinning colour cube: a window, the mouse buttons choosing the axis, an idle
/// spin; or offscreen pictures with --headless.
#[derive(Parser, Debug)]
#[command(name = "spincube", version, after_help = IN_THE_WINDOW)]
struct Args {
    /// Start angles in degrees about x, y and z [default: 0,0,0]; with --raw, give it several
    /// times for one frame each
    #[arg(long, value_name = "A,B,C", value_parser = angles)]
    angles: Vec<[f32; 3]>,
    /// The axis that spins first
    #[arg(long, value_enum, default_value = "z")]
    axis: Axis,
    /// Window or picture size in pixels, each side 1 to 8192
    #[arg(long, value_name = "WxH", default_value = "500x500", value_parser = size)]
    size: (u32, u32),
    /// white, black, gray, one of the cube's colours (red, green, blue, yellow, cyan,
    /// magenta), #rrggbb, or r,g,b with each in 0..1
    #[arg(long, value_name = "COLOR", default_value = "white", value_parser = colour)]
    background: [f32; 3],
    /// Ticks per second, 2 degrees each
    #[arg(long, value_name = "N", default_value_t = 60, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    tps: u32,
    /// One tick per frame instead, as GLUT's idle callback does
    #[arg(long)]
    per_frame: bool,
    /// Print what happens (buttons, keys, ticks) to standard output
    #[arg(long)]
    log: bool,
    /// Render offscreen with EGL; needs no display
    #[arg(long)]
    headless: bool,
    /// With --headless: write one frame as PNG
    #[arg(long, value_name = "FILE.png")]
    out: Option<PathBuf>,
    /// With --headless: render N ticks (1 to 10000) ...
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=10_000))]
    frames: Option<u32>,
    /// ... and write them as an animated GIF
    #[arg(long, value_name = "FILE.gif")]
    gif: Option<PathBuf>,
    /// With --headless: write the frames' RGBA bytes to standard output, one frame for each
    /// --angles, rendered in the same context
    #[arg(long)]
    raw: bool,
    /// With --headless: render N frames (1 to 100000) and report the time per frame
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100_000))]
    bench: Option<u32>,
}

/// What the headless mode writes.
#[derive(Clone, Debug, PartialEq)]
pub enum Output {
    Window,
    Png(PathBuf),
    Gif { path: PathBuf, frames: u32 },
    Raw,
    Bench(u32),
}

/// The parsed command line.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    pub angles: [f32; 3],
    /// Every `--angles` given, in order (for `--raw`).
    pub all_angles: Vec<[f32; 3]>,
    pub axis: usize,
    pub size: (u32, u32),
    pub background: [f32; 3],
    pub tps: u32,
    pub per_frame: bool,
    pub log: bool,
    pub headless: bool,
    pub output: Output,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            angles: [0.0; 3],
            all_angles: Vec::new(),
            axis: 2,
            size: (500, 500),
            background: [1.0; 3],
            tps: 60,
            per_frame: false,
            log: false,
            headless: false,
            output: Output::Window,
        }
    }
}

impl Options {
    /// Parses the arguments (the program's name first, as `std::env::args` gives them). The
    /// error is clap's: `--help` and `--version` are errors of their kind, to be printed.
    pub fn parse_from<I, T>(args: I) -> Result<Self, clap::Error>
    where
        I: IntoIterator<Item = T>,
        T: Into<std::ffi::OsString> + Clone,
    {
        let a = Args::try_parse_from(args)?;
        let conflict = |msg: &str| {
            use clap::CommandFactory;
            Args::command().error(clap::error::ErrorKind::ArgumentConflict, msg)
        };
        let angles = a.angles.last().copied().unwrap_or([0.0; 3]);
        let mut o = Options {
            angles,
            all_angles: if a.angles.is_empty() { vec![angles] } else { a.angles.clone() },
            axis: a.axis as usize,
            size: a.size,
            background: a.background,
            tps: a.tps,
            per_frame: a.per_frame,
            log: a.log,
            headless: a.headless,
            output: Output::Window,
        };
        if let Some(n) = a.bench {
            if !a.headless || a.out.is_some() || a.gif.is_some() || a.frames.is_some() || a.raw {
                return Err(conflict("--bench goes with --headless alone"));
            }
            o.output = Output::Bench(n);
            return Ok(o);
        }
        o.output = match (a.headless, a.out, a.gif, a.frames, a.raw) {
            (false, None, None, None, false) => Output::Window,
            (false, ..) => return Err(conflict("--out, --gif, --frames and --raw need --headless")),
            (true, Some(p), None, None, false) => Output::Png(p),
            (true, None, Some(path), Some(frames), false) => Output::Gif { path, frames },
            (true, None, None, None, true) => Output::Raw,
            (true, None, Some(_), None, false) => return Err(conflict("--gif needs --frames N")),
            (true, None, None, Some(_), false) => return Err(conflict("--frames needs --gif FILE")),
            (true, None, None, None, false) => {
                return Err(conflict("--headless needs --out FILE.png, --gif FILE.gif or --raw"));
            }
            _ => return Err(conflict("choose one of --out, --gif and --raw")),
        };
        Ok(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Option<Options>, String> {
        match Options::parse_from(std::iter::once("spincube").chain(s.split_whitespace())) {
            Ok(o) => Ok(Some(o)),
            Err(e) if e.kind() == clap::error::ErrorKind::DisplayHelp => Ok(None),
            Err(e) => Err(e.to_string()),
        }
    }

    #[test]
    fn defaults() {
        let o = parse("").unwrap().unwrap();
        assert_eq!(
            (o.axis, o.size, o.background, o.tps, o.output),
            (2, (500, 500), [1.0; 3], 60, Output::Window)
        );
    }

    #[test]
    fn headless_outputs() {
        let o = parse("--headless --angles 10,20,30 --size 64x32 --out a.png").unwrap().unwrap();
        assert_eq!((o.angles, o.size, o.output), ([10.0, 20.0, 30.0], (64, 32), Output::Png("a.png".into())));
        let o = parse("--headless --frames 9 --gif a.gif --axis x").unwrap().unwrap();
        assert_eq!((o.axis, o.output), (0, Output::Gif { path: "a.gif".into(), frames: 9 }));
        assert_eq!(parse("--help").unwrap(), None);
    }

    #[test]
    fn bad_arguments_say_what_is_wrong() {
        for bad in [
            "--size 0x10",
            "--size big",
            "--angles 1,2",
            "--angles 1,nan,2",
            "--axis w",
            "--tps 0",
            "--background purple",
            "--background 2,0,0",
            "--out a.png",
            "--headless",
            "--headless --gif a.gif",
            "--headless --out a.png --raw",
            "--frobnicate",
            "--size",
        ] {
            assert!(parse(bad).is_err(), "{bad}");
        }
        assert_eq!(parse("--background #ff8000").unwrap().unwrap().background, [1.0, 128.0 / 255.0, 0.0]);
        assert_eq!(parse("--background 0.5,0.5,0.5").unwrap().unwrap().background, [0.5; 3]);
    }

    /// A rejected value is named with what is accepted.
    #[test]
    fn errors_say_the_accepted_range() {
        let e = parse("--size 100000x100000").unwrap_err();
        assert!(e.contains("each side 1 to 8192 pixels"), "{e}");
        let e = parse("--tps 0").unwrap_err();
        assert!(e.contains("1..=10000"), "{e}");
        let e = parse("--background purple").unwrap_err();
        assert!(e.contains("#rrggbb"), "{e}");
        let e = parse("--angles 1,2").unwrap_err();
        assert!(e.contains("three numbers"), "{e}");
        let e = parse("--axis w").unwrap_err();
        assert!(e.contains("possible values: x, y, z"), "{e}");
        // Several --angles: the last is the start, all are kept for --raw.
        let o = parse("--headless --raw --angles 1,2,3 --angles 4,5,6").unwrap().unwrap();
        assert_eq!((o.angles, o.all_angles.len()), ([4.0, 5.0, 6.0], 2));
    }
}
