//! The program's command line as a user meets it: `--help`, `--version`, a rejected value named
//! with the accepted range, and a standard output closed under it (status 141, no panic).

use std::process::{Command, Stdio};

fn spincube(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_spincube")).args(args).output().unwrap()
}

#[test]
fn help_version_and_rejected_values() {
    let help = spincube(&["--help"]);
    assert!(help.status.success());
    let text = String::from_utf8_lossy(&help.stdout);
    assert!(text.contains("--headless") && text.contains("each side 1 to 8192"), "{text}");
    let version = spincube(&["--version"]);
    assert_eq!(
        String::from_utf8_lossy(&version.stdout).trim(),
        format!("spincube {}", env!("CARGO_PKG_VERSION"))
    );
    for (args, says) in [
        (&["--size", "100000x100000"][..], "each side 1 to 8192 pixels"),
        (&["--tps", "0"], "1..=10000"),
        (&["--frobnicate"], "unexpected argument '--frobnicate'"),
        (&["--out", "a.png"], "need --headless"),
    ] {
        let out = spincube(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says) && !err.contains("panicked"), "{args:?}: {err}");
    }
}

fn with_closed_stdout(args: &[&str]) -> std::process::Output {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    Command::new(env!("CARGO_BIN_EXE_spincube"))
        .args(args)
        .stdout(writer)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
        .wait_with_output()
        .unwrap()
}

#[test]
fn a_closed_stdout_ends_help_quietly() {
    for args in [&["--help"][..], &["--version"]] {
        let out = with_closed_stdout(args);
        assert_eq!(out.status.code(), Some(141), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
        assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
    }
}

#[test]
#[cfg_attr(not(frames_egl), ignore = "needs EGL (libegl1 libegl-mesa0 libgl1-mesa-dri): apt-get install")]
fn a_closed_stdout_ends_a_rendering_quietly() {
    for args in
        [&["--headless", "--raw", "--size", "16x16"][..], &["--headless", "--bench", "3", "--size", "16x16"]]
    {
        let out = with_closed_stdout(args);
        assert_eq!(out.status.code(), Some(141), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
        assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
    }
}
