//! `--compact`: results without their per-sample arrays, for long recordings.

mod common;

use common::{decomp, fixture, result_json, scratch, stderr};

#[test]
fn a_compact_result_keeps_the_symbols_and_leaves_out_the_samples() {
    let dir = scratch("compact");
    let input = fixture("uci/h_01.csv");
    let full = result_json(&input, &[]);
    let path = dir.join("h.json");
    let o = decomp(&[
        "decompose",
        &input,
        "--json",
        path.to_str().unwrap(),
        "--compact",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&path).unwrap();
    let compact: serde_json::Value = serde_json::from_str(&text).unwrap();
    for key in ["reproduction", "demonstration", "times"] {
        assert!(compact.get(key).is_none(), "{key} written");
    }
    for key in [
        "segments",
        "decomposition_points",
        "history",
        "max_error",
        "samples",
    ] {
        assert_eq!(compact[key], full[key], "{key}");
    }
    assert!(text.len() * 3 < serde_json::to_string_pretty(&full).unwrap().len());
    // It cannot be drawn, and `plot` says so.
    let o = decomp(&[
        "plot",
        path.to_str().unwrap(),
        "--svg",
        dir.join("h.svg").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("compact"), "{}", stderr(&o));
    assert!(!dir.join("h.svg").exists());
    // Without a JSON output there is nothing to make compact.
    let o = decomp(&["decompose", &input, "--compact"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--compact"), "{}", stderr(&o));
}

#[test]
fn batch_writes_compact_results_that_resume_reads_back() {
    let dir = scratch("compact-batch");
    let out = dir.join("out");
    let letters = [fixture("uci/a_01.csv"), fixture("uci/b_01.csv")];
    let run = |extra: &[&str]| {
        let mut args = vec![
            "batch",
            &letters[0],
            &letters[1],
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        decomp(&args)
    };
    let o = run(&["--compact"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let first = std::fs::read_to_string(out.join("a_01.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&first).unwrap();
    assert!(v.get("reproduction").is_none());
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    // Resumed, the compact results are read back as done, and the summary is the same.
    let o = run(&["--compact", "--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(out.join("a_01.json")).unwrap(),
        first
    );
    assert_eq!(
        std::fs::read_to_string(out.join("summary.csv")).unwrap(),
        summary
    );
}
