//! Every command in the README's shell examples runs on a fresh clone: the `decomp` lines of its
//! `sh` blocks, run as `common::examples` runs the help's examples (a scratch folder holding the
//! files they name), and the data they name is in the repository.

mod common;

use std::path::Path;

use common::examples::{example_folder, run_examples};

fn readme() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../README.md")).unwrap()
}

/// The lines of the README's `sh` blocks that run `decomp`, comments removed; a live log
/// (`tail -f`) read to its end instead.
fn readme_examples(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut in_sh = false;
    for line in text.lines() {
        if let Some(tag) = line.strip_prefix("```") {
            in_sh = !in_sh && tag.trim() == "sh";
            continue;
        }
        let command = line.split(" # ").next().unwrap_or(line).trim();
        if in_sh && (command.starts_with("decomp ") || command.contains("| decomp ")) {
            found.push(command.replace("tail -f ", "cat "));
        }
    }
    found
}

#[test]
fn every_readme_example_runs() {
    let examples = readme_examples(&readme());
    assert!(
        examples.len() >= 30,
        "only {} examples found",
        examples.len()
    );
    let dir = example_folder("readme-examples");
    run_examples(&dir, examples);
}

#[test]
fn the_data_the_readme_names_is_in_the_repository() {
    let text = readme();
    assert!(!text.contains("../shared"), "the README names ../shared");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let uci = root.join("data/uci_chartraj");
    let csv = std::fs::read_dir(&uci)
        .unwrap()
        .filter(|e| {
            let name = e.as_ref().unwrap().file_name();
            let name = name.to_string_lossy();
            name.ends_with(".csv") && name != "_index.csv"
        })
        .count();
    assert_eq!(csv, 200);
    // The index labels every file.
    let index = std::fs::read_to_string(uci.join("_index.csv")).unwrap();
    assert_eq!(index.lines().count(), 201);
    assert!(root.join("data/README.md").exists());
}
