//! Local refinement of decomposition points, shared by the optimal and refined strategies.

use crate::fit::Fitter;
use crate::partition::Partition;
use crate::{PrimitiveSource, SegmentFit};

/// How a pair of neighbouring segments is ranked: fewer that fail the stop test first, then the
/// smaller summed squared error. (The sum, unlike the larger maximum error, lets each point move
/// towards a better place even while the other end of its segment is still off.)
fn pair_key(left: &SegmentFit, right: &SegmentFit) -> (u8, f64) {
    (
        u8::from(left.needs_work) + u8::from(right.needs_work),
        left.sse + right.sse,
    )
}

/// Moves each inner decomposition point to the position, within +-`window` samples (or half the
/// shorter of its two segments, if more) and strictly between its neighbours, whose two segments rank best by [`pair_key`]. Positions are searched
/// coarse to fine: every `step`-th position of the window first (step = window / 6, at least 1),
/// then every position within +-step of the best. Sweeps until no point moves (at most 8
/// sweeps). Returns the number of fits tried.
///
/// A move never raises the number of failing segments of the pair, and never raises their summed
/// squared error, so sweeps terminate.
pub(crate) fn shift_points<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    window: usize,
) -> usize {
    let mut tried = 0;
    for _ in 0..8 {
        let mut moved = false;
        for j in 1..part.points.len() - 1 {
            let (lo, p, hi) = (part.points[j - 1], part.points[j], part.points[j + 1]);
            // The window reaches at least half-way into the shorter neighbouring segment.
            let window = window.max((p - lo).min(hi - p) / 2);
            let from = p.saturating_sub(window).max(lo + 1);
            let to = (p + window).min(hi - 1);
            let step = (window / 6).max(1);
            let mut best = (pair_key(&part.fits[j - 1], &part.fits[j]), p);
            let mut try_at = |q: usize, best: &mut ((u8, f64), usize)| {
                if q == best.1 || q < from || q > to {
                    return;
                }
                let (l, r) = (fitter.fit(lo, q), fitter.fit(q, hi));
                tried += 2;
                let key = pair_key(&l, &r);
                if key.0 < best.0.0 || (key.0 == best.0.0 && key.1 < best.0.1) {
                    *best = (key, q);
                }
            };
            for q in (from..=to).step_by(step) {
                try_at(q, &mut best);
            }
            if step > 1 {
                let centre = best.1;
                for q in centre.saturating_sub(step - 1)..=centre + step - 1 {
                    try_at(q, &mut best);
                }
            }
            if best.1 != p {
                let q = best.1;
                part.points[j] = q;
                part.fits[j - 1] = fitter.fit(lo, q);
                part.fits[j] = fitter.fit(q, hi);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    tried
}

/// Moves neighbouring pairs of inner decomposition points together, each within +-`window`
/// samples, where moving either alone does not help (both ends of the segment between them are
/// off). Ranks the three segments involved like [`pair_key`]; sweeps until nothing moves (at most
/// 8 sweeps). Returns the number of fits tried.
pub(crate) fn shift_pairs<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    window: usize,
) -> usize {
    let mut tried = 0;
    for _ in 0..8 {
        let mut moved = false;
        for j in 1..part.points.len().saturating_sub(2) {
            let (lo, p1, p2, hi) = (
                part.points[j - 1],
                part.points[j],
                part.points[j + 1],
                part.points[j + 2],
            );
            let key3 = |a: &SegmentFit, b: &SegmentFit, c: &SegmentFit| {
                (
                    u8::from(a.needs_work) + u8::from(b.needs_work) + u8::from(c.needs_work),
                    a.sse + b.sse + c.sse,
                )
            };
            let mut best = (
                key3(&part.fits[j - 1], &part.fits[j], &part.fits[j + 1]),
                p1,
                p2,
            );
            for q1 in p1.saturating_sub(window).max(lo + 1)..=(p1 + window).min(p2 - 1) {
                for q2 in p2.saturating_sub(window).max(q1 + 1)..=(p2 + window).min(hi - 1) {
                    if (q1, q2) == (p1, p2) {
                        continue;
                    }
                    let (a, b, c) = (fitter.fit(lo, q1), fitter.fit(q1, q2), fitter.fit(q2, hi));
                    tried += 3;
                    let key = key3(&a, &b, &c);
                    if key.0 < best.0.0 || (key.0 == best.0.0 && key.1 < best.0.1) {
                        best = (key, q1, q2);
                    }
                }
            }
            if (best.1, best.2) != (p1, p2) {
                let (q1, q2) = (best.1, best.2);
                part.points[j] = q1;
                part.points[j + 1] = q2;
                part.fits[j - 1] = fitter.fit(lo, q1);
                part.fits[j] = fitter.fit(q1, q2);
                part.fits[j + 1] = fitter.fit(q2, hi);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    tried
}

/// The split point of [a, b] whose two segments rank best by [`pair_key`]: every `step`-th
/// inner sample (step = (b - a) / 16, at least 1) and `hint` first, then every sample within
/// +-step of the best. Returns the point and the number of fits tried; `None` when b - a < 2.
pub(crate) fn best_split<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    a: usize,
    b: usize,
    hint: usize,
) -> Option<(usize, usize)> {
    if b < a + 2 {
        return None;
    }
    let step = ((b - a) / 16).max(1);
    let mut tried = 0;
    let mut best: Option<((u8, f64), usize)> = None;
    let mut try_at = |q: usize, best: &mut Option<((u8, f64), usize)>| {
        if q <= a || q >= b || best.is_some_and(|(_, p)| p == q) {
            return;
        }
        let key = pair_key(&fitter.fit(a, q), &fitter.fit(q, b));
        tried += 2;
        if best.is_none_or(|(k, _)| key.0 < k.0 || (key.0 == k.0 && key.1 < k.1)) {
            *best = Some((key, q));
        }
    };
    try_at(hint, &mut best);
    for q in (a + step..b).step_by(step) {
        try_at(q, &mut best);
    }
    if step > 1
        && let Some((_, centre)) = best
    {
        for q in centre.saturating_sub(step - 1)..=centre + step - 1 {
            try_at(q, &mut best);
        }
    }
    best.map(|(_, q)| (q, tried))
}
