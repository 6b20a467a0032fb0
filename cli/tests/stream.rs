//! `decomp stream` through a pipe: segments written while the input is still open, the same
//! reading whatever the chunks, the closing line, bad lines and the brush it needs.

mod common;

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

use common::{decomp, decomp_with_stdin, fixture, stderr};

/// The lines `decomp stream ARGS` writes for `input` written in `chunks` (line counts). With
/// `hold`, the last `hold` lines are written only once a line has come out: the stream must
/// write while its input is open.
fn piped(args: &[&str], input: &str, chunks: &[usize], hold: usize) -> Vec<serde_json::Value> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_decomp"))
        .arg("stream")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary runs");
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            if tx.send(line.unwrap()).is_err() {
                break;
            }
        }
    });
    let mut stdin = child.stdin.take().unwrap();
    let lines: Vec<&str> = input.lines().collect();
    let held = lines.len() - hold.min(lines.len());
    let mut out = Vec::new();
    let mut written = 0;
    for &c in chunks.iter().cycle() {
        if written >= held {
            break;
        }
        let end = (written + c).min(held);
        for l in &lines[written..end] {
            writeln!(stdin, "{l}").unwrap();
        }
        stdin.flush().unwrap();
        written = end;
    }
    if hold > 0 {
        // A limit so that a stream that writes nothing fails the test rather than hanging it.
        let first = rx.recv_timeout(Duration::from_secs(60));
        out.push(serde_json::from_str(&first.expect("a line before the input ends")).unwrap());
        for l in &lines[held..] {
            writeln!(stdin, "{l}").unwrap();
        }
    }
    drop(stdin);
    while let Ok(l) = rx.recv_timeout(Duration::from_secs(60)) {
        out.push(serde_json::from_str(&l).unwrap());
    }
    assert!(child.wait().unwrap().success());
    out
}

#[test]
fn a_stream_through_a_pipe_writes_segments_before_its_input_ends() {
    let text = std::fs::read_to_string(fixture("uci/a_01.csv")).unwrap();
    let samples = text.lines().count() - 1;
    let args = ["--brush", "0.2"];
    let a = piped(&args, &text, &[7, 1, 30, 3], 40);
    let b = piped(&args, &text, &[1], 0);
    assert_eq!(a, b, "the same lines whatever the chunks");
    let end = &a.last().unwrap()["end"];
    assert_eq!(end["samples"], samples);
    let segments = &a[..a.len() - 1];
    assert_eq!(end["segments"], segments.len());
    // Contiguous segments from the first sample to the last, each final after its end, all
    // but the last two before the input ended.
    assert_eq!(segments[0]["start"], 0);
    assert_eq!(segments.last().unwrap()["end"], samples - 1);
    for w in segments.windows(2) {
        assert_eq!(w[0]["end"], w[1]["start"]);
    }
    for s in segments {
        assert!(s["final_at"].as_u64().unwrap() > s["end"].as_u64().unwrap());
    }
    let early = segments
        .iter()
        .filter(|s| s["final_at"].as_u64().unwrap() < samples as u64)
        .count();
    assert!(early + 2 >= segments.len(), "{early} of {}", segments.len());
    // The offline reading of the same file with the same brush, for comparison.
    let o = decomp(&[
        "decompose",
        &fixture("uci/a_01.csv"),
        "--brush",
        "0.2",
        "--format",
        "json",
    ]);
    let offline: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let n = offline["segments"].as_array().unwrap().len();
    assert!(
        segments.len().abs_diff(n) <= n / 2 + 1,
        "stream {} offline {n}",
        segments.len()
    );
}

#[test]
fn json_lines_strokes_and_bad_lines() {
    let input = "[0,0]\n[1,0]\n[2,0]\noops\n[3,0]\n[3,1]\n[3,2]\n\n[5,5]\n";
    let lines = piped(&["--brush", "0.05"], input, &[2], 0);
    let end = &lines.last().unwrap()["end"];
    assert_eq!(end["samples"], 7);
    assert_eq!(end["skipped_lines"], 1);
    assert_eq!(end["strokes"], 2);
    let kinds: Vec<&str> = lines[..lines.len() - 1]
        .iter()
        .map(|s| s["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["movement", "movement", "dot"]);
    assert_eq!(lines[2]["stroke"], 2);
    // The bad line is named; with --on-error stop it ends the stream with exit code 2, after
    // what was read before it.
    let o = decomp_with_stdin(
        &["stream", "--brush", "0.05", "--on-error", "stop"],
        input.as_bytes(),
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("line 4, column 1: not JSON"),
        "{}",
        stderr(&o)
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.lines().last().unwrap().contains("\"samples\":3"),
        "{out}"
    );
}

#[test]
fn csv_with_times_rests_and_a_header_read_as_files_are() {
    // A header, CRLF line ends, time stamps repeated by a coarse clock, a 1 s pause: times in
    // the records, the pause a rest.
    let mut text = String::from("\u{feff}t,x,y\r\n");
    let mut t = 0.0;
    for k in 0..=300 {
        let (x, y) = match k {
            0..=100 => (k as f64 / 100.0, 0.0),
            101..=200 => (1.0, 0.0),
            _ => (1.0, (k - 200) as f64 / 100.0),
        };
        // Two samples share each stamp.
        if k % 2 == 0 {
            t = k as f64 / 100.0;
        }
        text += &format!("{t},{x},{y}\r\n");
    }
    let lines = piped(
        &["--brush", "0.02", "--set", "minjerk-7"],
        &text,
        &[5, 40],
        0,
    );
    let segments = &lines[..lines.len() - 1];
    assert!(segments.iter().any(|s| s["kind"] == "rest"), "{segments:?}");
    assert!(segments.iter().all(|s| s["t_start"].is_number()));
    let last = segments.last().unwrap();
    assert!((last["t_end"].as_f64().unwrap() - 3.0).abs() < 1e-9);
    assert_eq!(lines.last().unwrap()["end"]["samples"], 301);
}

#[test]
fn a_stream_reads_stamps_in_the_unit_its_column_or_flag_says() {
    // The same movement with a 1 s pause, stamped in milliseconds under `timestamp_ms`, and in
    // microseconds under a plain `time` with --time-unit us: both read in seconds.
    let text = |column: &str, per_second: f64| {
        let mut text = format!("{column},x,y\n");
        for k in 0..=300 {
            let (x, y) = match k {
                0..=100 => (k as f64 / 100.0, 0.0),
                101..=200 => (1.0, 0.0),
                _ => (1.0, (k - 200) as f64 / 100.0),
            };
            text += &format!("{},{x},{y}\n", (k as f64 / 100.0 * per_second).round());
        }
        text
    };
    for (input, flags) in [
        (text("timestamp_ms", 1e3), vec![]),
        (text("time", 1e6), vec!["--time-unit", "us"]),
    ] {
        let mut args = vec!["--brush", "0.02", "--set", "minjerk-7"];
        args.extend(flags);
        let lines = piped(&args, &input, &[7, 30], 0);
        let segments = &lines[..lines.len() - 1];
        assert!(segments.iter().any(|s| s["kind"] == "rest"), "{segments:?}");
        let last = segments.last().unwrap();
        assert!(
            (last["t_end"].as_f64().unwrap() - 3.0).abs() < 1e-9,
            "{last}"
        );
    }
}

#[test]
fn a_header_the_columns_cannot_read_ends_the_stream() {
    let o = decomp_with_stdin(&["stream", "--brush", "0.1"], b"a,b,c\n1,2,3\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("line 1"), "{}", stderr(&o));
}

#[test]
fn a_stream_needs_a_brush_and_refuses_bad_options() {
    let o = decomp(&["stream"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--drawing-area LEN or --brush W"),
        "{}",
        stderr(&o)
    );
    let o = decomp(&["stream", "--brush", "0.1", "--anchors", "least-squares"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--anchors"), "{}", stderr(&o));
}

#[test]
fn a_model_labels_the_stream_as_its_segments_become_final() {
    let dir = common::scratch("stream-model");
    let model = dir.join("m.json");
    let o = decomp(&[
        "classify",
        "train",
        &fixture("uci"),
        "--out",
        model.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(fixture("uci/h_02.csv")).unwrap();
    let lines = piped(
        &["--brush", "0.45", "--model", model.to_str().unwrap()],
        &text,
        &[9],
        0,
    );
    let labels: Vec<&serde_json::Value> = lines.iter().filter(|l| l["label"].is_string()).collect();
    assert!(labels.len() >= 2, "{lines:?}");
    // A label line follows the segments that became final at its sample count, or says that
    // the label of the reading so far changed; segments that became final are followed by one.
    let mut previous: Option<&str> = None;
    for (k, l) in lines.iter().enumerate() {
        if l["label"].is_string() && l.get("final").is_none() {
            let after_final = k > 0 && lines[k - 1]["final_at"] == l["at"];
            assert!(after_final || previous != l["label"].as_str(), "{l}");
            previous = l["label"].as_str();
        }
        if l["final_at"].is_number() && lines[k + 1]["final_at"] != l["final_at"] {
            assert_eq!(lines[k + 1]["at"], l["final_at"], "{}", lines[k + 1]);
        }
    }
    // The last: the whole reading against the whole references; a training letter is its own
    // nearest reference.
    let last = labels.last().unwrap();
    assert_eq!(
        (last["label"].as_str(), last["final"].as_bool()),
        (Some("h"), Some(true))
    );
    // A model of another set is refused.
    let o = decomp(&[
        "stream",
        "--brush",
        "0.45",
        "--set",
        "minjerk-7",
        "--model",
        model.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("give --set minjerk-51"),
        "{}",
        stderr(&o)
    );
}
