//! A similarity of the input (rotation, uniform scale, translation) does not change the reading:
//! the same decomposition points and the same primitives.

use decomp_core::{Decomposer, Strategy, Trajectory, Vec3};
use decomp_tests::chain;
use proptest::prelude::*;

fn transformed(t: &Trajectory, angle: f64, scale: f64, shift: [f64; 2]) -> Trajectory {
    let (s, c) = angle.sin_cos();
    let pts = t
        .points()
        .iter()
        .map(|p| {
            Vec3::new(
                scale * (c * p.x - s * p.y) + shift[0],
                scale * (s * p.x + c * p.y) + shift[1],
                0.0,
            )
        })
        .collect();
    Trajectory::new(2, pts).unwrap()
}

fn reading(
    set: &primitives_minjerk::MinJerkSet,
    strategy: Strategy,
    t: &Trajectory,
) -> (Vec<usize>, Vec<usize>) {
    let r = Decomposer::new(set)
        .unwrap()
        .strategy(strategy)
        .decompose(t)
        .unwrap();
    (
        r.decomposition_points(),
        r.segments.iter().filter_map(|s| s.primitive()).collect(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn similarity_keeps_the_reading(
        angle in 0.0..std::f64::consts::TAU,
        log_scale in (0.01f64).ln()..(100.0f64).ln(),
        dx in -100.0..100.0f64,
        dy in -100.0..100.0f64,
    ) {
        let set = primitives_minjerk::builtin("minjerk-51").unwrap();
        let parts = [(12, [1.0, 0.4]), (37, [0.2, -1.2]), (3, [-0.8, -0.5])];
        let (base, _) = chain(&set, [0.0, 0.0], &parts, 90);
        let moved = transformed(&base, angle, log_scale.exp(), [dx, dy]);
        for strategy in [Strategy::Paper, Strategy::Refined] {
            prop_assert_eq!(reading(&set, strategy, &base), reading(&set, strategy, &moved), "{:?}", strategy);
        }
    }
}
