//! Cartesian (pose) DMPs on pose demonstrations: each demonstration learned from itself and
//! rolled out as a dynamical system over its own duration and rate, from its own start to its
//! own goal; the errors at its samples. Prints one markdown row per folder and basis count:
//! learned, refused, position max error (median and 90th percentile, % of the chord), angular
//! max error (median and 90th percentile, degrees), mean learn and rollout times.
//! `bench/python/cartesian_dmp.py` measures movement_primitives' `CartesianDMP` on the same
//! files the same way (docs/quality.md, "Orientation DMPs").
//!
//! ```text
//! cargo run --release -p decomp-eval --example pose_dmp -- write DIR [UCI_DIR]
//!     writes DIR/lean (the UCI characters, data/uci_chartraj by default, held by a
//!     tool that leans into the motion) and DIR/turns (100 synthetic wrist turns, seeded)
//! cargo run --release -p decomp-eval --example pose_dmp -- [--basis 10,30] [--method M] DIR...
//! ```

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use decomp_core::{Trajectory, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};
use primitives_dmp::{DmpConfig, Learner, Method};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

type Pose = (f64, Vec3, UnitQuaternion<f64>);

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

/// Writes a pose demonstration as `t,x,y,z,qx,qy,qz,qw`.
fn write_pose_csv(path: &Path, poses: &[Pose]) -> std::io::Result<()> {
    let mut text = String::from("t,x,y,z,qx,qy,qz,qw\n");
    for (t, p, q) in poses {
        let _ = writeln!(
            text,
            "{t:.4},{:.9},{:.9},{:.9},{:.12},{:.12},{:.12},{:.12}",
            p.x, p.y, p.z, q.i, q.j, q.k, q.w
        );
    }
    std::fs::write(path, text)
}

/// The minimum-jerk time law and its derivative.
fn min_jerk(s: f64) -> (f64, f64) {
    (
        s * s * s * (10.0 - 15.0 * s + 6.0 * s * s),
        30.0 * s * s * (1.0 - s) * (1.0 - s),
    )
}

/// The UCI characters (x, y at 200 Hz; repeated samples at the ends dropped) held by a tool
/// pointing down that leans into the motion: about the horizontal axis across the velocity, by
/// 0.5 rad times the speed over the character's top speed.
fn lean(uci: &Path, out: &Path) -> Result<usize, Box<dyn std::error::Error>> {
    std::fs::create_dir_all(out)?;
    let mut files: Vec<PathBuf> = std::fs::read_dir(uci)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.extension().is_some_and(|e| e == "csv")
                && !p
                    .file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with('_'))
        })
        .collect();
    files.sort();
    let down = UnitQuaternion::from_scaled_axis(Vec3::new(PI, 0.0, 0.0));
    for f in &files {
        let t = decomp_io::read_trajectory(&std::fs::read_to_string(f)?)?;
        let mut p: Vec<Vec3> = t.points().to_vec();
        while p.len() > 2 && p[0] == p[1] {
            p.remove(0);
        }
        while p.len() > 2 && p[p.len() - 1] == p[p.len() - 2] {
            p.pop();
        }
        let n = p.len();
        let dt = 0.005;
        let v: Vec<Vec3> = (0..n)
            .map(|k| (p[(k + 1).min(n - 1)] - p[k.saturating_sub(1)]) / dt)
            .collect();
        let top = v.iter().map(|v| v.norm()).fold(0.0, f64::max).max(1e-12);
        let poses: Vec<Pose> = (0..n)
            .map(|k| {
                let speed = v[k].norm();
                let axis = Vec3::z().cross(&v[k]) / speed.max(1e-12);
                let q = UnitQuaternion::from_scaled_axis(axis * (0.5 * speed / top)) * down;
                (k as f64 * dt, p[k], q)
            })
            .collect();
        write_pose_csv(&out.join(f.file_name().unwrap()), &poses)?;
    }
    Ok(files.len())
}

/// 100 synthetic wrist turns at 100 Hz, 2 to 6 s: the position moves from a random start to a
/// random goal with two random bends, the orientation integrates a random smooth body angular
/// velocity that is zero at both ends (the total turned 0.5 to 3 rad), from a random start.
fn turns(out: &Path) -> Result<usize, Box<dyn std::error::Error>> {
    std::fs::create_dir_all(out)?;
    let mut rng = ChaCha8Rng::seed_from_u64(26);
    let vector = |r: &mut ChaCha8Rng, scale: f64| {
        Vec3::new(
            r.random_range(-1.0..1.0),
            r.random_range(-1.0..1.0),
            r.random_range(-1.0..1.0),
        ) * scale
    };
    let count = 100;
    for i in 0..count {
        let duration: f64 = rng.random_range(2.0..6.0);
        let n = (duration * 100.0).round() as usize + 1;
        let (a, b) = (vector(&mut rng, 0.3), vector(&mut rng, 0.3));
        let (bend1, bend2) = (vector(&mut rng, 0.1), vector(&mut rng, 0.05));
        let (w0, w1, w2) = (
            vector(&mut rng, 1.0),
            vector(&mut rng, 1.0),
            vector(&mut rng, 1.0),
        );
        let total: f64 = rng.random_range(0.5..3.0);
        let q0 = UnitQuaternion::from_scaled_axis(vector(&mut rng, PI / 1.8));
        // Body angular velocity (per unit of normalised time) before scaling to the total.
        let omega = |s: f64| min_jerk(s).1 * (w0 + w1 * (PI * s).sin() + w2 * (2.0 * PI * s).cos());
        let sub = 20;
        let h = 1.0 / ((n - 1) * sub) as f64;
        let turned: f64 = (0..(n - 1) * sub)
            .map(|k| omega((k as f64 + 0.5) * h).norm() * h)
            .sum();
        let scale = total / turned;
        let mut q = q0;
        let mut poses = Vec::with_capacity(n);
        for k in 0..n {
            let s = k as f64 / (n - 1) as f64;
            let m = min_jerk(s).0;
            let p = a + (b - a) * m + bend1 * (PI * m).sin() + bend2 * (2.0 * PI * m).sin();
            poses.push((k as f64 * 0.01, p, q));
            for j in 0..sub {
                let u = (k * sub + j) as f64 * h + h / 2.0;
                q *= UnitQuaternion::from_scaled_axis(omega(u) * (scale * h));
            }
        }
        write_pose_csv(&out.join(format!("turn-{i:03}.csv")), &poses)?;
    }
    Ok(count)
}

fn unit(q: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]))
}

/// Position max error (% of the chord) and angular max error (degrees) of the rollouts of the
/// DMP learned from `demo`, and the learn and rollout times (s).
fn measure(
    learner: &Learner,
    demo: &Trajectory,
) -> Result<(f64, f64, f64, f64), primitives_dmp::Error> {
    let n = demo.len();
    let clock = Instant::now();
    let learned = learner.learn(demo)?;
    let learn_time = clock.elapsed().as_secs_f64();
    let tau = demo.time(n - 1) - demo.time(0);
    let dt = tau / (n - 1) as f64;
    let o = demo.orientations().expect("a pose demonstration");
    let channel = learned.dmp.orientation().expect("learned from a pose");
    let clock = Instant::now();
    let positions = learned.dmp.rollout(&learned.frame, tau, dt, tau)?;
    let turns = channel.rollout(o.get(0), o.get(n - 1), tau, dt, tau)?;
    let rollout_time = clock.elapsed().as_secs_f64();
    let chord = (demo.point(n - 1) - demo.point(0)).norm();
    let position = (0..n)
        .map(|k| (positions.positions[k] - demo.point(k)).norm())
        .fold(0.0, f64::max);
    let angle = (0..n)
        .map(|k| unit(turns.orientations[k]).angle_to(&unit(o.get(k))))
        .fold(0.0, f64::max);
    Ok((
        100.0 * position / chord,
        angle.to_degrees(),
        learn_time,
        rollout_time,
    ))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("write") {
        let dir = PathBuf::from(args.get(1).ok_or("write needs a folder")?);
        let uci = args
            .get(2)
            .map_or_else(|| PathBuf::from("data/uci_chartraj"), PathBuf::from);
        let leaned = lean(&uci, &dir.join("lean"))?;
        let turned = turns(&dir.join("turns"))?;
        println!(
            "wrote {leaned} files to lean/ and {turned} to turns/ in {}",
            dir.display()
        );
        return Ok(());
    }
    let mut bases = vec![10, 30];
    let mut method = Method::Positions;
    let mut dirs = vec![];
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        if a == "--basis" {
            bases = it
                .next()
                .ok_or("--basis needs a list")?
                .split(',')
                .map(str::parse)
                .collect::<Result<_, _>>()?;
        } else if a == "--method" {
            method = it.next().ok_or("--method needs a name")?.parse()?;
        } else {
            dirs.push(a);
        }
    }
    println!(
        "| data | basis | learned | refused | position max error, median / 90th pct | angular max error, median / 90th pct | learn | rollout |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for dir in &dirs {
        let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "csv"))
            .collect();
        files.sort();
        let demos = files
            .iter()
            .map(|f| Ok(decomp_io::read_trajectory(&std::fs::read_to_string(f)?)?))
            .collect::<Result<Vec<_>, Box<dyn std::error::Error>>>()?;
        for &basis in &bases {
            let learner = Learner::new(DmpConfig::with_basis(basis), method)?;
            let (mut position, mut angle) = (vec![], vec![]);
            let (mut learn, mut rollout, mut refused) = (0.0, 0.0, 0);
            for (f, d) in files.iter().zip(&demos) {
                match measure(&learner, d) {
                    Ok((p, a, l, r)) => {
                        position.push(p);
                        angle.push(a);
                        learn += l;
                        rollout += r;
                    }
                    Err(e) => {
                        eprintln!("{}: {e}", f.display());
                        refused += 1;
                    }
                }
            }
            if position.is_empty() {
                continue;
            }
            position.sort_by(f64::total_cmp);
            angle.sort_by(f64::total_cmp);
            let m = position.len() as f64;
            println!(
                "| {} | {basis} | {} | {refused} | {:.3} / {:.3} % | {:.3} / {:.3} deg | {:.2} ms | {:.2} ms |",
                Path::new(dir)
                    .file_name()
                    .unwrap_or_default()
                    .to_string_lossy(),
                position.len(),
                percentile(&position, 0.5),
                percentile(&position, 0.9),
                percentile(&angle, 0.5),
                percentile(&angle, 0.9),
                1e3 * learn / m,
                1e3 * rollout / m,
            );
        }
    }
    Ok(())
}
