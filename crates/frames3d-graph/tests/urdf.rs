//! URDF robots against pytransform3d's `UrdfTransformManager` (tests/pytransform3d_oracle.py):
//! a real arm (the UR5's kinematics) and hand-written edge cases (a tree, every joint type,
//! non-unit and zero axes, joints before their parents), at random joint positions, every link
//! in every other; and the errors of descriptions the graph cannot take.

use std::io::Write;
use std::process::{Command, Stdio};

use frames3d_graph::{GraphError, JointKind, Robot};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/urdf");

/// A small deterministic generator (xorshift), so that a failure names its positions.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Positions within each joint's limits (continuous joints in ±2π), drawn from `seed`.
fn positions(robot: &Robot, seed: u64) -> Vec<(String, f64)> {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    robot
        .joints()
        .iter()
        .filter(|j| j.kind != JointKind::Fixed)
        .map(|j| {
            let (lo, hi) = match j.kind {
                JointKind::Continuous => (-std::f64::consts::TAU, std::f64::consts::TAU),
                _ => j.limits,
            };
            (j.name.clone(), lo + (hi - lo) * rng.unit())
        })
        .collect()
}

/// pytransform3d's matrices (rows) for the pairs `(target, source)`, for each case of joint
/// positions.
fn oracle(urdf: &str, cases: &[Vec<(String, f64)>], pairs: &[(String, String)]) -> Vec<Vec<[[f64; 4]; 4]>> {
    let cases: Vec<serde_json::Map<String, serde_json::Value>> = cases
        .iter()
        .map(|q| q.iter().map(|(n, v)| (n.clone(), serde_json::Value::from(*v))).collect())
        .collect();
    let request = serde_json::json!({ "urdf": urdf, "pairs": pairs, "cases": cases });
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/pytransform3d_oracle.py");
    let mut child = Command::new("python3")
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python3");
    child.stdin.take().unwrap().write_all(request.to_string().as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "the oracle failed");
    serde_json::from_slice(&out.stdout).unwrap()
}

fn compare_with_pytransform3d(file: &str, seeds: u64) {
    let path = format!("{DIR}/{file}");
    let robot = Robot::from_urdf_file(&path).unwrap();
    let links = robot.graph().frames();
    let pairs: Vec<(String, String)> =
        links.iter().flat_map(|a| links.iter().map(move |b| (a.clone(), b.clone()))).collect();
    let cases: Vec<Vec<(String, f64)>> = (0..seeds).map(|seed| positions(&robot, seed)).collect();
    let want = oracle(&path, &cases, &pairs);
    for (seed, (q, want)) in cases.iter().zip(&want).enumerate() {
        robot.set_joint_positions(q.iter().map(|(n, v)| (n.as_str(), *v))).unwrap();
        for ((target, source), want) in pairs.iter().zip(want) {
            let got = robot.graph().lookup(target, source).unwrap().matrix().to_rows();
            let err = got
                .as_flattened()
                .iter()
                .zip(want.as_flattened())
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(
                err < 1e-12,
                "{file}, seed {seed}, {target} ← {source}: error {err:e}\n{got:?}\n{want:?}\n{q:?}"
            );
        }
    }
}

#[test]
#[cfg_attr(
    not(frames_pytransform3d),
    ignore = "needs python3 with pytransform3d (pip install pytransform3d)"
)]
fn a_real_arm_matches_pytransform3d() {
    compare_with_pytransform3d("ur5.urdf", 50);
}

#[test]
#[cfg_attr(
    not(frames_pytransform3d),
    ignore = "needs python3 with pytransform3d (pip install pytransform3d)"
)]
fn edge_cases_match_pytransform3d() {
    compare_with_pytransform3d("edge_cases.urdf", 50);
}

#[test]
fn the_edge_cases_as_read() {
    let robot = Robot::from_urdf_file(format!("{DIR}/edge_cases.urdf")).unwrap();
    assert_eq!(robot.name(), "edge_cases");
    assert_eq!(robot.joint("left_elbow_joint").unwrap().axis, frames3d::DVec3::new(0.0, 0.6, 0.8));
    assert_eq!(robot.joint("right_shoulder_joint").unwrap().axis, frames3d::DVec3::new(0.0, 0.0, -1.0));
    assert_eq!(robot.joint("zero_axis").unwrap().axis, frames3d::DVec3::ZERO);
    assert_eq!(robot.joint("neck").unwrap().axis, frames3d::DVec3::X);
    assert_eq!(robot.graph().root("left_hand").unwrap(), "torso");
    assert_eq!(robot.graph().children("torso").unwrap().len(), 3);
    // A zero axis does not move, whatever the position.
    robot.set_joint_position("zero_axis", 0.7).unwrap();
    assert_eq!(robot.graph().lookup("head", "stuck").unwrap(), robot.joint("zero_axis").unwrap().origin);
    assert!(matches!(robot.set_joint_position("nek", 1.0), Err(GraphError::UnknownJoint { .. })));
    assert_eq!(
        robot.set_joint_position("neck", f64::NAN),
        Err(GraphError::NonFinite { what: "a joint position" })
    );
}

fn urdf_error(text: &str) -> String {
    match Robot::from_urdf(text) {
        Err(e) => e.to_string(),
        Ok(r) => panic!("{r:?}"),
    }
}

#[test]
fn descriptions_the_graph_cannot_take() {
    assert!(urdf_error("<robot").starts_with("URDF: "));
    assert!(urdf_error("<nothing/>").starts_with("URDF: "));
    let floating = r#"<robot name="r"><link name="a"/><link name="b"/>
        <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>"#;
    assert_eq!(
        urdf_error(floating),
        "URDF: joint \"free\": the joint type Floating is not supported (fixed, revolute, continuous, prismatic are)"
    );
    let undefined = r#"<robot name="r"><link name="a"/>
        <joint name="j" type="fixed"><parent link="x"/><child link="a"/></joint></robot>"#;
    assert_eq!(urdf_error(undefined), "URDF: joint \"j\": the parent link \"x\" is not defined");
    let two_parents = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
        <joint name="j" type="fixed"><parent link="a"/><child link="c"/></joint>
        <joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint></robot>"#;
    assert!(urdf_error(two_parents).contains("already has the parent \"a\""));
    let cycle = r#"<robot name="r"><link name="a"/><link name="b"/>
        <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="k" type="fixed"><parent link="b"/><child link="a"/></joint></robot>"#;
    assert!(urdf_error(cycle).contains("would close a cycle"));
    let twice = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
        <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="j" type="fixed"><parent link="b"/><child link="c"/></joint></robot>"#;
    assert_eq!(urdf_error(twice), "URDF: two joints are named \"j\"");
    let infinite = r#"<robot name="r"><link name="a"/><link name="b"/>
        <joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="inf 0 0"/></joint></robot>"#;
    assert_eq!(urdf_error(infinite), "URDF: joint \"j\": the origin and the axis must be finite");
}
