//! The solver on arbitrary point arrays, finite or not, 2D or 3D, every strategy: a
//! decomposition whose segments cover the samples, or an error.
#![no_main]

use std::sync::OnceLock;

use decomp_core::{Decomposer, Options, Strategy, Trajectory, Vec3};
use libfuzzer_sys::fuzz_target;
use primitives_minjerk::MinJerkSet;

fn set() -> &'static MinJerkSet {
    static SET: OnceLock<MinJerkSet> = OnceLock::new();
    SET.get_or_init(|| primitives_minjerk::builtin("minjerk-7").expect("built in"))
}

fuzz_target!(|data: &[u8]| {
    let Some((&flags, rest)) = data.split_first() else {
        return;
    };
    let dim = if flags & 1 == 0 { 2 } else { 3 };
    let strategy =
        [Strategy::Paper, Strategy::Refined, Strategy::Optimal][(flags as usize >> 1) % 3];
    // Coordinates from 4-byte floats (every value, NaN and infinity among them), at most 400
    // samples so that a run stays short.
    let values: Vec<f64> = rest
        .chunks_exact(4)
        .map(|c| f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])))
        .collect();
    let points: Vec<Vec3> = values
        .chunks_exact(dim)
        .take(400)
        .map(|c| Vec3::new(c[0], c[1], if dim == 3 { c[2] } else { 0.0 }))
        .collect();
    let Ok(trajectory) = Trajectory::new(dim, points) else {
        return;
    };
    let mut options = Options::default();
    options.strategy = strategy;
    let Ok(decomposer) = Decomposer::new(set()) else {
        return;
    };
    if let Ok(r) = decomposer.decompose_with(&trajectory, &options) {
        let n = trajectory.len();
        assert_eq!(r.reproduction.len(), n);
        assert_eq!(r.segments.first().map(|s| s.start), Some(0));
        assert_eq!(r.segments.last().map(|s| s.end), Some(n - 1));
        assert!(r.segments.windows(2).all(|w| w[0].end == w[1].start));
    }
});
