//! A picture: a grid of panels, drawn as SVG or as pixels (PNG) by the same calls.

use crate::canvas::{Canvas, Region};
use crate::{RasterCanvas, RenderError, SvgCanvas};

/// Largest side of a picture, pixels.
pub const MAX_SIDE: u32 = 8192;

/// Something drawn as a grid of equal panels.
///
/// ```
/// use decomp_render::{BLACK, Picture, Region, svg};
/// struct Labels(Vec<&'static str>);
/// impl Picture for Labels {
///     fn panels(&self) -> usize { self.0.len() }
///     fn draw(&self, k: usize, area: &mut Region<'_>) {
///         area.text((4.0, 4.0), 12.0, BLACK, self.0[k]);
///     }
/// }
/// let text = svg(&Labels(vec!["one", "two", "three"]), 2, (100, 80)).unwrap();
/// assert!(text.contains(r#"width="200" height="160""#) && text.contains(">three</text>"));
/// ```
pub trait Picture {
    /// Number of panels.
    fn panels(&self) -> usize;
    /// Draws panel `k` into `area`.
    fn draw(&self, k: usize, area: &mut Region<'_>);
}

impl<P: Picture + ?Sized> Picture for &P {
    fn panels(&self) -> usize {
        (**self).panels()
    }
    fn draw(&self, k: usize, area: &mut Region<'_>) {
        (**self).draw(k, area);
    }
}

/// Rows, columns and the picture's size for `count` panels in `cols` columns of `panel_size`
/// pixels each; each panel at least 64 pixels a side, the picture at most [`MAX_SIDE`].
fn grid(
    count: usize,
    cols: usize,
    panel_size: (u32, u32),
) -> Result<(usize, usize, (u32, u32)), RenderError> {
    let cols = cols.clamp(1, count.max(1));
    let rows = count.div_ceil(cols).max(1);
    let w = u64::from(panel_size.0) * cols as u64;
    let h = u64::from(panel_size.1) * rows as u64;
    if panel_size.0 < 64 || panel_size.1 < 64 || w > u64::from(MAX_SIDE) || h > u64::from(MAX_SIDE)
    {
        return Err(RenderError::Size {
            width: w,
            height: h,
        });
    }
    Ok((rows, cols, (w as u32, h as u32)))
}

fn draw_all<P: Picture + ?Sized>(
    canvas: &mut dyn Canvas,
    (rows, cols): (usize, usize),
    picture: &P,
) {
    let mut whole = Region::whole(canvas);
    for k in 0..picture.panels().min(rows * cols) {
        picture.draw(k, &mut whole.cell((k / cols, k % cols), (rows, cols)));
    }
}

/// `picture` in a grid of `cols` columns, each panel `panel_size` pixels, as an SVG document.
pub fn svg<P: Picture + ?Sized>(
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> Result<String, RenderError> {
    svg_on(SvgCanvas::new, picture, cols, panel_size)
}

/// `picture` on the SVG canvas `make` gives for the picture's size.
fn svg_on<P: Picture + ?Sized>(
    make: fn((u32, u32)) -> SvgCanvas,
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> Result<String, RenderError> {
    let (rows, cols, size) = grid(picture.panels(), cols, panel_size)?;
    let mut canvas = make(size);
    draw_all(&mut canvas, (rows, cols), picture);
    Ok(canvas.finish())
}

/// `picture` drawn like [`svg`], with the hooks of [`SvgCanvas::with_hooks`] on every marked
/// shape (each segment's `data-segment` and `data-primitive`): what a report's detail view shows.
pub fn svg_with_hooks<P: Picture + ?Sized>(
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> Result<String, RenderError> {
    svg_on(SvgCanvas::with_hooks, picture, cols, panel_size)
}

/// `picture` drawn like [`svg`] into RGB pixels (row by row from the top), with their size.
pub fn rgb<P: Picture + ?Sized>(
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> Result<(Vec<u8>, (u32, u32)), RenderError> {
    let (rows, cols, size) = grid(picture.panels(), cols, panel_size)?;
    let mut canvas = RasterCanvas::new(size)?;
    draw_all(&mut canvas, (rows, cols), picture);
    Ok((canvas.into_rgb(), size))
}

/// `picture` drawn like [`svg`] as a PNG file's bytes.
pub fn png<P: Picture + ?Sized>(
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> Result<Vec<u8>, RenderError> {
    let (buf, size) = rgb(picture, cols, panel_size)?;
    crate::encode_png(&buf, size)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_outside_the_limits_are_refused() {
        assert!(matches!(
            grid(4, 2, (63, 100)),
            Err(RenderError::Size { .. })
        ));
        assert!(matches!(
            grid(200, 1, (640, 480)),
            Err(RenderError::Size { height: 96000, .. })
        ));
        assert_eq!(grid(5, 2, (100, 80)).unwrap(), (3, 2, (200, 240)));
        assert_eq!(grid(1, 4, (100, 80)).unwrap(), (1, 1, (100, 80)));
    }
}
