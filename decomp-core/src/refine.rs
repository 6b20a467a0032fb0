//! Local refinement of decomposition points, shared by the optimal and refined strategies.

use crate::PrimitiveSource;
use crate::fit::SegmentFit;
use crate::fitter::Fitter;
use crate::partition::Partition;

/// How a pair of neighbouring segments is ranked: fewer that fail the stop test first, then the
/// smaller summed squared error (with the orientation's share for a pose, [`SegmentFit::cost`]). (The sum, unlike the larger maximum error, lets each point move
/// towards a better place even while the other end of its segment is still off.)
fn pair_key(left: &SegmentFit, right: &SegmentFit) -> (u8, f64) {
    (
        u8::from(left.needs_work) + u8::from(right.needs_work),
        left.cost() + right.cost(),
    )
}

type Key = (u8, f64);

fn less(a: Key, b: Key) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// A key no position is ranked below: what a position known not to beat the best is given.
const BEATEN: Key = (u8::MAX, f64::INFINITY);

/// The [`pair_key`] of the split of [lo, hi] at q, or [`BEATEN`] when the left segment alone
/// shows that it cannot rank below `best`: the key of the pair is never below the left
/// segment's own (failing count and squared error only add up; a floating-point sum of
/// non-negative terms never decreases), so the right segment is then not fitted.
fn split_key<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    lo: usize,
    q: usize,
    hi: usize,
    best: Key,
) -> Key {
    // Floors first: a position whose floors already rank no better than the best is left
    // without the exact evaluation of either segment. A side whose floor is known (when a
    // neighbouring point moved, the other side is often the same as before) is looked at
    // first: the pair never ranks below either side alone.
    let known = fitter.known_floor(q, hi);
    if known.is_some_and(|right| !less(right, best)) {
        return BEATEN;
    }
    let left = fitter.floor(lo, q);
    if !less(left, best) {
        return BEATEN;
    }
    let right = known.unwrap_or_else(|| fitter.floor(q, hi));
    if !less((left.0 + right.0, left.1 + right.1), best) {
        return BEATEN;
    }
    let left = fitter.fit(lo, q);
    let exact = (u8::from(left.needs_work), left.cost());
    if !less((exact.0 + right.0, exact.1 + right.1), best) {
        return BEATEN;
    }
    pair_key(&left, &fitter.fit(q, hi))
}

/// Coarse-to-fine search of the integer range [from, to] for the position of smallest key
/// (`key(q, best)` may answer [`BEATEN`] for a position that cannot rank below `best`),
/// starting from `best`: a grid of about 8 steps, then grids four times finer around the best
/// so far, down to single samples (about 8 + 8 log4(range / 8) evaluations instead of `range`).
fn descend(
    from: usize,
    to: usize,
    mut best: (Key, usize),
    mut key: impl FnMut(usize, Key) -> Key,
) -> (Key, usize) {
    if from > to {
        return best;
    }
    let mut consider = |q: usize, best: &mut (Key, usize)| {
        if q != best.1 && q >= from && q <= to {
            let k = key(q, best.0);
            if less(k, best.0) {
                *best = (k, q);
            }
        }
    };
    let mut step = ((to - from) / 8).max(1);
    for q in (from..=to).step_by(step) {
        consider(q, &mut best);
    }
    consider(to, &mut best);
    while step > 1 {
        let next = (step / 4).max(1);
        let centre = best.1;
        let lo = centre.saturating_sub(step - 1).max(from);
        let hi = (centre + step - 1).min(to);
        for q in (lo..=hi).step_by(next) {
            consider(q, &mut best);
        }
        step = next;
    }
    best
}

/// Moves each inner decomposition point to the position, within +-`window` samples (or half the
/// shorter of its two segments, if more) and strictly between its neighbours, whose two segments
/// rank best by [`pair_key`], searched coarse to fine ([`descend`]). Sweeps until no point moves
/// (at most 8 sweeps), revisiting only points whose neighbourhood changed.
///
/// A move never raises the number of failing segments of the pair, and never raises their summed
/// squared error, so sweeps terminate.
pub(crate) fn shift_points<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    window: usize,
) {
    shift_points_by(fitter, part, window, true);
}

/// [`shift_points`] within +-`window` samples only, however long the segments: for the optimal
/// strategy's answer, the best over candidates every `window` samples (docs/algorithm.md
/// Section 8, rule 15). Moved onto another candidate, a point whose two segments still pass
/// makes another decomposition over the candidates, with no less total error than the
/// programme's; what is left to find lies between a point's neighbouring candidates.
pub(crate) fn shift_points_near<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    window: usize,
) {
    shift_points_by(fitter, part, window, false);
}

/// [`shift_points`], the window widened to half the shorter segment when `widen`.
fn shift_points_by<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    window: usize,
    widen: bool,
) {
    let count = part.segments() + 1;
    let mut dirty = vec![true; count];
    for _ in 0..8 {
        let mut moved = false;
        let mut next = vec![false; count];
        for j in 1..count - 1 {
            if !dirty[j] {
                continue;
            }
            if fitter.out_of_time() {
                return;
            }
            let (lo, p, hi) = (part.point(j - 1), part.point(j), part.point(j + 1));
            // The window reaches at least half-way into the shorter neighbouring segment.
            let window = if widen {
                window.max((p - lo).min(hi - p) / 2)
            } else {
                window
            };
            let from = p.saturating_sub(window).max(lo + 1);
            let to = (p + window).min(hi - 1);
            let start = (pair_key(part.fit(j - 1), part.fit(j)), p);
            let (_, q) = descend(from, to, start, |q, best| {
                split_key(fitter, lo, q, hi, best)
            });
            if q != p {
                part.shift(j, fitter.fit(lo, q), fitter.fit(q, hi));
                moved = true;
                next[j - 1] = true;
                next[j] = true;
                next[j + 1] = true;
            }
        }
        if !moved {
            break;
        }
        dirty = next;
    }
}

/// Moves neighbouring pairs of inner decomposition points together, each within +-`window`
/// samples, where moving either alone does not help (both ends of the segment between them are
/// off). Ranks the three segments involved like [`pair_key`]; sweeps until nothing moves (at most
/// 8 sweeps).
pub(crate) fn shift_pairs<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    window: usize,
) {
    for _ in 0..8 {
        let mut moved = false;
        for j in 1..part.segments().saturating_sub(1) {
            if fitter.out_of_time() {
                return;
            }
            let (lo, p1, p2, hi) = (
                part.point(j - 1),
                part.point(j),
                part.point(j + 1),
                part.point(j + 2),
            );
            let key3 = |a: &SegmentFit, b: &SegmentFit, c: &SegmentFit| {
                (
                    u8::from(a.needs_work) + u8::from(b.needs_work) + u8::from(c.needs_work),
                    a.cost() + b.cost() + c.cost(),
                )
            };
            let mut best = (key3(part.fit(j - 1), part.fit(j), part.fit(j + 1)), p1, p2);
            for q1 in p1.saturating_sub(window).max(lo + 1)..=(p1 + window).min(p2 - 1) {
                for q2 in p2.saturating_sub(window).max(q1 + 1)..=(p2 + window).min(hi - 1) {
                    if (q1, q2) == (p1, p2) {
                        continue;
                    }
                    // Keys only add up segment by segment, so a position whose segments'
                    // floors already rank no better than the best is left there - the outer
                    // segments' first (five of each per pair, against 25 middles): a sum of
                    // non-negative terms never falls below a part of it, so fa + fc ranks no
                    // better than (a + b) + c.
                    let fa = fitter.floor(lo, q1);
                    if !less(fa, best.0) {
                        continue;
                    }
                    let fc = fitter.floor(q2, hi);
                    if !less((fa.0 + fc.0, fa.1 + fc.1), best.0) {
                        continue;
                    }
                    let fb = fitter.floor(q1, q2);
                    let fab = (fa.0 + fb.0, fa.1 + fb.1);
                    if !less((fab.0 + fc.0, fab.1 + fc.1), best.0) {
                        continue;
                    }
                    // Then exact fits one by one, with the floors of those still to come.
                    let a = fitter.fit(lo, q1);
                    let ea = (u8::from(a.needs_work), a.cost());
                    if !less((ea.0 + fb.0 + fc.0, ea.1 + fb.1 + fc.1), best.0) {
                        continue;
                    }
                    let b = fitter.fit(q1, q2);
                    let ab = pair_key(&a, &b);
                    if !less((ab.0 + fc.0, ab.1 + fc.1), best.0) {
                        continue;
                    }
                    let c = fitter.fit(q2, hi);
                    let key = (ab.0 + u8::from(c.needs_work), ab.1 + c.cost());
                    if less(key, best.0) {
                        best = (key, q1, q2);
                    }
                }
            }
            if (best.1, best.2) != (p1, p2) {
                let (q1, q2) = (best.1, best.2);
                let run = [fitter.fit(lo, q1), fitter.fit(q1, q2), fitter.fit(q2, hi)];
                part.replace(j - 1, &run);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
}

/// The split point of [a, b] whose two segments rank best by [`pair_key`], searched coarse to
/// fine over the whole segment ([`descend`]) after trying `hint`; `None` when b - a < 2.
pub(crate) fn best_split<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    a: usize,
    b: usize,
    hint: usize,
) -> Option<usize> {
    if b < a + 2 {
        return None;
    }
    let hint = hint.clamp(a + 1, b - 1);
    let start = (pair_key(&fitter.fit(a, hint), &fitter.fit(hint, b)), hint);
    let (_, q) = descend(a + 1, b - 1, start, |q, best| {
        split_key(fitter, a, q, b, best)
    });
    Some(q)
}
