//! One writer and many readers at once: a sensor thread stamping an edge and changing the
//! graph's shape while reader threads look frames up; every answer a reader gets is one the
//! writer wrote (or interpolated between two it wrote), none torn.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::thread;

use frames3d::{DPoint3, DTransform, DVec3};
use frames3d_graph::{FrameGraph, GraphError};

fn at_x(x: f64) -> DTransform {
    DTransform::translation(DVec3::new(x, 0.0, 0.0))
}

#[test]
fn readers_see_whole_states_while_a_writer_writes() {
    let g = Arc::new(FrameGraph::with_cache_duration(1e9).unwrap());
    g.set_transform("world", "map", at_x(1000.0)).unwrap();
    // The robot is at x = t at time t: any lookup at time t must answer 1000 + t.
    g.set_transform_at("map", "robot", at_x(0.0), 0.0).unwrap();
    let done = Arc::new(AtomicBool::new(false));
    let answered = Arc::new(AtomicUsize::new(0));

    let writer = {
        let (g, done) = (Arc::clone(&g), Arc::clone(&done));
        thread::spawn(move || {
            for i in 1..=20_000u32 {
                let t = f64::from(i);
                g.set_transform_at("map", "robot", at_x(t), t).unwrap();
                // Now and then, change the shape too: a frame that comes and goes.
                if i % 500 == 0 {
                    g.set_transform("robot", "sensor", at_x(0.5)).unwrap();
                    g.remove_frame("sensor").unwrap();
                }
            }
            done.store(true, Ordering::Release);
        })
    };
    let readers: Vec<_> = (0..4)
        .map(|k| {
            let (g, done, answered) = (Arc::clone(&g), Arc::clone(&done), Arc::clone(&answered));
            thread::spawn(move || {
                let mut n = 0usize;
                while !done.load(Ordering::Acquire) || n == 0 {
                    let latest = g.lookup("world", "robot").unwrap() * DPoint3::ORIGIN;
                    // The latest is a whole stamp: 1000 + an integer.
                    assert_eq!(latest.x.fract(), 0.0, "{latest:?}");
                    let t = latest.x - 1000.0 - 0.25 * f64::from(k % 2);
                    if t >= 0.0 {
                        let p = g.lookup_at("world", "robot", t).unwrap() * DPoint3::ORIGIN;
                        assert!((p.x - 1000.0 - t).abs() < 1e-9, "at {t}: {p:?}");
                    }
                    match g.lookup("world", "sensor") {
                        Ok(s) => assert!(((s * DPoint3::ORIGIN).x - latest.x).abs() <= 20_000.5),
                        Err(GraphError::UnknownFrame { .. }) => {}
                        Err(e) => panic!("{e}"),
                    }
                    n += 1;
                }
                answered.fetch_add(n, Ordering::Relaxed);
            })
        })
        .collect();
    writer.join().unwrap();
    for r in readers {
        r.join().unwrap();
    }
    assert!(answered.load(Ordering::Relaxed) >= 4);
    assert_eq!(g.lookup("world", "robot").unwrap() * DPoint3::ORIGIN, DPoint3::new(21_000.0, 0.0, 0.0));
}

#[test]
fn the_graph_is_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<FrameGraph>();
    check::<frames3d_graph::Robot>();
}
