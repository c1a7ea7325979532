//! What can go wrong in a frame graph, each error saying which frames and by how much.

use core::fmt;

/// An error from a [`FrameGraph`](crate::FrameGraph) or a [`Robot`](crate::Robot). An
/// operation that returns one has left the graph as it was.
///
/// ```
/// use frames3d_graph::{FrameGraph, GraphError};
/// let g = FrameGraph::new();
/// g.add_frame("world").unwrap();
/// let e = g.lookup("wrold", "world").unwrap_err();
/// assert!(matches!(e, GraphError::UnknownFrame { .. }));
/// assert_eq!(e.to_string(), "unknown frame \"wrold\" (did you mean \"world\"?)");
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum GraphError {
    /// No frame has this name; `closest` lists known names within a small edit distance.
    UnknownFrame {
        /// The name asked for.
        name: String,
        /// Known names close to it, the closest first (at most three).
        closest: Vec<String>,
    },
    /// The two frames are in different trees of the forest: no chain of transforms joins them.
    DifferentTrees {
        /// The target frame and the root of its tree.
        target: String,
        /// The root of the target's tree.
        target_root: String,
        /// The source frame.
        source: String,
        /// The root of the source's tree.
        source_root: String,
    },
    /// The new edge would close a cycle: `parent` is `child` or one of its descendants.
    Cycle {
        /// The parent asked for.
        parent: String,
        /// The child asked for.
        child: String,
    },
    /// `child` already has a parent, and a frame has one parent only (remove that edge first).
    SecondParent {
        /// The frame.
        child: String,
        /// Its parent now.
        parent: String,
        /// The parent asked for.
        requested: String,
    },
    /// No edge joins `parent` to `child`.
    NoEdge {
        /// The parent named.
        parent: String,
        /// The child named.
        child: String,
    },
    /// A time outside the history of the edge `parent → child`: `by` seconds before its
    /// earliest or after its latest stamp.
    TimeOutOfRange {
        /// The edge's parent.
        parent: String,
        /// The edge's child.
        child: String,
        /// The time asked for, in seconds.
        time: f64,
        /// The earliest time kept, in seconds.
        earliest: f64,
        /// The latest time kept, in seconds.
        latest: f64,
    },
    /// The stamped edges on a path have no time in common (for a lookup of the latest
    /// transform).
    NoCommonTime {
        /// The target frame.
        target: String,
        /// The source frame.
        source: String,
    },
    /// Interpolation between two stamps of `parent → child` needs rigid transforms (a rotation
    /// and a translation); one of them is not.
    NotRigid {
        /// The edge's parent.
        parent: String,
        /// The edge's child.
        child: String,
        /// The time asked for.
        time: f64,
    },
    /// A transform, a time or a duration that is infinite or NaN, or a duration that is not
    /// positive.
    NonFinite {
        /// What it was.
        what: &'static str,
    },
    /// The transform between two frames is beyond the largest float: the product of the
    /// edges between them overflows (translations that add up past 1.8·10³⁰⁸).
    Overflow {
        /// The target frame.
        target: String,
        /// The source frame.
        source: String,
    },
    /// A frame name that is empty.
    EmptyName,
    /// A graph file that does not parse or does not follow the schema (`docs/frame-graph.md`).
    Json(String),
    /// A URDF description that does not parse, or that the graph cannot take.
    Urdf(String),
    /// A picture that cannot be drawn (its size, its options).
    Draw(String),
    /// A robot has no joint of this name; `closest` lists known names.
    UnknownJoint {
        /// The name asked for.
        name: String,
        /// Joint names close to it.
        closest: Vec<String>,
    },
}

/// A time in seconds as a message shows it: `2.5 s`, and `1e300 s` where plain digits would
/// run to hundreds (`{}` writes every digit of a large `f64`).
pub(crate) struct Seconds(pub f64);

impl fmt::Display for Seconds {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a != 0.0 && !(1e-5..1e16).contains(&a) {
            write!(f, "{:e} s", self.0)
        } else {
            write!(f, "{} s", self.0)
        }
    }
}

fn did_you_mean(f: &mut fmt::Formatter<'_>, closest: &[String]) -> fmt::Result {
    match closest {
        [] => Ok(()),
        [one] => write!(f, " (did you mean {one:?}?)"),
        many => {
            let list: Vec<String> = many.iter().map(|n| format!("{n:?}")).collect();
            write!(f, " (did you mean one of {}?)", list.join(", "))
        }
    }
}

impl fmt::Display for GraphError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownFrame { name, closest } => {
                write!(f, "unknown frame {name:?}")?;
                did_you_mean(f, closest)
            }
            Self::DifferentTrees { target, target_root, source, source_root } => write!(
                f,
                "{target:?} and {source:?} are not connected: {target:?} is in the tree of \
                 {target_root:?}, {source:?} in the tree of {source_root:?}"
            ),
            Self::Cycle { parent, child } if parent == child => {
                write!(f, "a frame cannot be its own parent ({child:?})")
            }
            Self::Cycle { parent, child } => {
                write!(
                    f,
                    "{parent:?} → {child:?} would close a cycle: {parent:?} is a descendant of {child:?}"
                )
            }
            Self::SecondParent { child, parent, requested } => write!(
                f,
                "{child:?} already has the parent {parent:?}; a frame has one parent (remove \
                 {parent:?} → {child:?} before adding {requested:?} → {child:?})"
            ),
            Self::NoEdge { parent, child } => write!(f, "no edge {parent:?} → {child:?}"),
            Self::TimeOutOfRange { parent, child, time, earliest, latest } => {
                let (gap, side, end) = if time < earliest {
                    (earliest - time, "before", "earliest")
                } else {
                    (time - latest, "after", "latest")
                };
                write!(f, "time {} is ", Seconds(*time))?;
                // Times more than the largest float apart: the gap itself has no float.
                if gap.is_finite() {
                    write!(f, "{} ", Seconds(gap))?;
                }
                write!(
                    f,
                    "{side} the {end} transform {parent:?} → {child:?} (kept: {} to {})",
                    Seconds(*earliest),
                    Seconds(*latest)
                )
            }
            Self::NoCommonTime { target, source } => {
                write!(f, "the stamped transforms between {target:?} and {source:?} have no time in common")
            }
            Self::NotRigid { parent, child, time } => write!(
                f,
                "interpolating {parent:?} → {child:?} at {} needs rigid transforms (rotation \
                 and translation); a neighbouring stamp is not rigid",
                Seconds(*time)
            ),
            Self::NonFinite { what } => write!(f, "{what} must be finite"),
            Self::Overflow { target, source } => write!(
                f,
                "the transform {target:?} ← {source:?} is beyond the largest float: the product \
                 of the edges between them overflows"
            ),
            Self::EmptyName => f.write_str("a frame name must not be empty"),
            Self::Json(m) => write!(f, "graph file: {m}"),
            Self::Urdf(m) => write!(f, "URDF: {m}"),
            Self::Draw(m) => write!(f, "picture: {m}"),
            Self::UnknownJoint { name, closest } => {
                write!(f, "unknown joint {name:?}")?;
                did_you_mean(f, closest)
            }
        }
    }
}

impl std::error::Error for GraphError {}
