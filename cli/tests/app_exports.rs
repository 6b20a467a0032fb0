//! JSON as drawing apps and data sets write it: object points with epoch-millisecond times
//! (a web signature pad's export), Quick, Draw! drawings one per line, and `[x, y, t]` arrays,
//! which are 3D unless the document or `--columns` says the third number is a time.

mod common;

use common::{decomp, fixture, result_json, scratch, stderr};

/// The samples of a fixture CSV (header x,y) as numbers.
fn samples(name: &str) -> Vec<[f64; 2]> {
    std::fs::read_to_string(fixture(name))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let (x, y) = l.split_once(',').unwrap();
            [x.parse().unwrap(), y.parse().unwrap()]
        })
        .collect()
}

fn decomposition_points(v: &serde_json::Value) -> Vec<u64> {
    v["decomposition_points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_u64().unwrap())
        .collect()
}

/// The stroke a signature pad (signature_pad 4's `toData()`) saves: its pen settings and points
/// `{"time", "x", "y", "pressure"}`, times in milliseconds since 1970.
fn signature_pad(points: &[[f64; 2]], start_ms: f64, step_ms: f64) -> serde_json::Value {
    let points: Vec<serde_json::Value> = points
        .iter()
        .enumerate()
        .map(|(k, [x, y])| {
            serde_json::json!({"time": start_ms + k as f64 * step_ms, "x": x, "y": y, "pressure": 0.5})
        })
        .collect();
    serde_json::json!({
        "penColor": "black", "dotSize": 0, "minWidth": 0.5, "maxWidth": 2.5,
        "velocityFilterWeight": 0.7, "compositeOperation": "source-over", "points": points
    })
}

#[test]
fn a_signature_pads_strokes_read_as_the_same_samples_with_their_clock() {
    let dir = scratch("signature-pad");
    let s = samples("pbdlib/S_demo01.csv");
    let path = dir.join("signature.json");
    let doc = serde_json::Value::Array(vec![signature_pad(&s, 1.734e12, 10.0)]);
    std::fs::write(&path, doc.to_string()).unwrap();
    let path = path.display().to_string();

    let o = decomp(&["decompose", &path, "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let notes = stderr(&o);
    assert!(
        notes.contains("JSON points: coordinates from `x`, `y`; time from `time`"),
        "{notes}"
    );
    assert!(
        notes.contains("times read as milliseconds (the stamps are dates; median step 10, 100 Hz)"),
        "{notes}"
    );
    let read: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let csv = result_json(&fixture("pbdlib/S_demo01.csv"), &[]);
    assert_eq!(decomposition_points(&read), decomposition_points(&csv));
    // Times in seconds, from the first stamp's date.
    let segments = read["segments"].as_array().unwrap();
    let t_end = segments.last().unwrap()["t_end"].as_f64().unwrap();
    let expected = (1.734e12 + (s.len() - 1) as f64 * 10.0) / 1000.0;
    assert!((t_end - expected).abs() < 1e-3, "{t_end} vs {expected}");
}

#[test]
fn a_quick_draw_file_reads_its_first_drawing_in_milliseconds() {
    let dir = scratch("quickdraw");
    // Two drawings of the raw format, one per line: strokes [[x...], [y...], [t...]].
    let circle: Vec<(i64, i64)> = (0..=40)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 40.0;
            (
                (120.0 + 60.0 * a.cos()) as i64,
                (120.0 + 60.0 * a.sin()) as i64,
            )
        })
        .collect();
    let xs: Vec<i64> = circle.iter().map(|p| p.0).collect();
    let ys: Vec<i64> = circle.iter().map(|p| p.1).collect();
    let ts: Vec<i64> = (0..circle.len() as i64).map(|k| 17 * k).collect();
    let line_xs: Vec<i64> = (0..20).map(|k| 60 + 6 * k).collect();
    let line_ys = vec![200; 20];
    let line_ts: Vec<i64> = (0..20).map(|k| 1500 + 16 * k).collect();
    let first = serde_json::json!({
        "word": "face", "countrycode": "US", "timestamp": "2017-03-01 20:41:36.70725 UTC",
        "recognized": true, "key_id": "5891796615823360",
        "drawing": [[xs, ys, ts], [line_xs, line_ys, line_ts]]
    });
    let second = serde_json::json!({
        "word": "face", "countrycode": "DE", "timestamp": "2017-03-02 10:00:00.0 UTC",
        "recognized": false, "key_id": "1", "drawing": [[[0, 1], [0, 1], [0, 5]]]
    });
    let path = dir.join("face.ndjson");
    std::fs::write(&path, format!("{first}\n{second}\n")).unwrap();
    let path = path.display().to_string();

    let o = decomp(&["decompose", &path, "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let notes = stderr(&o);
    for said in [
        "a Quick, Draw! drawing of \"face\": y grows downwards",
        "the file holds 2 JSON objects, one per line; the first is read",
        "times read as milliseconds (Quick, Draw!'s unit; median step 17",
    ] {
        assert!(notes.contains(said), "{said:?} not in {notes}");
    }
    let read: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let strokes = read["strokes"].as_array().expect("two strokes");
    assert_eq!(strokes.len(), 2);
    let last = strokes[1]["segments"].as_array().unwrap().last().unwrap();
    assert!((last["t_end"].as_f64().unwrap() - (1500.0 + 16.0 * 19.0) / 1000.0).abs() < 1e-9);

    // A stroke whose rows disagree is refused with its number.
    let bad = dir.join("bad.ndjson");
    std::fs::write(&bad, r#"{"word": "x", "drawing": [[[0, 1, 2], [0, 1]]]}"#).unwrap();
    let o = decomp(&["decompose", &bad.display().to_string()]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("rows have 3, 2 values"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_third_number_is_a_time_only_when_something_says_so() {
    let dir = scratch("triples");
    let points: Vec<[f64; 3]> = (0..80)
        .map(|k| {
            let a = k as f64 / 10.0;
            [a.cos(), (2.0 * a).sin(), 0.01 * k as f64]
        })
        .collect();
    let plain = dir.join("triples.json");
    std::fs::write(&plain, serde_json::to_string(&points).unwrap()).unwrap();
    let fields = dir.join("fields.json");
    let doc = serde_json::json!({"fields": ["x", "y", "t"], "points": points});
    std::fs::write(&fields, doc.to_string()).unwrap();
    let (plain, fields) = (plain.display().to_string(), fields.display().to_string());

    assert_eq!(result_json(&plain, &[])["dim"], 3);
    for (input, extra) in [
        (&fields, &[][..]),
        (&plain, &["--columns", "x=1,y=2,t=3"][..]),
    ] {
        let r = result_json(input, extra);
        assert_eq!(r["dim"], 2, "{input} {extra:?}");
        let last = r["segments"].as_array().unwrap().last().unwrap().clone();
        assert!(
            (last["t_end"].as_f64().unwrap() - 0.79).abs() < 1e-9,
            "{last}"
        );
    }

    // Object points without a y, and names given to array items, are refused with the point.
    let objects = dir.join("objects.json");
    std::fs::write(
        &objects,
        r#"[{"x": 0, "y": 0}, {"x": 1, "y": 1}, {"x": 2, "t": 2}]"#,
    )
    .unwrap();
    let o = decomp(&["decompose", &objects.display().to_string()]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("objects.json") && e.contains("point 3 has no `y`"),
        "{e}"
    );
    let o = decomp(&["decompose", &plain, "--columns", "x=px,y=py"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("give positions"), "{}", stderr(&o));
}
