//! Properties of every strategy on random valid inputs: segments that cover the samples end to
//! end, a reproduction through every decomposition point when the anchors are the samples, the
//! same reading after an exact similarity of the input, and byte-identical JSON for the same
//! input.

use decomp_core::{Anchors, Decomposer, Options, Strategy, Trajectory, Vec3};
use decomp_eval::{SyntheticSpec, synthetic_case};
use decomp_tests::assert_well_formed;
use proptest::prelude::*;

const STRATEGIES: [Strategy; 3] = [Strategy::Paper, Strategy::Refined, Strategy::Optimal];

/// Rounds to multiples of 2^-20, so that the similarities below are exact in floating point.
fn dyadic(v: f64) -> f64 {
    (v * 1_048_576.0).round() / 1_048_576.0
}

/// A random valid input: a chain of the 51-set's primitives (with noise when `noise` > 0), or a
/// random walk, on the dyadic grid.
fn input(kind: u8, seed: u64, noise: f64, steps: &[(f64, f64)]) -> Trajectory {
    let points: Vec<Vec3> = if kind == 0 {
        let set = primitives_minjerk::builtin("minjerk-51").unwrap();
        let spec = SyntheticSpec {
            noise,
            samples_per_unit: 40.0,
            ..SyntheticSpec::default()
        };
        let c = synthetic_case(&set, &spec, seed, 0).unwrap();
        c.trajectory.points().to_vec()
    } else {
        let mut p = Vec3::zeros();
        std::iter::once(p)
            .chain(steps.iter().map(|&(dx, dy)| {
                p += Vec3::new(dx, dy, 0.0);
                p
            }))
            .collect()
    };
    let points = points
        .iter()
        .map(|p| Vec3::new(dyadic(p.x), dyadic(p.y), 0.0))
        .collect();
    Trajectory::new(2, points).unwrap()
}

/// An exact similarity: `quarter` quarter turns, a scale of 2^`power`, an integer shift.
fn similar(t: &Trajectory, quarter: u8, power: i32, shift: (i32, i32)) -> Trajectory {
    let scale = 2f64.powi(power);
    let points = t
        .points()
        .iter()
        .map(|p| {
            let (x, y) = match quarter % 4 {
                0 => (p.x, p.y),
                1 => (-p.y, p.x),
                2 => (-p.x, -p.y),
                _ => (p.y, -p.x),
            };
            Vec3::new(
                scale * x + f64::from(shift.0),
                scale * y + f64::from(shift.1),
                0.0,
            )
        })
        .collect();
    Trajectory::new(2, points).unwrap()
}

fn options(strategy: Strategy, anchors: Option<Anchors>) -> Options {
    let mut o = Options::default();
    o.strategy = strategy;
    o.anchors = anchors;
    o
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    #[test]
    fn every_strategy_covers_the_samples_and_passes_through_its_points(
        kind in 0u8..2,
        seed in 0u64..10_000,
        noise in prop_oneof![Just(0.0), 0.001..0.01f64],
        steps in prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), 1..120),
    ) {
        let set = primitives_minjerk::builtin("minjerk-7").unwrap();
        let d = Decomposer::new(&set).unwrap();
        let t = input(kind, seed, noise, &steps);
        for strategy in STRATEGIES {
            for anchors in [None, Some(Anchors::Samples)] {
                let r = d.decompose_with(&t, &options(strategy, anchors)).unwrap();
                // Contiguous segments from 0 to n - 1, a frame drawing each, and with anchors on
                // the samples the reproduction equal to the input at every decomposition point.
                assert_well_formed(&t, &r);
                if anchors == Some(Anchors::Samples) {
                    prop_assert_eq!(r.anchors, Anchors::Samples);
                }
            }
        }
    }

    #[test]
    fn an_exact_similarity_keeps_the_reading_and_the_same_input_the_same_json(
        kind in 0u8..2,
        seed in 0u64..10_000,
        steps in prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), 1..120),
        quarter in 0u8..4,
        power in -4i32..5,
        shift in (-1000i32..1000, -1000i32..1000),
    ) {
        let set = primitives_minjerk::builtin("minjerk-51").unwrap();
        let t = input(kind, seed, 0.0, &steps);
        let moved = similar(&t, quarter, power, shift);
        for strategy in STRATEGIES {
            let o = options(strategy, None);
            let d = Decomposer::new(&set).unwrap();
            let a = d.decompose_with(&t, &o).unwrap();
            let b = d.decompose_with(&moved, &o).unwrap();
            prop_assert_eq!(a.decomposition_points(), b.decomposition_points(), "{:?}", strategy);
            let primitives = |r: &decomp_core::Decomposition| -> Vec<usize> {
                r.segments.iter().filter_map(|s| s.primitive()).collect()
            };
            prop_assert_eq!(primitives(&a), primitives(&b), "{:?}", strategy);
            // The same input, decomposed again by a new decomposer: the same bytes.
            let again = Decomposer::new(&set).unwrap().decompose_with(&t, &o).unwrap();
            let json = |r: &decomp_core::Decomposition| {
                serde_json::to_string(&r.to_record().with_demonstration(&t)).unwrap()
            };
            prop_assert_eq!(json(&a), json(&again));
        }
    }
}
