//! Tables computed once per primitive set: dense samples, arc-length parametrisation, area of focus.

use std::sync::OnceLock;

use crate::corridor::Corridors;
use crate::sweep::PlanarSweep;
use crate::{FocusArea, PrimitiveSource, Result, Vec3};

/// Number of uniform parameters at which each primitive is tabulated.
pub(crate) const DENSE: usize = 257;
/// Entries of each primitive's arc-length-to-parameter table.
const INVERSE: usize = 4097;
/// Stride of the coarse polyline used to bound nearest-point searches.
const COARSE: usize = 8;

/// A primitive set's derived tables, computed once and shared by every fit.
///
/// For each primitive: `DENSE` points at uniform s (the polyline used for geometric distances
/// to the brush) and their normalised cumulative arc length (to evaluate a primitive at a given
/// fraction of its length, for [`Alignment::ArcLength`](crate::Alignment::ArcLength)). For the set:
/// its [`FocusArea`] in the plane and about the chord (3D).
#[derive(Debug, Clone)]
pub struct PreparedSet {
    pub(crate) dense: Vec<Vec<Vec3>>,
    /// The primitives at uniform s, laid out for interpolation: for primitive i, entry
    /// i (DENSE - 1) + j holds point j and the step to point j + 1.
    ramp_time: Vec<[Vec3; 2]>,
    /// The same at uniform fractions of each primitive's arc length.
    ramp_arc: Vec<[Vec3; 2]>,
    /// Per primitive: the normalised cumulative arc length at the `DENSE` uniform parameters.
    arc: Vec<Vec<f64>>,
    /// Per primitive: s at `INVERSE` uniform fractions of arc length, computed when the
    /// primitive is first evaluated by arc length (most of a large set never wins a fit of a
    /// short input).
    inverse: Vec<OnceLock<Vec<f64>>>,
    /// The area of focus in the plane and about the chord, each computed when first asked for
    /// (a 2D input never needs the second).
    planar: OnceLock<FocusArea>,
    radial: OnceLock<FocusArea>,
    mirror: bool,
    /// Per primitive: the largest distance of a dense point from the coarse polyline.
    sagitta: Vec<f64>,
    /// The tables entry by entry, for scoring every primitive at once ([`PlanarSweep`]), built
    /// when first asked for (a 3D or tiny input never needs them).
    sweep_time: OnceLock<PlanarSweep>,
    sweep_arc: OnceLock<PlanarSweep>,
    /// Per primitive: how far its tables may lie from the curve a fit evaluates
    /// ([`PreparedSet::deviation`]), measured when first asked for.
    deviation: Vec<OnceLock<f64>>,
    /// The largest of `deviation`, measured when first asked for ([`PreparedSet::slack`]).
    slack: OnceLock<f64>,
    /// Where any primitive's table lies at each interval of its parameter
    /// ([`PreparedSet::corridor`]): planar and radial, by time and by arc length.
    corridors: [OnceLock<Corridors>; 4],
}

impl PreparedSet {
    /// Validates `source` and tabulates it.
    pub fn new<S: PrimitiveSource + ?Sized>(source: &S) -> Result<Self> {
        source.validate()?;
        let dense: Vec<Vec<Vec3>> = (0..source.len()).map(|i| source.sample(i, DENSE)).collect();
        let arc: Vec<Vec<f64>> = dense
            .iter()
            .map(|pts| {
                let mut acc = 0.0;
                let mut s = vec![0.0];
                for w in pts.windows(2) {
                    acc += (w[1] - w[0]).norm();
                    s.push(acc);
                }
                // A primitive spans a unit chord, so its length is at least 1.
                s.iter_mut().for_each(|v| *v /= acc);
                s
            })
            .collect();
        let sagitta = dense
            .iter()
            .map(|pts| {
                (0..DENSE - 1)
                    .map(|k| {
                        let j = k / COARSE;
                        seg_dist2(pts[j * COARSE], pts[(j + 1) * COARSE], pts[k])
                            .0
                            .sqrt()
                    })
                    .fold(0.0, f64::max)
                    * (1.0 + 1e-9)
            })
            .collect();
        let by_arc: Vec<Vec<Vec3>> = arc
            .iter()
            .enumerate()
            .map(|(i, arc)| {
                // The entries of the inverse table at every (INVERSE - 1) / (DENSE - 1)-th
                // fraction, computed alone (the same values, `inverse_table`'s test).
                let s: Vec<f64> = (0..DENSE)
                    .map(|k| invert(arc, inverse_fraction(k * (INVERSE - 1) / (DENSE - 1))))
                    .collect();
                let mut out = vec![Vec3::zeros(); DENSE];
                source.eval_into(i, &s, &mut out);
                out
            })
            .collect();
        let ramps = |tables: &[Vec<Vec3>]| -> Vec<[Vec3; 2]> {
            tables
                .iter()
                .flat_map(|t| t.windows(2).map(|w| [w[0], w[1] - w[0]]))
                .collect()
        };
        let (ramp_time, ramp_arc) = (ramps(&dense), ramps(&by_arc));
        Ok(PreparedSet {
            sweep_time: OnceLock::new(),
            sweep_arc: OnceLock::new(),
            planar: OnceLock::new(),
            radial: OnceLock::new(),
            mirror: source.allows_mirror(),
            ramp_time,
            ramp_arc,
            dense,
            inverse: arc.iter().map(|_| OnceLock::new()).collect(),
            deviation: arc.iter().map(|_| OnceLock::new()).collect(),
            slack: OnceLock::new(),
            corridors: Default::default(),
            arc,
            sagitta,
        })
    }

    /// Where the set's tables lie at each interval of the table position: entry j is the box
    /// [x_min, x_max, y_min, y_max] holding every primitive's tabulated point for u in
    /// [j / (DENSE - 1), (j + 1) / (DENSE - 1)] (the segment between table points j and j + 1),
    /// by arc length with `by_arc`, mirror images included when the set allows them, and with
    /// `radial` in (x, sqrt(y^2 + z^2)) about the chord (3D, where primitives roll). The exact
    /// curve of any primitive at such a u lies within its [`PreparedSet::deviation`] of the box.
    #[inline]
    pub(crate) fn corridor(&self, by_arc: bool, radial: bool) -> &[[f64; 4]] {
        &self.corridors(by_arc, radial).all
    }

    /// The [`PreparedSet::corridor`] and the set's placements in groups, each with its own
    /// boxes ([`Corridors`]); built when first asked for.
    #[inline]
    pub(crate) fn corridors(&self, by_arc: bool, radial: bool) -> &Corridors {
        let slot = usize::from(by_arc) + 2 * usize::from(radial);
        self.corridors[slot].get_or_init(|| {
            let ramps = if by_arc {
                &self.ramp_arc
            } else {
                &self.ramp_time
            };
            Corridors::new(ramps, self.mirror, radial)
        })
    }

    /// The area of focus for trajectories of dimension `dim`.
    pub fn focus(&self, dim: usize) -> &FocusArea {
        let radial = dim == 3;
        let area = if radial { &self.radial } else { &self.planar };
        area.get_or_init(|| {
            FocusArea::new(self.dense.iter().flatten().copied(), self.mirror, radial)
        })
    }

    /// Primitive `i` at the table position `at` (see [`TablePos`]): `at` is taken from s
    /// (uniform time) or, with `by_arc`, from the fraction of its arc length. Linear
    /// interpolation, off by at most the chord of the table's spacing times its curvature, about
    /// 1e-4 chord lengths for smooth primitives.
    #[inline]
    pub(crate) fn tabulated(&self, i: usize, at: TablePos, by_arc: bool) -> Vec3 {
        let ramps = if by_arc {
            &self.ramp_arc
        } else {
            &self.ramp_time
        };
        let [point, step] = ramps[i * (DENSE - 1) + at.j];
        point + step * at.f
    }

    /// The sweep table of uniform time, or with `by_arc` of uniform arc length.
    pub(crate) fn sweep(&self, by_arc: bool) -> &PlanarSweep {
        let (table, ramps) = if by_arc {
            (&self.sweep_arc, &self.ramp_arc)
        } else {
            (&self.sweep_time, &self.ramp_time)
        };
        table.get_or_init(|| PlanarSweep::new(self.dense.len(), ramps))
    }

    /// Primitive `i`'s table (uniform time, or with `by_arc` uniform arc length) as
    /// (point, step to the next point) pairs, one per interval.
    #[inline]
    pub(crate) fn ramps(&self, i: usize, by_arc: bool) -> &[[Vec3; 2]; DENSE - 1] {
        let ramps = if by_arc {
            &self.ramp_arc
        } else {
            &self.ramp_time
        };
        ramps[i * (DENSE - 1)..(i + 1) * (DENSE - 1)]
            .try_into()
            .unwrap_or_else(|_| unreachable!("DENSE - 1 intervals per primitive"))
    }

    /// The parameter s at which primitive `i` has covered the fraction `u` of its arc length
    /// (linear interpolation in a table of `INVERSE` uniform fractions).
    #[cfg(test)]
    pub fn param_at_arc(&self, i: usize, u: f64) -> f64 {
        lerp(self.inverse(i), u)
    }

    /// [`param_at_arc`](Self::param_at_arc) at each of `u`, appended to `out`.
    pub(crate) fn params_at_arc(&self, i: usize, u: &[f64], out: &mut Vec<f64>) {
        let table = self.inverse(i);
        out.extend(u.iter().map(|&u| lerp(table, u)));
    }

    /// How far, in chord lengths, primitive `i`'s tables (either pairing) may lie from the
    /// curve a fit evaluates exactly at the same alignment parameter u: delta_i >=
    /// |table(u) - x_i(s(u))| for every u, and >= the tables' distance from the chord's ends at
    /// u = 0 and 1. Measured on first use at the middle of every interval of the tables (where
    /// linear interpolation of a smooth curve is farthest off: the error of a chord is about
    /// t (1 - t) h^2 |x''| / 2 at fraction t of an interval of length h) and doubled.
    ///
    /// It turns a table score into a floor on the exact one: with T the table score of m
    /// chord-frame samples and E the exact squared error (ends pinned), the triangle inequality
    /// in R^(dim m) gives sqrt(E) >= sqrt(T) - sqrt(m) delta_i.
    pub(crate) fn deviation<S: PrimitiveSource + ?Sized>(&self, source: &S, i: usize) -> f64 {
        *self.deviation[i].get_or_init(|| self.measure_deviation(source, i))
    }

    /// How far, in chord lengths, the curve a fit evaluates may lie outside the area of focus
    /// of the dense samples: the largest [`PreparedSet::deviation`] of the set (the tables run
    /// between dense samples, so they lie in the samples' hull, and the exact curve within its
    /// deviation of the tables). Measured when first asked for.
    pub(crate) fn slack<S: PrimitiveSource + ?Sized>(&self, source: &S) -> f64 {
        *self.slack.get_or_init(|| {
            (0..self.dense.len())
                .map(|i| self.deviation(source, i))
                .fold(0.0, f64::max)
        })
    }

    fn measure_deviation<S: PrimitiveSource + ?Sized>(&self, source: &S, i: usize) -> f64 {
        let intervals = (DENSE - 1) as f64;
        let u: Vec<f64> = (0..DENSE - 1)
            .map(|j| (j as f64 + 0.5) / intervals)
            .collect();
        let mut exact = vec![Vec3::zeros(); u.len()];
        let mut worst = 0.0f64;
        let mut s = Vec::with_capacity(u.len());
        for by_arc in [false, true] {
            s.clear();
            if by_arc {
                // The middle of an interval is an entry of the inverse table (its spacing
                // divides the tables'), so the parameter is that entry's, computed alone as
                // `inverse_table` computes it, without building the table.
                s.extend(u.iter().map(|&u| invert(&self.arc[i], u)));
            } else {
                s.extend_from_slice(&u);
            }
            source.eval_into(i, &s, &mut exact);
            for (&u, e) in u.iter().zip(&exact) {
                worst = worst.max((self.tabulated(i, TablePos::of(u), by_arc) - e).norm());
            }
            let start = self.tabulated(i, TablePos::of(0.0), by_arc);
            let end = self.tabulated(i, TablePos::of(1.0), by_arc) - Vec3::x();
            worst = worst.max(start.norm()).max(end.norm());
        }
        if worst.is_finite() {
            2.0 * worst + 1e-12
        } else {
            f64::INFINITY
        }
    }

    /// Primitive `i`'s inverse arc-length table, computed on first use.
    fn inverse(&self, i: usize) -> &[f64] {
        self.inverse[i].get_or_init(|| inverse_table(&self.arc[i]))
    }

    /// Nearest point of primitive `i`'s dense polyline to the chord-frame point `q`: returns the
    /// offset q - nearest and, for a planar curve, the side (+1 left of the direction of travel,
    /// -1 right, 0 on the curve). One query; a run of queries along a segment goes faster
    /// through a [`Lateral`] search, which finds the same nearest point.
    #[cfg(test)]
    pub(crate) fn lateral(&self, i: usize, q: Vec3) -> (Vec3, f64) {
        Lateral::new(self, i).nearest(q)
    }
}

/// Spans of `COARSE` dense points.
const SPANS: usize = (DENSE - 1) / COARSE;

/// Nearest points of one primitive's dense polyline to a run of chord-frame points, exact for
/// the dense polyline: distances to a coarse polyline (every `COARSE`-th point), whose spans
/// all lie within `sagitta[i]` of the dense ones, bound which coarse spans can hold the nearest
/// dense point, and only those are searched densely. Between queries the coarse distances are
/// kept as lower bounds, lowered by how far the query moved (a distance changes by at most
/// that), so that along a segment - whose samples are close to each other - most coarse spans
/// are ruled out without being measured again, and the previous nearest span is searched
/// first.
pub(crate) struct Lateral<'p> {
    pts: &'p [Vec3],
    slack: f64,
    /// Lower bounds of each coarse span's distance to the last query.
    bound: [f64; SPANS],
    /// The last query and the span its nearest point was in.
    last: Option<(Vec3, usize)>,
}

impl<'p> Lateral<'p> {
    /// A search of primitive `i` of `set`.
    pub(crate) fn new(set: &'p PreparedSet, i: usize) -> Self {
        Lateral {
            pts: &set.dense[i],
            slack: set.sagitta[i],
            bound: [0.0; SPANS],
            last: None,
        }
    }

    fn coarse(&self, j: usize, q: Vec3) -> f64 {
        seg_dist2(self.pts[j * COARSE], self.pts[(j + 1) * COARSE], q)
            .0
            .sqrt()
    }

    fn search(&self, j: usize, q: Vec3, best: &mut (f64, Vec3, Vec3, usize)) {
        for k in j * COARSE..(j + 1) * COARSE {
            let (d2, o, d) = seg_dist2(self.pts[k], self.pts[k + 1], q);
            if d2 < best.0 {
                *best = (d2, o, d, j);
            }
        }
    }

    /// The offset from the nearest point to `q` and the side of `q` (see
    /// [`PreparedSet::lateral`]).
    pub(crate) fn nearest(&mut self, q: Vec3) -> (Vec3, f64) {
        let first = match self.last {
            Some((prev, span)) => {
                let moved = (q - prev).norm();
                for b in &mut self.bound {
                    *b -= moved;
                }
                span
            }
            None => {
                for j in 0..SPANS {
                    self.bound[j] = self.coarse(j, q);
                }
                (0..SPANS)
                    .min_by(|&x, &y| self.bound[x].total_cmp(&self.bound[y]))
                    .unwrap_or(0)
            }
        };
        let mut best = (f64::INFINITY, Vec3::zeros(), Vec3::x(), first);
        self.search(first, q, &mut best);
        for j in 0..SPANS {
            // A dense point of span j is at least (coarse distance - slack) away.
            if j == first || self.bound[j] - self.slack > best.0.sqrt() {
                continue;
            }
            if self.last.is_some() {
                self.bound[j] = self.coarse(j, q);
                if self.bound[j] - self.slack > best.0.sqrt() {
                    continue;
                }
            }
            self.search(j, q, &mut best);
        }
        let (_, o, d, span) = best;
        self.last = Some((q, span));
        let side = (d.x * o.y - d.y * o.x).signum();
        (o, if o.norm_squared() > 0.0 { side } else { 0.0 })
    }
}

/// The parameters at which the normalised cumulative arc length `arc` (at `DENSE` uniform
/// parameters, non-decreasing) reaches each of `INVERSE` uniform fractions: [`invert`] at each,
/// with the search for the first entry >= u made by one sweep, since u increases (the same
/// entry a binary search finds, in O(DENSE + INVERSE) for the whole table).
fn inverse_table(arc: &[f64]) -> Vec<f64> {
    let mut j = 0;
    (0..INVERSE)
        .map(|k| {
            let u = inverse_fraction(k);
            while j < arc.len() && arc[j] < u {
                j += 1;
            }
            interpolate(arc, j, u)
        })
        .collect()
}

/// The fraction of arc length of the inverse table's entry `k`.
fn inverse_fraction(k: usize) -> f64 {
    k as f64 / (INVERSE - 1) as f64
}

/// The parameter at which the normalised cumulative arc length `arc` (at `DENSE` uniform
/// parameters) reaches `u`, by linear interpolation.
fn invert(arc: &[f64], u: f64) -> f64 {
    interpolate(arc, arc.partition_point(|&v| v < u), u)
}

/// Linear interpolation of the parameter where `arc` reaches `u`, with `j` the first entry of
/// `arc` >= u.
fn interpolate(arc: &[f64], j: usize, u: f64) -> f64 {
    let j = j.clamp(1, DENSE - 1);
    let (a0, a1) = (arc[j - 1], arc[j]);
    let f = if a1 > a0 {
        ((u - a0) / (a1 - a0)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((j - 1) as f64 + f) / (DENSE - 1) as f64
}

/// Squared distance from `q` to the segment [a, b], the offset q - nearest, and b - a.
fn seg_dist2(a: Vec3, b: Vec3, q: Vec3) -> (f64, Vec3, Vec3) {
    let d = b - a;
    let len2 = d.norm_squared();
    let t = if len2 > 0.0 {
        ((q - a).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let o = q - (a + d * t);
    (o.norm_squared(), o, d)
}

/// Where a parameter u in [0, 1] (clamped) falls in a table of `DENSE` values at uniform
/// parameters: entry `j` and the fraction `f` towards entry j + 1. The same for every primitive
/// and both of its tables, so a fit computes it once per sample, not once per primitive.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct TablePos {
    j: usize,
    f: f64,
}

impl TablePos {
    /// The point at this position of a table from [`PreparedSet::ramps`], x and y only (the
    /// same arithmetic as [`PreparedSet::tabulated`] for those coordinates).
    #[inline]
    pub(crate) fn planar(self, ramps: &[[Vec3; 2]; DENSE - 1]) -> (f64, f64) {
        let [point, step] = ramps[self.j.min(DENSE - 2)];
        (point.x + step.x * self.f, point.y + step.y * self.f)
    }

    /// The entry (at most `DENSE - 2`, as [`TablePos::planar`] reads it) and the fraction.
    #[inline]
    pub(crate) fn entry(self) -> (usize, f64) {
        (self.j.min(DENSE - 2), self.f)
    }
}

impl TablePos {
    /// The position of `u`: the same entry and fraction as [`lerp`] takes.
    #[inline]
    pub(crate) fn of(u: f64) -> Self {
        let x = u.clamp(0.0, 1.0) * (DENSE - 1) as f64;
        let j = (x as usize).min(DENSE - 2);
        TablePos { j, f: x - j as f64 }
    }
}

/// Linear interpolation at u in [0, 1] (clamped) in a table of values at uniform u (>= 2 entries).
#[inline]
fn lerp<T>(t: &[T], u: f64) -> T
where
    T: Copy
        + std::ops::Add<Output = T>
        + std::ops::Sub<Output = T>
        + std::ops::Mul<f64, Output = T>,
{
    let x = u.clamp(0.0, 1.0) * (t.len() - 1) as f64;
    let j = (x as usize).min(t.len() - 2);
    t[j] + (t[j + 1] - t[j]) * (x - j as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Arc2;
    impl PrimitiveSource for Arc2 {
        fn name(&self) -> &str {
            "arc"
        }
        fn precision(&self) -> f64 {
            0.1
        }
        fn len(&self) -> usize {
            1
        }
        fn primitive_name(&self, _: usize) -> &str {
            "quadratic speed line"
        }
        fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
            for (o, &s) in out.iter_mut().zip(s) {
                *o = Vec3::new(s * s, 0.0, 0.0);
            }
        }
    }

    #[test]
    fn arc_parameter_inverts_speed() {
        let p = PreparedSet::new(&Arc2).unwrap();
        // x = s^2 and arc length = x, so u = s^2.
        for u in [0.0, 0.09, 0.25, 0.64, 1.0] {
            let s = p.param_at_arc(0, u);
            assert!((s - f64::sqrt(u)).abs() < 2e-3, "u {u} s {s}");
        }
        let (o, side) = p.lateral(0, Vec3::new(0.5, -0.2, 0.0));
        assert!((o - Vec3::new(0.0, -0.2, 0.0)).norm() < 1e-12);
        assert_eq!(side, -1.0);
    }

    #[test]
    fn coarse_to_fine_search_is_exact() {
        let set = Bump;
        let p = PreparedSet::new(&set).unwrap();
        let dense = &p.dense[0];
        for k in 0..400 {
            let a = k as f64 * 0.37;
            let r = 0.02 + 0.6 * ((k * 7919) % 100) as f64 / 100.0;
            let q = Vec3::new(0.5 + r * a.cos() * 1.3, r * a.sin(), 0.0);
            let brute = dense
                .windows(2)
                .map(|w| seg_dist2(w[0], w[1], q).0)
                .fold(f64::INFINITY, f64::min)
                .sqrt();
            let (o, _) = p.lateral(0, q);
            assert!(
                (o.norm() - brute).abs() < 1e-12,
                "q {q:?}: {} vs {brute}",
                o.norm()
            );
        }
    }

    #[test]
    fn a_run_of_queries_finds_what_single_queries_find() {
        let p = PreparedSet::new(&Bump).unwrap();
        let mut run = Lateral::new(&p, 0);
        // A walk along and around the curve with small steps, some jumps, and a repeat.
        let mut q = Vec3::new(-0.1, 0.05, 0.0);
        for k in 0..600 {
            let t = k as f64 * 0.013;
            q = if k % 97 == 0 {
                Vec3::new(1.2 - t * 0.1, -0.4 + (t * 3.0).sin(), 0.0)
            } else if k % 50 == 0 {
                q
            } else {
                q + Vec3::new(0.004 + 0.01 * t.cos(), 0.012 * (5.0 * t).sin(), 0.0)
            };
            let (one, side) = p.lateral(0, q);
            let (o, s) = run.nearest(q);
            assert_eq!((o.norm(), s), (one.norm(), side), "query {k} at {q:?}");
        }
    }

    /// A tall, sharply curved primitive, the hard case for a coarse polyline.
    struct Bump;
    impl PrimitiveSource for Bump {
        fn name(&self) -> &str {
            "bump"
        }
        fn precision(&self) -> f64 {
            0.1
        }
        fn len(&self) -> usize {
            1
        }
        fn primitive_name(&self, _: usize) -> &str {
            "loop"
        }
        fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
            for (o, &s) in out.iter_mut().zip(s) {
                let a = std::f64::consts::PI * s;
                *o = Vec3::new(
                    0.5 - 0.5 * a.cos() + 0.3 * (2.0 * a).sin(),
                    0.8 * a.sin(),
                    0.0,
                );
            }
        }
    }

    #[test]
    fn the_middle_of_every_interval_is_an_entry_of_the_inverse_table() {
        // What `measure_deviation` relies on to skip building the inverse table.
        const { assert!((INVERSE - 1).is_multiple_of(2 * (DENSE - 1))) };
        let p = PreparedSet::new(&Bump).unwrap();
        for j in 0..DENSE - 1 {
            let u = (j as f64 + 0.5) / (DENSE - 1) as f64;
            assert_eq!(
                invert(&p.arc[0], u).to_bits(),
                p.param_at_arc(0, u).to_bits()
            );
        }
    }

    #[test]
    fn the_inverse_table_sweep_agrees_with_binary_search() {
        // A non-uniform, non-decreasing arc with flat runs.
        let arc: Vec<f64> = (0..DENSE)
            .map(|k| {
                let t = k as f64 / (DENSE - 1) as f64;
                (t * t * (3.0 - 2.0 * t)).min(if k > 100 && k < 120 { 0.3 } else { 1.0 })
            })
            .scan(0.0f64, |m, v| {
                *m = m.max(v);
                Some(*m)
            })
            .collect();
        let table = inverse_table(&arc);
        for (k, &v) in table.iter().enumerate() {
            // INVERSE - 1 is a power of two, so this product is the exact quotient.
            let u = k as f64 * (1.0 / (INVERSE - 1) as f64);
            assert_eq!(v.to_bits(), invert(&arc, u).to_bits(), "u = {u}");
        }
    }
}
