//! The `frames` command.
//!
//! - `frames lecture` (the default) works the lecture's example through the library: the
//!   model-view matrix `C = T(4,5,6) R(45°, (1,2,3)) T(−4,−5,−6)`.
//! - `frames gl` replays a script of OpenGL matrix calls from standard input (see
//!   [`gl_script`]).

mod gl_script;

use std::process::ExitCode;

use frames3d::{DPoint3, DTransform, DVec3, Transform, Vec3, axis::AxisAlignment};

const USAGE: &str = "\
usage: frames [lecture | gl | --help]

  lecture   work the lecture's example: a 45° rotation about the line through the
            origin and (1, 2, 3) with the fixed point (4, 5, 6); prints C = T R T⁻¹
            in f32 and f64 and checks it three ways (the default)
  gl        replay OpenGL matrix calls read from standard input, one per line:
              mode modelview|projection|texture|matrix0..7|<GL enum>   identity
              translate x y z   rotate angle x y z   scale x y z   (f32; …d for f64)
              push   pop   mult m0..m15   load m0..m15   (column-major; multd, loadd)
              frustum l r b t n f   ortho l r b t n f   perspective fovy aspect near far
              lookat ex ey ez cx cy cz ux uy uz   print   error   depth   reset
            '#' starts a comment; a bad line is reported and exits with status 2
  --help    this text
";

fn lecture() -> Result<(), frames3d::Error> {
    let p0 = Vec3::new(4.0, 5.0, 6.0);
    let axis = Vec3::new(1.0, 2.0, 3.0);
    let c = Transform::translation(p0)
        * Transform::try_from_axis_angle(axis, 45f32.to_radians())?
        * Transform::translation(-p0);
    println!("C = T(4,5,6) R(45°, (1,2,3)) T(-4,-5,-6), f32:\n{c:.6}\n");

    let p0d = DVec3::new(4.0, 5.0, 6.0);
    let axisd = DVec3::new(1.0, 2.0, 3.0);
    let cd = DTransform::translation(p0d)
        * DTransform::try_from_axis_angle(axisd, 45f64.to_radians())?
        * DTransform::translation(-p0d);
    println!("the same in f64:\n{cd:.15}\n");

    let align = AxisAlignment::try_new(axisd)?;
    let r_lecture = align.rotation(45f64.to_radians());
    let r_quat = frames3d::DQuat::try_from_axis_angle(axisd, 45f64.to_radians())?.to_mat4();
    let diff = |a: frames3d::DMat4, b: frames3d::DMat4| {
        a.to_cols_array().iter().zip(b.to_cols_array()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
    };
    let r = DTransform::try_from_axis_angle(axisd, 45f64.to_radians())?.matrix();
    println!("the three routes to R agree (largest difference from Rodrigues):");
    println!("  lecture's alignment product Rx(-θx) Ry(-θy) Rz(θ) Ry(θy) Rx(θx): {:.1e}", diff(r_lecture, r));
    println!("  unit quaternion (cos θ/2, sin θ/2 u):                            {:.1e}", diff(r_quat, r));

    let fixed = cd * DPoint3::new(4.0, 5.0, 6.0);
    let on_axis = cd * DPoint3::new(5.0, 7.0, 9.0);
    println!("\nC (4,5,6) = {fixed:.12}   (the fixed point stays)");
    println!("C (5,7,9) = {on_axis:.12}   (so does every point of the axis)");
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        [] | ["lecture"] => match lecture() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("frames: {e}");
                ExitCode::FAILURE
            }
        },
        ["gl"] => {
            let stdin = std::io::stdin().lock();
            let stdout = std::io::stdout().lock();
            match gl_script::replay(stdin, stdout) {
                Ok(Ok(())) => ExitCode::SUCCESS,
                Ok(Err(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Ok(Err(e)) => {
                    eprintln!("frames gl: {e}");
                    ExitCode::FAILURE
                }
                Err(e) => {
                    eprintln!("frames gl: {e}");
                    ExitCode::from(2)
                }
            }
        }
        ["--help" | "-h" | "help"] => {
            print!("{USAGE}");
            ExitCode::SUCCESS
        }
        _ => {
            eprint!("frames: unknown arguments {args:?}\n{USAGE}");
            ExitCode::from(2)
        }
    }
}
