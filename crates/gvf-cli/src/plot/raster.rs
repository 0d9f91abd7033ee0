//! Output formats: SVG text, or PNG drawn at twice the size and averaged down.

use std::path::Path;

use plotters::prelude::*;

use super::{Drawing, draw_page, register_font};

/// Output formats, by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Format {
    /// `.svg`
    Svg,
    /// `.png`
    Png,
}

impl Format {
    /// The format of the `--plot` file `path`, from its extension; the error says which
    /// extensions there are.
    pub(crate) fn parse(path: &Path) -> Result<Self, String> {
        let extension = path.extension().and_then(|e| e.to_str());
        match extension.map(str::to_ascii_lowercase).as_deref() {
            Some("svg") => Ok(Self::Svg),
            Some("png") => Ok(Self::Png),
            _ => Err(format!(
                "--plot {}: the file must end in .svg or .png",
                path.display()
            )),
        }
    }
}

/// Renders `d` into the bytes of a file of `format`.
pub(crate) fn render(d: &impl Drawing, format: Format) -> Result<Vec<u8>, String> {
    register_font()?;
    let (w, h) = d.size();
    match format {
        Format::Svg => {
            let mut text = String::new();
            {
                let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
                draw_page(d, &root, 1)
                    .and_then(|()| root.present())
                    .map_err(drawing)?;
            }
            Ok(text.into_bytes())
        }
        Format::Png => {
            // Drawn at SUPERSAMPLE times the size and averaged down: plotters' bitmap lines
            // are not anti-aliased.
            let (bw, bh) = (w * SUPERSAMPLE, h * SUPERSAMPLE);
            let mut big = vec![0_u8; bw as usize * bh as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut big, (bw, bh)).into_drawing_area();
                draw_page(d, &root, SUPERSAMPLE)
                    .and_then(|()| root.present())
                    .map_err(drawing)?;
            }
            encode_png(&downsample(&big, w, h, SUPERSAMPLE), w, h)
        }
    }
}

fn drawing(e: impl std::fmt::Display) -> String {
    format!("drawing the plot: {e}")
}

/// Supersampling factor of the PNG.
const SUPERSAMPLE: u32 = 2;

/// Averages `k × k` blocks of an RGB image of `(w k) × (h k)` pixels into one of `w × h`.
fn downsample(rgb: &[u8], w: u32, h: u32, k: u32) -> Vec<u8> {
    let (w, h, k) = (w as usize, h as usize, k as usize);
    let bw = w * k;
    let mut out = vec![0_u8; w * h * 3];
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let at = |d: usize| (y * k + d / k) * bw + x * k + d % k;
                let sum: u32 = (0..k * k).map(|d| u32::from(rgb[at(d) * 3 + c])).sum();
                out[(y * w + x) * 3 + c] = ((sum + (k * k / 2) as u32) / (k * k) as u32) as u8;
            }
        }
    }
    out
}

fn encode_png(rgb: &[u8], w: u32, h: u32) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Best);
    enc.write_header()
        .and_then(|mut writer| {
            writer.write_image_data(rgb)?;
            writer.finish()
        })
        .map_err(|e| format!("encoding the PNG: {e}"))?;
    Ok(out)
}
