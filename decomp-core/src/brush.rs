//! The brush: the absolute width that a primitive set's precision gives on a demonstration.

use serde::{Deserialize, Serialize};

use crate::{Error, Result, Trajectory};

/// Floor of the reference length, as a fraction of the bounding box's longest side.
///
/// The paper's brush is `precision x shortest side of the drawing area` (Section II-B). Taking the
/// demonstration's bounding box as the drawing area, a nearly straight stroke has a shortest side
/// near zero and so a brush near zero, which would make every wiggle a feature. The reference
/// length is therefore at least this fraction of the longest side. See `docs/algorithm.md`.
pub const SHORT_SIDE_FLOOR: f64 = 0.1;

/// How the brush width w (input units) is obtained.
///
/// ```
/// use decomp_core::{Brush, Trajectory};
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [4.0, 2.0], [8.0, 0.0]])?;
/// // Shortest side 2, longest 8: reference max(2, 0.1 * 8) = 2.
/// assert_eq!(Brush::Auto.width(0.05, &t)?, 0.1);
/// assert_eq!(Brush::DrawingArea(10.0).width(0.05, &t)?, 0.5);
/// assert_eq!(Brush::Width(0.3).width(0.05, &t)?, 0.3);
/// # Ok::<(), decomp_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Brush {
    /// w = precision x max(shortest side, [`SHORT_SIDE_FLOOR`] x longest side) of the bounding box.
    #[default]
    Auto,
    /// w = precision x the given shortest side of the drawing area (input units).
    DrawingArea(f64),
    /// The given width w (input units).
    Width(f64),
}

impl Brush {
    /// The reference length ("drawing area") of `trajectory` under the automatic rule.
    pub fn reference_length(trajectory: &Trajectory) -> f64 {
        let b = trajectory.bounding_box();
        let d = trajectory.dim();
        b.shortest_side(d).max(SHORT_SIDE_FLOOR * b.longest_side(d))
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
            Brush::DrawingArea(side) => precision * positive("drawing-area", side)?,
            Brush::Width(w) => positive("brush", w)?,
        })
    }
}
