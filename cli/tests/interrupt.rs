//! An interrupted batch: SIGINT and SIGKILL at several moments leave only whole results and a
//! whole summary (or none), and `--resume` finishes with the bytes of an uninterrupted run.
#![cfg(unix)]

mod common;

use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use common::{fixture, scratch};

/// The non-hidden files of a folder and their bytes (hidden ones are the atomic writes'
/// temporary files, which a kill may leave).
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return BTreeMap::new();
    };
    entries
        .map(|e| e.unwrap().path())
        .filter(|p| !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p.file_name().unwrap().to_string_lossy().into_owned(), bytes)
        })
        .collect()
}

fn batch(input: &Path, out: &Path, resume: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_decomp"));
    c.args([
        "batch",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    // The optimal strategy on one thread: a batch of a second or more, long enough to interrupt.
    c.args(["--strategy", "optimal", "--jobs", "1"]);
    if resume {
        c.arg("--resume");
    }
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

#[test]
fn an_interrupted_batch_leaves_whole_files_and_resumes_to_the_same_bytes() {
    let dir = scratch("interrupt");
    let input = dir.join("in");
    std::fs::create_dir_all(&input).unwrap();
    for folder in ["uci", "pbdlib"] {
        for e in std::fs::read_dir(fixture(folder)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "csv") && !p.ends_with("_index.csv") {
                // Each letter three times over: long enough a batch to be cut short however
                // fast the strategy gets.
                let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
                for copy in 0..3 {
                    std::fs::copy(&p, input.join(format!("{stem}-{copy}.csv"))).unwrap();
                }
            }
        }
    }
    let reference = dir.join("reference");
    let o = batch(&input, &reference, false).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let expected = files(&reference);
    assert!(expected.contains_key("summary.csv") && expected.len() > 60);
    // Moments from a fixed sequence, spread over the batch's run.
    let mut state = 12345u64;
    let mut cut_short = 0;
    for run in 0..6 {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        let delay = 50 + (state >> 33) % 450;
        let out = dir.join(format!("run-{run}"));
        let mut child = batch(&input, &out, false).spawn().unwrap();
        std::thread::sleep(Duration::from_millis(delay));
        let sigint = run % 2 == 0;
        if sigint {
            let pid = child.id().to_string();
            Command::new("kill").args(["-INT", &pid]).status().unwrap();
        } else {
            child.kill().unwrap();
        }
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        // A signal that arrives before the process has installed its handler (the first
        // moments of its start, on a loaded machine) ends it before it writes anything.
        let before_handler = o.status.code().is_none() && files(&out).is_empty();
        if sigint && !o.status.success() && !before_handler {
            // Ended cleanly by the handler: exit 130 and a message saying how to go on.
            assert_eq!(
                o.status.code(),
                Some(130),
                "run {run} after {delay} ms: {err}"
            );
            assert!(
                err.contains("interrupted") && err.contains("--resume"),
                "{err}"
            );
        }
        // Every file present is whole: the reference's bytes.
        let present = files(&out);
        cut_short += usize::from(present.len() < expected.len());
        for (name, bytes) in present {
            assert_eq!(
                Some(&bytes),
                expected.get(&name),
                "run {run} after {delay} ms: {name} differs"
            );
        }
        // --resume finishes the rest with the same bytes as an uninterrupted run.
        let o = batch(&input, &out, true).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert!(
            files(&out) == expected,
            "run {run}: the resumed batch differs"
        );
    }
    // The moments fell inside the batch (a run that finished first proves nothing).
    assert!(cut_short >= 4, "only {cut_short} of 6 runs were cut short");
}
