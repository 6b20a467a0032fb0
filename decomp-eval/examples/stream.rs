//! The stream against the offline reading (issue 27): the paper's synthetic test with K
//! primitives per trajectory (minjerk-51), each trajectory read offline by `refined` and
//! streamed in chunks of 1 to 64 samples (seeded) with the same brush - the width the offline
//! reading measures on the whole trajectory - and the same noise rule. Prints exact recovery
//! (`decomp_eval::exact_recovery`'s rule) for both, the share of segments other than the last two
//! written before the input ended, the median latency (`final_at - end`, samples) beside the
//! median segment length, and the time of both readings.
//!
//! ```text
//! cargo run --release -p decomp-eval --example stream -- [COUNT] [PARTS] [NOISE]
//! cargo run --release -p decomp-eval --example stream -- long SAMPLES [offline]
//! ```
//!
//! `long` streams one demonstration of about SAMPLES samples, the paper's 12-primitive
//! trajectories one after another (each moved to start where the last ended), generated as
//! they are pushed, and prints the time, the segments and the peak resident memory (VmHWM);
//! with `offline`, the same samples are also collected and decomposed as one file.

use std::time::Instant;

use decomp_core::{Brush, Decomposer, Options, Sample, Stream};
use decomp_eval::{SyntheticSpec, exact_recovery, synthetic_case};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { 0.0 } else { v[v.len() / 2] }
}

/// The peak resident memory of this process, kB (Linux).
fn peak_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn long(samples: usize, offline: bool) -> Result<(), Box<dyn std::error::Error>> {
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let spec = SyntheticSpec {
        parts: 12,
        ..SyntheticSpec::default()
    };
    // The brush of one 12-primitive trajectory: the drawing area of each piece.
    let first = synthetic_case(&set, &spec, 5, 0)?.trajectory;
    let brush = Decomposer::new(&set)?.decompose(&first)?.brush;
    let options = Options::default().brush(Brush::Width(brush));
    let mut stream = Stream::new(&set, options)?;
    let (mut kept, mut end, mut segments, mut n) = (Vec::new(), [0.0; 2], 0, 0);
    let t0 = Instant::now();
    let mut spent = 0.0;
    let mut index = 0;
    while n < samples {
        let t = synthetic_case(&set, &spec, 5, index)?.trajectory;
        let shift = [end[0] - t.sample(0)[0], end[1] - t.sample(0)[1]];
        let started = Instant::now();
        for k in usize::from(index > 0)..t.len() {
            let p = [t.sample(k)[0] + shift[0], t.sample(k)[1] + shift[1]];
            segments += stream.push(&Sample::at(&p))?.len();
            if offline {
                kept.push(p);
            }
            end = p;
            n += 1;
        }
        spent += started.elapsed().as_secs_f64();
        index += 1;
    }
    let started = Instant::now();
    let (rest, summary) = stream.finish()?;
    spent += started.elapsed().as_secs_f64();
    segments += rest.len();
    println!(
        "stream: {n} samples, {segments} segments ({} movements), {:.1} ms pushing and finishing ({:.1} ms in all), peak memory {} kB",
        summary.movements,
        1e3 * spent,
        1e3 * t0.elapsed().as_secs_f64(),
        peak_kb().unwrap_or(0)
    );
    if offline {
        let t = decomp_core::Trajectory::from_xy(&kept)?;
        let started = Instant::now();
        let r = Decomposer::new(&set)?
            .options(Options::default().brush(Brush::Width(brush)))
            .decompose(&t)?;
        println!(
            "offline refined, same brush: {} segments, {:.1} ms; stream / offline {:.2}",
            r.segments.len(),
            1e3 * started.elapsed().as_secs_f64(),
            spent / started.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

/// Every demonstration of a folder read offline and streamed (with the offline reading's brush):
/// segments per demonstration and how many readings agree on their decomposition points.
fn data(folder: &str) -> Result<(), Box<dyn std::error::Error>> {
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let d = Decomposer::new(&set)?;
    let tables = Stream::new(&set, Options::default().brush(Brush::Width(1.0)))?.tables();
    let items = decomp_eval::Dataset::load(std::path::Path::new(folder))?.items;
    let (mut offline_segments, mut stream_segments, mut same) = (0, 0, 0);
    for item in &items {
        let t = &item.trajectory;
        let offline = d.decompose(t)?;
        let options = Options::default().brush(Brush::Width(offline.brush));
        let mut stream = Stream::with_tables(&set, options, &tables)?;
        let mut written = stream.extend(t)?;
        let (rest, summary) = stream.finish()?;
        written.extend(rest);
        offline_segments += offline.fitted_segments();
        stream_segments += summary.movements;
        let mut points: Vec<usize> = written.iter().map(|s| s.segment.start).collect();
        points.push(t.len() - 1);
        same += usize::from(points == offline.decomposition_points());
    }
    let n = items.len().max(1) as f64;
    println!(
        "{folder}: {} demonstrations; movements per demonstration offline {:.2}, stream {:.2}; the same decomposition points in {same}",
        items.len(),
        offline_segments as f64 / n,
        stream_segments as f64 / n
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("data") {
        for folder in &args[1..] {
            data(folder)?;
        }
        return Ok(());
    }
    if args.first().map(String::as_str) == Some("long") {
        let samples = args.get(1).map_or(Ok(100_000), |s| s.parse())?;
        return long(samples, args.get(2).map(String::as_str) == Some("offline"));
    }
    let count: u64 = args.first().map_or(Ok(100), |s| s.parse())?;
    let parts: usize = args.get(1).map_or(Ok(12), |s| s.parse())?;
    let noise: f64 = args.get(2).map_or(Ok(0.0), |s| s.parse())?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let spec = SyntheticSpec {
        parts,
        noise,
        ..SyntheticSpec::default()
    };
    let d = Decomposer::new(&set)?;
    let tables = Stream::new(&set, Options::default().brush(Brush::Width(1.0)))?.tables();
    let mut rng = ChaCha8Rng::seed_from_u64(27);
    let (mut offline_exact, mut stream_exact) = (0, 0);
    let (mut early, mut countable) = (0, 0);
    let (mut latency, mut lengths) = (Vec::new(), Vec::new());
    let (mut offline_s, mut stream_s) = (0.0, 0.0);
    let mut samples = 0;
    let (mut offline_segments, mut stream_segments) = (0, 0);
    for index in 0..count {
        let case = synthetic_case(&set, &spec, 1, index)?;
        let t = &case.trajectory;
        let n = t.len();
        samples += n;
        let t0 = Instant::now();
        let offline = d.decompose(t)?;
        offline_s += t0.elapsed().as_secs_f64();
        offline_exact += usize::from(exact_recovery(&offline, &case.breakpoints));
        offline_segments += offline.fitted_segments();
        let options = Options::default().brush(Brush::Width(offline.brush));
        let t0 = Instant::now();
        let mut stream = Stream::with_tables(&set, options, &tables)?;
        let mut written = Vec::new();
        let mut k = 0;
        while k < n {
            let chunk = rng.random_range(1..=64).min(n - k);
            for j in k..k + chunk {
                written.extend(stream.push(&Sample::at(t.sample(j)))?);
            }
            k += chunk;
        }
        let (rest, summary) = stream.finish()?;
        stream_s += t0.elapsed().as_secs_f64();
        let before_end = written.len();
        written.extend(rest);
        // The stream's decomposition points, judged by the offline rule.
        let mut points: Vec<usize> = written.iter().map(|s| s.segment.start).collect();
        points.push(n - 1);
        let tol = 0.01 * n as f64;
        let exact = points.len() == case.breakpoints.len()
            && points
                .iter()
                .zip(&case.breakpoints)
                .all(|(&a, &b)| (a as f64 - b as f64).abs() <= tol)
            && summary.max_error < 0.1 * summary.brush;
        stream_exact += usize::from(exact);
        stream_segments += summary.movements;
        let m = written.len();
        for (i, s) in written.iter().enumerate() {
            lengths.push((s.segment.end - s.segment.start) as f64);
            if i + 2 < m {
                countable += 1;
                early += usize::from(i < before_end);
                latency.push((s.final_at - s.segment.end) as f64);
            }
        }
    }
    let share = |a: usize| 100.0 * a as f64 / count.max(1) as f64;
    println!(
        "{count} trajectories of {parts} primitives (minjerk-51, noise {noise}), {samples} samples"
    );
    let per = |n: usize| n as f64 / count.max(1) as f64;
    println!("| reading | exact recovery | segments per trajectory (truth {parts}) | time |");
    println!("|---|---|---|---|");
    println!(
        "| offline refined | {:.1} % | {:.2} | {:.1} ms |",
        share(offline_exact),
        per(offline_segments),
        1e3 * offline_s
    );
    println!(
        "| stream, chunks of 1-64 | {:.1} % | {:.2} | {:.1} ms ({:.2} x) |",
        share(stream_exact),
        per(stream_segments),
        1e3 * stream_s,
        stream_s / offline_s
    );
    println!(
        "segments other than the last two written before the input ended: {:.1} % ({early} of {countable}); median latency {} samples, median segment length {} samples",
        100.0 * early as f64 / countable.max(1) as f64,
        median(&mut latency),
        median(&mut lengths)
    );
    Ok(())
}
