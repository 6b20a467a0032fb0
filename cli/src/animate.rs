//! `decomp animate`: the decomposition step by step, from the result's history (the paper's
//! support video), as an animated SVG or GIF.

use std::path::PathBuf;

use clap::Args;
use decomp_core::DecompositionRecord;

use crate::error::{CliError, CliResult, display};
use crate::input::{ReadArgs, read_demonstration};
use crate::io::{check_writable, outln, write_atomic};
use crate::picture::{ViewArgs, parse_size};
use crate::result::{decomposer, solve_demonstration};
use crate::solve_args::SolveArgs;
use decomp_render::{Panel, Style, animated_svg, encode_gif, rgb, svg, title};

/// `decomp animate` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp animate letter.csv --out steps.svg
  decomp animate letter.csv --out steps.gif --strategy paper --delay 400")]
pub struct AnimateArgs {
    /// Input trajectory (as for `decompose`); `-` reads stdin.
    pub input: PathBuf,
    /// The animation: `.svg` (SMIL, plays in browsers) or `.gif`.
    #[arg(long, value_name = "FILE.svg|FILE.gif")]
    pub out: PathBuf,
    /// Time each step stays on screen, milliseconds.
    #[arg(long, value_name = "MS", default_value_t = 700)]
    pub delay: u32,
    /// Size of the picture, pixels.
    #[arg(long, value_name = "WxH", default_value = "640x480", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Leaves out the primitives' names (drawn beside each segment by default).
    #[arg(long)]
    pub no_names: bool,
    #[command(flatten)]
    pub view: ViewArgs,
    #[command(flatten)]
    pub read: ReadArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
}

/// Runs `decomp animate`.
pub fn run(registry: &primitives_learned::Registry, args: &AnimateArgs) -> CliResult {
    let ext = args
        .out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let gif = match ext.as_deref() {
        Some("gif") => true,
        Some("svg") => false,
        _ => {
            return Err(CliError::input(format!(
                "{}: the animation must be a .svg or .gif file",
                display(&args.out)
            )));
        }
    };
    check_writable(&args.out)?;
    let demo = read_demonstration(&args.input, &args.read.options()?)?;
    crate::input::say_notes(&demo);
    let set = args.solve.set(registry)?;
    let options = args.solve.options()?;
    let d = decomposer(&set)?;
    let results = solve_demonstration(&d, options, &demo)?;
    // Each stroke's steps (its history read under the final brush and noise level, rests kept),
    // the strokes that finish early staying at their last step.
    let d = d.options(options);
    let per_stroke = results
        .iter()
        .zip(&demo.strokes)
        .map(|(r, t)| {
            let steps = d.steps(t, r).map_err(|e| {
                CliError::runtime(format!("{}: replaying the steps: {e}", demo.label))
            })?;
            Ok(steps
                .iter()
                .map(|s| s.to_record().with_demonstration(t))
                .collect::<Vec<_>>())
        })
        .collect::<CliResult<Vec<_>>>()?;
    let steps = per_stroke.iter().map(Vec::len).max().unwrap_or(1);
    let frames: Vec<Vec<DecompositionRecord>> = (0..steps)
        .map(|k| {
            per_stroke
                .iter()
                .filter_map(|s| s.get(k.min(s.len().saturating_sub(1))).cloned())
                .collect()
        })
        .collect();
    fn panel<'a>(
        label: &str,
        style: Style,
        k: usize,
        steps: usize,
        strokes: &'a [DecompositionRecord],
    ) -> Vec<Panel<'a>> {
        vec![Panel {
            title: format!("{} | step {}/{}", title(label, strokes), k + 1, steps),
            strokes,
            style,
        }]
    }
    let style = args.view.style(!args.no_names, false);
    let panel = |k: usize, strokes| panel(&demo.label, style, k, steps, strokes);
    let bytes = if gif {
        let mut images = Vec::with_capacity(frames.len());
        let mut size = args.size;
        for (k, f) in frames.iter().enumerate() {
            let (buf, s) = rgb(&panel(k, f)[..], 1, args.size)?;
            size = s;
            images.push(buf);
        }
        encode_gif(&images, size, args.delay)?
    } else {
        let svgs = frames
            .iter()
            .enumerate()
            .map(|(k, f)| svg(&panel(k, f)[..], 1, args.size))
            .collect::<Result<Vec<_>, _>>()?;
        animated_svg(&svgs, args.delay)?.into_bytes()
    };
    write_atomic(&args.out, &bytes)?;
    outln!("{}: {steps} steps -> {}", demo.label, display(&args.out));
    Ok(())
}
