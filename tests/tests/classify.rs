//! The classifier from the decomposition: a model round trip, determinism, classes that differ
//! only in the order of their primitives, and its errors.

use decomp_core::{Options, Trajectory, Vec3};
use decomp_eval::Dataset;
use decomp_recognition::{MODEL_VERSION, Model};
use decomp_tests::chain;

fn fixtures() -> Vec<(String, String, Trajectory)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/uci");
    let data = Dataset::load(&dir).unwrap();
    data.items
        .into_iter()
        .map(|i| (i.name, i.label.unwrap(), i.trajectory))
        .collect()
}

#[test]
fn a_model_round_trip_predicts_the_same_and_threads_change_nothing() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let items = fixtures();
    let (train, test): (Vec<_>, Vec<_>) = items
        .iter()
        .cloned()
        .enumerate()
        .partition(|(k, _)| k % 2 == 0);
    let train: Vec<_> = train.into_iter().map(|(_, i)| i).collect();
    let model = Model::train(&set, &Options::default(), &train).unwrap();
    let json = model.to_json();
    let again = Model::from_json(&json).unwrap();
    assert_eq!(again, model);
    for (_, (name, _, t)) in &test {
        assert_eq!(
            model.predict(&set, t).unwrap(),
            again.predict(&set, t).unwrap(),
            "{name}"
        );
    }
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let m = pool.install(|| Model::train(&set, &Options::default(), &train).unwrap());
        assert_eq!(m.to_json(), json, "{threads} threads");
    }
    // Every training demonstration is its own nearest reference.
    for (name, label, t) in &train {
        let p = model.predict(&set, t).unwrap();
        assert_eq!((&p.label, p.distance), (label, 0.0), "{name}");
    }
}

#[test]
fn classes_that_differ_only_in_the_order_of_their_primitives_are_told_apart() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    // Class "pq": primitive 12 then 37; class "qp": 37 then 12; the same chords.
    let draw = |first: usize, second: usize, angle: f64, scale: f64| -> Trajectory {
        let (s, c) = angle.sin_cos();
        let chord = |v: [f64; 2]| [scale * (c * v[0] - s * v[1]), scale * (s * v[0] + c * v[1])];
        let parts = [(first, chord([1.0, 0.3])), (second, chord([0.4, -1.0]))];
        chain(&set, [0.0, 0.0], &parts, 80).0
    };
    let mut train = vec![];
    for k in 0..3 {
        let (a, s) = (0.2 * k as f64, 1.0 + 0.5 * k as f64);
        train.push((format!("pq{k}"), "pq".to_string(), draw(12, 37, a, s)));
        train.push((format!("qp{k}"), "qp".to_string(), draw(37, 12, a, s)));
    }
    let model = Model::train(&set, &Options::default(), &train).unwrap();
    // Other sizes and headings between the trained ones (descriptors are not rotation
    // invariant: handwriting has an up).
    for k in 0..4 {
        let (a, s) = (0.05 + 0.1 * k as f64, 0.3 + k as f64);
        let p = model.predict(&set, &draw(12, 37, a, s)).unwrap();
        assert_eq!(p.label, "pq", "{p:?}");
        assert_eq!(p.runner_up.as_ref().map(|r| r.0.as_str()), Some("qp"));
        assert_eq!(
            model.predict(&set, &draw(37, 12, a, s)).unwrap().label,
            "qp"
        );
    }
}

#[test]
fn bad_training_data_and_foreign_models_are_clear_errors() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let e = Model::train(&set, &Options::default(), &[]).unwrap_err();
    assert!(e.to_string().contains("no labelled demonstration"), "{e}");
    let t = Trajectory::new(2, vec![Vec3::zeros(), Vec3::x(), Vec3::new(2.0, 1.0, 0.0)]).unwrap();
    let e = Model::train(
        &set,
        &Options::default(),
        &[("a.csv".into(), " ".into(), t.clone())],
    )
    .unwrap_err();
    assert!(e.to_string().contains("a.csv has an empty label"), "{e}");
    let model = Model::train(
        &set,
        &Options::default(),
        &[("a.csv".into(), "a".into(), t.clone())],
    )
    .unwrap();
    let other = model.to_json().replace(
        &format!("\"version\": {MODEL_VERSION}"),
        &format!("\"version\": {}", MODEL_VERSION + 1),
    );
    let e = Model::from_json(&other).unwrap_err();
    assert!(e.to_string().contains("train it again"), "{e}");
    // The cues of early recognition are checked too.
    let mut bad = model.clone();
    bad.references[0].pace = vec![-1.0; decomp_recognition::DESCRIPTOR_POINTS];
    let e = Model::from_json(&bad.to_json()).unwrap_err();
    assert!(e.to_string().contains("`pace`"), "{e}");
    let mut bad = model.clone();
    bad.pace_weight = -1.0;
    let e = Model::from_json(&bad.to_json()).unwrap_err();
    assert!(e.to_string().contains("`pace_weight` is -1"), "{e}");
    let e = Model::from_json("{\"points\": []}").unwrap_err();
    assert!(
        e.to_string().contains("not a decomp classifier model"),
        "{e}"
    );
    let big = primitives_minjerk::builtin("minjerk-51").unwrap();
    let e = model.predict(&big, &t).unwrap_err();
    assert!(
        e.to_string().contains("trained with set `minjerk-7`"),
        "{e}"
    );
}

#[test]
fn the_pruned_search_finds_what_comparing_every_reference_finds() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let items = fixtures();
    let model = Model::train(&set, &Options::default(), &items).unwrap();
    let d = decomp_core::Decomposer::new(&set).unwrap();
    for (k, (name, _, t)) in items.iter().enumerate() {
        // Leave the item out, as a new demonstration would be.
        let mut others = model.clone();
        others.references.remove(k);
        let r = d.decompose(t).unwrap();
        let query = decomp_recognition::descriptor(&decomp_recognition::drawn(&set, &r));
        let p = others.nearest(&query).unwrap();
        let mut all: Vec<(f64, &str)> = others
            .references
            .iter()
            .map(|r| {
                (
                    decomp_recognition::dtw(&query, &r.descriptor, others.band),
                    r.label.as_str(),
                )
            })
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(
            (p.label.as_str(), p.distance),
            (all[0].1, all[0].0),
            "{name}"
        );
        let second = all.iter().find(|(_, l)| *l != all[0].1).unwrap();
        assert_eq!(
            p.runner_up,
            Some((second.1.to_string(), second.0)),
            "{name}"
        );
    }
}
