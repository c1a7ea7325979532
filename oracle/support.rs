// Shared by the test suites that compare with real OpenGL: finding (or building) the Mesa
// oracles, and skipping loudly where there is no Mesa. Included with `#[path]`.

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

/// Says loudly that `test` is skipped and why; under CI (unless `.ci/run` found no way to
/// install what is missing) it is a failure instead.
pub fn skip(test: &str, why: &str) {
    let msg = format!("SKIPPED {test}: {why}");
    if std::env::var_os("CI").is_some() && std::env::var_os("FRAMES_GL_ORACLE_UNAVAILABLE").is_none() {
        panic!("{msg} — CI must be able to run it");
    }
    eprintln!("\n*** {msg} ***\n");
}

/// The oracles, or `None` after [`skip`].
pub fn oracles_or_skip(test: &str) -> Option<Oracles> {
    match oracles() {
        Ok(o) => Some(o),
        Err(why) => {
            skip(test, &format!("no Mesa oracle ({why}); install libosmesa6-dev and libglu1-mesa-dev"));
            None
        }
    }
}
