//! `decomp batch` end to end: folders and globs, failures, summary, `--jobs`, `--resume`.

mod common;

use std::path::Path;

use common::{decomp, fixture, scratch, stderr};

fn copy_fixtures(to: &Path, names: &[&str]) {
    std::fs::create_dir_all(to).unwrap();
    for n in names {
        let src = fixture(n);
        let file = Path::new(n).file_name().unwrap();
        std::fs::copy(src, to.join(file)).unwrap();
    }
}

fn outputs(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn batch_reports_a_bad_file_finishes_the_rest_and_is_independent_of_jobs() {
    let dir = scratch("batch");
    let input = dir.join("in");
    copy_fixtures(
        &input,
        &[
            "pbdlib/A_demo01.csv",
            "pbdlib/B_demo01.csv",
            "uci/c_01.csv",
            "uci/d_01.csv",
        ],
    );
    std::fs::write(input.join("broken.csv"), "x,y\n0,0\n1,oops\n").unwrap();
    std::fs::write(input.join("_index.csv"), "file,char\n").unwrap();

    let mut runs = Vec::new();
    for jobs in ["1", "2"] {
        let out = dir.join(format!("out{jobs}"));
        let o = decomp(&[
            "batch",
            input.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            jobs,
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains("1 of 5 inputs failed"), "{e}");
        assert!(e.contains("broken.csv: line 3, column 2 (y)"), "{e}");
        runs.push(outputs(&out));
    }
    assert_eq!(runs[0], runs[1], "results do not depend on --jobs");
    let names: Vec<&str> = runs[0].iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "A_demo01.json",
            "B_demo01.json",
            "c_01.json",
            "d_01.json",
            "summary.csv"
        ]
    );
    let summary = String::from_utf8(runs[0][4].1.clone()).unwrap();
    let lines: Vec<&str> = summary.lines().collect();
    assert_eq!(lines.len(), 6);
    assert!(lines[0].starts_with("file,status,strokes,samples,segments"));
    assert_eq!(lines.iter().filter(|l| l.contains(",ok,")).count(), 4);
    let failed = lines.iter().find(|l| l.contains(",failed,")).unwrap();
    assert!(failed.contains("broken.csv"));
    // No temporary file is left behind.
    assert!(!runs[0].iter().any(|(n, _)| n.starts_with('.')));
}

#[test]
fn resume_skips_inputs_with_results_and_globs_select_files() {
    let dir = scratch("resume");
    let input = dir.join("in");
    copy_fixtures(&input, &["uci/e_01.csv", "uci/e_02.csv", "uci/g_01.csv"]);
    let out = dir.join("out");
    let pattern = format!("{}/e_*.csv", input.display());
    let o = decomp(&["batch", &pattern, "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(outputs(&out).len(), 3, "two results and the summary");
    let before = std::fs::read(out.join("e_01.json")).unwrap();

    // With --resume and another set, the existing results stay; the new input is decomposed.
    let o = decomp(&[
        "batch",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--resume",
        "--set",
        "minjerk-7",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read(out.join("e_01.json")).unwrap(), before);
    let f: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("g_01.json")).unwrap()).unwrap();
    assert_eq!(f["set"], "minjerk-7");
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 4);

    // A result that cannot be read back is made again rather than reported.
    std::fs::write(out.join("e_02.json"), "{}").unwrap();
    let o = decomp(&[
        "batch",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--resume",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("e_02.json")).unwrap()).unwrap();
    assert_eq!(e["set"], "minjerk-51");

    let o = decomp(&["batch", "no/such/*.csv", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn an_output_folder_inside_the_input_folder_is_not_read_back() {
    let dir = scratch("nested");
    copy_fixtures(&dir, &["uci/o_01.csv", "uci/p_01.csv"]);
    let out = dir.join("results");
    for _ in 0..2 {
        let o = decomp(&[
            "batch",
            dir.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stderr(&o).contains("2 of 2 inputs"), "{}", stderr(&o));
    }
}

#[test]
fn batch_draws_each_result_when_asked() {
    let dir = scratch("batch-pictures");
    let input = dir.join("in");
    copy_fixtures(&input, &["uci/u_01.csv", "pbdlib/M_demo01.csv"]);
    let out = dir.join("out");
    let o = decomp(&[
        "batch",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--svg",
        "--png",
        "--size",
        "200x150",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for name in ["u_01", "M_demo01"] {
        let result: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join(format!("{name}.json"))).unwrap())
                .unwrap();
        let segments = result["segments"].as_array().unwrap().len();
        let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).unwrap();
        assert_eq!(common::inspect_svg(&svg, common::SEGMENT_WIDTH).0, segments);
        let png = std::fs::read(out.join(format!("{name}.png"))).unwrap();
        assert_eq!(common::inspect_png(&png).0, (200, 150));
    }
}

#[test]
fn a_later_batch_skips_the_results_and_summary_an_earlier_one_left_in_its_input() {
    let dir = scratch("own-output");
    let input = dir.join("in");
    copy_fixtures(&input, &["uci/a_01.csv", "uci/b_01.csv"]);
    let (i, earlier) = (input.to_str().unwrap(), input.join("results"));
    let o = decomp(&["batch", i, "--out", earlier.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Another output folder: the earlier results are found in the input but not read as inputs.
    let other = dir.join("other");
    let o = decomp(&["batch", i, "--out", other.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("a_01.json: a decomp result, not a demonstration"),
        "{e}"
    );
    assert!(e.contains("summary.csv: a decomp batch summary"), "{e}");
    assert!(e.contains("2 of 2 inputs decomposed"), "{e}");
    // Only decomp's own output: nothing to do, and the message says why.
    let o = decomp(&[
        "batch",
        earlier.to_str().unwrap(),
        "--out",
        dir.join("x").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("3 files skipped as decomp's own output"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn eval_goes_on_past_an_unreadable_file_and_lists_it_under_the_table() {
    let dir = scratch("eval-bad");
    let input = dir.join("in");
    copy_fixtures(&input, &["uci/a_01.csv", "uci/b_01.csv"]);
    std::fs::write(input.join("c_bad.csv"), "x,y\n0,0\n1,oops\n").unwrap();
    // A batch summary in the folder is decomp's, not a trajectory: skipped, not failed.
    std::fs::write(
        input.join("summary.csv"),
        "file,status,strokes,samples,segments\n",
    )
    .unwrap();
    let json = dir.join("r.json");
    let o = decomp(&[
        "eval",
        input.to_str().unwrap(),
        "--sets",
        "minjerk-7",
        "--strategies",
        "paper",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let out = common::stdout(&o);
    assert!(out.contains("Not read (1):"), "{out}");
    assert!(
        out.contains("c_bad.csv: line 3, column 2 (y): `oops` is not a number"),
        "{out}"
    );
    assert!(stderr(&o).contains("skipped summary.csv: a decomp batch summary"));
    // The report is written whole, the bad file counted as failed.
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(report["rows"][0]["trajectories"], 3);
    assert_eq!(report["rows"][0]["failures"], 1);
}

#[test]
fn batch_pictures_take_the_view_flags() {
    let dir = scratch("batch-flip");
    let input = dir.join("in");
    copy_fixtures(&input, &["uci/a_01.csv"]);
    let out = dir.join("out");
    let o = decomp(&[
        "batch",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--svg",
        "--flip-y",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(out.join("a_01.svg")).unwrap();
    assert!(svg.contains("(y down)"));
}
