//! Polylines drawn at the picture's resolution: points that lie within a fraction of a pixel of
//! the line through their neighbours are left out (Ramer-Douglas-Peucker).

use std::borrow::Cow;

/// Pixels a point may lie from the simplified line: a tenth of a pixel, invisible at any
/// stroke width, yet a dense trajectory (10^5 samples across a few hundred pixels) keeps only
/// the points that change what is drawn.
pub(crate) const TOLERANCE: f64 = 0.1;

/// `points` (pixels) without the points within `tolerance` of the chord between the points
/// kept on either side of them: the Ramer-Douglas-Peucker simplification, which keeps the
/// first and the last point, and the farthest point of a run from its chord while that is
/// farther than `tolerance`. Every point left out lies within `tolerance` of the simplified
/// line. Three points or fewer are drawn as given (borrowed).
pub(crate) fn simplified(points: &[(f64, f64)], tolerance: f64) -> Cow<'_, [(f64, f64)]> {
    let n = points.len();
    if n <= 3 {
        return Cow::Borrowed(points);
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    // Runs (first, last) still to look at; an explicit stack, as a run may be long.
    let mut runs = vec![(0, n - 1)];
    while let Some((a, b)) = runs.pop() {
        if b <= a + 1 {
            continue;
        }
        let (pa, pb) = (points[a], points[b]);
        let (dx, dy) = (pb.0 - pa.0, pb.1 - pa.1);
        let length2 = dx * dx + dy * dy;
        // Squared distance from the chord (a segment: beyond its ends, from the nearer end).
        let distance2 = |p: (f64, f64)| {
            let (px, py) = (p.0 - pa.0, p.1 - pa.1);
            let t = if length2 > 0.0 {
                ((px * dx + py * dy) / length2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (px - t * dx).powi(2) + (py - t * dy).powi(2)
        };
        let (far, d2) = (a + 1..b)
            .map(|k| (k, distance2(points[k])))
            .fold((a, -1.0), |best, x| if x.1 > best.1 { x } else { best });
        if d2 > tolerance * tolerance {
            keep[far] = true;
            runs.push((a, far));
            runs.push((far, b));
        }
    }
    Cow::Owned(
        points
            .iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(p, _)| *p)
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance from `p` to the polyline `line`.
    fn distance(line: &[(f64, f64)], p: (f64, f64)) -> f64 {
        line.windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let l2 = dx * dx + dy * dy;
                let t = if l2 > 0.0 {
                    (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn a_dense_curve_keeps_few_points_all_within_the_tolerance() {
        // A spiral of 100 000 points across 600 pixels, with a sharp corner.
        let mut points: Vec<(f64, f64)> = (0..100_000)
            .map(|k| {
                let t = k as f64 / 100_000.0 * 20.0;
                (300.0 + 14.0 * t * t.cos(), 240.0 + 11.0 * t * t.sin())
            })
            .collect();
        points.push((10.0, 10.0));
        let kept = simplified(&points, TOLERANCE);
        assert!(kept.len() < points.len() / 20, "{} kept", kept.len());
        assert_eq!(kept[0], points[0]);
        assert_eq!(kept[kept.len() - 1], (10.0, 10.0));
        for &p in points.iter().step_by(7) {
            assert!(distance(&kept, p) <= TOLERANCE + 1e-9, "{p:?}");
        }
    }

    #[test]
    fn a_short_or_straight_line_is_drawn_as_given_or_as_its_ends() {
        let three = [(0.0, 0.0), (5.0, 0.0), (10.0, 3.0)];
        assert!(matches!(simplified(&three, TOLERANCE), Cow::Borrowed(_)));
        let straight: Vec<(f64, f64)> = (0..50).map(|k| (k as f64, 2.0 * k as f64)).collect();
        assert_eq!(
            &*simplified(&straight, TOLERANCE),
            &[(0.0, 0.0), (49.0, 98.0)]
        );
        // A point standing still and turning back is kept where it turns.
        let back = [(0.0, 0.0), (10.0, 0.0), (10.0, 0.0), (4.0, 0.0)];
        assert_eq!(
            &*simplified(&back, TOLERANCE),
            &[(0.0, 0.0), (10.0, 0.0), (4.0, 0.0)]
        );
    }
}
