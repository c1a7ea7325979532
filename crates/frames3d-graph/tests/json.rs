//! The JSON schema: what is written reads back to the same graph, the documented example
//! reads, and bad files say what is wrong.

use frames3d::{DPoint3, DTransform, DVec3};
use frames3d_graph::{FrameGraph, GraphError};

fn sample() -> FrameGraph {
    let g = FrameGraph::with_cache_duration(5.0).unwrap();
    g.set_transform(
        "world",
        "base",
        DTransform::translation(DVec3::new(1.0, 2.0, 3.0)) * DTransform::rotation_z(0.3),
    )
    .unwrap();
    g.set_transform("base", "arm", DTransform::try_scaling(1.0, 2.0, 0.5).unwrap()).unwrap();
    for i in 0..5 {
        let t = f64::from(i) * 0.1;
        g.set_transform_at(
            "base",
            "camera",
            DTransform::rotation_x(t) * DTransform::translation(DVec3::new(t, 0.0, 1.0)),
            t,
        )
        .unwrap();
    }
    g.add_frame("alone").unwrap();
    g.add_frame("needs \"quotes\" and ünïcode").unwrap();
    g
}

#[test]
fn what_is_written_reads_back() {
    let g = sample();
    let text = g.to_json();
    let back = FrameGraph::from_json(&text).unwrap();
    assert_eq!(back.frames(), g.frames());
    assert_eq!(back.cache_duration(), 5.0);
    let max_diff = |a: frames3d::DMat4, b: frames3d::DMat4| {
        (a - b).to_cols_array().iter().fold(0.0f64, |m, v| m.max(v.abs()))
    };
    // The file keeps the matrices exactly: a lookup down the edges is the same.
    assert_eq!(g.lookup("world", "arm").unwrap().matrix(), back.lookup("world", "arm").unwrap().matrix());
    // Their inverses are recomputed on reading (the exact ones of the elementary
    // constructors are not in the file): lookups up the edges agree to rounding.
    for (a, b) in [("world", "arm"), ("camera", "world"), ("arm", "camera")] {
        let (x, y) = (g.lookup(a, b).unwrap(), back.lookup(a, b).unwrap());
        assert!(max_diff(x.matrix(), y.matrix()) < 1e-14, "{a} ← {b}");
        assert!(max_diff(x.inverse_matrix(), y.inverse_matrix()) < 1e-14, "{a} ← {b}");
    }
    // Stamped rigid transforms are kept as a quaternion and a translation (as tf2 keeps them),
    // so the matrices written are rebuilt from those, and read back to within rounding.
    for t in [0.0, 0.25, 0.4] {
        let (x, y) =
            (g.lookup_at("world", "camera", t).unwrap(), back.lookup_at("world", "camera", t).unwrap());
        assert!(max_diff(x.matrix(), y.matrix()) < 1e-15, "{t}");
    }
    let shape = |g: &FrameGraph| g.edges().into_iter().map(|e| (e.parent, e.child)).collect::<Vec<_>>();
    assert_eq!(shape(&back), shape(&g));
}

#[test]
fn the_documented_example_reads() {
    let text = r#"{
      "format": "frames3d-graph",
      "version": 1,
      "cache_duration": 10.0,
      "frames": ["world", "base", "camera"],
      "edges": [
        { "parent": "world", "child": "base",
          "matrix": [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] },
        { "parent": "base", "child": "camera",
          "stamped": [ { "time": 0.0, "matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]] } ] }
      ]
    }"#;
    let g = FrameGraph::from_json(text).unwrap();
    assert_eq!(g.lookup("world", "camera").unwrap() * DPoint3::ORIGIN, DPoint3::new(1.0, 0.0, 0.5));
}

fn error(text: &str) -> String {
    match FrameGraph::from_json(text) {
        Err(GraphError::Json(m)) => m,
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_files_say_what_is_wrong() {
    assert!(error("{").contains("line 1 column 1"));
    assert_eq!(
        error(r#"{"format": "other", "version": 1}"#),
        "\"format\" is \"other\", not \"frames3d-graph\""
    );
    assert_eq!(error(r#"{"format": "frames3d-graph", "version": 7}"#), "version 7 (this reads version 1)");
    assert!(
        error(r#"{"format": "frames3d-graph", "version": 1, "colour": 1}"#)
            .contains("unknown field `colour`")
    );
    let both = r#"{"format": "frames3d-graph", "version": 1, "edges": [{"parent": "a", "child": "b",
        "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "stamped": [{"time": 0, "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}]}"#;
    assert_eq!(
        error(both),
        "the edge \"a\" → \"b\" needs exactly one of \"matrix\" and a non-empty \"stamped\""
    );
    let singular = r#"{"format": "frames3d-graph", "version": 1, "edges": [{"parent": "a", "child": "b",
        "matrix": [[1,0,0,0],[0,0,0,0],[0,0,1,0],[0,0,0,1]]}]}"#;
    assert!(error(singular).starts_with("the matrix of \"a\" → \"b\": "), "{}", error(singular));
    let not_affine = r#"{"format": "frames3d-graph", "version": 1, "edges": [{"parent": "a", "child": "b",
        "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}]}"#;
    assert!(error(not_affine).starts_with("the matrix of \"a\" → \"b\": "));
    let short = r#"{"format": "frames3d-graph", "version": 1, "edges": [{"parent": "a", "child": "b", "matrix": [[1,0,0,0]]}]}"#;
    assert!(error(short).contains("line 1"));
    // Edges that do not form a forest: the graph's own errors.
    let cycle = r#"{"format": "frames3d-graph", "version": 1, "edges": [
        {"parent": "a", "child": "b", "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]},
        {"parent": "b", "child": "a", "matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}"#;
    assert!(matches!(FrameGraph::from_json(cycle), Err(GraphError::Cycle { .. })));
    let zero = r#"{"format": "frames3d-graph", "version": 1, "cache_duration": 0}"#;
    assert!(matches!(FrameGraph::from_json(zero), Err(GraphError::NonFinite { .. })));
}
