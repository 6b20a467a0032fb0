//! Pose demonstrations: positions with an orientation per sample (issue 26, part 2). The
//! orientation is reproduced along each segment's geodesic and the stop test splits a segment
//! whose orientation leaves it by more than the angular tolerance.

use decomp_core::{Decomposer, Options, Orientations, Trajectory};
use nalgebra::{UnitQuaternion, Vector3};

/// A straight reach of 201 samples along x while the hand turns 60 degrees about x over the
/// first half, then 60 degrees about z over the second.
fn reach() -> (Trajectory, Vec<[f64; 4]>) {
    let n = 200;
    let points: Vec<[f64; 2]> = (0..=n).map(|k| [10.0 * k as f64 / n as f64, 0.0]).collect();
    let turn = 60f64.to_radians();
    let first = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), turn);
    let q: Vec<[f64; 4]> = (0..=n)
        .map(|k| {
            let f = k as f64 / (n / 2) as f64;
            let r = if k <= n / 2 {
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), turn * f)
            } else {
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), turn * (f - 1.0)) * first
            };
            [r.i, r.j, r.k, r.w]
        })
        .collect();
    (Trajectory::from_xy(&points).unwrap(), q)
}

#[test]
fn a_wrist_turn_during_a_straight_reach_splits_it_where_the_turn_changes() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let d = Decomposer::new(&set).unwrap();
    let (line, q) = reach();
    // Without orientations: one straight movement.
    assert_eq!(d.decompose(&line).unwrap().fitted_segments(), 1);
    let pose = line
        .clone()
        .with_orientations(Orientations::new(&q).unwrap())
        .unwrap();
    let r = d.decompose(&pose).unwrap();
    assert_eq!(
        r.decomposition_points(),
        vec![0, 100, 200],
        "{:?}",
        r.segments
    );
    let record = r.to_record().with_demonstration(&pose);
    let angles: Vec<f64> = record
        .segments
        .iter()
        .map(|s| s.orientation.unwrap().angle)
        .collect();
    for a in &angles {
        assert!((a - 60f64.to_radians()).abs() < 1e-9, "{angles:?}");
    }
    assert!(
        record
            .segments
            .iter()
            .all(|s| s.orientation.unwrap().max_error < 1e-9)
    );
    assert_eq!(record.orientations.len(), 201);
}

#[test]
fn every_strategy_and_sign_flips_read_the_pose_alike() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let d = Decomposer::new(&set).unwrap();
    let (line, q) = reach();
    let flipped: Vec<[f64; 4]> = q
        .iter()
        .enumerate()
        .map(|(k, r)| if k % 7 == 3 { r.map(|x| -x) } else { *r })
        .collect();
    for strategy in decomp_core::Strategy::ALL {
        let o = Options::default().strategy(strategy);
        let read = |q: &[[f64; 4]]| {
            let t = line
                .clone()
                .with_orientations(Orientations::new(q).unwrap())
                .unwrap();
            d.decompose_with(&t, &o).unwrap().decomposition_points()
        };
        let points = read(&q);
        assert_eq!(points, read(&flipped), "{strategy}");
        assert!(points.len() >= 3, "{strategy}: {points:?}");
        assert!(points.contains(&100), "{strategy}: {points:?}");
    }
}

#[test]
fn the_angular_tolerance_decides_what_is_a_turn() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let d = Decomposer::new(&set).unwrap();
    let (line, q) = reach();
    let pose = line
        .with_orientations(Orientations::new(&q).unwrap())
        .unwrap();
    // Going straight from the first orientation to the last misses the middle by tens of
    // degrees: a tolerance above that reads one movement, one below it two.
    let whole = pose.orientations().unwrap().segment(0, 200, |k| k as f64);
    let off = whole.max_error.to_degrees();
    assert!(off > 20.0 && off < 60.0, "{off}");
    let loose = Options::default().angle_tolerance((off + 1.0).to_radians());
    assert_eq!(
        d.decompose_with(&pose, &loose).unwrap().fitted_segments(),
        1
    );
    let tight = Options::default().angle_tolerance((off - 1.0).to_radians());
    assert_eq!(
        d.decompose_with(&pose, &tight).unwrap().fitted_segments(),
        2
    );
}

/// The change of axis is found where it is, not only mid-way: a 3D reach of 251 samples whose
/// hand turns 50 degrees about x up to sample 73, then 70 degrees about z. Every strategy, with
/// either minimum-jerk set, splits it exactly there (the orientation's cost ranks the places
/// the positions cannot tell apart), so the segments' angles add up to the 120 degrees turned.
#[test]
fn the_split_falls_on_the_change_of_axis_wherever_it_is() {
    let (n, change) = (250, 73);
    let points: Vec<[f64; 3]> = (0..=n)
        .map(|k| [0.4 * k as f64 / n as f64, 0.0, 0.2])
        .collect();
    let first = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 50f64.to_radians());
    let q: Vec<[f64; 4]> = (0..=n)
        .map(|k| {
            let r = if k <= change {
                let f = k as f64 / change as f64;
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 50f64.to_radians() * f)
            } else {
                let f = (k - change) as f64 / (n - change) as f64;
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 70f64.to_radians() * f) * first
            };
            [r.i, r.j, r.k, r.w]
        })
        .collect();
    let pose = Trajectory::from_xyz(&points)
        .unwrap()
        .with_orientations(Orientations::new(&q).unwrap())
        .unwrap();
    for name in ["minjerk-7", "minjerk-51"] {
        let set = primitives_minjerk::builtin(name).unwrap();
        for strategy in decomp_core::Strategy::ALL {
            let o = Options::default().strategy(strategy);
            let r = Decomposer::new(&set)
                .unwrap()
                .decompose_with(&pose, &o)
                .unwrap();
            assert_eq!(
                r.decomposition_points(),
                vec![0, change, n],
                "{name} {strategy}"
            );
            let record = r.to_record().with_demonstration(&pose);
            let total: f64 = record
                .segments
                .iter()
                .map(|s| s.orientation.unwrap().angle.to_degrees())
                .sum();
            assert!((total - 120.0).abs() < 1e-6, "{name} {strategy}: {total}");
        }
    }
}
