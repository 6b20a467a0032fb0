//! The `decomp` binary end to end: commands, outputs, errors and exit codes.

mod common;

use common::{decomp, decomp_with_stdin, fixture, scratch, stderr, stdout};

#[test]
fn demo_prints_summaries_and_writes_a_picture() {
    let dir = scratch("demo");
    let out = dir.join("demo.svg");
    let o = decomp(&["demo", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert_eq!(text.matches("set minjerk-7").count(), 2);
    assert_eq!(text.matches("set minjerk-51").count(), 2);
    assert!(text.contains(&format!("picture: {}", out.display())));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(
        svg.matches("<polyline").count() >= 4 * 2,
        "a demonstration and segments per panel"
    );
}

#[test]
fn decompose_writes_reproducible_json_with_the_documented_fields() {
    let dir = scratch("json");
    let input = fixture("uci/g_01.csv");
    let mut outputs = Vec::new();
    for k in 0..2 {
        let path = dir.join(format!("r{k}.json"));
        let o = decomp(&[
            "decompose",
            &input,
            "--set",
            "minjerk-7",
            "--json",
            path.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stdout(&o).contains("segments, max error"));
        outputs.push(std::fs::read(&path).unwrap());
    }
    assert_eq!(outputs[0], outputs[1], "results must be byte-reproducible");
    let v: serde_json::Value = serde_json::from_slice(&outputs[0]).unwrap();
    for key in [
        "segments",
        "reproduction",
        "max_error",
        "rmse",
        "precision",
        "brush",
        "set",
        "strategy",
        "iterations",
    ] {
        assert!(v.get(key).is_some(), "missing `{key}`");
    }
    assert_eq!(v["set"], "minjerk-7");
    assert_eq!(v["strategy"], "refined");
    let n = v["reproduction"].as_array().unwrap().len();
    assert_eq!(n, 176, "one point per sample of g_01.csv");
    let segs = v["segments"].as_array().unwrap();
    for key in ["start", "end", "primitive", "mse", "max_error", "transform"] {
        assert!(segs[0].get(key).is_some(), "segment lacks `{key}`");
    }
    assert_eq!(segs[0]["start"], 0);
    assert_eq!(segs.last().unwrap()["end"], n as u64 - 1);
}

#[test]
fn json_to_stdout_keeps_stdout_clean() {
    let o = decomp(&["decompose", &fixture("pbdlib/N_demo01.csv"), "--json", "-"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("stdout is only JSON");
    assert_eq!(v["set"], "minjerk-51");
    assert!(stderr(&o).contains("segments"));
}

#[test]
fn stdin_input_and_svg_output() {
    let dir = scratch("stdin");
    let svg = dir.join("r.svg");
    let o = decomp_with_stdin(
        &["decompose", "-", "--svg", svg.to_str().unwrap()],
        b"0 0\n1 1\n2 1.5\n3 1\n4 0\n",
    );
    assert!(o.status.success());
    assert!(stdout(&o).contains("<stdin>: 5 samples"));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<polyline"));
}

#[test]
fn bad_input_names_file_and_line_exits_2_and_writes_nothing() {
    let dir = scratch("bad");
    let input = dir.join("broken.csv");
    std::fs::write(&input, "x,y\n0,0\n1,1\n2,oops\n").unwrap();
    let json = dir.join("out.json");
    let o = decomp(&[
        "decompose",
        input.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("broken.csv") && e.contains("line 4, column 2 (y)") && e.contains("oops"),
        "{e}"
    );
    assert!(!json.exists(), "no result file on error");
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        1,
        "no temporary file left"
    );

    let o = decomp(&["decompose", dir.join("missing.csv").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("missing.csv"));

    let o = decomp(&[
        "decompose",
        &fixture("uci/a_01.csv"),
        "--set",
        "no-such-set",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("hint: built-in sets"), "{}", stderr(&o));

    let o = decomp(&["decompose", &fixture("uci/a_01.csv"), "--precision", "-1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("precision"), "{}", stderr(&o));

    let o = decomp(&["decompose"]);
    assert_eq!(o.status.code(), Some(2), "usage errors exit 2");
}

#[test]
fn bad_set_file_is_reported_with_its_line() {
    let dir = scratch("badset");
    let set = dir.join("set.ron");
    std::fs::write(
        &set,
        "(name: \"s\",\n precision: 0.1,\n via_points: [(x: 0.5, y: )])\n",
    )
    .unwrap();
    let o = decomp(&["sets", "sample", set.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("set.ron") && e.contains("line 3"), "{e}");
}

#[test]
fn sets_list_and_sample() {
    let o = decomp(&["sets", "list"]);
    assert!(o.status.success());
    let t = stdout(&o);
    assert!(t.contains("minjerk-7") && t.contains("minjerk-51"));

    let o = decomp(&["sets", "sample", "minjerk-7", "--samples", "5"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["name"], "minjerk-7");
    assert_eq!(v["precision"], 0.05);
    let prims = v["primitives"].as_array().unwrap();
    assert_eq!(prims.len(), 7);
    assert_eq!(prims[0]["name"], "straight");
    let pts = prims[3]["points"].as_array().unwrap();
    assert_eq!(pts.len(), 5);
    assert_eq!(pts[0], serde_json::json!([0.0, 0.0]));
    assert_eq!(pts[4], serde_json::json!([1.0, 0.0]));

    let dir = scratch("ron");
    let set = dir.join("mine.ron");
    std::fs::write(
        &set,
        "(name: \"mine\", precision: 0.04, grid: Some((x: [0.3, 0.7], y: [0.2])))",
    )
    .unwrap();
    let o = decomp(&["sets", "sample", set.to_str().unwrap(), "--samples", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["primitives"].as_array().unwrap().len(), 3);
    let o = decomp(&[
        "decompose",
        &fixture("uci/c_01.csv"),
        "--set",
        set.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("set mine"));
}

#[test]
fn generate_then_eval_recovers_the_truth() {
    let dir = scratch("generate");
    let data = dir.join("synth");
    let o = decomp(&[
        "generate",
        "--out",
        data.to_str().unwrap(),
        "--count",
        "4",
        "--seed",
        "5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let files: Vec<_> = std::fs::read_dir(&data)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(files.len(), 5, "4 trajectories and truth.json: {files:?}");
    let truth: serde_json::Value =
        serde_json::from_slice(&std::fs::read(data.join("truth.json")).unwrap()).unwrap();
    assert_eq!(truth["seed"], 5);
    assert_eq!(truth["trajectories"].as_array().unwrap().len(), 4);
    assert_eq!(
        truth["trajectories"][0]["breakpoints"]
            .as_array()
            .unwrap()
            .len(),
        4
    );

    // Same seed, same files.
    let again = dir.join("again");
    let o = decomp(&[
        "generate",
        "--out",
        again.to_str().unwrap(),
        "--count",
        "4",
        "--seed",
        "5",
    ]);
    assert!(o.status.success());
    for f in ["synthetic-0002.csv", "truth.json"] {
        assert_eq!(
            std::fs::read(data.join(f)).unwrap(),
            std::fs::read(again.join(f)).unwrap()
        );
    }

    let json = dir.join("report.json");
    let o = decomp(&[
        "eval",
        data.to_str().unwrap(),
        "--strategies",
        "refined,optimal",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("| exact recovery |") || stdout(&o).contains("exact recovery"));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let rows = report["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for row in rows {
        assert_eq!(row["trajectories"], 4);
        assert_eq!(row["failures"], 0);
        assert!(row["exact_recovery"].as_f64().unwrap() >= 0.75, "{row}");
    }
}

#[test]
fn eval_reports_retention_on_labelled_data_and_noise_on_synthetic() {
    let o = decomp(&[
        "eval",
        &fixture("uci"),
        "--sets",
        "minjerk-7",
        "--json",
        "-",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let json_start = text.find('{').expect("JSON follows the table");
    let report: serde_json::Value = serde_json::from_str(&text[json_start..]).unwrap();
    let row = &report["rows"][0];
    assert_eq!(row["trajectories"], 40);
    let retention = row["retention"].as_f64().expect("labels give retention");
    assert!(retention > 0.0);

    let o = decomp(&["eval", "synthetic:3:1:0.01", "--json", "-"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let report: serde_json::Value = serde_json::from_str(&text[text.find('{').unwrap()..]).unwrap();
    assert!(report["rows"][0]["closer_to_clean"].is_number());
    assert!(report["rows"][0]["segments_near_clean"].is_number());
}

#[test]
fn eval_rejects_bad_datasets() {
    let o = decomp(&["eval", "synthetic:ten:1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("synthetic:N:SEED"), "{}", stderr(&o));
    let o = decomp(&["eval", "/no/such/folder"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("/no/such/folder"));
    let o = decomp(&["eval", "synthetic:2:1", "--strategies", "greedy"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("'greedy'") && e.contains("paper, refined, optimal"),
        "{e}"
    );
}

#[test]
fn an_output_in_a_missing_folder_fails_before_any_work() {
    let dir = scratch("missing-folder");
    let bad = dir.join("no/such/folder/r.png");
    let o = decomp(&[
        "decompose",
        &fixture("uci/a_01.csv"),
        "--json",
        dir.join("r.json").to_str().unwrap(),
        "--png",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).is_empty(), "nothing printed: {}", stdout(&o));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
    assert!(!dir.join("r.json").exists(), "nothing written");
}

/// The values `--help` lists for `flag` (the lines `- NAME: ...` under it).
fn listed_values(help: &str, flag: &str) -> Vec<String> {
    let start = help
        .find(&format!("{flag} <"))
        .expect("the flag is documented");
    let block = &help[start..];
    let end = block[1..].find("\n      --").map_or(block.len(), |e| e + 1);
    block[..end]
        .lines()
        .filter_map(|l| l.trim().strip_prefix("- "))
        .filter_map(|l| l.split(':').next())
        .map(str::to_string)
        .collect()
}

/// Every value of every enum option reads back from the JSON record as `--help` spells it.
#[test]
fn option_names_round_trip_between_help_and_the_record() {
    let help = stdout(&decomp(&["decompose", "--help"]));
    let input = common::fixture("uci/a_01.csv");
    let dir = scratch("names");
    let json = dir.join("r.json");
    for (flag, field) in [
        ("--strategy", "strategy"),
        ("--align", "alignment"),
        ("--stop-rule", "stop_rule"),
        ("--anchors", "anchors"),
    ] {
        let values = listed_values(&help, flag);
        assert!(values.len() >= 2, "{flag}: {values:?}");
        for v in values {
            let o = decomp(&[
                "decompose",
                &input,
                flag,
                &v,
                "--json",
                json.to_str().unwrap(),
            ]);
            assert!(o.status.success(), "{flag} {v}: {}", stderr(&o));
            let record: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
            let recorded = record[field].as_str().unwrap().to_string();
            // The within rule records its tolerance: `within:1.25`.
            let kind = recorded.split(':').next().unwrap();
            assert_eq!(kind, v, "{flag} {v} recorded as `{recorded}`");
        }
    }
}

/// The summary states the stop test's own reading in its unit (aligned error of the fits in
/// brushes, beside what the test allows) apart from the reproduction's largest error, and says
/// when segments fail the test.
#[test]
fn the_summary_reads_the_stop_test_in_its_own_unit() {
    let o = decomp(&["decompose", &fixture("uci/m_01.csv")]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("stop test within:1.25:"))
        .unwrap_or_else(|| panic!("{text}"));
    let number = |after: &str| -> f64 {
        let rest = &line[line.find(after).unwrap() + after.len()..];
        let end = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .unwrap();
        rest[..end].parse().unwrap()
    };
    let (fit, allowed) = (number("of the fits "), number("it allows "));
    assert!(fit <= allowed, "{line}");
    assert!(line.contains("segments accepted"), "{line}");
    assert!(!text.contains("warning"), "{text}");
    // The paper's loop on this letter with the 7-set ends with a segment the test rejects.
    let o = decomp(&[
        "decompose",
        &fixture("uci/m_01.csv"),
        "--strategy",
        "paper",
        "--set",
        "minjerk-7",
    ]);
    let text = stdout(&o);
    assert!(text.contains("stop test crossing:"), "{text}");
    assert!(
        text.contains("warning: 1 segment fails the stop test"),
        "{text}"
    );
}
