//! Cost per sample of a reading in D dimensions (issue 26's target: at most D times the 2D
//! cost): eight synthetic trajectories per dimension (three minjerk-51 primitives, each laid in a
//! random plane of R^D through its chord; `SyntheticSpec::dim`), read by `paper` and `refined`,
//! for D = 2, 3, 7 and 12. Criterion reports the throughput in samples per second.
//!
//! `cargo bench -p decomp-eval --bench dimensions`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use decomp_core::{Decomposer, Strategy};
use decomp_eval::{SyntheticSpec, synthetic_case};
use std::hint::black_box;

/// Trajectories per dimension.
const CASES: u64 = 8;

fn dimensions(c: &mut Criterion) {
    let set = primitives_minjerk::builtin("minjerk-51").expect("built-in set");
    for strategy in [Strategy::Paper, Strategy::Refined] {
        let d = Decomposer::new(&set).expect("valid set").strategy(strategy);
        let mut group = c.benchmark_group(format!("dimensions/{strategy}"));
        group.sample_size(10);
        for dim in [2, 3, 7, 12] {
            let spec = SyntheticSpec {
                dim,
                ..SyntheticSpec::default()
            };
            let cases: Vec<_> = (0..CASES)
                .map(|i| {
                    synthetic_case(&set, &spec, 1, i)
                        .expect("synthetic case")
                        .trajectory
                })
                .collect();
            let samples: usize = cases.iter().map(|t| t.len()).sum();
            group.throughput(Throughput::Elements(samples as u64));
            group.bench_function(format!("{dim}D"), |b| {
                b.iter(|| {
                    for t in &cases {
                        black_box(d.decompose(black_box(t)).expect("decomposes"));
                    }
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, dimensions);
criterion_main!(benches);
