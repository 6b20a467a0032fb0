//! Pictures of decompositions, drawn once for every output: the command line's `--svg`, `--png`,
//! `animate`, `sets show` and `eval --plot`, and the Python package's notebook drawing.
//!
//! Everything is drawn on a [`Canvas`]: [`SvgCanvas`] writes SVG text directly (coordinates to
//! 1/100 pixel, text as `<text>` in the shipped font's metrics) and [`RasterCanvas`] paints the
//! same calls into pixels with tiny-skia (text from the shipped font's outlines), so an SVG and a
//! PNG of one result are one drawing. What is drawn is a [`Picture`]: a grid of panels, such as
//! the [`Panel`]s of results, a set's [`Gallery`] or [`LineChart`]s.
//!
//! ```
//! use decomp_core::{Decomposer, Trajectory};
//! use decomp_render::{Panel, Style, svg, title};
//!
//! let set = primitives_minjerk::builtin("minjerk-7").unwrap();
//! let points: Vec<[f64; 2]> = (0..100)
//!     .map(|k| { let t = k as f64 / 99.0; [t, (std::f64::consts::PI * t).sin() * 0.3] })
//!     .collect();
//! let trajectory = Trajectory::from_xy(&points).unwrap();
//! let result = Decomposer::new(&set).unwrap().decompose(&trajectory).unwrap();
//! let strokes = [result.to_record().with_demonstration(&trajectory)];
//! let panels = [Panel { title: title("arc", &strokes), strokes: &strokes, style: Style::default() }];
//! let text = svg(&panels[..], 1, (640, 480)).unwrap();
//! assert!(text.starts_with("<svg") && text.contains("arc | minjerk-7"));
//! ```

mod animation;
mod canvas;
mod chart;
mod colour;
mod error;
mod font;
mod gallery;
mod labels;
mod panel;
mod picture;
mod raster;
mod report;
mod simplify;
mod svg;
mod view;

pub use animation::{animated_svg, encode_gif, encode_png};
pub use canvas::{Canvas, Mark, Region, Stroke};
pub use chart::{Axis, LineChart, Series};
pub use colour::{BLACK, Colour, PALETTE, WHITE};
pub use error::RenderError;
pub use font::{FONT, ascent, line_height, text_width};
pub use gallery::Gallery;
pub use panel::{
    DEMONSTRATION, DEMONSTRATION_WIDTH, Panel, REST, SEGMENT_WIDTH, Style, segment_title, title,
};
pub use picture::{MAX_SIDE, Picture, png, rgb, svg, svg_with_hooks};
pub use raster::RasterCanvas;
pub use report::{
    DETAIL_SIZE, PAGE_ROWS, Reading, ReportInput, ReportTable, THUMBNAIL_SIZE, report,
};
pub use svg::SvgCanvas;
pub use view::{Cell, View, View3};
