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
    // A drawing of two strokes is not labelled by its first alone.
    let good = dir.join("good.json");
    let o = decomp(&[
        "classify",
        "train",
        &fixture("uci"),
        "--out",
        good.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let two = dir.join("two.csv");
    std::fs::write(
        &two,
        "x,y\r\n0,0\r\n1,1\r\n2,0\r\n\r\n5,5\r\n6,6\r\n7,5\r\n",
    )
    .unwrap();
    let o = decomp(&[
        "classify",
        "predict",
        good.to_str().unwrap(),
        two.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("two.csv: 2 strokes"), "{}", stderr(&o));
}

fn recognition(args: &[&str]) -> serde_json::Value {
    // A folder per call: tests run in parallel, and `scratch` empties the folder it makes.
    let tag: String = args
        .join("_")
        .chars()
        .filter(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    let dir = scratch(&format!("eval-classify-{tag}"));
    let json = dir.join("r.json");
    let mut all = vec!["eval", "--classify"];
    all.extend_from_slice(args);
    all.extend(["--json", json.to_str().unwrap()]);
    let o = decomp(&all);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("| symbols, drawn curve DTW | minjerk-7 | refined |"));
    serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap()
}

#[test]
fn eval_classify_partial_reports_early_recognition_beside_the_told_baseline() {
    let uci = fixture("uci");
    let r = recognition(&[&uci, "--sets", "minjerk-7", "--partial", "0.5,1"]);
    let rows = r["rows"].as_array().unwrap();
    let early: Vec<(&str, f64)> = rows
        .iter()
        .filter(|r| r.get("fraction").is_some())
        .map(|r| {
            (
                r["method"].as_str().unwrap(),
                r["fraction"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        early,
        [
            ("raw-dtw-told-fraction", 0.5),
            ("raw-dtw-told-fraction", 1.0),
            ("symbols-beginnings", 0.5),
            ("symbols-beginnings", 1.0)
        ]
    );
    // The whole-demonstration rows keep no fraction; the told baseline at 1 is raw DTW.
    assert_eq!(
        rows.iter().filter(|r| r.get("fraction").is_none()).count(),
        4
    );
    let told_whole = rows
        .iter()
        .find(|r| r["method"] == "raw-dtw-told-fraction" && r["fraction"] == 1.0)
        .unwrap();
    assert_eq!(told_whole["accuracy"], rows[1]["accuracy"]);
    for row in rows.iter().filter(|r| r.get("fraction").is_some()) {
        let a = row["accuracy"].as_f64().unwrap();
        // Leave-one-out over 40 letters of 20 classes: whole letters, far above chance.
        assert!((a * 40.0 - (a * 40.0).round()).abs() < 1e-9, "{row}");
        assert!(a > 0.2, "{row}");
    }
    for bad in ["0", "1.5"] {
        let o = decomp(&["eval", &uci, "--classify", "--partial", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(stderr(&o).contains("(0, 1]"), "{}", stderr(&o));
    }
    let o = decomp(&["eval", &uci, "--partial", "0.5"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--classify"), "{}", stderr(&o));
}

#[test]
fn eval_classify_reports_the_symbols_beside_the_raw_baselines() {
    let uci = fixture("uci");
    let r = recognition(&[&uci, "--sets", "minjerk-7", "--add-noise", "0.01"]);
    let rows = r["rows"].as_array().unwrap();
    let methods: Vec<&str> = rows.iter().map(|r| r["method"].as_str().unwrap()).collect();
    assert_eq!(
        methods,
        ["raw-euclidean", "raw-dtw", "symbols-dtw", "symbols-edit"]
    );
    for row in rows {
        // Two letters of each of 20 classes: each is classified among the other 39.
        assert_eq!(row["protocol"], "leave-one-out");
        assert_eq!(
            (row["references"].as_u64(), row["queries"].as_u64()),
            (Some(40), Some(40))
        );
        let (a, n) = (
            row["accuracy"].as_f64().unwrap(),
            row["accuracy_noisy"].as_f64().unwrap(),
        );
        // With one other letter per class to find, far better than chance (1/20), with and
        // without noise; accuracies are whole letters of 40.
        assert!(a > 0.25 && n > 0.25, "{row}");
        assert!((a * 40.0 - (a * 40.0).round()).abs() < 1e-9, "{row}");
        // The accuracy lies inside its 95 % interval, which is not degenerate with 40 letters.
        let (lo, hi) = (
            row["accuracy_interval"][0].as_f64().unwrap(),
            row["accuracy_interval"][1].as_f64().unwrap(),
        );
        assert!(lo < a && a < hi && hi - lo > 0.1, "{row}");
        // The mistakes listed are the ones the accuracy counts.
        let wrong: u64 = row["confusions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c[2].as_u64().unwrap())
            .sum();
        assert_eq!(wrong, 40 - (a * 40.0).round() as u64, "{row}");
    }
    // The drawn-curve DTW is the classifier `decomp classify` uses: its leave-one-out accuracy
    // is what training on 39 letters and predicting the 40th gives.
    let symbols = &rows[2];
    let dir = scratch("eval-classify-loo");
    let letters: Vec<std::path::PathBuf> = std::fs::read_dir(&uci)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "csv") && !p.ends_with("_index.csv"))
        .collect();
    let mut right = 0;
    let mut sorted = letters.clone();
    sorted.sort();
    for (k, held) in sorted.iter().enumerate().take(6) {
        let train = dir.join(format!("train{k}"));
        std::fs::create_dir_all(&train).unwrap();
        for l in sorted.iter().filter(|l| *l != held) {
            std::fs::copy(l, train.join(l.file_name().unwrap())).unwrap();
        }
        let m = dir.join(format!("m{k}.json"));
        let o = decomp(&[
            "classify",
            "train",
            train.to_str().unwrap(),
            "--set",
            "minjerk-7",
            "--out",
            m.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let o = decomp(&[
            "classify",
            "predict",
            m.to_str().unwrap(),
            held.to_str().unwrap(),
            "--json",
            "-",
        ]);
        let p: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        let label = held
            .file_name()
            .unwrap()
            .to_str()
            .unwrap()
            .split('_')
            .next()
            .unwrap();
        right += usize::from(p["predictions"][0]["label"] == label);
    }
    // The first six letters alone cannot give the whole accuracy, but they bound it.
    let wrong_elsewhere = 40 - (symbols["accuracy"].as_f64().unwrap() * 40.0).round() as usize;
    assert!(
        6 - right <= wrong_elsewhere,
        "{right} of 6 right, {symbols}"
    );
}

#[test]
fn eval_classify_is_the_same_for_any_thread_count_and_splits_on_request() {
    let uci = fixture("uci");
    let strip = |mut v: serde_json::Value| {
        for row in v["rows"].as_array_mut().unwrap() {
            row["ms_per_query"] = serde_json::Value::Null;
        }
        v
    };
    let one = strip(recognition(&[&uci, "--sets", "minjerk-7", "--jobs", "1"]));
    let two = strip(recognition(&[&uci, "--sets", "minjerk-7", "--jobs", "2"]));
    assert_eq!(one, two);
    let held = recognition(&[&uci, "--sets", "minjerk-7", "--train-fraction", "0.5"]);
    for row in held["rows"].as_array().unwrap() {
        assert_eq!(row["protocol"], "held out");
        assert_eq!(
            (row["references"].as_u64(), row["queries"].as_u64()),
            (Some(20), Some(20))
        );
        assert!(row["accuracy_noisy"].is_null());
    }
}

#[test]
fn eval_classify_refuses_what_it_cannot_do() {
    let dir = scratch("eval-classify-errors");
    let data = dir.join("unlabelled");
    std::fs::create_dir_all(&data).unwrap();
    for name in ["one.csv", "two.csv"] {
        std::fs::copy(fixture("uci/a_01.csv"), data.join(name)).unwrap();
    }
    let o = decomp(&["eval", "--classify", data.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("has no label"), "{}", stderr(&o));
    let uci = fixture("uci");
    // Noise is for the demonstrations being classified.
    let o = decomp(&["eval", &uci, "--add-noise", "0.01"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--classify"), "{}", stderr(&o));
    let o = decomp(&["eval", &uci, "--classify", "--add-noise", "-1"]);
    assert_eq!(o.status.code(), Some(2));
    let svg = dir.join("p.svg");
    let o = decomp(&["eval", &uci, "--classify", "--plot", svg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--plot"), "{}", stderr(&o));
    assert!(!svg.exists());
}

#[test]
fn models_and_predictions_are_the_same_for_any_number_of_jobs() {
    let dir = scratch("classify-jobs");
    let uci = fixture("uci");
    let mut outputs = Vec::new();
    for jobs in ["1", "2", "3"] {
        let m = dir.join(format!("m{jobs}.json"));
        let p = dir.join(format!("p{jobs}.json"));
        let o = decomp(&[
            "classify",
            "train",
            &uci,
            "--set",
            "minjerk-7",
            "--jobs",
            jobs,
            "--out",
            m.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let o = decomp(&[
            "classify",
            "predict",
            m.to_str().unwrap(),
            &uci,
            "--jobs",
            jobs,
            "--json",
            p.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        outputs.push((std::fs::read(&m).unwrap(), std::fs::read(&p).unwrap()));
    }
    assert!(outputs.windows(2).all(|w| w[0] == w[1]));
    let o = decomp(&[
        "classify",
        "train",
        &uci,
        "--jobs",
        "0",
        "--out",
        dir.join("z.json").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--jobs"), "{}", stderr(&o));
}

#[test]
fn classify_test_judges_a_model_on_data_it_was_not_trained_on() {
    let dir = scratch("classify-test");
    let (train, test) = (dir.join("train"), dir.join("test"));
    for d in [&train, &test] {
        std::fs::create_dir_all(d).unwrap();
    }
    // The first letter of each class to train on, the second to test on.
    for entry in std::fs::read_dir(fixture("uci")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        if name.ends_with("_01.csv") {
            std::fs::copy(&path, train.join(&name)).unwrap();
        } else if name.ends_with("_02.csv") {
            std::fs::copy(&path, test.join(&name)).unwrap();
        }
    }
    let model = dir.join("m.json");
    let o = decomp(&[
        "classify",
        "train",
        train.to_str().unwrap(),
        "--out",
        model.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let report = dir.join("r.json");
    let o = decomp(&[
        "classify",
        "test",
        model.to_str().unwrap(),
        test.to_str().unwrap(),
        "--json",
        report.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let (right, total) = (r["right"].as_u64().unwrap(), r["total"].as_u64().unwrap());
    assert_eq!(total, 20);
    assert!(
        stdout(&o).starts_with(&format!("{right} of 20 right")),
        "{}",
        stdout(&o)
    );
    let predictions = r["predictions"].as_array().unwrap();
    let agree = predictions
        .iter()
        .filter(|p| p["label"] == p["truth"])
        .count() as u64;
    let wrong: u64 = r["confusions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c[2].as_u64().unwrap())
        .sum();
    assert_eq!((agree, wrong), (right, total - right));
    // One reference per class: far better than chance (1 in 20).
    assert!(right >= 8, "{right} of 20");
    // The same as predicting each file.
    let one = &predictions[0];
    let o = decomp(&[
        "classify",
        "predict",
        model.to_str().unwrap(),
        one["file"].as_str().unwrap(),
        "--json",
        "-",
    ]);
    let p: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(p["predictions"][0]["label"], one["label"]);
    assert_eq!(p["predictions"][0]["distance"], one["distance"]);
    // Unlabelled data is refused.
    let bare = dir.join("bare");
    std::fs::create_dir_all(&bare).unwrap();
    std::fs::copy(fixture("uci/a_01.csv"), bare.join("one.csv")).unwrap();
    std::fs::copy(fixture("uci/a_02.csv"), bare.join("two.csv")).unwrap();
    let o = decomp(&[
        "classify",
        "test",
        model.to_str().unwrap(),
        bare.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("has no label"), "{}", stderr(&o));
}

/// The fixture's letters written by a 7-joint arm: each (x, y) laid into R^7 by one fixed
/// orthonormal pair of directions plus a fixed offset, as headerless rows of 7 numbers, with
/// the fixture's `_index.csv`.
fn letters_in_joint_space(dir: &std::path::Path) {
    let u = [0.5, -0.5, 0.5, 0.0, 0.0, -0.5, 0.0];
    let v = [0.0, 0.0, 0.0, 0.6, 0.8, 0.0, 0.0];
    let offset = [0.1, -0.4, 1.2, 0.3, 0.0, 0.7, -1.5];
    std::fs::create_dir_all(dir).unwrap();
    let src = std::path::PathBuf::from(fixture("uci"));
    std::fs::copy(src.join("_index.csv"), dir.join("_index.csv")).unwrap();
    for entry in std::fs::read_dir(&src).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        if name.starts_with('_') {
            continue;
        }
        let mut out = String::new();
        for line in std::fs::read_to_string(&path).unwrap().lines().skip(1) {
            let xy: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            let row: Vec<String> = (0..7)
                .map(|i| format!("{:.6}", offset[i] + xy[0] * u[i] + xy[1] * v[i]))
                .collect();
            out += &(row.join(",") + "\n");
        }
        std::fs::write(dir.join(name), out).unwrap();
    }
}

#[test]
fn joint_space_letters_are_classified_as_their_plane_copies() {
    let dir = scratch("classify-joint-space");
    let arm = dir.join("arm");
    letters_in_joint_space(&arm);
    let (model, plane_model) = (dir.join("m.json"), dir.join("plane.json"));
    let o = decomp(&[
        "classify",
        "train",
        arm.to_str().unwrap(),
        "--out",
        model.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("40 references of 20 classes"),
        "{}",
        stdout(&o)
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&model).unwrap()).unwrap();
    assert_eq!(
        m["references"][0]["descriptor"][0]
            .as_array()
            .unwrap()
            .len(),
        7
    );
    // Each arm letter is its own nearest reference, labelled as in the plane.
    let o = decomp(&[
        "classify",
        "predict",
        model.to_str().unwrap(),
        arm.join("a_01.csv").to_str().unwrap(),
        arm.join("h_02.csv").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<String> = stdout(&o).lines().map(str::to_string).collect();
    assert!(
        lines
            .iter()
            .any(|l| l.contains("a_01.csv") && l.contains(" a ")),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.contains("h_02.csv") && l.contains(" h ")),
        "{lines:?}"
    );
    // A plane model refuses the arm's letters, naming the dimensions.
    let o = decomp(&[
        "classify",
        "train",
        &fixture("uci"),
        "--out",
        plane_model.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = decomp(&[
        "classify",
        "test",
        plane_model.to_str().unwrap(),
        arm.to_str().unwrap(),
    ]);
    assert_ne!(o.status.code(), Some(0));
    assert!(
        stderr(&o).contains("7 coordinates a sample; the model reads 2D and 3D"),
        "{}",
        stderr(&o)
    );
    // Leave-one-out in R^7 gives the plane's accuracies.
    let (arm_rows, plane_rows) = (
        recognition(&[arm.to_str().unwrap(), "--sets", "minjerk-7"]),
        recognition(&[&fixture("uci"), "--sets", "minjerk-7"]),
    );
    let accuracies = |v: &serde_json::Value| -> Vec<(String, f64)> {
        v["rows"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| (r["method"].to_string(), r["accuracy"].as_f64().unwrap()))
            .collect()
    };
    let (a, p) = (accuracies(&arm_rows), accuracies(&plane_rows));
    assert_eq!(a.len(), p.len());
    for ((method, x), (_, y)) in a.iter().zip(&p) {
        assert!(
            (x - y).abs() <= 1.0 / 40.0 + 1e-12,
            "{method}: {x} in R^7, {y} in 2D"
        );
    }
}

#[test]
fn classify_predict_partial_labels_the_beginnings_of_inputs() {
    let dir = scratch("classify-partial");
    let model = dir.join("m.json");
    let m = model.to_str().unwrap();
    let o = decomp(&["classify", "train", &fixture("uci"), "--out", m]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json = dir.join("p.json");
    let (a, h) = (fixture("uci/a_01.csv"), fixture("uci/h_02.csv"));
    let o = decomp(&[
        "classify",
        "predict",
        m,
        &a,
        &h,
        "--partial",
        "0.7",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let predictions = p["predictions"].as_array().unwrap();
    assert_eq!(predictions.len(), 2);
    assert!(predictions.iter().all(|p| p["label"].is_string()));
    // The whole input against the references' beginnings: a training letter is still its own
    // nearest reference (its whole descriptor is one of the beginnings).
    let o = decomp(&["classify", "predict", m, &h, "--partial", "1"]);
    assert!(stdout(&o).contains(": h (distance 0.000"), "{}", stdout(&o));
    for bad in ["0", "1.5", "-0.2"] {
        let o = decomp(&["classify", "predict", m, &a, "--partial", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(stderr(&o).contains("--partial"), "{}", stderr(&o));
    }
}

#[test]
fn classify_predict_rejects_what_is_near_no_class() {
    let dir = scratch("classify-reject");
    let model = dir.join("m.json");
    let m = model.to_str().unwrap();
    let o = decomp(&["classify", "train", &fixture("uci"), "--out", m]);
    assert!(o.status.success(), "{}", stderr(&o));
    // A scribble: a zigzag of twelve strokes, no letter.
    let scribble = dir.join("scribble.csv");
    let mut text = String::from("x,y\n");
    for k in 0..=240 {
        let u = k as f64 / 240.0;
        let tooth = (12.0 * u).fract();
        text += &format!("{},{}\n", 3.0 * u, (tooth - 0.5).abs());
    }
    std::fs::write(&scribble, text).unwrap();
    let s = scribble.to_str().unwrap();
    let predict = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["classify", "predict", m, s, "--json", "-"];
        args.extend_from_slice(extra);
        let o = decomp(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["predictions"][0].clone()
    };
    let plain = predict(&[]);
    let (label, distance) = (plain["label"].clone(), plain["distance"].as_f64().unwrap());
    assert!(plain.get("nearest").is_none(), "{plain}");
    // Beyond the threshold: unknown, naming the nearest; within it: the label as before.
    let below = (distance / 2.0).to_string();
    let rejected = predict(&["--reject", &below]);
    assert_eq!(rejected["label"], "unknown", "{rejected}");
    assert_eq!(rejected["nearest"], label, "{rejected}");
    let above = (distance * 2.0).to_string();
    assert_eq!(predict(&["--reject", &above])["label"], label);
    let o = decomp(&["classify", "predict", m, s, "--reject", "-1"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn classify_predict_scores_inputs_against_the_models_reach() {
    let dir = scratch("classify-reject-score");
    // Five letters of each of the 20 UCI classes (the shipped folder) to train on, the sixth
    // of each held out.
    let data = format!("{}/../data/uci_chartraj", env!("CARGO_MANIFEST_DIR"));
    let train = dir.join("train");
    std::fs::create_dir_all(&train).unwrap();
    let mut held_out = Vec::new();
    for entry in std::fs::read_dir(&data).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        match name.rsplit_once('_').map(|(_, n)| n) {
            Some("01.csv" | "02.csv" | "03.csv" | "04.csv" | "05.csv") => {
                std::fs::copy(format!("{data}/{name}"), train.join(&name)).unwrap();
            }
            Some("06.csv") => held_out.push(format!("{data}/{name}")),
            _ => {}
        }
    }
    held_out.sort();
    assert_eq!(held_out.len(), 20);
    let model = dir.join("m.json");
    let m = model.to_str().unwrap();
    let o = decomp(&["classify", "train", train.to_str().unwrap(), "--out", m]);
    assert!(o.status.success(), "{}", stderr(&o));
    let scribble = dir.join("scribble.csv");
    let mut text = String::from("x,y\n");
    for k in 0..=240 {
        let u = k as f64 / 240.0;
        text += &format!("{},{}\n", 3.0 * u, ((12.0 * u).fract() - 0.5).abs());
    }
    std::fs::write(&scribble, text).unwrap();
    let mut args = vec!["classify", "predict", m, scribble.to_str().unwrap()];
    args.extend(held_out.iter().map(String::as_str));
    args.extend(["--reject-score", "2", "--json", "-"]);
    let o = decomp(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let p = v["predictions"].as_array().unwrap();
    // One reach for the model: every score is its distance over the same number.
    let reach = p[0]["distance"].as_f64().unwrap() / p[0]["score"].as_f64().unwrap();
    for q in p {
        let (d, s) = (
            q["distance"].as_f64().unwrap(),
            q["score"].as_f64().unwrap(),
        );
        assert!((d / s - reach).abs() < 1e-9 * reach, "{q}");
        // Rejected exactly when the score is beyond the threshold, naming the nearest label.
        assert_eq!(q["label"] == "unknown", s > 2.0, "{q}");
        assert_eq!(q.get("nearest").is_some(), s > 2.0, "{q}");
    }
    assert_eq!(p[0]["label"], "unknown", "the scribble: {}", p[0]);
    // The held-out letters are mostly kept, with their own label (measured on all 100
    // held-out letters: 99 kept at a score of 2; the guide's `classify` page).
    let kept_right = p[1..]
        .iter()
        .filter(|q| {
            let file = q["file"].as_str().unwrap();
            let truth = file.rsplit('/').next().unwrap().split('_').next().unwrap();
            q["label"] == truth
        })
        .count();
    assert!(
        kept_right >= 18,
        "{kept_right} of 20 letters kept and right: {p:?}"
    );
    assert!(
        stderr(&o).contains("beyond --reject-score; nearest"),
        "{}",
        stderr(&o)
    );
    // A model with one reference a class has no reach: refused, naming the model.
    let single = dir.join("single");
    std::fs::create_dir_all(&single).unwrap();
    for n in ["a_01", "b_01"] {
        std::fs::copy(
            fixture(&format!("uci/{n}.csv")),
            single.join(format!("{n}.csv")),
        )
        .unwrap();
    }
    let one = dir.join("one.json");
    let o = decomp(&[
        "classify",
        "train",
        single.to_str().unwrap(),
        "--out",
        one.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = decomp(&[
        "classify",
        "predict",
        one.to_str().unwrap(),
        &held_out[0],
        "--reject-score",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("one.json") && stderr(&o).contains("two references"),
        "{}",
        stderr(&o)
    );
    // Both thresholds at once are refused by the parser.
    let o = decomp(&[
        "classify",
        "predict",
        m,
        &held_out[0],
        "--reject",
        "1",
        "--reject-score",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}
