//! Demonstrated trajectories: ordered samples in 2D or 3D, with optional time stamps.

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

    /// Side lengths of the box along the first `dim` axes.
    pub fn sides(&self, dim: usize) -> impl Iterator<Item = f64> + '_ {
        (0..dim).map(|k| self.max[k] - self.min[k])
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

/// A demonstrated trajectory: `n >= 2` samples p_0 .. p_{n-1} of dimension 2 or 3, in recording
/// order, optionally with strictly increasing time stamps t_0 < .. < t_{n-1}.
///
/// Points are stored as [`Vec3`]; a 2D trajectory has z = 0 in every sample. Without time stamps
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
    times: Option<Vec<f64>>,
    orientations: Option<Orientations>,
}

/// Largest coordinate magnitude accepted: squares of larger values approach f64's range.
pub const MAX_COORDINATE: f64 = 1e150;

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
            for (k, what) in ["x", "y", "z"].into_iter().enumerate() {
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

    /// A trajectory from rows of 2 or 3 coordinates each; all rows must have the same length.
    pub fn from_rows<R: AsRef<[f64]>>(rows: &[R]) -> Result<Self> {
        let dim = rows.first().map_or(2, |r| r.as_ref().len());
        if dim != 2 && dim != 3 {
            return Err(Error::Dimension(dim));
        }
        let mut points = Vec::with_capacity(rows.len());
        for (index, row) in rows.iter().enumerate() {
            let r = row.as_ref();
            if r.len() != dim {
                return Err(Error::RaggedSample {
                    index,
                    expected: dim,
                    found: r.len(),
                });
            }
            points.push(Vec3::new(r[0], r[1], if dim == 3 { r[2] } else { 0.0 }));
        }
        Self::new(dim, points)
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

    /// Dimension, 2 or 3.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// All samples.
    pub fn points(&self) -> &[Vec3] {
        &self.points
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
        Trajectory {
            dim: self.dim,
            points: idx.iter().map(|&k| self.points[k]).collect(),
            times: self
                .times
                .as_ref()
                .map(|t| idx.iter().map(|&k| t[k]).collect()),
            orientations: self.orientations.as_ref().map(|o| o.pick(&idx)),
        }
    }

    /// Sample `k` as a vector of `dim` coordinates.
    ///
    /// # Panics
    /// If `k >= self.len()`.
    pub fn coords(&self, k: usize) -> Vec<f64> {
        self.points[k].as_slice()[..self.dim].to_vec()
    }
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
            Trajectory::from_rows(&[vec![0.0; 4], vec![0.0; 4]]),
            Err(Error::Dimension(4))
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
