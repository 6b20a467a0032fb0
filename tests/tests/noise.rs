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

/// A planar synthetic case turned into a tilted plane in 3D, with +-`noise` x its longest side
/// added to every coordinate (a fixed sequence, so the test is deterministic).
fn tilted(
    case: &decomp_eval::SyntheticCase,
    noise: f64,
) -> (decomp_core::Trajectory, decomp_core::Trajectory) {
    use decomp_core::{Trajectory, Vec3};
    let r = nalgebra::Rotation3::from_euler_angles(0.4, -0.7, 1.1);
    let b = case.clean.bounding_box();
    let side = (b.max - b.min).max();
    let mut state = 99u64;
    let mut rnd = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let lift = |p: &Vec3| r * Vec3::new(p.x, p.y, 0.0);
    let clean: Vec<Vec3> = case.clean.points().iter().map(lift).collect();
    let noisy: Vec<Vec3> = clean
        .iter()
        .map(|p| p + Vec3::new(rnd(), rnd(), rnd()) * noise * side)
        .collect();
    (
        Trajectory::new(3, clean).unwrap(),
        Trajectory::new(3, noisy).unwrap(),
    )
}

#[test]
fn least_squares_anchors_in_3d_fit_better_and_leave_exact_data_alone() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let samples = Decomposer::new(&set).unwrap().anchors(Anchors::Samples);
    let lsq = Decomposer::new(&set)
        .unwrap()
        .anchors(Anchors::LeastSquares);
    let mut closer = (0, 0);
    for i in 0..8 {
        let case = synthetic_case(&set, &SyntheticSpec::default(), 11, i).unwrap();
        let (clean, noisy) = tilted(&case, 0.01);
        let a = samples.decompose_at(&noisy, &case.breakpoints).unwrap();
        let b = lsq.decompose_at(&noisy, &case.breakpoints).unwrap();
        assert_eq!(b.anchors, Anchors::LeastSquares, "case {i}");
        assert_well_formed(&noisy, &b);
        assert!(b.rmse < a.rmse, "case {i}: {} >= {}", b.rmse, a.rmse);
        let to_clean = |p: &[decomp_core::Vec3]| rmse_between(p, clean.points());
        closer.0 += usize::from(to_clean(&a.reproduction) < to_clean(noisy.points()));
        closer.1 += usize::from(to_clean(&b.reproduction) < to_clean(noisy.points()));
        let e = lsq.decompose_at(&clean, &case.breakpoints).unwrap();
        assert_well_formed(&clean, &e);
        for &k in &case.breakpoints {
            let moved = (e.reproduction[k] - clean.point(k)).norm();
            assert!(moved < 1e-3 * e.brush, "case {i}: anchor {k} moved {moved}");
        }
    }
    assert!(
        closer.1 >= closer.0,
        "least squares {} vs samples {}",
        closer.1,
        closer.0
    );
}
