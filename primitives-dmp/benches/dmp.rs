//! DMP costs: learning a 1000-sample demonstration (with a learner built once, and from scratch),
//! a 1000-step rollout, and evaluating a tabulated DMP at 1000 times.
//!
//! `cargo bench -p primitives-dmp --bench dmp`

use criterion::{Criterion, criterion_group, criterion_main};
use decomp_core::{Trajectory, Vec3};
use primitives_dmp::{DmpConfig, Learner, Method};
use std::hint::black_box;

/// A smooth S-shaped stroke of `n` samples, uniform in time.
fn demonstration(n: usize) -> Trajectory {
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            let a = std::f64::consts::TAU * t;
            [3.0 * t + 0.6 * a.sin(), 1.2 * (0.5 * a).sin() * a.cos()]
        })
        .collect();
    Trajectory::from_xy(&pts).expect("finite samples")
}

fn dmp(c: &mut Criterion) {
    let demo = demonstration(1000);
    let mut group = c.benchmark_group("dmp");
    for basis in [30, 50] {
        let config = DmpConfig::with_basis(basis);
        for method in Method::ALL {
            let learner = Learner::new(config, method).expect("valid config");
            group.bench_function(format!("learn/{method}/{basis}-basis/1000-samples"), |b| {
                b.iter(|| learner.learn(black_box(&demo)).expect("learns"))
            });
        }
        group.bench_function(format!("learner+learn/positions/{basis}-basis"), |b| {
            b.iter(|| {
                Learner::new(config, Method::Positions)
                    .expect("valid config")
                    .learn(black_box(&demo))
                    .expect("learns")
            })
        });
        let learned = Learner::new(config, Method::Positions)
            .and_then(|l| l.learn(&demo))
            .expect("learns");
        group.bench_function(format!("rollout/{basis}-basis/1000-steps"), |b| {
            b.iter(|| learned.dmp.rollout_chord(black_box(1000)))
        });
        let s: Vec<f64> = (0..1000).map(|k| (k as f64 + 0.5) / 1000.0).collect();
        let mut out = vec![Vec3::zeros(); s.len()];
        group.bench_function(format!("eval/{basis}-basis/1000-times"), |b| {
            b.iter(|| learned.dmp.positions_into(black_box(&s), &mut out))
        });
    }
    group.finish();
}

criterion_group!(benches, dmp);
criterion_main!(benches);
