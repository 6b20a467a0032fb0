//! Cartesian (pose) DMPs: the orientation channel learned from a pose demonstration, its
//! reproduction, placement on new orientations, the set format and refusals.

use std::f64::consts::PI;

use decomp_core::{Orientations, Trajectory, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};
use primitives_dmp::{DmpConfig, DmpSet, Learner, Method, OrientationDmp};

fn quat(q: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]))
}

fn xyzw(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.i, q.j, q.k, q.w]
}

fn angle(a: [f64; 4], b: [f64; 4]) -> f64 {
    quat(a).angle_to(&quat(b))
}

/// A pose demonstration of `n` samples at 100 Hz: a 3D reach while the wrist turns about an
/// axis that itself turns (the rotation vector traces a bent curve), starting and ending at rest
/// (minimum-jerk timing), from the orientation `q0`. `back` makes the turn return to `q0`
/// (a pour: tilt and back).
fn pose_demo(n: usize, q0: UnitQuaternion<f64>, back: bool) -> Trajectory {
    let mut points = Vec::with_capacity(n);
    let mut rows = Vec::with_capacity(n);
    for k in 0..n {
        let t = k as f64 / (n - 1) as f64;
        let s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
        points.push([0.4 * s, 0.1 * (PI * s).sin(), 0.2 + 0.05 * s]);
        let phi = if back {
            Vec3::new(0.2 * (PI * s).sin(), 0.0, 1.1 * (PI * s).sin())
        } else {
            Vec3::new(0.5 * (PI * s).sin(), -0.3 * s, 1.4 * s)
        };
        rows.push(xyzw(&(UnitQuaternion::from_scaled_axis(phi) * q0)));
    }
    let times = (0..n).map(|k| k as f64 * 0.01).collect();
    Trajectory::from_xyz(&points)
        .unwrap()
        .with_times(times)
        .unwrap()
        .with_orientations(Orientations::new(&rows).unwrap())
        .unwrap()
}

fn tilted() -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(Vec3::new(0.3, -0.8, 0.2))
}

#[test]
fn a_pose_demonstration_is_learned_with_its_orientation() {
    let demo = pose_demo(300, tilted(), false);
    for method in Method::ALL {
        let learner = Learner::new(DmpConfig::default(), method).unwrap();
        let learned = learner.learn(&demo).unwrap();
        let fit = learned.orientation_fit.expect("a pose demonstration");
        // Least squares on the rollout reproduces a smooth turn to a small fraction of a degree;
        // the regressions on the forcing term, which differentiate twice, to about a degree.
        let bound = if method == Method::Positions {
            1e-3
        } else {
            2e-2
        };
        assert!(fit.max < bound, "{method}: {fit:?}");
        let channel = learned.dmp.orientation().unwrap();
        assert!(channel.is_scaled());
        // Placed back on its own start and goal, it passes through the demonstration.
        let o = demo.orientations().unwrap();
        let (start, goal) = (o.get(0), o.get(o.len() - 1));
        assert!(angle(channel.orientation(start, goal, 0.0), start) < 1e-12);
        assert!(angle(channel.orientation(start, goal, 1.0), goal) < 1e-12);
        let s = demo.time(150) / demo.time(299);
        assert!(angle(channel.orientation(start, goal, s), o.get(150)) < bound);
    }
}

#[test]
fn the_rollout_is_the_dynamical_system_and_reaches_the_goal() {
    let demo = pose_demo(300, tilted(), false);
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let channel = learner
        .learn(&demo)
        .unwrap()
        .dmp
        .orientation()
        .unwrap()
        .clone();
    let o = demo.orientations().unwrap();
    let (start, goal) = (o.get(0), o.get(299));
    // The demonstration's own duration and rate: the rollout follows it ...
    let run = channel.rollout(start, goal, 2.99, 0.01, 2.99).unwrap();
    assert_eq!(run.orientations.len(), 300);
    let worst = (0..300)
        .map(|k| angle(run.orientations[k], o.get(k)))
        .fold(0.0, f64::max);
    assert!(worst < 2e-3, "{worst}");
    // ... and run on, settles at the goal.
    let long = channel.rollout(start, goal, 2.99, 0.01, 6.0).unwrap();
    assert!(angle(*long.orientations.last().unwrap(), goal) < 1e-4);
    // The angular velocity integrates to the orientation: q(t + dt) ~ Exp(omega dt) q(t).
    let k = 120;
    let step = UnitQuaternion::from_scaled_axis(
        (run.angular_velocities[k] + run.angular_velocities[k + 1]) * 0.005,
    ) * quat(run.orientations[k]);
    assert!(step.angle_to(&quat(run.orientations[k + 1])) < 1e-5);
}

#[test]
fn a_turned_problem_gets_the_turned_solution() {
    // The same demonstration turned as a whole by R (every orientation pre-multiplied), R about
    // an axis across the demonstration's turn G: the smallest rotation taking G to R G is R,
    // so the DMP placed on the turned start and goal reproduces the turned demonstration.
    let demo = pose_demo(250, tilted(), false);
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let channel = learner
        .learn(&demo)
        .unwrap()
        .dmp
        .orientation()
        .unwrap()
        .clone();
    let axis = channel.turn().cross(&Vec3::new(0.3, 1.0, -0.2)).normalize();
    let r = UnitQuaternion::from_scaled_axis(axis * 0.9);
    let o = demo.orientations().unwrap();
    let turned = |k: usize| xyzw(&(r * quat(o.get(k))));
    for k in [40, 125, 200] {
        let s = demo.time(k) / demo.time(249);
        let got = channel.orientation(turned(0), turned(249), s);
        assert!(angle(got, turned(k)) < 1e-3, "sample {k}");
    }
}

#[test]
fn a_pour_keeps_its_rotations_and_goes_to_any_goal() {
    let demo = pose_demo(300, tilted(), true);
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let learned = learner.learn(&demo).unwrap();
    let channel = learned.dmp.orientation().unwrap();
    assert!(!channel.is_scaled(), "tilt and back has no turn to scale");
    assert!(learned.orientation_fit.unwrap().max < 1e-3);
    let o = demo.orientations().unwrap();
    let start = o.get(0);
    let goal = xyzw(&(UnitQuaternion::from_scaled_axis(Vec3::new(0.0, 0.3, 0.0)) * quat(start)));
    let run = channel.rollout(start, goal, 3.0, 0.01, 8.0).unwrap();
    assert!(angle(*run.orientations.last().unwrap(), goal) < 1e-4);
    // Half way it still tilts as demonstrated, about 1.1 rad away from the start.
    let mid = angle(run.orientations[150], start);
    assert!((mid - 1.1).abs() < 0.2, "{mid}");
    assert!(angle(channel.orientation(start, goal, 1.0), goal) < 1e-12);
}

#[test]
fn sign_flips_change_nothing() {
    // q and -q are one orientation: a logger that mixes them teaches the same DMP.
    let demo = pose_demo(200, tilted(), false);
    let o = demo.orientations().unwrap();
    let points: Vec<[f64; 3]> = demo.points().iter().map(|p| [p.x, p.y, p.z]).collect();
    let with = |flip: bool| {
        let rows: Vec<[f64; 4]> = (0..o.len())
            .map(|k| {
                let q = o.get(k);
                if flip && k % 3 == 1 { q.map(|v| -v) } else { q }
            })
            .collect();
        Trajectory::from_xyz(&points)
            .unwrap()
            .with_times(demo.times().unwrap().to_vec())
            .unwrap()
            .with_orientations(Orientations::new(&rows).unwrap())
            .unwrap()
    };
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let a = learner.learn(&with(false)).unwrap().dmp;
    let b = learner.learn(&with(true)).unwrap().dmp;
    assert!(a == b);
}

#[test]
fn a_cartesian_set_reloads_bit_for_bit() {
    let learner = Learner::new(DmpConfig::with_basis(20), Method::Positions).unwrap();
    let demos = vec![
        ("reach".to_string(), pose_demo(200, tilted(), false)),
        ("pour".to_string(), pose_demo(200, tilted(), true)),
    ];
    let (set, _) = DmpSet::from_demonstrations("poses", 0.03, &demos, &learner).unwrap();
    let text = set.to_ron();
    assert!(text.contains("orientation:") && text.contains("scaled: false"));
    let again = DmpSet::from_ron_str(&text, ".".as_ref()).unwrap();
    assert_eq!(again.dmps(), set.dmps());
    assert_eq!(again.to_ron(), text);
}

#[test]
fn bad_orientation_weights_are_refused_with_the_primitive_named() {
    let learner = Learner::new(DmpConfig::with_basis(10), Method::Positions).unwrap();
    let demos = vec![("reach".to_string(), pose_demo(100, tilted(), false))];
    let text = DmpSet::from_demonstrations("p", 0.03, &demos, &learner)
        .unwrap()
        .0
        .to_ron();
    // Two rows instead of three.
    let start = text.find("orientation: ").unwrap();
    let rows = start + text[start..].find("weights: [").unwrap() + "weights: [".len();
    let end = rows + text[rows..].find("],").unwrap() + 2;
    let broken = format!("{}{}", &text[..rows], &text[end..]);
    let e = DmpSet::from_ron_str(&broken, ".".as_ref()).unwrap_err();
    assert!(
        e.to_string().contains("`reach`") && e.to_string().contains("three rows"),
        "{e}"
    );
    // A turn of more than 2 pi is no rotation vector of a path.
    let e = OrientationDmp::from_weights(
        DmpConfig::with_basis(10),
        vec![vec![0.0; 10]; 3],
        Vec3::zeros(),
        Vec3::new(7.0, 0.0, 0.0),
        true,
    )
    .unwrap_err();
    assert!(e.to_string().contains("2 pi"), "{e}");
    // Rolling out to a zero quaternion is an error, not NaN.
    let channel = OrientationDmp::from_weights(
        DmpConfig::with_basis(10),
        vec![vec![0.0; 10]; 3],
        Vec3::zeros(),
        Vec3::new(0.0, 0.0, 1.0),
        true,
    )
    .unwrap();
    assert!(
        channel
            .rollout([0.0; 4], [0.0, 0.0, 0.0, 1.0], 1.0, 0.01, 1.0)
            .is_err()
    );
}

#[test]
fn more_than_a_full_turn_from_the_goal_is_refused_with_the_samples_named() {
    // A screw turned one and a half times about z: early samples are more than a full turn
    // from the end orientation.
    let n = 200;
    let rows: Vec<[f64; 4]> = (0..n)
        .map(|k| {
            let a = 3.0 * PI * k as f64 / (n - 1) as f64;
            xyzw(&UnitQuaternion::from_scaled_axis(Vec3::new(0.0, 0.0, a)))
        })
        .collect();
    let points: Vec<[f64; 3]> = (0..n).map(|k| [k as f64 * 0.001, 0.0, 0.0]).collect();
    let demo = Trajectory::from_xyz(&points)
        .unwrap()
        .with_orientations(Orientations::new(&rows).unwrap())
        .unwrap();
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let e = learner.learn(&demo).unwrap_err().to_string();
    assert!(
        e.contains("full turn") && e.contains("samples 66 and 67"),
        "{e}"
    );
}

#[test]
fn a_cartesian_set_reads_a_turning_reach_as_its_own_one_movement() {
    // The reach's wrist turns about an axis that itself turns: the geodesic between its ends
    // misses the middle by far more than the angular tolerance, the DMP's own channel does not.
    use decomp_core::{Options, decompose};
    let demo = pose_demo(300, tilted(), false);
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let dmp = learner.learn(&demo).unwrap().dmp;
    let cartesian = DmpSet::new("poses", 0.025, vec![("reach".into(), dmp.clone())]).unwrap();
    let result = decompose(&cartesian, &demo, &Options::default()).unwrap();
    assert_eq!(result.decomposition_points(), vec![0, 299]);
    let turn = result.segments[0]
        .orientation
        .expect("measured against the channel");
    assert!(turn.max_error < 1e-3, "{turn:?}");
    // The same positions without the channel: the geodesic fails the angular tolerance.
    let positions = DmpSet::from_weights(
        "positions",
        0.025,
        *dmp.config(),
        &[primitives_dmp::WeightsSpec {
            name: "reach".into(),
            weights: dmp.weights().to_vec(),
            start_velocity: dmp.start_velocity().as_slice().to_vec(),
            orientation: None,
        }],
    )
    .unwrap();
    let result = decompose(&positions, &demo, &Options::default()).unwrap();
    assert!(result.segments.len() > 1);
    assert!(
        result
            .segments
            .iter()
            .all(|s| s.accepted && s.orientation.is_none())
    );
    let whole = demo
        .orientations()
        .unwrap()
        .segment(0, 299, |k| demo.time(k));
    assert!(whole.max_error > 0.2, "{whole:?}");
}
