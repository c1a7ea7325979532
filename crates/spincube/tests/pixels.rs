//! The offscreen renderer's pixels against real fixed-function OpenGL: `oracle/cube_ref.c`
//! draws the book's program (glOrtho, glRotatef, glBegin(GL_POLYGON)) with Mesa, and
//! `spincube --headless --raw` must match it. Deliberately wrong references (a rotation sign,
//! the axis order, a face's colours, the projection's aspect) must fail the same comparison.

#[path = "../../../oracle/support.rs"]
mod support;

use std::path::Path;
use std::process::Command;

fn rgba(mut cmd: Command) -> Result<Vec<u8>, String> {
    let out = cmd.output().map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if !out.status.success() {
        return Err(format!("{cmd:?} failed: {}", String::from_utf8_lossy(&out.stderr).trim()));
    }
    Ok(out.stdout)
}

fn ours(size: (u32, u32), theta: [f32; 3]) -> Result<Vec<u8>, String> {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_spincube"));
    cmd.args(["--headless", "--raw", "--size", &format!("{}x{}", size.0, size.1)]);
    cmd.args(["--angles", &format!("{},{},{}", theta[0], theta[1], theta[2])]);
    rgba(cmd)
}

fn reference(oracle: &Path, size: (u32, u32), theta: [f32; 3], variant: &str) -> Vec<u8> {
    let mut cmd = Command::new(oracle);
    cmd.args([size.0.to_string(), size.1.to_string()]).args(theta.map(|t| t.to_string()));
    cmd.env("CUBE_VARIANT", variant);
    rgba(cmd).unwrap()
}

/// The comparison: at most 0.2 % of the pixels may differ by more than 8 levels in some
/// channel (edge pixels where two rasterisers may disagree), and the mean difference must stay
/// under 0.5 levels.
fn close(a: &[u8], b: &[u8]) -> Result<(), String> {
    assert_eq!(a.len(), b.len());
    let pixels = a.len() / 4;
    let far = a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| (0..3).any(|c| p[c].abs_diff(q[c]) > 8)).count();
    let mean = a.iter().zip(b).map(|(x, y)| f64::from(x.abs_diff(*y))).sum::<f64>() / a.len() as f64;
    let frac = far as f64 / pixels as f64;
    if frac <= 0.002 && mean <= 0.5 {
        Ok(())
    } else {
        Err(format!(
            "{:.2} % of pixels differ by more than 8 levels, mean difference {mean:.2}",
            frac * 100.0
        ))
    }
}

const CASES: &[((u32, u32), [f32; 3])] = &[
    ((200, 200), [0.0, 0.0, 0.0]),
    ((200, 200), [30.0, 40.0, 0.0]),
    ((200, 200), [10.0, 20.0, 30.0]),
    ((240, 160), [90.0, 45.0, 180.0]),
    ((160, 240), [358.0, 2.0, 130.0]),
    ((300, 300), [45.0, 45.0, 45.0]),
    ((123, 77), [200.0, 300.0, 17.0]),
];

#[test]
#[cfg_attr(
    not(all(frames_mesa, frames_egl)),
    ignore = "needs the Mesa oracle (a C compiler, libosmesa6-dev) and EGL (libegl1 libegl-mesa0 libgl1-mesa-dri): apt-get install"
)]
fn offscreen_pixels_match_fixed_function_mesa() {
    let oracle = support::oracles_here();
    let mut identical = 0;
    for &(size, theta) in CASES {
        let (a, b) = (ours(size, theta).unwrap(), reference(&oracle.cube_ref, size, theta, ""));
        close(&a, &b).unwrap_or_else(|e| panic!("{size:?} {theta:?}: {e}"));
        let differing = a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p != q).count();
        eprintln!("{size:?} {theta:?}: {differing} of {} pixels not identical", a.len() / 4);
        identical += usize::from(differing == 0);
    }
    eprintln!("{identical} of {} renders identical to Mesa's, pixel for pixel", CASES.len());
}

/// The lecture's display callback calls `glClear(GL_COLOR_BUFFER_BIT GL_DEPTH_BUFFER_BIT)`,
/// which does not compile: the `|` is missing. Both buffers must be cleared — with a stale
/// depth buffer the second frame is drawn behind the first one's cube. Two frames rendered
/// in one context must each match Mesa's, and the second must be exactly the frame rendered
/// alone in a fresh context.
#[test]
#[cfg_attr(
    not(all(frames_mesa, frames_egl)),
    ignore = "needs the Mesa oracle (a C compiler, libosmesa6-dev) and EGL (libegl1 libegl-mesa0 libgl1-mesa-dri): apt-get install"
)]
fn lecture_mistake_glclear_clears_both_buffers() {
    let oracle = support::oracles_here();
    let size = (200, 200);
    let (first, second) = ([0.0, 0.0, 0.0], [150.0, 60.0, 10.0]);
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_spincube"));
    cmd.args(["--headless", "--raw", "--size", "200x200", "--angles", "0,0,0", "--angles", "150,60,10"]);
    let both = rgba(cmd).unwrap();
    let frame = (size.0 * size.1 * 4) as usize;
    assert_eq!(both.len(), 2 * frame);
    close(&both[..frame], &reference(&oracle.cube_ref, size, first, "")).expect("first frame");
    close(&both[frame..], &reference(&oracle.cube_ref, size, second, "")).expect("second frame");
    assert!(both[frame..] == ours(size, second).unwrap()[..], "the first frame left something behind");
}

#[test]
#[cfg_attr(
    not(all(frames_mesa, frames_egl)),
    ignore = "needs the Mesa oracle (a C compiler, libosmesa6-dev) and EGL (libegl1 libegl-mesa0 libgl1-mesa-dri): apt-get install"
)]
fn a_wrong_cube_fails_the_comparison() {
    let oracle = support::oracles_here();
    let wrong = [
        ("sign", (200, 200), [30.0, 40.0, 20.0]),
        ("order", (200, 200), [30.0, 40.0, 20.0]),
        ("colour", (200, 200), [10.0, 20.0, 0.0]),
        ("aspect", (240, 160), [30.0, 40.0, 20.0]),
    ];
    for (variant, size, theta) in wrong {
        let (a, b) = (ours(size, theta).unwrap(), reference(&oracle.cube_ref, size, theta, variant));
        let verdict = close(&a, &b);
        assert!(verdict.is_err(), "a cube with the wrong {variant} passed the comparison");
        eprintln!("wrong {variant}: {}", verdict.unwrap_err());
    }
}
