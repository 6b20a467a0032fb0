//! `decomp eval`: sets x strategies over datasets, as a table and JSON.

use std::path::{Path, PathBuf};

use clap::Args;
use decomp_core::{Options, PrimitiveSource, Strategy};
use decomp_eval::{
    Dataset, Noise, Recognition, Report, SyntheticSpec, early_recognition, evaluate, recognition,
};

use crate::error::{CliError, CliResult, display};
use crate::input::{ReadArgs, ReadOptions};
use crate::io::{check_writable, out, write_atomic};
use crate::sets::{BoxedSet, resolve};
use crate::solve_args::{TuneArgs, strategy_values};

/// `decomp eval` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp eval synthetic:100:1 --strategy paper,refined,optimal
  decomp eval synthetic:100:1:0.01 --strategy refined         # +-1 % noise
  decomp eval data/uci_chartraj --sets minjerk-7,minjerk-51 --json uci.json
  decomp eval data/uci_chartraj --sets minjerk-7,uci15.ron --train-fraction 0.5 --split-seed 1
  decomp eval data/uci_chartraj --classify --add-noise 0.01 # recognition, leave-one-out
  decomp eval data/uci_chartraj --classify --train-fraction 0.5 --partial 0.3,0.5,0.7")]
pub struct EvalArgs {
    /// Datasets: folders of CSV files (with truth.json or _index.csv when present), or
    /// `synthetic:N:SEED[:NOISE]` (N trajectories of the paper's test drawn from minjerk-51).
    #[arg(required = true, value_name = "DATASET")]
    pub datasets: Vec<String>,
    /// Comma-separated primitive sets.
    #[arg(
        long,
        default_value = "minjerk-51",
        value_delimiter = ',',
        value_name = "NAME|PATH,..."
    )]
    pub sets: Vec<String>,
    /// Comma-separated strategies.
    #[arg(
        long = "strategies",
        alias = "strategy",
        default_value = "refined",
        value_delimiter = ',',
        value_name = "NAME,...",
        value_parser = strategy_values()
    )]
    pub strategies: Vec<Strategy>,
    #[command(flatten)]
    pub tune: TuneArgs,
    /// Writes the report as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Writes the markdown table to a file as well.
    #[arg(long, value_name = "PATH")]
    pub markdown: Option<PathBuf>,
    /// Writes the page `decomp report` makes of the evaluation: the table, a bar chart per main
    /// figure, and the chart of `--plot` (one HTML file, offline).
    #[arg(long, value_name = "PATH.html")]
    pub report: Option<PathBuf>,
    /// Draws mean segments and retention against each set's number of primitives (SVG), a line
    /// per dataset, strategy and family of sets (names that differ only in a trailing `-N`).
    #[arg(long, value_name = "PATH.svg")]
    pub plot: Option<PathBuf>,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    #[command(flatten)]
    pub split: SplitArgs,
    #[command(flatten)]
    pub read: ReadArgs,
    /// Reports recognition instead of the decomposition table: 1-NN accuracy of the classifier
    /// that reads only the decomposition's symbols (`decomp classify`) and of the segment edit
    /// distance, per set and strategy, beside baselines on the raw samples (Euclidean and DTW):
    /// leave-one-out, or references from the training part and queries from the rest with
    /// `--train-fraction`. Needs labelled data. `--json` lists each classifier's mistakes
    /// (true class, class given, count).
    #[arg(long)]
    pub classify: bool,
    /// With --classify: measures each accuracy again with uniform noise of +-F x the bounding
    /// box's longest side added to the demonstrations being classified (0.01 = +-1 %, the
    /// model of `decomp generate --noise`).
    #[arg(long, value_name = "F", requires = "classify")]
    pub add_noise: Option<f64>,
    /// Seed of --add-noise.
    #[arg(long, default_value_t = 1, value_name = "S", requires = "add_noise")]
    pub noise_seed: u64,
    /// With --classify: early recognition too, each query cut after these fractions of its
    /// samples (for example 0.3,0.5,0.7) and labelled from the beginnings of the references, as
    /// `decomp classify predict --partial` and `decomp stream --model` label it, beside
    /// raw-sample DTW against the references' same fraction (a baseline told how much of each
    /// reference to compare). Without noise.
    #[arg(
        long,
        value_name = "F,...",
        value_delimiter = ',',
        requires = "classify"
    )]
    pub partial: Vec<f64>,
}

/// Splitting a dataset into a part to learn from and a part to judge on.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct SplitArgs {
    /// Split each dataset at random: `decomp learn` reads this fraction of it, `decomp eval` the
    /// rest, so that a learned set is never judged on its training data.
    #[arg(long, value_name = "F")]
    pub train_fraction: Option<f64>,
    /// Seed of the split (the same seed gives the same split in `learn` and `eval`).
    #[arg(long, default_value_t = 1, value_name = "S")]
    pub split_seed: u64,
}

impl SplitArgs {
    /// Both parts of `data`: (training part, test part), or (all of it, None) without
    /// `--train-fraction`.
    pub fn parts(&self, data: Dataset) -> CliResult<(Dataset, Option<Dataset>)> {
        if self.train_fraction.is_none() {
            return Ok((data, None));
        }
        let test = self.part(data.clone(), false)?;
        Ok((self.part(data, true)?, Some(test)))
    }

    /// The part of `data` a command reads: the training part for `learn`, the test part for
    /// `eval`, or all of it without `--train-fraction`.
    pub fn part(&self, data: Dataset, training: bool) -> CliResult<Dataset> {
        let Some(f) = self.train_fraction else {
            return Ok(data);
        };
        if !(f > 0.0 && f < 1.0) {
            return Err(CliError::input(format!(
                "--train-fraction must be between 0 and 1 (exclusive), got {f}"
            )));
        }
        let (train, test) = data.split(f, self.split_seed);
        let part = if training { train } else { test };
        if part.items.is_empty() {
            return Err(CliError::input(format!(
                "{}: the split leaves this part empty",
                part.name
            )));
        }
        Ok(part)
    }
}

/// Parses `synthetic:N:SEED[:NOISE]`.
fn synthetic(spec: &str) -> CliResult<Option<(usize, u64, f64)>> {
    let Some(rest) = spec.strip_prefix("synthetic:") else {
        return Ok(None);
    };
    let bad = || {
        CliError::input(format!(
            "`{spec}`: expected synthetic:N:SEED or synthetic:N:SEED:NOISE"
        ))
    };
    let parts: Vec<&str> = rest.split(':').collect();
    if parts.len() < 2 || parts.len() > 3 {
        return Err(bad());
    }
    let n = parts[0].parse().map_err(|_| bad())?;
    let seed = parts[1].parse().map_err(|_| bad())?;
    let noise = parts
        .get(2)
        .map_or(Ok(0.0), |s| s.parse())
        .map_err(|_| bad())?;
    Ok(Some((n, seed, noise)))
}

/// Loads one dataset argument, its files read with `read`.
pub fn load(spec: &str, read: &ReadOptions) -> CliResult<Dataset> {
    if let Some((n, seed, noise)) = synthetic(spec)? {
        let set = crate::sets::builtin("minjerk-51")?;
        let s = SyntheticSpec {
            noise,
            ..SyntheticSpec::default()
        };
        return Dataset::synthetic(&set, &s, n, seed).map_err(|e| CliError::input(e.to_string()));
    }
    let data =
        Dataset::load_with(Path::new(spec), read).map_err(|e| CliError::input(e.to_string()))?;
    for s in &data.skipped {
        eprintln!("skipped {}: {}, not a demonstration", s.file, s.reason);
    }
    // A kind of note once, with the number of files it was said of.
    let said = crate::input::SaidOnce::default();
    for n in data.notes.iter().filter(|n| said.first_time(&n.reason)) {
        let kind = crate::input::note_kind(&n.reason);
        let alike = data
            .notes
            .iter()
            .filter(|m| crate::input::note_kind(&m.reason) == kind)
            .count();
        let more = match alike {
            1 => String::new(),
            k => format!(" (and {} more files alike)", k - 1),
        };
        eprintln!(
            "note: {}: {}{more}",
            Path::new(spec).join(&n.file).display(),
            n.reason
        );
    }
    Ok(data)
}

/// Runs `decomp eval`.
pub fn run(registry: &primitives_learned::Registry, args: &EvalArgs) -> CliResult {
    for p in [&args.json, &args.markdown, &args.plot, &args.report]
        .into_iter()
        .flatten()
    {
        check_writable(p)?;
    }
    crate::io::threads(args.jobs)?;
    if args.classify {
        if let Some(p) = &args.plot {
            return Err(CliError::input(format!(
                "--plot {} draws the decomposition table; it does not go with --classify",
                display(p)
            )));
        }
        if let Some(n) = args.add_noise
            && !(n.is_finite() && n >= 0.0)
        {
            return Err(CliError::input(format!(
                "--add-noise must be a finite number >= 0, got {n}"
            )));
        }
    }
    let strategies = &args.strategies;
    let sets: Vec<BoxedSet> = args
        .sets
        .iter()
        .map(|s| resolve(registry, s))
        .collect::<CliResult<_>>()?;
    let refs: Vec<&(dyn PrimitiveSource + Send + Sync)> = sets.iter().map(|s| s.as_ref()).collect();
    let base: Options = args.tune.options()?;
    if args.classify {
        return classify(args, &refs, &base);
    }
    let mut rows = Vec::new();
    let mut unreadable = Vec::new();
    let read = args.read.options()?;
    for spec in &args.datasets {
        let data = args.split.part(load(spec, &read)?, false)?;
        let report = evaluate(&data, &refs, strategies, &base)
            .map_err(|e| CliError::input(format!("{spec}: {e}")))?;
        rows.extend(report.rows);
        let folder = Path::new(spec);
        unreadable.extend(
            data.unreadable
                .iter()
                .map(|u| format!("{}: {}", display(&folder.join(&u.file)), u.reason)),
        );
    }
    let report = Report { rows };
    let mut table = report.markdown();
    if !unreadable.is_empty() {
        // Listed under the table, and counted in its `failed` column.
        table += &format!("\nNot read ({}):\n\n", unreadable.len());
        for u in &unreadable {
            table += &format!("- {u}\n");
        }
    }
    let stopped: Vec<String> = report
        .rows
        .iter()
        .filter(|r| r.timeouts > 0)
        .map(|r| {
            format!(
                "- {} | {} | {}: {} of {}\n",
                r.dataset, r.set, r.strategy, r.timeouts, r.trajectories
            )
        })
        .collect();
    if !stopped.is_empty() {
        // Counted in the table as they are (the decomposition each had when time ran out).
        table += "\nStopped by --timeout (kept with the decomposition they had):\n\n";
        table += &stopped.concat();
    }
    out!("{table}");
    if let Some(path) = &args.markdown {
        write_atomic(path, table.as_bytes())?;
    }
    let sizes = if args.plot.is_some() || args.report.is_some() {
        let points: Vec<SizePoint> = report
            .rows
            .iter()
            .map(|r| {
                let size = sets
                    .iter()
                    .find(|s| s.name() == r.set)
                    .map_or(0, |s| s.len());
                let family = match r.set.rsplit_once('-') {
                    Some((head, n)) if n.parse::<usize>().is_ok() => head,
                    _ => r.set.as_str(),
                };
                // The folder's name, without the split's note.
                let dataset = r.dataset.split(" (").next().unwrap_or(&r.dataset);
                let dataset = Path::new(dataset)
                    .file_name()
                    .map_or(dataset.to_string(), |f| f.to_string_lossy().into_owned());
                SizePoint {
                    series: format!("{dataset}, {}: {family}", r.strategy),
                    size: size as f64,
                    segments: r.mean_segments,
                    retention: r.retention,
                }
            })
            .collect();
        Some(sizes_chart(&points)?)
    } else {
        None
    };
    if let (Some(path), Some(chart)) = (&args.plot, &sizes) {
        write_atomic(path, chart.as_bytes())?;
    }
    if let Some(path) = &args.json {
        let json =
            serde_json::to_string_pretty(&report).map_err(|e| CliError::runtime(e.to_string()))?;
        write_atomic(
            path,
            (json
                + "
")
            .as_bytes(),
        )?;
    }
    if let Some(path) = &args.report {
        let value = serde_json::to_value(&report).map_err(|e| CliError::runtime(e.to_string()))?;
        let rows = value["rows"].as_array().cloned().unwrap_or_default();
        let shown: Vec<&str> = args.datasets.iter().map(String::as_str).collect();
        let title = format!("evaluation of {}", shown.join(", "));
        crate::report::write_table(&title, &rows, sizes.into_iter().collect(), path)?;
    }
    if !unreadable.is_empty() {
        return Err(CliError::input(format!(
            "{} input files could not be read (listed under the table)",
            unreadable.len()
        )));
    }
    Ok(())
}

/// `decomp eval --classify`: the recognition table of every dataset.
fn classify(
    args: &EvalArgs,
    sets: &[&(dyn PrimitiveSource + Send + Sync)],
    base: &Options,
) -> CliResult {
    let noise = args.add_noise.map(|amplitude| Noise {
        amplitude,
        seed: args.noise_seed,
    });
    let mut rows = Vec::new();
    for spec in &args.datasets {
        let data = load(spec, &args.read.options()?)?;
        if let Some(u) = data.unreadable.first() {
            return Err(CliError::input(format!(
                "{}: {} (recognition needs every labelled file)",
                display(&Path::new(spec).join(&u.file)),
                u.reason
            )));
        }
        let (references, queries) = args.split.parts(data)?;
        let report = recognition(
            &references,
            queries.as_ref(),
            sets,
            &args.strategies,
            base,
            noise,
        )
        .map_err(|e| CliError::input(format!("{spec}: {e}")))?;
        rows.extend(report.rows);
        if !args.partial.is_empty() {
            let early = early_recognition(
                &references,
                queries.as_ref(),
                sets,
                &args.strategies,
                base,
                &args.partial,
            )
            .map_err(|e| CliError::input(format!("{spec}: {e}")))?;
            rows.extend(early);
        }
    }
    let report = Recognition { rows };
    let table = report.markdown();
    out!("{table}");
    if let Some(path) = &args.markdown {
        write_atomic(path, table.as_bytes())?;
    }
    if let Some(path) = &args.json {
        let json =
            serde_json::to_string_pretty(&report).map_err(|e| CliError::runtime(e.to_string()))?;
        write_atomic(path, (json + "\n").as_bytes())?;
    }
    Ok(())
}

/// One point of `eval --plot`: a set of `size` primitives evaluated on a dataset.
struct SizePoint {
    /// The line the point is on: dataset, strategy and the set's family.
    series: String,
    /// Primitives in the set.
    size: f64,
    /// Mean segments per trajectory.
    segments: f64,
    /// Retention, on labelled data.
    retention: Option<f64>,
}

/// `eval --plot`: two charts side by side, mean segments (left) and retention (right) against
/// the number of primitives (log scale), a line per series (dataset, strategy and the set's
/// family: its name without a trailing `-N`, so that `minjerk-7` and `minjerk-51` make one),
/// every set a dot.
fn sizes_chart(points: &[SizePoint]) -> CliResult<String> {
    use decomp_render::{Axis, LineChart, Series};
    let mut names: Vec<&str> = vec![];
    for p in points {
        if !names.contains(&p.series.as_str()) {
            names.push(&p.series);
        }
    }
    let chart = |caption: &str, value: fn(&SizePoint) -> Option<f64>| {
        let series = names
            .iter()
            .map(|name| {
                let mut line: Vec<(f64, f64)> = points
                    .iter()
                    .filter(|p| p.series == *name)
                    .filter_map(|p| value(p).map(|v| (p.size, v)))
                    .collect();
                line.sort_by(|a, b| a.0.total_cmp(&b.0));
                Series {
                    name: name.to_string(),
                    points: line,
                }
            })
            .collect();
        LineChart {
            caption: caption.to_string(),
            x: Axis {
                label: "primitives in the set".into(),
                log: true,
            },
            y: Axis::default(),
            series,
            key: true,
        }
    };
    let charts = [
        chart("mean segments per trajectory", |p| Some(p.segments)),
        chart("retention", |p| p.retention),
    ];
    Ok(decomp_render::svg(&charts[..], 2, (500, 420))?)
}
