//! Helpers shared by the integration tests: building trajectories from known primitives and
//! checking the invariants every decomposition must hold.
//!
//! The Rust examples of the README and of the user's guide are compiled as doc tests of this
//! crate.

#[doc = include_str!("../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

#[doc = include_str!("../../docs/guide/src/library.md")]
#[cfg(doctest)]
pub struct GuideLibraryDoctests;

use decomp_core::{Anchors, ChordFrame, Decomposition, PrimitiveSource, Trajectory, Vec3};

/// A 2D trajectory drawn by `parts` = (primitive index, chord vector) of `set`, one after the
/// other, each sampled at `per_part + 1` uniform times, the junction sample shared.
/// Returns the trajectory and the junction sample indices (0 and n - 1 included).
pub fn chain<S: PrimitiveSource + ?Sized>(
    set: &S,
    start: [f64; 2],
    parts: &[(usize, [f64; 2])],
    per_part: usize,
) -> (Trajectory, Vec<usize>) {
    let mut pts = vec![Vec3::new(start[0], start[1], 0.0)];
    let mut junctions = vec![0];
    for &(i, chord) in parts {
        let a = *pts.last().unwrap();
        let b = a + Vec3::new(chord[0], chord[1], 0.0);
        let frame = ChordFrame::between(2, a, b).unwrap();
        for p in &set.sample(i, per_part + 1)[1..] {
            pts.push(frame.to_world(*p));
        }
        // Exact junctions, as a generator that shares the junction sample would write them.
        *pts.last_mut().unwrap() = b;
        junctions.push(pts.len() - 1);
    }
    (Trajectory::new(2, pts).unwrap(), junctions)
}

/// Asserts the structural invariants of a result on `traj`: contiguous segments from 0 to
/// n - 1, one reproduction point per sample, each segment's frame drawing its stretch of the
/// reproduction end to end (so the reproduction is continuous), exact at every decomposition
/// point when the anchors are the samples, finite errors consistent with the reproduction.
pub fn assert_well_formed(traj: &Trajectory, r: &Decomposition) {
    let n = traj.len();
    assert!(!r.segments.is_empty());
    assert_eq!(r.segments[0].start, 0);
    assert_eq!(r.segments.last().unwrap().end, n - 1);
    for w in r.segments.windows(2) {
        assert_eq!(w[0].end, w[1].start, "segments must be contiguous");
    }
    for s in &r.segments {
        assert!(s.start < s.end, "empty segment {}..{}", s.start, s.end);
    }
    assert_eq!(r.reproduction.len(), n);
    let scale = traj.bounding_box().diagonal().max(1e-300);
    for s in &r.segments {
        if let Some(&f) = s.frame() {
            let (a, b) = (f.to_world(Vec3::zeros()), f.to_world(Vec3::x()));
            assert!((a - r.reproduction[s.start]).norm() <= 1e-9 * scale);
            assert!((b - r.reproduction[s.end]).norm() <= 1e-9 * scale);
        }
    }
    if r.anchors == Anchors::Samples {
        for &k in &r.decomposition_points() {
            assert_eq!(
                r.reproduction[k],
                traj.point(k),
                "reproduction must pass exactly through decomposition point {k}"
            );
        }
    }
    let worst = traj
        .points()
        .iter()
        .zip(&r.reproduction)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max);
    assert!(r.max_error.is_finite() && r.rmse.is_finite());
    assert!(
        (worst - r.max_error).abs() <= 1e-9 * (1.0 + worst),
        "max_error {} but the reproduction is {worst} away",
        r.max_error
    );
    assert!(r.rmse <= r.max_error + 1e-12);
    let dps = r.decomposition_points();
    assert_eq!(r.history.last(), Some(&dps), "history ends at the result");
    assert_eq!(
        r.history.first(),
        Some(&vec![0, n - 1]),
        "history starts with one segment"
    );
}
