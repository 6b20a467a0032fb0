//! Running documented examples: a scratch folder holding the files they name (letters from the
//! fixtures), and a runner that takes them in an order where the examples that write a set or a
//! folder come before those that read it.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::{fixture, scratch};

/// A scratch folder with the files the examples name: letters (`letter.csv`, `a.csv`, ...),
/// folders of letters, a word of two strokes, a tablet's export, a 7-joint arm log, a set file
/// and an old-dialect one, and a scaling table.
pub fn example_folder(name: &str) -> PathBuf {
    let dir = scratch(name);
    let letter = |name: &str| std::fs::read_to_string(fixture(&format!("uci/{name}"))).unwrap();
    for (file, from) in [
        ("letter.csv", "a_01.csv"),
        ("a.csv", "a_01.csv"),
        ("b.csv", "b_01.csv"),
        ("c.csv", "c_01.csv"),
        ("h_01.csv", "h_01.csv"),
        // A letter that ends at rest stands in for an arm's log of reaches and pauses.
        ("arm-log.csv", "a_01.csv"),
        // A scribble: a letter of a class the model holds, as far as the test is concerned.
        ("scribble.csv", "z_01.csv"),
    ] {
        std::fs::write(dir.join(file), letter(from)).unwrap();
    }
    for folder in ["letters", "demos", "data/one", "test-letters"] {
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
    // A 7-joint arm's log at 100 Hz: smooth reaches, one joint angle per column, radians.
    let mut log = vec!["time,j1,j2,j3,j4,j5,j6,j7".to_string()];
    for k in 0..300 {
        let t = k as f64 / 100.0;
        let joints: Vec<String> = (0..7)
            .map(|j| {
                format!(
                    "{:.5}",
                    0.4 * ((j + 1) as f64 * 0.7 * t).sin() + 0.1 * j as f64
                )
            })
            .collect();
        log.push(format!("{t:.2},{}", joints.join(",")));
    }
    std::fs::write(dir.join("arm.log"), log.join("\n") + "\n").unwrap();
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
    dir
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

/// Runs every example with `bash -o pipefail` in `dir`, the built `decomp` first on the PATH,
/// after the substitutions that keep the run short and free of `../shared`: the UCI data
/// (`../shared/data/uci_chartraj` or the repository's `data/uci_chartraj`) is the fixtures'
/// 40 letters, and the 100-trajectory synthetic datasets have 3 trajectories. Fails naming the
/// example and its error output.
pub fn run_examples(dir: &Path, mut examples: Vec<String>) {
    let bin = Path::new(env!("CARGO_BIN_EXE_decomp")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let uci = fixture("uci");
    examples.sort_by_key(|e| rank(e));
    for example in &examples {
        let line = example
            .replace("../shared/data/uci_chartraj", &uci)
            .replace(" data/uci_chartraj", &format!(" {uci}"))
            .replace("synthetic:100:", "synthetic:3:")
            .replace("--count 100", "--count 3");
        // `generate` without a count writes 100 trajectories.
        let line = if line.contains("decomp generate") && !line.contains("--count") {
            line.replace("decomp generate", "decomp generate --count 3")
        } else {
            line
        };
        let o = Command::new("bash")
            .args(["-o", "pipefail", "-c"])
            .arg(&line)
            .current_dir(dir)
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
