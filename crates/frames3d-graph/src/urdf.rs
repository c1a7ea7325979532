//! URDF robot descriptions as frame graphs: each link a frame, each joint the edge from its
//! parent link to its child link, moved by the joint's position.

use std::collections::HashMap;

use frames3d::{DTransform, DVec3};

use crate::names::closest;
use crate::{FrameGraph, GraphError};

/// The kinds of joint the graph takes (URDF's `floating` and `planar` have more than one
/// degree of freedom and are refused, as pytransform3d refuses them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// No motion.
    Fixed,
    /// Rotation about the axis, within limits.
    Revolute,
    /// Rotation about the axis, without limits.
    Continuous,
    /// Translation along the axis.
    Prismatic,
}

/// A joint of a [`Robot`].
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name.
    pub name: String,
    /// Its kind.
    pub kind: JointKind,
    /// The parent link.
    pub parent: String,
    /// The child link.
    pub child: String,
    /// `<origin xyz rpy>`: the joint's frame in the parent link's, `T(xyz)·Rz(yaw)·Ry(pitch)·Rx(roll)`.
    pub origin: DTransform,
    /// `<axis xyz>` scaled to unit length (URDF's default `1 0 0`); zero if the file gives a zero
    /// axis, which then does not move (as in pytransform3d).
    pub axis: DVec3,
    /// `<limit lower upper>` as the file gives them (0 where it gives none, as urdfdom reads
    /// them). The graph does not clamp positions to them.
    pub limits: (f64, f64),
}

impl Joint {
    /// The edge's transform at `position` (radians or metres): `origin · motion(position)`.
    ///
    /// ```
    /// use frames3d::{DPoint3, DTransform, DVec3};
    /// use frames3d_graph::{Joint, JointKind};
    /// let j = Joint {
    ///     name: "slide".into(), kind: JointKind::Prismatic, parent: "a".into(), child: "b".into(),
    ///     origin: DTransform::translation(DVec3::new(1.0, 0.0, 0.0)), axis: DVec3::Z, limits: (0.0, 1.0),
    /// };
    /// assert_eq!(j.transform_at(0.5) * DPoint3::ORIGIN, DPoint3::new(1.0, 0.0, 0.5));
    /// ```
    #[must_use]
    pub fn transform_at(&self, position: f64) -> DTransform {
        let motion = match self.kind {
            JointKind::Fixed => DTransform::IDENTITY,
            JointKind::Revolute | JointKind::Continuous => DTransform::from_axis_angle(self.axis, position),
            JointKind::Prismatic => DTransform::translation(self.axis * position),
        };
        self.origin * motion
    }
}

/// A robot from a URDF description: its links as frames of a [`FrameGraph`], its joints as
/// the edges between them, each at position 0 until set.
///
/// ```
/// use frames3d::DPoint3;
/// use frames3d_graph::Robot;
/// let robot = Robot::from_urdf(r#"
///   <robot name="arm">
///     <link name="base"/> <link name="upper"/> <link name="hand"/>
///     <joint name="shoulder" type="revolute">
///       <parent link="base"/> <child link="upper"/>
///       <origin xyz="0 0 1"/> <axis xyz="0 0 1"/> <limit lower="-3" upper="3" effort="1" velocity="1"/>
///     </joint>
///     <joint name="wrist" type="fixed">
///       <parent link="upper"/> <child link="hand"/> <origin xyz="1 0 0"/>
///     </joint>
///   </robot>"#).unwrap();
/// robot.set_joint_position("shoulder", std::f64::consts::FRAC_PI_2).unwrap();
/// let hand = robot.graph().lookup("base", "hand").unwrap() * DPoint3::ORIGIN;
/// assert!((hand - DPoint3::new(0.0, 1.0, 1.0)).length() < 1e-15);
/// ```
#[derive(Debug)]
pub struct Robot {
    name: String,
    graph: FrameGraph,
    joints: Vec<Joint>,
    by_name: HashMap<String, usize>,
}

fn rpy(r: [f64; 3]) -> DTransform {
    DTransform::rotation_z(r[2]) * DTransform::rotation_y(r[1]) * DTransform::rotation_x(r[0])
}

fn joint_from(j: &urdf_rs::Joint) -> Result<Joint, GraphError> {
    use urdf_rs::JointType as T;
    let kind = match j.joint_type {
        T::Fixed => JointKind::Fixed,
        T::Revolute => JointKind::Revolute,
        T::Continuous => JointKind::Continuous,
        T::Prismatic => JointKind::Prismatic,
        ref other => {
            return Err(GraphError::Urdf(format!(
                "joint {:?}: the joint type {other:?} is not supported (fixed, revolute, continuous, prismatic are)",
                j.name
            )));
        }
    };
    let [x, y, z] = j.origin.xyz.0;
    let origin = DTransform::translation(DVec3::new(x, y, z)) * rpy(j.origin.rpy.0);
    let [ax, ay, az] = j.axis.xyz.0;
    let axis = DVec3::new(ax, ay, az);
    if !(origin.is_finite() && axis.is_finite()) {
        return Err(GraphError::Urdf(format!("joint {:?}: the origin and the axis must be finite", j.name)));
    }
    // Each coordinate divided by the length, as pytransform3d's `axis / norm(axis)`: the same
    // bits (the library's `normalize` multiplies by `1/length`, an ulp off at times: 0 3 4 would
    // read 0.6000000000000001). A length beyond the range, or zero, is `normalize_or_zero`'s.
    let axis = match axis.length() {
        l if l > 0.0 && l.is_finite() => axis / l,
        _ => axis.normalize_or_zero(),
    };
    Ok(Joint {
        name: j.name.clone(),
        kind,
        parent: j.parent.link.clone(),
        child: j.child.link.clone(),
        origin,
        axis,
        limits: (j.limit.lower, j.limit.upper),
    })
}

impl Robot {
    /// A robot from the text of a URDF description. Errors ([`GraphError::Urdf`] unless
    /// named): XML that does not parse or is not a URDF robot (a `<robot>` with a name and a
    /// link), a joint whose links are not
    /// defined, a `floating` or `planar` joint, a non-finite origin or axis, and the graph's
    /// [`GraphError::SecondParent`] or [`GraphError::Cycle`] when the joints do not form a
    /// tree.
    ///
    /// ```
    /// use frames3d_graph::{GraphError, Robot};
    /// let e = Robot::from_urdf(r#"<robot name="r"><link name="a"/>
    ///   <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#).unwrap_err();
    /// assert_eq!(e, GraphError::Urdf("joint \"j\": the child link \"b\" is not defined".into()));
    /// ```
    pub fn from_urdf(text: &str) -> Result<Self, GraphError> {
        let urdf = urdf_rs::read_from_string(text).map_err(|e| GraphError::Urdf(e.to_string()))?;
        // The parser reads any root element; a robot has a name and at least one link.
        if urdf.name.is_empty() || urdf.links.is_empty() {
            return Err(GraphError::Urdf("not a robot: no <robot name=\"…\"> with a <link>".into()));
        }
        let graph = FrameGraph::new();
        for link in &urdf.links {
            graph.add_frame(&link.name).map_err(|e| GraphError::Urdf(format!("link: {e}")))?;
        }
        let mut joints = Vec::with_capacity(urdf.joints.len());
        let mut by_name = HashMap::new();
        for j in &urdf.joints {
            let joint = joint_from(j)?;
            for (role, link) in [("parent", &joint.parent), ("child", &joint.child)] {
                if !graph.contains(link) {
                    return Err(GraphError::Urdf(format!(
                        "joint {:?}: the {role} link {link:?} is not defined",
                        joint.name
                    )));
                }
            }
            if by_name.insert(joint.name.clone(), joints.len()).is_some() {
                return Err(GraphError::Urdf(format!("two joints are named {:?}", joint.name)));
            }
            graph.set_transform(&joint.parent, &joint.child, joint.transform_at(0.0))?;
            joints.push(joint);
        }
        Ok(Self { name: urdf.name, graph, joints, by_name })
    }

    /// [`from_urdf`](Self::from_urdf) on a file; a file that cannot be read is
    /// [`GraphError::Urdf`] naming it.
    ///
    /// ```
    /// let e = frames3d_graph::Robot::from_urdf_file("no/such.urdf").unwrap_err();
    /// assert!(e.to_string().starts_with("URDF: no/such.urdf: "));
    /// ```
    pub fn from_urdf_file(path: impl AsRef<std::path::Path>) -> Result<Self, GraphError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| GraphError::Urdf(format!("{}: {e}", path.display())))?;
        Self::from_urdf(&text)
    }

    /// The robot's name (`<robot name>`).
    ///
    /// ```
    /// let r = frames3d_graph::Robot::from_urdf(r#"<robot name="r2"><link name="a"/></robot>"#).unwrap();
    /// assert_eq!(r.name(), "r2");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The graph of the links: look up any link in any other.
    ///
    /// ```
    /// let r = frames3d_graph::Robot::from_urdf(r#"<robot name="r"><link name="a"/></robot>"#).unwrap();
    /// assert_eq!(r.graph().frames(), ["a"]);
    /// ```
    #[must_use]
    pub fn graph(&self) -> &FrameGraph {
        &self.graph
    }

    /// The graph, for adding frames of other sources (a world, a camera) to it.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let r = frames3d_graph::Robot::from_urdf(r#"<robot name="r"><link name="base"/></robot>"#).unwrap();
    /// let g = r.into_graph();
    /// g.set_transform("world", "base", DTransform::IDENTITY).unwrap();
    /// ```
    #[must_use]
    pub fn into_graph(self) -> FrameGraph {
        self.graph
    }

    /// The joints, in the file's order.
    ///
    /// ```
    /// let r = frames3d_graph::Robot::from_urdf(r#"<robot name="r"><link name="a"/><link name="b"/>
    ///   <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#).unwrap();
    /// assert_eq!(r.joints()[0].axis, frames3d::DVec3::X);
    /// ```
    #[must_use]
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The joint of this name, or [`GraphError::UnknownJoint`] with the closest names.
    ///
    /// ```
    /// let r = frames3d_graph::Robot::from_urdf(r#"<robot name="r"><link name="a"/><link name="b"/>
    ///   <joint name="elbow" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#).unwrap();
    /// assert_eq!(r.joint("elbow").unwrap().child, "b");
    /// assert_eq!(r.joint("elbw").unwrap_err().to_string(), "unknown joint \"elbw\" (did you mean \"elbow\"?)");
    /// ```
    pub fn joint(&self, name: &str) -> Result<&Joint, GraphError> {
        match self.by_name.get(name) {
            Some(&i) => Ok(&self.joints[i]),
            None => Err(GraphError::UnknownJoint {
                name: name.to_owned(),
                closest: closest(name, self.joints.iter().map(|j| j.name.as_str())),
            }),
        }
    }

    /// Sets one joint's position (radians for revolute and continuous joints, metres for
    /// prismatic ones; not clamped to the limits, as tf2's robot state publisher does not).
    /// Errors: [`GraphError::UnknownJoint`], [`GraphError::NonFinite`], and
    /// [`GraphError::Urdf`] for a fixed joint.
    ///
    /// ```
    /// let r = frames3d_graph::Robot::from_urdf(r#"<robot name="r"><link name="a"/><link name="b"/>
    ///   <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#).unwrap();
    /// assert!(r.set_joint_position("j", 1.0).is_err());
    /// ```
    pub fn set_joint_position(&self, name: &str, position: f64) -> Result<(), GraphError> {
        self.set_joint_positions([(name, position)])
    }

    /// Sets several joints' positions; if any is refused (as by
    /// [`set_joint_position`](Self::set_joint_position)), none is set.
    ///
    /// ```
    /// use frames3d::DPoint3;
    /// let r = frames3d_graph::Robot::from_urdf(r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
    ///   <joint name="x" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="2 0 0"/></joint>
    ///   <joint name="y" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/></joint>
    ///   </robot>"#).unwrap();
    /// r.set_joint_positions([("x", 1.0), ("y", 2.0)]).unwrap();
    /// assert_eq!(r.graph().lookup("a", "c").unwrap() * DPoint3::ORIGIN, DPoint3::new(1.0, 2.0, 0.0));
    /// assert!(r.set_joint_positions([("x", 5.0), ("z", 1.0)]).is_err());
    /// assert_eq!(r.graph().lookup("a", "b").unwrap() * DPoint3::ORIGIN, DPoint3::new(1.0, 0.0, 0.0));
    /// ```
    pub fn set_joint_positions<'a>(
        &self,
        positions: impl IntoIterator<Item = (&'a str, f64)>,
    ) -> Result<(), GraphError> {
        let mut checked = Vec::new();
        for (name, position) in positions {
            let joint = self.joint(name)?;
            if !position.is_finite() {
                return Err(GraphError::NonFinite { what: "a joint position" });
            }
            if joint.kind == JointKind::Fixed {
                return Err(GraphError::Urdf(format!("joint {name:?} is fixed")));
            }
            checked.push((joint, position));
        }
        for (joint, position) in checked {
            // The edge exists and the transform is finite: this cannot fail.
            self.graph.set_transform(&joint.parent, &joint.child, joint.transform_at(position))?;
        }
        Ok(())
    }
}
