//! The language of `frames gl`: a script of OpenGL matrix calls, one per line, replayed
//! against a [`Context`]. The command-line program and the browser playground run the same
//! code, so they print the same bytes.
//!
//! One command per line, `#` starts a comment:
//!
//! ```text
//! mode modelview|projection|texture|matrix0…matrix7|<enum in decimal or 0x hex>
//! identity        push        pop
//! translate x y z     rotate angle x y z     scale x y z         (glTranslatef …, f32)
//! translated x y z    rotated angle x y z    scaled x y z        (glTranslated …, f64)
//! mult m0 … m15   load m0 … m15   (f32, column-major)   multd …  loadd …  (f64)
//! frustum l r b t n f     ortho l r b t n f                      (f64, as glFrustum)
//! perspective fovy aspect near far                               (gluPerspective)
//! lookat ex ey ez cx cy cz ux uy uz                              (gluLookAt)
//! print   → "M <mode> m0 … m15" and "E 0x<code> <name>" (the pending error, then cleared)
//! error   → the "E …" line alone
//! depth   → "D <mode> depth=<n> max=<n>"
//! reset   → start again with a fresh context
//! ```
//!
//! Numbers print as Rust's `{}` prints an `f32`, which reads back to the same bits. GL errors
//! are not script errors: the context records them, as OpenGL does, and `print` or `error`
//! shows them; a line that does not parse stops the script.
//!
//! ```
//! use frames3d_gl::script;
//!
//! let (out, result) = script::run_str("translate 4 5 6\nrotate 45 1 2 3\ntranslate -4 -5 -6\nprint\n");
//! assert!(result.is_ok());
//! assert!(out.starts_with("M modelview 0.72802"));
//! assert!(out.ends_with("E 0x0000 GL_NO_ERROR\n"));
//! ```

use std::fmt::Write as _;
use std::io::{BufRead, Write};

use crate::{self as gl, Context, GlError};

/// A line that does not parse: its number (from 1), the reason and the text.
///
/// ```
/// let (_, result) = frames3d_gl::script::run_str("identity\nrotate 1 2\n");
/// let e = result.unwrap_err();
/// assert_eq!((e.line, e.reason), (2, "wrong number of arguments"));
/// assert_eq!(e.to_string(), "line 2: wrong number of arguments: rotate 1 2");
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// The line's number, counting from 1.
    pub line: usize,
    /// What is wrong with it.
    pub reason: &'static str,
    /// The line as written (invalid UTF-8 replaced by U+FFFD).
    pub text: String,
}

/// How much of a bad line an error message shows.
const SHOWN: usize = 80;

impl std::fmt::Display for ParseError {
    /// `line N: reason: text`, the text cut to 80 characters (with how long it was).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.text.chars().count();
        if n <= SHOWN {
            write!(f, "line {}: {}: {}", self.line, self.reason, self.text)
        } else {
            let head: String = self.text.chars().take(SHOWN).collect();
            write!(f, "line {}: {}: {head}… ({n} characters)", self.line, self.reason)
        }
    }
}

impl std::error::Error for ParseError {}

/// One parsed line of the language: a GL call, or one of the commands that print.
///
/// ```
/// use frames3d_gl::{Context, GlError, script::Command};
///
/// let mut ctx = Context::new();
/// let mut out = String::new();
/// let pop = Command::parse("pop  # one too many")?.expect("a command");
/// assert_eq!(pop.run(&mut ctx, &mut out), Some(GlError::StackUnderflow));
/// assert!(Command::parse("   # only a comment")?.is_none());
/// assert_eq!(Command::parse("rotate 45").unwrap_err(), "wrong number of arguments");
/// # Ok::<(), &'static str>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Command(Kind);

/// The commands, with their arguments.
#[derive(Debug, Clone, PartialEq)]
enum Kind {
    Mode(u32),
    Identity,
    Push,
    Pop,
    Print,
    Error,
    Depth,
    Reset,
    Translate([f32; 3]),
    TranslateD([f64; 3]),
    Rotate([f32; 4]),
    RotateD([f64; 4]),
    Scale([f32; 3]),
    ScaleD([f64; 3]),
    Mult([f32; 16]),
    MultD([f64; 16]),
    Load([f32; 16]),
    LoadD([f64; 16]),
    Frustum([f64; 6]),
    Ortho([f64; 6]),
    Perspective([f64; 4]),
    LookAt([f64; 9]),
}

fn parse_mode(word: &str) -> Option<u32> {
    match word {
        "modelview" => return Some(gl::MODELVIEW),
        "projection" => return Some(gl::PROJECTION),
        "texture" => return Some(gl::TEXTURE),
        _ => {}
    }
    if let Some(i) = word.strip_prefix("matrix") {
        return match i.as_bytes() {
            [d @ b'0'..=b'7'] => Some(gl::MATRIX0_ARB + u32::from(d - b'0')),
            _ => None,
        };
    }
    if let Some(hex) = word.strip_prefix("0x").or_else(|| word.strip_prefix("0X")) {
        if hex.is_empty() || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
            return None;
        }
        return u32::from_str_radix(hex, 16).ok();
    }
    if word.is_empty() || !word.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    word.parse().ok()
}

fn numbers<T: std::str::FromStr, const N: usize>(args: &[&str]) -> Result<[T; N], &'static str> {
    if args.len() != N {
        return Err("wrong number of arguments");
    }
    let mut out = Vec::with_capacity(N);
    for a in args {
        out.push(a.parse::<T>().map_err(|_| "not a number")?);
    }
    out.try_into().map_err(|_| "wrong number of arguments")
}

/// Parses one line; `Ok(None)` for a blank or comment line.
fn parse_line(line: &str) -> Result<Option<Kind>, &'static str> {
    let code = line.split('#').next().unwrap_or("");
    let words: Vec<&str> = code.split_whitespace().collect();
    let Some((&cmd, args)) = words.split_first() else {
        return Ok(None);
    };
    let none = |c: Kind| if args.is_empty() { Ok(c) } else { Err("wrong number of arguments") };
    let c = match cmd {
        "mode" => match args {
            [m] => Kind::Mode(parse_mode(m).ok_or("not a matrix mode")?),
            _ => return Err("mode takes one argument"),
        },
        "identity" => none(Kind::Identity)?,
        "push" => none(Kind::Push)?,
        "pop" => none(Kind::Pop)?,
        "print" => none(Kind::Print)?,
        "error" => none(Kind::Error)?,
        "depth" => none(Kind::Depth)?,
        "reset" => none(Kind::Reset)?,
        "translate" => Kind::Translate(numbers(args)?),
        "translated" => Kind::TranslateD(numbers(args)?),
        "rotate" => Kind::Rotate(numbers(args)?),
        "rotated" => Kind::RotateD(numbers(args)?),
        "scale" => Kind::Scale(numbers(args)?),
        "scaled" => Kind::ScaleD(numbers(args)?),
        "mult" => Kind::Mult(numbers(args)?),
        "multd" => Kind::MultD(numbers(args)?),
        "load" => Kind::Load(numbers(args)?),
        "loadd" => Kind::LoadD(numbers(args)?),
        "frustum" => Kind::Frustum(numbers(args)?),
        "ortho" => Kind::Ortho(numbers(args)?),
        "perspective" => Kind::Perspective(numbers(args)?),
        "lookat" => Kind::LookAt(numbers(args)?),
        _ => return Err("unknown command"),
    };
    Ok(Some(c))
}

fn error_line(out: &mut String, code: u32) {
    let _ = writeln!(out, "E 0x{code:04X} {}", gl::error_name(code));
}

impl Command {
    /// Parses one line; `Ok(None)` for a blank or comment line, `Err` with the reason for a
    /// line that is not a command of the language.
    pub fn parse(line: &str) -> Result<Option<Self>, &'static str> {
        parse_line(line).map(|k| k.map(Command))
    }

    /// Runs the command on `ctx`, appending what it prints to `out`, and returns the GL error
    /// the call raised, if it raised one. The context also records that error, as OpenGL
    /// does, for a later `print` or `error` (or [`Context::get_error`]) to report.
    pub fn run(&self, ctx: &mut Context, out: &mut String) -> Option<GlError> {
        run(ctx, &self.0, out).err()
    }
}

/// Runs one command, appending what it prints to `out`.
fn run(ctx: &mut Context, c: &Kind, out: &mut String) -> Result<(), GlError> {
    match *c {
        Kind::Mode(m) => return ctx.matrix_mode(m),
        Kind::Identity => ctx.load_identity(),
        Kind::Push => return ctx.push_matrix(),
        Kind::Pop => return ctx.pop_matrix(),
        Kind::Print => {
            let _ = write!(out, "M {}", ctx.current_mode().name());
            for v in ctx.current_matrix() {
                let _ = write!(out, " {v}");
            }
            out.push('\n');
            error_line(out, ctx.get_error());
        }
        Kind::Error => error_line(out, ctx.get_error()),
        Kind::Depth => {
            let mode = ctx.current_mode();
            let (depth, max) = (ctx.stack_depth(mode), ctx.max_stack_depth(mode));
            let _ = writeln!(out, "D {} depth={depth} max={max}", mode.name());
        }
        Kind::Reset => *ctx = Context::new(),
        Kind::Translate([x, y, z]) => ctx.translate(x, y, z),
        Kind::TranslateD([x, y, z]) => ctx.translate_d(x, y, z),
        Kind::Rotate([a, x, y, z]) => ctx.rotate(a, x, y, z),
        Kind::RotateD([a, x, y, z]) => ctx.rotate_d(a, x, y, z),
        Kind::Scale([x, y, z]) => ctx.scale(x, y, z),
        Kind::ScaleD([x, y, z]) => ctx.scale_d(x, y, z),
        Kind::Mult(ref m) => ctx.mult_matrix(m),
        Kind::MultD(ref m) => ctx.mult_matrix_d(m),
        Kind::Load(ref m) => ctx.load_matrix(m),
        Kind::LoadD(ref m) => ctx.load_matrix_d(m),
        Kind::Frustum([l, r, b, t, n, f]) => return ctx.frustum(l, r, b, t, n, f),
        Kind::Ortho([l, r, b, t, n, f]) => return ctx.ortho(l, r, b, t, n, f),
        Kind::Perspective([fovy, aspect, near, far]) => ctx.perspective(fovy, aspect, near, far),
        Kind::LookAt([ex, ey, ez, cx, cy, cz, ux, uy, uz]) => {
            ctx.look_at([ex, ey, ez], [cx, cy, cz], [ux, uy, uz])
        }
    }
    Ok(())
}

/// The lines of a script, numbered from 1, without their `\n` or `\r\n`, and the first
/// without a byte-order mark — the lines [`replay`] reads and numbers.
///
/// ```
/// let lines: Vec<_> = frames3d_gl::script::lines("\u{FEFF}push\r\npop").collect();
/// assert_eq!(lines, [(1, "push"), (2, "pop")]);
/// ```
pub fn lines(script: &str) -> impl Iterator<Item = (usize, &str)> {
    script.split_inclusive('\n').enumerate().map(|(i, raw)| {
        let text = line_text(raw.as_bytes(), i == 0);
        // `line_text` strips ASCII and a whole BOM only, so the rest is still UTF-8.
        (i + 1, std::str::from_utf8(text).unwrap_or_default())
    })
}

/// Replays a whole script on a fresh context and returns what it printed; the result is the
/// first line that does not parse, if one does not (the output then holds what the lines
/// before it printed). The same bytes as [`replay`] writes.
///
/// ```
/// let (out, result) = frames3d_gl::script::run_str("pop\nerror\n");
/// assert_eq!(out, "E 0x0504 GL_STACK_UNDERFLOW\n");
/// assert!(result.is_ok());
/// ```
pub fn run_str(script: &str) -> (String, Result<(), ParseError>) {
    let mut ctx = Context::new();
    let mut out = String::new();
    for (line, text) in lines(script) {
        match parse_line(text) {
            Ok(Some(c)) => {
                let _ = run(&mut ctx, &c, &mut out);
            }
            Ok(None) => {}
            Err(reason) => return (out, Err(ParseError { line, reason, text: text.to_owned() })),
        }
    }
    (out, Ok(()))
}

/// Replays a whole script read from `input` on a fresh context, writing what it prints to
/// `output` as it comes, as `frames gl` does; stops at the first line that does not parse
/// (after writing what came before it). The outer error is that line; the inner one an error
/// reading or writing.
///
/// ```
/// let mut out = Vec::new();
/// let result = frames3d_gl::script::replay("push\ndepth\n".as_bytes(), &mut out);
/// assert!(matches!(result, Ok(Ok(()))));
/// assert_eq!(out, b"D modelview depth=2 max=32\n");
/// ```
pub fn replay(mut input: impl BufRead, mut output: impl Write) -> Result<std::io::Result<()>, ParseError> {
    let mut ctx = Context::new();
    let mut out = String::new();
    let mut raw = Vec::new();
    for i in 1.. {
        raw.clear();
        match input.read_until(b'\n', &mut raw) {
            Ok(0) => break,
            Ok(_) => {}
            Err(e) => return Ok(Err(e)),
        }
        let text = line_text(&raw, i == 1);
        let parsed = match std::str::from_utf8(text) {
            Ok(line) => parse_line(line).map_err(|reason| (reason, line.to_owned())),
            Err(_) => Err(("invalid UTF-8", String::from_utf8_lossy(text).into_owned())),
        };
        match parsed {
            Ok(Some(c)) => {
                let _ = run(&mut ctx, &c, &mut out);
            }
            Ok(None) => {}
            Err((reason, text)) => {
                // Everything before the bad line is printed first.
                let _ = output.write_all(out.as_bytes()).and_then(|_| output.flush());
                return Err(ParseError { line: i, reason, text });
            }
        }
        if out.len() > 1 << 16 {
            if let Err(e) = output.write_all(out.as_bytes()) {
                return Ok(Err(e));
            }
            out.clear();
        }
    }
    Ok(output.write_all(out.as_bytes()).and_then(|_| output.flush()))
}

/// A line without its `\n` or `\r\n`, and on the first line without a UTF-8 byte-order mark
/// (which editors on some systems write, and which would otherwise be an invisible first
/// character of the first command).
fn line_text(raw: &[u8], first: bool) -> &[u8] {
    let line = raw.strip_suffix(b"\n").unwrap_or(raw);
    let line = line.strip_suffix(b"\r").unwrap_or(line);
    if first { line.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(line) } else { line }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `replay` on a string, checked against `run_str`: the two print the same bytes and
    /// stop at the same line.
    fn replay_str(s: &str) -> (String, Option<ParseError>) {
        let mut out = Vec::new();
        let r = replay(s.as_bytes(), &mut out);
        let out = String::from_utf8(out).unwrap();
        let err = r.err();
        let (same, result) = run_str(s);
        assert_eq!((&same, result.err()), (&out, err.clone()), "run_str and replay differ on {s:?}");
        (out, err)
    }

    #[test]
    fn commands_report_the_error_they_raise() {
        let mut ctx = Context::new();
        let mut out = String::new();
        let run = |ctx: &mut Context, out: &mut String, line: &str| {
            Command::parse(line).unwrap().unwrap().run(ctx, out)
        };
        assert_eq!(run(&mut ctx, &mut out, "mode 7"), Some(GlError::InvalidEnum));
        assert_eq!(run(&mut ctx, &mut out, "ortho 0 0 0 1 0 1"), Some(GlError::InvalidValue));
        assert_eq!(run(&mut ctx, &mut out, "rotate 45 1 2 3"), None);
        assert!(out.is_empty());
        // The context kept the first error for `error` to report, as OpenGL does.
        assert_eq!(run(&mut ctx, &mut out, "error"), None);
        assert_eq!(out, "E 0x0500 GL_INVALID_ENUM\n");
    }

    /// Invalid UTF-8 is a bad line like any other: its number, after the output of the lines
    /// before it; a byte-order mark at the start is skipped; a long bad line is cut.
    #[test]
    fn bytes_that_are_not_text() {
        let mut out = Vec::new();
        let err = replay(&b"print\n# caf\xE9\nprint\n"[..], &mut out).unwrap_err();
        assert_eq!((err.line, err.reason), (2, "invalid UTF-8"));
        assert_eq!(String::from_utf8(out).unwrap().lines().count(), 2); // the first print
        assert!(err.to_string().starts_with("line 2: invalid UTF-8: # caf\u{FFFD}"), "{err}");

        let (out, err) = replay_str("\u{FEFF}identity\r\nprint\r\n");
        assert!(err.is_none(), "{err:?}");
        assert_eq!(out.lines().count(), 2);
        // Only at the start: a BOM later is an unknown command, and named as one.
        let (_, err) = replay_str("print\n\u{FEFF}print\n");
        assert_eq!(err.unwrap().line, 2);

        let long = format!("translate {}\n", "1 ".repeat(1_000_000));
        let (_, err) = replay_str(&long);
        let msg = err.unwrap().to_string();
        assert!(msg.len() < 200 && msg.ends_with("(2000010 characters)"), "{}", &msg[..200.min(msg.len())]);
    }

    #[test]
    fn lecture_example() {
        let (out, err) = replay_str(
            "mode modelview\nidentity\ntranslate 4 5 6\nrotate 45 1 2 3\ntranslate -4 -5 -6\nprint\n",
        );
        assert!(err.is_none());
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), 2);
        assert!(lines[0].starts_with("M modelview 0.72802"), "{}", lines[0]);
        assert_eq!(lines[1], "E 0x0000 GL_NO_ERROR");
    }

    #[test]
    fn errors_and_depth() {
        let (out, _) =
            replay_str("pop\nerror\nerror\nmode 0x1701\ndepth\nmode 5888\ndepth\nmode 1234\nerror\n");
        assert_eq!(
            out,
            "E 0x0504 GL_STACK_UNDERFLOW\nE 0x0000 GL_NO_ERROR\nD projection depth=1 max=32\n\
             D modelview depth=1 max=32\nE 0x0500 GL_INVALID_ENUM\n"
        );
    }

    #[test]
    fn numbers_print_so_they_read_back() {
        let (out, _) = replay_str("rotate 33 1 1 0\nprint\n");
        let m: Vec<f32> =
            out.lines().next().unwrap().split(' ').skip(2).map(|v| v.parse().unwrap()).collect();
        let mut ctx = Context::new();
        ctx.rotate(33.0, 1.0, 1.0, 0.0);
        let expected = ctx.current_matrix();
        assert_eq!(m.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), expected.map(f32::to_bits).to_vec());
    }

    #[test]
    fn parse_errors_name_the_line_and_stop() {
        let (out, err) = replay_str("print\n# fine\n\nrotate 1 2\nprint\n");
        assert_eq!(out.lines().count(), 2); // the first print only
        let err = err.unwrap();
        assert_eq!((err.line, err.reason), (4, "wrong number of arguments"));
        for bad in
            ["frobnicate", "mode sideways", "mode -1", "mode 0x", "translate 1 2 x", "push 1", "mode matrix8"]
        {
            assert!(replay_str(bad).1.is_some(), "{bad} should not parse");
        }
    }
}
