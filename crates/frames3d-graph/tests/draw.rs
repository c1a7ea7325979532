//! The pictures: colours where the axes project, the view direction honoured, and errors.

#![cfg(feature = "draw")]

use frames3d::{DTransform, DVec3};
use frames3d_graph::draw::{DrawOptions, to_png, to_rgba};
use frames3d_graph::{FrameGraph, GraphError};

/// Counts of strongly red, green and blue pixels.
fn colours(px: &[u8]) -> [usize; 3] {
    let mut n = [0; 3];
    for p in px.chunks_exact(4) {
        let (r, g, b) = (i32::from(p[0]), i32::from(p[1]), i32::from(p[2]));
        if r > 150 && g < 90 && b < 90 {
            n[0] += 1;
        }
        if g > 110 && r < 90 && b < 90 {
            n[1] += 1;
        }
        if b > 150 && r < 90 && g < 120 {
            n[2] += 1;
        }
    }
    n
}

fn options(azimuth: f64, elevation: f64) -> DrawOptions {
    DrawOptions {
        width: 200,
        height: 150,
        azimuth_degrees: azimuth,
        elevation_degrees: elevation,
        ..Default::default()
    }
}

#[test]
fn an_empty_graph_is_a_white_picture() {
    let px = to_rgba(&FrameGraph::new(), &options(45.0, 30.0)).unwrap();
    assert!(px.iter().all(|&v| v == 255));
}

#[test]
fn each_axis_in_its_colour_and_the_view_direction_honoured() {
    let g = FrameGraph::new();
    g.add_frame("w").unwrap();
    let oblique = colours(&to_rgba(&g, &options(45.0, 30.0)).unwrap());
    assert!(oblique.iter().all(|&n| n > 100), "{oblique:?}");
    // Looking along −x (from azimuth 0, elevation 0), the x axis points at the viewer: only its
    // round cap shows, and y and z are long.
    let along_x = colours(&to_rgba(&g, &options(0.0, 0.0)).unwrap());
    assert!(along_x[0] < 40 && along_x[1] > 200 && along_x[2] > 200, "{along_x:?}");
    // From above, z is the one that vanishes.
    let from_above = colours(&to_rgba(&g, &options(0.0, 90.0)).unwrap());
    assert!(from_above[2] < 40 && from_above[0] > 200 && from_above[1] > 200, "{from_above:?}");
}

#[test]
fn frames_are_placed_by_their_lookups() {
    let g = FrameGraph::new();
    g.set_transform("w", "right", DTransform::translation(DVec3::new(0.0, 10.0, 0.0))).unwrap();
    // Seen from +x (looking along −x) with z up, the viewer's right is +y: "right" is drawn
    // in the right half, its five-letter label with it; "w" and its one letter in the left.
    let width = 400;
    let px = to_rgba(&g, &DrawOptions { width: 400, axis_length: Some(1.0), ..options(0.0, 0.0) }).unwrap();
    let columns = |keep: &dyn Fn(&[u8]) -> bool| -> (usize, usize) {
        let cols: Vec<usize> =
            px.chunks_exact(4).enumerate().filter(|(_, p)| keep(p)).map(|(i, _)| i % width).collect();
        let left = cols.iter().filter(|&&c| c < width / 2).count();
        (left, cols.len() - left)
    };
    let (left, right) = columns(&|p| p[2] > 150 && p[0] < 90 && p[1] < 120);
    assert!(left > 10 && right > 10, "both frames' z axes are drawn: {left} {right}");
    let (left, right) = columns(&|p| p[0] < 60 && p[1] < 60 && p[2] < 60);
    assert!(right > 3 * left && left > 0, "the labels: {left} {right}");
    // The parent link is grey, between them.
    assert!(px.chunks_exact(4).any(|p| p[0] == p[1] && p[1] == p[2] && p[0] > 120 && p[0] < 200));
}

#[test]
fn bad_options_and_frames_are_errors() {
    let g = FrameGraph::new();
    g.add_frame("w").unwrap();
    let e = to_png(&g, &DrawOptions { width: 8, ..options(0.0, 0.0) }).unwrap_err();
    assert_eq!(e.to_string(), "picture: the size 8×150 is outside 16 to 8192 pixels");
    let e = to_png(&g, &DrawOptions { axis_length: Some(-1.0), ..options(0.0, 0.0) }).unwrap_err();
    assert!(matches!(e, GraphError::Draw(_)));
    let e = to_png(&g, &DrawOptions { frame: Some("x".into()), ..options(0.0, 0.0) }).unwrap_err();
    assert!(matches!(e, GraphError::UnknownFrame { .. }));
    let e = to_png(&g, &DrawOptions { azimuth_degrees: f64::NAN, ..options(0.0, 0.0) }).unwrap_err();
    assert!(matches!(e, GraphError::Draw(_)));
}
