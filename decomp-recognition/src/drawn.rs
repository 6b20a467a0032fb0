//! The curve a decomposition draws from its symbols alone: what every symbolic classifier reads
//! in place of the raw samples.

use decomp_core::{Decomposition, PrimitiveSource, Vec3};

/// Points per segment when a decomposition is drawn from its symbols.
pub const POINTS_PER_SEGMENT: usize = 33;

/// The curve a decomposition draws from its symbols alone: each segment's primitive sampled at
/// [`POINTS_PER_SEGMENT`] uniform times in its chord frame and placed by the segment's
/// transform; a rest or a dwell is the point it holds.
pub fn drawn<S: PrimitiveSource + ?Sized>(set: &S, r: &Decomposition) -> Vec<Vec3> {
    let mut out = Vec::new();
    for s in &r.segments {
        match (s.primitive(), s.frame()) {
            (Some(primitive), Some(frame)) if primitive < set.len() => out.extend(
                set.sample(primitive, POINTS_PER_SEGMENT)
                    .into_iter()
                    .map(|c| frame.to_world(c)),
            ),
            _ => out.push(r.reproduction[s.start]),
        }
    }
    out
}
