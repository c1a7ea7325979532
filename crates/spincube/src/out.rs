//! Standard output that is closed under the program (`spincube … | head -c 100`): the program
//! ends quietly with the status a shell reports for one ended by SIGPIPE, never a panic.

use std::io::Write;

/// 128 + SIGPIPE (13): what a shell reports for a program ended by a closed pipe.
pub const CLOSED_STDOUT: u8 = 141;

/// Writes `line` and a newline to standard output, flushed; on a closed pipe the program ends
/// with [`CLOSED_STDOUT`]. Other write errors are reported on standard error and end it too.
pub fn line(line: &str) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{line}").and_then(|()| out.flush()) {
        failed(&e);
    }
}

/// Ends the program for an error writing standard output.
pub fn failed(e: &std::io::Error) -> ! {
    if e.kind() != std::io::ErrorKind::BrokenPipe {
        eprintln!("spincube: cannot write to standard output: {e}");
        std::process::exit(1);
    }
    std::process::exit(i32::from(CLOSED_STDOUT));
}
