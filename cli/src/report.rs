//! `decomp report`: one self-contained HTML page to browse many results (a batch's folder,
//! several batches under different sets or strategies, `decompose --json` files) and
//! evaluations (`eval --json`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use clap::Args;
use decomp_io::ResultFile;
use decomp_render::{Reading, ReportInput, ReportTable};

use crate::error::{CliError, CliResult, display};
use crate::io::{outln, read_text, write_atomic};

/// `decomp report` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp batch letters/ --out R --set minjerk-7 && decomp report R --out letters.html
  decomp batch letters/ --out R51 --set minjerk-51 && decomp report R R51 --out compare.html
  decomp eval letters/ --json eval.json && decomp report eval.json --out eval.html
  decomp batch letters/ --out R --report        # writes R/report.html

The page works offline, opened from disk: everything is inline and it asks for nothing over the
network. Rows carry data-input=\"NAME\"; in the open detail view each segment's shape carries
data-segment=\"K\" (from 0) and data-primitive=\"NAME\".")]
pub struct ReportArgs {
    /// Result files (`decompose --json`, `batch`), folders of them (a batch's output, walked
    /// recursively; its summary.csv gives the failed inputs) and `eval --json` files.
    #[arg(required = true, value_name = "RESULTS")]
    pub results: Vec<PathBuf>,
    /// The page to write.
    #[arg(long, value_name = "PATH")]
    pub out: PathBuf,
    /// The page's heading [default: "decomp report: " and the inputs].
    #[arg(long, value_name = "TEXT")]
    pub title: Option<String>,
}

/// What a file given to the report holds.
enum Loaded {
    /// A decomposition result: the input's name, the file's path, the result.
    Result(String, String, ResultFile),
    /// A result file that could not be read, or a failed input of a batch.
    Failure(String, String),
    /// An evaluation's rows.
    Table(ReportTable),
}

/// Every JSON file under `path` (itself, if a file), sorted; a batch folder's failures from
/// its summary.
fn files(path: &Path, out: &mut Vec<Loaded>, json: &mut Vec<PathBuf>) -> CliResult {
    if path.is_file() {
        json.push(path.to_path_buf());
        return Ok(());
    }
    if !path.is_dir() {
        return Err(CliError::input(format!(
            "{}: no such file or folder",
            display(path)
        )));
    }
    let mut entries: Vec<PathBuf> = std::fs::read_dir(path)
        .map_err(|e| CliError::input(format!("{}: {e}", display(path))))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            files(&p, out, json)?;
        } else if p
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
        {
            json.push(p);
        } else if p
            .file_name()
            .is_some_and(|n| n == crate::batch::SUMMARY_FILE)
        {
            failures(&p, out)?;
        }
    }
    Ok(())
}

/// The failed inputs a batch's summary lists.
fn failures(summary: &Path, out: &mut Vec<Loaded>) -> CliResult {
    let text = read_text(summary)?;
    let mut reader = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| CliError::in_file(summary, e))?
        .clone();
    let col = |name: &str| headers.iter().position(|h| h == name);
    let (Some(file), Some(status), Some(error)) = (col("file"), col("status"), col("error")) else {
        return Ok(());
    };
    for row in reader.records() {
        let row = row.map_err(|e| CliError::in_file(summary, e))?;
        if row.get(status).is_some_and(|s| s != "ok") {
            let input = row.get(file).unwrap_or_default();
            let name = Path::new(input)
                .file_stem()
                .map_or_else(|| input.to_string(), |s| s.to_string_lossy().into_owned());
            out.push(Loaded::Failure(
                name,
                row.get(error).unwrap_or_default().to_string(),
            ));
        }
    }
    Ok(())
}

/// An evaluation's rows (`eval --json`'s `rows`) as a table titled `title`, charted by its
/// main figures.
fn eval_table(title: String, rows: &[serde_json::Value]) -> Option<ReportTable> {
    let first = rows.first()?.as_object()?;
    // What names a row first (dataset, set, strategy, ...), then the figures.
    const NAMING: [&str; 7] = [
        "dataset",
        "method",
        "set",
        "strategy",
        "protocol",
        "stop_rule",
        "alignment",
    ];
    let mut columns: Vec<String> = NAMING
        .iter()
        .filter(|k| first.contains_key(**k))
        .map(|k| k.to_string())
        .collect();
    // Then the figures, and the lists (confusions) last.
    let is_list = |k: &str| first[k].as_array().is_some_and(|a| a.len() > 2);
    columns.extend(
        first
            .keys()
            .filter(|k| !NAMING.contains(&k.as_str()) && !is_list(k))
            .cloned(),
    );
    columns.extend(first.keys().filter(|k| is_list(k)).cloned());
    fn cell(v: &serde_json::Value) -> String {
        match v {
            serde_json::Value::Null => String::new(),
            serde_json::Value::String(s) => s.clone(),
            // Figures to four decimals (whole numbers as they are).
            serde_json::Value::Number(n) if n.is_f64() => n
                .as_f64()
                .map_or_else(|| n.to_string(), |v| format!("{v:.4}")),
            // An interval as [low, high]; confusions (true, given, count) as true->given xN.
            serde_json::Value::Array(items) => {
                let parts: Vec<String> = items
                    .iter()
                    .map(|item| match item.as_array().map(Vec::as_slice) {
                        Some([t, g, n]) => format!("{}->{} x{}", cell(t), cell(g), cell(n)),
                        _ => cell(item),
                    })
                    .collect();
                format!("[{}]", parts.join(", "))
            }
            other => other.to_string(),
        }
    }
    let rows: Vec<Vec<String>> = rows
        .iter()
        .filter_map(|r| r.as_object())
        .map(|r| {
            columns
                .iter()
                .map(|c| r.get(c).map(cell).unwrap_or_default())
                .collect()
        })
        .collect();
    let charts = [
        "mean_segments",
        "within_brush",
        "mean_error_per_brush",
        "ms_per_trajectory",
        "retention",
        "accuracy_reproduction",
        "accuracy",
    ]
    .iter()
    .filter(|c| columns.iter().any(|k| k == *c))
    .map(|c| c.to_string())
    .collect();
    Some(ReportTable {
        title,
        columns,
        rows,
        charts,
        figures: Vec::new(),
    })
}

/// What the JSON file at `path` holds.
fn load(path: &Path) -> Loaded {
    let name = path
        .file_stem()
        .map_or_else(|| display(path), |s| s.to_string_lossy().into_owned());
    let text = match read_text(path) {
        Ok(t) => t,
        Err(e) => return Loaded::Failure(name, e.message),
    };
    match ResultFile::from_json(&text) {
        Ok(file) if file.is_compact() => Loaded::Failure(
            name,
            "a compact result (no samples to draw): decompose again without --compact".into(),
        ),
        Ok(file) => Loaded::Result(name, display(path), file),
        Err(e) => {
            let value: Option<serde_json::Value> = serde_json::from_str(&text).ok();
            match value.as_ref().and_then(|v| v.get("rows")?.as_array()) {
                Some(rows) => match eval_table(format!("evaluation: {}", display(path)), rows) {
                    Some(t) => Loaded::Table(t),
                    None => Loaded::Failure(name, "an evaluation without rows".into()),
                },
                None => Loaded::Failure(name, format!("not a decomp result: {e}")),
            }
        }
    }
}

/// Writes the report of `results` to `out`; returns the number of inputs and of readings.
pub fn write(results: &[PathBuf], out: &Path, heading: Option<&str>) -> CliResult<(usize, usize)> {
    let mut failed = Vec::new();
    let mut json = Vec::new();
    for p in results {
        files(p, &mut failed, &mut json)?;
    }
    let mut loaded = Vec::new();
    let out_canonical = out.canonicalize().ok();
    for p in json {
        // A report written before into the same folder is not one of its results.
        if out_canonical.is_some() && p.canonicalize().ok() == out_canonical {
            continue;
        }
        let l = load(&p);
        if let Loaded::Failure(_, why) = &l {
            eprintln!("note: {}: {why}; listed as a failure", display(&p));
        }
        loaded.push(l);
    }
    // The failures a batch's summary lists come after the results.
    loaded.extend(failed);
    // Inputs in order of first appearance, each with its readings in the order given and the
    // first failure said of it.
    let mut tables = Vec::new();
    let mut order: Vec<&str> = Vec::new();
    type Entry<'a> = (Vec<(&'a str, &'a ResultFile)>, Option<&'a str>);
    let mut by_name: BTreeMap<&str, Entry<'_>> = BTreeMap::new();
    for l in &loaded {
        let name = match l {
            Loaded::Table(t) => {
                tables.push(t.clone());
                continue;
            }
            Loaded::Result(name, ..) | Loaded::Failure(name, _) => name.as_str(),
        };
        let entry = by_name.entry(name).or_insert_with(|| {
            order.push(name);
            (Vec::new(), None)
        });
        match l {
            Loaded::Result(_, source, file) => entry.0.push((source, file)),
            Loaded::Failure(_, why) => {
                entry.1.get_or_insert(why);
            }
            Loaded::Table(_) => {}
        }
    }
    if order.is_empty() && tables.is_empty() {
        return Err(CliError::input(
            "no result to report: give result files, a batch's output folder or eval --json files",
        ));
    }
    let inputs: Vec<ReportInput<'_>> = order
        .iter()
        .map(|name| {
            let (readings, failure) = &by_name[name];
            ReportInput {
                name: name.to_string(),
                readings: readings
                    .iter()
                    .map(|(source, file)| Reading {
                        source,
                        // The input's path when the result knows it, else the result's.
                        label: match file {
                            ResultFile::Strokes(s) => &s.input,
                            ResultFile::Single(_) => source,
                        },
                        strokes: file.strokes(),
                    })
                    .collect(),
                failure: failure.map(str::to_string),
            }
        })
        .collect();
    let heading = heading.map_or_else(
        || {
            let shown: Vec<String> = results.iter().map(|p| display(p)).collect();
            format!("decomp report: {}", shown.join(", "))
        },
        str::to_string,
    );
    let page = decomp_render::report(&heading, &inputs, &tables)
        .map_err(|e| CliError::runtime(format!("report: {e}")))?;
    write_atomic(out, page.as_bytes())?;
    let readings = inputs.iter().map(|i| i.readings.len()).sum();
    Ok((inputs.len(), readings))
}

/// Writes the report page of one evaluation (`eval --report`): its rows as a table with bar
/// charts, and `figures` (inline SVG charts) under it.
pub fn write_table(
    title: &str,
    rows: &[serde_json::Value],
    figures: Vec<String>,
    out: &Path,
) -> CliResult {
    let mut table = eval_table(title.to_string(), rows)
        .ok_or_else(|| CliError::input("the evaluation has no rows to report"))?;
    table.figures = figures;
    let page = decomp_render::report(title, &[], &[table])
        .map_err(|e| CliError::runtime(format!("report: {e}")))?;
    write_atomic(out, page.as_bytes())
}

/// Runs `decomp report`.
pub fn run(args: &ReportArgs) -> CliResult {
    let (inputs, readings) = write(&args.results, &args.out, args.title.as_deref())?;
    let size = std::fs::metadata(&args.out).map_or(0, |m| m.len());
    outln!(
        "report of {inputs} inputs ({readings} readings): {} ({:.0} KB)",
        display(&args.out),
        size as f64 / 1024.0
    );
    Ok(())
}
