//! Files as apps, robots and data sets write them: JSON object points with epoch-millisecond
//! times (a web signature pad's export), Quick, Draw! drawings one per line, `[x, y, t]` arrays
//! (3D unless the document or `--columns` says the third number is a time), and one robot pose
//! log as ROS 1's `rostopic echo -p`, a ROS 2 bag read into pandas and bagpy write it.

mod common;

use common::{decomp, fixture, result_json, scratch, stderr, stdout};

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
fn a_quick_draw_file_reads_in_milliseconds_and_batch_reads_each_drawing() {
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

    // `batch` reads each drawing as an input of its own, named by its line; a line that is not
    // a drawing fails alone, named so, and the others are read.
    let mixed = dir.join("drawings").join("faces.ndjson");
    std::fs::create_dir_all(mixed.parent().unwrap()).unwrap();
    std::fs::write(&mixed, format!("{first}\n\n{first}\n{{\"drawing\": 3}}\n")).unwrap();
    let out = dir.join("faces-out");
    let o = decomp(&[
        "batch",
        &dir.join("drawings").display().to_string(),
        "--out",
        &out.display().to_string(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    for name in ["faces-1.json", "faces-3.json"] {
        let r: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join(name)).unwrap()).unwrap();
        assert_eq!(r["strokes"].as_array().unwrap().len(), 2, "{name}");
    }
    assert!(!out.join("faces-4.json").exists());
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let rows: Vec<&str> = summary.lines().skip(1).collect();
    assert_eq!(rows.len(), 3, "{summary}");
    assert!(
        rows.iter().any(|r| r.contains("faces.ndjson:1,ok")),
        "{summary}"
    );
    assert!(
        rows.iter().any(|r| r.contains("faces.ndjson:3,ok")),
        "{summary}"
    );
    assert!(
        rows.iter().any(|r| r.contains("faces.ndjson:4,failed")),
        "{summary}"
    );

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

/// One PoseStamped log, 500 samples at 200 Hz from `start_ns`, written by three tools:
/// `rostopic echo -p` (`%time` and `field.header.stamp` in nanoseconds), a ROS 2 bag read into
/// pandas and saved with `to_csv` (an unnamed index column, `header.stamp.sec` and
/// `header.stamp.nanosec`), and bagpy (`Time` in seconds, `header.stamp.secs` and `.nsecs`).
fn pose_logs(start_ns: u64) -> [(&'static str, String); 3] {
    let pose = |k: u64| {
        let u = k as f64 / 499.0;
        let half = 0.3 * u;
        format!(
            "{:.6},{:.6},{:.6},0,0,{:.6},{:.6}",
            0.4 + 0.2 * (3.0 * u).cos(),
            0.1 * (5.0 * u).sin(),
            0.3 + 0.05 * u,
            half.sin(),
            half.cos()
        )
    };
    let fields = "pose.position.x,pose.position.y,pose.position.z,pose.orientation.x,\
                  pose.orientation.y,pose.orientation.z,pose.orientation.w";
    let mut ros1 = format!(
        "%time,field.header.seq,field.header.stamp,field.header.frame_id,{}\n",
        fields.replace("pose.", "field.pose.")
    );
    let mut ros2 = format!(",header.stamp.sec,header.stamp.nanosec,header.frame_id,{fields}\n");
    let mut bagpy =
        format!("Time,header.seq,header.stamp.secs,header.stamp.nsecs,header.frame_id,{fields}\n");
    for k in 0..500u64 {
        let ns = start_ns + k * 5_000_000;
        let (sec, nanosec) = (ns / 1_000_000_000, ns % 1_000_000_000);
        ros1 += &format!("{ns},{k},{ns},base_link,{}\n", pose(k));
        ros2 += &format!("{k},{sec},{nanosec},base_link,{}\n", pose(k));
        // bagpy's Time is when the bag recorded the message, a little after its stamp.
        let received = sec as f64 + nanosec as f64 * 1e-9 + 0.0013;
        bagpy += &format!("{received:.9},{k},{sec},{nanosec},base_link,{}\n", pose(k));
    }
    [("ros1.csv", ros1), ("ros2.csv", ros2), ("bagpy.csv", bagpy)]
}

#[test]
fn one_pose_log_reads_alike_from_ros_1_ros_2_and_bagpy_exports() {
    let dir = scratch("pose-logs");
    let start_ns = 1_734_000_000_123_000_000;
    let mut readings = Vec::new();
    for (name, text) in pose_logs(start_ns) {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let o = decomp(&["decompose", &path.display().to_string(), "--format", "json"]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let notes = stderr(&o);
        assert!(notes.contains("columns read: x `"), "{name}: {notes}");
        assert!(notes.contains("times read as "), "{name}: {notes}");
        readings.push((
            name,
            notes,
            serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap(),
        ));
    }
    assert!(
        readings[1]
            .1
            .contains("t `header.stamp.sec` + 1e-9 x `header.stamp.nanosec`"),
        "{}",
        readings[1].1
    );
    assert!(
        readings[1].1.contains("2 other columns left unread"),
        "{}",
        readings[1].1
    );
    let (_, _, first) = &readings[0];
    for (name, _, r) in &readings {
        assert_eq!(r["dim"], 3, "{name}");
        assert_eq!(
            decomposition_points(r),
            decomposition_points(first),
            "{name}"
        );
        assert!(r.to_string().contains("orientation"), "{name}");
        let segments = r["segments"].as_array().unwrap();
        let t0 = segments[0]["t_start"].as_f64().unwrap();
        let t1 = segments.last().unwrap()["t_end"].as_f64().unwrap();
        // Seconds since 1970: 499 steps of 5 ms (bagpy's clock is the bag's, 1.3 ms later).
        let offset = if *name == "bagpy.csv" { 0.0013 } else { 0.0 };
        assert!(
            (t0 - (start_ns as f64 * 1e-9 + offset)).abs() < 1e-5,
            "{name}: {t0}"
        );
        assert!((t1 - t0 - 2.495).abs() < 1e-5, "{name}: {}", t1 - t0);
    }
}

/// The pbdlib fixtures rewritten as a tablet app writes them: `;`-separated, the pen position in
/// columns `pen_x` and `pen_y`, a millisecond clock and a pressure; named `LABEL_...` as before.
fn tablet_folder(name: &str) -> std::path::PathBuf {
    let dir = scratch(name);
    let fixtures = std::path::Path::new(&fixture("pbdlib")).to_path_buf();
    let mut names: Vec<_> = std::fs::read_dir(&fixtures)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".csv") && !n.starts_with('_'))
        .collect();
    names.sort();
    for n in names.iter().take(8) {
        let mut text = String::from("elapsed_ms;pen_x;pen_y;pressure\r\n");
        for (k, [x, y]) in samples(&format!("pbdlib/{n}")).iter().enumerate() {
            text += &format!("{};{x};{y};0.5\r\n", 10 * k);
        }
        std::fs::write(dir.join(n), text).unwrap();
    }
    dir
}

#[test]
fn eval_learn_and_classify_take_the_input_options() {
    let tablet = tablet_folder("tablet-folder");
    let tablet_s = tablet.display().to_string();
    let columns = ["--columns", "x=pen_x,y=pen_y,t=elapsed_ms"];
    // Without the columns the files do not read; with them, every command reads all eight.
    let o = decomp(&["eval", &tablet_s]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no `x` column"), "{}", stderr(&o));
    let o = decomp(&["eval", &tablet_s, columns[0], columns[1]]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = stdout(&o);
    assert!(table.contains("| 8 | 0 |"), "{table}");
    assert!(
        stderr(&o).contains("times read as milliseconds (from the column name `elapsed_ms`"),
        "{}",
        stderr(&o)
    );
    assert!(
        stderr(&o).contains("(and 7 more files alike)"),
        "{}",
        stderr(&o)
    );

    let set = tablet.join("learned.ron");
    let set_s = set.display().to_string();
    let o = decomp(&[
        "learn", &tablet_s, "--size", "4", "--out", &set_s, columns[0], columns[1],
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(set.exists());

    let model = tablet.join("model.json");
    let model_s = model.display().to_string();
    let o = decomp(&[
        "classify", "train", &tablet_s, "--out", &model_s, columns[0], columns[1],
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = decomp(&[
        "classify", "test", &model_s, &tablet_s, columns[0], columns[1],
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("8 of 8"), "{}", stdout(&o));
}
