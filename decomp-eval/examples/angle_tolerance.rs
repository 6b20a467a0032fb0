//! Which angular tolerance reads pose logs right: synthetic pose logs whose position is one
//! straight minimum-jerk reach while the wrist turns about K = 1, 2 or 3 axes in turn (each
//! turn 30 to 90 degrees about a random axis, with minimum-jerk timing of its own, so the wrist
//! slows down where it changes axis), with orientation noise of several sizes. Each log is
//! read with minjerk-51 and the default (refined) strategy at each tolerance. Prints, per noise
//! level and tolerance, the share of logs read as exactly K movements split within 5 samples of
//! the true changes, and the mean number of movements over K.
//!
//! ```text
//! cargo run --release -p decomp-eval --example angle_tolerance -- [LOGS_PER_K]
//! ```

use std::f64::consts::PI;

use decomp_core::{Decomposer, Options, Orientations, Trajectory, Vec3};
use nalgebra::UnitQuaternion;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The minimum-jerk time law.
fn min_jerk(s: f64) -> f64 {
    s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
}

/// A standard normal deviate (Box-Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = rng.random_range(1e-12..1.0);
    let v: f64 = rng.random_range(0.0..1.0);
    (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
}

/// One log: the trajectory (noise-free, noise added later) and the true change samples.
struct Log {
    points: Vec<[f64; 3]>,
    orientations: Vec<UnitQuaternion<f64>>,
    changes: Vec<usize>,
}

fn log(rng: &mut ChaCha8Rng, turns: usize) -> Log {
    let n = 300;
    let direction = Vec3::new(normal(rng), normal(rng), normal(rng)).normalize();
    let length: f64 = rng.random_range(0.3..0.5);
    let points = (0..n)
        .map(|k| {
            let p = direction * (length * min_jerk(k as f64 / (n - 1) as f64));
            [p.x, p.y, p.z + 0.3]
        })
        .collect();
    // Change samples: evenly spread with a random jitter, every turn at least 60 samples.
    let mut bounds = vec![0];
    for i in 1..turns {
        let at = i * (n - 1) / turns;
        bounds.push((at as i64 + rng.random_range(-20..=20)) as usize);
    }
    bounds.push(n - 1);
    let mut q = UnitQuaternion::from_scaled_axis(Vec3::new(normal(rng), normal(rng), normal(rng)));
    let mut orientations = vec![q];
    for w in bounds.windows(2) {
        let axis = Vec3::new(normal(rng), normal(rng), normal(rng)).normalize();
        let angle = rng.random_range(30.0f64..90.0).to_radians();
        let start = q;
        for k in w[0] + 1..=w[1] {
            let s = (k - w[0]) as f64 / (w[1] - w[0]) as f64;
            q = UnitQuaternion::from_scaled_axis(axis * (angle * min_jerk(s))) * start;
            orientations.push(q);
        }
    }
    Log {
        points,
        orientations,
        changes: bounds[1..turns].to_vec(),
    }
}

/// The largest angle between two turns in a row - `angle` about x, then `angle` about z, each at
/// constant rate over 100 samples - and the geodesic from the first orientation to the last at
/// uniform timing: what a change of axis leaves for the stop test to see.
fn change_of_axis(angle: f64) -> f64 {
    let first = UnitQuaternion::from_scaled_axis(Vec3::x() * angle);
    let q = |k: usize| {
        if k <= 100 {
            UnitQuaternion::from_scaled_axis(Vec3::x() * (angle * k as f64 / 100.0))
        } else {
            UnitQuaternion::from_scaled_axis(Vec3::z() * (angle * (k - 100) as f64 / 100.0)) * first
        }
    };
    let (start, end) = (q(0), q(200));
    (0..=200)
        .map(|k| start.slerp(&end, k as f64 / 200.0).angle_to(&q(k)))
        .fold(0.0, f64::max)
        .to_degrees()
}

/// The largest angle between a turn of `angle` about one axis with minimum-jerk timing and the
/// geodesic at uniform timing.
fn min_jerk_lag(angle: f64) -> f64 {
    (0..=1000)
        .map(|k| {
            let s = k as f64 / 1000.0;
            angle * (s - min_jerk(s)).abs()
        })
        .fold(0.0, f64::max)
        .to_degrees()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    for angle in [20.0f64, 30.0, 45.0, 60.0] {
        println!(
            "two {angle}-degree turns about x then z at constant rate leave the geodesic by {:.1} degrees",
            change_of_axis(angle.to_radians())
        );
    }
    println!(
        "a 90-degree turn with minimum-jerk timing leaves the geodesic at uniform timing by {:.1} degrees\n",
        min_jerk_lag(90f64.to_radians())
    );
    let per: usize = std::env::args().nth(1).map_or(Ok(30), |a| a.parse())?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let decomposer = Decomposer::new(&set)?;
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let logs: Vec<(usize, Log)> = (1..=3)
        .flat_map(|k| (0..per).map(move |_| k))
        .map(|k| (k, log(&mut rng, k)))
        .collect();
    let tolerances = [2.0, 5.0, 10.0, 15.0, 20.0, 30.0];
    let noises: [f64; 5] = [0.0, 0.2, 0.5, 1.0, 2.0];
    println!(
        "{} logs ({per} each with 1, 2 and 3 turns), 300 samples, minjerk-51, refined\n",
        logs.len()
    );
    print!("| orientation noise (deg, per axis) |");
    for t in tolerances {
        print!(" {t} deg |");
    }
    println!("\n|---|{}", "---|".repeat(tolerances.len()));
    for noise in noises {
        let mut noisy = ChaCha8Rng::seed_from_u64(7);
        let trajectories: Vec<(usize, Vec<usize>, Trajectory)> = logs
            .iter()
            .map(|(k, l)| {
                let rows: Vec<[f64; 4]> = l
                    .orientations
                    .iter()
                    .map(|q| {
                        let e =
                            Vec3::new(normal(&mut noisy), normal(&mut noisy), normal(&mut noisy))
                                * noise.to_radians();
                        let r = UnitQuaternion::from_scaled_axis(e) * q;
                        [r.i, r.j, r.k, r.w]
                    })
                    .collect();
                let t = Trajectory::from_xyz(&l.points)
                    .and_then(|t| t.with_orientations(Orientations::new(&rows)?))
                    .expect("a valid pose");
                (*k, l.changes.clone(), t)
            })
            .collect();
        print!("| {noise} |");
        for tolerance in tolerances {
            let options = Options::default().angle_tolerance(f64::to_radians(tolerance));
            let (mut right, mut ratio) = (0, 0.0);
            for (k, changes, t) in &trajectories {
                let r = decomposer.decompose_with(t, &options)?;
                let points = r.decomposition_points();
                let inner = &points[1..points.len() - 1];
                ratio += r.fitted_segments() as f64 / *k as f64;
                if inner.len() == changes.len()
                    && inner.iter().zip(changes).all(|(a, b)| a.abs_diff(*b) <= 5)
                {
                    right += 1;
                }
            }
            let m = trajectories.len() as f64;
            print!(" {:.0} % ({:.2}) |", 100.0 * right as f64 / m, ratio / m);
        }
        println!();
    }
    Ok(())
}
