//! The command line.

use std::path::PathBuf;

pub const USAGE: &str = "\
spincube: the lecture's spinning colour cube

usage: spincube [options]                       open a window
       spincube --headless --out FILE.png [options]           one frame, offscreen
       spincube --headless --frames N --gif FILE.gif [options] an animation, offscreen

in the window:
  left / middle / right mouse button   spin about x / y / z (the lecture's mouse callback)
  x, y, z                              the same from the keyboard
  space                                pause and resume
  r                                    reset the angles
  q, Esc                               quit
  the title shows the axis and the angles

options:
  --angles A,B,C      start angles in degrees about x, y, z (default 0,0,0)
  --axis x|y|z        the axis that spins first (default z)
  --size WxH          window or picture size in pixels (default 500x500)
  --background COLOR  white (default), black, gray, a name of the cube's colours,
                      #rrggbb, or r,g,b in 0..1
  --tps N             ticks per second, 2 degrees each (default 60)
  --per-frame         one tick per frame instead, as GLUT's idle callback does
  --log               print what happens (buttons, keys, ticks) to standard output
  --headless          render offscreen with EGL; needs no display
  --out FILE.png      with --headless: write one frame
  --frames N          with --headless: render N ticks ...
  --gif FILE.gif      ... and write them as an animated GIF
  --raw               with --headless: write the frame's RGBA bytes to standard output;
                      with --angles given several times, one frame for each, in order,
                      rendered in the same context
  --bench N           with --headless: render N frames and report the time per frame
  --help              this text
";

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

fn colour(s: &str) -> Result<[f32; 3], String> {
    let named = match s {
        "white" => Some([1.0, 1.0, 1.0]),
        "black" => Some([0.0, 0.0, 0.0]),
        "gray" | "grey" => Some([0.5, 0.5, 0.5]),
        "red" => Some([1.0, 0.0, 0.0]),
        "green" => Some([0.0, 1.0, 0.0]),
        "blue" => Some([0.0, 0.0, 1.0]),
        "yellow" => Some([1.0, 1.0, 0.0]),
        "cyan" => Some([0.0, 1.0, 1.0]),
        "magenta" => Some([1.0, 0.0, 1.0]),
        _ => None,
    };
    if let Some(c) = named {
        return Ok(c);
    }
    if let Some(hex) = s.strip_prefix('#')
        && hex.len() == 6
        && let Ok(v) = u32::from_str_radix(hex, 16)
    {
        return Ok([(v >> 16) as f32 / 255.0, ((v >> 8) & 0xff) as f32 / 255.0, (v & 0xff) as f32 / 255.0]);
    }
    let parts: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad("--background", s))?;
    match parts[..] {
        [r, g, b] if [r, g, b].iter().all(|c| (0.0..=1.0).contains(c)) => Ok([r, g, b]),
        _ => Err(bad("--background", s)),
    }
}

fn bad(option: &str, value: &str) -> String {
    format!("{option}: cannot use {value:?}")
}

impl Options {
    /// Parses the arguments; `Ok(None)` for `--help`.
    pub fn parse(args: impl IntoIterator<Item = String>) -> Result<Option<Self>, String> {
        let mut o = Options::default();
        let mut out: Option<PathBuf> = None;
        let mut gif: Option<PathBuf> = None;
        let mut frames: Option<u32> = None;
        let mut raw = false;
        let mut bench: Option<u32> = None;
        let mut args = args.into_iter();
        while let Some(arg) = args.next() {
            let mut value = |name: &str| args.next().ok_or_else(|| format!("{name} needs a value"));
            match arg.as_str() {
                "--help" | "-h" => return Ok(None),
                "--angles" => {
                    let v = value("--angles")?;
                    let a: Vec<f32> = v
                        .split(',')
                        .map(|p| p.trim().parse::<f32>())
                        .collect::<Result<_, _>>()
                        .map_err(|_| bad("--angles", &v))?;
                    o.angles = match a[..] {
                        [x, y, z] if a.iter().all(|t| t.is_finite()) => [x, y, z],
                        _ => return Err(bad("--angles", &v)),
                    };
                    o.all_angles.push(o.angles);
                }
                "--axis" => {
                    let v = value("--axis")?;
                    o.axis = match v.as_str() {
                        "x" | "0" => 0,
                        "y" | "1" => 1,
                        "z" | "2" => 2,
                        _ => return Err(bad("--axis", &v)),
                    };
                }
                "--size" => {
                    let v = value("--size")?;
                    let (w, h) = v.split_once(['x', 'X']).ok_or_else(|| bad("--size", &v))?;
                    let (w, h) = (
                        w.parse::<u32>().map_err(|_| bad("--size", &v))?,
                        h.parse::<u32>().map_err(|_| bad("--size", &v))?,
                    );
                    if w == 0 || h == 0 || w > 8192 || h > 8192 {
                        return Err(bad("--size", &v));
                    }
                    o.size = (w, h);
                }
                "--background" => o.background = colour(&value("--background")?)?,
                "--tps" => {
                    let v = value("--tps")?;
                    o.tps = v
                        .parse::<u32>()
                        .ok()
                        .filter(|t| (1..=10_000).contains(t))
                        .ok_or_else(|| bad("--tps", &v))?;
                }
                "--per-frame" => o.per_frame = true,
                "--log" => o.log = true,
                "--headless" => o.headless = true,
                "--out" => out = Some(PathBuf::from(value("--out")?)),
                "--gif" => gif = Some(PathBuf::from(value("--gif")?)),
                "--raw" => raw = true,
                "--bench" => {
                    let v = value("--bench")?;
                    bench = Some(
                        v.parse::<u32>()
                            .ok()
                            .filter(|n| (1..=100_000).contains(n))
                            .ok_or_else(|| bad("--bench", &v))?,
                    );
                }
                "--frames" => {
                    let v = value("--frames")?;
                    frames = Some(
                        v.parse::<u32>()
                            .ok()
                            .filter(|n| (1..=10_000).contains(n))
                            .ok_or_else(|| bad("--frames", &v))?,
                    );
                }
                other => return Err(format!("unknown option {other:?}")),
            }
        }
        if let Some(n) = bench {
            if !o.headless || out.is_some() || gif.is_some() || frames.is_some() || raw {
                return Err("--bench goes with --headless alone".into());
            }
            o.output = Output::Bench(n);
            return Ok(Some(o));
        }
        if o.all_angles.is_empty() {
            o.all_angles.push(o.angles);
        }
        o.output = match (o.headless, out, gif, frames, raw) {
            (false, None, None, None, false) => Output::Window,
            (false, ..) => return Err("--out, --gif, --frames and --raw need --headless".into()),
            (true, Some(p), None, None, false) => Output::Png(p),
            (true, None, Some(path), Some(frames), false) => Output::Gif { path, frames },
            (true, None, None, None, true) => Output::Raw,
            (true, None, Some(_), None, false) => return Err("--gif needs --frames N".into()),
            (true, None, None, Some(_), false) => return Err("--frames needs --gif FILE".into()),
            (true, None, None, None, false) => {
                return Err("--headless needs --out FILE.png, --gif FILE.gif or --raw".into());
            }
            _ => return Err("choose one of --out, --gif and --raw".into()),
        };
        Ok(Some(o))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Option<Options>, String> {
        Options::parse(s.split_whitespace().map(String::from))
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
}
