//! The `frames` command.
//!
//! - `frames lecture` (the default) works the lecture's example through the library: the
//!   model-view matrix `C = T(4,5,6) R(45°, (1,2,3)) T(−4,−5,−6)`.
//! - `frames gl` replays a script of OpenGL matrix calls from standard input (the language
//!   of [`frames3d_gl::script`]).
//! - `frames graph FILE lookup|draw|dot|json` works on a frame graph or a URDF robot (see
//!   [`graph_cmd`]).

mod graph_cmd;

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use frames3d::{DPoint3, DTransform, DVec3, Transform, Vec3, axis::AxisAlignment};

/// The language `frames gl` reads, for its `--help`.
const GL_HELP: &str = "\
Replays OpenGL matrix calls read from standard input, one per line, against a fresh context
computed as Mesa computes it, and prints what the calls ask for:

  mode modelview|projection|texture|matrix0..7|<GL enum>   identity
  translate x y z   rotate angle x y z   scale x y z   (f32; translated … for f64)
  push   pop   mult m0..m15   load m0..m15   (column-major; multd, loadd)
  frustum l r b t n f   ortho l r b t n f   perspective fovy aspect near far
  lookat ex ey ez cx cy cz ux uy uz   print   error   depth   reset

'#' starts a comment. A line that does not parse (or is not UTF-8) is reported with its
number, after the output of the lines before it, and the command exits with status 2.";

/// Points, vectors, frames and transformations, as in the lecture "Coordinate Systems and
/// Transformations".
#[derive(Parser)]
#[command(name = "frames", version)]
struct Cli {
    #[command(subcommand)]
    command: Option<Cmd>,
}

#[derive(Subcommand)]
enum Cmd {
    /// Work the lecture's example: a 45° rotation about the line through the origin and
    /// (1, 2, 3) with the fixed point (4, 5, 6); prints C = T R T⁻¹ in f32 and f64 and checks it
    /// three ways (the default)
    Lecture,
    /// Replay OpenGL matrix calls read from standard input, one per line
    #[command(long_about = GL_HELP)]
    Gl,
    /// Look up, draw or convert a frame graph (JSON) or a URDF robot
    Graph(graph_cmd::GraphArgs),
}

/// The status of a program whose standard output was closed under it: what a shell reports
/// for one killed by SIGPIPE (128 + 13), which Rust programs ignore.
const CLOSED_STDOUT: u8 = 141;

/// The exit status for an error writing standard output: quietly [`CLOSED_STDOUT`] for a
/// closed pipe, else a message and 1.
fn output_failed(e: &std::io::Error, what: &str) -> ExitCode {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return ExitCode::from(CLOSED_STDOUT);
    }
    eprintln!("{what}: {e}");
    ExitCode::FAILURE
}

/// An error of the lecture's example: the library's, or writing standard output.
enum LectureError {
    Math(frames3d::Error),
    Output(std::io::Error),
}

impl From<frames3d::Error> for LectureError {
    fn from(e: frames3d::Error) -> Self {
        Self::Math(e)
    }
}

impl From<std::io::Error> for LectureError {
    fn from(e: std::io::Error) -> Self {
        Self::Output(e)
    }
}

fn lecture(out: &mut impl Write) -> Result<(), LectureError> {
    let p0 = Vec3::new(4.0, 5.0, 6.0);
    let axis = Vec3::new(1.0, 2.0, 3.0);
    let c = Transform::translation(p0)
        * Transform::try_from_axis_angle(axis, 45f32.to_radians())?
        * Transform::translation(-p0);
    writeln!(out, "C = T(4,5,6) R(45°, (1,2,3)) T(-4,-5,-6), f32:\n{c:.6}\n")?;

    let p0d = DVec3::new(4.0, 5.0, 6.0);
    let axisd = DVec3::new(1.0, 2.0, 3.0);
    let cd = DTransform::translation(p0d)
        * DTransform::try_from_axis_angle(axisd, 45f64.to_radians())?
        * DTransform::translation(-p0d);
    writeln!(out, "the same in f64:\n{cd:.15}\n")?;

    let align = AxisAlignment::try_new(axisd)?;
    let r_lecture = align.rotation(45f64.to_radians());
    let r_quat = frames3d::DQuat::try_from_axis_angle(axisd, 45f64.to_radians())?.to_mat4();
    let diff = |a: frames3d::DMat4, b: frames3d::DMat4| {
        a.to_cols_array().iter().zip(b.to_cols_array()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
    };
    let r = DTransform::try_from_axis_angle(axisd, 45f64.to_radians())?.matrix();
    writeln!(out, "the three routes to R agree (largest difference from Rodrigues):")?;
    writeln!(
        out,
        "  lecture's alignment product Rx(-θx) Ry(-θy) Rz(θ) Ry(θy) Rx(θx): {:.1e}",
        diff(r_lecture, r)
    )?;
    writeln!(
        out,
        "  unit quaternion (cos θ/2, sin θ/2 u):                            {:.1e}",
        diff(r_quat, r)
    )?;

    let fixed = cd * DPoint3::new(4.0, 5.0, 6.0);
    let on_axis = cd * DPoint3::new(5.0, 7.0, 9.0);
    writeln!(out, "\nC (4,5,6) = {fixed:.12}   (the fixed point stays)")?;
    writeln!(out, "C (5,7,9) = {on_axis:.12}   (so does every point of the axis)")?;
    Ok(())
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version land here too; so does a closed stdout while printing them.
            return match e.print() {
                Err(io) => output_failed(&io, "frames"),
                Ok(()) => ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2)),
            };
        }
    };
    match cli.command.unwrap_or(Cmd::Lecture) {
        Cmd::Lecture => {
            let mut out = std::io::stdout().lock();
            match lecture(&mut out).and_then(|()| out.flush().map_err(LectureError::Output)) {
                Ok(()) => ExitCode::SUCCESS,
                Err(LectureError::Output(e)) => output_failed(&e, "frames"),
                Err(LectureError::Math(e)) => {
                    eprintln!("frames: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Cmd::Graph(args) => {
            let mut out = std::io::stdout().lock();
            match graph_cmd::run(&args, &mut out)
                .and_then(|()| out.flush().map_err(graph_cmd::Failure::Output))
            {
                Ok(()) => ExitCode::SUCCESS,
                Err(graph_cmd::Failure::Output(e)) => output_failed(&e, "frames graph"),
                Err(graph_cmd::Failure::Graph(e)) => {
                    eprintln!("frames graph: {e}");
                    ExitCode::FAILURE
                }
                Err(graph_cmd::Failure::File(path, e)) => {
                    eprintln!("frames graph: {}: {e}", path.display());
                    ExitCode::FAILURE
                }
                Err(graph_cmd::Failure::Usage(m)) => {
                    eprintln!("frames graph: {m}");
                    ExitCode::from(2)
                }
            }
        }
        Cmd::Gl => {
            let stdin = std::io::stdin().lock();
            let stdout = std::io::stdout().lock();
            match frames3d_gl::script::replay(stdin, stdout) {
                Ok(Ok(())) => ExitCode::SUCCESS,
                Ok(Err(e)) => output_failed(&e, "frames gl"),
                Err(e) => {
                    eprintln!("frames gl: {e}");
                    ExitCode::from(2)
                }
            }
        }
    }
}
