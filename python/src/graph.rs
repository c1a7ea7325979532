//! `frames3d.FrameGraph`: the crate frames3d-graph with pytransform3d's `TransformManager`
//! names (`add_transform(from_frame, to_frame, A2B)`, `get_transform`, …) beside tf2's
//! (`set_transform(parent, child, T)`, `lookup(target, source)`, the stamped versions).
//!
//! The graph underneath is a forest (each frame one parent). `add_transform` orients each
//! new edge itself: `A2B` makes `to_frame` the parent of `from_frame`, or, when `from_frame`
//! has a parent already, the inverse makes `from_frame` the parent of `to_frame`, re-rooting
//! `to_frame`'s tree at it if it must. An edge that would close a cycle is accepted when it
//! agrees with the path the graph already has (pytransform3d's `check_consistency` would
//! pass), and refused otherwise, with the graph unchanged.

use frames3d::DTransform;
use frames3d_graph::{EdgeKind, FrameGraph as Graph, GraphError as RustGraphError};
use pyo3::create_exception;
use pyo3::exceptions::PyKeyError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use crate::arrays::to_numpy;
use crate::errors::{self, Error};

create_exception!(
    frames3d,
    UnknownFrameError,
    PyKeyError,
    "No frame has this name (a KeyError, as pytransform3d raises); the message lists the closest names."
);
create_exception!(
    frames3d,
    NotConnectedError,
    PyKeyError,
    "The two frames are in different trees: no chain of transforms joins them (a KeyError, as pytransform3d raises)."
);
create_exception!(
    frames3d,
    GraphError,
    Error,
    "A frame graph refused an operation: a cycle, a second parent, a time outside the history, an inconsistent redundant transform."
);

/// Registers the graph's exception classes.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("UnknownFrameError", py.get_type::<UnknownFrameError>())?;
    m.add("NotConnectedError", py.get_type::<NotConnectedError>())?;
    m.add("GraphError", py.get_type::<GraphError>())?;
    m.add_class::<FrameGraph>()?;
    Ok(())
}

fn graph_error(e: RustGraphError) -> PyErr {
    match e {
        // With the words of pytransform3d's messages, which its users' tests match.
        RustGraphError::UnknownFrame { ref name, .. } => {
            UnknownFrameError::new_err(format!("Unknown frame: {name:?} is not in the graph ({e})"))
        }
        RustGraphError::DifferentTrees { ref target, ref source, .. } => NotConnectedError::new_err(format!(
            "Cannot compute path from frame {source:?} to frame {target:?}: {e}"
        )),
        RustGraphError::NonFinite { .. } => errors::NonFiniteError::new_err(e.to_string()),
        RustGraphError::Overflow { .. } => errors::FloatOverflowError::new_err(e.to_string()),
        _ => GraphError::new_err(e.to_string()),
    }
}

/// A 4×4 matrix (rows as printed) as a transform with its exact inverse.
fn transform_of(m: &Bound<'_, PyAny>, name: &str) -> PyResult<DTransform> {
    match crate::transform::Transform::read_matrices(m.py(), m, name)? {
        Ok((t, shape)) if shape.is_empty() => Ok(t[0]),
        Ok((_, shape)) => Err(pyo3::exceptions::PyValueError::new_err(format!(
            "Expected `{name}` to have shape (4, 4), got {}",
            crate::arrays::shape_text(&[&shape[..], &[4, 4]].concat())
        ))),
        Err((_, e)) => Err(errors::library(e, name)),
    }
}

fn matrix<'py>(py: Python<'py>, t: &DTransform) -> PyResult<Bound<'py, PyAny>> {
    to_numpy(py, t.matrix().to_rows().into_iter().flatten().collect(), &[4, 4])
}

/// Whether two transforms agree as `numpy.allclose` would have them (rtol 1e-5, atol 1e-8).
fn close(a: &DTransform, b: &DTransform) -> bool {
    let (a, b) = (a.matrix().to_rows(), b.matrix().to_rows());
    a.iter().flatten().zip(b.iter().flatten()).all(|(x, y)| (x - y).abs() <= 1e-8 + 1e-5 * y.abs())
}

/// Named frames and the transforms between them, with pytransform3d's and tf2's names.
///
/// ``add_transform(A, B, A2B)`` registers the matrix that takes coordinates in frame ``A`` to
/// coordinates in frame ``B``; ``get_transform(A, C)`` composes ``A2C`` along the path
/// between them. Lookups take microseconds at any size (the path through the lowest common
/// ancestor, not a search of the graph).
///
/// >>> import numpy as np
/// >>> from frames3d import FrameGraph, Transform
/// >>> g = FrameGraph()
/// >>> _ = g.add_transform("camera", "robot", Transform.from_components([0, 0, 1]).as_matrix())
/// >>> _ = g.add_transform("robot", "world", Transform.from_components([2, 0, 0]).as_matrix())
/// >>> g.get_transform("camera", "world")[:3, 3]
/// array([2., 0., 1.])
/// >>> g.get_transform("world", "camera")[:3, 3]
/// array([-2.,  0., -1.])
#[pyclass(module = "frames3d", frozen)]
pub struct FrameGraph {
    graph: Graph,
}

impl FrameGraph {
    /// Reverses the edges from `frame` up to its root, so that `frame` becomes the root of its
    /// tree (static edges only: a stamped history cannot be inverted stamp by stamp here).
    fn reroot(&self, frame: &str) -> PyResult<()> {
        let mut path = Vec::new();
        let mut node = frame.to_owned();
        while let Some(parent) = self.graph.parent(&node).map_err(graph_error)? {
            path.push((parent.clone(), node.clone()));
            node = parent;
        }
        let edges = self.graph.edges();
        let mut reversed = Vec::with_capacity(path.len());
        for (parent, child) in &path {
            let edge = edges.iter().find(|e| e.parent == *parent && e.child == *child);
            match edge.map(|e| &e.kind) {
                Some(EdgeKind::Static(t)) => reversed.push((child.clone(), parent.clone(), t.inverse())),
                _ => {
                    return Err(GraphError::new_err(format!(
                        "the edge {parent:?} → {child:?} is time-stamped: the tree cannot be re-rooted at {frame:?}"
                    )));
                }
            }
        }
        for (parent, child) in &path {
            self.graph.remove_edge(parent, child).map_err(graph_error)?;
        }
        for (parent, child, t) in reversed {
            self.graph.set_transform(&parent, &child, t).map_err(graph_error)?;
        }
        Ok(())
    }
}

#[pymethods]
impl FrameGraph {
    /// An empty graph; stamped transforms are kept for ``cache_duration`` seconds (tf2's 10).
    ///
    /// >>> FrameGraph().nodes
    /// []
    #[new]
    #[pyo3(signature = (cache_duration = 10.0))]
    fn new(cache_duration: f64) -> PyResult<FrameGraph> {
        Ok(FrameGraph { graph: Graph::with_cache_duration(cache_duration).map_err(graph_error)? })
    }

    /// Registers ``A2B`` (a 4×4 affine matrix with an inverse), the transform from
    /// coordinates in ``from_frame`` to coordinates in ``to_frame``; returns the graph, for
    /// chaining. Replaces a transform between the same two frames.
    ///
    /// >>> import numpy as np
    /// >>> g = FrameGraph().add_transform("a", "b", np.eye(4)).add_transform("c", "b", np.eye(4))
    /// >>> sorted(g.nodes)
    /// ['a', 'b', 'c']
    #[allow(non_snake_case)]
    fn add_transform<'py>(
        slf: &Bound<'py, Self>,
        from_frame: &str,
        to_frame: &str,
        A2B: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, Self>> {
        let g = &slf.get().graph;
        let t = transform_of(A2B, "A2B")?;
        if from_frame == to_frame {
            return Err(GraphError::new_err(format!("a transform from {from_frame:?} to itself")));
        }
        let parent_of = |f: &str| if g.contains(f) { g.parent(f).map_err(graph_error) } else { Ok(None) };
        let (pf, pt) = (parent_of(from_frame)?, parent_of(to_frame)?);
        // An edge between the two already: replace its transform.
        if pf.as_deref() == Some(to_frame) {
            g.set_transform(to_frame, from_frame, t).map_err(graph_error)?;
            return Ok(slf.clone());
        }
        if pt.as_deref() == Some(from_frame) {
            g.set_transform(from_frame, to_frame, t.inverse()).map_err(graph_error)?;
            return Ok(slf.clone());
        }
        // Already joined by a path: a redundant transform, accepted if it agrees.
        if g.contains(from_frame) && g.contains(to_frame) && g.can_lookup(to_frame, from_frame) {
            let known = g.lookup(to_frame, from_frame).map_err(graph_error)?;
            return if close(&known, &t) {
                Ok(slf.clone())
            } else {
                Err(GraphError::new_err(format!(
                    "{from_frame:?} → {to_frame:?} disagrees with the path the graph has between them (it would fail check_consistency)"
                )))
            };
        }
        if pf.is_none() {
            g.set_transform(to_frame, from_frame, t).map_err(graph_error)?;
        } else {
            if pt.is_some() {
                slf.get().reroot(to_frame)?;
            }
            g.set_transform(from_frame, to_frame, t.inverse()).map_err(graph_error)?;
        }
        Ok(slf.clone())
    }

    /// The transform from coordinates in ``from_frame`` to coordinates in ``to_frame``, as a
    /// 4×4 array. An unknown frame raises ``UnknownFrameError`` and frames in different trees
    /// ``NotConnectedError`` (both ``KeyError``, as pytransform3d).
    ///
    /// >>> import numpy as np
    /// >>> g = FrameGraph().add_transform("a", "b", np.diag([2.0, 2.0, 2.0, 1.0]))
    /// >>> g.get_transform("b", "a").diagonal()
    /// array([0.5, 0.5, 0.5, 1. ])
    fn get_transform<'py>(
        &self,
        py: Python<'py>,
        from_frame: &str,
        to_frame: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let t = self.graph.lookup(to_frame, from_frame).map_err(graph_error)?;
        matrix(py, &t)
    }

    /// Removes the transform between the two frames (in whichever direction it was given);
    /// the frames stay. Nothing happens when there is none, as in pytransform3d. Returns the
    /// graph.
    ///
    /// >>> import numpy as np
    /// >>> g = FrameGraph().add_transform("a", "b", np.eye(4)).remove_transform("a", "b")
    /// >>> g.connected_components()
    /// 2
    /// >>> g.remove_transform("a", "b").remove_transform("a", "nowhere").connected_components()
    /// 2
    fn remove_transform<'py>(
        slf: &Bound<'py, Self>,
        from_frame: &str,
        to_frame: &str,
    ) -> PyResult<Bound<'py, Self>> {
        let g = &slf.get().graph;
        let removed = match g.parent(from_frame) {
            Ok(p) if p.as_deref() == Some(to_frame) => g.remove_edge(to_frame, from_frame),
            Ok(_) => g.remove_edge(from_frame, to_frame),
            Err(e) => Err(e),
        };
        match removed {
            Ok(_) | Err(RustGraphError::NoEdge { .. } | RustGraphError::UnknownFrame { .. }) => {
                Ok(slf.clone())
            }
            Err(e) => Err(graph_error(e)),
        }
    }

    /// Removes a frame and the transforms that touch it. Returns the graph.
    ///
    /// >>> import numpy as np
    /// >>> FrameGraph().add_transform("a", "b", np.eye(4)).remove_frame("a").nodes
    /// ['b']
    fn remove_frame<'py>(slf: &Bound<'py, Self>, frame: &str) -> PyResult<Bound<'py, Self>> {
        slf.get().graph.remove_frame(frame).map_err(graph_error)?;
        Ok(slf.clone())
    }

    /// Whether a frame of this name exists.
    ///
    /// >>> FrameGraph().has_frame("a")
    /// False
    fn has_frame(&self, frame: &str) -> bool {
        self.graph.contains(frame)
    }

    /// The names of the frames (each tree from its root down).
    ///
    /// >>> import numpy as np
    /// >>> FrameGraph().add_transform("a", "b", np.eye(4)).nodes
    /// ['b', 'a']
    #[getter]
    fn nodes(&self) -> Vec<String> {
        self.graph.frames()
    }

    /// The static transforms, ``{(child, parent): child2parent}`` (each edge once, in the
    /// direction the graph keeps it).
    ///
    /// >>> import numpy as np
    /// >>> list(FrameGraph().add_transform("a", "b", np.eye(4)).transforms)
    /// [('a', 'b')]
    #[getter]
    fn transforms<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for e in self.graph.edges() {
            if let EdgeKind::Static(t) = e.kind {
                d.set_item((e.child, e.parent), matrix(py, &t)?)?;
            }
        }
        Ok(d)
    }

    /// The number of separate trees (pytransform3d's connected components).
    ///
    /// >>> import numpy as np
    /// >>> FrameGraph().add_transform("a", "b", np.eye(4)).add_transform("c", "d", np.eye(4)).connected_components()
    /// 2
    fn connected_components(&self) -> PyResult<usize> {
        let mut roots = std::collections::HashSet::new();
        for f in self.graph.frames() {
            roots.insert(self.graph.root(&f).map_err(graph_error)?);
        }
        Ok(roots.len())
    }

    /// Always ``True``: a transform that disagrees with an existing path is refused when it
    /// is added, so the graph never holds two different answers.
    ///
    /// >>> FrameGraph().check_consistency()
    /// True
    fn check_consistency(&self) -> bool {
        true
    }

    /// A dict of plain lists, in pytransform3d's layout for the keys it reads
    /// (``"transforms"``: ``[((from, to), A2B as 16 numbers by rows), …]``, ``"nodes"``).
    ///
    /// >>> import numpy as np
    /// >>> d = FrameGraph().add_transform("a", "b", np.eye(4)).to_dict()
    /// >>> d["transforms"][0][0], len(d["transforms"][0][1])
    /// (('a', 'b'), 16)
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("class", "FrameGraph")?;
        let list = PyList::empty(py);
        for e in self.graph.edges() {
            if let EdgeKind::Static(t) = e.kind {
                let flat: Vec<f64> = t.matrix().to_rows().into_iter().flatten().collect();
                list.append(PyTuple::new(
                    py,
                    [PyTuple::new(py, [e.child, e.parent])?.into_any(), PyList::new(py, flat)?.into_any()],
                )?)?;
            }
        }
        d.set_item("transforms", list)?;
        d.set_item("nodes", self.graph.frames())?;
        Ok(d)
    }

    /// The graph of a dict from ``to_dict`` — this one's or pytransform3d's
    /// ``TransformManager.to_dict()``.
    ///
    /// >>> import numpy as np
    /// >>> g = FrameGraph.from_dict(FrameGraph().add_transform("a", "b", np.eye(4)).to_dict())
    /// >>> sorted(g.nodes)
    /// ['a', 'b']
    #[staticmethod]
    fn from_dict<'py>(py: Python<'py>, d: &Bound<'py, PyAny>) -> PyResult<Bound<'py, FrameGraph>> {
        let g = Bound::new(py, FrameGraph::new(10.0)?)?;
        for item in d.get_item("transforms")?.try_iter()? {
            let item = item?;
            let key = item.get_item(0)?;
            let (from, to): (String, String) = (key.get_item(0)?.extract()?, key.get_item(1)?.extract()?);
            let np = py.import("numpy")?;
            let m = np
                .getattr("asarray")?
                .call1((item.get_item(1)?, np.getattr("float64")?))?
                .call_method1("reshape", (4, 4))?;
            FrameGraph::add_transform(&g, &from, &to, &m)?;
        }
        if let Ok(nodes) = d.get_item("nodes") {
            for n in nodes.try_iter()? {
                g.get().graph.add_frame(&n?.extract::<String>()?).map_err(graph_error)?;
            }
        }
        Ok(g)
    }

    /// tf2's name: ``T`` (4×4) is the child frame in the parent's coordinates (it maps child
    /// coordinates to parent coordinates). A second parent or a cycle raises ``GraphError``.
    ///
    /// >>> import numpy as np
    /// >>> g = FrameGraph(); g.set_transform("world", "robot", np.eye(4)); g.nodes
    /// ['world', 'robot']
    fn set_transform(&self, parent: &str, child: &str, transform: &Bound<'_, PyAny>) -> PyResult<()> {
        let t = transform_of(transform, "transform")?;
        self.graph.set_transform(parent, child, t).map_err(graph_error)
    }

    /// tf2's name: a stamped transform (``time`` in seconds) into the edge's history.
    ///
    /// >>> import numpy as np
    /// >>> g = FrameGraph(); g.set_transform_at("world", "robot", np.eye(4), 1.0)
    /// >>> g.can_lookup_at("world", "robot", 1.0)
    /// True
    fn set_transform_at(
        &self,
        parent: &str,
        child: &str,
        transform: &Bound<'_, PyAny>,
        time: f64,
    ) -> PyResult<()> {
        let t = transform_of(transform, "transform")?;
        self.graph.set_transform_at(parent, child, t, time).map_err(graph_error)
    }

    /// tf2's name: the 4×4 transform from ``source`` coordinates to ``target`` coordinates
    /// (the same as ``get_transform(source, target)``).
    ///
    /// >>> import numpy as np
    /// >>> g = FrameGraph(); g.set_transform("world", "robot", np.diag([1.0, 1.0, 1.0, 1.0]))
    /// >>> g.lookup("world", "robot").shape
    /// (4, 4)
    fn lookup<'py>(&self, py: Python<'py>, target: &str, source: &str) -> PyResult<Bound<'py, PyAny>> {
        matrix(py, &self.graph.lookup(target, source).map_err(graph_error)?)
    }

    /// The lookup at ``time``, interpolating stamped rigid transforms (linear translation,
    /// slerp rotation); never extrapolates.
    ///
    /// >>> from frames3d import Transform
    /// >>> g = FrameGraph()
    /// >>> g.set_transform_at("world", "robot", Transform.from_components([0, 0, 0]).as_matrix(), 0.0)
    /// >>> g.set_transform_at("world", "robot", Transform.from_components([2, 0, 0]).as_matrix(), 1.0)
    /// >>> g.lookup_at("world", "robot", 0.25)[:3, 3]
    /// array([0.5, 0. , 0. ])
    fn lookup_at<'py>(
        &self,
        py: Python<'py>,
        target: &str,
        source: &str,
        time: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        matrix(py, &self.graph.lookup_at(target, source, time).map_err(graph_error)?)
    }

    /// Whether ``lookup(target, source)`` would answer.
    ///
    /// >>> FrameGraph().can_lookup("a", "b")
    /// False
    fn can_lookup(&self, target: &str, source: &str) -> bool {
        self.graph.can_lookup(target, source)
    }

    /// Whether ``lookup_at(target, source, time)`` would answer.
    ///
    /// >>> FrameGraph().can_lookup_at("a", "b", 0.0)
    /// False
    fn can_lookup_at(&self, target: &str, source: &str, time: f64) -> bool {
        self.graph.can_lookup_at(target, source, time)
    }

    /// The graph as the JSON of frames3d-graph (docs/frame-graph.md), which ``frames graph``
    /// reads.
    ///
    /// >>> import json, numpy as np
    /// >>> json.loads(FrameGraph().add_transform("a", "b", np.eye(4)).to_json())["format"]
    /// 'frames3d-graph'
    fn to_json(&self) -> String {
        self.graph.to_json()
    }

    /// A graph from frames3d-graph's JSON.
    ///
    /// >>> import numpy as np
    /// >>> FrameGraph.from_json(FrameGraph().add_transform("a", "b", np.eye(4)).to_json()).nodes
    /// ['b', 'a']
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<FrameGraph> {
        Ok(FrameGraph { graph: Graph::from_json(text).map_err(graph_error)? })
    }

    /// Pickles through the JSON (every frame, edge, history and the cache duration; a rigid
    /// stamp, kept as a quaternion and written as its matrix, comes back to rounding).
    ///
    /// >>> import pickle, numpy as np
    /// >>> pickle.loads(pickle.dumps(FrameGraph().add_transform("a", "b", np.eye(4)))).nodes
    /// ['b', 'a']
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let ctor = py.get_type::<FrameGraph>().getattr("from_json")?;
        let args = PyTuple::new(py, [slf.get().graph.to_json()])?;
        PyTuple::new(py, [ctor, args.into_any()])
    }

    fn __len__(&self) -> usize {
        self.graph.len()
    }

    fn __contains__(&self, frame: &str) -> bool {
        self.graph.contains(frame)
    }
}
