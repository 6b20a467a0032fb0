//! The picture flags shared by commands that draw: `--svg`, `--png`, `--size`, `--no-names`,
//! `--draw-brush`.

use std::path::{Path, PathBuf};

use clap::Args;

use crate::error::{CliError, CliResult, display};
use crate::io::{check_writable, write_atomic};
use decomp_render::{Picture, Style, View3, png, svg};

/// Where and how to draw.
#[derive(Debug, Clone, Args)]
pub struct PictureArgs {
    /// Writes a picture as SVG.
    #[arg(long, value_name = "PATH")]
    pub svg: Option<PathBuf>,
    /// Writes a picture as PNG.
    #[arg(long, value_name = "PATH")]
    pub png: Option<PathBuf>,
    /// Size of one panel of the picture, pixels.
    #[arg(long, value_name = "WxH", default_value = "640x480", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Leaves out the primitives' names (drawn beside each segment by default).
    #[arg(long)]
    pub no_names: bool,
    /// Shades the brush band around the reproduction.
    #[arg(long)]
    pub draw_brush: bool,
    #[command(flatten)]
    pub view: ViewArgs,
}

/// How a demonstration is seen, for every command that draws: the view of 3D and joint-space
/// input, and which way y points.
#[derive(Debug, Clone, Copy, Default, Args)]
pub struct ViewArgs {
    /// The view of 3D input: the xy, xz and yz views side by side (`all`), one of them, or an
    /// isometric view. Of joint-space input (4 to 64 coordinates), `all` draws the path on its
    /// first two principal axes and each coordinate against time; `pca` and `time` draw one of
    /// those (for 3D input too), and xy, xz, yz, iso the first three coordinates. `strip`
    /// draws the path (2D or 3D) above and each coordinate against time below: the course of a
    /// long recording, what `all` gives 2D and 3D input of 20 000 samples or more. Always
    /// labelled. One of all, xy, xz, yz, iso, pca, time, strip.
    #[arg(long, default_value = "all", value_parser = parse_view)]
    pub view: View3,
    /// Draws y downwards, as tablets and screens record it (Quick, Draw! files too).
    #[arg(long)]
    pub flip_y: bool,
}

impl ViewArgs {
    /// The style these flags ask for, with the names and brush band as given.
    pub fn style(&self, names: bool, brush: bool) -> Style {
        Style {
            names,
            brush,
            view: self.view,
            flip_y: self.flip_y,
        }
    }
}

/// Parses a view's name (`decomp_render::View3::NAMES`).
pub fn parse_view(s: &str) -> Result<View3, String> {
    View3::parse(s)
}

/// Parses `WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WIDTHxHEIGHT (e.g. 640x480)"))?;
    let n = |v: &str| {
        v.trim()
            .parse::<u32>()
            .map_err(|_| format!("`{v}` is not a whole number of pixels"))
    };
    Ok((n(w)?, n(h)?))
}

/// Rendered pictures waiting to be written.
pub struct Rendered(Vec<(PathBuf, Vec<u8>)>);

impl PictureArgs {
    /// The extras to draw.
    pub fn style(&self) -> Style {
        self.view.style(!self.no_names, self.draw_brush)
    }

    /// Checks that every asked picture can be written (see [`check_writable`]).
    pub fn check(&self) -> CliResult {
        for (p, flag, ext) in [(&self.svg, "--svg", "svg"), (&self.png, "--png", "png")] {
            if let Some(p) = p {
                check_extension(p, flag, ext)?;
                check_writable(p)?;
            }
        }
        Ok(())
    }

    /// Renders every asked picture of `picture` (in `cols` columns) without writing anything.
    pub fn render<P: Picture + ?Sized>(&self, picture: &P, cols: usize) -> CliResult<Rendered> {
        let mut out = Vec::new();
        if let Some(path) = &self.svg {
            out.push((path.clone(), svg(picture, cols, self.size)?.into_bytes()));
        }
        if let Some(path) = &self.png {
            out.push((path.clone(), png(picture, cols, self.size)?));
        }
        Ok(Rendered(out))
    }
}

/// Refuses an output name whose extension says another format than the flag writes
/// (`--png out.jpg` would be a PNG named .jpg); a name without an extension, or `-`, is fine.
pub fn check_extension(path: &Path, flag: &str, ext: &str) -> CliResult {
    match path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
    {
        Some(e) if e != ext => Err(CliError::input(format!(
            "{}: {flag} writes {} but the name ends in .{e}; name it .{ext}",
            display(path),
            ext.to_ascii_uppercase()
        ))),
        _ => Ok(()),
    }
}

impl Rendered {
    /// Writes the pictures atomically; returns their paths.
    pub fn write(self) -> CliResult<Vec<PathBuf>> {
        let mut paths = Vec::new();
        for (path, bytes) in self.0 {
            if path.as_os_str() == "-" && paths.iter().any(|p: &PathBuf| p.as_os_str() == "-") {
                return Err(CliError::input(
                    "only one picture can go to standard output",
                ));
            }
            write_atomic(&path, &bytes)?;
            paths.push(path);
        }
        Ok(paths)
    }
}
