//! How the rest test's variance bound trades rests found against rests imagined.
//!
//! A rest is a stretch of samples inside a box of side 8 sigma whose variance about their mean
//! is at most `v` sigma^2 per coordinate ([`RestRule::variance`]). For each `v` given, this
//! example counts
//! - false rests on the paper's synthetic test with +-1 % noise (seeds 1 and 2, 100 trajectories
//!   each): minimum-jerk primitives slow to a stop at every join, which heavy noise can make look
//!   still, but there is no rest to find;
//! - on 200 simulated robot logs (3D, 200, 500 or 1000 Hz, Gaussian noise of 0.1 % to 1 % of the
//!   moves' size, four minimum-jerk moves of 0.5 to 1.5 s with rests of 0.3 to 1 s between them):
//!   rests found (a found rest covers more than half of a true one), missed, and spurious (a
//!   found rest that meets no true one).
//!
//! ```text
//! cargo run --release -p decomp-eval --example rest_detection -- 1.3,1.5,2
//! ```

use decomp_core::{RestRule, Trajectory};
use decomp_eval::{SyntheticSpec, synthetic_case};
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

/// A simulated robot log and its rests' true times.
fn robot_log(rng: &mut ChaCha8Rng) -> Result<(Trajectory, Vec<(f64, f64)>), decomp_core::Error> {
    let hz = [200.0, 500.0, 1000.0][rng.random_range(0..3usize)];
    let sigma = rng.random_range(0.001..0.01);
    let (mut t, mut pose) = (0.0, [0.0f64; 3]);
    let (mut points, mut times, mut rests) = (Vec::new(), Vec::new(), Vec::new());
    for m in 0..4 {
        let duration = rng.random_range(0.5..1.5);
        let target = pose.map(|p| p + rng.random_range(-1.0..1.0));
        let t0 = t;
        while t < t0 + duration {
            let u = min_jerk((t - t0) / duration);
            let p: [f64; 3] =
                std::array::from_fn(|c| pose[c] + (target[c] - pose[c]) * u + sigma * normal(rng));
            points.push(p);
            times.push(t);
            t += 1.0 / hz;
        }
        pose = target;
        if m < 3 {
            let (t0, length) = (t, rng.random_range(0.3..1.0));
            rests.push((t0, t0 + length));
            while t < t0 + length {
                let p: [f64; 3] = std::array::from_fn(|c| pose[c] + sigma * normal(rng));
                points.push(p);
                times.push(t);
                t += 1.0 / hz;
            }
        }
    }
    Ok((Trajectory::from_xyz(&points)?.with_times(times)?, rests))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arg = std::env::args().nth(1).unwrap_or_else(|| "1.5".into());
    let bounds: Vec<f64> = arg.split(',').map(str::parse).collect::<Result<_, _>>()?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let noisy = SyntheticSpec {
        noise: 0.01,
        ..Default::default()
    };
    println!(
        "| variance bound | false rests, noisy synthetic (200) | robot logs: found | missed | spurious |"
    );
    println!("|---|---|---|---|---|");
    for &variance in &bounds {
        let rule = RestRule {
            variance,
            ..RestRule::default()
        };
        rule.validate()?;
        let mut false_rests = 0;
        for seed in [1u64, 2] {
            for i in 0..100 {
                let t = synthetic_case(&set, &noisy, seed, i)?.trajectory;
                false_rests += t.rests(&rule, t.noise_sigma()).len();
            }
        }
        let (mut found, mut missed, mut spurious) = (0, 0, 0);
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for _ in 0..200 {
            let (t, truth) = robot_log(&mut rng)?;
            let times = t.times().ok_or("the log has times")?;
            let read: Vec<(f64, f64)> = t
                .rests(&rule, t.noise_sigma())
                .iter()
                .map(|r| (times[r.start], times[r.end]))
                .collect();
            let overlap = |(a, b): (f64, f64), (x, y): (f64, f64)| (b.min(y) - a.max(x)).max(0.0);
            for &r in &truth {
                if read.iter().any(|&f| overlap(r, f) > 0.5 * (r.1 - r.0)) {
                    found += 1;
                } else {
                    missed += 1;
                }
            }
            spurious += read
                .iter()
                .filter(|&&f| truth.iter().all(|&r| overlap(r, f) == 0.0))
                .count();
        }
        println!("| {variance} | {false_rests} | {found} | {missed} | {spurious} |");
    }
    Ok(())
}
