// What the machine has for the tests that compare with real OpenGL, decided when the test
// crate is built, so that a test that cannot run is reported by cargo as *ignored*, with the
// reason, never as passed. Included by the build scripts of frames3d-cli and spincube.
//
// cfgs set: `frames_mesa` (the Mesa oracles can be had: given by FRAMES_GL_ORACLE and
// FRAMES_CUBE_ORACLE, or a C compiler and OSMesa's and GLU's headers to build them),
// `frames_egl` (an EGL with Mesa's driver for the offscreen renderer), `frames_xvfb` (Xvfb, xdotool
// and xwd for the window test).

use std::path::Path;

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(program).is_file()))
}

/// Whether any of `paths` exists; every one is watched, so installing it later reruns this.
fn any_exists(paths: &[&str]) -> bool {
    for p in paths {
        println!("cargo::rerun-if-changed={p}");
    }
    paths.iter().any(|p| Path::new(p).exists())
}

const LIB_DIRS: [&str; 3] = ["/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib"];

fn lib_exists(name: &str) -> bool {
    let paths: Vec<String> = LIB_DIRS.iter().map(|d| format!("{d}/{name}")).collect();
    any_exists(&paths.iter().map(String::as_str).collect::<Vec<_>>())
}

pub fn probe() {
    for cfg in ["frames_mesa", "frames_egl", "frames_xvfb"] {
        println!("cargo::rustc-check-cfg=cfg({cfg})");
    }
    println!("cargo::rerun-if-env-changed=FRAMES_GL_ORACLE");
    println!("cargo::rerun-if-env-changed=FRAMES_CUBE_ORACLE");
    println!("cargo::rerun-if-env-changed=PATH");
    let given = ["FRAMES_GL_ORACLE", "FRAMES_CUBE_ORACLE"]
        .iter()
        .all(|v| std::env::var_os(v).is_some_and(|p| Path::new(&p).is_file()));
    let buildable = (on_path("cc") || on_path("gcc"))
        && any_exists(&["/usr/include/GL/osmesa.h"])
        && any_exists(&["/usr/include/GL/glu.h"])
        && lib_exists("libOSMesa.so")
        && lib_exists("libGLU.so");
    if given || buildable {
        println!("cargo::rustc-cfg=frames_mesa");
    }
    if lib_exists("libEGL.so.1") && any_exists(&["/usr/share/glvnd/egl_vendor.d/50_mesa.json"]) {
        println!("cargo::rustc-cfg=frames_egl");
    }
    if on_path("Xvfb") && on_path("xdotool") && on_path("xwd") {
        println!("cargo::rustc-cfg=frames_xvfb");
    }
}
