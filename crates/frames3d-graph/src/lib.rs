//! A graph of named coordinate frames — the lecture's frames and the change between them, for
//! programs that have dozens of them (a world, a robot's links, cameras, sensors).
//!
//! - [`FrameGraph`]: frames by name in a forest (each frame one parent, as in ROS's tf2),
//!   static and time-stamped edges, [`lookup`](FrameGraph::lookup) and
//!   [`lookup_at`](FrameGraph::lookup_at) between any two frames of a tree, shared between
//!   threads;
//! - [`Robot`]: a URDF description's links and joints as a graph, moved by joint positions;
//! - JSON in and out ([`FrameGraph::to_json`], [`FrameGraph::from_json`], schema in
//!   [`json`]), Graphviz DOT ([`FrameGraph::to_dot`]) and, with the feature `draw`, a picture
//!   ([`draw`]).
//!
//! **The convention**, in the lecture's terms: the edge `parent → child` holds the child's frame
//! expressed in the parent's, the transform `T` with `p_parent = T p_child`; and
//! `lookup(target, source)` is the transform that maps coordinates in `source` to coordinates
//! in `target`. The transforms are [`frames3d::DTransform`]s (`f64`), which carry their exact
//! inverses, so a lookup against the direction of the edges costs no matrix inversion.
//!
//! ```
//! use frames3d::{DPoint3, DTransform, DVec3};
//! use frames3d_graph::FrameGraph;
//!
//! let g = FrameGraph::new();
//! g.set_transform("world", "table", DTransform::translation(DVec3::new(2.0, 0.0, 0.0))).unwrap();
//! g.set_transform("table", "cup", DTransform::translation(DVec3::new(0.0, 0.0, 1.0))).unwrap();
//! g.set_transform("world", "camera", DTransform::rotation_z(std::f64::consts::FRAC_PI_2)).unwrap();
//! // Where the cup is, in the camera's coordinates:
//! let cup = g.lookup("camera", "cup").unwrap() * DPoint3::ORIGIN;
//! assert!((cup - DPoint3::new(0.0, -2.0, 1.0)).length() < 1e-15);
//! ```

#![deny(missing_docs)]
#![warn(clippy::all)]

mod dot;
#[cfg(feature = "draw")]
pub mod draw;
mod error;
mod graph;
mod history;
pub mod json;
mod name_table;
mod names;
mod prefetch;
mod rigid;
mod tree;
mod urdf;

/// The package README's example, run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

pub use error::GraphError;
pub use graph::{DEFAULT_CACHE_DURATION, EdgeInfo, EdgeKind, FrameGraph};
pub use rigid::rigid_parts;
pub use urdf::{Joint, JointKind, Robot};
