//! Every example in every `--help` runs: the examples are collected from the help texts
//! themselves, run by `bash` in a scratch folder holding the files they name (letters from the
//! fixtures), in an order where the examples that write a set or a folder come before those that
//! read it.
//!
//! Two substitutions keep the run short and free of `../shared`: the data folder
//! `../shared/data/uci_chartraj` is the repository's UCI fixtures, and the 100-trajectory
//! synthetic datasets (`synthetic:100:...`, `generate` without `--count`) have 3 trajectories.

mod common;

use std::path::Path;
use std::process::Command;

use common::{decomp, fixture, scratch, stdout};

/// The example lines of one help text (`  decomp ...` under `Examples:`), comments removed.
fn examples(help: &str) -> Vec<String> {
    let Some(start) = help.find("Examples:") else {
        return Vec::new();
    };
    help[start..]
        .lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .map(|l| l.split(" # ").next().unwrap_or(l).trim().to_string())
        .filter(|l| l.starts_with("decomp "))
        .collect()
}

/// The subcommands listed under `Commands:` (without `help`).
fn subcommands(help: &str) -> Vec<String> {
    let Some(start) = help.find("Commands:") else {
        return Vec::new();
    };
    help[start..]
        .lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

/// Every example of the binary's help texts, each once, in the order found.
fn all_examples() -> Vec<String> {
    let mut found = Vec::new();
    let mut queue: Vec<Vec<String>> = vec![vec![]];
    while let Some(path) = queue.pop() {
        let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
        args.push("--help");
        let help = stdout(&decomp(&args));
        for e in examples(&help) {
            if !found.contains(&e) {
                found.push(e);
            }
        }
        for c in subcommands(&help) {
            let mut p = path.clone();
            p.push(c);
            queue.push(p);
        }
    }
    found
}

/// What an example writes that others read: sets and folders first, then results.
fn rank(example: &str) -> u8 {
    if example.contains("generate") {
        0
    } else if (example.contains(".ron") && example.contains(" learn "))
        || example.contains("classify train")
    {
        1
    } else if example.contains(" batch ") || example.contains("--json result.json") {
        2
    } else {
        3
    }
}

#[test]
fn every_help_example_runs() {
    let dir = scratch("help-examples");
    let letter = |name: &str| std::fs::read_to_string(fixture(&format!("uci/{name}"))).unwrap();
    for (file, from) in [
        ("letter.csv", "a_01.csv"),
        ("a.csv", "a_01.csv"),
        ("b.csv", "b_01.csv"),
        ("c.csv", "c_01.csv"),
        ("h_01.csv", "h_01.csv"),
        // A letter that ends at rest stands in for an arm's log of reaches and pauses.
        ("arm-log.csv", "a_01.csv"),
    ] {
        std::fs::write(dir.join(file), letter(from)).unwrap();
    }
    for folder in ["letters", "demos", "data/one"] {
        std::fs::create_dir_all(dir.join(folder)).unwrap();
        for name in ["a_01.csv", "b_01.csv", "c_01.csv"] {
            std::fs::write(dir.join(folder).join(name), letter(name)).unwrap();
        }
    }
    // A word of two strokes, and a tablet's export with its own column names.
    let rows = |text: String, stroke: usize| -> Vec<String> {
        text.lines()
            .skip(1)
            .map(|l| format!("{l},{stroke}"))
            .collect()
    };
    let mut word = vec!["x,y,stroke".to_string()];
    word.extend(rows(letter("a_01.csv"), 1));
    word.extend(rows(letter("b_01.csv"), 2));
    std::fs::write(dir.join("word.csv"), word.join("\n") + "\n").unwrap();
    word[0] = "px,py,id".into();
    std::fs::write(dir.join("tablet.csv"), word.join("\n") + "\n").unwrap();
    let sets = Path::new(env!("CARGO_MANIFEST_DIR")).join("../sets");
    std::fs::copy(sets.join("arcs.ron"), dir.join("my-set.ron")).unwrap();
    // A set file in the older minimum-jerk dialect, for `sets convert`.
    std::fs::write(
        dir.join("old-set.ron"),
        "MinJerkSpec(name: \"old\", precision: 0.05, via_points: [(x: 0.5, y: 0.2)])\n",
    )
    .unwrap();
    std::fs::create_dir_all(dir.join("docs")).unwrap();
    std::fs::write(
        dir.join("docs/scaling.csv"),
        "series,samples,seconds\nrefined,1000,0.01\nrefined,10000,0.1\n",
    )
    .unwrap();

    let bin = Path::new(env!("CARGO_BIN_EXE_decomp")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let uci = fixture("uci");
    let mut all = all_examples();
    assert!(all.len() >= 30, "only {} examples found", all.len());
    all.sort_by_key(|e| rank(e));
    for example in &all {
        let line = example
            .replace("../shared/data/uci_chartraj", &uci)
            .replace("synthetic:100:", "synthetic:3:")
            .replace(
                "decomp generate --out synth",
                "decomp generate --count 3 --out synth",
            )
            .replace(
                "decomp generate --out noisy",
                "decomp generate --count 3 --out noisy",
            );
        // `pipefail`: an example in a pipeline fails when decomp does.
        let o = Command::new("bash")
            .args(["-o", "pipefail", "-c"])
            .arg(&line)
            .current_dir(&dir)
            .env("PATH", &path)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "`{example}` failed:\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}
