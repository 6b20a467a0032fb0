//! `--timeout`: a trajectory that runs out keeps the decomposition it has, marked `timeout` in
//! the result, the summary and the batch's table.

mod common;

use common::{decomp, scratch, stderr, stdout};

#[test]
fn a_run_out_of_time_is_kept_and_marked_timeout() {
    let dir = scratch("timeout");
    let data = dir.join("data");
    // 200 primitives, about 20 000 samples: the optimal strategy needs about a second here, a
    // thousand times the limit below.
    let o = decomp(&[
        "generate",
        "--out",
        data.to_str().unwrap(),
        "--count",
        "1",
        "--seed",
        "3",
        "--parts",
        "200",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let input = data.join("synthetic-0000.csv");
    let i = input.to_str().unwrap();
    let json = dir.join("r.json");
    let o = decomp(&[
        "decompose",
        i,
        "--strategy",
        "optimal",
        "--timeout",
        "0.001",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("the time limit (--timeout) ran out"));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(r["termination"], "timeout");
    let segments = r["segments"].as_array().unwrap();
    assert_eq!(
        segments.last().unwrap()["end"],
        r["samples"].as_u64().unwrap() - 1
    );
    // A batch reports it per file.
    let out = dir.join("out");
    let o = decomp(&[
        "batch",
        data.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--strategy",
        "optimal",
        "--timeout",
        "0.001",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let header = summary.lines().next().unwrap();
    assert!(header.ends_with(",termination"), "{header}");
    let row = summary
        .lines()
        .find(|l| l.contains("synthetic-0000"))
        .unwrap();
    assert!(row.ends_with(",timeout"), "{row}");
    // So does eval, under its table.
    let o = decomp(&[
        "eval",
        data.to_str().unwrap(),
        "--strategies",
        "optimal",
        "--timeout",
        "0.001",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("Stopped by --timeout"),
        "{}",
        stdout(&o)
    );
    assert!(stdout(&o).contains("optimal: 1 of 1"), "{}", stdout(&o));
    // A limit that cannot be one is refused.
    for bad in ["0", "-1", "nan"] {
        let o = decomp(&["decompose", i, "--timeout", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(stderr(&o).contains("--timeout"), "{bad}: {}", stderr(&o));
    }
}
