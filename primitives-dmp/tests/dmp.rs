//! DMP behaviour: reproduction, goal convergence, temporal scaling, invariance, refusals, RON.

use std::path::{Path, PathBuf};

use decomp_core::{ChordFrame, Mat3, PrimitiveSource, Trajectory, Vec3};
use primitives_dmp::{
    Dmp, DmpConfig, DmpSet, DmpSetSpec, Error, LearnOptions, Learner, Method, ResolveError,
    Resolver, demonstration_frame,
};

/// A one-stroke CSV demonstration, named after its file.
fn read_demonstration(path: &Path) -> Result<(String, Trajectory), String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let t = decomp_io::read_trajectory(&text).map_err(|e| e.to_string())?;
    let name = path.file_stem().unwrap().to_string_lossy().into_owned();
    Ok((name, t))
}

/// Reads demonstration files with decomp-io, as the registry does.
struct Files;

impl Resolver for Files {
    fn demonstration(&self, path: &Path) -> Result<Trajectory, ResolveError> {
        read_demonstration(path)
            .map(|(_, t)| t)
            .map_err(ResolveError::message)
    }
}

/// A smooth stroke that starts and ends moving: a loop-free S with varying speed.
fn stroke(n: usize) -> Vec<Vec3> {
    (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            let a = std::f64::consts::TAU * t;
            Vec3::new(
                3.0 * t + 0.6 * a.sin(),
                1.2 * (0.5 * a).sin() * a.cos(),
                0.0,
            )
        })
        .collect()
}

fn fixtures(kind: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures")
        .join(kind);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("fixtures ship with the repository")
        .map(|e| e.expect("readable").path())
        .filter(|p| p.extension().is_some_and(|e| e == "csv"))
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with('_'))
        })
        .collect();
    files.sort();
    files
}

#[test]
fn reproduces_its_demonstration_and_positions_is_most_accurate() {
    let demo = Trajectory::new(2, stroke(400)).unwrap();
    let mut errors = vec![];
    for method in Method::ALL {
        let learned = Learner::new(DmpConfig::default(), method)
            .unwrap()
            .learn(&demo)
            .unwrap();
        // Reproduction: the DMP placed by the frame redraws the demonstration.
        for (k, p) in demo.points().iter().enumerate() {
            let s = k as f64 / 399.0;
            let back = learned.frame.to_world(learned.dmp.position(s));
            let chord = learned.frame.scale;
            assert!((back - p).norm() <= learned.fit.max * chord + 1e-12);
        }
        errors.push(learned.fit.max);
    }
    assert!(errors[0] < 2e-4, "positions: {errors:?}");
    assert!(errors.iter().all(|&e| e >= errors[0]), "{errors:?}");
}

/// The issue's target on the fixtures shipped with the repository (26 pbdlib letters and 40 UCI
/// characters): with 30 basis functions, median max error <= 0.5 % of the chord and 90th
/// percentile <= 1.5 % (demonstrations without a chord are refused, and counted).
#[test]
fn real_letters_are_reproduced_within_the_target() {
    let learner = Learner::new(DmpConfig::with_basis(30), Method::Positions).unwrap();
    let mut errors = vec![];
    let mut refused = 0;
    for f in fixtures("pbdlib").into_iter().chain(fixtures("uci")) {
        let (_, demo) = read_demonstration(&f).unwrap();
        match learner.learn(&demo) {
            Ok(l) => errors.push(l.fit.max),
            Err(Error::NoChord { .. }) => refused += 1,
            Err(e) => panic!("{}: {e}", f.display()),
        }
    }
    errors.sort_by(f64::total_cmp);
    let median = errors[errors.len() / 2];
    let p90 = errors[(errors.len() - 1) * 9 / 10];
    assert!(refused <= 5, "{refused} refused");
    assert!(median <= 0.005, "median {median}");
    assert!(p90 <= 0.015, "90th percentile {p90}");
}

#[test]
fn converges_to_the_goal_and_scales_in_time() {
    let demo = Trajectory::new(2, stroke(300)).unwrap();
    let learned = Learner::new(DmpConfig::default(), Method::Positions)
        .unwrap()
        .learn(&demo)
        .unwrap();
    let (frame, dmp) = (learned.frame, &learned.dmp);
    let goal = frame.to_world(Vec3::x());
    let chord = frame.scale;
    // At the end of the movement the rollout is within 1e-3 chord of the goal; the system keeps
    // settling as the phase (and with it the forcing term) decays, and comes to rest there.
    let run = dmp.rollout(&frame, 1.0, 1e-3, 6.0).unwrap();
    let dist = |k: usize| (run.positions[k] - goal).norm() / chord;
    assert!(dist(1000) <= 1e-3, "{}", dist(1000));
    assert!(
        dist(3000) < 1e-3 && dist(6000) < 1e-8,
        "{} {}",
        dist(3000),
        dist(6000)
    );
    assert!(run.velocities[6000].norm() / chord < 1e-7);
    // Temporal scaling: twice the duration, the same path at half the speed.
    let slow = dmp.rollout(&frame, 2.0, 2e-3, 2.0).unwrap();
    assert_eq!(slow.times.len(), 1001);
    for k in (0..=1000).step_by(50) {
        assert!((slow.positions[k] - run.positions[k]).norm() < 1e-9 * chord);
        assert!((slow.velocities[k] * 2.0 - run.velocities[k]).norm() < 1e-9 * chord);
    }
    // The world rollout is the chord-frame curve placed by the frame.
    for k in (0..=1000).step_by(100) {
        let s = k as f64 / 1000.0;
        let placed = frame.to_world(dmp.position(s));
        assert!((placed - run.positions[k]).norm() <= (dmp.goal_miss() + 1e-9) * chord);
    }
    // Off the grid too: coarser steps integrate the same system, with the first-order-hold
    // error shrinking as dt^2.
    let gap = |dt: f64| {
        let coarse = dmp.rollout(&frame, 1.0, dt, 1.0).unwrap();
        (coarse.positions[(0.5 / dt).round() as usize] - run.positions[500]).norm() / chord
    };
    let (g10, g2) = (gap(1e-2), gap(2e-3));
    assert!(g10 < 1e-3 && g2 < g10 / 10.0, "{g10} {g2}");
}

#[test]
fn the_learned_shape_does_not_depend_on_pose_or_size() {
    let base = stroke(250);
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let reference = learner
        .learn(&Trajectory::new(2, base.clone()).unwrap())
        .unwrap()
        .dmp;
    for (angle, scale, shift) in [(0.7, 0.01, [3.0, -2.0]), (-2.5, 40.0, [-100.0, 7.0])] {
        let (s, c) = f64::sin_cos(angle);
        let moved: Vec<Vec3> = base
            .iter()
            .map(|p| {
                Vec3::new(
                    scale * (c * p.x - s * p.y) + shift[0],
                    scale * (s * p.x + c * p.y) + shift[1],
                    0.0,
                )
            })
            .collect();
        let dmp = learner
            .learn(&Trajectory::new(2, moved).unwrap())
            .unwrap()
            .dmp;
        for k in 0..=100 {
            let s = k as f64 / 100.0;
            assert!((dmp.position(s) - reference.position(s)).norm() < 1e-9);
        }
    }
    // 3D: a curve out of the plane, turned about an arbitrary axis, learns the same shape.
    let helix: Vec<Vec3> = (0..300)
        .map(|k| {
            let t = k as f64 / 299.0;
            Vec3::new(
                2.0 * t,
                0.5 * (3.0 * t).sin(),
                0.4 * (1.0 - (2.5 * t).cos()),
            )
        })
        .collect();
    let turn: Mat3 = nalgebra::Rotation3::from_euler_angles(0.3, -1.2, 2.0).into_inner();
    let a = learner
        .learn(&Trajectory::new(3, helix.clone()).unwrap())
        .unwrap();
    let turned: Vec<Vec3> = helix.iter().map(|p| turn * p * 3.0).collect();
    let b = learner.learn(&Trajectory::new(3, turned).unwrap()).unwrap();
    assert_eq!(a.dmp.dim(), 3);
    assert!(a.fit.max < 1e-3, "{:?}", a.fit);
    for k in 0..=100 {
        let s = k as f64 / 100.0;
        assert!((a.dmp.position(s) - b.dmp.position(s)).norm() < 1e-9);
    }
}

#[test]
fn a_demonstration_without_a_chord_is_refused() {
    let circle: Vec<Vec3> = (0..=100)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 100.0;
            Vec3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let err = learner
        .learn(&Trajectory::new(2, circle.clone()).unwrap())
        .unwrap_err();
    assert!(
        matches!(err, Error::NoChord { chord, .. } if chord < 1e-12),
        "{err}"
    );
    assert!(err.to_string().contains("has none"), "{err}");
    // Nearly closed: 3 % of the extent is still too little, 6 % is enough.
    for (gap, ok) in [(0.03, false), (0.12, true)] {
        let mut open = circle[..100].to_vec();
        open.push(Vec3::new(1.0, -gap, 0.0));
        let frame = demonstration_frame(&Trajectory::new(2, open).unwrap());
        assert_eq!(frame.is_ok(), ok, "gap {gap}");
    }
}

#[test]
fn starting_at_rest_is_an_option() {
    let demo = Trajectory::new(2, stroke(200)).unwrap();
    let options = LearnOptions {
        start_velocity: false,
        ..LearnOptions::default()
    };
    let rest = Learner::with_options(DmpConfig::default(), options)
        .unwrap()
        .learn(&demo)
        .unwrap();
    let moving = Learner::new(DmpConfig::default(), Method::Positions)
        .unwrap()
        .learn(&demo)
        .unwrap();
    assert_eq!(rest.dmp.start_velocity(), Vec3::zeros());
    // The stroke starts at 3 + 1.2 pi chord units per unit time along x, about 6.8 / 3 in chord
    // lengths.
    let v0 = moving.dmp.start_velocity();
    assert!(
        (v0.x - (3.0 + 0.6 * std::f64::consts::TAU) / 3.0).abs() < 0.05,
        "{v0:?}"
    );
    assert!(moving.fit.max < rest.fit.max);
}

#[test]
fn ron_round_trip_is_exact() {
    let learner = Learner::new(DmpConfig::with_basis(20), Method::Positions).unwrap();
    let demos: Vec<(String, Trajectory)> = fixtures("pbdlib")
        .iter()
        .filter(|f| {
            ["S", "C", "N", "W"]
                .iter()
                .any(|l| f.ends_with(format!("{l}_demo01.csv")))
        })
        .map(|f| read_demonstration(f).unwrap())
        .collect();
    let (set, fits) = DmpSet::from_demonstrations("four", 0.04, &demos, &learner).unwrap();
    assert_eq!(fits.len(), 4);
    let text = set.to_ron();
    assert!(
        text.starts_with("(") && text.contains("source: Dmp(Weights("),
        "{text}"
    );
    let again = DmpSet::from_ron_str(&text, Path::new(".")).unwrap();
    assert_eq!(
        (again.name(), again.precision(), again.len()),
        ("four", 0.04, 4)
    );
    for i in 0..set.len() {
        assert_eq!(again.primitive_name(i), set.primitive_name(i));
        assert_eq!(again.dmp(i), set.dmp(i));
        // Bit for bit, at grid points and between them.
        assert_eq!(again.sample(i, 777), set.sample(i, 777));
    }
    assert_eq!(again.to_ron(), text);
}

#[test]
fn demonstrations_are_learned_from_files_relative_to_the_description() {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures");
    let text = r#"(
        name: "three",
        source: Dmp(Demonstrations(
            files: ["pbdlib/S_demo01.csv", "pbdlib/C_demo01.csv", "uci/a_01.csv"],
            basis: 25,
            learn: (method: Ridge),
        )),
    )"#;
    let build = |text: &str| DmpSet::from_ron_with(text, &base, &Files);
    let set = build(text).unwrap();
    assert_eq!(set.len(), 3);
    assert_eq!(set.primitive_name(2), "a_01");
    assert_eq!(set.precision(), decomp_core::DEFAULT_PRECISION);
    assert_eq!(set.dmp(0).config().basis, 25);
    let missing = build(&text.replace("uci/a_01", "uci/nope")).unwrap_err();
    assert!(
        matches!(&missing, Error::Demonstration { path, .. } if path.ends_with("nope.csv")),
        "{missing}"
    );
}

#[test]
fn bad_descriptions_name_line_and_column() {
    let cases = [
        (
            "(\n  precision: -1.0,\n  source: Dmp(Imitate(set: \"x\")))",
            2,
            "> 0",
        ),
        (
            "(\n  source: Dmp(Imitate(set: \"x\", basis: 1)))",
            2,
            "basis",
        ),
        (
            "(\n  colour: 3,\n  source: Dmp(Imitate(set: \"x\")))",
            2,
            "colour",
        ),
        (
            "(source: Dmp(Weights(primitives: [\n (name: \"a\", weights: [[1.0, inf]])])))",
            2,
            "not finite",
        ),
        ("(source: Dmp(Nothing()))", 1, "Nothing"),
        (
            "(source: Dmp(Imitate(set: \"x\",\n dynamics: (alpha_z: 0.0))))",
            2,
            "> 0",
        ),
    ];
    for (text, line, needle) in cases {
        match DmpSetSpec::from_ron_str(text) {
            Err(decomp_core::RonError {
                line: l, message, ..
            }) => {
                assert_eq!(l, line, "{text}: {message}");
                assert!(message.contains(needle), "{text}: {message}");
            }
            other => panic!("{text}: {other:?}"),
        }
    }
    // Well-formed but invalid: the set and primitive are named.
    let short = "(name: \"s\", source: Dmp(Weights(primitives: [(name: \"a\", weights: [[0.0, 0.0], [0.0]])])))";
    let e = DmpSet::from_ron_str(short, Path::new(".")).unwrap_err();
    assert!(
        e.to_string().contains("`a`") && e.to_string().contains("row 1"),
        "{e}"
    );
    let twice = "(source: Dmp(Weights(primitives: [(name: \"a\", weights: [[0.0, 0.0], [0.0, 0.0]]), (name: \"a\", weights: [[0.0, 0.0], [0.0, 0.0]])])))";
    let e = DmpSet::from_ron_str(twice, Path::new(".")).unwrap_err();
    assert!(e.to_string().contains("two primitives"), "{e}");
    // Weights whose rollout does not reach the goal.
    let far =
        "(source: Dmp(Weights(primitives: [(name: \"a\", weights: [[0.0, 5e4], [0.0, 0.0]])])))";
    let e = DmpSet::from_ron_str(far, Path::new(".")).unwrap_err();
    assert!(e.to_string().contains("from its goal"), "{e}");
    // Imitating needs a resolver; the error says which set.
    let e = DmpSet::from_ron_str(
        "(source: Dmp(Imitate(set: \"minjerk-51\")))",
        Path::new("."),
    )
    .unwrap_err();
    assert!(matches!(e, Error::Imitate { .. }), "{e}");
}

#[test]
fn a_learned_set_decomposes_what_it_was_learned_from() {
    // Two different strokes, learned; a drawing of both, turned and scaled, is read back as the
    // two DMPs in order.
    let a = stroke(200);
    let b: Vec<Vec3> = (0..200)
        .map(|k| {
            let t = std::f64::consts::PI * k as f64 / 199.0;
            Vec3::new(1.0 - t.cos(), -0.9 * t.sin(), 0.0)
        })
        .collect();
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let demos = vec![
        ("s".to_string(), Trajectory::new(2, a.clone()).unwrap()),
        ("arc".to_string(), Trajectory::new(2, b.clone()).unwrap()),
    ];
    let (set, _) = DmpSet::from_demonstrations("two", 0.025, &demos, &learner).unwrap();
    let frame = ChordFrame::between(2, Vec3::zeros(), Vec3::new(0.0, 2.0, 0.0)).unwrap();
    let end = frame.to_world(Vec3::x());
    let frame_b = ChordFrame::between(2, end, end + Vec3::new(1.5, 0.5, 0.0)).unwrap();
    let mut drawing: Vec<Vec3> = a.iter().map(|p| frame.to_world(p / 3.0)).collect();
    let chord_b = b[199].x;
    drawing.extend(b.iter().skip(1).map(|p| frame_b.to_world(p / chord_b)));
    let traj = Trajectory::new(2, drawing).unwrap();
    let result = decomp_core::decompose(&set, &traj, &decomp_core::Options::default()).unwrap();
    let names: Vec<&str> = result.segments.iter().map(|s| s.name()).collect();
    assert_eq!(names, ["s", "arc"]);
    assert_eq!(result.decomposition_points(), vec![0, 199, 398]);
    assert!(
        result.max_error < 0.1 * result.brush,
        "{}",
        result.max_error
    );
}

#[test]
fn weights_of_the_wrong_shape_are_refused() {
    let c = DmpConfig::with_basis(5);
    assert!(Dmp::from_weights(c, vec![vec![0.0; 5]]).is_err());
    assert!(Dmp::from_weights(c, vec![vec![0.0; 4], vec![0.0; 5]]).is_err());
    assert!(Dmp::from_weights(c, vec![vec![f64::NAN; 5], vec![0.0; 5]]).is_err());
    assert!(Dmp::new(c, vec![vec![0.0; 5]; 2], Vec3::new(0.0, 0.0, 1.0)).is_err());
    let frame = ChordFrame::between(2, Vec3::zeros(), Vec3::x()).unwrap();
    let dmp = Dmp::from_weights(c, vec![vec![0.0; 5]; 2]).unwrap();
    assert!(dmp.rollout(&frame, 0.0, 0.01, 1.0).is_err());
    assert!(dmp.rollout(&frame, 1.0, 1e-9, 1e3).is_err());
    assert!(dmp.rollout(&frame, 1.0, 0.01, f64::NAN).is_err());
}

#[test]
fn a_joint_space_demonstration_learns_the_shape_of_its_fold() {
    // A planar bump laid in R^7 along two joint directions: its fold loses nothing, so the DMP
    // reproduces it as it does the same bump in 2D.
    let n = 201;
    let (e1, e2) = (
        [0.5, 0.5, 0.0, 0.5, 0.0, 0.5, 0.0],
        [0.0, 0.0, 0.6, 0.0, 0.8, 0.0, 0.0],
    );
    let flat: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            [1.2 * t, 0.3 * (std::f64::consts::PI * t).sin()]
        })
        .collect();
    let rows: Vec<Vec<f64>> = flat
        .iter()
        .map(|p| (0..7).map(|j| 0.1 + p[0] * e1[j] + p[1] * e2[j]).collect())
        .collect();
    let wide = Trajectory::from_rows(&rows).unwrap();
    let learner = Learner::new(DmpConfig::default(), Method::Positions).unwrap();
    let in_7d = learner.learn(&wide).unwrap();
    let in_2d = learner.learn(&Trajectory::from_xy(&flat).unwrap()).unwrap();
    assert!(in_7d.fit.max < 1e-3, "{:?}", in_7d.fit);
    assert!((in_7d.fit.max - in_2d.fit.max).abs() < 1e-6);
    // The same shape up to the fold's side: compare the distance from the chord.
    for s in [0.25, 0.5, 0.75] {
        let (a, b) = (in_7d.dmp.position(s), in_2d.dmp.position(s));
        assert!((a.x - b.x).abs() < 1e-6 && (a.y.hypot(a.z) - b.y.abs()).abs() < 1e-6);
    }
    // Samples that leave the fold's 3D space: the fit's bound says by how much.
    let off: Vec<Vec<f64>> = rows
        .iter()
        .enumerate()
        .map(|(k, r)| {
            let mut r = r.clone();
            let t = k as f64 / (n - 1) as f64;
            r[1] += 0.05 * (3.0 * std::f64::consts::PI * t).sin();
            r[6] += 0.05 * (5.0 * std::f64::consts::PI * t).sin() * (2.0 * t - 1.0);
            r
        })
        .collect();
    let rough = learner
        .learn(&Trajectory::from_rows(&off).unwrap())
        .unwrap();
    assert!(rough.fit.max > in_7d.fit.max);
}
