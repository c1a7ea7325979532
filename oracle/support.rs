// Shared by the test suites that compare with real OpenGL: finding (or building) the Mesa
// oracles. Where there is no Mesa the tests are ignored, with the reason (`oracle/probe.rs`).
// Included with `#[path]`.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The two oracle programs.
#[derive(Clone, Debug)]
pub struct Oracles {
    pub gl_replay: PathBuf,
    pub cube_ref: PathBuf,
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// From `FRAMES_GL_ORACLE` / `FRAMES_CUBE_ORACLE` (set by `.ci/run`), or built here with
/// `oracle/build.sh`.
pub fn oracles() -> Result<Oracles, String> {
    static ORACLES: OnceLock<Result<Oracles, String>> = OnceLock::new();
    ORACLES
        .get_or_init(|| {
            if let (Some(g), Some(c)) =
                (std::env::var_os("FRAMES_GL_ORACLE"), std::env::var_os("FRAMES_CUBE_ORACLE"))
            {
                let o = Oracles { gl_replay: g.into(), cube_ref: c.into() };
                if o.gl_replay.is_file() && o.cube_ref.is_file() {
                    return Ok(o);
                }
                return Err(format!("{o:?} are not both files"));
            }
            let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
            let o = Oracles { gl_replay: dir.join("gl_replay"), cube_ref: dir.join("cube_ref") };
            let build = Command::new("bash")
                .arg(repo_root().join("oracle/build.sh"))
                .arg(&o.gl_replay)
                .arg(&o.cube_ref)
                .output();
            match build {
                Ok(out) if out.status.success() => Ok(o),
                Ok(out) => Err(format!(
                    "building the oracle failed: {}",
                    String::from_utf8_lossy(&out.stderr).trim()
                )),
                Err(e) => Err(format!("cannot run oracle/build.sh: {e}")),
            }
        })
        .clone()
}

/// The oracles; a failure if they cannot be had, since the test runs only where the build
/// script found what they need (`oracle/probe.rs`; elsewhere the test is ignored).
pub fn oracles_here() -> Oracles {
    oracles().unwrap_or_else(|why| panic!("no Mesa oracle although the build found OSMesa and GLU: {why}"))
}
