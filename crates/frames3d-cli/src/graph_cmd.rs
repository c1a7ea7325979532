//! `frames graph FILE …`: a frame graph from a JSON file (the frames3d-graph schema) or a URDF
//! robot, looked up, drawn, or written as DOT or JSON.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use frames3d_graph::{FrameGraph, GraphError, Robot, draw};

/// What `frames graph` reads and does.
#[derive(Args)]
pub(crate) struct GraphArgs {
    /// A graph in the frames3d-graph JSON schema, or a URDF robot description (.urdf)
    file: PathBuf,
    /// For a URDF robot: a joint's position, NAME=VALUE (radians or metres); repeatable. The
    /// others stay at 0
    #[arg(long = "joint", value_name = "NAME=VALUE", global = true)]
    joints: Vec<String>,
    #[command(subcommand)]
    action: Action,
}

#[derive(Subcommand)]
enum Action {
    /// Print the transform that maps SOURCE coordinates to TARGET coordinates: the 4×4 matrix by
    /// rows, as the lecture writes it, and its translation and rotation quaternion
    Lookup {
        /// The frame whose coordinates the result is in
        target: String,
        /// The frame whose coordinates the result takes
        source: String,
        /// Evaluate stamped edges at this time (seconds); without it, the latest time they share
        #[arg(long)]
        time: Option<f64>,
        /// Print JSON for scripts
        #[arg(long)]
        json: bool,
    },
    /// Draw every frame of a tree as a red/green/blue axis triad with its name, and the links to
    /// the parents, as a PNG picture
    Draw {
        /// The picture to write
        #[arg(long)]
        out: PathBuf,
        /// WIDTHxHEIGHT in pixels
        #[arg(long, default_value = "800x600")]
        size: String,
        /// The viewer's direction about the root's z axis, in degrees from its x axis
        #[arg(long, default_value_t = 45.0, allow_negative_numbers = true)]
        azimuth: f64,
        /// The viewer's height above the root's xy plane, in degrees
        #[arg(long, default_value_t = 30.0, allow_negative_numbers = true)]
        elevation: f64,
        /// Draw the tree of this frame (default: the largest tree)
        #[arg(long)]
        frame: Option<String>,
        /// The length of the axes, in the root's units (default: an eighth of the frames' spread)
        #[arg(long)]
        axis_length: Option<f64>,
        /// Evaluate stamped edges at this time (seconds)
        #[arg(long)]
        time: Option<f64>,
    },
    /// Write the graph in Graphviz's DOT language (`| dot -Tpng`)
    Dot,
    /// Write the graph in the frames3d-graph JSON schema (a URDF robot at its joint positions)
    Json,
}

/// Why `frames graph` failed: the graph's error (status 1), a bad argument (status 2), or
/// writing a file or standard output.
pub(crate) enum Failure {
    Graph(GraphError),
    Usage(String),
    Output(std::io::Error),
    File(PathBuf, std::io::Error),
}

impl From<GraphError> for Failure {
    fn from(e: GraphError) -> Self {
        Self::Graph(e)
    }
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Self::Output(e)
    }
}

fn is_urdf(path: &Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
}

/// The graph the arguments name, with the joints set.
fn load(args: &GraphArgs) -> Result<FrameGraph, Failure> {
    if is_urdf(&args.file) {
        let robot = Robot::from_urdf_file(&args.file)?;
        let mut positions = Vec::with_capacity(args.joints.len());
        for j in &args.joints {
            let (name, value) = j
                .split_once('=')
                .ok_or_else(|| Failure::Usage(format!("--joint {j:?}: expected NAME=VALUE")))?;
            let value: f64 = value
                .trim()
                .parse()
                .map_err(|_| Failure::Usage(format!("--joint {j:?}: {value:?} is not a number")))?;
            positions.push((name.trim(), value));
        }
        robot.set_joint_positions(positions)?;
        return Ok(robot.into_graph());
    }
    if !args.joints.is_empty() {
        return Err(Failure::Usage("--joint applies to URDF robots (a .urdf file)".into()));
    }
    let text = std::fs::read_to_string(&args.file).map_err(|e| Failure::File(args.file.clone(), e))?;
    Ok(FrameGraph::from_json(&text)?)
}

fn size(s: &str) -> Result<(u32, u32), Failure> {
    let bad = || Failure::Usage(format!("--size {s:?}: expected WIDTHxHEIGHT, e.g. 800x600"));
    let (w, h) = s.split_once(['x', 'X', '×']).ok_or_else(bad)?;
    Ok((w.trim().parse().map_err(|_| bad())?, h.trim().parse().map_err(|_| bad())?))
}

/// Runs `frames graph`, writing to `out`.
pub(crate) fn run(args: &GraphArgs, out: &mut impl Write) -> Result<(), Failure> {
    let graph = load(args)?;
    match &args.action {
        Action::Lookup { target, source, time, json } => {
            let t = match time {
                Some(time) => graph.lookup_at(target, source, *time)?,
                None => graph.lookup(target, source)?,
            };
            if *json {
                print_json(out, target, source, *time, &t)?;
            } else {
                print_text(out, target, source, &t)?;
            }
        }
        Action::Draw { out: path, size: s, azimuth, elevation, frame, axis_length, time } => {
            let (width, height) = size(s)?;
            let options = draw::DrawOptions {
                width,
                height,
                azimuth_degrees: *azimuth,
                elevation_degrees: *elevation,
                frame: frame.clone(),
                axis_length: *axis_length,
                time: *time,
            };
            let png = draw::to_png(&graph, &options)?;
            std::fs::write(path, png).map_err(|e| Failure::File(path.clone(), e))?;
        }
        Action::Dot => out.write_all(graph.to_dot().as_bytes())?,
        Action::Json => writeln!(out, "{}", graph.to_json())?,
    }
    Ok(())
}

fn print_text(
    out: &mut impl Write,
    target: &str,
    source: &str,
    t: &frames3d::DTransform,
) -> std::io::Result<()> {
    writeln!(out, "{target} ← {source} (maps {source} coordinates to {target} coordinates):")?;
    for row in t.matrix().to_rows() {
        writeln!(out, "  [{:>15.9} {:>15.9} {:>15.9} {:>15.9} ]", row[0], row[1], row[2], row[3])?;
    }
    let d = t.matrix().translation_part();
    writeln!(out, "translation: {:.9} {:.9} {:.9}", d.x, d.y, d.z)?;
    match frames3d_graph::rigid_parts(t) {
        Some((q, _)) => writeln!(out, "quaternion (w x y z): {:.9} {:.9} {:.9} {:.9}", q.w, q.x, q.y, q.z),
        None => writeln!(out, "quaternion: none (the linear part is not a rotation)"),
    }
}

fn print_json(
    out: &mut impl Write,
    target: &str,
    source: &str,
    time: Option<f64>,
    t: &frames3d::DTransform,
) -> std::io::Result<()> {
    let d = t.matrix().translation_part();
    let quaternion = frames3d_graph::rigid_parts(t).map(|(q, _)| [q.w, q.x, q.y, q.z]);
    let value = serde_json::json!({
        "target": target,
        "source": source,
        "time": time,
        "matrix": t.matrix().to_rows(),
        "translation": [d.x, d.y, d.z],
        "quaternion_wxyz": quaternion,
    });
    writeln!(out, "{value}")
}
