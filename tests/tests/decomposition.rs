//! End-to-end behaviour of the solver with the paper's minimum-jerk sets.

use decomp_core::{
    Alignment, Decomposer, Options, PrimitiveSource, StopRule, Strategy, Termination, Trajectory,
    Vec3, decompose,
};
use decomp_tests::{assert_well_formed, chain};
use primitives_minjerk::builtin;

fn s51() -> primitives_minjerk::MinJerkSet {
    builtin("minjerk-51").unwrap()
}

#[test]
fn three_known_primitives_give_a_well_formed_result() {
    let set = s51();
    let parts = [(7, [1.0, 0.2]), (33, [0.3, -1.1]), (0, [-0.9, -0.4])];
    let (traj, truth) = chain(&set, [0.0, 0.0], &parts, 100);
    assert_eq!(traj.len(), 301);
    assert_eq!(truth, vec![0, 100, 200, 300]);
    for strategy in Strategy::ALL {
        for rule in StopRule::ALL {
            let r = Decomposer::new(&set)
                .unwrap()
                .strategy(strategy)
                .stop_rule(rule)
                .decompose(&traj)
                .unwrap();
            assert_well_formed(&traj, &r);
            assert_eq!(r.set, "minjerk-51");
            assert_eq!(r.strategy, strategy);
            assert!(
                r.segments.len() >= 2,
                "{rule:?}: one primitive cannot draw three"
            );
        }
    }
    // With the strict band, the strategies that search for it find the generating
    // decomposition (the default tolerance of 2 brushes also accepts a 2-segment reading here).
    for strategy in [Strategy::Refined, Strategy::Optimal] {
        let r = Decomposer::new(&set)
            .unwrap()
            .strategy(strategy)
            .stop_rule(StopRule::Band)
            .decompose(&traj)
            .unwrap();
        assert!(
            decomp_eval::exact_recovery(&r, &truth),
            "{strategy:?}: {:?}",
            r.decomposition_points()
        );
        let prims: Vec<usize> = r.segments.iter().filter_map(|s| s.primitive()).collect();
        assert_eq!(prims, vec![7, 33, 0], "{strategy:?}");
    }
}

#[test]
fn a_single_primitive_is_recovered_exactly_in_any_pose() {
    let set = s51();
    for i in [0, 5, 17, 42, 50] {
        for (angle, scale) in [(0.0, 1.0), (2.5, 0.01), (-1.0, 80.0)] {
            let (s, c) = f64::sin_cos(angle);
            let chord = [scale * c, scale * s];
            let (traj, _) = chain(&set, [3.0, -2.0], &[(i, chord)], 150);
            for align in [Alignment::Time, Alignment::ArcLength] {
                let r = Decomposer::new(&set)
                    .unwrap()
                    .alignment(align)
                    .decompose(&traj)
                    .unwrap();
                assert_well_formed(&traj, &r);
                assert_eq!(
                    r.segments.len(),
                    1,
                    "primitive {i} angle {angle} scale {scale}"
                );
                assert_eq!(r.segments[0].primitive(), Some(i));
                // Time alignment is exact on data sampled in the primitive's own time; arc length
                // compares polylines of different resolution, exact to a small fraction of a brush.
                let tol = match align {
                    Alignment::Time => 1e-9 * scale,
                    _ => 0.1 * r.brush,
                };
                assert!(r.max_error < tol, "{align:?}: {} >= {tol}", r.max_error);
                assert_eq!(r.termination, Termination::Converged);
            }
        }
    }
}

#[test]
fn three_d_input_fits_the_roll_about_the_chord() {
    // A 2D primitive tilted out of the plane: rotate the chord frame about the chord by 0.8 rad.
    let set = s51();
    let a = Vec3::new(1.0, 2.0, 3.0);
    let b = Vec3::new(2.0, 1.5, 4.5);
    let frame = decomp_core::ChordFrame::between(3, a, b)
        .unwrap()
        .rolled(0.8);
    let pts: Vec<Vec3> = set
        .sample(23, 120)
        .iter()
        .map(|p| frame.to_world(*p))
        .collect();
    let traj = Trajectory::new(3, pts).unwrap();
    let r = Decomposer::new(&set)
        .unwrap()
        .alignment(Alignment::Time)
        .decompose(&traj)
        .unwrap();
    assert_well_formed(&traj, &r);
    assert_eq!(r.dim, 3);
    assert_eq!(r.segments.len(), 1);
    assert_eq!(r.segments[0].primitive(), Some(23));
    assert!(r.max_error < 1e-9, "max error {}", r.max_error);
    let f = *r.segments[0].frame().unwrap();
    assert!((f.rotation - frame.rotation).norm() < 1e-9);
}

#[test]
fn closed_loop_is_split_not_divided_by_zero() {
    // A circle whose first and last samples coincide: the whole chord is zero.
    let pts: Vec<[f64; 2]> = (0..=200)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 200.0;
            [a.cos(), a.sin()]
        })
        .collect();
    let mut pts = pts;
    pts[200] = pts[0];
    let traj = Trajectory::from_xy(&pts).unwrap();
    for set in [builtin("minjerk-7").unwrap(), s51()] {
        for rule in StopRule::ALL {
            let r = Decomposer::new(&set)
                .unwrap()
                .stop_rule(rule)
                .decompose(&traj)
                .unwrap();
            assert_well_formed(&traj, &r);
            assert!(r.segments.len() >= 2);
            assert!(r.segments.iter().all(|s| s.frame().is_some()));
            // A circle is drawn by a few arcs: no segment is far from the demonstration.
            assert!(
                r.max_error < 0.5,
                "{} {rule:?}: {}",
                set.name(),
                r.max_error
            );
        }
    }
}

#[test]
fn repeated_samples_are_legal() {
    // Duplicates at the start (as in pbdlib files), in the middle, and a dwell at the end.
    let mut pts = vec![[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]];
    for k in 1..=50 {
        let x = k as f64 / 50.0;
        pts.push([x, 0.3 * (std::f64::consts::PI * x).sin()]);
        if k == 25 {
            pts.push(pts[pts.len() - 1]);
        }
    }
    for _ in 0..5 {
        pts.push([1.0, 0.0]);
    }
    let traj = Trajectory::from_xy(&pts).unwrap();
    for align in [
        decomp_core::Alignment::Time,
        decomp_core::Alignment::ArcLength,
    ] {
        let r = Decomposer::new(&s51())
            .unwrap()
            .alignment(align)
            .decompose(&traj)
            .unwrap();
        assert_well_formed(&traj, &r);
    }
    // Every sample the same point: one dwell, exact.
    let still = Trajectory::from_xy(&[[2.0, 1.0]; 10]).unwrap();
    let r = decompose(&s51(), &still, &Options::default()).unwrap();
    assert_well_formed(&still, &r);
    assert_eq!(r.max_error, 0.0);
}

#[test]
fn boxed_dyn_sets_give_identical_results() {
    let set = s51();
    let parts = [(12, [1.0, 0.5]), (40, [0.7, -1.0])];
    let (traj, _) = chain(&set, [0.0, 0.0], &parts, 80);
    let concrete = decompose(&set, &traj, &Options::default()).unwrap();
    let boxed: Box<dyn PrimitiveSource> = Box::new(s51());
    let dynamic = decompose(&boxed, &traj, &Options::default()).unwrap();
    let by_ref: &dyn PrimitiveSource = &set;
    let unsized_ = decompose(by_ref, &traj, &Options::default()).unwrap();
    assert_eq!(concrete, dynamic);
    assert_eq!(concrete, unsized_);
}

#[test]
fn iteration_cap_is_reported() {
    let set = s51();
    let parts = [(12, [1.0, 0.5]), (40, [0.7, -1.0]), (3, [-1.0, 0.2])];
    let (traj, _) = chain(&set, [0.0, 0.0], &parts, 80);
    for strategy in Strategy::ALL {
        let mut o = Options::default();
        o.strategy = strategy;
        o.max_iterations = Some(1);
        o.stop_rule = Some(StopRule::Band);
        let r = decompose(&set, &traj, &o).unwrap();
        assert_eq!(r.termination, Termination::IterationCap, "{strategy:?}");
        assert_eq!(r.iterations, 1, "{strategy:?}");
        assert_well_formed(&traj, &r);
        // Uncapped, the same strategy converges in more iterations.
        o.max_iterations = None;
        let r = decompose(&set, &traj, &o).unwrap();
        assert_eq!(r.termination, Termination::Converged, "{strategy:?}");
        assert!(r.iterations > 1, "{strategy:?}");
    }
}

#[test]
fn a_3d_set_refuses_a_2d_trajectory() {
    let set = primitives_minjerk::MinJerkSet::from_ron_str(
        "(name: \"tilted\", precision: 0.05, source: MinJerk(via_points: [(x: 0.5, y: 0.1, z: 0.2)]))",
    )
    .unwrap();
    let traj = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 1.0]]).unwrap();
    let e = decompose(&set, &traj, &Options::default()).unwrap_err();
    assert!(
        matches!(e, decomp_core::Error::DimensionMismatch { .. }),
        "{e}"
    );
}

#[test]
fn optimal_is_a_bound_for_the_other_strategies() {
    // Below 122 samples every sample is a candidate, so the dynamic programme is exact: no
    // strategy whose segments all pass the same stop test can use fewer segments.
    let set = s51();
    let spec = decomp_eval::SyntheticSpec {
        samples_per_unit: 30.0,
        ..Default::default()
    };
    for i in 0..12 {
        let c = decomp_eval::synthetic_case(&set, &spec, 9, i).unwrap();
        assert!(c.trajectory.len() <= 121);
        let count = |strategy| {
            let r = Decomposer::new(&set)
                .unwrap()
                .strategy(strategy)
                .decompose(&c.trajectory)
                .unwrap();
            let all_pass = r.segments.iter().all(|s| s.accepted);
            (r.segments.len(), all_pass)
        };
        let (best, ok) = count(Strategy::Optimal);
        assert!(ok, "case {i}: optimal returned a failing segment");
        for strategy in [Strategy::Paper, Strategy::Refined] {
            let (n, all_pass) = count(strategy);
            if all_pass {
                assert!(
                    n >= best,
                    "case {i}: {strategy:?} found {n} < optimal {best}"
                );
            }
        }
    }
}

/// Two known primitives with a still pose between them (noise 1e-4, fixed seed), as a robot logs
/// a reach, a pause and a second reach.
fn reach_pause_reach(set: &primitives_minjerk::MinJerkSet) -> Trajectory {
    let (first, _) = chain(set, [0.0, 0.0], &[(7, [1.0, 0.2])], 150);
    let end = first.point(first.len() - 1);
    let (second, _) = chain(set, [end.x, end.y], &[(33, [0.3, -1.1])], 150);
    let mut rows: Vec<[f64; 2]> = first.points().iter().map(|p| [p.x, p.y]).collect();
    rows.extend(std::iter::repeat_n([end.x, end.y], 200));
    rows.extend(second.points().iter().skip(1).map(|p| [p.x, p.y]));
    // A small deterministic jitter, so that the noise estimate sees a sensor.
    let mut state = 12345u64;
    for r in &mut rows {
        for v in r.iter_mut() {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *v += 1e-4 * (((state >> 33) as f64 / (1u64 << 31) as f64) - 0.5);
        }
    }
    Trajectory::from_xy(&rows).unwrap()
}

#[test]
fn the_steps_keep_the_rests_and_end_at_the_result() {
    let set = s51();
    let traj = reach_pause_reach(&set);
    for strategy in Strategy::ALL {
        let d = Decomposer::new(&set).unwrap().strategy(strategy);
        let result = d.decompose(&traj).unwrap();
        let rests: Vec<(usize, usize)> = result
            .segments
            .iter()
            .filter(|s| !s.is_movement())
            .map(|s| (s.start, s.end))
            .collect();
        assert!(!rests.is_empty(), "{strategy:?}: the pause reads as a rest");
        let steps = d.steps(&traj, &result).unwrap();
        assert_eq!(steps.len(), result.history.len());
        for (k, step) in steps.iter().enumerate() {
            assert_well_formed(&traj, step);
            let step_rests: Vec<(usize, usize)> = step
                .segments
                .iter()
                .filter(|s| !s.is_movement())
                .map(|s| (s.start, s.end))
                .collect();
            assert_eq!(
                step_rests, rests,
                "{strategy:?} step {k}: every step keeps the rests"
            );
        }
        let last = steps.last().unwrap();
        let summary = |r: &decomp_core::Decomposition| -> Vec<(usize, usize, Option<usize>)> {
            r.segments
                .iter()
                .map(|s| (s.start, s.end, s.primitive()))
                .collect()
        };
        assert_eq!(
            summary(last),
            summary(&result),
            "{strategy:?}: the last step is the result"
        );
    }
}
