//! The page's transformation playground: a script of OpenGL matrix calls in the `frames gl`
//! language ([`frames3d_gl::script`]), run line by line on a fresh context. Each step keeps
//! the matrix it left, for the page to show as the lecture writes matrices (row by row), and
//! the GL error the call raised, if any; the whole run prints exactly what `frames gl` prints
//! for the same script, and its final model-view matrix is what the cube is drawn with.

use frames3d::Mat4;
use frames3d_gl::script::{self, Command, ParseError};
use frames3d_gl::{Context, GlError, MatrixMode};

/// One line of the script that held a command, and the state it left.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// The line's number, from 1.
    pub line: usize,
    /// The line as written.
    pub source: String,
    /// What the command printed (`print`, `error`, `depth`), else empty.
    pub printed: String,
    /// The GL error the call raised.
    pub error: Option<GlError>,
    /// The current matrix mode after the call.
    pub mode: MatrixMode,
    /// The current matrix after the call, column-major.
    pub matrix: [f32; 16],
}

impl Step {
    /// The current matrix after the step, row by row as the lecture writes matrices, four
    /// decimals, the columns aligned.
    ///
    /// ```
    /// let run = spincube::playground::run("translate 4 5 6\n");
    /// assert_eq!(
    ///     run.steps[0].matrix_rows(),
    ///     "1.0000  0.0000  0.0000  4.0000\n\
    ///      0.0000  1.0000  0.0000  5.0000\n\
    ///      0.0000  0.0000  1.0000  6.0000\n\
    ///      0.0000  0.0000  0.0000  1.0000"
    /// );
    /// ```
    pub fn matrix_rows(&self) -> String {
        rows(&self.matrix)
    }
}

/// A whole run of the playground.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Each line that held a command, in order, up to the first that did not parse.
    pub steps: Vec<Step>,
    /// Everything printed: the bytes `frames gl` writes for the same script.
    pub output: String,
    /// The first line that did not parse; the script stopped there.
    pub failure: Option<ParseError>,
    /// The model-view matrix the script left (column-major).
    pub modelview: [f32; 16],
}

impl Run {
    /// The model-view matrix to draw the cube with: `None` when a line did not parse, so
    /// that a bad script leaves the cube as it was.
    ///
    /// ```
    /// use spincube::playground::run;
    /// assert!(run("rotate 30 1 0 0\n").result().is_some());
    /// let bad = run("rotate 30 1 0 0\nrotate 30\n");
    /// assert_eq!(bad.result(), None);
    /// assert_eq!(bad.failure.unwrap().line, 2);
    /// ```
    pub fn result(&self) -> Option<[f32; 16]> {
        self.failure.is_none().then_some(self.modelview)
    }
}

/// Runs a script on a fresh context.
///
/// ```
/// let run = spincube::playground::run(spincube::playground::LECTURE);
/// assert!(run.failure.is_none());
/// assert!(run.output.starts_with("M modelview 0.72802"));
/// assert_eq!(run.steps.len(), 6);
/// ```
pub fn run(text: &str) -> Run {
    let mut ctx = Context::new();
    let mut output = String::new();
    let mut steps = Vec::new();
    let mut failure = None;
    for (line, source) in script::lines(text) {
        let command = match Command::parse(source) {
            Ok(Some(c)) => c,
            Ok(None) => continue,
            Err(reason) => {
                failure = Some(ParseError { line, reason, text: source.to_owned() });
                break;
            }
        };
        let mut printed = String::new();
        let error = command.run(&mut ctx, &mut printed);
        output.push_str(&printed);
        steps.push(Step {
            line,
            source: source.to_owned(),
            printed,
            error,
            mode: ctx.current_mode(),
            matrix: ctx.current_matrix(),
        });
    }
    Run { steps, output, failure, modelview: ctx.get_matrix(MatrixMode::ModelView) }
}

/// A column-major matrix row by row, four decimals, each column right-aligned.
fn rows(m: &[f32; 16]) -> String {
    let rows = Mat4::from_cols_array(m).to_rows();
    let cells: Vec<[String; 4]> = rows.iter().map(|r| r.map(|v| format!("{:.4}", v + 0.0))).collect();
    let width = cells.iter().flatten().map(String::len).max().unwrap_or(0);
    let lines: Vec<String> = cells
        .iter()
        .map(|r| r.iter().map(|c| format!("{c:>width$}")).collect::<Vec<_>>().join("  "))
        .collect();
    lines.join("\n")
}

/// The lecture's example: a 45° rotation about the line through the origin and (1, 2, 3),
/// keeping (4, 5, 6) fixed.
pub const LECTURE: &str = "\
# The lecture's myinit: rotate 45° about the line through the origin
# and (1, 2, 3), keeping the point (4, 5, 6) fixed: C = T(4,5,6) R(45, 1,2,3) T(-4,-5,-6)
mode modelview
identity
translate 4 5 6
rotate 45 1 2 3
translate -4 -5 -6
print
";

/// The lecture's `display` at the angles `theta`: `Rx(θ0) Ry(θ1) Rz(θ2)`, the matrix the
/// spinning cube is drawn with.
///
/// ```
/// let script = spincube::playground::display_script([30.0, 45.0, 60.0]);
/// assert!(script.contains("rotate 45 0 1 0\n"));
/// ```
pub fn display_script(theta: [f32; 3]) -> String {
    let [a, b, c] = theta;
    format!(
        "# The lecture's display: the cube's model-view at its angles, Rx Ry Rz\n\
         mode modelview\nidentity\nrotate {a} 1 0 0\nrotate {b} 0 1 0\nrotate {c} 0 0 1\nprint\n"
    )
}

/// The lecture's construction of the same rotation as [`LECTURE`], by its five factors
/// `Rx(−θx) Ry(−θy) Rz(45°) Ry(θy) Rx(θx)` between the two translations: the alignments take
/// the axis (1, 2, 3) onto z (with `Ry`'s signs corrected, docs/lecture-notes.md), `Rz` turns,
/// and the inverses turn back. It agrees with `glRotatef(45, 1, 2, 3)` to rounding.
///
/// ```
/// let five = spincube::playground::run(&spincube::playground::alignment_script());
/// let one = spincube::playground::run(spincube::playground::LECTURE);
/// for (a, b) in five.modelview.iter().zip(one.modelview) {
///     assert!((a - b).abs() < 1e-5);
/// }
/// ```
pub fn alignment_script() -> String {
    let u = frames3d::DVec3::new(1.0, 2.0, 3.0).normalize_or_zero();
    let d = u.y.hypot(u.z);
    // cos θx = αz/d, sin θx = αy/d; cos θy = d, sin θy = −αx.
    let theta_x = u.y.atan2(u.z).to_degrees() as f32;
    let theta_y = (-u.x).atan2(d).to_degrees() as f32;
    format!(
        "# The lecture's alignment product: C = T(4,5,6) Rx(-θx) Ry(-θy) Rz(45) Ry(θy) Rx(θx) T(-4,-5,-6)\n\
         # for the axis u = (1, 2, 3)/√14: θx = {theta_x}° takes u into the plane y = 0,\n\
         # θy = {theta_y}° then onto the z axis\n\
         mode modelview\nidentity\ntranslate 4 5 6\n\
         rotate {nx} 1 0 0   # Rx(-θx)\n\
         rotate {ny} 0 1 0   # Ry(-θy)\n\
         rotate 45 0 0 1   # Rz(45)\n\
         rotate {theta_y} 0 1 0   # Ry(θy)\n\
         rotate {theta_x} 1 0 0   # Rx(θx)\n\
         translate -4 -5 -6\nprint\n",
        nx = -theta_x,
        ny = -theta_y,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every step's output, joined, is what `frames gl`'s replay writes, on the presets and on
    /// scripts with GL errors and a bad line.
    #[test]
    fn the_output_is_frames_gl_s() {
        for text in [
            LECTURE.to_owned(),
            alignment_script(),
            display_script([30.0, 45.0, 60.0]),
            "pop\nprint\npush\ndepth\nmode 7\nerror\nrotate 1\nprint\n".to_owned(),
            "\u{FEFF}translate 1 2 3\r\nprint\r\n".to_owned(),
        ] {
            let ours = run(&text);
            let mut theirs = Vec::new();
            let result = script::replay(text.as_bytes(), &mut theirs);
            assert_eq!(ours.output.as_bytes(), &theirs[..], "{text}");
            assert_eq!(ours.failure, result.err(), "{text}");
        }
    }

    #[test]
    fn steps_keep_the_matrix_and_the_error() {
        let r = run("push\nmode projection\npop\n\nrotate 90 0 0 1 # about z\nbad\nidentity\n");
        assert_eq!(r.steps.iter().map(|s| s.line).collect::<Vec<_>>(), [1, 2, 3, 5]);
        assert_eq!(r.steps[2].error, Some(GlError::StackUnderflow));
        assert_eq!(r.steps[1].mode, MatrixMode::Projection);
        // cos 90° in f32 is −4.4e-8, shown as such.
        assert_eq!(r.steps[3].matrix_rows().lines().next(), Some("-0.0000  -1.0000   0.0000   0.0000"));
        let failure = r.failure.as_ref().unwrap();
        assert_eq!((failure.line, failure.reason), (6, "unknown command"));
        assert_eq!(r.result(), None);
        // The model-view is what the script left on its stack, whatever the mode.
        let ok = run("translate 1 2 3\nmode projection\northo -1 1 -1 1 -1 1\n");
        assert_eq!(ok.result().unwrap()[12..15], [1.0, 2.0, 3.0]);
    }

    #[test]
    fn the_display_preset_is_the_cubes_matrix() {
        let theta = [30.0, 45.0, 60.0];
        let mut ctx = Context::new();
        crate::cube::display(&mut ctx, theta);
        assert_eq!(run(&display_script(theta)).result(), Some(crate::cube::matrices(&ctx).1));
    }

    #[test]
    fn rows_align_and_show_no_negative_zero() {
        let mut m = Mat4::IDENTITY.to_cols_array();
        m[4] = -0.0;
        m[12] = -12.5;
        let expected = [
            "  1.0000    0.0000    0.0000  -12.5000",
            "  0.0000    1.0000    0.0000    0.0000",
            "  0.0000    0.0000    1.0000    0.0000",
            "  0.0000    0.0000    0.0000    1.0000",
        ];
        assert_eq!(rows(&m), expected.join("\n"));
    }
}
