//! `frames graph` as a user meets it: lookups in text and JSON, a URDF robot with joint
//! positions, DOT, JSON out and back in, a picture, and the errors with their statuses.

use std::path::PathBuf;
use std::process::{Command, Output};

fn frames(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_frames")).args(args).output().unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn ur5() -> String {
    concat!(env!("CARGO_MANIFEST_DIR"), "/../frames3d-graph/tests/urdf/ur5.urdf").to_owned()
}

/// A file in a fresh directory of this test's own.
fn scratch(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("frames-graph-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

const GRAPH: &str = r#"{"format": "frames3d-graph", "version": 1, "edges": [
  {"parent": "world", "child": "base", "matrix": [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]},
  {"parent": "base", "child": "camera",
   "stamped": [{"time": 0, "matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]},
               {"time": 2, "matrix": [[1, 0, 0, 4], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}]}]}"#;

#[test]
fn lookup_prints_the_matrix_by_rows_and_its_parts() {
    let g = scratch("graph.json", GRAPH);
    let out = frames(&["graph", g.to_str().unwrap(), "lookup", "world", "camera", "--time", "0.5"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(
        text(&out.stdout),
        "world ← camera (maps camera coordinates to world coordinates):
  [    0.000000000    -1.000000000     0.000000000     1.000000000 ]
  [    1.000000000     0.000000000     0.000000000     3.000000000 ]
  [    0.000000000     0.000000000     1.000000000     3.000000000 ]
  [    0.000000000     0.000000000     0.000000000     1.000000000 ]
translation: 1.000000000 3.000000000 3.000000000
quaternion (w x y z): 0.707106781 0.000000000 0.000000000 0.707106781
"
    );
    let out = frames(&["graph", g.to_str().unwrap(), "lookup", "camera", "world", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // The latest common time, 2: the camera 4 along the base's x, which is the world's y.
    assert_eq!(v["translation"], serde_json::json!([-6.0, 1.0, -3.0]));
    assert_eq!(v["time"], serde_json::Value::Null);
    assert_eq!(v["matrix"][3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
}

#[test]
fn a_urdf_robot_at_its_joint_positions() {
    let u = ur5();
    let at_zero = frames(&["graph", &u, "lookup", "base_link", "tool0", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&at_zero.stdout).unwrap();
    // Stretched out along y at zero: 0.10915 = 0.13585 − 0.1197 + 0.093 to the side,
    // 0.425 + 0.39225 along, 0.089159 − 0.09465 up... as the UR5's numbers give.
    let d: Vec<f64> = v["translation"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let want = [0.81725, 0.19145, -0.005491];
    assert!(d.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-6), "{d:?}");
    let bent = frames(&[
        "graph",
        &u,
        "--joint",
        "shoulder_pan_joint=1.5707963267948966",
        "lookup",
        "base_link",
        "tool0",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&bent.stdout).unwrap();
    let d: Vec<f64> = v["translation"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!((d[0] + 0.19145).abs() < 1e-6 && (d[1] - 0.81725).abs() < 1e-6, "{d:?}");
}

#[test]
fn dot_and_json_and_back() {
    let u = ur5();
    let out = frames(&["graph", &u, "dot"]);
    let dot = text(&out.stdout);
    assert!(
        dot.starts_with("digraph frames {\n")
            && dot.contains("\"wrist_3_link\" -> \"tool0\" [label=\"static\"];"),
        "{dot}"
    );
    let out = frames(&["graph", &u, "--joint", "elbow_joint=0.3", "json"]);
    let g = scratch("ur5.json", &text(&out.stdout));
    let a = frames(&["graph", &u, "--joint", "elbow_joint=0.3", "lookup", "world", "tool0"]);
    let b = frames(&["graph", g.to_str().unwrap(), "lookup", "world", "tool0"]);
    assert_eq!(text(&a.stdout), text(&b.stdout));
}

#[test]
fn draw_writes_a_png() {
    let out_path = scratch("x.txt", "").with_file_name("ur5.png");
    let out = frames(&[
        "graph",
        &ur5(),
        "draw",
        "--out",
        out_path.to_str().unwrap(),
        "--size",
        "320x200",
        "--azimuth",
        "-30",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let png = std::fs::read(&out_path).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // IHDR: width and height, big-endian.
    assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 320);
    assert_eq!(u32::from_be_bytes(png[20..24].try_into().unwrap()), 200);
}

#[test]
fn errors_say_what_and_set_the_status() {
    let g = scratch("errors.json", GRAPH);
    let g = g.to_str().unwrap();
    let cases: [(&[&str], i32, &str); 7] = [
        (
            &["graph", g, "lookup", "world", "camra"],
            1,
            "frames graph: unknown frame \"camra\" (did you mean \"camera\"?)\n",
        ),
        (
            &["graph", g, "lookup", "world", "camera", "--time", "3"],
            1,
            "frames graph: time 3 s is 1 s after the latest transform \"base\" → \"camera\" (kept: 0 s to 2 s)\n",
        ),
        (
            &["graph", g, "--joint", "a=1", "dot"],
            2,
            "frames graph: --joint applies to URDF robots (a .urdf file)\n",
        ),
        (
            &["graph", "/no/such.json", "dot"],
            1,
            "frames graph: /no/such.json: No such file or directory (os error 2)\n",
        ),
        (
            &["graph", g, "draw", "--out", "/tmp/x.png", "--size", "big"],
            2,
            "frames graph: --size \"big\": expected WIDTHxHEIGHT, e.g. 800x600\n",
        ),
        (
            &["graph", &ur5(), "--joint", "elbow_joint=fast", "dot"],
            2,
            "frames graph: --joint \"elbow_joint=fast\": \"fast\" is not a number\n",
        ),
        (
            &["graph", &ur5(), "--joint", "ee_fixed_joint=1", "dot"],
            1,
            "frames graph: URDF: joint \"ee_fixed_joint\" is fixed\n",
        ),
    ];
    for (args, status, stderr) in cases {
        let out = frames(args);
        assert_eq!(out.status.code(), Some(status), "{args:?}: {}", text(&out.stderr));
        assert_eq!(text(&out.stderr), stderr, "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
    let bad = scratch("bad.json", "{\"format\": \"frames3d-graph\"");
    let out = frames(&["graph", bad.to_str().unwrap(), "dot"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).starts_with("frames graph: graph file: EOF while parsing"),
        "{}",
        text(&out.stderr)
    );
}
