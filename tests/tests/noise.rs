//! Noisy demonstrations: the noise estimate, the stop test's allowance and least-squares anchors.

use decomp_core::{Anchors, Decomposer};
use decomp_eval::{SyntheticSpec, rmse_between, synthetic_case};
use decomp_tests::assert_well_formed;

fn noisy_spec() -> SyntheticSpec {
    SyntheticSpec {
        noise: 0.01,
        ..Default::default()
    }
}

#[test]
fn noise_estimate_is_near_the_generated_noise_and_near_zero_without() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    for i in 0..10 {
        let noisy = synthetic_case(&set, &noisy_spec(), 7, i).unwrap();
        let clean = synthetic_case(&set, &SyntheticSpec::default(), 7, i).unwrap();
        let b = noisy.clean.bounding_box();
        let side = (b.max - b.min).max();
        // Uniform noise of +-0.01 x the longest side: sigma = 0.01 side / sqrt 3.
        let sigma = 0.01 * side / 3f64.sqrt();
        let est = noisy.trajectory.noise_sigma();
        assert!(
            (est / sigma - 1.0).abs() < 0.25,
            "case {i}: {est} vs {sigma}"
        );
        assert!(clean.trajectory.noise_sigma() < 0.05 * sigma, "case {i}");
    }
}

#[test]
fn least_squares_anchors_never_fit_worse_and_change_nothing_on_exact_data() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let samples = Decomposer::new(&set).unwrap().anchors(Anchors::Samples);
    let lsq = Decomposer::new(&set)
        .unwrap()
        .anchors(Anchors::LeastSquares);
    for i in 0..10 {
        let c = synthetic_case(&set, &noisy_spec(), 8, i).unwrap();
        let a = samples.decompose_at(&c.trajectory, &c.breakpoints).unwrap();
        let b = lsq.decompose_at(&c.trajectory, &c.breakpoints).unwrap();
        assert_eq!(b.anchors, Anchors::LeastSquares);
        assert_well_formed(&c.trajectory, &b);
        assert!(
            b.rmse <= a.rmse * (1.0 + 1e-12),
            "case {i}: {} > {}",
            b.rmse,
            a.rmse
        );
        // Same primitives and segments: only the anchors moved.
        assert_eq!(a.decomposition_points(), b.decomposition_points());
        let exact = synthetic_case(&set, &SyntheticSpec::default(), 8, i).unwrap();
        let e = lsq
            .decompose_at(&exact.trajectory, &exact.breakpoints)
            .unwrap();
        for &k in &exact.breakpoints {
            let moved = (e.reproduction[k] - exact.trajectory.point(k)).norm();
            // The fit itself is exact to the primitive tables' resolution (~1e-4 of the chord).
            assert!(moved < 1e-3 * e.brush, "case {i}: anchor {k} moved {moved}");
        }
    }
}

#[test]
fn noisy_runs_keep_the_clean_segment_count_and_come_closer_to_the_clean_curve() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let d = Decomposer::new(&set).unwrap();
    let (n, mut near, mut closer) = (20u64, 0u64, 0u64);
    for i in 0..n {
        let noisy = synthetic_case(&set, &noisy_spec(), 9, i).unwrap();
        let clean = synthetic_case(&set, &SyntheticSpec::default(), 9, i).unwrap();
        let r = d.decompose(&noisy.trajectory).unwrap();
        let k = d.decompose(&clean.trajectory).unwrap().segments.len();
        near += u64::from(r.segments.len().abs_diff(k) <= 1);
        let to_clean = |p: &[decomp_core::Vec3]| rmse_between(p, noisy.clean.points());
        closer += u64::from(to_clean(&r.reproduction) < to_clean(noisy.trajectory.points()));
    }
    // The targets: both in at least 90 % of trajectories.
    assert!(
        near * 10 >= n * 9,
        "{near} of {n} within 1 of the clean count"
    );
    assert!(closer * 10 >= n * 9, "{closer} of {n} closer to clean");
}

#[test]
fn zero_noise_option_restores_the_exact_data_test() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let c = synthetic_case(&set, &noisy_spec(), 10, 0).unwrap();
    let auto = Decomposer::new(&set)
        .unwrap()
        .decompose(&c.trajectory)
        .unwrap();
    let exact = Decomposer::new(&set)
        .unwrap()
        .noise(0.0)
        .decompose(&c.trajectory)
        .unwrap();
    assert!(auto.noise > 0.0);
    assert_eq!(exact.noise, 0.0);
    // Without the allowance the noise itself reads as features.
    assert!(exact.segments.len() > auto.segments.len());
}
