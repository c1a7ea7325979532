//! `frames gl`'s parser and replay on arbitrary bytes: never a panic; the output of the
//! lines before a bad line is written before the error; a bad line's number is within the
//! script; the same script replays to the same bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;

use frames3d_gl::script as gl_script;

fuzz_target!(|data: &[u8]| {
    let mut first = Vec::new();
    let result = gl_script::replay(data, &mut first);
    // The string form, which the browser playground runs, prints the same bytes.
    if let Ok(text) = std::str::from_utf8(data) {
        let (out, r) = gl_script::run_str(text);
        assert_eq!(out.as_bytes(), &first[..], "run_str and replay differ");
        assert_eq!(r.err().map(|e| e.line), result.as_ref().err().map(|e| e.line));
    }
    let mut second = Vec::new();
    let again = gl_script::replay(data, &mut second);
    assert_eq!(first, second, "replay is not deterministic");
    match (result, again) {
        (Ok(a), Ok(b)) => assert!(a.is_ok() && b.is_ok(), "writing to a Vec failed"),
        (Err(a), Err(b)) => {
            assert_eq!((a.line, a.reason), (b.line, b.reason));
            let lines = data.split(|&b| b == b'\n').count();
            assert!(a.line >= 1 && a.line <= lines, "line {} of {lines}", a.line);
            // What was printed is whole lines, each a result of a line before the bad one.
            assert!(first.is_empty() || first.ends_with(b"\n"));
        }
        _ => panic!("the same script both failed and succeeded"),
    }
});
