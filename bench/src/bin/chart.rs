//! A line chart of two columns of a CSV table, one line per value of a series column, as SVG:
//! how the benchmark reports draw time against samples (docs/scaling.svg).
//!
//! ```text
//! cargo run --release -p decomp-bench --bin chart -- docs/scaling.csv --x samples --y seconds \
//!     --series series --log --svg docs/scaling.svg
//! ```
//!
//! `--png OUT.png` draws the same chart in pixels. `--log` makes both axes logarithmic (rows with values <= 0 are then left out). The table may
//! begin with a byte-order mark and use CRLF line ends; a missing column lists the columns there
//! are, a cell that is not a number names its line. Exit 2 on bad input or usage.

use std::path::PathBuf;
use std::process::ExitCode;

use decomp_render::{Axis, LineChart, Series, png, svg};

const USAGE: &str = "usage: chart TABLE.csv --x COLUMN --y COLUMN [--series COLUMN] [--log] --svg OUT.svg|--png OUT.png";

/// The command line.
#[derive(Debug, Default)]
struct Args {
    table: PathBuf,
    x: String,
    y: String,
    series: Option<String>,
    log: bool,
    out: PathBuf,
    png: bool,
}

fn parse(mut words: impl Iterator<Item = String>) -> Result<Args, String> {
    let mut args = Args::default();
    let (mut table, mut x, mut y, mut out) = (None, None, None, None);
    while let Some(w) = words.next() {
        let mut value = |flag: &str| words.next().ok_or(format!("{flag} needs a value"));
        match w.as_str() {
            "--x" => x = Some(value("--x")?),
            "--y" => y = Some(value("--y")?),
            "--series" => args.series = Some(value("--series")?),
            "--svg" => out = Some(PathBuf::from(value("--svg")?)),
            "--png" => {
                out = Some(PathBuf::from(value("--png")?));
                args.png = true;
            }
            "--log" => args.log = true,
            "-h" | "--help" => return Err(USAGE.into()),
            f if f.starts_with("--") => return Err(format!("unknown flag {f}")),
            _ if table.is_some() => return Err(format!("a second table `{w}`")),
            _ => table = Some(PathBuf::from(w)),
        }
    }
    args.table = table.ok_or("no table given")?;
    args.x = x.ok_or("--x is required")?;
    args.y = y.ok_or("--y is required")?;
    args.out = out.ok_or("--svg or --png is required")?;
    Ok(args)
}

/// The table's lines: (x, y) per series, in the order each series first appears.
fn read_series(args: &Args) -> Result<Vec<Series>, String> {
    let bad = |m: String| format!("{}: {m}", args.table.display());
    let bytes = std::fs::read(&args.table).map_err(|e| bad(e.to_string()))?;
    let text = String::from_utf8(bytes).map_err(|_| bad("not UTF-8 text".into()))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let mut reader = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| bad(e.to_string()))?
        .iter()
        .map(str::to_string)
        .collect();
    let column = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            bad(format!(
                "no `{name}` column; the columns are {}",
                header.join(", ")
            ))
        })
    };
    let (cx, cy) = (column(&args.x)?, column(&args.y)?);
    let cs = args.series.as_deref().map(column).transpose()?;
    let mut series: Vec<Series> = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let record = record.map_err(|e| bad(e.to_string()))?;
        let line = k + 2;
        let number = |c: usize, name: &str| {
            let v = record.get(c).unwrap_or("");
            v.trim()
                .parse::<f64>()
                .map_err(|_| bad(format!("line {line}: `{name}` is `{v}`, not a number")))
        };
        let (x, y) = (number(cx, &args.x)?, number(cy, &args.y)?);
        if !(x.is_finite() && y.is_finite()) || (args.log && (x <= 0.0 || y <= 0.0)) {
            continue;
        }
        let name = cs.map_or(String::new(), |c| record.get(c).unwrap_or("").to_string());
        match series.iter_mut().find(|s| s.name == name) {
            Some(s) => s.points.push((x, y)),
            None => series.push(Series {
                name,
                points: vec![(x, y)],
            }),
        }
    }
    if series.is_empty() {
        return Err(bad("no row to draw".into()));
    }
    Ok(series)
}

fn run(args: &Args) -> Result<(), String> {
    let chart = LineChart {
        caption: String::new(),
        x: Axis {
            label: args.x.clone(),
            log: args.log,
        },
        y: Axis {
            label: args.y.clone(),
            log: args.log,
        },
        series: read_series(args)?,
        key: args.series.is_some(),
    };
    let charts = [chart];
    let bytes = if args.png {
        png(&charts[..], 1, (760, 480))
    } else {
        svg(&charts[..], 1, (760, 480)).map(String::into_bytes)
    };
    let bytes = bytes.map_err(|e| e.to_string())?;
    if args.out.as_os_str() == "-" {
        use std::io::Write;
        return std::io::stdout()
            .write_all(&bytes)
            .map_err(|e| e.to_string());
    }
    // Written whole to a temporary file beside the target, then renamed: never half a picture.
    let tmp = args.out.with_extension("tmp");
    std::fs::write(&tmp, bytes)
        .and_then(|()| std::fs::rename(&tmp, &args.out))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            format!("{}: {e}", args.out.display())
        })?;
    println!("picture: {}", args.out.display());
    Ok(())
}

fn main() -> ExitCode {
    match parse(std::env::args().skip(1)).and_then(|a| run(&a)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("chart: {e}");
            ExitCode::from(2)
        }
    }
}
