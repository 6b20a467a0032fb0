//! Least-squares anchors in 3D, measured: the paper's synthetic test turned into a tilted plane
//! in space, with +-1 % noise on every coordinate. Prints how often the reproduction is closer
//! to the clean curve than the noisy input, with anchors on the samples and by least squares,
//! and how often the segment count stays within 1 of the clean reading.
//!
//! ```text
//! cargo run --release -p decomp-eval --example anchors_3d -- 50
//! ```

use decomp_core::{Anchors, Decomposer, Mat3, Trajectory, Vec3};
use decomp_eval::{SyntheticSpec, rmse_between, synthetic_case};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let count: u64 = std::env::args().nth(1).map_or(Ok(50), |s| s.parse())?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let tilt: Mat3 = nalgebra::Rotation3::from_euler_angles(0.4, -0.7, 1.1).into_inner();
    // A fixed uniform sequence in [-1, 1], so that every run draws the same noise.
    let mut state = 12345u64;
    let mut uniform = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let least_squares = Decomposer::new(&set)?.anchors(Anchors::LeastSquares);
    let on_samples = Decomposer::new(&set)?.anchors(Anchors::Samples);
    let (mut near, mut closer_lsq, mut closer_samples) = (0, 0, 0);
    for i in 0..count {
        let case = synthetic_case(&set, &SyntheticSpec::default(), 1, i)?;
        let b = case.trajectory.bounding_box();
        let side = (b.max - b.min).max();
        let clean: Vec<Vec3> = case
            .trajectory
            .points()
            .iter()
            .map(|p| tilt * Vec3::new(p.x, p.y, 0.0))
            .collect();
        let noisy: Vec<Vec3> = clean
            .iter()
            .map(|p| p + Vec3::new(uniform(), uniform(), uniform()) * 0.01 * side)
            .collect();
        let (clean, noisy) = (Trajectory::new(3, clean)?, Trajectory::new(3, noisy)?);
        let reference = least_squares.decompose(&clean)?.segments.len();
        let l = least_squares.decompose(&noisy)?;
        let s = on_samples.decompose(&noisy)?;
        let input = rmse_between(noisy.points(), clean.points());
        near += usize::from(l.segments.len().abs_diff(reference) <= 1);
        closer_lsq += usize::from(rmse_between(&l.reproduction, clean.points()) < input);
        closer_samples += usize::from(rmse_between(&s.reproduction, clean.points()) < input);
    }
    println!(
        "{count} tilted noisy trajectories: closer to clean with least-squares anchors {closer_lsq}, \
         with anchors on the samples {closer_samples}; segments within 1 of clean {near}"
    );
    Ok(())
}
