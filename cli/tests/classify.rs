//! `decomp classify`: train on labelled letters, predict, and the errors.

mod common;

use common::{decomp, fixture, scratch, stderr, stdout};

#[test]
fn a_model_trained_on_letters_labels_them_and_writes_predictions() {
    let dir = scratch("classify");
    let model = dir.join("m.json");
    let m = model.to_str().unwrap();
    let o = decomp(&["classify", "train", &fixture("uci"), "--out", m]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("40 references of 20 classes, set minjerk-51"),
        "{}",
        stdout(&o)
    );
    let json = dir.join("p.json");
    let (a, h) = (fixture("uci/a_01.csv"), fixture("uci/h_02.csv"));
    let o = decomp(&[
        "classify",
        "predict",
        m,
        &a,
        &h,
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let predictions = p["predictions"].as_array().unwrap();
    // A training letter is its own nearest reference.
    assert_eq!(predictions.len(), 2);
    assert_eq!(predictions[0]["label"], "a");
    assert_eq!(predictions[1]["label"], "h");
    assert_eq!(predictions[0]["distance"], 0.0);
    assert!(predictions[0]["runner_up"].is_string());
    assert!(predictions[0]["runner_up_distance"].as_f64().unwrap() > 0.0);
    // The same model and input predict the same, run after run.
    let again = dir.join("q.json");
    decomp(&[
        "classify",
        "predict",
        m,
        &a,
        &h,
        "--json",
        again.to_str().unwrap(),
    ]);
    assert_eq!(
        std::fs::read(&json).unwrap(),
        std::fs::read(&again).unwrap()
    );
}

#[test]
fn unlabelled_data_and_foreign_models_are_refused() {
    let dir = scratch("classify-errors");
    let model = dir.join("m.json");
    // Files with no index of labels and no label in their names.
    let data = dir.join("unlabelled");
    std::fs::create_dir_all(&data).unwrap();
    for name in ["one.csv", "two.csv"] {
        std::fs::copy(fixture("uci/a_01.csv"), data.join(name)).unwrap();
    }
    let o = decomp(&[
        "classify",
        "train",
        data.to_str().unwrap(),
        "--out",
        model.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("has no label"), "{}", stderr(&o));
    assert!(!model.exists());
    let bad = dir.join("old.json");
    std::fs::write(&bad, "{\"version\": 99, \"references\": []}").unwrap();
    let o = decomp(&[
        "classify",
        "predict",
        bad.to_str().unwrap(),
        &fixture("uci/a_01.csv"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("old.json") && stderr(&o).contains("train it again"),
        "{}",
        stderr(&o)
    );
}
