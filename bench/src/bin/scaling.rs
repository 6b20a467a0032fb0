//! Time and peak memory against the number of samples, for each strategy with minjerk-51, on
//! trajectories whose features grow with their length: `decomp generate --count 1 --seed 3
//! --parts P` for P = 10, 100, 1000, 10000 (about 10^3 ... 10^6 samples), once with the automatic
//! brush (which widens as the drawing grows) and once with the brush fixed at the smallest
//! input's, so that the number of features seen really grows with P.
//!
//! ```text
//! cargo build --release -p decomp-bench --bin scaling
//! target/release/scaling docs/scaling.csv > docs/scaling.md
//! ```
//!
//! Writes the markdown report to standard output and the measurements to the CSV file named
//! (drawn by this crate's `chart`, see the report). Each case runs in a child process of its own (this
//! binary again, with `--case`), which reads the CSV file as `decomp decompose` does, decomposes it
//! on one thread, and writes the result's JSON to nowhere; it reports the decomposition's time and
//! the process's peak resident memory (Linux's `VmHWM`; elsewhere not measured).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use decomp_bench::BoxError;
use decomp_core::{Brush, Decomposer, Options, PrimitiveSource, Strategy};
use decomp_eval::{SyntheticSpec, synthetic_case};

/// Primitives per trajectory: about 100 samples each.
const PARTS: [usize; 4] = [10, 100, 1000, 10_000];

/// One measured case.
struct Case {
    series: String,
    samples: usize,
    segments: usize,
    seconds: f64,
    peak_mb: Option<f64>,
    /// How the run ended (`converged`, `cycle`, `iteration-cap`).
    termination: String,
}

/// The process's peak resident memory in MB (`VmHWM` of `/proc/self/status`).
fn peak_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// The child: decomposes `file` with `strategy` and the brush (`auto` or a width), printing
/// `samples segments seconds peak_mb`.
fn run_case(file: &Path, strategy: &str, brush: &str) -> Result<(), BoxError> {
    let demo = decomp_io::read_demonstration(file, &decomp_io::ReadOptions::default())?;
    let set = primitives_learned::Registry::new().resolve("minjerk-51")?;
    let d = Decomposer::new(&set)?;
    let mut o = Options::default();
    o.strategy = strategy.parse::<Strategy>()?;
    if brush != "auto" {
        o.brush = Brush::Width(brush.parse()?);
    }
    let start = Instant::now();
    let results = d.decompose_drawing(&demo.strokes, &o)?;
    let seconds = start.elapsed().as_secs_f64();
    decomp_io::ResultFile::new(&demo, &results).write_json(std::io::sink())?;
    let segments: usize = results.iter().map(|r| r.fitted_segments()).sum();
    let samples: usize = demo.strokes.iter().map(|s| s.len()).sum();
    let peak = peak_mb().map_or("-".to_string(), |m| format!("{m:.1}"));
    let termination = results
        .first()
        .map_or("-".to_string(), |r| r.termination.to_string());
    println!("{samples} {segments} {seconds} {peak} {termination}");
    Ok(())
}

/// Runs one case in a child process.
fn measure(file: &Path, strategy: Strategy, brush: &str, series: &str) -> Result<Case, BoxError> {
    let out = Command::new(std::env::current_exe()?)
        .arg("--case")
        .arg(file)
        .arg(strategy.to_string())
        .arg(brush)
        .output()?;
    if !out.status.success() {
        return Err(format!(
            "{}: {}",
            file.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )
        .into());
    }
    let text = String::from_utf8(out.stdout)?;
    let f: Vec<&str> = text.split_whitespace().collect();
    let [samples, segments, seconds, peak, termination] = f.as_slice() else {
        return Err(format!("unexpected answer from the child: {text}").into());
    };
    Ok(Case {
        series: series.to_string(),
        samples: samples.parse()?,
        segments: segments.parse()?,
        seconds: seconds.parse()?,
        peak_mb: peak.parse().ok(),
        termination: termination.to_string(),
    })
}

/// Least-squares slope of log(seconds) against log(samples).
fn exponent(cases: &[&Case]) -> f64 {
    let pts: Vec<(f64, f64)> = cases
        .iter()
        .map(|c| ((c.samples as f64).ln(), c.seconds.max(1e-9).ln()))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0 / n, b + p.1 / n));
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + (p.0 - mx) * (p.1 - my), b + (p.0 - mx).powi(2))
    });
    sxy / sxx
}

fn main() -> Result<(), BoxError> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [flag, file, strategy, brush] = args.as_slice()
        && flag == "--case"
    {
        return run_case(Path::new(file), strategy, brush);
    }
    let [csv_out] = args.as_slice() else {
        return Err("usage: scaling OUT.csv > REPORT.md".into());
    };
    // The inputs, written once as `decomp generate` writes them.
    let dir = std::env::temp_dir().join(format!("decomp-scaling-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let set = primitives_learned::Registry::new().resolve("minjerk-51")?;
    let mut files: Vec<PathBuf> = Vec::new();
    for parts in PARTS {
        let spec = SyntheticSpec {
            parts,
            ..SyntheticSpec::default()
        };
        let case = synthetic_case(&set, &spec, 3, 0)?;
        let path = dir.join(format!("parts-{parts}.csv"));
        std::fs::write(&path, decomp_io::write_csv(&case.trajectory))?;
        files.push(path);
    }
    // The smallest input's automatic brush, for the fixed-brush series.
    let first = decomp_io::read_demonstration(&files[0], &decomp_io::ReadOptions::default())?;
    let fixed = Brush::Auto.width(set.precision(), &first.strokes[0])?;
    let mut cases = Vec::new();
    for strategy in Strategy::ALL {
        for (brush, label) in [
            ("auto".to_string(), "auto brush"),
            (fixed.to_string(), "fixed brush"),
        ] {
            let series = format!("{strategy} ({label})");
            for file in &files {
                let case = measure(file, strategy, &brush, &series)?;
                eprintln!(
                    "{series}: {} samples, {} segments, {:.3} s",
                    case.samples, case.segments, case.seconds
                );
                cases.push(case);
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    let mut csv = String::from("series,samples,segments,seconds,peak_mb\n");
    for c in &cases {
        let peak = c.peak_mb.map_or(String::new(), |m| format!("{m:.1}"));
        writeln!(
            csv,
            "{},{},{},{:.6},{peak}",
            c.series, c.samples, c.segments, c.seconds
        )?;
    }
    std::fs::write(csv_out, csv)?;
    report(&cases, fixed, csv_out);
    Ok(())
}

/// The markdown report.
fn report(cases: &[Case], fixed: f64, csv: &str) {
    println!("# Scaling\n");
    println!(
        "Generated by `cargo build --release -p decomp-bench --bin scaling && \
         target/release/scaling {csv} > docs/scaling.md`, then `cargo run --release -p decomp-bench --bin chart -- {csv} --x samples \
         --y seconds --series series --log --svg docs/scaling.svg`. Release build, one thread, \
         minjerk-51 and each strategy's defaults, on `decomp generate --count 1 --seed 3 --parts P` \
         for P = 10, 100, 1000, 10 000; once with the automatic brush and once with the brush \
         fixed at the smallest input's ({fixed:.4}), so that the features seen grow with P. \
         Each case runs in a process of its own, which reads the CSV file, decomposes it (the time \
         below) and writes the result's JSON; peak memory is that process's peak resident set.\n"
    );
    println!("![time against samples](scaling.svg)\n");
    println!("| series | samples | segments | seconds | peak MB | termination |");
    println!("|---|---|---|---|---|---|");
    for c in cases {
        let peak = c.peak_mb.map_or("-".to_string(), |m| format!("{m:.0}"));
        println!(
            "| {} | {} | {} | {:.3} | {peak} | {} |",
            c.series, c.samples, c.segments, c.seconds, c.termination
        );
    }
    println!(
        "\n`cycle`: the paper's literal loop returned to a decomposition it had already reached \
         and stopped there (docs/algorithm.md Section 6), so it reads fewer segments than the \
         other strategies."
    );
    println!("\nFitted exponents (least-squares slope of log time against log samples):\n");
    println!("| series | 10^3 to 10^6 | 10^4 to 10^6 |");
    println!("|---|---|---|");
    let mut series: Vec<&str> = Vec::new();
    for c in cases {
        if !series.contains(&c.series.as_str()) {
            series.push(&c.series);
        }
    }
    for s in series {
        let all: Vec<&Case> = cases.iter().filter(|c| c.series == s).collect();
        let upper: Vec<&Case> = all.iter().copied().filter(|c| c.samples >= 5000).collect();
        println!("| {s} | {:.2} | {:.2} |", exponent(&all), exponent(&upper));
    }
}
