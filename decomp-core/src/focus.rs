//! The area of focus (Section II-B): where any primitive of the set can go between two endpoints.

use crate::Vec3;

/// The region of the chord frame covered by all primitives of a set (and their mirror images when
/// the set allows them), as the convex hull of densely sampled primitive points.
///
/// In 2D a chord-frame point (x, y) is tested against the hull directly. In 3D the fitted roll
/// can turn a primitive to any angle about its chord, so the region is a solid of revolution: the
/// point is tested as (x, sqrt(y^2 + z^2)) against the hull of the primitives' (x, +-r) profile.
///
/// The paper's boxFlag is raised when a sample of the segment lies outside this region widened by
/// half the brush width.
#[derive(Debug, Clone, PartialEq)]
pub struct FocusArea {
    /// Hull vertices in counter-clockwise order.
    hull: Vec<[f64; 2]>,
    /// The hull's lower and upper boundary as functions of x: vertices sorted by x.
    lower: Vec<[f64; 2]>,
    upper: Vec<[f64; 2]>,
    radial: bool,
    /// The hull's bounding box: [x_min, y_min], [x_max, y_max].
    bounds: [[f64; 2]; 2],
}

impl FocusArea {
    /// The hull of chord-frame `points`: of (x, y) in the plane, reflected about the chord too when
    /// `mirror`; of the profile (x, +-sqrt(y^2 + z^2)) when `radial` (3D trajectories, fitted roll).
    pub fn new(points: impl IntoIterator<Item = Vec3>, mirror: bool, radial: bool) -> Self {
        let mut pts: Vec<[f64; 2]> = Vec::new();
        for p in points {
            let y = if radial {
                (p.y * p.y + p.z * p.z).sqrt()
            } else {
                p.y
            };
            pts.push([p.x, y]);
            if mirror || radial {
                pts.push([p.x, -y]);
            }
        }
        let hull = convex_hull(pts);
        let (lower, upper) = envelopes(&hull);
        let mut bounds = [[f64::INFINITY; 2], [f64::NEG_INFINITY; 2]];
        for h in &hull {
            for k in 0..2 {
                bounds[0][k] = bounds[0][k].min(h[k]);
                bounds[1][k] = bounds[1][k].max(h[k]);
            }
        }
        FocusArea {
            hull,
            lower,
            upper,
            radial,
            bounds,
        }
    }

    /// Hull vertices, counter-clockwise.
    #[cfg(test)]
    fn hull(&self) -> &[[f64; 2]] {
        &self.hull
    }

    /// A quick, conservative test: `true` only if `q` lies farther than `margin` outside the
    /// area's bounding box, hence outside the area widened by `margin` (`!contains`); `false`
    /// says nothing. A few comparisons, for skipping work before an exact test.
    #[inline]
    pub fn clearly_outside(&self, q: Vec3, margin: f64) -> bool {
        let y = if self.radial {
            (q.y * q.y + q.z * q.z).sqrt()
        } else {
            q.y
        };
        let [lo, hi] = self.bounds;
        q.x < lo[0] - margin || q.x > hi[0] + margin || y < lo[1] - margin || y > hi[1] + margin
    }

    /// Whether no point within `radius` of the chord-frame point `centre` is
    /// [`FocusArea::clearly_outside`] with `margin`: the ball lies in the area's bounding box
    /// widened by `margin`, with room to spare for rounding (1e-9 of the distances involved),
    /// so that points computed apart from `centre` and known to lie within `radius` of it
    /// (up to rounding) are not clearly outside either. `false` says nothing.
    #[inline]
    pub fn ball_within_box(&self, centre: Vec3, radius: f64, margin: f64) -> bool {
        let [lo, hi] = self.bounds;
        let room = 1e-9 * (1.0 + centre.norm() + radius + margin);
        let r = radius + room;
        let (y_lo, y_hi) = if self.radial {
            let rho = (centre.y * centre.y + centre.z * centre.z).sqrt();
            ((rho - r).max(0.0), rho + r)
        } else {
            (centre.y - r, centre.y + r)
        };
        centre.x - r >= lo[0] - margin
            && centre.x + r <= hi[0] + margin
            && y_lo >= lo[1] - margin
            && y_hi <= hi[1] + margin
    }

    /// Whether the chord-frame point `q` lies within `margin` (chord-frame units) of the area.
    pub fn contains(&self, q: Vec3, margin: f64) -> bool {
        let p = if self.radial {
            [q.x, (q.y * q.y + q.z * q.z).sqrt()]
        } else {
            [q.x, q.y]
        };
        if self.clearly_outside(q, margin) {
            return false;
        }
        let n = self.hull.len();
        if n < 3 {
            return self.hull.iter().any(|h| dist2(*h, p) <= margin * margin)
                || (n == 2 && seg_dist2(self.hull[0], self.hull[1], p) <= margin * margin);
        }
        // Inside the hull: between its lower and upper boundary at x (O(log n)).
        if let (Some(lo), Some(hi)) = (
            envelope_at(&self.lower, p[0]),
            envelope_at(&self.upper, p[0]),
        ) {
            if lo <= p[1] && p[1] <= hi {
                return true;
            }
            // Above the upper chain or below the lower one, two answers in O(log n), each with
            // room for rounding (else the edges below decide): the chain's point straight
            // above or below is on the hull, so a gap within the margin is contained; and the
            // hull lies on the inner side of the line through the chain's edge at x, so a
            // distance from that line beyond the margin is not.
            let (gap, chain) = if p[1] > hi {
                (p[1] - hi, &self.upper)
            } else {
                (lo - p[1], &self.lower)
            };
            let room = 1e-9 * (1.0 + p[0].abs() + p[1].abs() + margin);
            if gap + room <= margin {
                return true;
            }
            if let Some((a, b)) = chain_edge(chain, p[0]) {
                let length = dist2(a, b).sqrt();
                if length > 0.0 && cross(a, b, p).abs() / length - room > margin {
                    return false;
                }
            }
        }
        (0..n).any(|i| seg_dist2(self.hull[i], self.hull[(i + 1) % n], p) <= margin * margin)
    }
}

/// The lower and upper chains of a counter-clockwise convex polygon, each sorted by x.
fn envelopes(hull: &[[f64; 2]]) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    if hull.len() < 3 {
        return (Vec::new(), Vec::new());
    }
    // Monotone chain output starts at the leftmost point and runs along the lower chain to the
    // rightmost point, then back along the upper chain.
    let right = (0..hull.len())
        .max_by(|&a, &b| {
            hull[a][0]
                .total_cmp(&hull[b][0])
                .then(hull[b][1].total_cmp(&hull[a][1]))
        })
        .unwrap_or(0);
    let lower = hull[..=right].to_vec();
    let mut upper: Vec<[f64; 2]> = hull[right..].to_vec();
    upper.push(hull[0]);
    upper.reverse();
    (lower, upper)
}

/// The chain's edge over x; `None` outside its x range.
fn chain_edge(chain: &[[f64; 2]], x: f64) -> Option<([f64; 2], [f64; 2])> {
    let (first, last) = (chain.first()?, chain.last()?);
    if x < first[0] || x > last[0] || chain.len() < 2 {
        return None;
    }
    let j = chain
        .partition_point(|v| v[0] < x)
        .clamp(1, chain.len() - 1);
    Some((chain[j - 1], chain[j]))
}

/// The chain's y at x by linear interpolation; `None` outside its x range.
fn envelope_at(chain: &[[f64; 2]], x: f64) -> Option<f64> {
    let (a, b) = chain_edge(chain, x)?;
    Some(if b[0] > a[0] {
        a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0])
    } else {
        a[1].max(b[1])
    })
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn dist2(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

fn seg_dist2(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist2([a[0] + t * d[0], a[1] + t * d[1]], p)
}

/// The points that can be vertices of the convex hull of `pts`: all but those strictly inside
/// the polygon of the extreme points in eight directions (x, x + y, y, y - x and their
/// opposites), which are strictly inside the hull (the Akl-Toussaint heuristic). Of the tens of
/// thousands of tabulated points of a set, few remain to be sorted.
fn outside_octagon(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    // Counter-clockwise directions; the extreme point of each maximises d . p.
    const DIRECTIONS: [[f64; 2]; 8] = [
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [-1.0, 1.0],
        [-1.0, 0.0],
        [-1.0, -1.0],
        [0.0, -1.0],
        [1.0, -1.0],
    ];
    let Some(&first) = pts.first() else {
        return pts;
    };
    let mut extreme = [first; 8];
    for p in &pts {
        for (e, d) in extreme.iter_mut().zip(DIRECTIONS) {
            if d[0] * p[0] + d[1] * p[1] > d[0] * e[0] + d[1] * e[1] {
                *e = *p;
            }
        }
    }
    let mut polygon: Vec<[f64; 2]> = Vec::with_capacity(8);
    for e in extreme {
        if polygon.last() != Some(&e) && polygon.first() != Some(&e) {
            polygon.push(e);
        }
    }
    if polygon.len() < 3 {
        return pts;
    }
    let k = polygon.len();
    pts.retain(|&p| (0..k).any(|i| cross(polygon[i], polygon[(i + 1) % k], p) <= 0.0));
    pts
}

/// Andrew's monotone chain; counter-clockwise, without collinear points.
fn convex_hull(pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    let mut pts = outside_octagon(pts);
    pts.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_hull_and_margin() {
        let pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5)]
            .map(|(x, y)| Vec3::new(x, y, 0.0));
        let f = FocusArea::new(pts, false, false);
        assert_eq!(f.hull().len(), 4);
        assert!(f.contains(Vec3::new(0.5, 0.5, 0.0), 0.0));
        assert!(!f.contains(Vec3::new(1.2, 0.5, 0.0), 0.1));
        assert!(f.contains(Vec3::new(1.2, 0.5, 0.0), 0.21));
    }

    #[test]
    fn envelope_test_agrees_with_edge_test() {
        let pts = (0..200).map(|k| {
            let a = k as f64 * 0.1;
            Vec3::new(
                0.5 + 0.6 * a.cos() * (1.0 + 0.3 * (3.0 * a).sin()),
                0.4 * a.sin(),
                0.0,
            )
        });
        let f = FocusArea::new(pts, false, false);
        let h = f.hull();
        for k in 0..2000 {
            let p = [
                -0.3 + 1.6 * ((k * 37) % 1000) as f64 / 1000.0,
                -0.6 + 1.2 * ((k * 91) % 1000) as f64 / 1000.0,
            ];
            let inside = (0..h.len()).all(|i| cross(h[i], h[(i + 1) % h.len()], p) >= 0.0);
            assert_eq!(f.contains(Vec3::new(p[0], p[1], 0.0), 0.0), inside, "{p:?}");
        }
    }

    /// The area widened by a margin as `contains` answered it before its shortcuts above and
    /// below the chains: inside the box, and between the chains or within the margin of an
    /// edge.
    fn by_edges(f: &FocusArea, p: [f64; 2], margin: f64) -> bool {
        let h = f.hull();
        let n = h.len();
        if f.clearly_outside(Vec3::new(p[0], p[1], 0.0), margin) {
            return false;
        }
        if let (Some(lo), Some(hi)) = (envelope_at(&f.lower, p[0]), envelope_at(&f.upper, p[0]))
            && lo <= p[1]
            && p[1] <= hi
        {
            return true;
        }
        (0..n).any(|i| seg_dist2(h[i], h[(i + 1) % n], p) <= margin * margin)
    }

    fn blob() -> FocusArea {
        let pts = (0..200).map(|k| {
            let a = k as f64 * 0.1;
            Vec3::new(
                0.5 + 0.6 * a.cos() * (1.0 + 0.3 * (3.0 * a).sin()),
                0.4 * a.sin(),
                0.0,
            )
        });
        FocusArea::new(pts, false, false)
    }

    #[test]
    fn the_widened_area_is_the_hull_within_the_margin_of_an_edge() {
        // Points on a fine grid around the hull, several margins, and points placed at the
        // margin's distance from an edge (where the shortcuts above and below a chain must
        // give way to the edges).
        let f = blob();
        for margin in [0.0, 0.01, 0.05, 0.2] {
            for k in 0..4000 {
                let p = [
                    -0.5 + 2.0 * ((k * 37) % 1000) as f64 / 1000.0,
                    -0.9 + 1.8 * ((k * 91) % 1000) as f64 / 1000.0,
                ];
                let q = Vec3::new(p[0], p[1], 0.0);
                assert_eq!(
                    f.contains(q, margin),
                    by_edges(&f, p, margin),
                    "{p:?} {margin}"
                );
            }
            let h = f.hull();
            for i in 0..h.len() {
                let (a, b) = (h[i], h[(i + 1) % h.len()]);
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let len = dx.hypot(dy);
                for t in [0.0, 0.3, 0.5, 1.0] {
                    for off in [0.999, 1.0, 1.001] {
                        // Outward normal of a counter-clockwise edge: (dy, -dx).
                        let p = [
                            a[0] + t * dx + off * margin * dy / len,
                            a[1] + t * dy - off * margin * dx / len,
                        ];
                        let q = Vec3::new(p[0], p[1], 0.0);
                        assert_eq!(f.contains(q, margin), by_edges(&f, p, margin), "{p:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_ball_within_the_box_holds_no_point_clearly_outside() {
        for (f, radial) in [
            (blob(), false),
            (
                FocusArea::new(
                    [(0.0, 0.0), (0.5, 0.4), (1.0, 0.0)].map(|(x, y)| Vec3::new(x, y, 0.0)),
                    false,
                    true,
                ),
                true,
            ),
        ] {
            let (mut within, mut total) = (0, 0);
            for k in 0..3000 {
                let c = Vec3::new(
                    -0.4 + 1.8 * ((k * 37) % 1000) as f64 / 1000.0,
                    -0.7 + 1.4 * ((k * 91) % 1000) as f64 / 1000.0,
                    if radial {
                        -0.5 + ((k * 53) % 1000) as f64 / 1000.0
                    } else {
                        0.0
                    },
                );
                let r = 0.2 * ((k * 17) % 100) as f64 / 100.0;
                let margin = 0.05;
                total += 1;
                if f.ball_within_box(c, r, margin) {
                    within += 1;
                    // Points on the ball's surface in many directions.
                    for j in 0..26 {
                        let (th, ph) = (j as f64 * 0.7, j as f64 * 1.3);
                        let d = Vec3::new(th.cos() * ph.sin(), th.sin() * ph.sin(), ph.cos());
                        let d = if radial {
                            d
                        } else {
                            Vec3::new(d.x, d.y, 0.0).normalize()
                        };
                        assert!(!f.clearly_outside(c + d * r, margin), "{c:?} {r}");
                    }
                }
            }
            assert!(within > total / 10 && within < total, "{within} of {total}");
        }
    }

    #[test]
    fn radial_area_is_symmetric() {
        let pts = [(0.0, 0.0), (0.5, 0.4), (1.0, 0.0)].map(|(x, y)| Vec3::new(x, y, 0.0));
        let f = FocusArea::new(pts, false, true);
        assert!(f.contains(Vec3::new(0.5, 0.0, -0.3), 0.0));
        assert!(!f.contains(Vec3::new(0.5, 0.0, -0.5), 0.05));
    }
}
