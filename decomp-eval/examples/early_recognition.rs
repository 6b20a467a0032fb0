//! Early recognition (issue 27): labelled demonstrations split at random into references and
//! queries (`Dataset::split`); each query cut after the first fraction F of its samples,
//! decomposed, and labelled from the curve its symbols draw:
//! - `Model::nearest_partial`, the beginnings of the references with the model's cues (the
//!   clock, the path length and the pace, their weights chosen at training from the references
//!   alone), with the clock alone (the model's clock weight, the others 0), and with shapes
//!   alone (all weights 0);
//! - `Model::nearest`, the whole references (what `classify predict` does);
//! - the baseline the issue names, raw-sample DTW between the query's first F and each
//!   reference's first F (told how much of each reference to compare, which the others are not);
//! - the stream: the query pushed sample by sample into a `Stream` read by `StreamLabels`, and
//!   the label in force once F of its samples are read (at F = 1, the label of the whole
//!   reading that `decomp stream --model` writes last).
//!
//! ```text
//! cargo run --release -p decomp-eval --example early_recognition -- [FOLDER] [FRACTIONS] [TRAIN] [SEEDS]
//! ```
//! FOLDER defaults to data/uci_chartraj, FRACTIONS to 0.3,0.5,0.7,1, TRAIN (the
//! references' share) to 0.5, SEEDS (of the splits) to 27; with several seeds the last table
//! is their mean.

use decomp_core::{Brush, Decomposer, Options, Sample, Stream, StreamTables, Trajectory};
use decomp_eval::Dataset;
use decomp_recognition::{
    Curve, DTW_BAND, Model, StreamLabels, descriptor, drawn, dtw, first_part,
};

/// The label lines of a stream (samples read, label) and the label of its whole reading.
type Streamed = (Vec<(usize, String)>, Option<String>);

/// The labels a stream of `t` gives: (samples read, label) per label line, then the last.
fn streamed(
    set: &primitives_minjerk::MinJerkSet,
    tables: &StreamTables,
    model: &Model,
    t: &Trajectory,
    brush: f64,
) -> Result<Streamed, Box<dyn std::error::Error>> {
    let options = model.options.brush(Brush::Width(brush));
    let mut stream = Stream::with_tables(set, options, tables)?;
    let mut labels = StreamLabels::new(model.clone());
    let mut said = Vec::new();
    for k in 0..t.len() {
        let finals = stream.push(&Sample::at(t.sample(k)))?;
        labels.observe(t.sample(k));
        if let Some(p) = labels.update(&stream, &finals)? {
            said.push((stream.samples(), p.label));
        }
    }
    let (rest, summary) = stream.finish()?;
    if let Some(p) = labels.finished(set, &rest)? {
        said.push((summary.samples, p.label));
    }
    Ok((said, labels.last()?.map(|p| p.label)))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let folder = args.first().map_or("data/uci_chartraj", String::as_str);
    let fractions: Vec<f64> = args
        .get(1)
        .map_or("0.3,0.5,0.7,1", String::as_str)
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let train: f64 = args.get(2).map_or(Ok(0.5), |s| s.parse())?;
    let seeds: Vec<u64> = args
        .get(3)
        .map_or("27", String::as_str)
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let data = Dataset::load(std::path::Path::new(folder))?;
    let set = primitives_minjerk::builtin("minjerk-51")?;
    let options = Options::default();
    let d = Decomposer::new(&set)?.options(options);
    let tables = Stream::new(&set, options.brush(Brush::Width(1.0)))?.tables();
    let label = |i: &decomp_eval::Item| i.label.clone().unwrap_or_default();
    const COLUMNS: usize = 6;
    let mut total = vec![[0.0; COLUMNS]; fractions.len()];
    for &seed in &seeds {
        let (refs, queries) = data.split(train, seed);
        let items: Vec<(String, String, Trajectory)> = refs
            .items
            .iter()
            .map(|i| (i.name.clone(), label(i), i.trajectory.clone()))
            .collect();
        let model = Model::train(&set, &options, &items)?;
        let clock_only = Model {
            length_weight: 0.0,
            pace_weight: 0.0,
            ..model.clone()
        };
        let shapes_only = Model {
            time_weight: 0.0,
            ..clock_only.clone()
        };
        let streams = queries
            .items
            .iter()
            .map(|q| {
                // The brush of the offline reading of the whole demonstration (a stream is
                // told it).
                let brush = d.decompose(&q.trajectory)?.brush;
                streamed(&set, &tables, &model, &q.trajectory, brush)
            })
            .collect::<Result<Vec<_>, _>>()?;
        println!(
            "\n{folder}: {} references, {} queries (split seed {seed}); minjerk-51, refined; the weights chosen at training: clock {}, path length {}, pace {}",
            refs.items.len(),
            queries.items.len(),
            model.time_weight,
            model.length_weight,
            model.pace_weight
        );
        println!(
            "| first fraction | beginnings with the three cues | with the clock alone | shapes alone | whole references | the stream's label then | raw-sample DTW told the fraction |"
        );
        println!("|---|---|---|---|---|---|---|");
        for (fi, &f) in fractions.iter().enumerate() {
            let raw_refs: Vec<Curve> = refs
                .items
                .iter()
                .map(|i| {
                    Ok(descriptor(&Curve::of_trajectory(&first_part(
                        &i.trajectory,
                        f,
                    )?)))
                })
                .collect::<Result<_, decomp_recognition::Error>>()?;
            let mut right = [0usize; COLUMNS];
            for (q, (said, last)) in queries.items.iter().zip(&streams) {
                let truth = label(q);
                let begun = first_part(&q.trajectory, f)?;
                let r = d.decompose(&begun)?;
                let drawn = drawn(&set, &r);
                let n = begun.len();
                let stream_label = if f >= 1.0 {
                    last.clone()
                } else {
                    said.iter()
                        .rev()
                        .find(|(at, _)| *at <= n)
                        .map(|s| s.1.clone())
                };
                let query = descriptor(&Curve::of_trajectory(&begun));
                let raw = raw_refs
                    .iter()
                    .enumerate()
                    .map(|(k, c)| (dtw(&query, c, DTW_BAND), k))
                    .min_by(|a, b| a.0.total_cmp(&b.0))
                    .map(|(_, k)| label(&refs.items[k]));
                let answers = [
                    Some(model.predict_partial_with(&d, &q.trajectory, f)?.label),
                    Some(clock_only.predict_partial_with(&d, &q.trajectory, f)?.label),
                    Some(
                        shapes_only
                            .predict_partial_with(&d, &q.trajectory, f)?
                            .label,
                    ),
                    Some(model.nearest(&descriptor(&drawn))?.label),
                    stream_label,
                    raw,
                ];
                for (r, a) in right.iter_mut().zip(answers) {
                    *r += usize::from(a.as_deref() == Some(truth.as_str()));
                }
            }
            let share = right.map(|n| 100.0 * n as f64 / queries.items.len().max(1) as f64);
            for (t, s) in total[fi].iter_mut().zip(share) {
                *t += s / seeds.len() as f64;
            }
            println!(
                "| {f} | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % |",
                share[0], share[1], share[2], share[3], share[4], share[5]
            );
        }
    }
    if seeds.len() > 1 {
        println!("\nMean over the {} splits:", seeds.len());
        println!(
            "| first fraction | beginnings with the three cues | with the clock alone | shapes alone | whole references | the stream's label then | raw-sample DTW told the fraction |"
        );
        println!("|---|---|---|---|---|---|---|");
        for (f, s) in fractions.iter().zip(&total) {
            println!(
                "| {f} | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % |",
                s[0], s[1], s[2], s[3], s[4], s[5]
            );
        }
    }
    Ok(())
}
