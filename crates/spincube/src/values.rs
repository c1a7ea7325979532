//! The values the program reads, on its command line and in the page's address alike:
//! angles, sizes and colours, each checked where it is read, a rejected one named with the
//! forms that are accepted.

/// The largest window or picture side: the size of the largest renderbuffer every driver
/// this program meets allows (llvmpipe's is 16384; 8192 keeps a frame under 256 MiB).
pub const MAX_SIDE: u32 = 8192;

/// A colour: a name (white, black, gray, or one of the cube's colours), `#rrggbb`, or `r,g,b`
/// with each in 0…1.
///
/// ```
/// use spincube::values::colour;
/// assert_eq!(colour("#ff0000"), Ok([1.0, 0.0, 0.0]));
/// assert_eq!(colour("0.5,0.5,0.5"), Ok([0.5; 3]));
/// assert!(colour("purple").unwrap_err().contains("#rrggbb"));
/// ```
pub fn colour(s: &str) -> Result<[f32; 3], String> {
    let named = match s {
        "white" => Some([1.0, 1.0, 1.0]),
        "black" => Some([0.0, 0.0, 0.0]),
        "gray" | "grey" => Some([0.5, 0.5, 0.5]),
        "red" => Some([1.0, 0.0, 0.0]),
        "green" => Some([0.0, 1.0, 0.0]),
        "blue" => Some([0.0, 0.0, 1.0]),
        "yellow" => Some([1.0, 1.0, 0.0]),
        "cyan" => Some([0.0, 1.0, 1.0]),
        "magenta" => Some([1.0, 0.0, 1.0]),
        _ => None,
    };
    if let Some(c) = named {
        return Ok(c);
    }
    if let Some(hex) = s.strip_prefix('#')
        && hex.len() == 6
        && let Ok(v) = u32::from_str_radix(hex, 16)
    {
        return Ok([(v >> 16) as f32 / 255.0, ((v >> 8) & 0xff) as f32 / 255.0, (v & 0xff) as f32 / 255.0]);
    }
    let parts: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| colour_forms(s))?;
    match parts[..] {
        [r, g, b] if [r, g, b].iter().all(|c| (0.0..=1.0).contains(c)) => Ok([r, g, b]),
        _ => Err(colour_forms(s)),
    }
}

fn colour_forms(s: &str) -> String {
    format!(
        "{s:?} is no colour: give a name (white, black, gray, red, green, blue, yellow, cyan, magenta), #rrggbb, or r,g,b with each in 0..1"
    )
}

/// Three angles in degrees, `A,B,C`, each finite.
///
/// ```
/// use spincube::values::angles;
/// assert_eq!(angles("30,45,60"), Ok([30.0, 45.0, 60.0]));
/// assert!(angles("1,2").unwrap_err().contains("three numbers"));
/// assert!(angles("1,inf,2").is_err());
/// ```
pub fn angles(s: &str) -> Result<[f32; 3], String> {
    let a: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{s:?}: {e}; give three numbers A,B,C (degrees)"))?;
    match a[..] {
        [x, y, z] if a.iter().all(|t| t.is_finite()) => Ok([x, y, z]),
        [_, _, _] => Err(format!("{s:?}: the angles must be finite")),
        _ => Err(format!("{s:?}: give three numbers A,B,C (degrees), not {}", a.len())),
    }
}

/// A picture size `WxH`, each side 1 to [`MAX_SIDE`] pixels.
///
/// ```
/// use spincube::values::size;
/// assert_eq!(size("500x300"), Ok((500, 300)));
/// assert!(size("0x10").unwrap_err().contains("each side 1 to 8192 pixels"));
/// ```
pub fn size(s: &str) -> Result<(u32, u32), String> {
    let range = || format!("{s:?}: give WxH, each side 1 to {MAX_SIDE} pixels");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(range)?;
    let side = |v: &str| v.trim().parse::<u32>().ok().filter(|n| (1..=MAX_SIDE).contains(n));
    match (side(w), side(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(range()),
    }
}
