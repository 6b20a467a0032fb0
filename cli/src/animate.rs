//! `decomp animate`: the decomposition step by step, from the result's history (the paper's
//! support video), as an animated SVG or GIF.

use std::path::PathBuf;

use clap::Args;
use decomp_core::{Brush, DecompositionRecord};

use crate::error::{CliError, CliResult, display};
use crate::input::{ReadArgs, read_demonstration};
use crate::io::{check_writable, outln, write_atomic};
use crate::picture::parse_size;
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
    let set = args.solve.set(registry)?;
    let options = args.solve.options()?;
    let d = decomposer(&set)?;
    let results = solve_demonstration(&d, options, &demo)?;
    // Replay each stroke's history with the final brush and noise level, so that every frame
    // is read under the same stop test.
    let steps = results.iter().map(|r| r.history.len()).max().unwrap_or(1);
    let mut frames: Vec<Vec<DecompositionRecord>> = Vec::with_capacity(steps);
    for step in 0..steps {
        let mut strokes = Vec::with_capacity(results.len());
        for (r, t) in results.iter().zip(&demo.strokes) {
            let points = &r.history[step.min(r.history.len() - 1)];
            let mut o = options;
            o.brush = Brush::Width(r.brush);
            o.noise = Some(r.noise);
            let at = d.decompose_at_with(t, points, &o).map_err(|e| {
                CliError::runtime(format!("{}: replaying step {step}: {e}", demo.label))
            })?;
            strokes.push(at.to_record().with_demonstration(t));
        }
        frames.push(strokes);
    }
    fn panel<'a>(
        label: &str,
        names: bool,
        k: usize,
        steps: usize,
        strokes: &'a [DecompositionRecord],
    ) -> Vec<Panel<'a>> {
        vec![Panel {
            title: format!("{} | step {}/{}", title(label, strokes), k + 1, steps),
            strokes,
            style: Style {
                names,
                ..Style::default()
            },
        }]
    }
    let panel = |k: usize, strokes| panel(&demo.label, !args.no_names, k, steps, strokes);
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
