//! The curve a decomposition draws from its symbols alone: what every symbolic classifier reads
//! in place of the raw samples.

use decomp_core::{Decomposition, PrimitiveSource, Segment};

use crate::Curve;

/// Points per segment when a decomposition is drawn from its symbols.
pub const POINTS_PER_SEGMENT: usize = 33;

/// The curve a decomposition draws from its symbols alone: each segment's primitive sampled at
/// [`POINTS_PER_SEGMENT`] uniform times in its chord frame and placed by the segment's
/// transform (in R^D for a demonstration of D >= 4 dimensions); a rest or a dwell is the point
/// it holds. Of width 3 for a 2D or 3D demonstration, D otherwise (as [`Curve::of_trajectory`]).
///
/// ```
/// use decomp_core::{Decomposer, Trajectory};
/// use decomp_recognition::{POINTS_PER_SEGMENT, drawn};
/// let set = primitives_minjerk::builtin("minjerk-7")?;
/// let l = Trajectory::from_xy(&[[0.0, 1.0], [0.0, 0.5], [0.0, 0.0], [0.25, 0.0], [0.5, 0.0]])?;
/// let r = Decomposer::new(&set)?.decompose(&l)?;
/// let c = drawn(&set, &r);
/// assert_eq!(c.len(), r.fitted_segments() * POINTS_PER_SEGMENT);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn drawn<S: PrimitiveSource + ?Sized>(set: &S, r: &Decomposition) -> Curve {
    let mut out = Curve::new(if r.dim > 3 { r.dim } else { 3 });
    for s in &r.segments {
        match segment_curve(set, s) {
            Some(c) if c.width() == out.width() => out.extend(&c),
            _ => out.push(r.reproduced(s.start)),
        }
    }
    out
}

/// What one segment contributes to [`drawn`]: its primitive sampled at [`POINTS_PER_SEGMENT`]
/// uniform times and placed by its transform; None for a rest, a dot or a dwell (and for a
/// primitive not in `set`), which [`drawn`] draws as the point they hold. A stream's final
/// segments are drawn one by one with it (`decomp stream --model`).
pub fn segment_curve<S: PrimitiveSource + ?Sized>(set: &S, s: &Segment) -> Option<Curve> {
    let primitive = s.primitive().filter(|&p| p < set.len())?;
    let samples = set.sample(primitive, POINTS_PER_SEGMENT);
    // A segment of a D >= 4 demonstration also has a frame: that of its fold into 3D.
    if let Some(placement) = s.placement() {
        let mut c = Curve::new(placement.dim());
        for p in samples {
            c.push(&placement.to_world(p));
        }
        return Some(c);
    }
    let frame = s.frame()?;
    let placed: Vec<_> = samples.into_iter().map(|c| frame.to_world(c)).collect();
    Some(Curve::from_points(&placed))
}
