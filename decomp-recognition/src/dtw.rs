//! Dynamic time warping between two curves, with a band and early abandoning.

use crate::Curve;
use crate::curve::squared_distance;

/// The warping band of [`dtw`] used by models, in descriptor points (of 64).
pub const DTW_BAND: usize = 10;

/// Dynamic time warping distance between two curves of equal length: the least sum of squared
/// point distances along a monotone path from (0, 0) to (n - 1, n - 1) that stays within `band`
/// points of the diagonal. O(n band) work. Curves of different widths are infinitely far.
///
/// ```
/// use decomp_core::Vec3;
/// use decomp_recognition::{Curve, dtw};
/// let a: Vec<Vec3> = (0..8).map(|k| Vec3::new(k as f64, 0.0, 0.0)).collect();
/// let mut b = a.clone();
/// b.insert(1, a[0]);
/// b.pop();
/// let (a, b) = (Curve::from_points(&a), Curve::from_points(&b));
/// // A curve that lingers one step at its start is nearer under warping than point by point.
/// assert!(dtw(&a, &b, 2) < a.squared_distance(&b));
/// ```
pub fn dtw(a: &Curve, b: &Curve, band: usize) -> f64 {
    dtw_within(a, b, band, f64::INFINITY)
}

/// [`dtw`], abandoned as soon as every path is longer than `bound` (then the answer is
/// infinity): the nearest-neighbour search passes the distance of the nearest reference so far.
/// Two rows of the band are kept, so a call allocates O(n).
pub fn dtw_within(a: &Curve, b: &Curve, band: usize, bound: f64) -> f64 {
    if a.width() != b.width() {
        return f64::INFINITY;
    }
    let n = a.len().min(b.len());
    if n == 0 {
        return 0.0;
    }
    let mut prev = vec![f64::INFINITY; n + 2];
    let mut cur = vec![f64::INFINITY; n + 2];
    prev[0] = 0.0;
    for i in 1..=n {
        let (lo, hi) = (i.saturating_sub(band).max(1), (i + band).min(n));
        cur[lo - 1..=hi + 1].fill(f64::INFINITY);
        let mut row_min = f64::INFINITY;
        let p = a.point(i - 1);
        for j in lo..=hi {
            let best = prev[j].min(cur[j - 1]).min(prev[j - 1]);
            let c = squared_distance(p, b.point(j - 1)) + best;
            cur[j] = c;
            row_min = row_min.min(c);
        }
        if row_min > bound {
            return f64::INFINITY;
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[n]
}
