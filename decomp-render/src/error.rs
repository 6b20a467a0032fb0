//! What can go wrong while drawing.

/// An error of decomp-render.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The picture's size is outside what can be drawn.
    #[error("picture size {width}x{height} pixels: each side must lie in 64..={max}", max = crate::MAX_SIDE)]
    Size {
        /// Width asked for, pixels.
        width: u64,
        /// Height asked for, pixels.
        height: u64,
    },
    /// An animation was asked for without frames.
    #[error("no frames to animate")]
    NoFrames,
    /// A frame given to [`crate::animated_svg`] is not an SVG document.
    #[error("frame {0} is not an SVG document")]
    NotSvg(usize),
    /// GIF frames are at most 65535 pixels a side.
    #[error("GIF frames are at most 65535 pixels a side, not {0}")]
    GifSize(u32),
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Png(String),
    /// The GIF encoder failed.
    #[error("GIF encoding failed: {0}")]
    Gif(String),
}
