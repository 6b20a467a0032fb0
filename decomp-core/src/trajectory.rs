//! Demonstrated trajectories: ordered samples in 2 to 64 dimensions (pen positions, joint
//! angles), with optional time stamps and orientations.

use crate::{Error, Orientations, Result, Vec3};

/// Axis-aligned bounding box of a set of points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundingBox {
    /// Component-wise minimum.
    pub min: Vec3,
    /// Component-wise maximum.
    pub max: Vec3,
}

impl BoundingBox {
    /// The box of `points`; `None` when `points` is empty.
    pub fn of(points: &[Vec3]) -> Option<Self> {
        let first = *points.first()?;
        let mut b = BoundingBox {
            min: first,
            max: first,
        };
        for p in &points[1..] {
            b.min = b.min.inf(p);
            b.max = b.max.sup(p);
        }
        Some(b)
    }

    /// Side lengths of the box along the first `dim` axes (at most three: the box is of
    /// [`Trajectory::points`]; [`Trajectory::sides`] are a trajectory's in D dimensions).
    pub fn sides(&self, dim: usize) -> impl Iterator<Item = f64> + '_ {
        (0..dim.min(3)).map(|k| self.max[k] - self.min[k])
    }

    /// The shortest side among the first `dim` axes.
    pub fn shortest_side(&self, dim: usize) -> f64 {
        self.sides(dim).fold(f64::INFINITY, f64::min)
    }

    /// The longest side among the first `dim` axes.
    pub fn longest_side(&self, dim: usize) -> f64 {
        self.sides(dim).fold(0.0, f64::max)
    }

    /// Length of the diagonal.
    pub fn diagonal(&self) -> f64 {
        (self.max - self.min).norm()
    }
}

/// A demonstrated trajectory: `n >= 2` samples p_0 .. p_{n-1} of dimension D, 2 <= D <=
/// [`MAX_DIM`], in recording order, optionally with strictly increasing time stamps
/// t_0 < .. < t_{n-1}.
///
/// Points of 2 and 3 coordinates are stored as [`Vec3`]; a 2D trajectory has z = 0 in every
/// sample. A joint-space demonstration (D >= 4) keeps its samples' D coordinates
/// ([`Trajectory::sample`]), and [`Trajectory::points`] holds their first three. Without time stamps
/// the samples are taken as uniform in time (t_k = k). Repeated identical consecutive samples are
/// legal: real recordings have them.
///
/// ```
/// use decomp_core::Trajectory;
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.5], [2.0, 0.0]])?;
/// assert_eq!((t.len(), t.dim()), (3, 2));
/// assert_eq!(t.time(2), 2.0);
/// # Ok::<(), decomp_core::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    dim: usize,
    points: Vec<Vec3>,
    /// For D >= 4, every sample's D coordinates, row after row.
    wide: Option<Vec<f64>>,
    times: Option<Vec<f64>>,
    orientations: Option<Orientations>,
}

/// Largest coordinate magnitude accepted: squares of larger values approach f64's range.
pub const MAX_COORDINATE: f64 = 1e150;

/// Most coordinates a sample may have: a joint-space demonstration of up to 64 joints.
pub const MAX_DIM: usize = 64;

/// The name of coordinate `c` of a sample of dimension `dim`, as errors write it: `x`, `y`, `z`
/// in 2D and 3D, `coordinate c + 1` beyond.
pub(crate) fn coordinate_name(dim: usize, c: usize) -> &'static str {
    const LOW: [&str; 3] = ["x", "y", "z"];
    const WIDE: [&str; MAX_DIM] = [
        "coordinate 1",
        "coordinate 2",
        "coordinate 3",
        "coordinate 4",
        "coordinate 5",
        "coordinate 6",
        "coordinate 7",
        "coordinate 8",
        "coordinate 9",
        "coordinate 10",
        "coordinate 11",
        "coordinate 12",
        "coordinate 13",
        "coordinate 14",
        "coordinate 15",
        "coordinate 16",
        "coordinate 17",
        "coordinate 18",
        "coordinate 19",
        "coordinate 20",
        "coordinate 21",
        "coordinate 22",
        "coordinate 23",
        "coordinate 24",
        "coordinate 25",
        "coordinate 26",
        "coordinate 27",
        "coordinate 28",
        "coordinate 29",
        "coordinate 30",
        "coordinate 31",
        "coordinate 32",
        "coordinate 33",
        "coordinate 34",
        "coordinate 35",
        "coordinate 36",
        "coordinate 37",
        "coordinate 38",
        "coordinate 39",
        "coordinate 40",
        "coordinate 41",
        "coordinate 42",
        "coordinate 43",
        "coordinate 44",
        "coordinate 45",
        "coordinate 46",
        "coordinate 47",
        "coordinate 48",
        "coordinate 49",
        "coordinate 50",
        "coordinate 51",
        "coordinate 52",
        "coordinate 53",
        "coordinate 54",
        "coordinate 55",
        "coordinate 56",
        "coordinate 57",
        "coordinate 58",
        "coordinate 59",
        "coordinate 60",
        "coordinate 61",
        "coordinate 62",
        "coordinate 63",
        "coordinate 64",
    ];
    if dim <= 3 {
        LOW.get(c).copied().unwrap_or("z")
    } else {
        WIDE.get(c).copied().unwrap_or("coordinate")
    }
}

impl Trajectory {
    /// A trajectory of dimension `dim` (2 or 3) from points; a 2D trajectory must have z = 0 and
    /// every coordinate must be finite and at most [`MAX_COORDINATE`] in magnitude.
    pub fn new(dim: usize, points: Vec<Vec3>) -> Result<Self> {
        if dim != 2 && dim != 3 {
            return Err(Error::Dimension(dim));
        }
        if points.len() < 2 {
            return Err(Error::TooFewSamples(points.len()));
        }
        for (index, p) in points.iter().enumerate() {
            for k in 0..3 {
                let what = coordinate_name(3, k);
                if !p[k].is_finite() {
                    return Err(Error::NonFinite { index, what });
                }
                if p[k].abs() > MAX_COORDINATE {
                    return Err(Error::OutOfRange {
                        index,
                        what,
                        value: p[k],
                    });
                }
            }
            if dim == 2 && p.z != 0.0 {
                return Err(Error::InvalidOption {
                    name: "points",
                    message: format!("sample {index} of a 2D trajectory has z = {}", p.z),
                });
            }
        }
        Ok(Trajectory {
            dim,
            points,
            wide: None,
            times: None,
            orientations: None,
        })
    }

    /// A trajectory of dimension `dim` (2 <= dim <= [`MAX_DIM`]) from its samples' coordinates,
    /// row after row (`coords.len()` a multiple of `dim`); every coordinate finite and at most
    /// [`MAX_COORDINATE`] in magnitude.
    ///
    /// ```
    /// use decomp_core::Trajectory;
    /// // Three samples of a 7-joint arm.
    /// let joints = [0.0; 7].iter().chain(&[0.1; 7]).chain(&[0.2; 7]).copied().collect();
    /// let t = Trajectory::from_flat(7, joints)?;
    /// assert_eq!((t.len(), t.dim()), (3, 7));
    /// assert_eq!(t.sample(2), &[0.2; 7]);
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn from_flat(dim: usize, coords: Vec<f64>) -> Result<Self> {
        if !(2..=MAX_DIM).contains(&dim) {
            return Err(Error::Dimension(dim));
        }
        if !coords.len().is_multiple_of(dim) {
            return Err(Error::RaggedSample {
                index: coords.len() / dim,
                expected: dim,
                found: coords.len() % dim,
            });
        }
        let n = coords.len() / dim;
        if dim <= 3 {
            let points = coords
                .chunks_exact(dim)
                .map(|r| Vec3::new(r[0], r[1], if dim == 3 { r[2] } else { 0.0 }))
                .collect();
            return Self::new(dim, points);
        }
        if n < 2 {
            return Err(Error::TooFewSamples(n));
        }
        for (index, row) in coords.chunks_exact(dim).enumerate() {
            for (c, &v) in row.iter().enumerate() {
                let what = coordinate_name(dim, c);
                if !v.is_finite() {
                    return Err(Error::NonFinite { index, what });
                }
                if v.abs() > MAX_COORDINATE {
                    return Err(Error::OutOfRange {
                        index,
                        what,
                        value: v,
                    });
                }
            }
        }
        Ok(Trajectory {
            dim,
            points: coords
                .chunks_exact(dim)
                .map(|r| Vec3::new(r[0], r[1], r[2]))
                .collect(),
            wide: Some(coords),
            times: None,
            orientations: None,
        })
    }

    /// A 2D trajectory from `[x, y]` pairs.
    pub fn from_xy(points: &[[f64; 2]]) -> Result<Self> {
        Self::new(
            2,
            points.iter().map(|p| Vec3::new(p[0], p[1], 0.0)).collect(),
        )
    }

    /// A 3D trajectory from `[x, y, z]` triples.
    pub fn from_xyz(points: &[[f64; 3]]) -> Result<Self> {
        Self::new(
            3,
            points.iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect(),
        )
    }

    /// A trajectory from rows of D coordinates each (2 <= D <= [`MAX_DIM`]); all rows must have
    /// the same length.
    pub fn from_rows<R: AsRef<[f64]>>(rows: &[R]) -> Result<Self> {
        let dim = rows.first().map_or(2, |r| r.as_ref().len());
        if !(2..=MAX_DIM).contains(&dim) {
            return Err(Error::Dimension(dim));
        }
        let mut coords = Vec::with_capacity(rows.len() * dim);
        for (index, row) in rows.iter().enumerate() {
            let r = row.as_ref();
            if r.len() != dim {
                return Err(Error::RaggedSample {
                    index,
                    expected: dim,
                    found: r.len(),
                });
            }
            coords.extend_from_slice(r);
        }
        Self::from_flat(dim, coords)
    }

    /// Attaches time stamps, which must be finite and strictly increasing, one per sample.
    pub fn with_times(mut self, times: Vec<f64>) -> Result<Self> {
        if times.len() != self.points.len() {
            return Err(Error::TimeCount {
                times: times.len(),
                samples: self.points.len(),
            });
        }
        for (index, &t) in times.iter().enumerate() {
            if !t.is_finite() {
                return Err(Error::NonFinite { index, what: "t" });
            }
            if index > 0 && t <= times[index - 1] {
                return Err(Error::TimeNotIncreasing {
                    index,
                    previous: times[index - 1],
                    value: t,
                });
            }
        }
        self.times = Some(times);
        Ok(self)
    }

    /// Attaches an orientation per sample (a pose demonstration: the samples are the end
    /// effector's positions). A segment then also reproduces the orientation, and the stop
    /// test asks its angular error to stay within [`Options::angle_tolerance`](crate::Options).
    pub fn with_orientations(mut self, orientations: Orientations) -> Result<Self> {
        if orientations.len() != self.points.len() {
            return Err(Error::InvalidOption {
                name: "orientations",
                message: format!(
                    "{} orientations for {} samples",
                    orientations.len(),
                    self.points.len()
                ),
            });
        }
        self.orientations = Some(orientations);
        Ok(self)
    }

    /// The orientations, for a pose demonstration.
    pub fn orientations(&self) -> Option<&Orientations> {
        self.orientations.as_ref()
    }

    /// Number of samples `n` (at least 2).
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Dimension D, 2 <= D <= [`MAX_DIM`].
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// All samples; of a trajectory of D >= 4 dimensions, their first three coordinates (the
    /// samples are [`Trajectory::sample`]).
    pub fn points(&self) -> &[Vec3] {
        &self.points
    }

    /// Sample `k`'s D coordinates.
    ///
    /// # Panics
    /// If `k >= self.len()`.
    pub fn sample(&self, k: usize) -> &[f64] {
        match &self.wide {
            Some(w) => &w[k * self.dim..(k + 1) * self.dim],
            None => &self.points[k].as_slice()[..self.dim],
        }
    }

    /// Whether the samples have more than three coordinates (a joint-space demonstration).
    pub fn is_wide(&self) -> bool {
        self.wide.is_some()
    }

    /// The Euclidean distance |p_j - p_k| in D dimensions.
    pub fn distance(&self, j: usize, k: usize) -> f64 {
        match &self.wide {
            Some(_) => squared_distance(self.sample(j), self.sample(k)).sqrt(),
            None => (self.points[j] - self.points[k]).norm(),
        }
    }

    /// Samples `range` (at least two of them) as a trajectory, with their times and
    /// orientations: a part of a demonstration, such as its beginning.
    ///
    /// ```
    /// use decomp_core::Trajectory;
    /// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 1.0], [3.0, 1.0]])?;
    /// assert_eq!(t.part(1..3)?.points(), &t.points()[1..3]);
    /// assert!(t.part(2..3).is_err());
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn part(&self, range: std::ops::Range<usize>) -> Result<Trajectory> {
        let end = range.end.min(self.len());
        let start = range.start.min(end);
        if end - start < 2 {
            return Err(Error::TooFewSamples(end - start));
        }
        let idx: Vec<usize> = (start..end).collect();
        Ok(self.pick(&idx))
    }

    /// The samples `idx` (in that order) as a trajectory, with their times and orientations.
    /// The indices must be valid and give at least two samples with increasing times.
    pub(crate) fn pick(&self, idx: &[usize]) -> Trajectory {
        Trajectory {
            dim: self.dim,
            points: idx.iter().map(|&k| self.points[k]).collect(),
            wide: self
                .wide
                .as_ref()
                .map(|_| idx.iter().flat_map(|&k| self.sample(k)).copied().collect()),
            times: self
                .times
                .as_ref()
                .map(|t| idx.iter().map(|&k| t[k]).collect()),
            orientations: self.orientations.as_ref().map(|o| o.pick(idx)),
        }
    }

    /// The side lengths of the samples' axis-aligned bounding box, one per coordinate (D of
    /// them).
    pub fn sides(&self) -> Vec<f64> {
        (0..self.dim)
            .map(|c| {
                let (lo, hi) =
                    (0..self.len()).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), k| {
                        let v = self.sample(k)[c];
                        (lo.min(v), hi.max(v))
                    });
                hi - lo
            })
            .collect()
    }

    /// The length of the diagonal of the samples' bounding box in D dimensions (for D <= 3,
    /// [`BoundingBox::diagonal`] of [`Trajectory::bounding_box`]).
    pub fn extent(&self) -> f64 {
        if self.wide.is_none() {
            return self.bounding_box().diagonal();
        }
        self.sides().iter().map(|s| s * s).sum::<f64>().sqrt()
    }

    /// Sample `k`.
    ///
    /// # Panics
    /// If `k >= self.len()`.
    pub fn point(&self, k: usize) -> Vec3 {
        self.points[k]
    }

    /// The time stamps, if the input had them.
    pub fn times(&self) -> Option<&[f64]> {
        self.times.as_deref()
    }

    /// Time of sample `k`: its stamp, or `k` for uniformly sampled input. Strictly increasing
    /// in `k` (a trajectory's invariant).
    ///
    /// # Panics
    /// If the trajectory has time stamps and `k >= self.len()`.
    pub fn time(&self, k: usize) -> f64 {
        self.times.as_ref().map_or(k as f64, |t| t[k])
    }

    /// Bounding box of the samples.
    pub fn bounding_box(&self) -> BoundingBox {
        // A trajectory has at least two samples, so the box exists.
        BoundingBox::of(&self.points).unwrap_or(BoundingBox {
            min: Vec3::zeros(),
            max: Vec3::zeros(),
        })
    }

    /// Cumulative arc length S_k = sum_{j<k} |p_{j+1} - p_j|, with S_0 = 0.
    pub fn cumulative_arc_length(&self) -> Vec<f64> {
        let mut s = Vec::with_capacity(self.points.len());
        let mut acc = 0.0;
        s.push(0.0);
        if self.wide.is_some() {
            for k in 1..self.len() {
                acc += self.distance(k - 1, k);
                s.push(acc);
            }
            return s;
        }
        for w in self.points.windows(2) {
            acc += (w[1] - w[0]).norm();
            s.push(acc);
        }
        s
    }

    /// Every `step`-th sample (the first and the last always), with their time stamps; the
    /// indices kept are `k * step` and n - 1.
    pub fn decimate(&self, step: usize) -> Trajectory {
        let step = step.max(1);
        let n = self.points.len();
        let mut idx: Vec<usize> = (0..n).step_by(step).collect();
        if idx.last() != Some(&(n - 1)) {
            idx.push(n - 1);
        }
        self.pick(&idx)
    }

    /// Sample `k` as a vector of `dim` coordinates.
    ///
    /// # Panics
    /// If `k >= self.len()`.
    pub fn coords(&self, k: usize) -> Vec<f64> {
        self.sample(k).to_vec()
    }
}

/// |a - b|^2 for two points of one dimension.
pub(crate) fn squared_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| (a - b) * (a - b)).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_invalid_input() {
        assert_eq!(
            Trajectory::from_xy(&[[0.0, 0.0]]),
            Err(Error::TooFewSamples(1))
        );
        assert_eq!(
            Trajectory::from_xy(&[[0.0, f64::NAN], [1.0, 0.0]]),
            Err(Error::NonFinite {
                index: 0,
                what: "y"
            })
        );
        assert_eq!(
            Trajectory::from_rows(&[vec![0.0; 65], vec![0.0; 65]]),
            Err(Error::Dimension(65))
        );
        assert!(matches!(
            Trajectory::from_rows(&[vec![0.0; 7], vec![0.0; 6]]),
            Err(Error::RaggedSample {
                index: 1,
                expected: 7,
                found: 6
            })
        ));
        let mut nan = vec![vec![0.0; 7]; 3];
        nan[2][4] = f64::NAN;
        assert_eq!(
            Trajectory::from_rows(&nan),
            Err(Error::NonFinite {
                index: 2,
                what: "coordinate 5"
            })
        );
        assert!(matches!(
            Trajectory::from_rows(&[vec![0.0; 2], vec![0.0; 3]]),
            Err(Error::RaggedSample { index: 1, .. })
        ));
        let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).unwrap();
        assert!(matches!(
            t.clone().with_times(vec![0.0, 1.0, 1.0]),
            Err(Error::TimeNotIncreasing { index: 2, .. })
        ));
        assert!(matches!(
            t.clone().with_times(vec![0.0, 1.0]),
            Err(Error::TimeCount { .. })
        ));
        assert!(t.with_times(vec![0.0, 0.5, 2.0]).is_ok());
    }

    #[test]
    fn arc_length_and_box() {
        let t = Trajectory::from_xy(&[[0.0, 0.0], [3.0, 4.0], [3.0, 4.0], [3.0, 5.0]]).unwrap();
        assert_eq!(t.cumulative_arc_length(), vec![0.0, 5.0, 5.0, 6.0]);
        let b = t.bounding_box();
        assert_eq!(b.shortest_side(2), 3.0);
        assert_eq!(b.longest_side(2), 5.0);
    }
}
