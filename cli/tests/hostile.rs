//! Hostile inputs, one case per row of the table in `docs/reliability.md`: invalid ones exit 2
//! with a message naming the file (and the line, where there is one) and write nothing; valid
//! ones decompose; degenerate ones decompose or fail with a clear reason. None panics or hangs.

mod common;

use std::path::Path;

use common::{decomp, scratch, stderr};

/// What a case must do.
enum Expect {
    /// Exit 2, the message names the file and contains this text; no output file.
    Refused(&'static str),
    /// Exit 0 and a result file with this many segments (`None`: any).
    Read(Option<usize>),
}

fn run(dir: &Path, name: &str, bytes: &[u8], expect: Expect, extra: &[&str]) {
    let input = dir.join(name);
    std::fs::write(&input, bytes).unwrap();
    let out = dir.join(format!("{name}.result.json"));
    let mut args = vec![
        "decompose",
        input.to_str().unwrap(),
        "--json",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = decomp(&args);
    let err = stderr(&o);
    assert!(!err.contains("panicked"), "{name}: {err}");
    match expect {
        Expect::Refused(text) => {
            assert_eq!(o.status.code(), Some(2), "{name}: {err}");
            assert!(
                err.contains(name),
                "{name}: the message names the file: {err}"
            );
            assert!(err.contains(text), "{name}: expected `{text}` in: {err}");
            assert!(!out.exists(), "{name}: nothing is written");
        }
        Expect::Read(segments) => {
            assert!(o.status.success(), "{name}: {err}");
            let r: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
            if let Some(k) = segments {
                assert_eq!(r["segments"].as_array().unwrap().len(), k, "{name}");
            }
        }
    }
}

fn rows(values: impl IntoIterator<Item = (f64, f64)>) -> String {
    let mut text = String::from("x,y\n");
    for (x, y) in values {
        text += &format!("{x:e},{y:e}\n");
    }
    text
}

fn letter(scale: f64) -> String {
    let text = std::fs::read_to_string(common::fixture("uci/a_01.csv")).unwrap();
    rows(text.lines().skip(1).map(|l| {
        let (x, y) = l.split_once(',').unwrap();
        (
            x.parse::<f64>().unwrap() * scale,
            y.parse::<f64>().unwrap() * scale,
        )
    }))
}

#[test]
fn invalid_files_are_refused_with_their_place_and_write_nothing() {
    let dir = scratch("hostile-invalid");
    let utf16: Vec<u8> = [0xFF, 0xFE]
        .into_iter()
        .chain("x,y\n0,0\n1,1\n".encode_utf16().flat_map(u16::to_le_bytes))
        .collect();
    let binary: Vec<u8> = (0..3000u32)
        .map(|k| (k * 7919 % 251) as u8 ^ 0x80)
        .collect();
    let many_columns = {
        let header: Vec<String> = (0..5000).map(|k| format!("c{k}")).collect();
        format!("{}\n{}\n", header.join(","), vec!["1"; 5000].join(","))
    };
    let nested = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty.csv", vec![], "line 1: no samples"),
        (
            "header-only.csv",
            b"x,y\n".to_vec(),
            "found 0 after the header",
        ),
        (
            "one-sample.csv",
            b"x,y\n1,2\n".to_vec(),
            "line 2: a trajectory needs at least 2",
        ),
        (
            "nan.csv",
            b"x,y\n0,0\nnan,1\n2,2\n".to_vec(),
            "line 3, column 1 (x): `nan` is not a finite",
        ),
        (
            "infinity.csv",
            b"x,y\n0,0\n1,inf\n2,2\n".to_vec(),
            "line 3, column 2 (y): `inf` is not a finite",
        ),
        (
            "ragged.csv",
            b"x,y\n0,0\n1\n2,2\n".to_vec(),
            "line 3: 1 fields, expected 2",
        ),
        (
            "too-many-fields.csv",
            b"x,y\n0,0\n1,1,1\n".to_vec(),
            "line 3: 3 fields, expected 2",
        ),
        (
            "many-columns.csv",
            many_columns.into_bytes(),
            "line 1: 5000 columns `c..`: a sample has at most 64 coordinates",
        ),
        (
            "text.csv",
            b"hello world\nthis is text\n".to_vec(),
            "line 1: the header has no `x` column",
        ),
        ("binary.csv", binary, "not UTF-8 text"),
        ("utf16.csv", utf16, "UTF-16"),
        (
            "beyond-1e150.csv",
            rows([(0.0, 0.0), (2e150, 1.0), (3.0, 3.0)]).into_bytes(),
            "line 3, column 1 (x)",
        ),
        (
            "backwards.csv",
            b"t,x,y\n0,0,0\n1,1,1\n0.5,2,0\n".to_vec(),
            "line 4, column 1 (t): time 0.5 goes backwards",
        ),
        (
            "nested.json",
            nested.into_bytes(),
            "recursion limit exceeded",
        ),
        (
            "long-line.csv",
            vec![b'7'; 100_000_000],
            "line 1: 1 columns",
        ),
    ];
    for (name, bytes, text) in cases {
        run(&dir, name, &bytes, Expect::Refused(text), &[]);
    }
}

#[test]
fn valid_and_degenerate_files_decompose() {
    let dir = scratch("hostile-valid");
    let circle = rows((0..=50).map(|k| {
        let a = k as f64 / 50.0 * std::f64::consts::TAU;
        (a.cos(), a.sin())
    }));
    let back = rows((0..=100).map(|k| (f64::from(if k < 50 { k } else { 100 - k }), 0.0)));
    let cases: Vec<(&str, String, Option<usize>)> = vec![
        ("two-samples.csv", "x,y\n0,0\n1,1\n".into(), Some(1)),
        ("bom.csv", "\u{feff}x,y\n0,0\n1,1\n2,0\n".into(), None),
        ("crlf.csv", "x,y\r\n0,0\r\n1,1\r\n2,0\r\n".into(), None),
        ("cr.csv", "x,y\r0,0\r1,1\r2,0\r".into(), None),
        (
            "repeats.csv",
            "t,x,y\n0,0,0\n1,1,1\n1,2,0\n2,3,1\n".into(),
            None,
        ),
        // Identical samples: too few for a rest, one segment that draws a point; enough, a rest.
        ("identical-30.csv", rows(vec![(1.5, 2.5); 30]), Some(1)),
        ("identical-100.csv", rows(vec![(1.5, 2.5); 100]), Some(1)),
        (
            "collinear.csv",
            rows((0..100).map(|k| (f64::from(k), f64::from(2 * k)))),
            Some(1),
        ),
        ("closed-loop.csv", circle, None),
        ("doubles-back.csv", back, Some(2)),
        (
            "repeated-samples.csv",
            rows((0..60).map(|k| (f64::from(k / 3), f64::from(k / 3 % 5)))),
            None,
        ),
    ];
    for (name, text, segments) in cases {
        run(&dir, name, text.as_bytes(), Expect::Read(segments), &[]);
    }
}

#[test]
fn a_letter_reads_the_same_near_1e150_and_near_1e_150() {
    let dir = scratch("hostile-scale");
    let segments = |name: &str, scale: f64| {
        let input = dir.join(name);
        std::fs::write(&input, letter(scale)).unwrap();
        let o = decomp(&["decompose", input.to_str().unwrap(), "--format", "json"]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let k: Vec<u64> = r["decomposition_points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap())
            .collect();
        k
    };
    let unit = segments("unit.csv", 1.0);
    assert_eq!(segments("near-1e150.csv", 1e148), unit);
    assert_eq!(segments("near-1e-150.csv", 1e-150), unit);
}

#[test]
fn a_million_samples_decompose() {
    let dir = scratch("hostile-long");
    let input = dir.join("million.csv");
    let mut text = String::with_capacity(30_000_000);
    text += "x,y\n";
    for k in 0..1_000_000 {
        let t = k as f64 / 1e6 * 40.0;
        text += &format!("{:.6},{:.6}\n", t.cos() * (1.0 + t / 40.0), t.sin());
    }
    std::fs::write(&input, text).unwrap();
    let o = decomp(&["decompose", input.to_str().unwrap(), "--strategy", "paper"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_set_of_a_million_primitives_is_refused_at_once() {
    let dir = scratch("hostile-set");
    let values: Vec<String> = (0..1000)
        .map(|k| format!("{:.4}", 0.05 + 0.9 * f64::from(k) / 999.0))
        .collect();
    let ys: Vec<String> = (0..1000)
        .map(|k| format!("{:.4}", -0.5 + f64::from(k) / 999.0))
        .collect();
    let set = dir.join("million.ron");
    std::fs::write(
        &set,
        format!(
            "(name: \"million\", precision: 0.05, source: MinJerk(straight: false, grid: (x: [{}], y: [{}])))",
            values.join(", "),
            ys.join(", ")
        ),
    )
    .unwrap();
    let input = dir.join("a.csv");
    std::fs::write(&input, "x,y\n0,0\n1,1\n2,0\n").unwrap();
    let o = decomp(&[
        "decompose",
        input.to_str().unwrap(),
        "--set",
        set.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains("million.ron") && err.contains("1000000 primitives: a set has at most 1000"),
        "{err}"
    );
}
