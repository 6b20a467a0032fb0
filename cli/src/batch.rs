//! `decomp batch`: many inputs in parallel, one result per input and a summary table.

use std::collections::HashMap;
use std::io::IsTerminal;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::error::{CliError, CliResult, EXIT_INPUT, EXIT_RUNTIME, display};
use crate::input::{ReadArgs, ReadOptions, read_demonstration};
use crate::io::{write_atomic, write_atomic_with};
use crate::picture::PictureArgs;
use crate::plot::read_result;
use crate::result::{ResultFile, decomposer, solve_demonstration};
use crate::sets::BoxedSet;
use crate::solve_args::SolveArgs;
use decomp_core::{Decomposer, Options};
use decomp_io::csv_field;
use decomp_render::{Panel, title};

/// Name of the summary table in the output folder.
pub const SUMMARY_FILE: &str = "summary.csv";
/// The page `--report` writes in the output folder.
pub const REPORT_FILE: &str = "report.html";

/// `decomp batch` arguments.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "Inputs are files, folders (every .csv, .json, .ndjson and .jsonl file in them,
recursively; names starting with `_` or `.` and truth.json are skipped) and glob patterns (quote
them). Each line of an .ndjson or .jsonl file (a Quick, Draw! file: one drawing per line) is an
input of its own, its result FILE-LINE.json.

Examples:
  decomp batch letters/ --out results/
  decomp batch 'data/**/*.csv' --out results/ --jobs 4 --set minjerk-7
  decomp batch letters/ --out results/ --resume"
)]
pub struct BatchArgs {
    /// Files, folders and glob patterns.
    #[arg(required = true, value_name = "INPUTS")]
    pub inputs: Vec<String>,
    /// Folder for the results (created if missing): NAME.json per input and summary.csv.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Worker threads [default: one per core].
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Skips inputs whose result already exists in the output folder.
    #[arg(long)]
    pub resume: bool,
    /// Also draws each result as NAME.svg.
    #[arg(long)]
    pub svg: bool,
    /// Also draws each result as NAME.png.
    #[arg(long)]
    pub png: bool,
    /// Size of the pictures, pixels.
    #[arg(long, value_name = "WxH", default_value = "640x480", value_parser = crate::picture::parse_size)]
    pub size: (u32, u32),
    /// Each result without its per-sample arrays (reproduction, demonstration, times): the
    /// segments, errors and history only (cannot be drawn by `plot`).
    #[arg(long)]
    pub compact: bool,
    /// Also writes `report.html` in the output folder: the page `decomp report DIR` makes of
    /// the results, failures included, to browse in a web browser.
    #[arg(long)]
    pub report: bool,
    #[command(flatten)]
    pub view: crate::picture::ViewArgs,
    #[command(flatten)]
    pub read: ReadArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
}

/// The input files named by `inputs` ([`decomp_io::find_inputs`]: files as given, folders walked
/// except `skip`, the output folder; globs expanded), decomp's own output left out with a note.
pub fn expand(inputs: &[String], skip: Option<&Path>) -> CliResult<Vec<PathBuf>> {
    let found = decomp_io::find_inputs(inputs, skip).map_err(|e| CliError::input(e.to_string()))?;
    for (p, kind) in &found.own_output {
        eprintln!("skipped {}: {kind}, not a demonstration", display(p));
    }
    Ok(found.files)
}

/// One input of a batch: a file, or one drawing of a file that holds one per line (Quick,
/// Draw!'s `.ndjson`, any `.ndjson` or `.jsonl` file of JSON objects, one per line).
struct Input {
    path: PathBuf,
    drawing: Option<Drawing>,
}

/// A line of a JSON-lines file: the file's text, the line's bytes in it, its number (1-based).
struct Drawing {
    text: Arc<str>,
    span: Range<usize>,
    line: usize,
}

impl Input {
    /// How the input is named in messages and the summary: the file, and `:LINE` for a drawing.
    fn label(&self) -> String {
        match &self.drawing {
            Some(d) => format!("{}:{}", display(&self.path), d.line),
            None => display(&self.path),
        }
    }

    /// The demonstration: the file read whole, or the drawing's line read as a JSON document.
    fn read(&self, options: &ReadOptions) -> CliResult<decomp_io::Demonstration> {
        let Some(d) = &self.drawing else {
            return read_demonstration(&self.path, options);
        };
        let label = self.label();
        let options = ReadOptions {
            format: Some(decomp_io::Format::Json),
            ..options.clone()
        };
        decomp_io::Demonstration::from_text(&d.text[d.span.clone()], &label, &options)
            .map_err(|e| CliError::input(format!("{label}: {e}")))
    }
}

/// Whether `path` names a file of JSON lines, whose lines a batch reads as inputs.
fn json_lines(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("ndjson") || e.eq_ignore_ascii_case("jsonl"))
}

/// The batch's inputs: each file, and each non-empty line of a JSON-lines file (a file that
/// cannot be read stays one input, whose error its row reports).
fn inputs_of(files: Vec<PathBuf>) -> Vec<Input> {
    let mut inputs = Vec::new();
    for path in files {
        let text = if json_lines(&path) {
            decomp_io::read_text(&path).ok()
        } else {
            None
        };
        let Some(text) = text else {
            inputs.push(Input {
                path,
                drawing: None,
            });
            continue;
        };
        let text: Arc<str> = Arc::from(text);
        let mut start = 0;
        let mut found = false;
        for (k, line) in text.split_inclusive('\n').enumerate() {
            let span = start..start + line.len();
            start = span.end;
            if line.trim().is_empty() {
                continue;
            }
            found = true;
            inputs.push(Input {
                path: path.clone(),
                drawing: Some(Drawing {
                    text: Arc::clone(&text),
                    span,
                    line: k + 1,
                }),
            });
        }
        if !found {
            // An empty file: one input, whose reading says so.
            inputs.push(Input {
                path,
                drawing: None,
            });
        }
    }
    inputs
}

/// Result file names of the batch's inputs: [`result_names`] of their files, and `-LINE` after
/// it for a drawing of a JSON-lines file.
fn input_names(inputs: &[Input]) -> Vec<String> {
    let mut files: Vec<PathBuf> = inputs.iter().map(|i| i.path.clone()).collect();
    files.dedup();
    let names: HashMap<&PathBuf, String> = files.iter().zip(result_names(&files)).collect();
    inputs
        .iter()
        .map(|i| match &i.drawing {
            Some(d) => format!("{}-{}", names[&i.path], d.line),
            None => names[&i.path].clone(),
        })
        .collect()
}

/// Result file names: the input's stem, or, where stems collide, its path with separators
/// turned into `__`.
pub fn result_names(inputs: &[PathBuf]) -> Vec<String> {
    let stem = |p: &Path| {
        p.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "input".into())
    };
    let mut count: HashMap<String, usize> = HashMap::new();
    for p in inputs {
        *count.entry(stem(p)).or_default() += 1;
    }
    inputs
        .iter()
        .map(|p| {
            let s = stem(p);
            if count[&s] == 1 {
                s
            } else {
                let parts: Vec<String> = p
                    .with_extension("")
                    .components()
                    .filter_map(|c| match c {
                        std::path::Component::Normal(n) => Some(n.to_string_lossy().into_owned()),
                        _ => None,
                    })
                    .collect();
                parts.join("__")
            }
        })
        .collect()
}

/// What every input of a batch shares: the decomposer, the options and how to read inputs.
struct Shared<'s> {
    /// The set's decomposer.
    decomposer: Decomposer<'s, BoxedSet>,
    /// Solver options.
    options: Options,
    /// Input reading options.
    read: ReadOptions,
}

/// One row of the summary.
struct Row {
    file: String,
    outcome: Result<ResultFile, CliError>,
}

impl Row {
    fn csv(&self) -> String {
        match &self.outcome {
            Ok(f) => {
                let s = f.strokes();
                let segments: usize = s.iter().map(|r| r.movements()).sum();
                let samples: usize = s.iter().map(|r| r.samples).sum();
                let max_error = s.iter().map(|r| r.max_error).fold(0.0, f64::max);
                let per_brush = s
                    .iter()
                    .map(|r| {
                        if r.brush > 0.0 {
                            r.max_error / r.brush
                        } else {
                            0.0
                        }
                    })
                    .fold(0.0, f64::max);
                let sse: f64 = s.iter().map(|r| r.rmse * r.rmse * r.samples as f64).sum();
                let rmse = (sse / samples.max(1) as f64).sqrt();
                let brush = s.first().map_or(0.0, |r| r.brush);
                format!(
                    "{},ok,{},{samples},{segments},{max_error},{per_brush},{rmse},{brush},,{}\n",
                    csv_field(&self.file),
                    s.len(),
                    termination(f)
                )
            }
            Err(e) => format!(
                "{},failed,,,,,,,,{},\n",
                csv_field(&self.file),
                csv_field(&e.message)
            ),
        }
    }
}

/// Why the solver stopped on a result: `converged`, or the first other reason of its strokes
/// (`timeout`, `cycle`, `iteration-cap`).
pub fn termination(f: &ResultFile) -> decomp_core::Termination {
    f.strokes()
        .iter()
        .map(|r| r.termination)
        .find(|t| *t != decomp_core::Termination::Converged)
        .unwrap_or(decomp_core::Termination::Converged)
}

/// Decomposes `input` into `out`; the result, and the notes of reading the input.
fn process(
    args: &BatchArgs,
    input: &Input,
    out: &Path,
    d: &Shared<'_>,
) -> Result<(ResultFile, Vec<String>), CliError> {
    // A result that cannot be read back (an older version's, say) is made again.
    if args.resume
        && out.exists()
        && let Ok(done) = read_result(out)
    {
        return Ok((done, Vec::new()));
    }
    let demo = input.read(&d.read)?;
    let results = solve_demonstration(&d.decomposer, d.options, &demo)?;
    let file = ResultFile::new(&demo, &results);
    // Pictures first: the result's existence marks the input as done for --resume.
    let pictures = PictureArgs {
        svg: args.svg.then(|| out.with_extension("svg")),
        png: args.png.then(|| out.with_extension("png")),
        size: args.size,
        no_names: false,
        draw_brush: false,
        view: args.view,
    };
    let panel = [Panel {
        title: title(&demo.label, file.strokes()),
        strokes: file.strokes(),
        style: pictures.style(),
    }];
    pictures.render(&panel[..], 1)?.write()?;
    let file = if args.compact { file.compact() } else { file };
    write_atomic_with(out, |w| file.write_json(w).map_err(std::io::Error::other))?;
    Ok((file, demo.notes))
}

/// Runs `decomp batch`.
pub fn run(registry: &primitives_learned::Registry, args: &BatchArgs) -> CliResult {
    // First of all, so that an interruption while the set's tables are built is handled as
    // one during the run (nothing written, exit 130).
    crate::interrupt::install();
    // The output folder may lie inside an input folder: its results are not inputs.
    let skip = args.out.canonicalize().ok();
    let inputs = inputs_of(expand(&args.inputs, skip.as_deref())?);
    let names = input_names(&inputs);
    let set = args.solve.set(registry)?;
    let shared = Shared {
        decomposer: decomposer(&set)?,
        options: args.solve.options()?,
        read: args.read.options()?,
    };
    if args.jobs == Some(0) {
        return Err(CliError::input("--jobs must be at least 1"));
    }
    std::fs::create_dir_all(&args.out).map_err(|e| {
        CliError::runtime(format!(
            "{}: cannot create the folder: {e}",
            display(&args.out)
        ))
    })?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::runtime(format!("cannot start worker threads: {e}")))?;
    let bar = if std::io::stderr().is_terminal() {
        let b = ProgressBar::new(inputs.len() as u64);
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} {msg}") {
            b.set_style(style);
        }
        Some(b)
    } else {
        None
    };
    let started = Instant::now();
    let said = crate::input::SaidOnce::default();
    let rows: Vec<Option<Row>> = pool.install(|| {
        inputs
            .par_iter()
            // One input per piece of work: inputs differ in length, and rayon splits a piece
            // further only once it has been stolen, so coarse pieces leave a worker idle at
            // the end (with two workers, about a quarter of the run here).
            .with_max_len(1)
            .zip(&names)
            .map(|(input, name)| {
                if crate::interrupt::interrupted() {
                    return None;
                }
                let out = args.out.join(format!("{name}.json"));
                let (outcome, notes) = match process(args, input, &out, &shared) {
                    Ok((f, notes)) => (Ok(f), notes),
                    Err(e) => (Err(e), Vec::new()),
                };
                let file = input.label();
                let line = match &outcome {
                    Ok(f) => format!(
                        "ok {file}: {} segments{}",
                        f.strokes().iter().map(|r| r.movements()).sum::<usize>(),
                        match termination(f) {
                            decomp_core::Termination::Converged => String::new(),
                            t => format!(" (stopped: {t})"),
                        }
                    ),
                    Err(e) => format!("FAILED {}", e.message),
                };
                match &bar {
                    Some(b) => {
                        if outcome.is_err() {
                            b.println(&line);
                        }
                        // Beside the bar, a kind of note is said once (the first file's).
                        for note in notes.iter().filter(|n| said.first_time(n)) {
                            b.println(format!("note: {file}: {note} (said once)"));
                        }
                        b.inc(1);
                    }
                    None => {
                        eprintln!("{line}");
                        for note in &notes {
                            eprintln!("note: {file}: {note}");
                        }
                    }
                }
                Some(Row { file, outcome })
            })
            .collect()
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if crate::interrupt::interrupted() {
        // Every result written is whole; the summary is left as it was.
        let done = rows.iter().flatten().filter(|r| r.outcome.is_ok()).count();
        return Err(CliError {
            message: format!(
                "interrupted: {done} of {} inputs decomposed into {}; the summary was not \
                 written",
                rows.len(),
                display(&args.out)
            ),
            hint: Some("run the same command with --resume to finish the rest".into()),
            code: crate::interrupt::EXIT_INTERRUPTED,
        });
    }
    let rows: Vec<Row> = rows.into_iter().flatten().collect();
    let mut table = format!(
        "{},max_error,max_error_per_brush,rmse,brush,error,termination\n",
        decomp_io::SUMMARY_HEADER
    );
    for r in &rows {
        table += &r.csv();
    }
    let summary = args.out.join(SUMMARY_FILE);
    write_atomic(&summary, table.as_bytes())?;
    let failed: Vec<&CliError> = rows
        .iter()
        .filter_map(|r| r.outcome.as_ref().err())
        .collect();
    eprintln!(
        "{} of {} inputs decomposed in {:.1} s; summary: {}",
        rows.len() - failed.len(),
        rows.len(),
        started.elapsed().as_secs_f64(),
        display(&summary)
    );
    if args.report {
        let page = args.out.join(REPORT_FILE);
        crate::report::write(std::slice::from_ref(&args.out), &page, None)?;
        eprintln!("report: {}", display(&page));
    }
    if failed.is_empty() {
        return Ok(());
    }
    let code = if failed.iter().all(|e| e.code == EXIT_INPUT) {
        EXIT_INPUT
    } else {
        EXIT_RUNTIME
    };
    Err(CliError {
        message: format!(
            "{} of {} inputs failed (listed in {})",
            failed.len(),
            rows.len(),
            display(&summary)
        ),
        hint: None,
        code,
    })
}
