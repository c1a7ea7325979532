//! The `frames` command as a user meets it: `--help` and `--version`, bad arguments, bad input
//! bytes, and a standard output closed under it (never a panic, never lost output).

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn frames(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_frames"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&bytes);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn help_and_version() {
    let out = frames(&["--help"], b"");
    assert!(out.status.success());
    let help = text(&out.stdout);
    assert!(help.contains("lecture") && help.contains("gl") && help.contains("--version"), "{help}");
    let out = frames(&["--version"], b"");
    assert_eq!(text(&out.stdout).trim(), format!("frames {}", env!("CARGO_PKG_VERSION")));
    let out = frames(&["gl", "--help"], b"");
    assert!(text(&out.stdout).contains("lookat ex ey ez"), "{}", text(&out.stdout));
}

#[test]
fn a_bad_argument_says_so_with_status_2() {
    let out = frames(&["bogus"], b"");
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("unrecognized subcommand 'bogus'") && err.contains("--help"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn the_default_is_the_lecture() {
    let (bare, lecture) = (frames(&[], b""), frames(&["lecture"], b""));
    assert!(bare.status.success());
    assert_eq!(bare.stdout, lecture.stdout);
    assert!(text(&bare.stdout).starts_with("C = T(4,5,6) R(45°, (1,2,3)) T(-4,-5,-6)"));
}

#[test]
fn invalid_utf8_is_a_numbered_bad_line_after_the_output_before_it() {
    let out = frames(&["gl"], b"identity\nprint\n# caf\xE9\nprint\n");
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(text(&out.stdout).lines().count(), 2, "the first print's output");
    let err = text(&out.stderr);
    assert!(err.starts_with("frames gl: line 3: invalid UTF-8"), "{err}");
}

#[test]
fn a_byte_order_mark_is_skipped_and_a_long_bad_line_cut() {
    let out = frames(&["gl"], b"\xEF\xBB\xBFprint\n");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let long = format!("rotate {}\n", "9".repeat(10_000_000));
    let out = frames(&["gl"], long.as_bytes());
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stderr.len() < 300, "{} bytes of stderr", out.stderr.len());
}

/// Each command with its standard output a pipe whose reader has gone: it stops quietly with
/// 141, the status of a program ended by SIGPIPE, with nothing on stderr.
#[test]
fn a_closed_stdout_ends_it_quietly() {
    for (args, input) in [
        (&["lecture"][..], &b""[..]),
        (&[], b""),
        (&["--help"], b""),
        (&["--version"], b""),
        (&["gl"], &b"print\n"[..]),
    ] {
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let mut child = Command::new(env!("CARGO_BIN_EXE_frames"))
            .args(args)
            .stdin(Stdio::piped())
            .stdout(writer)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        child.stdin.take().unwrap().write_all(input).unwrap();
        let out = child.wait_with_output().unwrap();
        assert_eq!(out.status.code(), Some(141), "{args:?}: {}", text(&out.stderr));
        assert!(out.stderr.is_empty(), "{args:?}: {}", text(&out.stderr));
    }
}
