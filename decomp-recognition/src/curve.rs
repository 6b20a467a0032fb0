//! Curves as recognition reads them: points of one width, stored row by row, so that a pen's
//! 2D or 3D stroke and a 7-joint arm's path are compared by the same code.

use decomp_core::{Decomposition, Trajectory, Vec3};
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A curve: `len()` points of `width()` coordinates each.
///
/// Plane and space curves have width 3 (a plane curve has z = 0), so a 2D demonstration and a
/// 3D one compare; a curve in R^D, D >= 4 (a joint-space demonstration), has width D. Distances
/// between points are Euclidean in that width. Serialised as a list of points, each a list of
/// its coordinates (`[[x, y, z], ...]`).
///
/// ```
/// use decomp_core::{Decomposition, Trajectory, Vec3};
/// use decomp_recognition::Curve;
/// let plane = Curve::of_trajectory(&Trajectory::from_xy(&[[0.0, 0.0], [1.0, 2.0]])?);
/// assert_eq!((plane.len(), plane.width()), (2, 3));
/// assert_eq!(plane.point(1), &[1.0, 2.0, 0.0]);
/// let arm = Trajectory::from_rows(&[vec![0.0; 7], vec![1.0; 7]])?;
/// assert_eq!(Curve::of_trajectory(&arm).width(), 7);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    width: usize,
    coords: Vec<f64>,
}

impl Default for Curve {
    fn default() -> Self {
        Curve::new(3)
    }
}

impl Curve {
    /// An empty curve of points of `width` coordinates (at least 1).
    pub fn new(width: usize) -> Curve {
        Curve {
            width: width.max(1),
            coords: Vec::new(),
        }
    }

    /// The curve through `points` (width 3).
    pub fn from_points(points: &[Vec3]) -> Curve {
        let mut c = Curve::new(3);
        c.coords.reserve(3 * points.len());
        for p in points {
            c.coords.extend_from_slice(p.as_slice());
        }
        c
    }

    /// The curve through a trajectory's samples: width 3 for a 2D or 3D trajectory (z = 0 for
    /// 2D), D for one of D >= 4 dimensions.
    pub fn of_trajectory(t: &Trajectory) -> Curve {
        if !t.is_wide() {
            return Curve::from_points(t.points());
        }
        let mut c = Curve::new(t.dim());
        c.coords.reserve(t.dim() * t.len());
        for k in 0..t.len() {
            c.coords.extend_from_slice(t.sample(k));
        }
        c
    }

    /// The curve through a decomposition's reproduction, of the width
    /// [`Curve::of_trajectory`] gives its trajectory.
    pub fn of_reproduction(r: &Decomposition) -> Curve {
        if r.dim <= 3 {
            return Curve::from_points(&r.reproduction);
        }
        let mut c = Curve::new(r.dim);
        for k in 0..r.reproduction.len() {
            c.push(r.reproduced(k));
        }
        c
    }

    /// Coordinates per point.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Points on the curve.
    pub fn len(&self) -> usize {
        self.coords.len() / self.width
    }

    /// True when the curve has no point.
    pub fn is_empty(&self) -> bool {
        self.coords.is_empty()
    }

    /// Point `k`'s coordinates.
    ///
    /// # Panics
    /// If `k >= self.len()`.
    pub fn point(&self, k: usize) -> &[f64] {
        &self.coords[k * self.width..(k + 1) * self.width]
    }

    /// The points in order.
    pub fn points(&self) -> std::slice::ChunksExact<'_, f64> {
        self.coords.chunks_exact(self.width)
    }

    /// Appends a point: its first `width()` coordinates, zeros for any it lacks.
    pub fn push(&mut self, p: &[f64]) {
        let w = self.width;
        self.coords
            .extend(p.iter().copied().chain(std::iter::repeat(0.0)).take(w));
    }

    /// Appends every point of `other` (of the same width).
    pub fn extend(&mut self, other: &Curve) {
        for p in other.points() {
            self.push(p);
        }
    }

    /// The length of the polyline through the points.
    pub fn arc_length(&self) -> f64 {
        (1..self.len())
            .map(|k| squared_distance(self.point(k), self.point(k - 1)).sqrt())
            .sum()
    }

    /// Each point p mapped to (p - centre) x scale.
    pub fn normalised(&self, centre: &[f64], scale: f64) -> Curve {
        let mut out = Curve::new(self.width);
        out.coords.reserve(self.coords.len());
        for p in self.points() {
            out.coords
                .extend(p.iter().zip(centre).map(|(x, c)| (x - c) * scale));
        }
        out
    }

    /// The sum over points of the squared distance to the same point of `other`: the Euclidean
    /// distance squared between curves of one length (infinite between curves of different
    /// widths, which no classifier compares).
    pub fn squared_distance(&self, other: &Curve) -> f64 {
        if self.width != other.width {
            return f64::INFINITY;
        }
        self.points()
            .zip(other.points())
            .map(|(p, q)| squared_distance(p, q))
            .sum()
    }
}

/// |p - q|^2 for two points of one width.
#[inline]
pub(crate) fn squared_distance(p: &[f64], q: &[f64]) -> f64 {
    // Width 3, every plane and space curve, unrolled: the same sums in the same order.
    if let (Ok(a), Ok(b)) = (<&[f64; 3]>::try_from(p), <&[f64; 3]>::try_from(q)) {
        let (x, y, z) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        return x * x + y * y + z * z;
    }
    p.iter().zip(q).map(|(a, b)| (a - b) * (a - b)).sum()
}

impl Serialize for Curve {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.points())
    }
}

impl<'de> Deserialize<'de> for Curve {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Curve, D::Error> {
        let rows = Vec::<Vec<f64>>::deserialize(deserializer)?;
        let width = rows.first().map_or(3, Vec::len);
        if width == 0 {
            return Err(D::Error::custom("a point with no coordinate"));
        }
        if let Some(k) = rows.iter().position(|r| r.len() != width) {
            return Err(D::Error::custom(format!(
                "point {k} has {} coordinates, point 0 has {width}",
                rows[k].len()
            )));
        }
        Ok(Curve {
            width,
            coords: rows.concat(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serialises_as_points_and_refuses_ragged_ones() {
        let c = Curve::from_points(&[Vec3::new(1.0, 2.0, 0.0), Vec3::new(3.0, 4.0, 5.0)]);
        let text = serde_json::to_string(&c).unwrap();
        assert_eq!(text, "[[1.0,2.0,0.0],[3.0,4.0,5.0]]");
        assert_eq!(serde_json::from_str::<Curve>(&text).unwrap(), c);
        let e = serde_json::from_str::<Curve>("[[1,2,3],[1,2]]").unwrap_err();
        assert!(e.to_string().contains("point 1 has 2 coordinates"), "{e}");
    }
}
