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
//! ```

use std::time::Instant;

use decomp_core::{Brush, Decomposer, Options, Sample, Stream};
use decomp_eval::{SyntheticSpec, exact_recovery, synthetic_case};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { 0.0 } else { v[v.len() / 2] }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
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
    let tables =
        Stream::new(Decomposer::new(&set)?.options(Options::default().brush(Brush::Width(1.0))))?
            .tables();
    let mut rng = ChaCha8Rng::seed_from_u64(27);
    let (mut offline_exact, mut stream_exact) = (0, 0);
    let (mut early, mut countable) = (0, 0);
    let (mut latency, mut lengths) = (Vec::new(), Vec::new());
    let (mut offline_s, mut stream_s) = (0.0, 0.0);
    let mut samples = 0;
    for index in 0..count {
        let case = synthetic_case(&set, &spec, 1, index)?;
        let t = &case.trajectory;
        let n = t.len();
        samples += n;
        let t0 = Instant::now();
        let offline = d.decompose(t)?;
        offline_s += t0.elapsed().as_secs_f64();
        offline_exact += usize::from(exact_recovery(&offline, &case.breakpoints));
        let options = Options::default().brush(Brush::Width(offline.brush));
        let t0 = Instant::now();
        let mut stream = Stream::with_tables(Decomposer::new(&set)?.options(options), &tables)?;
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
        if std::env::var("STREAM_DEBUG").is_ok() && !exact {
            eprintln!(
                "case {index}: truth {:?}\n  stream {:?} max/brush {:.3} rejected {}\n  offline {:?} ok {} max/brush {:.3}",
                case.breakpoints,
                points,
                summary.max_error / summary.brush,
                written.iter().filter(|s| !s.segment.accepted).count(),
                offline.decomposition_points(),
                exact_recovery(&offline, &case.breakpoints),
                offline.max_error / offline.brush
            );
        }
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
    println!("| reading | exact recovery | time |");
    println!("|---|---|---|");
    println!(
        "| offline refined | {:.1} % | {:.1} ms |",
        share(offline_exact),
        1e3 * offline_s
    );
    println!(
        "| stream, chunks of 1-64 | {:.1} % | {:.1} ms ({:.2} x) |",
        share(stream_exact),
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
