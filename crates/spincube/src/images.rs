//! Writing what the offscreen renderer makes: PNG for a frame, GIF for an animation.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

/// Writes `rgba` (`w × h`, top row first) as a PNG.
pub fn write_png(path: &Path, w: u32, h: u32, rgba: &[u8]) -> Result<(), String> {
    let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut enc = png::Encoder::new(BufWriter::new(file), w, h);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(|e| format!("{}: {e}", path.display()))?;
    writer.write_image_data(rgba).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes frames (each `w × h` RGBA, top row first) as a looping GIF, `delay_cs` hundredths
/// of a second apart.
pub fn write_gif(path: &Path, w: u32, h: u32, frames: &mut [Vec<u8>], delay_cs: u16) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let (w16, h16) = (u16::try_from(w).map_err(|e| err(&e))?, u16::try_from(h).map_err(|e| err(&e))?);
    let file = File::create(path).map_err(|e| err(&e))?;
    let mut enc = gif::Encoder::new(BufWriter::new(file), w16, h16, &[]).map_err(|e| err(&e))?;
    enc.set_repeat(gif::Repeat::Infinite).map_err(|e| err(&e))?;
    for rgba in frames.iter_mut() {
        let mut frame = gif::Frame::from_rgba_speed(w16, h16, rgba, 10);
        frame.delay = delay_cs;
        enc.write_frame(&frame).map_err(|e| err(&e))?;
    }
    Ok(())
}
