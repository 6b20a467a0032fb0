//! What recognition costs (issue 16): training a model, the nearest-reference search alone
//! (`Model::nearest`, the part after the decomposition, target under 1 ms against 200
//! references), a whole prediction (decomposition and search), and the raw-sample DTW baseline's
//! search for comparison.
//!
//! `cargo bench -p decomp-bench --bench classify`. It reads the 200 UCI characters of
//! `../shared/data/uci_chartraj` when that folder exists, and the repository's 40-letter fixture
//! otherwise; the group's name says which and how many references.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use decomp_bench::root;
use decomp_core::{Decomposer, Options};
use decomp_eval::Dataset;
use decomp_recognition::{Curve, DTW_BAND, Model, descriptor, drawn, dtw};

fn classify(c: &mut Criterion) {
    let shared = root().join("../shared/data/uci_chartraj");
    let folder = if shared.is_dir() {
        shared
    } else {
        root().join("tests/fixtures/uci")
    };
    let data = Dataset::load(&folder).expect("labelled letters");
    let items: Vec<(String, String, decomp_core::Trajectory)> = data
        .items
        .iter()
        .map(|i| {
            let label = i.label.clone().expect("labelled");
            (i.name.clone(), label, i.trajectory.clone())
        })
        .collect();
    let set = primitives_learned::Registry::new()
        .resolve("minjerk-51")
        .expect("built-in set");
    let options = Options::default();
    let model = Model::train(&set, &options, &items).expect("trains");
    let d = Decomposer::new(&set).expect("valid set").options(options);
    // Each query is searched among the other references, as in leave-one-out.
    let queries: Vec<(Curve, Model)> = (0..items.len())
        .map(|k| {
            let r = d.decompose(&items[k].2).expect("decomposes");
            let mut others = model.clone();
            others.references.remove(k);
            (descriptor(&drawn(&set, &r)), others)
        })
        .collect();
    let raw: Vec<Curve> = items
        .iter()
        .map(|i| descriptor(&Curve::of_trajectory(&i.2)))
        .collect();
    let mut group = c.benchmark_group(format!("classify-{}-references", items.len() - 1));
    group
        .sample_size(10)
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(3));
    let mut k = 0;
    group.bench_function("nearest (after the decomposition)", |b| {
        b.iter(|| {
            k = (k + 1) % queries.len();
            let (q, others) = &queries[k];
            others.nearest(black_box(q)).expect("has references")
        })
    });
    let mut k = 0;
    group.bench_function("predict (decomposition and search)", |b| {
        b.iter(|| {
            k = (k + 1) % queries.len();
            queries[k]
                .1
                .predict_with(&d, black_box(&items[k].2))
                .expect("predicts")
        })
    });
    let mut k = 0;
    group.bench_function("baseline: raw-sample DTW search", |b| {
        b.iter(|| {
            k = (k + 1) % raw.len();
            (0..raw.len())
                .filter(|&j| j != k)
                .map(|j| dtw(black_box(&raw[k]), &raw[j], DTW_BAND))
                .fold(f64::INFINITY, f64::min)
        })
    });
    group.bench_function("train (all references, all threads)", |b| {
        b.iter(|| Model::train(&set, &options, black_box(&items)).expect("trains"))
    });
    group.finish();
}

criterion_group!(benches, classify);
criterion_main!(benches);
