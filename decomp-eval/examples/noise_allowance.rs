//! How the stop test's noise allowance and the anchor placement affect noisy decompositions.
//!
//! The built-in tolerance test accepts a segment when its largest aligned error is at most
//! 1.25 w + k sigma, with k = `NOISE_ALLOWANCE` (3). This example writes the same test as a
//! custom [`Acceptance`] with k as a parameter and reports, on the paper's synthetic test with
//! +-1 % noise, how often the segment count stays within 1 of the clean run and how often the
//! reproduction is closer to the clean curve than the noisy input, for both anchor placements.
//!
//! ```text
//! cargo run --release -p decomp-eval --example noise_allowance -- 0,2,3,4,5
//! ```

use decomp_core::{Acceptance, Anchors, Decomposer, SegmentEvidence, StopRule};
use decomp_eval::{Dataset, SyntheticSpec, rmse_between};

/// The tolerance test with noise allowance `k`: max aligned error <= 1.25 w + k sigma.
struct Tolerance {
    k: f64,
}

impl Acceptance for Tolerance {
    fn name(&self) -> &str {
        "within-k"
    }

    fn reach(&self) -> f64 {
        f64::INFINITY
    }

    fn focus_margin(&self) -> f64 {
        StopRule::DEFAULT_TOLERANCE
    }

    fn accepts(&self, e: &SegmentEvidence<'_>) -> bool {
        !e.out_of_focus && e.max_error() <= StopRule::DEFAULT_TOLERANCE * e.brush + self.k * e.noise
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ks: Vec<f64> = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "0,3".to_string())
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let noisy_spec = SyntheticSpec {
        noise: 0.01,
        ..Default::default()
    };
    println!("| seed | k | anchors | segments within 1 of clean | closer to clean |");
    println!("|---|---|---|---|---|");
    for seed in [1u64, 2] {
        let clean = Dataset::synthetic(&set, &SyntheticSpec::default(), 100, seed)?;
        let noisy = Dataset::synthetic(&set, &noisy_spec, 100, seed)?;
        let reference = Decomposer::new(&set)?;
        let clean_counts = clean
            .items
            .iter()
            .map(|it| Ok(reference.decompose(&it.trajectory)?.segments.len()))
            .collect::<Result<Vec<_>, decomp_core::Error>>()?;
        for &k in &ks {
            for anchors in [Anchors::Samples, Anchors::LeastSquares] {
                let d = Decomposer::new(&set)?
                    .anchors(anchors)
                    .with_acceptance(Tolerance { k });
                let (mut near, mut closer) = (0, 0);
                for (it, &count) in noisy.items.iter().zip(&clean_counts) {
                    let r = d.decompose(&it.trajectory)?;
                    near += usize::from(r.segments.len().abs_diff(count) <= 1);
                    let c = it
                        .clean
                        .as_ref()
                        .ok_or("noisy items carry the clean curve")?;
                    closer += usize::from(
                        rmse_between(&r.reproduction, c.points())
                            < rmse_between(it.trajectory.points(), c.points()),
                    );
                }
                let n = noisy.items.len();
                println!(
                    "| {seed} | {k} | {} | {} % | {} % |",
                    anchors.as_str(),
                    100 * near / n,
                    100 * closer / n
                );
            }
        }
    }
    Ok(())
}
