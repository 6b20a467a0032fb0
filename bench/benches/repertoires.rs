//! Time per decomposition for every set x strategy on the fixed inputs of `decomp-bench`, and
//! the peers (geo's Ramer-Douglas-Peucker, kurbo's `simplify_bezpath`) on the same polylines at
//! half the brush.
//!
//! `cargo bench -p decomp-bench` (a few minutes). The optimal strategy runs on the two long
//! inputs with minjerk-7 only, to keep the whole run short; the report binary measures it with
//! every set.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use decomp_bench::{brush, inputs, kurbo_segments, rdp, sets};
use decomp_core::{Decomposer, Options, Strategy};

fn repertoires(c: &mut Criterion) {
    let inputs = inputs().expect("fixed inputs");
    let (sets, _) = sets().expect("sets");
    for input in &inputs {
        let long = input.samples() > 2000;
        let mut group = c.benchmark_group(input.name);
        group
            .sample_size(10)
            .warm_up_time(std::time::Duration::from_millis(500))
            .measurement_time(std::time::Duration::from_secs(2));
        for s in &sets {
            let d = Decomposer::new(&s.set).expect("valid set");
            for strategy in Strategy::ALL {
                if long && strategy == Strategy::Optimal && s.label != "minjerk-7" {
                    continue;
                }
                let mut o = Options::default();
                o.strategy = strategy;
                group.bench_function(format!("{}/{strategy}", s.label), |b| {
                    b.iter(|| {
                        d.decompose_drawing(black_box(&input.strokes), &o)
                            .expect("decomposes")
                    })
                });
            }
        }
        let eps = brush(input).expect("brush") / 2.0;
        group.bench_function("peer/geo-rdp", |b| {
            b.iter(|| rdp(black_box(&input.strokes), eps))
        });
        group.bench_function("peer/kurbo-subdivide", |b| {
            b.iter(|| kurbo_segments(black_box(&input.strokes), eps, false))
        });
        group.bench_function("peer/kurbo-optimize", |b| {
            b.iter(|| kurbo_segments(black_box(&input.strokes), eps, true))
        });
        group.finish();
    }
}

criterion_group!(benches, repertoires);
criterion_main!(benches);
