//! Runs one fixed input with one set and strategy many times, for a profiler:
//!
//! ```text
//! cargo build --release -p decomp-bench --bin repeat
//! perf record -g target/release/repeat letter-1000 minjerk-51 refined 200
//! ```
//!
//! INPUT is one of the bench inputs or the path of a CSV or JSON file. Prints the segments and
//! the mean and fastest time per run.

use std::time::Instant;

use decomp_bench::{BoxError, inputs, sets};
use decomp_core::{Decomposer, Options, Strategy};

fn main() -> Result<(), BoxError> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [input, set, strategy, runs] = args.as_slice() else {
        return Err("usage: repeat INPUT SET STRATEGY RUNS".into());
    };
    let path = std::path::Path::new(input);
    let demo = if path.is_file() {
        decomp_io::read_demonstration(path, &decomp_io::ReadOptions::default())?
    } else {
        inputs()?
            .into_iter()
            .find(|i| i.name == *input)
            .ok_or_else(|| format!("no input `{input}`"))?
            .demonstration()
    };
    let (sets, _) = sets()?;
    let set = sets
        .iter()
        .find(|s| &s.label == set)
        .ok_or_else(|| format!("no set `{set}`"))?;
    let mut o = Options::default();
    o.strategy = strategy.parse::<Strategy>()?;
    let runs: usize = runs.parse()?;
    let d = Decomposer::new(&set.set)?;
    let start = Instant::now();
    let (mut segments, mut fastest) = (0, f64::INFINITY);
    for _ in 0..runs {
        let t0 = Instant::now();
        let r = d.decompose_drawing(&demo.strokes, &o)?;
        fastest = fastest.min(t0.elapsed().as_secs_f64());
        segments = r.iter().map(|r| r.fitted_segments()).sum();
    }
    let each = start.elapsed().as_secs_f64() / runs.max(1) as f64;
    println!(
        "{segments} segments, {:.3} ms per run, fastest {:.3} ms",
        each * 1e3,
        fastest * 1e3
    );
    Ok(())
}
