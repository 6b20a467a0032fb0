//! Quality measures of one decomposition against its truth.

use decomp_core::{Decomposition, Trajectory};

/// Whether `result` recovers the generating decomposition `truth` (decomposition points, 0 and
/// n - 1 included): the same number of segments, every decomposition point within 1 % of the
/// sample count of the true one, and a maximum error under 10 % of the brush.
pub fn exact_recovery(result: &Decomposition, truth: &[usize]) -> bool {
    let found = result.decomposition_points();
    if found.len() != truth.len() {
        return false;
    }
    let tol = 0.01 * result.samples() as f64;
    found
        .iter()
        .zip(truth)
        .all(|(&a, &b)| (a as f64 - b as f64).abs() <= tol)
        && result.max_error < 0.1 * result.brush
}

/// Root mean squared Euclidean distance between two trajectories sample by sample.
pub fn rmse_between(a: &[decomp_core::Vec3], b: &[decomp_core::Vec3]) -> f64 {
    let n = a.len().min(b.len()).max(1);
    let s: f64 = a.iter().zip(b).map(|(p, q)| (p - q).norm_squared()).sum();
    (s / n as f64).sqrt()
}

/// RMSE of the reproduction relative to the bounding box's longest side.
pub fn relative_rmse(result: &Decomposition, trajectory: &Trajectory) -> f64 {
    let d = trajectory.dim();
    let side = trajectory.bounding_box().longest_side(d);
    if side > 0.0 { result.rmse / side } else { 0.0 }
}
