//! Stamped transforms: interpolated lookups against the textbook slerp and lerp (nalgebra),
//! the latest common time, the bounded history, and the errors of times outside it.

use frames3d::{DPoint3, DQuat, DTransform, DVec3};
use frames3d_graph::{FrameGraph, GraphError};
use nalgebra as na;
use proptest::prelude::*;

/// A rigid transform as nalgebra's rotation and translation, and as a DTransform.
#[derive(Clone, Debug)]
struct Rigid {
    q: na::UnitQuaternion<f64>,
    d: na::Vector3<f64>,
}

impl Rigid {
    fn transform(&self) -> DTransform {
        let q = self.q.quaternion();
        let r = DTransform::try_from_quat(DQuat::from_wxyz(q.w, q.i, q.j, q.k)).unwrap();
        DTransform::translation(DVec3::new(self.d.x, self.d.y, self.d.z)) * r
    }

    fn matrix(&self) -> na::Matrix4<f64> {
        na::Isometry3::from_parts(na::Translation3::from(self.d), self.q).to_homogeneous()
    }
}

fn rigid() -> impl Strategy<Value = Rigid> {
    (prop::array::uniform4(-1.0f64..1.0), prop::array::uniform3(-100.0f64..100.0)).prop_filter_map(
        "a quaternion too short to normalise",
        |(q, d)| {
            let q = na::Quaternion::new(q[0], q[1], q[2], q[3]);
            (q.norm() > 0.1)
                .then(|| Rigid { q: na::UnitQuaternion::from_quaternion(q), d: na::Vector3::from(d) })
        },
    )
}

/// The textbook slerp along the shorter arc, and lerp, a fraction `s` from `a` to `b`.
fn textbook(a: &Rigid, b: &Rigid, s: f64) -> na::Matrix4<f64> {
    let (qa, mut qb) = (a.q.into_inner(), b.q.into_inner());
    let mut dot = qa.dot(&qb);
    if dot < 0.0 {
        qb = -qb;
        dot = -dot;
    }
    let q = if dot > 1.0 - 1e-12 {
        qa.lerp(&qb, s)
    } else {
        let theta = dot.min(1.0).acos();
        qa * (((1.0 - s) * theta).sin() / theta.sin()) + qb * ((s * theta).sin() / theta.sin())
    };
    let q = na::UnitQuaternion::from_quaternion(q);
    na::Isometry3::from_parts(na::Translation3::from(a.d.lerp(&b.d, s)), q).to_homogeneous()
}

fn na_matrix(t: &DTransform) -> na::Matrix4<f64> {
    na::Matrix4::from_column_slice(&t.matrix().to_cols_array())
}

/// Stamps for one edge: times increasing from 0 by steps in (0.01, 1), each with a transform.
fn edge() -> impl Strategy<Value = Vec<(f64, Rigid)>> {
    prop::collection::vec((0.01f64..1.0, rigid()), 2..8).prop_map(|v| {
        let mut t = 0.0;
        v.into_iter()
            .map(|(dt, r)| {
                t += dt;
                (t, r)
            })
            .collect()
    })
}

/// The edge's transform at `time` by the textbook formulas (`time` within its stamps).
fn edge_at(stamps: &[(f64, Rigid)], time: f64) -> na::Matrix4<f64> {
    let i = stamps.iter().position(|(t, _)| *t >= time).unwrap();
    if stamps[i].0 == time {
        return stamps[i].1.matrix();
    }
    let ((t0, a), (t1, b)) = (&stamps[i - 1], &stamps[i]);
    textbook(a, b, (time - t0) / (t1 - t0))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// A chain `f0 → f1 → … → fn`, each edge stamped (inserted in shuffled order), looked up
    /// at random times inside the common window, both ways.
    #[test]
    fn interpolated_lookups_match_the_textbook(
        edges in prop::collection::vec(edge(), 1..5),
        shuffle in Just(()).prop_perturb(|(), mut rng| rng.random::<u64>()),
        fractions in prop::collection::vec(0.0f64..=1.0, 10),
    ) {
        let g = FrameGraph::with_cache_duration(100.0).unwrap();
        let mut inserts: Vec<(usize, f64, DTransform)> = edges.iter().enumerate()
            .flat_map(|(k, stamps)| stamps.iter().map(move |(t, r)| (k, *t, r.transform())))
            .collect();
        // A deterministic shuffle from the drawn seed.
        let mut seed = shuffle | 1;
        for i in (1..inserts.len()).rev() {
            seed ^= seed << 13; seed ^= seed >> 7; seed ^= seed << 17;
            inserts.swap(i, (seed % (i as u64 + 1)) as usize);
        }
        for (k, t, tr) in inserts {
            g.set_transform_at(&format!("f{k}"), &format!("f{}", k + 1), tr, t).unwrap();
        }
        let n = edges.len();
        let lo = edges.iter().map(|e| e[0].0).fold(f64::MIN, f64::max);
        let hi = edges.iter().map(|e| e[e.len() - 1].0).fold(f64::MAX, f64::min);
        let top = format!("f{n}");
        if lo > hi {
            prop_assert_eq!(g.lookup("f0", &top), Err(GraphError::NoCommonTime { target: "f0".into(), source: top.clone() }));
            return Ok(());
        }
        let mut times: Vec<f64> = fractions.iter().map(|s| lo + (hi - lo) * s).collect();
        times.push(hi);
        for time in times {
            let want = edges.iter().fold(na::Matrix4::identity(), |acc, e| acc * edge_at(e, time));
            let got = g.lookup_at("f0", &top, time).unwrap();
            let err = (na_matrix(&got) - want).abs().max() / want.abs().max();
            prop_assert!(err < 1e-12, "at {time}: error {err:e}");
            let back = g.lookup_at(&top, "f0", time).unwrap();
            prop_assert_eq!(back, got.inverse());
        }
        // The latest lookup is the lookup at the latest common time.
        prop_assert_eq!(g.lookup("f0", &top).unwrap(), g.lookup_at("f0", &top, hi).unwrap());
    }
}

fn at_x(x: f64) -> DTransform {
    DTransform::translation(DVec3::new(x, 0.0, 0.0))
}

#[test]
fn times_outside_the_history_say_how_far() {
    let g = FrameGraph::new();
    g.set_transform_at("map", "odom", at_x(0.0), 10.0).unwrap();
    g.set_transform_at("map", "odom", at_x(1.0), 12.0).unwrap();
    let before = g.lookup_at("map", "odom", 9.25).unwrap_err();
    assert_eq!(
        before,
        GraphError::TimeOutOfRange {
            parent: "map".into(),
            child: "odom".into(),
            time: 9.25,
            earliest: 10.0,
            latest: 12.0
        }
    );
    assert_eq!(
        before.to_string(),
        "time 9.25 s is 0.75 s before the earliest transform \"map\" → \"odom\" (kept: 10 s to 12 s)"
    );
    let after = g.lookup_at("odom", "map", 12.5).unwrap_err();
    assert_eq!(
        after.to_string(),
        "time 12.5 s is 0.5 s after the latest transform \"map\" → \"odom\" (kept: 10 s to 12 s)"
    );
    assert_eq!(g.lookup_at("map", "odom", 11.5).unwrap() * DPoint3::ORIGIN, DPoint3::new(0.75, 0.0, 0.0));
}

#[test]
fn far_times_read_in_exponent_notation() {
    let g = FrameGraph::new();
    // One stamp: a history keeps a window of seconds, narrower than a float's step here.
    g.set_transform_at("map", "odom", at_x(0.0), 1e308).unwrap();
    assert_eq!(
        g.lookup_at("map", "odom", 2.5e-7).unwrap_err().to_string(),
        "time 2.5e-7 s is 1e308 s before the earliest transform \"map\" → \"odom\" (kept: 1e308 s to 1e308 s)"
    );
    // More than the largest float apart: no gap to give, and no "inf".
    assert_eq!(
        g.lookup_at("map", "odom", -1e308).unwrap_err().to_string(),
        "time -1e308 s is before the earliest transform \"map\" → \"odom\" (kept: 1e308 s to 1e308 s)"
    );
    assert!(g.to_dot().contains("1 stamp at 1e308 s"), "{}", g.to_dot());
}

#[test]
fn static_edges_hold_at_every_time_and_the_latest_is_common() {
    let g = FrameGraph::new();
    g.set_transform("world", "map", at_x(100.0)).unwrap();
    for t in 0..=10 {
        g.set_transform_at("map", "odom", at_x(f64::from(t)), f64::from(t)).unwrap();
    }
    for t in 3..=5 {
        g.set_transform_at("odom", "base", at_x(0.5), f64::from(t)).unwrap();
    }
    // The latest time both stamped edges have: 5.
    assert_eq!(g.lookup("world", "base").unwrap() * DPoint3::ORIGIN, DPoint3::new(105.5, 0.0, 0.0));
    assert_eq!(g.lookup("world", "odom").unwrap() * DPoint3::ORIGIN, DPoint3::new(110.0, 0.0, 0.0));
    assert_eq!(g.lookup_at("world", "map", -1e9).unwrap(), at_x(100.0));
    assert!(matches!(g.lookup_at("world", "base", 6.0), Err(GraphError::TimeOutOfRange { .. })));
}

#[test]
fn the_history_is_bounded_by_the_cache_duration() {
    let g = FrameGraph::with_cache_duration(1.0).unwrap();
    for i in 0..1000 {
        g.set_transform_at("a", "b", at_x(f64::from(i)), f64::from(i) * 0.01).unwrap();
    }
    let e = g.lookup_at("a", "b", 0.0).unwrap_err();
    let GraphError::TimeOutOfRange { earliest, latest, .. } = e else { panic!("{e:?}") };
    assert_eq!(latest, 9.99);
    assert!((latest - earliest - 1.0).abs() < 1e-9, "{earliest}");
    let frames3d_graph::EdgeKind::Stamped(stamps) = &g.edges()[0].kind else { panic!() };
    assert_eq!(stamps.len(), 101);
    // Too old for the window: refused, nothing changed.
    assert!(matches!(g.set_transform_at("a", "b", at_x(0.0), 5.0), Err(GraphError::TimeOutOfRange { .. })));
    let frames3d_graph::EdgeKind::Stamped(after) = &g.edges()[0].kind else { panic!() };
    assert_eq!(after, stamps);
}

#[test]
fn interpolating_between_translations_near_the_largest_float_stays_between_them() {
    // Their difference, 3.4·10³⁰⁸, overflows; the point halfway does not.
    let g = FrameGraph::new();
    g.set_transform_at("a", "b", at_x(1.7e308), 0.0).unwrap();
    g.set_transform_at("a", "b", at_x(-1.7e308), 1.0).unwrap();
    for (time, x) in [(0.0, 1.7e308), (0.5, 0.0), (0.75, -0.85e308), (1.0, -1.7e308)] {
        let p = g.lookup_at("a", "b", time).unwrap() * DPoint3::ORIGIN;
        assert!((p.x - x).abs() <= 1e-15 * x.abs() && p.y == 0.0 && p.z == 0.0, "{time}: {p:?}");
    }
}

#[test]
fn interpolation_needs_rigid_stamps() {
    let g = FrameGraph::new();
    g.set_transform_at("a", "b", DTransform::try_uniform_scaling(2.0).unwrap(), 0.0).unwrap();
    g.set_transform_at("a", "b", DTransform::IDENTITY, 1.0).unwrap();
    let e = g.lookup_at("a", "b", 0.5).unwrap_err();
    assert_eq!(e, GraphError::NotRigid { parent: "a".into(), child: "b".into(), time: 0.5 });
    assert!(e.to_string().starts_with("interpolating \"a\" → \"b\" at 0.5 s needs rigid transforms"));
    // At the stamps themselves, no interpolation is needed.
    assert_eq!(g.lookup_at("a", "b", 0.0).unwrap(), DTransform::try_uniform_scaling(2.0).unwrap());
}

#[test]
fn a_static_edge_becomes_stamped_and_back() {
    let g = FrameGraph::new();
    g.set_transform("a", "b", at_x(1.0)).unwrap();
    g.set_transform_at("a", "b", at_x(2.0), 1.0).unwrap();
    assert!(g.lookup_at("a", "b", 0.0).is_err());
    g.set_transform("a", "b", at_x(3.0)).unwrap();
    assert_eq!(g.lookup_at("a", "b", 0.0).unwrap(), at_x(3.0));
}
