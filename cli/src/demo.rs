//! `decomp demo`: the paper's method on real handwriting, with both of the paper's sets.

use std::path::PathBuf;

use clap::Args;
use decomp_core::{DecompositionRecord, Options, Strategy};

use crate::error::{CliError, CliResult, display};
use crate::io::{check_writable, out, outln, write_atomic};
use crate::sets::builtin;
use crate::solve_args::{solve, strategy_values};
use crate::summary::summary;
use decomp_render::{Panel, Style, svg};

/// The built-in samples: (label, CSV text). Sources and licenses: `cli/demo/NOTICE.md`.
pub const SAMPLES: [(&str, &str); 2] = [
    (
        "UCI character 'a' (a_01)",
        include_str!("../demo/uci_a_01.csv"),
    ),
    (
        "pbdlib letter 'S' (S_demo01)",
        include_str!("../demo/pbdlib_S_demo01.csv"),
    ),
];

/// `decomp demo` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp demo
  decomp demo --out /tmp/demo.svg
  decomp demo --strategy paper")]
pub struct DemoArgs {
    /// Where to write the picture.
    #[arg(long, default_value = "decomp-demo.svg", value_name = "PATH")]
    pub out: PathBuf,
    /// Search strategy: `paper` shows the paper's Algorithms 1-3 as written.
    #[arg(long, value_parser = strategy_values(), default_value_t = Strategy::Refined)]
    pub strategy: Strategy,
}

/// Runs the demo: every sample with minjerk-7 and minjerk-51.
pub fn run(args: &DemoArgs) -> CliResult {
    crate::picture::check_extension(&args.out, "--out", "svg")?;
    check_writable(&args.out)?;
    let mut options = Options::default();
    options.strategy = args.strategy;
    let mut trajectories = Vec::new();
    for (label, text) in SAMPLES {
        let t = decomp_io::read_trajectory(text)
            .map_err(|e| CliError::runtime(format!("built-in sample {label}: {e}")))?;
        trajectories.push((label, t));
    }
    let sets = [builtin("minjerk-7")?, builtin("minjerk-51")?];
    let mut results = Vec::new();
    for (label, traj) in &trajectories {
        for set in &sets {
            let r = solve(set, options, traj, label)?;
            out!("{}", summary(label, &r, None));
            results.push((label, traj, r));
        }
    }
    let records: Vec<(String, [DecompositionRecord; 1])> = results
        .iter()
        .map(|(label, traj, r)| {
            let title = format!(
                "{label} | {} | {} | {} segments",
                r.set,
                r.strategy.as_str(),
                r.fitted_segments()
            );
            (title, [r.to_record().with_demonstration(traj)])
        })
        .collect();
    let panels: Vec<Panel<'_>> = records
        .iter()
        .map(|(title, strokes)| Panel {
            title: title.clone(),
            strokes,
            style: Style::default(),
        })
        .collect();
    let picture = svg(&panels[..], sets.len(), (480, 400))?;
    write_atomic(&args.out, picture.as_bytes())?;
    outln!("picture: {}", display(&args.out));
    Ok(())
}
