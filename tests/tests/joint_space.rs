//! Joint-space demonstrations: trajectories in R^D, 4 <= D <= 64 (issue 26, part 1). Each
//! segment is read folded into three dimensions (its chord and the two directions its samples
//! leave it most); these tests check that the reading in R^D is the reading in 3D whenever the
//! data lie in a 3D subspace, and that primitives laid in R^D are found.

use decomp_core::{Anchors, Decomposer, Options, Strategy, Trajectory};
use decomp_eval::{SyntheticSpec, exact_recovery, synthetic_case};
use nalgebra::DMatrix;

/// A deterministic orthogonal D x D matrix (the Q of a fixed pseudo-random matrix).
fn rotation(d: usize, seed: u64) -> DMatrix<f64> {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    DMatrix::from_fn(d, d, |_, _| next()).qr().q()
}

/// `t` (2D or 3D) turned into R^d: its coordinates padded with zeros, then rotated.
fn turned(t: &Trajectory, d: usize, seed: u64) -> Trajectory {
    let r = rotation(d, seed);
    let mut coords = Vec::with_capacity(t.len() * d);
    for k in 0..t.len() {
        let mut p = nalgebra::DVector::zeros(d);
        for (c, v) in t.sample(k).iter().enumerate() {
            p[c] = *v;
        }
        coords.extend((&r * p).iter());
    }
    let wide = Trajectory::from_flat(d, coords).unwrap();
    match t.times() {
        Some(times) => wide.with_times(times.to_vec()).unwrap(),
        None => wide,
    }
}

#[test]
fn a_3d_demonstration_turned_into_r7_and_r12_reads_as_in_3d() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let d = Decomposer::new(&set).unwrap();
    let spec = SyntheticSpec {
        dim: 3,
        noise: 0.005,
        ..SyntheticSpec::default()
    };
    for i in 0..6 {
        let case = synthetic_case(&set, &spec, 11, i).unwrap();
        // No noise allowance for either reading: the estimate works per coordinate (it changes
        // a little when the axes turn), and the allowance grows with D (`noise_allowance`); the
        // geometry is what is compared.
        for (strategy, anchors) in [
            (Strategy::Paper, Anchors::Samples),
            (Strategy::Refined, Anchors::Samples),
            (Strategy::Refined, Anchors::LeastSquares),
        ] {
            let options = Options::default()
                .strategy(strategy)
                .noise(0.0)
                .anchors(anchors);
            let low = d.decompose_with(&case.trajectory, &options).unwrap();
            for (dim, seed) in [(7, 5), (12, 9)] {
                let wide = turned(&case.trajectory, dim, seed + i);
                let high = d.decompose_with(&wide, &options).unwrap();
                assert_eq!(
                    high.decomposition_points(),
                    low.decomposition_points(),
                    "case {i}, {strategy}, R^{dim}"
                );
                assert_eq!(high.anchors, low.anchors, "case {i}, {strategy}, R^{dim}");
                assert!(
                    (high.max_error - low.max_error).abs() <= 1e-7 * (1.0 + low.max_error),
                    "case {i}, {strategy}, R^{dim}: {} vs {}",
                    high.max_error,
                    low.max_error
                );
                assert!((high.brush - low.brush).abs() <= 1e-9 * low.brush);
            }
        }
    }
}

#[test]
fn primitives_laid_in_r7_and_r12_are_recovered() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let d = Decomposer::new(&set).unwrap();
    for dim in [7, 12] {
        let spec = SyntheticSpec {
            dim,
            ..SyntheticSpec::default()
        };
        let exact = (0..10)
            .filter(|&i| {
                let case = synthetic_case(&set, &spec, 3, i).unwrap();
                let r = d.decompose(&case.trajectory).unwrap();
                assert_eq!(r.dim, dim);
                exact_recovery(&r, &case.breakpoints)
            })
            .count();
        // `decomp_eval`'s example joint_space measures 100 of 100 on seed 1; a floor of 9 of 10.
        assert!(exact >= 9, "R^{dim}: {exact} of 10 recovered");
    }
}

#[test]
fn a_constant_coordinate_changes_no_reading() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let d = Decomposer::new(&set).unwrap();
    let spec = SyntheticSpec {
        dim: 7,
        noise: 0.005,
        ..SyntheticSpec::default()
    };
    let case = synthetic_case(&set, &spec, 4, 0).unwrap();
    let t = &case.trajectory;
    // A locked joint: an eighth coordinate that never moves.
    let coords: Vec<f64> = (0..t.len())
        .flat_map(|k| t.sample(k).iter().copied().chain([0.25]))
        .collect();
    let locked = Trajectory::from_flat(8, coords).unwrap();
    let (a, b) = (d.decompose(t).unwrap(), d.decompose(&locked).unwrap());
    assert_eq!(a.decomposition_points(), b.decomposition_points());
    assert!((a.max_error - b.max_error).abs() <= 1e-9 * (1.0 + a.max_error));
    assert!(
        b.reproduction_nd
            .chunks(8)
            .all(|p| p[7] == 0.25 || (p[7] - 0.25).abs() < 1e-12)
    );
}

#[test]
fn the_record_of_a_joint_space_reading_is_in_r_d() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let d = Decomposer::new(&set).unwrap();
    let spec = SyntheticSpec {
        dim: 7,
        ..SyntheticSpec::default()
    };
    let spec = SyntheticSpec {
        noise: 0.005,
        ..spec
    };
    let case = synthetic_case(&set, &spec, 2, 1).unwrap();
    // The primitives' ends on the samples, then placed by least squares.
    for anchors in [Anchors::Samples, Anchors::LeastSquares] {
        let r = d
            .decompose_with(&case.trajectory, &Options::default().anchors(anchors))
            .unwrap();
        assert_eq!(r.anchors, anchors);
        let record = r.to_record().with_demonstration(&case.trajectory);
        assert_eq!(record.dim, 7);
        assert!(record.reproduction.iter().all(|p| p.len() == 7));
        assert!(record.demonstration.iter().all(|p| p.len() == 7));
        for (s, seg) in record.segments.iter().zip(&r.segments) {
            let rot = DMatrix::from_fn(7, 7, |i, j| s.transform.rotation[i][j]);
            assert!((&rot * rot.transpose() - DMatrix::identity(7, 7)).norm() < 1e-9);
            assert!((rot.determinant() - 1.0).abs() < 1e-9);
            // The first column is the chord direction of the reproduction's ends, the scale
            // its length, the origin its first point.
            let (a, b) = (r.reproduced(seg.start), r.reproduced(seg.end));
            let chord: Vec<f64> = b.iter().zip(a).map(|(b, a)| b - a).collect();
            let length = chord.iter().map(|c| c * c).sum::<f64>().sqrt();
            assert!((s.transform.scale - length).abs() < 1e-9 * (1.0 + length));
            for i in 0..7 {
                assert!((rot[(i, 0)] - chord[i] / length).abs() < 1e-9);
            }
            for (o, a) in s.transform.origin.iter().zip(a) {
                assert!((o - a).abs() < 1e-12);
            }
            // Each segment's error is measured on the final reproduction.
            let worst = (seg.start..=seg.end)
                .map(|k| {
                    let (p, q) = (case.trajectory.sample(k), r.reproduced(k));
                    p.iter().zip(q).map(|(p, q)| (p - q).powi(2)).sum::<f64>()
                })
                .fold(0.0, f64::max);
            assert!((seg.max_error - worst.sqrt()).abs() < 1e-12);
            if anchors == Anchors::Samples {
                // The reproduction meets the samples at the decomposition points.
                assert_eq!(a, case.trajectory.sample(seg.start));
                assert_eq!(b, case.trajectory.sample(seg.end));
            }
        }
    }
    // Least squares lowers the error of the same decomposition points.
    let on_samples = d
        .decompose_with(
            &case.trajectory,
            &Options::default().anchors(Anchors::Samples),
        )
        .unwrap();
    let fitted = d
        .decompose_at_with(
            &case.trajectory,
            &on_samples.decomposition_points(),
            &Options::default().anchors(Anchors::LeastSquares),
        )
        .unwrap();
    assert!(
        fitted.rmse < on_samples.rmse,
        "{} vs {}",
        fitted.rmse,
        on_samples.rmse
    );
}

#[test]
fn an_arm_that_holds_still_between_two_reaches_rests_there() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let d = Decomposer::new(&set).unwrap();
    // Two minimum-jerk reaches in R^7 with the arm held still for 80 samples between them;
    // a small deterministic tremor on every joint.
    let blend = |s: f64| 10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5);
    let (a, b, c) = (
        [0.0; 7],
        [0.5, -0.3, 0.2, 0.8, 0.1, -0.4, 0.3],
        [0.2, 0.4, -0.2, 1.2, 0.5, 0.0, -0.1],
    );
    let mut coords = Vec::new();
    let mut push = |p: [f64; 7], k: usize| {
        coords.extend(
            p.iter()
                .enumerate()
                .map(|(j, v)| v + 1e-4 * ((k * 7 + j) as f64 * 2.399).sin()),
        );
    };
    let mut k = 0;
    for i in 0..=100 {
        let s = blend(i as f64 / 100.0);
        push(std::array::from_fn(|j| a[j] + (b[j] - a[j]) * s), k);
        k += 1;
    }
    for _ in 0..80 {
        push(b, k);
        k += 1;
    }
    for i in 0..=100 {
        let s = blend(i as f64 / 100.0);
        push(std::array::from_fn(|j| b[j] + (c[j] - b[j]) * s), k);
        k += 1;
    }
    let t = Trajectory::from_flat(7, coords).unwrap();
    let r = d.decompose(&t).unwrap();
    let rests: Vec<_> = r
        .segments
        .iter()
        .filter(|s| s.kind == decomp_core::SegmentKind::Rest)
        .collect();
    assert_eq!(rests.len(), 1, "{:?}", r.decomposition_points());
    // The rest lies within the still stretch (samples 100 to 181), give or take the reaches'
    // slow ends.
    assert!(
        rests[0].start >= 90 && rests[0].end <= 192,
        "{:?}",
        rests[0]
    );
    assert!(rests[0].end - rests[0].start >= 60);
    assert_eq!(r.fitted_segments(), 2);
    assert_eq!(r.reproduction_nd.len(), t.len() * 7);
    // The reproduction meets every decomposition point's sample or the rest's pose.
    assert!(r.max_error < r.brush);
}

#[test]
fn joint_space_letters_are_recognised_as_the_same_letters_in_the_plane() {
    // The 40 labelled UCI letters laid in R^7 by one rotation (one robot writing them all):
    // the model's distances are those of the plane, so leave-one-out labels them as in 2D.
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/uci");
    let items: Vec<(String, String, Trajectory)> = decomp_eval::Dataset::load(&dir)
        .unwrap()
        .items
        .into_iter()
        .map(|i| (i.name, i.label.unwrap(), i.trajectory))
        .collect();
    let wide: Vec<(String, String, Trajectory)> = items
        .iter()
        .map(|(n, l, t)| (n.clone(), l.clone(), turned(t, 7, 11)))
        .collect();
    let o = Options::default();
    let (plane, arm) = (
        decomp_recognition::Model::train(&set, &o, &items).unwrap(),
        decomp_recognition::Model::train(&set, &o, &wide).unwrap(),
    );
    assert_eq!((plane.width(), arm.width()), (3, 7));
    let d = Decomposer::new(&set).unwrap();
    let (mut same, mut right, mut right_plane) = (0, 0, 0);
    for (k, (name, label, t)) in wide.iter().enumerate() {
        let r = d.decompose(t).unwrap();
        let q = decomp_recognition::descriptor(&decomp_recognition::drawn(&set, &r));
        assert_eq!(
            (q.width(), q.len()),
            (7, decomp_recognition::DESCRIPTOR_POINTS)
        );
        let p = arm.nearest_excluding(&q, k).unwrap();
        let r2 = d.decompose(&items[k].2).unwrap();
        let q2 = decomp_recognition::descriptor(&decomp_recognition::drawn(&set, &r2));
        let p2 = plane.nearest_excluding(&q2, k).unwrap();
        same += usize::from(p.label == p2.label);
        right += usize::from(&p.label == label);
        right_plane += usize::from(&p2.label == label);
        // A training demonstration is its own nearest reference.
        assert_eq!(arm.predict(&set, t).unwrap().distance, 0.0, "{name}");
    }
    assert!(same >= wide.len() - 1, "{same} of {} as in 2D", wide.len());
    assert!(
        right + 1 >= right_plane,
        "{right} right in R^7, {right_plane} in 2D"
    );
    // A model reads demonstrations of its own width only, and says so.
    let e = plane.predict(&set, &wide[0].2).unwrap_err().to_string();
    assert!(
        e.contains("7 coordinates a sample; the model reads 2D and 3D"),
        "{e}"
    );
    let e = arm.predict(&set, &items[0].2).unwrap_err().to_string();
    assert!(e.contains("demonstrations of 7 coordinates"), "{e}");
    let mut mixed = wide.clone();
    mixed.push(items[0].clone());
    let e = decomp_recognition::Model::train(&set, &o, &mixed).unwrap_err();
    assert!(
        e.to_string()
            .contains(&format!("{} has 2 coordinates", items[0].0)),
        "{e}"
    );
}

#[test]
fn a_demonstration_frame_needs_a_2d_or_3d_demonstration() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let spec = SyntheticSpec {
        dim: 7,
        ..SyntheticSpec::default()
    };
    let t = synthetic_case(&set, &spec, 1, 0).unwrap().trajectory;
    let e = primitives_dmp::demonstration_frame(&t).unwrap_err();
    assert!(e.to_string().contains("7 coordinates"), "{e}");
}
