//! Where the primitives' names go: beside the middle of the movement they name, clear of each
//! other, of the title and, where there is a place for it, of the lines drawn.

use crate::simplify::simplified;

/// A label's box in pixels: left, top, right, bottom.
pub(crate) type LabelBox = (f64, f64, f64, f64);

/// Whether two boxes share an area (touching edges do not).
pub(crate) fn overlaps(a: LabelBox, b: LabelBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Whether the segment from `p` to `q` passes through box `b`: the part of the segment's
/// parameter range [0, 1] inside each of the box's two slabs, intersected (Liang-Barsky).
pub(crate) fn crosses(b: LabelBox, p: (f64, f64), q: (f64, f64)) -> bool {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for (start, delta, min, max) in [(p.0, q.0 - p.0, b.0, b.2), (p.1, q.1 - p.1, b.1, b.3)] {
        if delta == 0.0 {
            if start < min || start > max {
                return false;
            }
            continue;
        }
        let (a, c) = ((min - start) / delta, (max - start) / delta);
        let (a, c) = if a < c { (a, c) } else { (c, a) };
        lo = lo.max(a);
        hi = hi.min(c);
        if lo > hi {
            return false;
        }
    }
    true
}

/// The lines a name should keep clear of: every polyline drawn (pixels), simplified to within a
/// pixel, as segments (a name clear of the simplified line by the margin is clear of the line
/// drawn by the margin less a pixel).
pub(crate) struct Lines {
    segments: Vec<((f64, f64), (f64, f64))>,
    /// Pixels a name keeps from a line's centre: half the widest stroke.
    margin: f64,
}

impl Lines {
    /// The segments of `polylines`, kept `margin` pixels from.
    pub(crate) fn new<'a>(
        polylines: impl IntoIterator<Item = &'a [(f64, f64)]>,
        margin: f64,
    ) -> Self {
        let mut segments = Vec::new();
        for line in polylines {
            let line = simplified(line, 1.0);
            segments.extend(line.windows(2).map(|w| (w[0], w[1])));
        }
        Lines { segments, margin }
    }

    /// Whether box `b`, widened by the margin, is crossed by no line.
    pub(crate) fn clear_of(&self, b: LabelBox) -> bool {
        let m = self.margin;
        let wide = (b.0 - m, b.1 - m, b.2 + m, b.3 + m);
        !self.segments.iter().any(|&(p, q)| crosses(wide, p, q))
    }
}

/// The boxes of a `w` x `h` name beside the point `(x, y)`, nearest first: the four corners 4
/// pixels from it, then above and below it centred, then the corners 12 pixels away.
fn spots((x, y): (f64, f64), w: f64, h: f64) -> [LabelBox; 10] {
    let at = |l: f64, t: f64| (l, t, l + w, t + h);
    let near = 4.0;
    let far = 12.0;
    [
        at(x + near, y - near - h),
        at(x + near, y + near),
        at(x - near - w, y - near - h),
        at(x - near - w, y + near),
        at(x - w / 2.0, y - far - h),
        at(x - w / 2.0, y + far),
        at(x + far, y - far - h),
        at(x + far, y + far),
        at(x - far - w, y - far - h),
        at(x - far - w, y + far),
    ]
}

/// Places names one by one, each in the nearest of its [`spots`] that lies inside the
/// `bounds` (width, height), overlaps no box `taken` (the title's, the names placed before) and
/// is clear of the `lines`; when every spot inside and free of other names crosses a line, the
/// nearest of those (a name over a line is still read; a name over a name is not). `None` when
/// no spot is inside and free: the name is left out. A placed box joins `taken`.
pub(crate) fn place(
    anchor: (f64, f64),
    size: (f64, f64),
    bounds: (f64, f64),
    taken: &mut Vec<LabelBox>,
    lines: &Lines,
) -> Option<LabelBox> {
    let free: Vec<LabelBox> = spots(anchor, size.0, size.1)
        .into_iter()
        .filter(|b| {
            b.0 >= 0.0
                && b.1 >= 0.0
                && b.2 <= bounds.0
                && b.3 <= bounds.1
                && !taken.iter().any(|q| overlaps(*b, *q))
        })
        .collect();
    let chosen = free
        .iter()
        .copied()
        .find(|b| lines.clear_of(*b))
        .or_else(|| free.first().copied())?;
    taken.push(chosen);
    Some(chosen)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_crosses_a_box_only_where_it_passes_through_it() {
        let b = (10.0, 10.0, 20.0, 20.0);
        assert!(crosses(b, (0.0, 15.0), (30.0, 15.0)), "straight through");
        assert!(crosses(b, (12.0, 12.0), (13.0, 13.0)), "wholly inside");
        assert!(crosses(b, (0.0, 0.0), (30.0, 30.0)), "the diagonal");
        assert!(!crosses(b, (0.0, 0.0), (9.0, 30.0)), "beside it");
        assert!(!crosses(b, (0.0, 25.0), (30.0, 25.0)), "below it");
        assert!(!crosses(b, (0.0, 12.0), (30.0, -20.0)), "past its corner");
        assert!(!crosses(b, (15.0, 0.0), (15.0, 9.0)), "stops short");
    }

    #[test]
    fn a_name_goes_to_the_nearest_spot_clear_of_the_lines() {
        // A line running up through the point: the corners beside it are clear, but one that
        // runs off to the upper right takes the first corner.
        let anchor = (100.0, 100.0);
        let lines = Lines::new([&[(100.0, 100.0), (200.0, 0.0)][..]], 1.0);
        let mut taken = Vec::new();
        let b = place(anchor, (30.0, 10.0), (300.0, 300.0), &mut taken, &lines).unwrap();
        assert!(lines.clear_of(b));
        assert_eq!(b, (104.0, 104.0, 134.0, 114.0), "below right");
        // A second name at the same point: the nearest spot free of both name and line.
        let c = place(anchor, (30.0, 10.0), (300.0, 300.0), &mut taken, &lines).unwrap();
        assert!(lines.clear_of(c) && !overlaps(b, c));
        // Lines all around: still placed (over a line), never over another name.
        let busy: Vec<Vec<(f64, f64)>> = (0..40)
            .map(|k| vec![(0.0, 60.0 + 2.0 * k as f64), (300.0, 60.0 + 2.0 * k as f64)])
            .collect();
        let lines = Lines::new(busy.iter().map(Vec::as_slice), 1.0);
        let d = place(anchor, (30.0, 10.0), (300.0, 300.0), &mut taken, &lines).unwrap();
        assert!(!lines.clear_of(d) && !taken[..2].iter().any(|q| overlaps(d, *q)));
        // No room inside the bounds: left out.
        assert!(place((5.0, 5.0), (30.0, 10.0), (20.0, 20.0), &mut taken, &lines).is_none());
    }
}
