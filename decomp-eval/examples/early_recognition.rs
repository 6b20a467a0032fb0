//! Early recognition (issue 27): labelled demonstrations split at random into references and
//! queries (`Dataset::split`, seed 27); each query cut after the first fraction F of its
//! samples, decomposed, and labelled from the curve its symbols draw
//! (`Model::nearest_partial`: the beginnings of the references that fit best). Beside it: the
//! same curve against the whole references (`Model::nearest`, what `classify predict` does), and
//! the baseline the issue names, raw-sample DTW between the query's first F and each
//! reference's first F (told how much of each reference to compare, which the others are not).
//!
//! ```text
//! cargo run --release -p decomp-eval --example early_recognition -- [FOLDER] [FRACTIONS] [TRAIN]
//! ```
//! FOLDER defaults to ../shared/data/uci_chartraj, FRACTIONS to 0.3,0.5,0.7,1, TRAIN (the
//! references' share) to 0.5.

use decomp_core::{Decomposer, Options, Trajectory};
use decomp_eval::Dataset;
use decomp_recognition::{Curve, DTW_BAND, Model, descriptor, drawn, dtw};

/// The first `fraction` of `t`'s samples (at least 2).
fn beginning(t: &Trajectory, fraction: f64) -> Result<Trajectory, decomp_core::Error> {
    let n = ((fraction * t.len() as f64).ceil() as usize).clamp(2, t.len());
    t.part(0..n)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let folder = args
        .first()
        .map_or("../shared/data/uci_chartraj", String::as_str);
    let fractions: Vec<f64> = args
        .get(1)
        .map_or("0.3,0.5,0.7,1", String::as_str)
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let train: f64 = args.get(2).map_or(Ok(0.5), |s| s.parse())?;
    let data = Dataset::load(std::path::Path::new(folder))?;
    let (refs, queries) = data.split(train, 27);
    let label = |i: &decomp_eval::Item| i.label.clone().unwrap_or_default();
    let items: Vec<(String, String, Trajectory)> = refs
        .items
        .iter()
        .map(|i| (i.name.clone(), label(i), i.trajectory.clone()))
        .collect();
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let options = Options::default();
    let model = Model::train(&set, &options, &items)?;
    let d = Decomposer::new(&set)?.options(options);
    println!(
        "{folder}: {} references, {} queries (split seed 27); minjerk-51, refined",
        refs.items.len(),
        queries.items.len()
    );
    println!(
        "| first fraction | symbols, beginnings of the references | symbols, whole references | raw-sample DTW against the references' same fraction |"
    );
    println!("|---|---|---|---|");
    for &f in &fractions {
        let raw_refs: Vec<Curve> = refs
            .items
            .iter()
            .map(|i| {
                Ok(descriptor(&Curve::of_trajectory(&beginning(
                    &i.trajectory,
                    f,
                )?)))
            })
            .collect::<Result<_, decomp_core::Error>>()?;
        let (mut partial, mut whole, mut raw) = (0, 0, 0);
        for q in &queries.items {
            let truth = label(q);
            let cut = beginning(&q.trajectory, f)?;
            let r = d.decompose(&cut)?;
            let drawn = drawn(&set, &r);
            partial += usize::from(model.nearest_partial(&drawn)?.label == truth);
            whole += usize::from(model.nearest(&descriptor(&drawn))?.label == truth);
            let query = descriptor(&Curve::of_trajectory(&cut));
            let nearest = raw_refs
                .iter()
                .enumerate()
                .map(|(k, c)| (dtw(&query, c, DTW_BAND), k))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((_, k)) = nearest {
                raw += usize::from(label(&refs.items[k]) == truth);
            }
        }
        let share = |n: usize| 100.0 * n as f64 / queries.items.len().max(1) as f64;
        println!(
            "| {f} | {:.1} % | {:.1} % | {:.1} % |",
            share(partial),
            share(whole),
            share(raw)
        );
    }
    Ok(())
}
