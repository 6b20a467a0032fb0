//! Early recognition: the clock of a model (its references' beginnings compared with a partial
//! demonstration of as many samples) tells apart classes whose beginnings draw the same shape
//! at different speeds, the pace tells a finished movement from one under way, both are chosen
//! at training, and a stream is labelled with them as it is read.

use decomp_core::{Brush, Decomposer, Options, Sample, Stream, Trajectory};
use decomp_recognition::{Model, PACE_WEIGHTS, Progress, StreamLabels, TIME_WEIGHTS, drawn};

/// A smooth start and stop over `n` samples: s(u) = (1 - cos(pi u)) / 2.
fn ease(k: usize, n: usize) -> f64 {
    (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos()) / 2.0
}

/// A circle of radius 1 from its bottom, counter-clockwise, drawn in `n` samples at a steady
/// pace, its radius `1 + wobble` on the far side.
fn circle(n: usize, wobble: f64) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let r = 1.0 + wobble * (a / 2.0).sin();
            [r * a.sin(), -r * a.cos()]
        })
        .collect()
}

/// A circle drawn quickly, in `n` samples, then a tail to the right over 40 more.
fn tailed(n: usize, wobble: f64) -> Vec<[f64; 2]> {
    let mut points = circle(n, wobble);
    points.extend((1..=40).map(|k| [1.5 * ease(k, 40), -1.0]));
    points
}

fn trajectory(points: &[[f64; 2]]) -> Trajectory {
    Trajectory::from_xy(points).unwrap()
}

/// Slow circles first, so that a tie between shapes goes to a slow circle.
fn items() -> Vec<(String, String, Trajectory)> {
    let mut items = Vec::new();
    for (k, (n, w)) in [(115, -0.02), (120, 0.0), (125, 0.02)]
        .into_iter()
        .enumerate()
    {
        let t = trajectory(&circle(n, w));
        items.push((format!("o{k}"), "o".to_string(), t));
    }
    for (k, (n, w)) in [(38, 0.02), (40, 0.0), (42, -0.02)].into_iter().enumerate() {
        let t = trajectory(&tailed(n, w));
        items.push((format!("q{k}"), "tailed".to_string(), t));
    }
    items
}

#[test]
fn the_clock_tells_a_quick_half_circle_from_a_slow_one() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let options = Options::default();
    let model = Model::train(&set, &options, &items()).unwrap();
    // The references' own beginnings ask for the clock: half of a quick circle draws what
    // half of a slow one does.
    assert!(model.time_weight > 0.0, "{}", model.time_weight);
    assert!(TIME_WEIGHTS.contains(&model.time_weight));
    let shapes_alone = Model {
        time_weight: 0.0,
        length_weight: 0.0,
        pace_weight: 0.0,
        ..model.clone()
    };
    let d = Decomposer::new(&set).unwrap().options(options);
    // The first half of a new quick circle: the shape of half of a slow one, but drawn in as
    // many samples as half of a quick one.
    let begun = trajectory(&tailed(41, 0.01)[..21]);
    let r = d.decompose(&begun).unwrap();
    let c = drawn(&set, &r);
    assert_eq!(
        model
            .nearest_partial(&c, &Progress::of(&begun))
            .unwrap()
            .label,
        "tailed"
    );
    assert_eq!(
        shapes_alone
            .nearest_partial(&c, &Progress::of(&begun))
            .unwrap()
            .label,
        "o"
    );
    // Whole, each is its class.
    for (points, label) in [(circle(118, 0.01), "o"), (tailed(41, 0.01), "tailed")] {
        let t = trajectory(&points);
        let p = model.predict_partial_with(&d, &t, 1.0).unwrap();
        assert_eq!(p.label, label);
    }
    // The model keeps its clock through its file.
    let again = Model::from_json(&model.to_json()).unwrap();
    assert_eq!(again, model);
}

#[test]
fn a_stream_is_labelled_before_its_movement_ends() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let model = Model::train(&set, &Options::default(), &items()).unwrap();
    let points = tailed(41, 0.01);
    let options = Options::default().brush(Brush::DrawingArea(2.5));
    let mut stream = Stream::new(&set, options).unwrap();
    let mut labels = StreamLabels::new(model);
    let mut said = Vec::new();
    for p in &points {
        let finals = stream.push(&Sample::at(p)).unwrap();
        labels.observe(p);
        if let Some(p) = labels.update(&stream, &finals).unwrap() {
            said.push((stream.samples(), p.label));
        }
    }
    let (rest, _) = stream.finish().unwrap();
    labels.finished(&set, &rest).unwrap();
    // Before the circle is closed (sample 42) the stream has said what it is.
    let early = said
        .iter()
        .rev()
        .find(|(at, _)| *at <= 42)
        .map(|s| s.1.as_str());
    assert_eq!(early, Some("tailed"), "{said:?}");
    assert_eq!(labels.last().unwrap().unwrap().label, "tailed");
}

/// An arc of `turn` turns of the circle of radius `radius` from its bottom, counter-clockwise,
/// over `n` samples that start and stop at rest ([`ease`]).
fn eased_arc(n: usize, turn: f64, radius: f64) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|k| {
            let a = std::f64::consts::TAU * turn * ease(k, n);
            [radius * a.sin(), -radius * a.cos()]
        })
        .collect()
}

#[test]
fn the_pace_tells_a_finished_arc_from_one_under_way() {
    // A half circle drawn to a stop in 60 samples ("c"), and a whole circle in 120 ("o"): the
    // o's first half draws the same shape, in as many samples, along as long a path - but at
    // full speed where the c comes to rest.
    let mut items = Vec::new();
    for (k, r) in [0.98, 1.0, 1.02].into_iter().enumerate() {
        let c = trajectory(&eased_arc(60, 0.5, r));
        items.push((format!("c{k}"), "c".to_string(), c));
    }
    for (k, r) in [0.98, 1.0, 1.02].into_iter().enumerate() {
        let o = trajectory(&eased_arc(120, 1.0, r));
        items.push((format!("o{k}"), "o".to_string(), o));
    }
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let options = Options::default();
    let model = Model::train(&set, &options, &items).unwrap();
    assert!(model.pace_weight > 0.0, "{model:?}");
    assert!(PACE_WEIGHTS.contains(&model.pace_weight));
    let without_pace = Model {
        pace_weight: 0.0,
        ..model.clone()
    };
    let d = Decomposer::new(&set).unwrap().options(options);
    let label = |m: &Model, points: &[[f64; 2]]| {
        let t = trajectory(points);
        let r = d.decompose(&t).unwrap();
        m.nearest_partial(&drawn(&set, &r), &Progress::of(&t))
            .unwrap()
            .label
    };
    // Half of a new o, still under way, and a new c come to rest.
    let half_o = &eased_arc(120, 1.0, 1.01)[..=60];
    let whole_c = eased_arc(60, 0.5, 1.01);
    assert_eq!(label(&model, half_o), "o");
    assert_eq!(label(&model, &whole_c), "c");
    // Without the pace one of the two is taken for the other.
    assert!(
        label(&without_pace, half_o) != "o" || label(&without_pace, &whole_c) != "c",
        "{model:?}"
    );
}
