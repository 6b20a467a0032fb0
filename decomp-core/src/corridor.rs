//! Where a primitive set's tables lie, interval by interval of the table position: the boxes
//! the screen of a long segment reads its samples against (docs/algorithm.md Section 8,
//! rule 5), for the whole set and for groups of alike placements.

use crate::Vec3;
use crate::prepared::DENSE;

/// A box [x_min, x_max, y_min, y_max] in the chord frame (in (x, radius) about the chord when
/// primitives roll).
pub(crate) type Bounds = [f64; 4];

/// A placement the screen reads on its own: primitive `primitive`, mirrored or not (in the
/// plane; about the chord, where primitives roll, a mirror image is a roll and `mirrored` is
/// false).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Leaf {
    pub(crate) primitive: usize,
    pub(crate) mirrored: bool,
}

/// Placements whose tables lie close together, and the box holding all of them at each
/// interval of the table position: entry j for u in [j / (DENSE - 1), (j + 1) / (DENSE - 1)].
#[derive(Debug, Clone)]
pub(crate) struct Group {
    pub(crate) leaves: Vec<Leaf>,
    pub(crate) boxes: Vec<Bounds>,
}

/// The set's corridor (every placement's boxes at once) and its placements in groups.
#[derive(Debug, Clone)]
pub(crate) struct Corridors {
    pub(crate) all: Vec<Bounds>,
    pub(crate) groups: Vec<Group>,
    /// The box holding all of `all`: a point far from it is far from the corridor at every
    /// table position.
    pub(crate) hull: Bounds,
}

/// The box that holds nothing: the start of a [`union`].
const EMPTY: Bounds = [
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

/// The smallest box holding both `a` and `b`.
fn union(a: Bounds, b: Bounds) -> Bounds {
    [
        a[0].min(b[0]),
        a[1].max(b[1]),
        a[2].min(b[2]),
        a[3].max(b[3]),
    ]
}

/// The squared distance of (x, y) from the box `b` (0 inside it).
#[inline]
pub(crate) fn gap2(b: &Bounds, x: f64, y: f64) -> f64 {
    let [x_lo, x_hi, y_lo, y_hi] = *b;
    let dx = (x_lo - x).max(x - x_hi).max(0.0);
    let dy = (y_lo - y).max(y - y_hi).max(0.0);
    dx * dx + dy * dy
}

/// Interior table positions whose points place a leaf for grouping.
const FEATURES: usize = 15;

/// Rounds of Lloyd's assignment when grouping.
const ROUNDS: usize = 4;

impl Corridors {
    /// The corridors of primitives laid out as `ramps` (for primitive i, entry
    /// i (DENSE - 1) + j holds table point j and the step to point j + 1), mirror images
    /// included when `mirror`, in (x, radius) about the chord when `radial`.
    ///
    /// Groups: about sqrt(L) of the L leaves, by Lloyd's iteration on each leaf's points at
    /// `FEATURES` interior table positions (seeds spread farthest first from leaf 0; ties to
    /// the lower index), so that a sample far from a group's box rules out all its leaves at
    /// once. The grouping only makes the screen faster: every box holds its leaves' points.
    pub(crate) fn new(ramps: &[[Vec3; 2]], mirror: bool, radial: bool) -> Self {
        let tables: Vec<&[[Vec3; 2]]> = ramps.chunks_exact(DENSE - 1).collect();
        let mut leaves = Vec::new();
        for primitive in 0..tables.len() {
            leaves.push(Leaf {
                primitive,
                mirrored: false,
            });
            if mirror && !radial {
                leaves.push(Leaf {
                    primitive,
                    mirrored: true,
                });
            }
        }
        let boxes_of = |members: &[Leaf]| -> Vec<Bounds> {
            let mut boxes = vec![EMPTY; DENSE - 1];
            for leaf in members {
                for (b, [p, step]) in boxes.iter_mut().zip(tables[leaf.primitive]) {
                    *b = union(*b, segment_box(*p, *step, leaf.mirrored, radial));
                }
            }
            boxes
        };
        // A radial set with mirror images allowed is the same set: a mirror image is a roll.
        // The whole set's corridor in the plane holds the mirror images when they are allowed.
        let all = boxes_of(&leaves);
        let groups = group(&leaves, &tables, radial)
            .into_iter()
            .map(|members| Group {
                boxes: boxes_of(&members),
                leaves: members,
            })
            .collect();
        let hull = all.iter().fold(EMPTY, |h, b| union(h, *b));
        Corridors { all, groups, hull }
    }
}

/// The box of the table segment from `p` by `step` (mirrored about the chord when `mirrored`):
/// in (x, radius) when `radial`, where the radius is convex along the segment (its largest at
/// an end, its least the segment's distance from the chord's axis).
fn segment_box(p: Vec3, step: Vec3, mirrored: bool, radial: bool) -> Bounds {
    let q = p + step;
    let (y_lo, y_hi) = if radial {
        let (a, d) = (p.yz(), step.yz());
        let t = if d.norm_squared() > 0.0 {
            (-a.dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let least = (a + d * t).norm();
        (least, p.yz().norm().max(q.yz().norm()))
    } else if mirrored {
        (-p.y.max(q.y), -p.y.min(q.y))
    } else {
        (p.y.min(q.y), p.y.max(q.y))
    };
    [p.x.min(q.x), p.x.max(q.x), y_lo, y_hi]
}

/// A leaf's points at `FEATURES` interior table positions, as the screen reads them: (x, y)
/// with y mirrored, or (x, radius).
fn features(leaf: Leaf, tables: &[&[[Vec3; 2]]], radial: bool) -> [(f64, f64); FEATURES] {
    let table = tables[leaf.primitive];
    std::array::from_fn(|f| {
        let j = (f + 1) * (DENSE - 1) / (FEATURES + 1);
        let p = table[j][0];
        let y = if radial {
            p.yz().norm()
        } else if leaf.mirrored {
            -p.y
        } else {
            p.y
        };
        (p.x, y)
    })
}

fn distance2(a: &[(f64, f64); FEATURES], b: &[(f64, f64); FEATURES]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2))
        .sum()
}

/// The leaves in about sqrt(L) groups of alike features (see [`Corridors::new`]); no group
/// is empty, every leaf is in one.
fn group(leaves: &[Leaf], tables: &[&[[Vec3; 2]]], radial: bool) -> Vec<Vec<Leaf>> {
    let count = (leaves.len() as f64).sqrt().ceil() as usize;
    let feats: Vec<_> = leaves
        .iter()
        .map(|&l| features(l, tables, radial))
        .collect();
    if count <= 1 || leaves.len() <= 4 {
        return leaves.iter().map(|&l| vec![l]).collect();
    }
    // Seeds farthest first from leaf 0.
    let mut centres = vec![feats[0]];
    let mut nearest: Vec<f64> = feats.iter().map(|f| distance2(f, &feats[0])).collect();
    while centres.len() < count {
        let (far, _) =
            nearest.iter().enumerate().fold(
                (0, -1.0),
                |best, (i, &d)| if d > best.1 { (i, d) } else { best },
            );
        centres.push(feats[far]);
        for (n, f) in nearest.iter_mut().zip(&feats) {
            *n = n.min(distance2(f, &feats[far]));
        }
    }
    let assign = |centres: &[[(f64, f64); FEATURES]]| -> Vec<usize> {
        feats
            .iter()
            .map(|f| {
                let mut best = (0, f64::INFINITY);
                for (c, centre) in centres.iter().enumerate() {
                    let d = distance2(f, centre);
                    if d < best.1 {
                        best = (c, d);
                    }
                }
                best.0
            })
            .collect()
    };
    let mut owner = assign(&centres);
    for _ in 0..ROUNDS {
        for (c, centre) in centres.iter_mut().enumerate() {
            let members: Vec<usize> = (0..leaves.len()).filter(|&l| owner[l] == c).collect();
            if members.is_empty() {
                continue;
            }
            let n = members.len() as f64;
            *centre = std::array::from_fn(|f| {
                let (x, y) = members.iter().fold((0.0, 0.0), |s, &l| {
                    (s.0 + feats[l][f].0, s.1 + feats[l][f].1)
                });
                (x / n, y / n)
            });
        }
        owner = assign(&centres);
    }
    (0..centres.len())
        .map(|c| {
            (0..leaves.len())
                .filter(|&l| owner[l] == c)
                .map(|l| leaves[l])
                .collect::<Vec<_>>()
        })
        .filter(|g| !g.is_empty())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prepared::TablePos;
    use crate::test_sets::{Bumps, Waves};
    use crate::{PreparedSet, PrimitiveSource};

    /// Every leaf is in exactly one group, and each group's box, the corridor's and its hull hold
    /// its leaves' table points at every position of the interval; a set of many alike
    /// primitives does form groups.
    #[test]
    fn every_group_box_holds_its_leaves() {
        let sets: [(&dyn PrimitiveSource, bool); 4] = [
            (&Bumps::PLAIN, false),
            (
                &Bumps {
                    height: 0.3,
                    mirror: true,
                },
                true,
            ),
            (
                &Waves {
                    count: 30,
                    mirror: true,
                },
                true,
            ),
            (
                &Waves {
                    count: 12,
                    mirror: false,
                },
                false,
            ),
        ];
        for (set, mirror) in sets {
            let prepared = PreparedSet::new(set).unwrap();
            for radial in [false, true] {
                for by_arc in [false, true] {
                    let c = prepared.corridors(by_arc, radial);
                    let mut seen: Vec<Leaf> =
                        c.groups.iter().flat_map(|g| g.leaves.clone()).collect();
                    let leaves = seen.len();
                    seen.sort_by_key(|l| (l.primitive, l.mirrored));
                    seen.dedup();
                    assert_eq!(seen.len(), leaves);
                    let per = if mirror && !radial { 2 } else { 1 };
                    assert_eq!(leaves, per * set.len());
                    if set.len() > 10 {
                        assert!(c.groups.len() < leaves / 2, "{} groups", c.groups.len());
                    }
                    for g in &c.groups {
                        for leaf in &g.leaves {
                            for k in 0..=512 {
                                let at = TablePos::of(k as f64 / 512.0);
                                let p = prepared.tabulated(leaf.primitive, at, by_arc);
                                let y = if radial {
                                    p.yz().norm()
                                } else if leaf.mirrored {
                                    -p.y
                                } else {
                                    p.y
                                };
                                for b in [&g.boxes[at.entry().0], &c.all[at.entry().0], &c.hull] {
                                    let e = 1e-12;
                                    assert!(p.x >= b[0] - e && p.x <= b[1] + e, "{p:?} {b:?}");
                                    assert!(y >= b[2] - e && y <= b[3] + e, "{p:?} {b:?}");
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}
