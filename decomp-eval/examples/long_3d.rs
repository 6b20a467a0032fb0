//! A long 3D demonstration decomposed by every strategy: the cost of the stop test on long
//! segments (the crossing test of the paper's loop judges every sample outside the band).
//!
//! ```text
//! cargo run --release -p decomp-eval --example long_3d -- [SAMPLES] [--csv PATH]
//!   SAMPLES      samples of the curve (default 8000)
//!   --csv PATH   also write the trajectory (x,y,z), to decompose it with `decomp`
//! ```
//!
//! The curve: x = t + 0.1 sin 13t, y = 0.3 sin 5t, z = 0.2 cos 7t for t in [0, 1], with Gaussian
//! noise of sigma 0.002 on y and z (ChaCha8, seed 1). Prints, per strategy and its default stop
//! test, the segments and the best of three wall-clock times.

use std::time::Instant;

use decomp_core::{Decomposer, Strategy, Trajectory};
use rand::{RngExt, SeedableRng};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut samples = 8000usize;
    let mut csv = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--csv" => csv = Some(it.next().ok_or("--csv needs a path")?.clone()),
            n => samples = n.parse().map_err(|_| format!("not a sample count: {n}"))?,
        }
    }
    if samples < 2 {
        return Err("needs at least 2 samples".into());
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    // A Gaussian from twelve uniforms (Irwin-Hall), sigma 1.
    let mut gauss = move || (0..12).map(|_| rng.random_range(0.0..1.0)).sum::<f64>() - 6.0;
    let points: Vec<[f64; 3]> = (0..samples)
        .map(|k| {
            let t = k as f64 / (samples - 1) as f64;
            [
                t + 0.1 * (13.0 * t).sin(),
                0.3 * (5.0 * t).sin() + 0.002 * gauss(),
                0.2 * (7.0 * t).cos() + 0.002 * gauss(),
            ]
        })
        .collect();
    if let Some(path) = csv {
        let mut text = String::from("x,y,z\n");
        for p in &points {
            text.push_str(&format!("{},{},{}\n", p[0], p[1], p[2]));
        }
        std::fs::write(&path, text)?;
    }
    let traj = Trajectory::from_xyz(&points)?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    println!("| strategy | stop test | segments | seconds (best of 3) |");
    println!("|---|---|---|---|");
    for strategy in Strategy::ALL {
        let decomposer = Decomposer::new(&set)?.strategy(strategy);
        let mut best = f64::INFINITY;
        let mut result = None;
        for _ in 0..3 {
            let start = Instant::now();
            let r = decomposer.decompose(&traj)?;
            best = best.min(start.elapsed().as_secs_f64());
            result = Some(r);
        }
        let r = result.ok_or("no run")?;
        println!(
            "| {} | {} | {} | {best:.3} |",
            strategy.as_str(),
            r.stop_rule,
            r.segments.len()
        );
    }
    Ok(())
}
