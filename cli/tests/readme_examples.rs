//! Every command in the README's and the user's guide's shell examples runs on a fresh clone:
//! the `decomp` lines of their `sh` blocks, run as `common::examples` runs the help's examples
//! (a scratch folder holding the files they name), and the data they name is in the repository.

mod common;

use std::path::Path;

use common::examples::{example_folder, run_examples};

fn readme() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../README.md")).unwrap()
}

/// The guide's pages (`docs/guide/src/*.md`), by name.
fn guide() -> Vec<(String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/guide/src");
    let mut pages: Vec<(String, String)> = std::fs::read_dir(&src)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    pages.sort();
    pages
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
fn every_readme_and_guide_example_runs() {
    let mut examples = readme_examples(&readme());
    assert!(
        examples.len() >= 10,
        "only {} examples found in the README",
        examples.len()
    );
    for (_, page) in guide() {
        examples.extend(readme_examples(&page));
    }
    assert!(
        examples.len() >= 40,
        "only {} examples found",
        examples.len()
    );
    let dir = example_folder("readme-examples");
    run_examples(&dir, examples);
}

/// Every page of the guide is in its table of contents, and every page the table names exists.
#[test]
fn the_guide_lists_every_page() {
    let pages = guide();
    let summary = &pages.iter().find(|(n, _)| n == "SUMMARY.md").unwrap().1;
    for (name, _) in &pages {
        if name != "SUMMARY.md" {
            assert!(
                summary.contains(&format!("({name})")),
                "{name} is not in SUMMARY.md"
            );
        }
    }
    for line in summary.lines() {
        if let Some(at) = line.find("](") {
            let target = &line[at + 2..line.len() - 1];
            assert!(
                pages.iter().any(|(n, _)| n == target),
                "SUMMARY.md names {target}"
            );
        }
    }
}

#[test]
fn the_data_the_readme_names_is_in_the_repository() {
    let text = readme();
    assert!(!text.contains("../shared"), "the README names ../shared");
    for (name, page) in guide() {
        assert!(
            !page.contains("../shared"),
            "the guide's {name} names ../shared"
        );
    }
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
