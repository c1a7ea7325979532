//! The forest behind a [`FrameGraph`](crate::FrameGraph): frames by index in flat arrays (the
//! parent and depth a lookup walks are 8 bytes a frame, side by side, so a path through a large
//! graph stays in cache), the edges beside them, and the lookup through the lowest common
//! ancestor.

use std::sync::{PoisonError, RwLock, RwLockReadGuard, RwLockWriteGuard};

use frames3d::{DAffine3, DMat3, DTransform, DVec3};

use crate::GraphError;
use crate::history::{History, TimeError};
use crate::name_table::NameTable;
use crate::names::closest;
use crate::prefetch::prefetch;
use crate::rigid::{Pose, STATIC_TOLERANCE, is_rigid};

/// No parent.
const NONE: u32 = u32::MAX;

/// What the edge from a frame to its parent holds: 104 bytes (a rigid edge's 96 and the tag;
/// the rarer kinds behind a pointer), so that the edges of a path through a large graph take
/// two cache lines each.
pub(crate) enum Edge {
    /// A root, or a free slot.
    None,
    /// A static rigid transform (to rounding) as its matrix alone.
    Rigid(Packed),
    /// Any other static transform.
    General(Box<DTransform>),
    Stamped(Box<RwLock<History>>),
}

impl Edge {
    /// A static edge holding `t`.
    pub(crate) fn fixed(t: DTransform) -> Self {
        if is_rigid(&t, STATIC_TOLERANCE) {
            Self::Rigid(Packed::new(&DAffine3::from(t)))
        } else {
            Self::General(Box::new(t))
        }
    }

    /// The static transform, if the edge is static.
    pub(crate) fn fixed_transform(&self) -> Option<DTransform> {
        match self {
            // A stored edge's numbers are finite.
            Self::Rigid(a) => Pose::Rigid(a.unpack()).transform(),
            Self::General(t) => Some(**t),
            _ => None,
        }
    }
}

/// An affine map's 12 elements, columns of 3 (96 bytes, where `DAffine3` keeps 128): the edges
/// of a path through a large graph come from memory, and fewer bytes come sooner.
#[derive(Clone, Copy)]
pub(crate) struct Packed([[f64; 3]; 4]);

impl Packed {
    fn new(a: &DAffine3) -> Self {
        let m = a.matrix().to_cols_array_2d();
        Self(core::array::from_fn(|j| [m[j][0], m[j][1], m[j][2]]))
    }

    #[inline]
    fn unpack(&self) -> DAffine3 {
        let [c0, c1, c2, d] = self.0;
        DAffine3::from_mat3_translation(DMat3::from_cols_array_2d(&[c0, c1, c2]), DVec3::from_array(d))
    }
}

/// A frame's place in its tree.
#[derive(Clone, Copy)]
struct Link {
    /// [`NONE`] for a root.
    parent: u32,
    /// Edges up to the root.
    depth: u32,
}

impl Link {
    const ROOT: Self = Self { parent: NONE, depth: 0 };
}

/// The frames by index; a removed frame leaves a free slot (an empty name) for the next.
#[derive(Default)]
pub(crate) struct Tree {
    ids: NameTable,
    names: Vec<String>,
    /// Each frame's parent and depth, side by side: a step of a lookup's walk reads one.
    links: Vec<Link>,
    edge: Vec<Edge>,
    children: Vec<Vec<u32>>,
    free: Vec<u32>,
    /// How many edges are stamped: none, and a lookup needs no common time.
    stamped: usize,
}

pub(crate) fn read<T>(l: &RwLock<T>) -> RwLockReadGuard<'_, T> {
    // The graph is never left half-changed by a panic (none of its code panics), so a poisoned
    // lock still holds a whole graph.
    l.read().unwrap_or_else(PoisonError::into_inner)
}

pub(crate) fn write<T>(l: &RwLock<T>) -> RwLockWriteGuard<'_, T> {
    l.write().unwrap_or_else(PoisonError::into_inner)
}

/// Graphs with more frames than this (3.4 MB of edges, more than a core's L2 cache) have the
/// edges of a path fetched ahead of a lookup's products: 15–25 % quicker at 100,000 and
/// 1,000,000 frames here, and slower at 10,000, where the walk only costs.
const PREFETCH_FROM: usize = 1 << 15;

#[cfg(test)]
#[test]
fn an_edge_is_104_bytes() {
    assert_eq!(core::mem::size_of::<Edge>(), 104);
}

/// The index as a `usize`, for the arrays.
fn at(id: u32) -> usize {
    id as usize
}

impl Tree {
    pub(crate) fn len(&self) -> usize {
        self.ids.len()
    }

    pub(crate) fn contains(&self, name: &str) -> bool {
        self.get(name).is_some()
    }

    /// The frame of this name, or [`GraphError::UnknownFrame`] with the closest names.
    pub(crate) fn id(&self, name: &str) -> Result<u32, GraphError> {
        self.get(name).ok_or_else(|| self.unknown(name))
    }

    fn unknown(&self, name: &str) -> GraphError {
        GraphError::UnknownFrame {
            name: name.to_owned(),
            closest: closest(name, self.names.iter().map(String::as_str).filter(|n| !n.is_empty())),
        }
    }

    pub(crate) fn get(&self, name: &str) -> Option<u32> {
        self.ids.get(name, &self.names)
    }

    /// Two frames, found together ([`NameTable::get_pair`]).
    fn get_pair(&self, a: &str, b: &str) -> (Option<u32>, Option<u32>) {
        self.ids.get_pair(a, b, &self.names)
    }

    /// Two frames by name, or the first unknown one's [`GraphError::UnknownFrame`].
    fn id_pair(&self, a: &str, b: &str) -> Result<(u32, u32), GraphError> {
        match self.get_pair(a, b) {
            (Some(a), Some(b)) => Ok((a, b)),
            (None, _) => Err(self.unknown(a)),
            (_, None) => Err(self.unknown(b)),
        }
    }

    pub(crate) fn name(&self, id: u32) -> &str {
        &self.names[at(id)]
    }

    pub(crate) fn parent(&self, id: u32) -> Option<u32> {
        let p = self.links[at(id)].parent;
        (p != NONE).then_some(p)
    }

    pub(crate) fn children(&self, id: u32) -> &[u32] {
        &self.children[at(id)]
    }

    pub(crate) fn edge(&self, id: u32) -> &Edge {
        &self.edge[at(id)]
    }

    pub(crate) fn root(&self, mut id: u32) -> u32 {
        while let Some(p) = self.parent(id) {
            id = p;
        }
        id
    }

    /// The frame of this name, added as a root if it is new.
    pub(crate) fn get_or_add(&mut self, name: &str) -> u32 {
        if let Some(id) = self.get(name) {
            return id;
        }
        let id = match self.free.pop() {
            Some(id) => {
                self.names[at(id)] = name.to_owned();
                id
            }
            None => {
                self.names.push(name.to_owned());
                self.links.push(Link::ROOT);
                self.edge.push(Edge::None);
                self.children.push(Vec::new());
                // More frames than u32 indices would need 4 × 10⁹ frames of memory first.
                u32::try_from(self.names.len() - 1).unwrap_or(NONE - 1)
            }
        };
        self.ids.insert(name, id);
        id
    }

    /// Checks that `parent → child` may be added (or replaced): not the same frame, no second
    /// parent, no cycle.
    pub(crate) fn check_edge(&self, parent: &str, child: &str) -> Result<(), GraphError> {
        let cycle = || GraphError::Cycle { parent: parent.to_owned(), child: child.to_owned() };
        if parent == child {
            return Err(cycle());
        }
        let Some(c) = self.get(child) else {
            return Ok(());
        };
        let p = self.get(parent);
        match self.parent(c) {
            Some(existing) if Some(existing) == p => return Ok(()),
            Some(existing) => {
                return Err(GraphError::SecondParent {
                    child: child.to_owned(),
                    parent: self.name(existing).to_owned(),
                    requested: parent.to_owned(),
                });
            }
            None => {}
        }
        // A cycle exactly when the child is an ancestor of the parent.
        let mut a = p;
        while let Some(id) = a {
            if id == c {
                return Err(cycle());
            }
            a = self.parent(id);
        }
        Ok(())
    }

    /// Sets the edge `parent → child`, after [`check_edge`](Self::check_edge) passed.
    pub(crate) fn set_edge(&mut self, parent: &str, child: &str, edge: Edge) {
        let p = self.get_or_add(parent);
        let c = self.get_or_add(child);
        self.put_edge(c, edge);
        if self.links[at(c)].parent != p {
            self.links[at(c)].parent = p;
            self.children[at(p)].push(c);
            self.set_depths(c, self.links[at(p)].depth + 1);
        }
    }

    /// Sets the edge above `id`, keeping the count of stamped edges.
    fn put_edge(&mut self, id: u32, edge: Edge) {
        let stamped = |e: &Edge| usize::from(matches!(e, Edge::Stamped(_)));
        self.stamped = self.stamped + stamped(&edge) - stamped(&self.edge[at(id)]);
        self.edge[at(id)] = edge;
    }

    /// Sets the depth of `id` and its subtree.
    fn set_depths(&mut self, id: u32, depth: u32) {
        let mut stack = vec![(id, depth)];
        while let Some((id, depth)) = stack.pop() {
            self.links[at(id)].depth = depth;
            stack.extend(self.children[at(id)].iter().map(|&c| (c, depth + 1)));
        }
    }

    /// Detaches `child` from its parent; it becomes a root.
    pub(crate) fn detach(&mut self, child: u32) {
        if let Some(p) = self.parent(child) {
            self.children[at(p)].retain(|&c| c != child);
            self.links[at(child)].parent = NONE;
            self.put_edge(child, Edge::None);
            self.set_depths(child, 0);
        }
    }

    /// Removes a frame: its edges go, its children become roots, its slot is free.
    pub(crate) fn remove(&mut self, id: u32) {
        self.detach(id);
        for c in core::mem::take(&mut self.children[at(id)]) {
            self.links[at(c)].parent = NONE;
            self.put_edge(c, Edge::None);
            self.set_depths(c, 0);
        }
        // The table reads a long name from the frame's: remove it from the table first.
        self.ids.remove(&self.names[at(id)], &self.names);
        self.names[at(id)] = String::new();
        self.free.push(id);
    }

    /// Every live frame, each tree breadth first from its root, the roots by index.
    pub(crate) fn order(&self) -> Vec<u32> {
        let mut out = Vec::with_capacity(self.len());
        for (id, name) in self.names.iter().enumerate() {
            if !name.is_empty() && self.links[id].parent == NONE {
                let start = out.len();
                out.push(id as u32);
                let mut i = start;
                while i < out.len() {
                    out.extend_from_slice(&self.children[at(out[i])]);
                    i += 1;
                }
            }
        }
        out
    }

    /// Adds a stamp to the edge `parent → child` if that edge exists and is stamped (`None`
    /// otherwise); the edge's own lock is enough, the tree's may be shared.
    pub(crate) fn stamp_existing(
        &self,
        parent: &str,
        child: &str,
        transform: DTransform,
        time: f64,
    ) -> Option<Result<(), GraphError>> {
        let (Some(p), Some(c)) = self.get_pair(parent, child) else {
            return None;
        };
        match self.edge(c) {
            Edge::Stamped(h) if self.parent(c) == Some(p) => {
                Some(write(h).insert(time, transform).map_err(|e| self.time_error(p, c, time, e)))
            }
            _ => None,
        }
    }

    pub(crate) fn time_error(&self, parent: u32, child: u32, time: f64, e: TimeError) -> GraphError {
        let (parent, child) = (self.name(parent).to_owned(), self.name(child).to_owned());
        match e {
            TimeError::OutOfRange { earliest, latest } => {
                GraphError::TimeOutOfRange { parent, child, time, earliest, latest }
            }
            TimeError::NotRigid => GraphError::NotRigid { parent, child, time },
        }
    }

    /// Calls `visit` on each frame of the path from `source` and from `target` up to (not
    /// including) their lowest common ancestor, or fails with [`GraphError::DifferentTrees`].
    fn walk(&self, target: u32, source: u32, mut visit: impl FnMut(u32)) -> Result<(), GraphError> {
        let (mut a, mut b) = (target, source);
        while self.links[at(a)].depth > self.links[at(b)].depth {
            visit(a);
            a = self.links[at(a)].parent;
        }
        while self.links[at(b)].depth > self.links[at(a)].depth {
            visit(b);
            b = self.links[at(b)].parent;
        }
        while a != b {
            if self.links[at(a)].parent == NONE {
                return Err(self.different_trees(target, source));
            }
            visit(a);
            visit(b);
            a = self.links[at(a)].parent;
            b = self.links[at(b)].parent;
        }
        Ok(())
    }

    fn different_trees(&self, target: u32, source: u32) -> GraphError {
        GraphError::DifferentTrees {
            target: self.name(target).to_owned(),
            target_root: self.name(self.root(target)).to_owned(),
            source: self.name(source).to_owned(),
            source_root: self.name(self.root(source)).to_owned(),
        }
    }

    /// The latest time at which every stamped edge on the path has data (`None` if none is
    /// stamped); [`GraphError::NoCommonTime`] if their histories do not overlap.
    fn latest_common_time(&self, target: u32, source: u32) -> Result<Option<f64>, GraphError> {
        let mut window: Option<(f64, f64)> = None;
        self.walk(target, source, |id| {
            if let Edge::Stamped(h) = self.edge(id)
                && let Some((earliest, latest)) = read(h).range()
            {
                window = Some(match window {
                    None => (earliest, latest),
                    Some((lo, hi)) => (lo.max(earliest), hi.min(latest)),
                });
            }
        })?;
        match window {
            Some((lo, hi)) if lo > hi => Err(GraphError::NoCommonTime {
                target: self.name(target).to_owned(),
                source: self.name(source).to_owned(),
            }),
            w => Ok(w.map(|(_, hi)| hi)),
        }
    }

    /// `acc ← edge · acc` for the edge above `id` (a path upwards), in place; a stamped edge
    /// at `time`.
    // Once per edge of a path: left to itself, the compiler called it, and a lookup of 11
    // edges took 20 % longer.
    #[inline(always)]
    fn up(&self, id: u32, acc: &mut Acc, time: Option<f64>) -> Result<(), Option<GraphError>> {
        match self.edge(id) {
            Edge::Rigid(e) => acc.rigid_up(&e.unpack()),
            Edge::General(e) => acc.general_up(e),
            Edge::Stamped(h) => {
                // A stamped edge on a path with no time is given one by latest_common_time.
                let time = time.unwrap_or(f64::NAN);
                match read(h).at(time) {
                    Ok(Pose::Rigid(e)) => acc.rigid_up(&e),
                    Ok(Pose::General(e)) => acc.general_up(&e),
                    Err(e) => return Err(Some(self.time_error(self.links[at(id)].parent, id, time, e))),
                }
            }
            Edge::None => unreachable!("a frame below the common ancestor has a parent"),
        }
        Ok(())
    }

    /// The transform mapping `source` coordinates to `target` coordinates, with the stamped
    /// edges at `time` (`None`: the latest common time).
    pub(crate) fn lookup(
        &self,
        target: &str,
        source: &str,
        time: Option<f64>,
    ) -> Result<DTransform, GraphError> {
        let (t, s) = self.id_pair(target, source)?;
        let time = match time {
            Some(time) => Some(time),
            // A graph without stamped edges needs no walk for the time.
            None if self.stamped == 0 => None,
            None => self.latest_common_time(t, s)?,
        };
        // What the products will read comes from memory: ask for it all first, in one walk.
        // The edges of a path through a large graph (the walk itself reads only the small
        // array of parents and depths), and at a time the long histories of stamped edges, at
        // any size of graph.
        let edges = self.names.len() > PREFETCH_FROM;
        let histories = time.filter(|_| self.stamped > 0);
        if edges || histories.is_some() {
            let _ = self.walk(t, s, |id| {
                if edges {
                    prefetch(&self.edge[at(id)]);
                }
                if let Some(time) = histories
                    && let Edge::Stamped(h) = self.edge(id)
                {
                    read(h).prefetch(time);
                }
            });
        }
        // One order for both directions, so that lookup(b, a) is exactly lookup(a, b)'s inverse.
        let (lo, hi) = (t.min(s), t.max(s));
        match self.compose(lo, hi, time) {
            Ok(Some(r)) if t > s => Ok(r.inverse()),
            Ok(Some(r)) => Ok(r),
            Ok(None) => {
                Err(GraphError::Overflow { target: self.name(t).to_owned(), source: self.name(s).to_owned() })
            }
            Err(None) => Err(self.different_trees(t, s)),
            // Different trees come first where an edge's time is wrong too.
            Err(Some(e)) => {
                self.walk(t, s, |_| {})?;
                Err(e)
            }
        }
    }

    /// `target ← source` by composing upwards from each to their lowest common ancestor:
    /// ancestor ← source and ancestor ← target, then the one inverted into the other.
    /// `Ok(None)` where the product overflows, `Err(None)` if they are in different trees,
    /// `Err(Some(e))` for an edge's time error.
    fn compose(&self, t: u32, s: u32, time: Option<f64>) -> Result<Option<DTransform>, Option<GraphError>> {
        let (mut a, mut b) = (t, s);
        let (mut from_target, mut from_source) = (Acc::Identity, Acc::Identity);
        while self.links[at(a)].depth > self.links[at(b)].depth {
            self.up(a, &mut from_target, time)?;
            a = self.links[at(a)].parent;
        }
        while self.links[at(b)].depth > self.links[at(a)].depth {
            self.up(b, &mut from_source, time)?;
            b = self.links[at(b)].parent;
        }
        while a != b {
            if self.links[at(a)].parent == NONE {
                return Err(None);
            }
            self.up(a, &mut from_target, time)?;
            self.up(b, &mut from_source, time)?;
            a = self.links[at(a)].parent;
            b = self.links[at(b)].parent;
        }
        Ok(from_target.inverse_after(&from_source))
    }
}

/// A product of edges on the way up, composed in place: nothing yet, rigid maps (matrices
/// alone), general ones (with their inverses), or one whose numbers overflowed.
enum Acc {
    Identity,
    Rigid(DAffine3),
    General(DTransform),
    Overflowed,
}

impl Acc {
    /// `self ← e · self` for a rigid `e`.
    // Once per edge, as `up`.
    #[inline(always)]
    fn rigid_up(&mut self, e: &DAffine3) {
        match self {
            Self::Identity => *self = Self::Rigid(*e),
            Self::Rigid(a) => *a = *e * *a,
            Self::General(a) => {
                *self = Pose::Rigid(*e).transform().map_or(Self::Overflowed, |e| Self::General(e * *a))
            }
            Self::Overflowed => {}
        }
    }

    /// `self ← e · self` for a general `e`.
    #[inline]
    fn general_up(&mut self, e: &DTransform) {
        match self {
            Self::Identity => *self = Self::General(*e),
            Self::Rigid(a) => {
                *self = Pose::Rigid(*a).transform().map_or(Self::Overflowed, |a| Self::General(*e * a))
            }
            Self::General(a) => *a = *e * *a,
            Self::Overflowed => {}
        }
    }

    /// `self⁻¹ · b`; `None` where either or the result overflowed.
    fn inverse_after(&self, b: &Self) -> Option<DTransform> {
        let pose = |x: &Self| match x {
            Self::Identity => Some(None),
            Self::Rigid(a) => Some(Some(Pose::Rigid(*a))),
            Self::General(t) => Some(Some(Pose::General(*t))),
            Self::Overflowed => None,
        };
        match (pose(self)?, pose(b)?) {
            (None, None) => Some(DTransform::IDENTITY),
            (None, Some(s)) => s.transform(),
            (Some(t), None) => t.transform().map(|t| t.inverse()),
            (Some(t), Some(s)) => t.inverse_after(&s),
        }
    }
}
