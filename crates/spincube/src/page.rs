//! The page's address parameters: `?angles=30,45,60&paused=1&size=500x500` draws a fixed
//! picture; `axis=x|y|z` (or 0, 1, 2) and `tps=N` (ticks per second) set the spin, as the
//! native program's `--axis` and `--tps` do.

use crate::values;

/// What the address asks for; the defaults are those of the native program.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Start angles about x, y and z, in degrees.
    pub angles: [f32; 3],
    /// The axis that spins first: 0 = x, 1 = y, 2 = z.
    pub axis: usize,
    /// Start paused.
    pub paused: bool,
    /// The canvas size in pixels.
    pub size: (u32, u32),
    /// Ticks per second, 2° each.
    pub tps: u32,
}

impl Default for Params {
    fn default() -> Self {
        Self { angles: [0.0; 3], axis: 2, paused: false, size: (500, 500), tps: 60 }
    }
}

/// The most ticks per second the page takes, as `--tps` does.
pub const MAX_TPS: u32 = 10_000;

impl Params {
    /// Reads a query string (`location.search`, with or without its `?`). An unknown name or a
    /// bad value is an error that names it and the accepted forms; an empty value is the
    /// default.
    ///
    /// ```
    /// use spincube::page::Params;
    ///
    /// let p = Params::from_query("?angles=30,45,60&paused=1&size=500x400")?;
    /// assert_eq!((p.angles, p.paused, p.size, p.axis), ([30.0, 45.0, 60.0], true, (500, 400), 2));
    /// // As a browser may encode it:
    /// assert_eq!(Params::from_query("angles=30%2C45%2C60")?.angles, [30.0, 45.0, 60.0]);
    /// assert!(Params::from_query("?size=0x5").unwrap_err().contains("each side 1 to 8192"));
    /// assert!(Params::from_query("?spin=1").unwrap_err().contains("unknown parameter"));
    /// # Ok::<(), String>(())
    /// ```
    pub fn from_query(query: &str) -> Result<Self, String> {
        let mut p = Self::default();
        let query = query.strip_prefix('?').unwrap_or(query);
        for pair in query.split('&').filter(|s| !s.is_empty()) {
            let (name, value) = pair.split_once('=').unwrap_or((pair, ""));
            let (name, value) = (decode(name)?, decode(value)?);
            if value.is_empty() {
                continue;
            }
            match name.as_str() {
                "angles" => p.angles = values::angles(&value).map_err(|e| format!("angles: {e}"))?,
                "size" => p.size = values::size(&value).map_err(|e| format!("size: {e}"))?,
                "paused" => {
                    p.paused = match value.as_str() {
                        "1" | "true" | "yes" => true,
                        "0" | "false" | "no" => false,
                        _ => return Err(format!("paused: {value:?}: give 1 or 0")),
                    }
                }
                "axis" => {
                    p.axis = match value.as_str() {
                        "x" | "0" => 0,
                        "y" | "1" => 1,
                        "z" | "2" => 2,
                        _ => return Err(format!("axis: {value:?}: give x, y or z")),
                    }
                }
                "tps" => {
                    p.tps = value
                        .parse()
                        .ok()
                        .filter(|n| (1..=MAX_TPS).contains(n))
                        .ok_or_else(|| format!("tps: {value:?}: give a whole number 1 to {MAX_TPS}"))?
                }
                _ => {
                    return Err(format!(
                        "unknown parameter {name:?}: the page takes angles, paused, size, axis and tps"
                    ));
                }
            }
        }
        Ok(p)
    }
}

/// `application/x-www-form-urlencoded` decoding: `+` is a space, `%XX` a byte.
fn decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' => {
                let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
                let byte = hex.and_then(|h| u8::from_str_radix(h, 16).ok());
                out.push(byte.ok_or_else(|| format!("{s:?}: a % not followed by two hex digits"))?);
                i += 2;
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| format!("{s:?} is not UTF-8 once decoded"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_empty_values() {
        assert_eq!(Params::from_query(""), Ok(Params::default()));
        assert_eq!(Params::from_query("?"), Ok(Params::default()));
        assert_eq!(Params::from_query("?angles=&paused="), Ok(Params::default()));
    }

    #[test]
    fn every_parameter() {
        let p = Params::from_query("axis=x&tps=30&paused=0&angles=1.5,-2,370").unwrap();
        assert_eq!(
            p,
            Params { angles: [1.5, -2.0, 370.0], axis: 0, paused: false, size: (500, 500), tps: 30 }
        );
        assert_eq!(Params::from_query("axis=1").unwrap().axis, 1);
        assert_eq!(Params::from_query("angles=1+,2,3").unwrap().angles, [1.0, 2.0, 3.0]);
    }

    #[test]
    fn bad_values_say_what_is_accepted() {
        for (q, says) in [
            ("angles=1,2", "three numbers"),
            ("angles=1,nan,2", "finite"),
            ("size=big", "WxH"),
            ("paused=maybe", "1 or 0"),
            ("axis=w", "x, y or z"),
            ("tps=0", "1 to 10000"),
            ("tps=-3", "1 to 10000"),
            ("x=1", "unknown parameter \"x\""),
            ("angles=%zz", "two hex digits"),
            ("angles=%", "two hex digits"),
            ("angles=%ff", "not UTF-8"),
        ] {
            let e = Params::from_query(q).unwrap_err();
            assert!(e.contains(says), "{q}: {e}");
        }
    }
}
