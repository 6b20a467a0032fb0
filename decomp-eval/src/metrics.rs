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
    let side = trajectory.sides().into_iter().fold(0.0, f64::max);
    if side > 0.0 { result.rmse / side } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{SyntheticSpec, synthetic_case};
    use decomp_core::{Decomposer, StopRule, Strategy};

    #[test]
    fn exact_recovery_needs_count_places_and_error() {
        let set = primitives_minjerk::builtin("minjerk-51").unwrap();
        let c = synthetic_case(&set, &SyntheticSpec::default(), 4, 0).unwrap();
        let r = Decomposer::new(&set)
            .unwrap()
            .strategy(Strategy::Optimal)
            .stop_rule(StopRule::Band)
            .decompose(&c.trajectory)
            .unwrap();
        assert!(
            exact_recovery(&r, &c.breakpoints),
            "{:?} vs {:?}",
            r.decomposition_points(),
            c.breakpoints
        );
        // One breakpoint moved by more than 1 % of the samples is not a recovery.
        let n = c.trajectory.len();
        let mut moved = c.breakpoints.clone();
        moved[1] += n / 50 + 1;
        assert!(!exact_recovery(&r, &moved));
        // Nor is a different number of segments.
        assert!(!exact_recovery(&r, &c.breakpoints[..2]));
    }

    #[test]
    fn rmse_between_is_zero_for_equal_curves() {
        let p = vec![decomp_core::Vec3::new(1.0, 2.0, 0.0); 3];
        assert_eq!(rmse_between(&p, &p), 0.0);
        let q: Vec<_> = p
            .iter()
            .map(|v| v + decomp_core::Vec3::new(3.0, 4.0, 0.0))
            .collect();
        assert!((rmse_between(&p, &q) - 5.0).abs() < 1e-12);
    }
}
