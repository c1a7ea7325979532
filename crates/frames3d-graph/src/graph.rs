//! The frame graph: named frames in a forest, each edge a static or a time-stamped transform,
//! and lookups between any two frames through their lowest common ancestor.

use std::sync::RwLock;

use frames3d::DTransform;

use crate::GraphError;
use crate::history::History;
use crate::tree::{Edge, Tree, read, write};

/// tf2's default: how many seconds of stamped transforms each edge keeps.
pub const DEFAULT_CACHE_DURATION: f64 = 10.0;

/// Named coordinate frames, each with at most one parent, joined by transforms; lookups of the
/// transform between any two frames of a tree, now or at a time.
///
/// **The convention.** An edge `parent → child` holds the transform `T` that maps coordinates
/// in the child's frame to coordinates in the parent's: in the lecture's terms, the child's
/// frame expressed in the parent's (its columns are the child's axes and origin in parent
/// coordinates), so a point `p` of the child is `T p` in the parent. `lookup(target, source)`
/// returns the transform that maps coordinates in `source` to coordinates in `target` (tf2's
/// `lookupTransform(target, source)`), and `lookup(parent, child)` is the edge itself.
///
/// **Time.** An edge is static ([`set_transform`](Self::set_transform)) or holds a history of
/// stamped transforms ([`set_transform_at`](Self::set_transform_at), times in seconds), at
/// most [`cache_duration`](Self::cache_duration) behind its newest stamp. [`lookup_at`](Self::lookup_at)
/// evaluates each stamped edge at the time asked for, interpolating between the two stamps
/// around it (translation linearly, rotation by slerp; both must be rigid) and never
/// extrapolating; [`lookup`](Self::lookup) takes the latest time at which every stamped edge on
/// the path has data, as tf2 does for time 0.
///
/// **Threads.** Every method takes `&self`: share the graph as an `Arc<FrameGraph>`. Readers
/// never block one another; a new stamp on an existing stamped edge blocks only the readers of
/// that edge, for the time of the insertion; a change of the graph's shape (a new frame or
/// edge, a static transform, a removal) waits for the readers in progress and blocks the
/// others while it lasts.
///
/// ```
/// use frames3d::{DPoint3, DTransform, DVec3};
/// use frames3d_graph::FrameGraph;
///
/// let g = FrameGraph::new();
/// // The robot's base stands at (1, 0, 0) in the world; the camera 0.5 above the base.
/// g.set_transform("world", "base", DTransform::translation(DVec3::new(1.0, 0.0, 0.0))).unwrap();
/// g.set_transform("base", "camera", DTransform::translation(DVec3::new(0.0, 0.0, 0.5))).unwrap();
/// // The camera's origin, in world coordinates:
/// let t = g.lookup("world", "camera").unwrap();
/// assert_eq!(t * DPoint3::ORIGIN, DPoint3::new(1.0, 0.0, 0.5));
/// // and the world's origin in camera coordinates, through the exact inverse:
/// assert_eq!(g.lookup("camera", "world").unwrap() * DPoint3::ORIGIN, DPoint3::new(-1.0, 0.0, -0.5));
/// ```
pub struct FrameGraph {
    tree: RwLock<Tree>,
    cache_duration: f64,
}

/// An edge as [`FrameGraph::edges`] lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeInfo {
    /// The parent frame.
    pub parent: String,
    /// The child frame.
    pub child: String,
    /// Static, or the stamps kept.
    pub kind: EdgeKind,
}

/// Whether an edge is static or stamped.
#[derive(Clone, Debug, PartialEq)]
// A listing holds one per edge; boxing the static transform would cost an allocation each.
#[allow(clippy::large_enum_variant)]
pub enum EdgeKind {
    /// One transform for all times.
    Static(DTransform),
    /// Stamped transforms, oldest first: `(time, transform)`.
    Stamped(Vec<(f64, DTransform)>),
}

fn check_transform(t: &DTransform) -> Result<(), GraphError> {
    if t.is_finite() { Ok(()) } else { Err(GraphError::NonFinite { what: "a transform" }) }
}

fn check_time(time: f64) -> Result<(), GraphError> {
    if time.is_finite() { Ok(()) } else { Err(GraphError::NonFinite { what: "a time" }) }
}

fn check_name(name: &str) -> Result<(), GraphError> {
    if name.is_empty() { Err(GraphError::EmptyName) } else { Ok(()) }
}

impl Default for FrameGraph {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for FrameGraph {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("FrameGraph")
            .field("frames", &self.len())
            .field("cache_duration", &self.cache_duration)
            .finish()
    }
}

impl FrameGraph {
    /// An empty graph whose stamped edges keep [`DEFAULT_CACHE_DURATION`] seconds.
    ///
    /// ```
    /// assert!(frames3d_graph::FrameGraph::new().is_empty());
    /// ```
    #[must_use]
    pub fn new() -> Self {
        Self { tree: RwLock::new(Tree::default()), cache_duration: DEFAULT_CACHE_DURATION }
    }

    /// An empty graph whose stamped edges keep `seconds` (finite and positive, else
    /// [`GraphError::NonFinite`]).
    ///
    /// ```
    /// use frames3d_graph::FrameGraph;
    /// assert_eq!(FrameGraph::with_cache_duration(2.5).unwrap().cache_duration(), 2.5);
    /// assert!(FrameGraph::with_cache_duration(0.0).is_err());
    /// ```
    pub fn with_cache_duration(seconds: f64) -> Result<Self, GraphError> {
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(GraphError::NonFinite { what: "a cache duration (positive)" });
        }
        Ok(Self { tree: RwLock::new(Tree::default()), cache_duration: seconds })
    }

    /// How many seconds of stamps each edge keeps behind its newest.
    ///
    /// ```
    /// assert_eq!(frames3d_graph::FrameGraph::new().cache_duration(), 10.0);
    /// ```
    #[must_use]
    pub fn cache_duration(&self) -> f64 {
        self.cache_duration
    }

    /// Adds a frame with no parent (a root); true if it is new, false if it was there.
    ///
    /// ```
    /// let g = frames3d_graph::FrameGraph::new();
    /// assert_eq!(g.add_frame("world"), Ok(true));
    /// assert_eq!(g.add_frame("world"), Ok(false));
    /// ```
    pub fn add_frame(&self, name: &str) -> Result<bool, GraphError> {
        check_name(name)?;
        let mut tree = write(&self.tree);
        let new = !tree.contains(name);
        tree.get_or_add(name);
        Ok(new)
    }

    /// Sets the static transform of the edge `parent → child` (mapping child coordinates to
    /// parent coordinates), adding the frames and the edge where they are new and replacing
    /// the edge's transform or history where it exists.
    ///
    /// Errors, with the graph unchanged: [`GraphError::SecondParent`] when the child has
    /// another parent, [`GraphError::Cycle`] when the parent is the child or one of its
    /// descendants, [`GraphError::NonFinite`], [`GraphError::EmptyName`].
    ///
    /// ```
    /// use frames3d::{DTransform, DVec3};
    /// use frames3d_graph::{FrameGraph, GraphError};
    /// let g = FrameGraph::new();
    /// let t = DTransform::translation(DVec3::new(0.0, 0.0, 1.0));
    /// g.set_transform("a", "b", t).unwrap();
    /// assert!(matches!(g.set_transform("b", "a", t), Err(GraphError::Cycle { .. })));
    /// assert!(matches!(g.set_transform("c", "b", t), Err(GraphError::SecondParent { .. })));
    /// assert!(!g.contains("c"));
    /// ```
    pub fn set_transform(&self, parent: &str, child: &str, transform: DTransform) -> Result<(), GraphError> {
        check_name(parent)?;
        check_name(child)?;
        check_transform(&transform)?;
        let mut tree = write(&self.tree);
        tree.check_edge(parent, child)?;
        tree.set_edge(parent, child, Edge::fixed(transform));
        Ok(())
    }

    /// Adds the transform of `parent → child` at `time` (seconds) to the edge's history,
    /// adding the frames and the edge where they are new; a static edge becomes stamped. A
    /// stamp at the same time is replaced; stamps more than
    /// [`cache_duration`](Self::cache_duration) older than the newest are dropped. A rigid
    /// transform (within 10⁻⁶ of a rotation and a translation) is kept as a unit quaternion
    /// and a translation, as tf2 keeps it, so a lookup at its time gives it back rebuilt from
    /// those (within a few ulps); any other transform is kept as it is.
    ///
    /// Errors, with the graph unchanged: those of [`set_transform`](Self::set_transform),
    /// [`GraphError::NonFinite`] for the time, and [`GraphError::TimeOutOfRange`] for a time
    /// older than the window kept.
    ///
    /// ```
    /// use frames3d::{DPoint3, DTransform, DVec3};
    /// use frames3d_graph::FrameGraph;
    /// let g = FrameGraph::new();
    /// for (t, x) in [(0.0, 0.0), (1.0, 2.0)] {
    ///     g.set_transform_at("world", "robot", DTransform::translation(DVec3::new(x, 0.0, 0.0)), t).unwrap();
    /// }
    /// let halfway = g.lookup_at("world", "robot", 0.25).unwrap();
    /// assert_eq!(halfway * DPoint3::ORIGIN, DPoint3::new(0.5, 0.0, 0.0));
    /// ```
    pub fn set_transform_at(
        &self,
        parent: &str,
        child: &str,
        transform: DTransform,
        time: f64,
    ) -> Result<(), GraphError> {
        check_name(parent)?;
        check_name(child)?;
        check_transform(&transform)?;
        check_time(time)?;
        // The frequent case, a new stamp on a stamped edge: the shape stays, readers go on.
        if let Some(done) = read(&self.tree).stamp_existing(parent, child, transform, time) {
            return done;
        }
        let mut tree = write(&self.tree);
        tree.check_edge(parent, child)?;
        // Again under the write lock: another writer may have made the edge stamped meanwhile.
        if let Some(done) = tree.stamp_existing(parent, child, transform, time) {
            return done;
        }
        let mut h = History::new(self.cache_duration);
        // An empty history takes any time.
        let _ = h.insert(time, transform);
        tree.set_edge(parent, child, Edge::Stamped(Box::new(RwLock::new(h))));
        Ok(())
    }

    /// The transform mapping coordinates in `source` to coordinates in `target`, composed
    /// along the path through their lowest common ancestor, with no matrix inversion: the
    /// target's half is inverted by transposition where its edges are rigid, else through the
    /// inverses the edges carry. Stamped edges are taken at the latest time they all have data.
    /// `lookup(b, a)` is exactly `lookup(a, b).inverse()`.
    ///
    /// Errors: [`GraphError::UnknownFrame`] (with the closest names),
    /// [`GraphError::DifferentTrees`], [`GraphError::NoCommonTime`], [`GraphError::Overflow`]
    /// (an answer beyond the largest float).
    ///
    /// ```
    /// use frames3d::{DPoint3, DTransform, DVec3};
    /// use frames3d_graph::FrameGraph;
    /// let g = FrameGraph::new();
    /// g.set_transform("world", "left", DTransform::translation(DVec3::new(-1.0, 0.0, 0.0))).unwrap();
    /// g.set_transform("world", "right", DTransform::translation(DVec3::new(1.0, 0.0, 0.0))).unwrap();
    /// // The right frame's origin seen from the left frame:
    /// assert_eq!(g.lookup("left", "right").unwrap() * DPoint3::ORIGIN, DPoint3::new(2.0, 0.0, 0.0));
    /// assert_eq!(g.lookup("left", "left").unwrap(), DTransform::IDENTITY);
    /// ```
    pub fn lookup(&self, target: &str, source: &str) -> Result<DTransform, GraphError> {
        read(&self.tree).lookup(target, source, None)
    }

    /// [`lookup`](Self::lookup) with every stamped edge at `time` (seconds): a stamp's own
    /// transform at its time, else the rigid interpolation of the two stamps around it; static
    /// edges hold at every time.
    ///
    /// Errors: those of `lookup`, [`GraphError::TimeOutOfRange`] (how far before or after an
    /// edge's history), [`GraphError::NotRigid`], [`GraphError::NonFinite`].
    ///
    /// ```
    /// use frames3d::{DTransform, DVec3};
    /// use frames3d_graph::{FrameGraph, GraphError};
    /// let g = FrameGraph::new();
    /// g.set_transform_at("map", "odom", DTransform::IDENTITY, 5.0).unwrap();
    /// g.set_transform_at("map", "odom", DTransform::IDENTITY, 6.0).unwrap();
    /// let e = g.lookup_at("map", "odom", 7.5).unwrap_err();
    /// assert!(matches!(e, GraphError::TimeOutOfRange { .. }));
    /// assert!(e.to_string().contains("1.5 s after the latest"));
    /// ```
    pub fn lookup_at(&self, target: &str, source: &str, time: f64) -> Result<DTransform, GraphError> {
        check_time(time)?;
        read(&self.tree).lookup(target, source, Some(time))
    }

    /// [`lookup`](Self::lookup) as a transform between typed spaces, where the frames' spaces
    /// are known at compile time (see `frames3d::typed`).
    ///
    /// ```
    /// use frames3d::{DTransform, DVec3, typed};
    /// use frames3d_graph::FrameGraph;
    /// struct World;
    /// struct Camera;
    /// let g = FrameGraph::new();
    /// g.set_transform("world", "camera", DTransform::translation(DVec3::new(0.0, 1.0, 0.0))).unwrap();
    /// let t: typed::DTransform<Camera, World> = g.lookup_typed("world", "camera").unwrap();
    /// let p = t * typed::DPoint3::<Camera>::ORIGIN;
    /// assert_eq!(p, typed::DPoint3::<World>::new(0.0, 1.0, 0.0));
    /// ```
    pub fn lookup_typed<Source, Target>(
        &self,
        target: &str,
        source: &str,
    ) -> Result<frames3d::typed::DTransform<Source, Target>, GraphError> {
        Ok(self.lookup(target, source)?.with_spaces())
    }

    /// [`lookup_at`](Self::lookup_at) between typed spaces.
    ///
    /// ```
    /// use frames3d::{DTransform, DVec3, typed};
    /// use frames3d_graph::FrameGraph;
    /// struct A;
    /// struct B;
    /// let g = FrameGraph::new();
    /// g.set_transform_at("a", "b", DTransform::translation(DVec3::X), 1.0).unwrap();
    /// let t: typed::DTransform<B, A> = g.lookup_typed_at("a", "b", 1.0).unwrap();
    /// assert_eq!(t * typed::DPoint3::<B>::ORIGIN, typed::DPoint3::<A>::new(1.0, 0.0, 0.0));
    /// ```
    pub fn lookup_typed_at<Source, Target>(
        &self,
        target: &str,
        source: &str,
        time: f64,
    ) -> Result<frames3d::typed::DTransform<Source, Target>, GraphError> {
        Ok(self.lookup_at(target, source, time)?.with_spaces())
    }

    /// True if [`lookup`](Self::lookup) would answer.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// g.add_frame("c").unwrap();
    /// assert!(g.can_lookup("b", "a") && !g.can_lookup("a", "c") && !g.can_lookup("a", "x"));
    /// ```
    #[must_use]
    pub fn can_lookup(&self, target: &str, source: &str) -> bool {
        self.lookup(target, source).is_ok()
    }

    /// True if [`lookup_at`](Self::lookup_at) would answer at `time`.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform_at("a", "b", DTransform::IDENTITY, 1.0).unwrap();
    /// assert!(g.can_lookup_at("a", "b", 1.0) && !g.can_lookup_at("a", "b", 2.0));
    /// ```
    #[must_use]
    pub fn can_lookup_at(&self, target: &str, source: &str, time: f64) -> bool {
        self.lookup_at(target, source, time).is_ok()
    }

    /// Removes the edge `parent → child`; the child (with its subtree) becomes a root.
    /// [`GraphError::NoEdge`] if there is no such edge, [`GraphError::UnknownFrame`].
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// g.remove_edge("a", "b").unwrap();
    /// assert!(!g.can_lookup("a", "b") && g.contains("b"));
    /// assert!(g.remove_edge("a", "b").is_err());
    /// ```
    pub fn remove_edge(&self, parent: &str, child: &str) -> Result<(), GraphError> {
        let mut tree = write(&self.tree);
        let (p, c) = (tree.id(parent)?, tree.id(child)?);
        if tree.parent(c) != Some(p) {
            return Err(GraphError::NoEdge { parent: parent.to_owned(), child: child.to_owned() });
        }
        tree.detach(c);
        Ok(())
    }

    /// Removes a frame with its edges: the edge to its parent and those to its children, which
    /// become roots. [`GraphError::UnknownFrame`] if there is none.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// g.set_transform("b", "c", DTransform::IDENTITY).unwrap();
    /// g.remove_frame("b").unwrap();
    /// assert_eq!(g.frames(), ["a", "c"]);
    /// assert_eq!(g.parent("c"), Ok(None));
    /// ```
    pub fn remove_frame(&self, name: &str) -> Result<(), GraphError> {
        let mut tree = write(&self.tree);
        let id = tree.id(name)?;
        tree.remove(id);
        Ok(())
    }

    /// True if a frame has this name.
    ///
    /// ```
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.add_frame("world").unwrap();
    /// assert!(g.contains("world") && !g.contains("map"));
    /// ```
    #[must_use]
    pub fn contains(&self, name: &str) -> bool {
        read(&self.tree).contains(name)
    }

    /// The number of frames.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// assert_eq!(g.len(), 2);
    /// ```
    #[must_use]
    pub fn len(&self) -> usize {
        read(&self.tree).len()
    }

    /// True if there are no frames.
    ///
    /// ```
    /// assert!(frames3d_graph::FrameGraph::new().is_empty());
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The frames' names, parents before their children (each tree from its root, breadth
    /// first), the roots by their index (the order they were added, a removed frame's slot
    /// going to the next new one).
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("b", "c", DTransform::IDENTITY).unwrap();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// assert_eq!(g.frames(), ["a", "b", "c"]);
    /// ```
    #[must_use]
    pub fn frames(&self) -> Vec<String> {
        let tree = read(&self.tree);
        tree.order().into_iter().map(|id| tree.name(id).to_owned()).collect()
    }

    /// Every edge, parents before children as in [`frames`](Self::frames), with its transform
    /// or its stamps.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// use frames3d_graph::{EdgeKind, FrameGraph};
    /// let g = FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// let e = &g.edges()[0];
    /// assert_eq!((e.parent.as_str(), e.child.as_str()), ("a", "b"));
    /// assert_eq!(e.kind, EdgeKind::Static(DTransform::IDENTITY));
    /// ```
    #[must_use]
    pub fn edges(&self) -> Vec<EdgeInfo> {
        let tree = read(&self.tree);
        tree.order()
            .into_iter()
            .filter_map(|c| {
                let p = tree.parent(c)?;
                let kind = match tree.edge(c) {
                    Edge::Stamped(h) => EdgeKind::Stamped(read(h).stamps().collect()),
                    e => EdgeKind::Static(e.fixed_transform()?),
                };
                Some(EdgeInfo { parent: tree.name(p).to_owned(), child: tree.name(c).to_owned(), kind })
            })
            .collect()
    }

    /// The parent of a frame (`None` for a root), or [`GraphError::UnknownFrame`].
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// assert_eq!(g.parent("b"), Ok(Some("a".to_owned())));
    /// assert_eq!(g.parent("a"), Ok(None));
    /// ```
    pub fn parent(&self, name: &str) -> Result<Option<String>, GraphError> {
        let tree = read(&self.tree);
        let id = tree.id(name)?;
        Ok(tree.parent(id).map(|p| tree.name(p).to_owned()))
    }

    /// The children of a frame, in the order their edges were added.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// g.set_transform("a", "c", DTransform::IDENTITY).unwrap();
    /// assert_eq!(g.children("a").unwrap(), ["b", "c"]);
    /// ```
    pub fn children(&self, name: &str) -> Result<Vec<String>, GraphError> {
        let tree = read(&self.tree);
        let id = tree.id(name)?;
        Ok(tree.children(id).iter().map(|&c| tree.name(c).to_owned()).collect())
    }

    /// The root of the tree a frame is in.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("a", "b", DTransform::IDENTITY).unwrap();
    /// g.set_transform("b", "c", DTransform::IDENTITY).unwrap();
    /// assert_eq!(g.root("c").unwrap(), "a");
    /// ```
    pub fn root(&self, name: &str) -> Result<String, GraphError> {
        let tree = read(&self.tree);
        let id = tree.id(name)?;
        Ok(tree.name(tree.root(id)).to_owned())
    }
}
