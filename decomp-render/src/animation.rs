//! Pictures in files: PNG of one picture, and the step-by-step animations (an SVG whose frames
//! take turns, or a GIF).

use crate::RenderError;

/// An animated SVG: every frame's drawing in a group that is opaque only during its share of the
/// cycle (`delay_ms` per frame, repeating); the first frame's `<svg>` element opens it.
pub fn animated_svg(frames: &[String], delay_ms: u32) -> Result<String, RenderError> {
    let first = frames.first().ok_or(RenderError::NoFrames)?;
    let open_end = first.find('>').ok_or(RenderError::NotSvg(0))?;
    let mut out = String::with_capacity(frames.iter().map(String::len).sum::<usize>() + 512);
    out += &first[..=open_end];
    out.push('\n');
    let n = frames.len();
    let dur = f64::from(delay_ms.max(1)) * n as f64 / 1000.0;
    for (k, frame) in frames.iter().enumerate() {
        let body_start = frame.find('>').ok_or(RenderError::NotSvg(k))? + 1;
        let body_end = frame.rfind("</svg>").ok_or(RenderError::NotSvg(k))?;
        let (a, b) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
        // Discrete opacity: 1 during [a, b) of the cycle, 0 elsewhere.
        let (values, times) = match (k == 0, k + 1 == n) {
            (true, true) => ("1".to_string(), "0".to_string()),
            (true, false) => ("1;0".to_string(), format!("0;{b:.6}")),
            (false, true) => ("0;1".to_string(), format!("0;{a:.6}")),
            (false, false) => ("0;1;0".to_string(), format!("0;{a:.6};{b:.6}")),
        };
        out += &format!(
            "<g class=\"frame\" opacity=\"{}\">\n<animate attributeName=\"opacity\" calcMode=\"discrete\" \
             values=\"{values}\" keyTimes=\"{times}\" dur=\"{dur:.3}s\" repeatCount=\"indefinite\"/>\n",
            u8::from(k == 0)
        );
        out += frame[body_start..body_end].trim_start_matches('\n');
        out += "</g>\n";
    }
    out += "</svg>\n";
    Ok(out)
}

/// Encodes RGB pixels (row by row from the top) as PNG.
pub fn encode_png(rgb: &[u8], size: (u32, u32)) -> Result<Vec<u8>, RenderError> {
    let fail = |e: png::EncodingError| RenderError::Png(e.to_string());
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, size.0, size.1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().map_err(fail)?;
        w.write_image_data(rgb).map_err(fail)?;
        w.finish().map_err(fail)?;
    }
    Ok(out)
}

/// Encodes RGB frames of one size as an endlessly looping GIF, `delay_ms` per frame (GIF
/// counts in hundredths of a second).
pub fn encode_gif(
    frames: &[Vec<u8>],
    size: (u32, u32),
    delay_ms: u32,
) -> Result<Vec<u8>, RenderError> {
    let fail = |e: gif::EncodingError| RenderError::Gif(e.to_string());
    if frames.is_empty() {
        return Err(RenderError::NoFrames);
    }
    let side = |v: u32| u16::try_from(v).map_err(|_| RenderError::GifSize(v));
    let (w, h) = (side(size.0)?, side(size.1)?);
    let mut out = Vec::new();
    {
        let mut enc = gif::Encoder::new(&mut out, w, h, &[]).map_err(fail)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(fail)?;
        for rgb in frames {
            // Speed 10: a coarse palette is plenty for a few flat colours.
            let mut frame = gif::Frame::from_rgb_speed(w, h, rgb, 10);
            frame.delay = u16::try_from(delay_ms / 10).unwrap_or(u16::MAX);
            enc.write_frame(&frame).map_err(fail)?;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_frame_is_shown_in_its_turn() {
        let frame = |k: usize| format!("<svg width=\"10\">\n<text>{k}</text>\n</svg>\n");
        let out = animated_svg(&[frame(0), frame(1), frame(2)], 500).unwrap();
        assert_eq!(out.matches("<g class=\"frame\"").count(), 3);
        assert!(out.starts_with("<svg width=\"10\">\n") && out.ends_with("</svg>\n"));
        assert!(out.contains("values=\"0;1;0\" keyTimes=\"0;0.333333;0.666667\" dur=\"1.500s\""));
        assert!(matches!(animated_svg(&[], 1), Err(RenderError::NoFrames)));
        assert!(matches!(
            animated_svg(&["no".into()], 1),
            Err(RenderError::NotSvg(0))
        ));
    }
}
