//! A robot log read back with DMPs learned from its own reaches.
//!
//! Each simulated log (3D, 200, 500 or 1000 Hz, Gaussian noise of 0.1 % to 1 % of the reaches'
//! size) holds three to five reaches of 0.8 to 1.5 s, each a minimum-jerk movement bent sideways
//! by a hump, a wave or a bump of 10 to 30 % of its length, with still poses of 0.5 to 1 s before,
//! between and after them. One DMP is learned from each reach as the log holds it (cut at its true
//! first and last sample), and the log is read with that set (`refined`, the default options).
//! The log reads back as its reaches when every movement is one primitive, the reach's own DMP,
//! in order, with a rest between each two. Also: the median distance of the movements' ends from
//! the reaches' true ends, in milliseconds, the movements minjerk-51 reads, and the time of a
//! log's reading with the DMPs.
//!
//! ```text
//! cargo run --release -p decomp-eval --example reach_log -- 100
//! ```

use decomp_core::{Decomposer, Trajectory};
use primitives_dmp::{DmpConfig, DmpSet, Learner, Method};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn min_jerk(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)
}

/// A standard normal number (Box-Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random_range(0.0..1.0);
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// A log and its reaches' true first and last samples.
struct Log {
    trajectory: Trajectory,
    reaches: Vec<(usize, usize)>,
}

fn log(rng: &mut ChaCha8Rng) -> Result<Log, decomp_core::Error> {
    let hz = [200.0, 500.0, 1000.0][rng.random_range(0..3usize)];
    let sigma = rng.random_range(0.001..0.01) * 0.5;
    let count = rng.random_range(3..=5usize);
    let (mut points, mut reaches) = (Vec::new(), Vec::new());
    let mut pose = [0.0f64; 3];
    let still = |pose: [f64; 3], points: &mut Vec<[f64; 3]>, rng: &mut ChaCha8Rng| {
        let n = (rng.random_range(0.5..1.0) * hz) as usize;
        for _ in 0..n {
            points.push(std::array::from_fn(|c| pose[c] + sigma * normal(rng)));
        }
    };
    still(pose, &mut points, rng);
    for _ in 0..count {
        let target: [f64; 3] = std::array::from_fn(|c| pose[c] + rng.random_range(-0.5..0.5));
        let chord: [f64; 3] = std::array::from_fn(|c| target[c] - pose[c]);
        // A sideways direction: the chord crossed with a random axis, normalised.
        let axis: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let side = [
            chord[1] * axis[2] - chord[2] * axis[1],
            chord[2] * axis[0] - chord[0] * axis[2],
            chord[0] * axis[1] - chord[1] * axis[0],
        ];
        let norm = side.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-9);
        let length = chord.iter().map(|v| v * v).sum::<f64>().sqrt();
        let amplitude = rng.random_range(0.1..0.3) * length;
        let kind = rng.random_range(0..3usize);
        let bend = move |s: f64| match kind {
            0 => (std::f64::consts::PI * s).sin(),
            1 => (std::f64::consts::TAU * s).sin(),
            _ => (std::f64::consts::PI * s).sin().powi(2),
        };
        let n = (rng.random_range(0.8..1.5) * hz) as usize;
        let first = points.len();
        for k in 0..=n {
            let s = min_jerk(k as f64 / n as f64);
            points.push(std::array::from_fn(|c| {
                pose[c] + chord[c] * s + amplitude * bend(s) * side[c] / norm + sigma * normal(rng)
            }));
        }
        reaches.push((first, points.len() - 1));
        pose = target;
        still(pose, &mut points, rng);
    }
    let times: Vec<f64> = (0..points.len()).map(|k| k as f64 / hz).collect();
    Ok(Log {
        trajectory: Trajectory::from_xyz(&points)?.with_times(times)?,
        reaches,
    })
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let count: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(100);
    let mut rng = ChaCha8Rng::seed_from_u64(29);
    let learner = Learner::new(DmpConfig::default(), Method::Positions)?;
    let minjerk = primitives_minjerk::builtin("minjerk-51")?;
    let minjerk = Decomposer::new(&minjerk)?;
    let (mut read_back, mut reaches_total) = (0, 0);
    let mut reading = 0.0;
    let (mut movements_dmp, mut movements_minjerk) = (0, 0);
    let mut offsets = Vec::new();
    for _ in 0..count {
        let log = log(&mut rng)?;
        let demos: Vec<(String, Trajectory)> = log
            .reaches
            .iter()
            .enumerate()
            .map(|(i, &(a, b))| Ok((format!("reach{}", i + 1), log.trajectory.part(a..b + 1)?)))
            .collect::<Result<_, decomp_core::Error>>()?;
        let (set, _) = DmpSet::from_demonstrations("reaches", 0.025, &demos, &learner)?;
        let d = Decomposer::new(&set)?;
        let clock = std::time::Instant::now();
        let r = d.decompose(&log.trajectory)?;
        reading += clock.elapsed().as_secs_f64();
        let moves: Vec<_> = r.segments.iter().filter(|s| s.is_movement()).collect();
        movements_dmp += moves.len();
        movements_minjerk += minjerk
            .decompose(&log.trajectory)?
            .segments
            .iter()
            .filter(|s| s.is_movement())
            .count();
        reaches_total += log.reaches.len();
        let names: Vec<&str> = moves.iter().map(|s| s.name()).collect();
        let alternating = r
            .segments
            .windows(2)
            .all(|w| !(w[0].is_movement() && w[1].is_movement()));
        if moves.len() == log.reaches.len()
            && alternating
            && names.iter().zip(&demos).all(|(n, (d, _))| *n == d.as_str())
        {
            read_back += 1;
            let dt = 1000.0 * log.trajectory.time(1);
            for (m, &(a, b)) in moves.iter().zip(&log.reaches) {
                offsets.push((m.start as f64 - a as f64).abs() * dt);
                offsets.push((m.end as f64 - b as f64).abs() * dt);
            }
        }
    }
    println!(
        "| logs | reaches | read back as their reaches | movements (DMPs) | movements (minjerk-51) | median end offset, read-back logs | ms / log (DMPs) |"
    );
    println!("|---|---|---|---|---|---|---|");
    println!(
        "| {count} | {reaches_total} | {read_back} ({:.0} %) | {movements_dmp} | {movements_minjerk} | {:.1} ms | {:.1} |",
        100.0 * read_back as f64 / count as f64,
        median(offsets),
        1000.0 * reading / count as f64
    );
    Ok(())
}
