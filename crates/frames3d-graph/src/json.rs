//! The graph as JSON: a documented schema (`docs/frame-graph.md`), read and written with serde.
//!
//! ```json
//! {
//!   "format": "frames3d-graph",
//!   "version": 1,
//!   "cache_duration": 10.0,
//!   "frames": ["world", "base", "camera"],
//!   "edges": [
//!     { "parent": "world", "child": "base",
//!       "matrix": [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] },
//!     { "parent": "base", "child": "camera",
//!       "stamped": [ { "time": 0.0, "matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]] } ] }
//!   ]
//! }
//! ```
//!
//! Matrices are 4×4, written by rows as the lecture writes them (the last row `0 0 0 1`), and
//! map child coordinates to parent coordinates. `frames` lists frames that have no edge (and
//! may list the others); `cache_duration` is optional.

use serde::{Deserialize, Serialize};

use frames3d::{DMat4, DTransform};

use crate::{EdgeKind, FrameGraph, GraphError};

/// The value of `"format"`.
const FORMAT: &str = "frames3d-graph";
/// The schema's version.
const VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct GraphFile {
    format: String,
    version: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cache_duration: Option<f64>,
    #[serde(default)]
    frames: Vec<String>,
    #[serde(default)]
    edges: Vec<EdgeFile>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EdgeFile {
    parent: String,
    child: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    matrix: Option<[[f64; 4]; 4]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    stamped: Option<Vec<StampFile>>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct StampFile {
    time: f64,
    matrix: [[f64; 4]; 4],
}

/// A transform from a matrix of the file, by rows, with the edge named in an error.
fn transform(rows: [[f64; 4]; 4], edge: &EdgeFile) -> Result<DTransform, GraphError> {
    DTransform::try_from_matrix(DMat4::from_rows(rows))
        .map_err(|e| GraphError::Json(format!("the matrix of {:?} → {:?}: {e}", edge.parent, edge.child)))
}

impl FrameGraph {
    /// The graph as JSON in the schema of [this module](crate::json): every frame, every edge
    /// with its matrix or its stamps, parents before children.
    ///
    /// ```
    /// use frames3d::{DTransform, DVec3};
    /// use frames3d_graph::FrameGraph;
    /// let g = FrameGraph::new();
    /// g.set_transform("world", "base", DTransform::translation(DVec3::new(1.0, 2.0, 3.0))).unwrap();
    /// let back = FrameGraph::from_json(&g.to_json()).unwrap();
    /// assert_eq!(back.lookup("world", "base"), g.lookup("world", "base"));
    /// ```
    #[must_use]
    pub fn to_json(&self) -> String {
        let edges = self
            .edges()
            .into_iter()
            .map(|e| {
                let (matrix, stamped) = match e.kind {
                    EdgeKind::Static(t) => (Some(t.matrix().to_rows()), None),
                    EdgeKind::Stamped(s) => (
                        None,
                        Some(
                            s.into_iter()
                                .map(|(time, t)| StampFile { time, matrix: t.matrix().to_rows() })
                                .collect(),
                        ),
                    ),
                };
                EdgeFile { parent: e.parent, child: e.child, matrix, stamped }
            })
            .collect();
        let file = GraphFile {
            format: FORMAT.to_owned(),
            version: VERSION,
            cache_duration: Some(self.cache_duration()),
            frames: self.frames(),
            edges,
        };
        // Plain data with string keys: serialising it cannot fail.
        serde_json::to_string_pretty(&file).unwrap_or_default()
    }

    /// A graph from JSON in the schema of [this module](crate::json). Errors:
    /// [`GraphError::Json`] for text that does not parse or follow the schema (naming the
    /// line and column, or the edge), and the errors of
    /// [`set_transform`](Self::set_transform) for edges that do not form a forest.
    ///
    /// ```
    /// use frames3d::DPoint3;
    /// use frames3d_graph::FrameGraph;
    /// let g = FrameGraph::from_json(r#"{"format": "frames3d-graph", "version": 1,
    ///     "edges": [{"parent": "world", "child": "base",
    ///                "matrix": [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}]}"#).unwrap();
    /// assert_eq!(g.lookup("world", "base").unwrap() * DPoint3::ORIGIN, DPoint3::new(1.0, 0.0, 0.0));
    /// assert!(FrameGraph::from_json(r#"{"format": "frames3d-graph", "version": 2}"#).is_err());
    /// ```
    pub fn from_json(text: &str) -> Result<Self, GraphError> {
        let file: GraphFile = serde_json::from_str(text).map_err(|e| GraphError::Json(e.to_string()))?;
        if file.format != FORMAT {
            return Err(GraphError::Json(format!("\"format\" is {:?}, not {FORMAT:?}", file.format)));
        }
        if file.version != VERSION {
            return Err(GraphError::Json(format!("version {} (this reads version {VERSION})", file.version)));
        }
        let graph = match file.cache_duration {
            Some(d) => Self::with_cache_duration(d)?,
            None => Self::new(),
        };
        for name in &file.frames {
            graph.add_frame(name)?;
        }
        for edge in &file.edges {
            match (&edge.matrix, &edge.stamped) {
                (Some(m), None) => graph.set_transform(&edge.parent, &edge.child, transform(*m, edge)?)?,
                (None, Some(stamps)) if !stamps.is_empty() => {
                    for s in stamps {
                        graph.set_transform_at(
                            &edge.parent,
                            &edge.child,
                            transform(s.matrix, edge)?,
                            s.time,
                        )?;
                    }
                }
                _ => {
                    return Err(GraphError::Json(format!(
                        "the edge {:?} → {:?} needs exactly one of \"matrix\" and a non-empty \"stamped\"",
                        edge.parent, edge.child
                    )));
                }
            }
        }
        Ok(graph)
    }
}
