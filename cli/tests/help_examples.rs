//! Every example in every `--help` runs: the examples are collected from the help texts
//! themselves and run as `common::examples` runs them (a scratch folder holding the files they
//! name; the UCI data the fixtures' letters, synthetic datasets of 3 trajectories).

mod common;

use common::examples::{example_folder, run_examples};
use common::{decomp, stdout};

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

#[test]
fn every_help_example_runs() {
    let dir = example_folder("help-examples");
    let all = all_examples();
    assert!(all.len() >= 30, "only {} examples found", all.len());
    run_examples(&dir, all);
}
