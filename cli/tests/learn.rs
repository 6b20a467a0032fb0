//! `decomp learn`: a set from a corpus, loadable wherever a set is; the split with `eval`;
//! refusals.

mod common;

use common::{decomp, scratch, stderr, stdout};

#[test]
fn learn_writes_a_set_that_eval_and_sets_show_use() {
    let dir = scratch("learn");
    for (out, extra) in [
        ("six.ron", vec!["--no-mirror"]),
        ("six-dmp.ron", vec!["--dmp"]),
        // A 2D corpus learns with mirror images unless told not to.
        ("six-mirror.ron", vec![]),
    ] {
        let path = dir.join(out);
        let mut args = vec![
            "learn",
            "synthetic:24:3",
            "--size",
            "6",
            "--precision",
            "0.025",
            "--out",
            path.to_str().unwrap(),
            "--train-fraction",
            "0.5",
        ];
        args.extend(extra.iter().copied());
        let o = decomp(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let text = stdout(&o);
        assert!(
            text.contains("round 0:") && text.contains("6 primitives"),
            "{text}"
        );
        let o = decomp(&["sets", "show", path.to_str().unwrap()]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stdout(&o).contains("6 primitives"), "{}", stdout(&o));
        let written = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            written.contains("mirror: true"),
            !extra.contains(&"--no-mirror"),
            "{written}"
        );
    }
    let six = dir.join("six.ron");
    let plot = dir.join("sizes.svg");
    let sets = format!("minjerk-7,minjerk-51,{}", six.display());
    let o = decomp(&[
        "eval",
        "synthetic:24:3",
        "--sets",
        &sets,
        "--train-fraction",
        "0.5",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("test 50 %"), "{}", stdout(&o));
    // The chart: a line per family of sets (minjerk-7 and minjerk-51 make one) in each panel.
    let (lines, inked) = common::inspect_svg(
        &std::fs::read_to_string(&plot).unwrap(),
        common::SEGMENT_WIDTH,
    );
    assert!(lines >= 2, "{lines} lines");
    assert!(inked > 1000);
}

#[test]
fn bad_learning_requests_exit_2_and_write_nothing() {
    let dir = scratch("learn-bad");
    let out = dir.join("set.ron");
    let out_s = out.to_str().unwrap();
    for (args, needle) in [
        (vec!["synthetic:4:1", "--size", "0"], "--size 0"),
        (
            vec!["synthetic:1:1", "--size", "400"],
            "fewer than the 399 primitives",
        ),
        (
            vec!["synthetic:4:1", "--size", "5", "--train-fraction", "1.5"],
            "--train-fraction",
        ),
        (vec!["no/such/folder", "--size", "5"], "no/such/folder"),
        (
            vec!["synthetic:4:1", "--size", "5", "--pairings", "best"],
            "possible values: time, arclength",
        ),
    ] {
        let mut all = vec!["learn"];
        all.extend(args);
        all.extend(["--out", out_s]);
        let o = decomp(&all);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{all:?}: {}", stderr(&o));
        assert!(!out.exists());
    }
}
