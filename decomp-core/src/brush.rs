//! The brush: the absolute width that a primitive set's precision gives on a demonstration.

use serde::{Deserialize, Serialize};

use crate::{Error, Mat3, Result, Trajectory, Vec3};

/// Floor of the reference length, as a fraction of the drawing area's longest side.
///
/// The paper's brush is `precision x shortest side of the drawing area` (Section II-B). Taking the
/// demonstration's extent as the drawing area, a nearly straight stroke has a shortest side near
/// zero and so a brush near zero, which would make every wiggle a feature. The reference length
/// is therefore at least this fraction of the longest side: the drawing area is taken to be at
/// most twice as long as it is wide. Chosen by measurement, see `docs/algorithm.md`.
pub const SHORT_SIDE_FLOOR: f64 = 0.5;

/// How the brush width w (input units) is obtained.
///
/// ```
/// use decomp_core::{Brush, Trajectory};
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [4.0, 2.0], [8.0, 0.0], [4.0, -2.0]])?;
/// // Principal axes x and y: sides 8 and 4, reference max(4, 0.5 * 8) = 4.
/// assert!((Brush::Auto.width(0.05, &t)? - 0.2).abs() < 1e-12);
/// assert_eq!(Brush::DrawingArea(10.0).width(0.05, &t)?, 0.5);
/// assert_eq!(Brush::Width(0.3).width(0.05, &t)?, 0.3);
/// # Ok::<(), decomp_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Brush {
    /// w = precision x max(shortest side, [`SHORT_SIDE_FLOOR`] x longest side) of the drawing
    /// area, the demonstration's box along its principal axes ([`Brush::drawing_area`]).
    #[default]
    Auto,
    /// As `Auto` with another floor: w = precision x max(shortest side, f x longest side).
    Floored(f64),
    /// w = precision x the given shortest side of the drawing area (input units).
    DrawingArea(f64),
    /// The given width w (input units).
    Width(f64),
}

impl Brush {
    /// The sides of the drawing area of `trajectory`, longest first: the extents of its samples
    /// along their two principal axes (the eigenvectors of their covariance with the largest
    /// eigenvalues; for 3D input the plane of the two largest). Unlike the axis-aligned bounding
    /// box, this does not change when the demonstration is rotated. In D >= 4 dimensions the
    /// same two principal axes of the D x D covariance.
    pub fn drawing_area(trajectory: &Trajectory) -> (f64, f64) {
        if trajectory.is_wide() {
            return wide_drawing_area(trajectory);
        }
        let pts = trajectory.points();
        let n = pts.len() as f64;
        let mean = pts.iter().sum::<Vec3>() / n;
        let mut cov = Mat3::zeros();
        for p in pts {
            let d = p - mean;
            cov += d * d.transpose();
        }
        let eig = nalgebra::SymmetricEigen::new(cov / n);
        let mut order = [0usize, 1, 2];
        order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
        let extent = |k: usize| {
            let axis = eig.eigenvectors.column(order[k]);
            let (lo, hi) = pts
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    let v = axis.dot(&(p - mean));
                    (lo.min(v), hi.max(v))
                });
            (hi - lo).max(0.0)
        };
        let (a, b) = (extent(0), extent(1));
        (a.max(b), a.min(b))
    }

    /// The reference length of `trajectory` under the automatic rule: the drawing area's shortest
    /// side, at least [`SHORT_SIDE_FLOOR`] times its longest.
    pub fn reference_length(trajectory: &Trajectory) -> f64 {
        let (long, short) = Self::drawing_area(trajectory);
        short.max(SHORT_SIDE_FLOOR * long)
    }

    /// The brush width w in input units for a set of the given precision.
    pub fn width(&self, precision: f64, trajectory: &Trajectory) -> Result<f64> {
        let positive = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(Error::InvalidOption {
                    name,
                    message: format!("must be finite and > 0, got {v}"),
                })
            }
        };
        positive("precision", precision)?;
        Ok(match *self {
            Brush::Auto => precision * Self::reference_length(trajectory),
            Brush::Floored(f) => {
                let f = if f.is_finite() && (0.0..=1.0).contains(&f) {
                    f
                } else {
                    return Err(Error::InvalidOption {
                        name: "area-floor",
                        message: format!("must lie in [0, 1], got {f}"),
                    });
                };
                let (long, short) = Self::drawing_area(trajectory);
                precision * short.max(f * long)
            }
            Brush::DrawingArea(side) => precision * positive("drawing-area", side)?,
            Brush::Width(w) => positive("brush", w)?,
        })
    }
}

/// [`Brush::drawing_area`] of a trajectory in D >= 4 dimensions.
fn wide_drawing_area(trajectory: &Trajectory) -> (f64, f64) {
    let (n, d) = (trajectory.len(), trajectory.dim());
    let mut mean = vec![0.0; d];
    for k in 0..n {
        mean.iter_mut()
            .zip(trajectory.sample(k))
            .for_each(|(m, v)| *m += v / n as f64);
    }
    let centred = |k: usize| trajectory.sample(k).iter().zip(&mean).map(|(v, m)| v - m);
    let mut cov = nalgebra::DMatrix::<f64>::zeros(d, d);
    for k in 0..n {
        let x = nalgebra::DVector::from_iterator(d, centred(k));
        cov += &x * x.transpose();
    }
    let eig = nalgebra::SymmetricEigen::new(cov / n as f64);
    let mut order: Vec<usize> = (0..d).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let extent = |axis: usize| {
        let axis = eig.eigenvectors.column(order[axis]);
        let (lo, hi) = (0..n).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), k| {
            let v: f64 = centred(k).zip(axis.iter()).map(|(x, a)| x * a).sum();
            (lo.min(v), hi.max(v))
        });
        (hi - lo).max(0.0)
    };
    let (a, b) = (extent(0), extent(1));
    (a.max(b), a.min(b))
}
