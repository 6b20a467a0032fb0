//! The synthetic test in D dimensions (issue 26): three planar minimum-jerk-51 primitives, each
//! laid in R^D by a random similarity, read by every strategy; how often the decomposition
//! is recovered exactly (`decomp_eval::exact_recovery`).
//!
//! `cargo run --release -p decomp-eval --example joint_space -- 7 100`

use decomp_core::{Decomposer, Options, Strategy};
use decomp_eval::{SyntheticSpec, exact_recovery, synthetic_case};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dim: usize = args.next().map_or(Ok(7), |a| a.parse())?;
    let count: u64 = args.next().map_or(Ok(100), |a| a.parse())?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let decomposer = Decomposer::new(&set)?;
    let spec = SyntheticSpec {
        dim,
        ..SyntheticSpec::default()
    };
    println!("dim {dim}, {count} cases, seed 1");
    for strategy in [Strategy::Paper, Strategy::Refined, Strategy::Optimal] {
        let (mut exact, mut segments, mut worst) = (0, 0, 0.0f64);
        let start = std::time::Instant::now();
        for i in 0..count {
            let case = synthetic_case(&set, &spec, 1, i)?;
            let options = Options::default().strategy(strategy);
            let r = decomposer.decompose_with(&case.trajectory, &options)?;
            exact += usize::from(exact_recovery(&r, &case.breakpoints));
            segments += r.fitted_segments();
            worst = worst.max(r.max_error);
        }
        println!(
            "{:>8}: exact {exact}/{count}, {:.2} segments per case, largest error {worst:.2e}, {:.1} ms per case",
            strategy.to_string(),
            segments as f64 / count as f64,
            start.elapsed().as_secs_f64() * 1e3 / count as f64
        );
    }
    Ok(())
}
