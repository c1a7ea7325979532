//! `frames gl` against real OpenGL: the Mesa oracle (`oracle/gl_replay.c`, OSMesa) runs the
//! same scripts with the real `gl*`/`glu*` calls, and the outputs must be identical, byte for
//! byte — every matrix element to the bit, every error, every depth.
//!
//! The oracle comes from `FRAMES_GL_ORACLE` (set by `.ci/run`, which installs Mesa and builds
//! it); without it the test builds it with `oracle/build.sh` (see `oracle/support.rs`). Where no
//! Mesa can be had, the build script says so and the tests are reported as ignored, with the
//! reason (`oracle/probe.rs`).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

#[path = "../../../oracle/support.rs"]
mod support;

/// The oracle (the tests that call this run only where it can be had).
fn oracle() -> PathBuf {
    support::oracles_here().gl_replay
}

fn run(program: &Path, args: &[&str], script: &str) -> (String, String, i32) {
    let mut child = Command::new(program)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {}: {e}", program.display()));
    let mut stdin = child.stdin.take().unwrap();
    let script = script.to_owned();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(script.as_bytes());
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
        out.status.code().unwrap_or(-1),
    )
}

fn frames_gl(script: &str) -> (String, String, i32) {
    run(Path::new(env!("CARGO_BIN_EXE_frames")), &["gl"], script)
}

/// Runs `script` through both and panics with a readable report at the first difference.
fn assert_same(oracle: &Path, name: &str, script: &str) {
    let (ours, our_err, our_code) = frames_gl(script);
    let (theirs, their_err, their_code) = run(oracle, &[], script);
    assert_eq!(their_code, 0, "{name}: the oracle failed: {their_err}");
    assert_eq!(our_code, 0, "{name}: frames gl failed: {our_err}");
    if ours != theirs {
        let (a, b): (Vec<&str>, Vec<&str>) = (ours.lines().collect(), theirs.lines().collect());
        let i = a.iter().zip(&b).position(|(x, y)| x != y).unwrap_or(a.len().min(b.len()));
        panic!(
            "{name}: output differs at line {} of the output\n  frames: {}\n  mesa:   {}\nscript:\n{script}",
            i + 1,
            a.get(i).unwrap_or(&"<end>"),
            b.get(i).unwrap_or(&"<end>")
        );
    }
}

/// Hand-written edge cases, each a script of its own.
const EDGE_CASES: &[(&str, &str)] = &[
    (
        "lecture example",
        "mode modelview\nidentity\ntranslate 4 5 6\nrotate 45 1 2 3\ntranslate -4 -5 -6\nprint\n",
    ),
    ("spinning cube display", "identity\nrotate 30 1 0 0\nrotate 42 0 1 0\nrotate 358 0 0 1\nprint\n"),
    ("zero axis", "rotate 30 0 0 0\nprint\nrotate 0 1 0 0\nprint\n"),
    (
        "tiny axes around Mesa's 1e-4 threshold",
        "rotate 30 0.0001 0 0.00000001\nprint\nrotate 30 0.00005 0.00005 0.00005\nprint\nrotate 30 0.0001 0.0000001 0\nprint\nrotate 30 0.00006 0.00006 0.00006\nprint\nrotate 30 1e-30 1e-30 0\nprint\n",
    ),
    (
        "axis-aligned and negative axes",
        "rotate 33 1 0 0\nprint\nrotate 33 -2 0 0\nprint\nrotate 33 0 5 0\nprint\nrotate 33 0 -1 0\nprint\nrotate 33 0 0 3\nprint\nrotate 33 0 0 -1\nprint\nrotate 33 -0 -0 1\nprint\nrotate 33 1 1 0\nprint\n",
    ),
    (
        "right angles",
        "rotate 90 0 0 1\nprint\nrotate 180 0 0 1\nprint\nrotate 270 1 0 0\nprint\nrotate 360 0 1 0\nprint\nrotate -90 1 1 1\nprint\nrotate 180 1 2 3\nprint\nrotate 720.5 0 1 0\nprint\nrotate 1e10 0 0 1\nprint\n",
    ),
    (
        "modelview overflow and underflow",
        "push\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\ndepth\nerror\npush\nerror\ntranslate 1 0 0\npush\ndepth\nprint\npop\npop\ndepth\nerror\n",
    ),
    (
        "projection overflow and underflow",
        "mode projection\npop\nerror\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\ndepth\nerror\n",
    ),
    (
        "texture overflow and underflow",
        "mode texture\npop\nerror\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\ndepth\nerror\nscale 2 2 2\nprint\npop\nprint\n",
    ),
    (
        "program matrices",
        "mode matrix0\nrotate 10 1 0 0\npush\npush\npush\npush\ndepth\nerror\nmode matrix7\nprint\ndepth\nmode 0x88C3\ntranslate 1 2 3\nprint\nmode matrix0\nprint\n",
    ),
    ("the first error is kept", "pop\nmode 7\nfrustum 0 0 0 0 0 0\nerror\nerror\n"),
    (
        "invalid frustum",
        "frustum -1 1 -1 1 0 10\nerror\nfrustum -1 1 -1 1 1 -10\nerror\nfrustum -1 1 -1 1 -1 10\nerror\nfrustum 1 1 -1 1 1 10\nerror\nfrustum -1 1 2 2 1 10\nerror\nfrustum -1 1 -1 1 5 5\nerror\nfrustum -1 1 -1 1 1 1.00000001\nprint\nfrustum 1 1.00000001 -1 1 1 10\nerror\nprint\nfrustum -1 1 -1 1 1e-50 10\nerror\n",
    ),
    (
        "invalid ortho",
        "ortho 1 1 -1 1 -1 1\nerror\northo -1 1 3 3 -1 1\nerror\northo -1 1 -1 1 2 2\nerror\northo -1 1 -1 1 2 2.000000001\nerror\northo -2 2 -2 2 -10 10\nprint\northo -1 1 -1 1 1 -1\nprint\n",
    ),
    (
        "degenerate perspective",
        "perspective 0 1 1 10\nprint\nperspective 360 1 1 10\nprint\nperspective 60 0 1 10\nprint\nperspective 60 1 5 5\nprint\nperspective 180 1 1 10\nprint\nperspective 60 -1 1 10\nprint\nperspective 60 1.5 0 10\nprint\nperspective 60 1.5 -1 10\nprint\n",
    ),
    (
        "degenerate look-at",
        "lookat 1 2 3 1 2 3 0 1 0\nprint\nidentity\nlookat 0 0 0 0 5 0 0 1 0\nprint\nidentity\nlookat 0 0 5 0 0 0 0 0 0\nprint\nidentity\nlookat 0 0 0 0 0 -1 0 1 0\nprint\nidentity\nlookat 3 4 5 0 0 0 0 1 0\nprint\n",
    ),
    (
        "bad enums",
        "mode 0\nerror\nmode 0x1703\nerror\nmode 0x84C0\nerror\ndepth\nmode 0x84C7\nerror\nmode 0x84C8\nerror\nmode 0x88C8\nerror\nmode 0xFFFFFFFF\nerror\nmode texture\nmode texture\nerror\nmode modelview\nerror\n",
    ),
    (
        "load compares bytes, mult skips the identity",
        "load 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nrotate 90 0 0 1\nprint\nidentity\nload 1 -0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nrotate 90 0 0 1\nprint\nidentity\nmult 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nrotate 90 0 0 1\nprint\n",
    ),
    (
        "signs of zero: 3x4 and 4x4 kernels",
        "scale -1 1 1\nrotate 90 0 0 1\nprint\nidentity\nfrustum -1 1 -1 1 1 10\nidentity\nscale -1 -1 1\nrotate 90 1 0 0\nprint\nidentity\nload 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1.0000001\nidentity\nscale -1 1 -1\nrotate 30 0 1 0\nprint\n",
    ),
    (
        "push analyses: flags rewritten from the contents",
        "load -1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\npush\nrotate 90 0 0 1\nprint\npop\nrotate 90 0 0 1\nprint\nreset\nscale 0 1 1\npush\nrotate 90 0 1 0\nprint\nreset\nload 2 0 0 0 0 2 0 0 0 0 2 0 1 2 3 1\npush\nrotate 90 1 0 0\nprint\nreset\nmult 0 1 0 0 -1 0 0 0 0 0 1 0 0 0 0 1\npush\nscale -1 -1 -1\nrotate 90 0 0 1\nprint\n",
    ),
    (
        "double entry points",
        "translated 0.1 0.2 0.3\nrotated 33.3333333333 1 2 3\nscaled 1e-3 2.5 -1\nmultd 1 0 0 0 0 1 0 0 0 0 1 0 0.1 0.2 0.3 1\nprint\nloadd 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1 1.1 1.2 1.3 1.4 1.5 1.6\nprint\n",
    ),
    (
        "non-finite input",
        "rotate nan 1 0 0\nprint\nreset\ntranslate inf 0 0\nprint\nreset\nscale 1e30 1e30 1e30\nscale 1e30 1 1\nprint\nreset\nrotate 30 inf 0 0\nprint\nreset\nfrustum -1 1 -1 1 1 1e40\nprint\n",
    ),
    (
        "the book's reshape",
        "mode projection\nidentity\northo -2 2 -1.5 1.5 -10 10\nprint\nmode modelview\nidentity\nrotate 2 0 0 1\nprint\ndepth\n",
    ),
];

#[test]
#[cfg_attr(
    not(frames_mesa),
    ignore = "needs the Mesa oracles: a C compiler and libosmesa6-dev libglu1-mesa-dev (apt-get install)"
)]
fn edge_cases_match_mesa() {
    let oracle = oracle();
    for (name, script) in EDGE_CASES {
        assert_same(&oracle, name, script);
    }
}

#[test]
#[cfg_attr(
    not(frames_mesa),
    ignore = "needs the Mesa oracles: a C compiler and libosmesa6-dev libglu1-mesa-dev (apt-get install)"
)]
fn script_errors_stop_both_with_status_2() {
    let oracle = oracle();
    for bad in
        ["print\nrotate 1 2\nprint\n", "print\nfrobnicate\n", "mode sideways\n", "translate 1 2 0x10\n"]
    {
        let (ours, our_err, code) = frames_gl(bad);
        let (theirs, _, their_code) = run(&oracle, &[], bad);
        assert_eq!((code, their_code), (2, 2), "{bad:?}");
        assert_eq!(ours, theirs, "{bad:?}");
        assert!(our_err.contains("line "), "{our_err}");
    }
}

/// xorshift64*: reproducible without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<'a>(&mut self, xs: &[&'a str]) -> &'a str {
        xs[self.below(xs.len() as u64) as usize]
    }

    /// A number as a script would write it: all kinds, weighted towards the ordinary.
    fn number(&mut self) -> String {
        match self.below(20) {
            0..=5 => format!("{}", (self.unit() * 20.0 - 10.0) as f32),
            6..=7 => format!("{}", self.below(11) as i64 - 5),
            8 => self
                .pick(&["0", "-0", "1", "-1", "0.5", "2", "90", "180", "45", "30", "360", "-90"])
                .to_owned(),
            9 => format!("{}", self.unit() * 2000.0 - 1000.0), // an f64 with 17 digits
            10 => format!("{}", ((self.unit() - 0.5) * 1e-3) as f32),
            11 => self.pick(&["0.0001", "0.00009999", "0.00010001", "1e-30", "1e-40", "1e-5"]).to_owned(),
            12 => self.pick(&["1e10", "1e20", "3e38", "-1e15", "65504"]).to_owned(),
            13 => format!("{}", (self.unit() * 2.0 - 1.0) as f32),
            _ => format!("{}", ((self.unit() * 2.0 - 1.0) * 5.0) as f32),
        }
    }

    fn numbers(&mut self, n: usize) -> String {
        (0..n).map(|_| self.number()).collect::<Vec<_>>().join(" ")
    }

    fn axis(&mut self) -> String {
        match self.below(6) {
            0 => self
                .pick(&["1 0 0", "0 1 0", "0 0 1", "-1 0 0", "0 -1 0", "0 0 -1", "0 0 0", "-0 0 5"])
                .to_owned(),
            1 => format!("{} 0 0", self.number()),
            2 => format!("0 {} {}", self.number(), self.pick(&["0", "-0"])),
            _ => self.numbers(3),
        }
    }

    fn matrix(&mut self) -> String {
        match self.below(4) {
            0 => "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1".to_owned(),
            1 => {
                let m: Vec<String> = (0..12).map(|_| self.number()).collect();
                format!(
                    "{} {} {} 0 {} {} {} 0 {} {} {} 0 {} {} {} 1",
                    m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11]
                )
            }
            2 => {
                // A rotation-and-shift with exact zeros in it.
                let (a, b) = (self.number(), self.number());
                format!("0 {a} 0 0 -1 0 0 0 0 0 {b} 0 0 0 0 1")
            }
            _ => self.numbers(16),
        }
    }

    fn command(&mut self) -> String {
        match self.below(40) {
            0..=5 => format!("translate {}", self.numbers(3)),
            6..=11 => format!("rotate {} {}", self.number(), self.axis()),
            12..=14 => match self.below(3) {
                0 => {
                    let s = self.number();
                    format!("scale {s} {s} {s}")
                }
                _ => format!("scale {}", self.numbers(3)),
            },
            15..=18 => "push".to_owned(),
            19..=21 => "pop".to_owned(),
            22..=23 => {
                let m = self.pick(&[
                    "modelview",
                    "modelview",
                    "projection",
                    "projection",
                    "texture",
                    "matrix0",
                    "matrix5",
                    "0x1701",
                    "5888",
                    "0x84C0",
                    "0x84C9",
                    "0x1703",
                    "0",
                    "0x88C7",
                    "0x88C8",
                ]);
                format!("mode {m}")
            }
            24 => "identity".to_owned(),
            25 => format!("load {}", self.matrix()),
            26 => format!("mult {}", self.matrix()),
            27 => {
                let (l, r, b, t) = (self.number(), self.number(), self.number(), self.number());
                let (n, f) = match self.below(3) {
                    0 => (self.number(), self.number()),
                    _ => (format!("{}", self.unit() * 2.0 + 0.01), format!("{}", self.unit() * 100.0 + 3.0)),
                };
                let cmd = self.pick(&["frustum", "ortho"]);
                format!("{cmd} {l} {r} {b} {t} {n} {f}")
            }
            28 => format!(
                "perspective {} {} {} {}",
                self.pick(&["60", "90", "45", "0", "180", "1", "179.9"]),
                self.number(),
                self.number(),
                self.number()
            ),
            29 => format!("lookat {}", self.numbers(9)),
            30 => format!("translated {}", self.numbers(3)),
            31 => format!("rotated {} {}", self.number(), self.axis()),
            32 => format!("scaled {}", self.numbers(3)),
            33 => format!("{} {}", self.pick(&["multd", "loadd"]), self.matrix()),
            34 => "error".to_owned(),
            35 => "depth".to_owned(),
            _ => "print".to_owned(),
        }
    }

    fn script(&mut self) -> String {
        let n = 3 + self.below(40) as usize;
        let mut s = String::new();
        for _ in 0..n {
            s.push_str(&self.command());
            s.push('\n');
        }
        s.push_str("print\ndepth\n");
        s
    }
}

#[test]
#[cfg_attr(
    not(frames_mesa),
    ignore = "needs the Mesa oracles: a C compiler and libosmesa6-dev libglu1-mesa-dev (apt-get install)"
)]
fn ten_thousand_random_scripts_match_mesa() {
    let oracle = oracle();
    let seed: u64 =
        std::env::var("FRAMES_GL_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x5eed_f4a3_e500_0001);
    let count: usize = std::env::var("FRAMES_GL_SCRIPTS").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let mut rng = Rng(seed);
    let scripts: Vec<String> = (0..count).map(|_| rng.script()).collect();

    // All scripts in one run of each program, a fresh context for each (`reset`) …
    let batch: String = scripts.iter().map(|s| format!("reset\n{s}")).collect();
    let (ours, our_err, code) = frames_gl(&batch);
    assert_eq!(code, 0, "frames gl failed: {our_err}");
    let (theirs, their_err, their_code) = run(&oracle, &[], &batch);
    assert_eq!(their_code, 0, "the oracle failed: {their_err}");
    if ours != theirs {
        // … and on a difference, each script alone to find and report the first one.
        for (i, s) in scripts.iter().enumerate() {
            assert_same(&oracle, &format!("random script {i} (seed {seed:#x})"), s);
        }
        panic!("the batch differs but no single script does (seed {seed:#x})");
    }
    let printed = ours.lines().filter(|l| l.starts_with("M ")).count();
    eprintln!("{count} random scripts (seed {seed:#x}): {printed} matrices identical to Mesa");
    assert!(printed >= count, "every script prints at least once");
}
