//! Segments as shapes: resampled in their chord frame by normalised time or arc length, and the
//! distances between primitives' curves and paths.

use decomp_core::{Pairing, PrimitiveSource, Trajectory, Vec3};

use crate::cluster::Shape;

/// Points per primitive of a learned set: every segment is resampled at this many uniform values
/// of its pairing parameter (normalised time or arc length) in its chord frame.
pub const SHAPE_POINTS: usize = 33;

/// Samples `start..=end` of `traj` in the chord frame `frame` (un-mirrored), at `SHAPE_POINTS`
/// uniform values of `pairing`'s parameter - normalised time, or normalised arc length in the
/// chord frame (time when the segment has no length) - by linear interpolation; `None` for a
/// dwell (no frame).
pub(crate) fn shape(
    traj: &Trajectory,
    start: usize,
    end: usize,
    frame: Option<&decomp_core::ChordFrame>,
    pairing: Pairing,
) -> Option<Shape> {
    let frame = frame?;
    shape_by(
        traj,
        start,
        end,
        traj.dim(),
        |k| frame.to_chord(traj.point(k)),
        pairing,
    )
}

/// The shape of a decomposition's segment: in its chord frame, or for a trajectory in D >= 4
/// dimensions in the chord frame of its fold (its placement in R^D, `Segment::placement`:
/// the part of each sample outside the fold's 3D space is left out, as the fit left it out).
pub(crate) fn segment_shape(
    traj: &Trajectory,
    segment: &decomp_core::Segment,
    pairing: Pairing,
) -> Option<Shape> {
    match segment.placement() {
        Some(place) if traj.is_wide() => shape_by(
            traj,
            segment.start,
            segment.end,
            3,
            |k| place.to_chord(traj.sample(k)).0,
            pairing,
        ),
        _ => shape(traj, segment.start, segment.end, segment.frame(), pairing),
    }
}

/// The shape of samples `start..=end` as one segment: in the chord frame of their curve
/// ([`decomp_core::ChordFrame::of_curve`]); in D >= 4 dimensions, of their fold into 3D
/// ([`Trajectory::folded`]). `None` when they have no chord.
pub(crate) fn span_shape(
    traj: &Trajectory,
    start: usize,
    end: usize,
    pairing: Pairing,
) -> Option<Shape> {
    if !traj.is_wide() {
        let frame = decomp_core::ChordFrame::of_curve(traj.dim(), &traj.points()[start..=end])?;
        return shape(traj, start, end, Some(&frame), pairing);
    }
    let rows: Vec<&[f64]> = (start..=end).map(|k| traj.sample(k)).collect();
    let mut part = Trajectory::from_rows(&rows).ok()?;
    if traj.times().is_some() {
        part = part
            .with_times((start..=end).map(|k| traj.time(k)).collect())
            .ok()?;
    }
    let (folded, _) = part.folded().ok()?;
    let frame = decomp_core::ChordFrame::of_curve(3, folded.points())?;
    shape(&folded, 0, folded.len() - 1, Some(&frame), pairing)
}

/// [`shape`] with each sample's chord-frame point from `to_chord` and `dim` coordinates kept.
fn shape_by(
    traj: &Trajectory,
    start: usize,
    end: usize,
    dim: usize,
    to_chord: impl Fn(usize) -> Vec3,
    pairing: Pairing,
) -> Option<Shape> {
    if end <= start {
        return None;
    }
    let q: Vec<Vec3> = (start..=end).map(to_chord).collect();
    let (t0, t1) = (traj.time(start), traj.time(end));
    let times = || {
        (start..=end)
            .map(|k| (traj.time(k) - t0) / (t1 - t0))
            .collect()
    };
    let s = match pairing {
        Pairing::ArcLength => arc_fractions(&q).unwrap_or_else(times),
        _ => times(),
    };
    let mut out = Vec::with_capacity(SHAPE_POINTS * dim);
    for p in resample(&q, &s, SHAPE_POINTS) {
        out.extend_from_slice(&p.as_slice()[..dim]);
    }
    // The ends are the chord's by construction; rounding aside.
    out[..dim].fill(0.0);
    out[(SHAPE_POINTS - 1) * dim..].fill(0.0);
    out[(SHAPE_POINTS - 1) * dim] = 1.0;
    Some(out)
}

/// The straight line from (0, 0) to (1, 0) as a shape, drawn at constant speed.
pub(crate) fn straight(dim: usize) -> Shape {
    (0..SHAPE_POINTS)
        .flat_map(|k| {
            let mut p = vec![0.0; dim];
            p[0] = k as f64 / (SHAPE_POINTS - 1) as f64;
            p
        })
        .collect()
}

/// A flattened shape as points (z = 0 in 2D).
pub(crate) fn points(shape: &[f64], dim: usize) -> Vec<Vec3> {
    shape
        .chunks_exact(dim)
        .map(|c| Vec3::new(c[0], c[1], if dim == 3 { c[2] } else { 0.0 }))
        .collect()
}

/// The mean squared distance between two primitives' chord-frame curves at 257 uniform times:
/// the shape distance of the clustering, for comparing sets.
pub fn shape_distance(a: &dyn PrimitiveSource, i: usize, b: &dyn PrimitiveSource, j: usize) -> f64 {
    let n = 257;
    mean_squared_gap(&a.sample(i, n), &b.sample(j, n))
}

/// The mean squared distance between two primitives' chord-frame paths at 257 uniform
/// normalised arc lengths: [`shape_distance`] blind to the speed along the path, as the solver's
/// arc-length pairing is (a set learned from arc-length shapes is compared with its sources by
/// this one).
///
/// ```
/// use decomp_core::PrimitiveSource;
/// use primitives_learned::{SampledSet, path_distance, shape_distance};
///
/// // One path drawn at two speeds: far apart in time, the same path.
/// let pts = |f: fn(f64) -> f64| {
///     (0..=64)
///         .map(|k| {
///             let s = f(k as f64 / 64.0);
///             decomp_core::Vec3::new(s, 0.3 * (std::f64::consts::PI * s).sin(), 0.0)
///         })
///         .collect()
/// };
/// let primitives = vec![("even".into(), pts(|u| u)), ("late".into(), pts(|u| u * u))];
/// let set = SampledSet::new("two", 0.05, 2, primitives, true)?;
/// assert!(shape_distance(&set, 0, &set, 1) > 1e-2);
/// assert!(path_distance(&set, 0, &set, 1) < 1e-5);
/// # Ok::<(), primitives_learned::Error>(())
/// ```
pub fn path_distance(a: &dyn PrimitiveSource, i: usize, b: &dyn PrimitiveSource, j: usize) -> f64 {
    let n = 257;
    mean_squared_gap(
        &by_arc_length(&a.sample(i, 4 * n), n),
        &by_arc_length(&b.sample(j, 4 * n), n),
    )
}

/// The mean over corresponding points of |p_k - q_k|^2.
fn mean_squared_gap(p: &[Vec3], q: &[Vec3]) -> f64 {
    let sum: f64 = p.iter().zip(q).map(|(x, y)| (x - y).norm_squared()).sum();
    sum / p.len().max(1) as f64
}

/// `n` points at uniform normalised arc length along the polyline `points` (linear between
/// them); the points themselves, spread evenly, when the polyline has no length.
fn by_arc_length(points: &[Vec3], n: usize) -> Vec<Vec3> {
    let even = || {
        let m = (points.len() - 1).max(1) as f64;
        (0..points.len()).map(|k| k as f64 / m).collect()
    };
    resample(points, &arc_fractions(points).unwrap_or_else(even), n)
}

/// The normalised cumulative arc length at each point of the polyline `q`, from 0 to 1; `None`
/// when it has no length.
fn arc_fractions(q: &[Vec3]) -> Option<Vec<f64>> {
    let mut length = 0.0;
    let arc: Vec<f64> = std::iter::once(0.0)
        .chain(q.windows(2).map(|w| {
            length += (w[1] - w[0]).norm();
            length
        }))
        .collect();
    (length > 0.0).then(|| arc.into_iter().map(|a| a / length).collect())
}

/// The polyline `q` with parameter `s` (non-decreasing, 0 to 1, one value per point) evaluated
/// at `n` uniform parameters, linear between points (at least two of each).
fn resample(q: &[Vec3], s: &[f64], n: usize) -> Vec<Vec3> {
    let mut j = 0;
    (0..n)
        .map(|k| {
            let u = k as f64 / (n - 1) as f64;
            while j + 2 < s.len() && s[j + 1] < u {
                j += 1;
            }
            let span = s[j + 1] - s[j];
            // A span of zero joins two equal points (arc length) - either end will do.
            let w = if span > 0.0 {
                ((u - s[j]) / span).clamp(0.0, 1.0)
            } else {
                0.0
            };
            q[j] * (1.0 - w) + q[j + 1] * w
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight stroke from (0, 0) to (1, 0) drawn slowly, then fast: sample k at x = (k/n)^2.
    fn accelerating(n: usize) -> (Trajectory, decomp_core::ChordFrame) {
        let pts: Vec<Vec3> = (0..=n)
            .map(|k| Vec3::new((k as f64 / n as f64).powi(2), 0.0, 0.0))
            .collect();
        let frame = decomp_core::ChordFrame::of_curve(2, &pts).unwrap();
        (Trajectory::new(2, pts).unwrap(), frame)
    }

    #[test]
    fn arc_length_shapes_ignore_the_speed_and_time_shapes_keep_it() {
        let (traj, frame) = accelerating(400);
        let n = traj.len() - 1;
        let by_arc = shape(&traj, 0, n, Some(&frame), Pairing::ArcLength).unwrap();
        let by_time = shape(&traj, 0, n, Some(&frame), Pairing::Time).unwrap();
        assert_eq!(by_arc.len(), 2 * SHAPE_POINTS);
        for k in 0..SHAPE_POINTS {
            let u = k as f64 / (SHAPE_POINTS - 1) as f64;
            assert!((by_arc[2 * k] - u).abs() < 1e-12, "{k}: {}", by_arc[2 * k]);
            // Linear between samples of a parabola: within the chord sag of one sample step.
            assert!(
                (by_time[2 * k] - u * u).abs() < 1e-5,
                "{k}: {}",
                by_time[2 * k]
            );
            assert_eq!(by_arc[2 * k + 1], 0.0);
        }
    }

    #[test]
    fn repeated_samples_give_a_finite_shape() {
        // A pen resting at the start, in the middle and at the end: spans of zero arc length.
        let mut pts = vec![Vec3::zeros(); 3];
        pts.extend((0..=8).map(|k| Vec3::new(k as f64 / 16.0, 0.1, 0.0)));
        pts.extend(vec![Vec3::new(0.5, 0.1, 0.0); 4]);
        pts.extend((8..=16).map(|k| Vec3::new(k as f64 / 16.0, 0.1, 0.0)));
        pts.extend(vec![Vec3::new(1.0, 0.0, 0.0); 3]);
        let frame = decomp_core::ChordFrame::of_curve(2, &pts).unwrap();
        let n = pts.len() - 1;
        let traj = Trajectory::new(2, pts).unwrap();
        for pairing in [Pairing::Time, Pairing::ArcLength] {
            let s = shape(&traj, 0, n, Some(&frame), pairing).unwrap();
            assert!(s.iter().all(|v| v.is_finite()), "{pairing}: {s:?}");
        }
    }

    #[test]
    fn a_dwell_has_no_shape() {
        let (traj, frame) = accelerating(10);
        assert!(shape(&traj, 0, 10, None, Pairing::Time).is_none());
        assert!(shape(&traj, 4, 4, Some(&frame), Pairing::ArcLength).is_none());
    }
}
