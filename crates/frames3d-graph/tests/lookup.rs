//! Lookups in random forests against nalgebra: each frame's pose in its root composed
//! independently, `lookup(a, b)` against `W_a⁻¹ W_b`; the errors of a bad edge, with the graph
//! unchanged.

use frames3d::{DMat4, DTransform, DVec3};
use frames3d_graph::{FrameGraph, GraphError};
use nalgebra as na;
use proptest::prelude::*;

/// A random rigid transform with its translation's size `10^k`, k in −3..3, or (one in four) a
/// scaling by up to 2 after it.
fn transform() -> impl Strategy<Value = DTransform> {
    (
        prop::array::uniform3(-1.0f64..1.0),
        -3.2f64..3.2,
        prop::array::uniform3(-1.0f64..1.0),
        -3i32..3,
        prop::option::weighted(0.25, prop::array::uniform3(0.5f64..2.0)),
    )
        .prop_map(|(axis, angle, d, k, scale)| {
            let r = DTransform::from_axis_angle(DVec3::from_array(axis), angle);
            let t = DTransform::translation(DVec3::from_array(d) * 10f64.powi(k)) * r;
            match scale {
                Some([x, y, z]) => t * DTransform::try_scaling(x, y, z).unwrap(),
                None => t,
            }
        })
}

/// A forest: frame `i`'s parent is one of the frames before it (often the one just before, so
/// that some paths are dozens of edges long), or none; the edges in a random order, so that
/// subtrees are often attached to their parents after they were built.
fn forest() -> impl Strategy<Value = (Vec<Option<usize>>, Vec<DTransform>, Vec<usize>)> {
    (2usize..100).prop_flat_map(|n| {
        let parents = (0..n)
            .map(|i| match i {
                0 => Just(None).boxed(),
                _ => {
                    prop_oneof![1 => Just(None), 14 => Just(Some(i - 1)), 5 => (0..i).prop_map(Some)].boxed()
                }
            })
            .collect::<Vec<_>>();
        let order = Just((0..n).collect::<Vec<_>>()).prop_shuffle();
        (parents, prop::collection::vec(transform(), n), order)
    })
}

fn na_matrix(t: &DTransform) -> na::Matrix4<f64> {
    na::Matrix4::from_column_slice(&t.matrix().to_cols_array())
}

fn name(i: usize) -> String {
    format!("frame_{i}")
}

/// Each frame's pose in its root (`W`), and the root, by nalgebra products.
fn poses(parents: &[Option<usize>], ts: &[DTransform]) -> Vec<(na::Matrix4<f64>, usize)> {
    let mut out: Vec<(na::Matrix4<f64>, usize)> = Vec::with_capacity(parents.len());
    for (i, p) in parents.iter().enumerate() {
        out.push(match p {
            None => (na::Matrix4::identity(), i),
            Some(p) => (out[*p].0 * na_matrix(&ts[i]), out[*p].1),
        });
    }
    out
}

fn build(parents: &[Option<usize>], ts: &[DTransform], order: &[usize]) -> FrameGraph {
    let g = FrameGraph::new();
    for &i in order {
        match parents[i] {
            Some(p) => g.set_transform(&name(p), &name(i), ts[i]).unwrap(),
            None => {
                g.add_frame(&name(i)).unwrap();
            }
        }
    }
    g
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn lookups_match_the_composed_poses((parents, ts, order) in forest(), pairs in prop::collection::vec((0usize..100, 0usize..100), 20)) {
        let g = build(&parents, &ts, &order);
        let w = poses(&parents, &ts);
        let n = parents.len();
        prop_assert_eq!(g.len(), n);
        for (a, b) in pairs {
            let (a, b) = (a % n, b % n);
            let got = g.lookup(&name(a), &name(b));
            if w[a].1 != w[b].1 {
                let same_tree = matches!(got, Err(GraphError::DifferentTrees { .. }));
                prop_assert!(same_tree, "{a} {b}: {got:?}");
                prop_assert!(!g.can_lookup(&name(a), &name(b)));
                continue;
            }
            let got = got.unwrap();
            let inv_a = w[a].0.try_inverse().unwrap();
            let want = inv_a * w[b].0;
            // The oracle's rounding grows with its factors, not with its result (W_a⁻¹ W_a is
            // the identity however far W_a is from the root): |W_a⁻¹|·|W_b| bounds it.
            let scale = (inv_a.abs() * w[b].0.abs()).max().max(1.0);
            let err = (na_matrix(&got) - want).abs().max() / scale;
            prop_assert!(err < 1e-12, "{a} ← {b}: error {err:e}\n{got:?}\n{want}");
            // The inverse is exact: the reverse lookup is the same pair of matrices swapped.
            prop_assert_eq!(g.lookup(&name(b), &name(a)).unwrap(), got.inverse());
        }
    }

    #[test]
    fn refused_edges_leave_the_graph_as_it_was((parents, ts, order) in forest(), a in 0usize..100, b in 0usize..100) {
        let g = build(&parents, &ts, &order);
        let n = parents.len();
        let (a, b) = (a % n, b % n);
        let before = g.to_json();
        let w = poses(&parents, &ts);
        let result = g.set_transform(&name(a), &name(b), DTransform::IDENTITY);
        // a = b: Cycle. b has a parent other than a: SecondParent. Else a below b: Cycle.
        let below = {
            let mut x = Some(a);
            let mut found = false;
            while let Some(i) = x {
                if i == b { found = true; }
                x = parents[i];
            }
            found
        };
        match parents[b] {
            _ if a == b => prop_assert!(matches!(result, Err(GraphError::Cycle { .. })), "{result:?}"),
            Some(p) if p != a => prop_assert!(matches!(result, Err(GraphError::SecondParent { .. })), "{result:?}"),
            _ if below => prop_assert!(matches!(result, Err(GraphError::Cycle { .. })), "{result:?}"),
            _ => {
                prop_assert!(result.is_ok(), "{result:?}");
                let same = w[a].1 == w[b].1 || parents[b].is_none();
                prop_assert!(same || g.can_lookup(&name(a), &name(b)));
                return Ok(());
            }
        }
        prop_assert_eq!(g.to_json(), before);
    }
}

#[test]
fn unknown_frames_name_the_closest() {
    let g = FrameGraph::new();
    for f in ["base_link", "camera_link", "camera_optical_frame", "world"] {
        g.add_frame(f).unwrap();
    }
    let e = g.lookup("world", "camera_lnk").unwrap_err();
    assert_eq!(
        e,
        GraphError::UnknownFrame { name: "camera_lnk".into(), closest: vec!["camera_link".into()] }
    );
    assert_eq!(e.to_string(), "unknown frame \"camera_lnk\" (did you mean \"camera_link\"?)");
    let e = g.lookup("camera", "world").unwrap_err();
    assert_eq!(
        e.to_string(),
        "unknown frame \"camera\" (did you mean one of \"camera_link\", \"camera_optical_frame\"?)"
    );
    assert_eq!(
        g.lookup("nothing like it", "world").unwrap_err().to_string(),
        "unknown frame \"nothing like it\""
    );
}

#[test]
fn a_lookup_beyond_the_largest_float_is_an_error_not_a_wrong_answer() {
    // a → b → c, each 10³⁰⁸ along x: c ← a is 2·10³⁰⁸ along x, past the largest float (the
    // lookup answered the identity's zero translation here before).
    let far = DTransform::translation(DVec3::new(1e308, 0.0, 0.0));
    let scaled = far * DTransform::try_uniform_scaling(2.0).unwrap();
    for (first, second) in [(far, far), (scaled, far), (far, scaled), (scaled, scaled)] {
        let g = FrameGraph::new();
        g.set_transform("c", "b", first).unwrap();
        g.set_transform("b", "a", second).unwrap();
        g.set_transform("c", "side", far.inverse().with_spaces()).unwrap();
        for (target, source) in [("c", "a"), ("a", "c"), ("side", "a"), ("a", "side")] {
            let e = g.lookup(target, source).unwrap_err();
            assert_eq!(e, GraphError::Overflow { target: target.into(), source: source.into() });
            assert!(e.to_string().contains("beyond the largest float"), "{e}");
        }
        // The lookups within the range still answer, exactly.
        assert_eq!(g.lookup("b", "a").unwrap(), second);
        assert_eq!(g.lookup("side", "c").unwrap(), far);
    }
}

#[test]
fn different_trees_name_their_roots() {
    let g = FrameGraph::new();
    g.set_transform("map", "odom", DTransform::IDENTITY).unwrap();
    g.set_transform("odom", "base", DTransform::IDENTITY).unwrap();
    g.set_transform("world", "table", DTransform::IDENTITY).unwrap();
    let e = g.lookup("base", "table").unwrap_err();
    assert_eq!(
        e.to_string(),
        "\"base\" and \"table\" are not connected: \"base\" is in the tree of \"map\", \"table\" in the tree of \"world\""
    );
    // Joining the trees joins the lookups.
    g.set_transform("world", "map", DTransform::translation(DVec3::new(1.0, 0.0, 0.0))).unwrap();
    assert!(g.can_lookup("base", "table"));
    assert_eq!(g.root("base").unwrap(), "world");
}

#[test]
fn cycles_second_parents_and_bad_input_are_refused() {
    let g = FrameGraph::new();
    let t = DTransform::IDENTITY;
    g.set_transform("a", "b", t).unwrap();
    g.set_transform("b", "c", t).unwrap();
    assert_eq!(
        g.set_transform("c", "a", t).unwrap_err().to_string(),
        "\"c\" → \"a\" would close a cycle: \"c\" is a descendant of \"a\""
    );
    assert_eq!(
        g.set_transform("a", "a", t).unwrap_err().to_string(),
        "a frame cannot be its own parent (\"a\")"
    );
    assert_eq!(
        g.set_transform("x", "c", t).unwrap_err().to_string(),
        "\"c\" already has the parent \"b\"; a frame has one parent (remove \"b\" → \"c\" before adding \"x\" → \"c\")"
    );
    assert_eq!(g.set_transform("", "c", t), Err(GraphError::EmptyName));
    let nan =
        DTransform::try_from_matrix(DMat4::IDENTITY).unwrap().matrix().to_cols_array().map(|v| v * f64::NAN);
    assert!(DTransform::try_from_matrix(DMat4::from_cols_array(&nan)).is_err());
    assert_eq!(g.lookup_at("a", "c", f64::NAN), Err(GraphError::NonFinite { what: "a time" }));
    assert_eq!(g.set_transform_at("a", "b", t, f64::INFINITY), Err(GraphError::NonFinite { what: "a time" }));
    assert_eq!(g.frames(), ["a", "b", "c"]);
    // Replacing an edge's transform is not a second parent.
    g.set_transform("b", "c", DTransform::translation(DVec3::X)).unwrap();
    assert_eq!(g.lookup("a", "c").unwrap(), DTransform::translation(DVec3::X));
}

#[test]
fn removing_edges_and_frames() {
    let g = FrameGraph::new();
    let t = DTransform::translation(DVec3::X);
    for (p, c) in [("w", "a"), ("a", "b"), ("b", "c"), ("a", "d")] {
        g.set_transform(p, c, t).unwrap();
    }
    assert_eq!(
        g.lookup("w", "c").unwrap() * frames3d::DPoint3::ORIGIN,
        frames3d::DPoint3::new(3.0, 0.0, 0.0)
    );
    g.remove_edge("a", "b").unwrap();
    assert!(!g.can_lookup("w", "c") && g.can_lookup("b", "c") && g.can_lookup("w", "d"));
    assert_eq!(g.remove_edge("a", "b"), Err(GraphError::NoEdge { parent: "a".into(), child: "b".into() }));
    // b may now take another parent.
    g.set_transform("d", "b", t).unwrap();
    assert_eq!(
        g.lookup("w", "c").unwrap() * frames3d::DPoint3::ORIGIN,
        frames3d::DPoint3::new(4.0, 0.0, 0.0)
    );
    g.remove_frame("a").unwrap();
    assert!(!g.contains("a") && g.parent("d") == Ok(None) && g.can_lookup("d", "c"));
    assert!(matches!(g.remove_frame("a"), Err(GraphError::UnknownFrame { .. })));
    // A removed frame's slot is reused by the next one.
    g.set_transform("w", "e", t).unwrap();
    assert_eq!(g.len(), 5);
    assert_eq!(g.children("w").unwrap(), ["e"]);
}
