//! The real window, under Xvfb: start the program, click the left, middle and right buttons
//! with xdotool (XTEST events, which winit sees as real input), and check from the program's
//! log that the axis follows and the cube spins; screenshots of the screen must change as it
//! spins; a key press quits. And with no display at all, the program must say so in one line.
//! Where Xvfb or xdotool is missing, the build script says so and the window test is reported
//! as ignored, with the reason (`oracle/probe.rs`).

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{self, Receiver};
use std::time::{Duration, Instant};

/// Kills the child when dropped, so a failing test leaves no program running.
struct Guard(Child);

impl Drop for Guard {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Xvfb, stopped with SIGTERM when dropped, so that it removes its lock file and socket (a
/// SIGKILL leaves both behind, and enough of them once used up every display this test tried).
struct XServer(Child);

impl Drop for XServer {
    fn drop(&mut self) {
        let _ = Command::new("kill").args(["-TERM", &self.0.id().to_string()]).status();
        let deadline = Instant::now() + Duration::from_secs(5);
        while Instant::now() < deadline {
            if let Ok(Some(_)) = self.0.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts Xvfb on a display it chooses itself (`-displayfd`: it skips displays in use and
/// clears stale locks) and returns it with `":N"` once it accepts connections.
fn start_xvfb() -> Option<(XServer, String)> {
    let mut child = Command::new("Xvfb")
        .args(["-displayfd", "1", "-screen", "0", "640x480x24", "-nolisten", "tcp"])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    let stdout = child.stdout.take()?;
    let server = XServer(child);
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let mut lines = BufReader::new(stdout).lines();
        if let Some(Ok(line)) = lines.next() {
            let _ = tx.send(line);
        }
        // Keep the pipe open and drained while the server runs.
        for _ in lines {}
    });
    let n: u32 = rx.recv_timeout(Duration::from_secs(10)).ok()?.trim().parse().ok()?;
    Some((server, format!(":{n}")))
}

fn lines_of(child: &mut Child) -> Receiver<String> {
    let (tx, rx) = mpsc::channel();
    let stdout = child.stdout.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    rx
}

/// Waits for a log line satisfying `pred`; panics with what came instead.
fn wait_for(rx: &Receiver<String>, what: &str, pred: impl Fn(&str) -> bool) -> String {
    let deadline = Instant::now() + Duration::from_secs(20);
    let mut seen = Vec::new();
    while let Some(left) = deadline.checked_duration_since(Instant::now()) {
        match rx.recv_timeout(left) {
            Ok(line) if pred(&line) => return line,
            Ok(line) => seen.push(line),
            Err(_) => break,
        }
    }
    panic!("no log line {what}; the program said:\n{}", seen.join("\n"));
}

fn xdotool(display: &str, args: &[&str]) {
    let status = Command::new("xdotool").args(args).env("DISPLAY", display).status().unwrap();
    assert!(status.success(), "xdotool {args:?} failed");
}

fn screenshot(display: &str) -> Option<Vec<u8>> {
    let out = Command::new("xwd").args(["-root", "-silent"]).env("DISPLAY", display).output().ok()?;
    out.status.success().then_some(out.stdout)
}

fn theta_of(line: &str) -> [f32; 3] {
    let v: Vec<f32> = line.split_whitespace().skip(3).map(|t| t.parse().unwrap()).collect();
    [v[0], v[1], v[2]]
}

#[test]
#[cfg_attr(not(frames_xvfb), ignore = "needs Xvfb, xdotool and xwd: apt-get install xvfb xdotool x11-apps")]
fn window_under_xvfb_follows_the_mouse_and_spins() {
    let (_xvfb, display) = start_xvfb().expect("Xvfb is installed but did not start");
    let mut child = Command::new(env!("CARGO_BIN_EXE_spincube"))
        .args(["--log", "--size", "300x300"])
        .env("DISPLAY", &display)
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let rx = lines_of(&mut child);
    let mut program = Guard(child);

    let window = wait_for(&rx, "naming the window", |l| l.starts_with("window "));
    let id = window.trim_start_matches("window ").to_owned();
    wait_for(&rx, "about the first frame", |l| l.starts_with("first frame"));

    // The lecture's mouse callback: left, middle, right select x, y, z.
    for (button, axis) in [("1", "axis x"), ("2", "axis y"), ("3", "axis z"), ("1", "axis x")] {
        xdotool(&display, &["mousemove", "--window", &id, "150", "150", "click", button]);
        let line = wait_for(&rx, &format!("for button {button}"), |l| l.starts_with("button "));
        assert!(line.contains(axis), "button {button} gave {line:?}, not {axis}");
    }

    // The idle callback: theta[0] (axis x) grows, 2° per tick.
    let a = theta_of(&wait_for(&rx, "about ticks", |l| l.starts_with("tick ")));
    let b = theta_of(&wait_for(&rx, "about more ticks", |l| l.starts_with("tick ")));
    let grown = (b[0] - a[0]).rem_euclid(360.0);
    assert!(grown > 0.0 && grown % 2.0 == 0.0, "theta went from {a:?} to {b:?}");

    // What the screen shows changes as the cube spins.
    let s1 = screenshot(&display).expect("xwd took no screenshot");
    std::thread::sleep(Duration::from_millis(300));
    let s2 = screenshot(&display).expect("xwd took no screenshot");
    assert_ne!(s1, s2, "two screenshots 0.3 s apart are the same: the cube is not spinning");

    // A key quits: focus the window and press q.
    xdotool(&display, &["windowfocus", "--sync", &id]);
    xdotool(&display, &["key", "q"]);
    let deadline = Instant::now() + Duration::from_secs(10);
    loop {
        if let Some(status) = program.0.try_wait().unwrap() {
            assert!(status.success(), "spincube exited with {status}");
            break;
        }
        assert!(Instant::now() < deadline, "q did not quit the program");
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn without_a_display_it_says_so_and_fails() {
    let out = Command::new(env!("CARGO_BIN_EXE_spincube"))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "it exited successfully with no display");
    assert_eq!(stderr.trim().lines().count(), 1, "more than one line: {stderr}");
    assert!(stderr.contains("--headless"), "no hint at --headless: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}
