//! `decomp stream`: reads a demonstration from standard input as it arrives and writes each
//! segment as soon as it is final ([`decomp_core::Stream`]), one JSON object per line.

use std::io::{BufRead, Write};

use clap::{Args, ValueEnum};
use decomp_core::{Brush, FinalSegment, Sample, Stream, StreamSummary};
use decomp_io::{CsvLines, LineEvent, json_line};
use decomp_recognition::{Model, StreamLabels};
use serde_json::{Value, json};

use crate::error::{CliError, CliResult};
use crate::input::{InputFormatArg, ReadArgs};
use crate::solve_args::{SolveArgs, option_error};

/// What a line that cannot be read does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OnError {
    /// Reported on standard error (with its line number) and left out; reading goes on.
    Skip,
    /// Reported, and the stream stops (exit code 2) after writing what was final.
    Stop,
}

/// `decomp stream` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp stream --drawing-area 1 < letter.csv
  tail -f arm.log | decomp stream --brush 0.01 --columns dims=j1,j2,j3,j4,j5,j6,j7,t=time
  printf '[0,0]\\n[1,0]\\n[2,0]\\n' | decomp stream --brush 0.05 --input-format json

Each line written is one JSON object, flushed at once: a segment as soon as it is final (the
fields of a result's segment, with `stroke` and `final_at`, the samples read when it was
written), then, when the input ends, the rest and
{\"end\": {\"samples\": N, \"segments\": K, \"max_error\": E, \"rmse\": R, ...}}.")]
pub struct StreamArgs {
    #[command(flatten)]
    pub read: ReadArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// What a line that cannot be read does.
    #[arg(long, value_enum, default_value_t = OnError::Skip)]
    pub on_error: OnError,
    /// A model `decomp classify train` wrote (of the stream's set): label lines too,
    /// `{"label", "at", "distance", "runner_up", "runner_up_distance"}`, each time segments
    /// become final and each time the label changes (the reading so far, final segments and
    /// those in progress, against the beginnings of the references), and one with
    /// `"final": true` at the end (the whole reading against the whole references).
    #[arg(long, value_name = "MODEL.json")]
    pub model: Option<std::path::PathBuf>,
}

/// The unit of a stream's time stamps, decided at its first stamp `first` and said in a note
/// ([`decomp_io::choose_time_unit`] of that one stamp: `--time-unit`, else the time column's
/// name, else a date, else seconds - a stream cannot wait for the steps between stamps that tell
/// a file's unit).
fn stream_time_unit(
    given: Option<decomp_io::TimeUnit>,
    column: Option<&str>,
    first: f64,
) -> decomp_io::TimeUnit {
    match decomp_io::choose_time_unit(given, column, &[&[first]]) {
        Some(reading) => {
            eprintln!("decomp stream: note: {}", reading.note());
            reading.unit
        }
        None => decomp_io::TimeUnit::Seconds,
    }
}

/// A sample's orientation, time and coordinates as the core takes them.
fn sample(s: &decomp_io::csv::LineSample) -> Sample<'_> {
    Sample {
        coords: &s.coords,
        time: s.time,
        orientation: s.orientation,
    }
}

/// The line of a final segment.
fn segment_line(s: &FinalSegment) -> Value {
    let mut v = serde_json::to_value(&s.record).unwrap_or(Value::Null);
    if let Some(o) = v.as_object_mut() {
        o.insert("stroke".into(), json!(s.stroke));
        o.insert("final_at".into(), json!(s.final_at));
    }
    v
}

fn end_line(summary: &StreamSummary, skipped: usize) -> Value {
    json!({"end": {
        "samples": summary.samples,
        "segments": summary.segments,
        "movements": summary.movements,
        "strokes": summary.strokes,
        "max_error": summary.max_error,
        "rmse": summary.rmse,
        "brush": summary.brush,
        "noise": summary.noise,
        "skipped_lines": skipped,
    }})
}

/// Writes lines and flushes; false when standard output is closed (a reader that stopped).
fn write_lines(out: &mut impl Write, lines: &[Value]) -> bool {
    for l in lines {
        if writeln!(out, "{l}").is_err() {
            return false;
        }
    }
    out.flush().is_ok()
}

/// The input's format: as asked, else JSON lines when the first line that is not blank starts
/// with `[`, `{` or `null`.
fn is_json(asked: Option<InputFormatArg>, first: &str) -> bool {
    match asked {
        Some(InputFormatArg::Json) => true,
        Some(InputFormatArg::Csv) => false,
        None => {
            let t = first.trim().trim_start_matches('\u{feff}');
            t.starts_with('[') || t.starts_with('{') || t.starts_with("null")
        }
    }
}

pub fn run(registry: &primitives_learned::Registry, args: &StreamArgs) -> CliResult {
    let set = args.solve.set(registry)?;
    let options = args.solve.options()?;
    let read = args.read.options()?;
    if !matches!(options.brush, Brush::Width(_) | Brush::DrawingArea(_)) {
        return Err(CliError::input(
            "decomp stream needs --drawing-area LEN or --brush W: the extent of a stream is not \
             known while it is read",
        ));
    }
    let mut labels = match &args.model {
        None => None,
        Some(path) => {
            let text = crate::io::read_text(path)?;
            let model = Model::from_json(&text).map_err(|e| CliError::in_file(path, e))?;
            if model.set != set.name() {
                return Err(CliError::in_file(
                    path,
                    format!(
                        "the model reads demonstrations with set `{}`, the stream's is `{}` (give --set {})",
                        model.set,
                        set.name(),
                        model.set
                    ),
                ));
            }
            Some(StreamLabels::new(model))
        }
    };
    let mut stream = Stream::new(&set, options).map_err(|e| match e {
        decomp_core::Error::InvalidSet { .. } => CliError::input(e.to_string()),
        e => option_error(e),
    })?;
    let stdin = std::io::stdin();
    let mut input = stdin.lock();
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let mut csv = CsvLines::new(&read.csv());
    // The unit of the time stamps, decided at the first one.
    let mut unit: Option<decomp_io::TimeUnit> = None;
    let mut json: Option<bool> = None;
    let (mut line_no, mut skipped) = (0usize, 0usize);
    let mut bytes = Vec::new();
    let mut failed: Option<CliError> = None;
    loop {
        bytes.clear();
        let n = input
            .read_until(b'\n', &mut bytes)
            .map_err(|e| CliError::runtime(format!("standard input: {e}")))?;
        let done = n == 0;
        let mut events = Vec::new();
        let mut bad: Option<String> = None;
        if done {
            if json != Some(true) {
                match csv.finish() {
                    Ok(e) => events = e,
                    Err(e) => bad = Some(e.to_string()),
                }
            }
        } else {
            line_no += 1;
            match std::str::from_utf8(&bytes) {
                Err(_) => bad = Some(format!("line {line_no}: not UTF-8 text")),
                Ok(text) => {
                    if json.is_none() && !text.trim().is_empty() {
                        json = Some(is_json(args.read.input_format, text));
                        if json == Some(true) && (read.columns.is_some() || read.pen.is_some()) {
                            return Err(CliError::input(
                                "--columns and --pen apply to CSV input, this is JSON lines",
                            ));
                        }
                    }
                    if json == Some(true) {
                        match json_line(text, line_no) {
                            Ok(Some(coords)) => events.push(LineEvent::Sample {
                                sample: decomp_io::csv::LineSample {
                                    coords,
                                    time: None,
                                    orientation: None,
                                },
                                line: line_no,
                            }),
                            Ok(None) => events.push(LineEvent::StrokeEnd),
                            Err(e) => bad = Some(e.to_string()),
                        }
                    } else {
                        match csv.push(text) {
                            Ok(e) => events = e,
                            // Without the header's layout no later line can be read.
                            Err(e) if !csv.has_layout() => {
                                failed = Some(CliError::input(e.to_string()));
                                break;
                            }
                            Err(e) => bad = Some(e.to_string()),
                        }
                    }
                }
            }
        }
        let mut lines = Vec::new();
        for event in events {
            let written = match event {
                LineEvent::Sample {
                    sample: mut s,
                    line,
                } => {
                    if let Some(t) = s.time {
                        let unit = *unit.get_or_insert_with(|| {
                            stream_time_unit(read.time_unit, csv.time_column(), t)
                        });
                        s.time = Some(t * unit.seconds());
                    }
                    let pushed = stream.push(&sample(&s)).map_err(|e| (line, e.to_string()));
                    if let (Ok(_), Some(l)) = (&pushed, labels.as_mut()) {
                        l.observe(&s.coords);
                    }
                    pushed
                }
                LineEvent::StrokeEnd => stream.end_stroke().map_err(|e| (line_no, e.to_string())),
            };
            match written {
                Ok(segments) => {
                    lines.extend(segments.iter().map(segment_line));
                    // Labelled after each sample, so that the drawing and the progress the
                    // label is judged on are of the same samples, however the lines arrive.
                    if let Some(l) = labels.as_mut() {
                        let p = l
                            .update(&stream, &segments)
                            .map_err(|e| CliError::runtime(e.to_string()))?;
                        lines.extend(p.map(|p| p.stream_line(stream.samples(), false)));
                    }
                }
                Err((line, message)) => {
                    // A sample the stream refuses (another dimension, a bad orientation) is a
                    // bad line; a failure of the solver is not.
                    bad = Some(format!("line {line}: {message}"));
                }
            }
        }
        if !write_lines(&mut out, &lines) {
            return Ok(());
        }
        if let Some(message) = bad {
            skipped += 1;
            match args.on_error {
                OnError::Skip => eprintln!("decomp stream: {message} (line skipped)"),
                OnError::Stop => {
                    failed = Some(CliError::input(message));
                    break;
                }
            }
        }
        if done {
            break;
        }
    }
    let (rest, summary) = stream
        .finish()
        .map_err(|e| CliError::runtime(e.to_string()))?;
    let mut lines: Vec<Value> = rest.iter().map(segment_line).collect();
    if let Some(l) = labels.as_mut() {
        let at = summary.samples;
        let p = l
            .finished(&set, &rest)
            .map_err(|e| CliError::runtime(e.to_string()))?;
        lines.extend(p.map(|p| p.stream_line(at, false)));
        let whole = l.last().map_err(|e| CliError::runtime(e.to_string()))?;
        lines.extend(whole.map(|p| p.stream_line(at, true)));
    }
    lines.push(end_line(&summary, skipped));
    write_lines(&mut out, &lines);
    match failed {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
