//! Time per decomposition of a 1000-sample trajectory (the paper's synthetic test, three
//! minjerk-51 primitives drawn at 333 samples per unit of chord) for each strategy and set.
//!
//! `cargo bench -p decomp-eval --bench strategies`

use criterion::{Criterion, criterion_group, criterion_main};
use decomp_core::{Decomposer, Strategy};
use decomp_eval::{SyntheticSpec, synthetic_case};
use std::hint::black_box;

fn strategies(c: &mut Criterion) {
    let s51 = primitives_minjerk::builtin("minjerk-51").expect("built-in set");
    let spec = SyntheticSpec {
        samples_per_unit: 333.0,
        ..SyntheticSpec::default()
    };
    let case = synthetic_case(&s51, &spec, 1, 0).expect("synthetic case");
    let n = case.trajectory.len();
    for set_name in ["minjerk-51", "minjerk-7"] {
        let set = primitives_minjerk::builtin(set_name).expect("built-in set");
        let mut group = c.benchmark_group(format!("{set_name}/{n}-samples"));
        group.sample_size(10);
        for strategy in Strategy::ALL {
            let d = Decomposer::new(&set).expect("valid set").strategy(strategy);
            group.bench_function(strategy.as_str(), |b| {
                b.iter(|| {
                    d.decompose(black_box(&case.trajectory))
                        .expect("decomposes")
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, strategies);
criterion_main!(benches);
