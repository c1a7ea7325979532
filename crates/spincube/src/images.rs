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

/// Levels per channel of the animation's fixed palette: 6 × 7 × 6 = 252 colours.
const LEVELS: [u32; 3] = [6, 7, 6];

/// The fixed palette, as RGB triples.
fn palette() -> Vec<u8> {
    let mut p = Vec::with_capacity(3 * 252);
    for r in 0..LEVELS[0] {
        for g in 0..LEVELS[1] {
            for b in 0..LEVELS[2] {
                for (v, n) in [(r, LEVELS[0]), (g, LEVELS[1]), (b, LEVELS[2])] {
                    p.push((v * 255 / (n - 1)) as u8);
                }
            }
        }
    }
    p
}

/// 4×4 Bayer thresholds in (0, 1).
const BAYER: [[f32; 4]; 4] =
    [[0.0, 8.0, 2.0, 10.0], [12.0, 4.0, 14.0, 6.0], [3.0, 11.0, 1.0, 9.0], [15.0, 7.0, 13.0, 5.0]];

/// Palette indices for an RGBA frame, with ordered dithering: the cube's smooth colour
/// gradients need more than 256 colours, and dithering hides the bands a palette of 256 makes.
fn indices(w: u32, rgba: &[u8]) -> Vec<u8> {
    rgba.chunks(4)
        .enumerate()
        .map(|(i, px)| {
            let (x, y) = (i as u32 % w, i as u32 / w);
            let t = (BAYER[(y % 4) as usize][(x % 4) as usize] + 0.5) / 16.0;
            let q = |c: u8, n: u32| ((f32::from(c) / 255.0 * (n - 1) as f32 + t).floor() as u32).min(n - 1);
            let (r, g, b) = (q(px[0], LEVELS[0]), q(px[1], LEVELS[1]), q(px[2], LEVELS[2]));
            ((r * LEVELS[1] + g) * LEVELS[2] + b) as u8
        })
        .collect()
}

/// Writes frames (each `w × h` RGBA, top row first) as a looping GIF, `delay_cs` hundredths
/// of a second apart, on one fixed, dithered palette.
pub fn write_gif(path: &Path, w: u32, h: u32, frames: &[Vec<u8>], delay_cs: u16) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let (w16, h16) = (u16::try_from(w).map_err(|e| err(&e))?, u16::try_from(h).map_err(|e| err(&e))?);
    let file = File::create(path).map_err(|e| err(&e))?;
    let mut enc = gif::Encoder::new(BufWriter::new(file), w16, h16, &palette()).map_err(|e| err(&e))?;
    enc.set_repeat(gif::Repeat::Infinite).map_err(|e| err(&e))?;
    for rgba in frames {
        let mut frame = gif::Frame::from_indexed_pixels(w16, h16, indices(w, rgba), None);
        frame.delay = delay_cs;
        enc.write_frame(&frame).map_err(|e| err(&e))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gradient(w: u32, h: u32) -> Vec<u8> {
        (0..w * h).flat_map(|i| [(i % w * 255 / w) as u8, (i / w * 255 / h) as u8, 128, 255]).collect()
    }

    #[test]
    fn png_round_trips() {
        let path = std::env::temp_dir().join(format!("spincube-test-{}.png", std::process::id()));
        let rgba = gradient(16, 8);
        write_png(&path, 16, 8, &rgba).unwrap();
        let decoder = png::Decoder::new(File::open(&path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (16, 8));
        assert_eq!(&buf[..info.buffer_size()], &rgba[..]);
        std::fs::remove_file(path).unwrap();
    }

    #[test]
    fn gif_has_every_frame_and_dithers_close_to_the_colours() {
        let path = std::env::temp_dir().join(format!("spincube-test-{}.gif", std::process::id()));
        let frames = vec![gradient(32, 32), vec![255; 32 * 32 * 4], gradient(32, 32)];
        write_gif(&path, 32, 32, &frames, 3).unwrap();
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(File::open(&path).unwrap()).unwrap();
        let mut n = 0;
        while let Some(frame) = decoder.read_next_frame().unwrap() {
            assert_eq!((frame.width, frame.height, frame.delay), (32, 32, 3));
            // Dithering keeps each 4×4 block's average within a few levels of the original.
            let got: &[u8] = &frame.buffer;
            let want = &frames[n];
            let block_mean = |px: &[u8], bx: usize, by: usize, c: usize| {
                let mut sum = 0u32;
                for y in by * 4..by * 4 + 4 {
                    for x in bx * 4..bx * 4 + 4 {
                        sum += u32::from(px[(y * 32 + x) * 4 + c]);
                    }
                }
                sum as f32 / 16.0
            };
            for (bx, by, c) in
                (0..8).flat_map(|bx| (0..8).flat_map(move |by| (0..3).map(move |c| (bx, by, c))))
            {
                let d = (block_mean(got, bx, by, c) - block_mean(want, bx, by, c)).abs();
                assert!(d < 12.0, "frame {n} block ({bx}, {by}) channel {c} is off by {d}");
            }
            n += 1;
        }
        assert_eq!(n, 3);
        std::fs::remove_file(path).unwrap();
    }
}
