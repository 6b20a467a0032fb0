//! The chord frame: the similarity transform that places a primitive on a segment.

use crate::{Mat3, Vec3};

/// A similarity transform from a primitive's chord frame to the demonstration's space:
///
/// x = origin + scale * R * M * c,
///
/// where R is a rotation (2D: about z; 3D: chord direction plus a roll about it), M = diag(1, -1, 1)
/// when `mirrored` (reflection about the chord) and the identity otherwise. A frame built by
/// [`ChordFrame::between`] maps c(0) = 0 to `a` and c(1) = e_x to `b`, so `scale = |b - a|` is the
/// chord length in input units.
///
/// ```
/// use decomp_core::{ChordFrame, Vec3};
/// let f = ChordFrame::between(2, Vec3::new(1.0, 1.0, 0.0), Vec3::new(1.0, 3.0, 0.0)).unwrap();
/// assert!((f.to_world(Vec3::x()) - Vec3::new(1.0, 3.0, 0.0)).norm() < 1e-12);
/// assert!((f.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// assert!((f.to_chord(Vec3::new(1.0, 2.0, 0.0)) - Vec3::new(0.5, 0.0, 0.0)).norm() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChordFrame {
    /// Where c(0) lands: the segment's first sample.
    pub origin: Vec3,
    /// Chord length |b - a| in input units.
    pub scale: f64,
    /// Rotation from chord-frame axes to input axes (columns: images of e_x, e_y, e_z).
    pub rotation: Mat3,
    /// Whether the primitive is reflected about its chord before rotating.
    pub mirrored: bool,
}

impl ChordFrame {
    /// The frame whose chord runs from `a` to `b`, without roll or mirror; `None` when `a == b`.
    ///
    /// In 2D the rotation turns e_x onto the chord direction about z. In 3D e_x goes onto the chord
    /// direction and e_y onto a fixed perpendicular; [`ChordFrame::rolled`] turns it about the chord.
    pub fn between(dim: usize, a: Vec3, b: Vec3) -> Option<Self> {
        let d = b - a;
        let scale = d.norm();
        if !(scale > 0.0 && scale.is_finite()) {
            return None;
        }
        let e1 = d / scale;
        let rotation = if dim == 2 {
            Mat3::new(e1.x, -e1.y, 0.0, e1.y, e1.x, 0.0, 0.0, 0.0, 1.0)
        } else {
            // The coordinate axis least aligned with e1 gives a well-conditioned perpendicular.
            let k = e1.iamin();
            let mut axis = Vec3::zeros();
            axis[k] = 1.0;
            let e2 = (axis - e1 * e1.dot(&axis)).normalize();
            let e3 = e1.cross(&e2);
            Mat3::from_columns(&[e1, e2, e3])
        };
        Some(ChordFrame {
            origin: a,
            scale,
            rotation,
            mirrored: false,
        })
    }

    /// The chord frame of a curve given by points: from its first point to its last, `None` when
    /// they coincide. In 3D the roll turns e_y towards the point farthest from the chord line, so
    /// that the curve's chord-frame shape does not depend on how the curve was turned (a straight
    /// curve keeps [`ChordFrame::between`]'s roll).
    ///
    /// ```
    /// use decomp_core::{ChordFrame, Vec3};
    /// let pts = [Vec3::zeros(), Vec3::new(1.0, 0.0, 2.0), Vec3::new(2.0, 0.0, 0.0)];
    /// let f = ChordFrame::of_curve(3, &pts).unwrap();
    /// assert!((f.to_chord(pts[1]) - Vec3::new(0.5, 1.0, 0.0)).norm() < 1e-12);
    /// ```
    pub fn of_curve(dim: usize, points: &[Vec3]) -> Option<Self> {
        let (a, b) = (*points.first()?, *points.last()?);
        let frame = Self::between(dim, a, b)?;
        if dim == 2 {
            return Some(frame);
        }
        let e1 = frame.rotation.column(0).into_owned();
        let far = points
            .iter()
            .map(|p| {
                let d = p - a;
                d - e1 * e1.dot(&d)
            })
            .max_by(|u, v| u.norm_squared().total_cmp(&v.norm_squared()))?;
        if far.norm() <= 1e-9 * frame.scale {
            return Some(frame);
        }
        let (e2, e3) = (frame.rotation.column(1), frame.rotation.column(2));
        Some(frame.rolled(far.dot(&e3).atan2(far.dot(&e2))))
    }

    /// This frame turned by `angle` radians about its chord (3D roll; right-handed about e_x).
    pub fn rolled(mut self, angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        let roll = Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c);
        self.rotation *= roll;
        self
    }

    /// This frame with the primitive reflected about its chord.
    pub fn mirror(mut self, mirrored: bool) -> Self {
        self.mirrored = mirrored;
        self
    }

    /// Maps a chord-frame point to input space.
    #[inline]
    pub fn to_world(&self, c: Vec3) -> Vec3 {
        let m = if self.mirrored {
            Vec3::new(c.x, -c.y, c.z)
        } else {
            c
        };
        self.origin + self.rotation * m * self.scale
    }

    /// Maps an input-space point to the chord frame (the inverse of [`ChordFrame::to_world`]).
    #[inline]
    pub fn to_chord(&self, p: Vec3) -> Vec3 {
        // R^T d, written out: the products summed in the order a matrix product sums them.
        let d = p - self.origin;
        let r = &self.rotation;
        let c = Vec3::new(
            r[(0, 0)] * d.x + r[(1, 0)] * d.y + r[(2, 0)] * d.z,
            r[(0, 1)] * d.x + r[(1, 1)] * d.y + r[(2, 1)] * d.z,
            r[(0, 2)] * d.x + r[(1, 2)] * d.y + r[(2, 2)] * d.z,
        ) / self.scale;
        if self.mirrored {
            Vec3::new(c.x, -c.y, c.z)
        } else {
            c
        }
    }

    /// Heading of the chord in the xy plane, atan2(d_y, d_x), in radians.
    pub fn angle(&self) -> f64 {
        let e1 = self.rotation.column(0);
        e1.y.atan2(e1.x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_3d_with_roll_and_mirror() {
        let a = Vec3::new(1.0, -2.0, 0.5);
        let b = Vec3::new(-0.3, 4.0, 2.0);
        let f = ChordFrame::between(3, a, b)
            .unwrap()
            .rolled(0.7)
            .mirror(true);
        assert!((f.to_world(Vec3::zeros()) - a).norm() < 1e-12);
        assert!((f.to_world(Vec3::x()) - b).norm() < 1e-12);
        let p = Vec3::new(0.2, 0.3, -0.4);
        assert!((f.to_chord(f.to_world(p)) - p).norm() < 1e-12);
        let r = f.rotation;
        assert!((r.transpose() * r - Mat3::identity()).norm() < 1e-12);
        assert!((r.determinant() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn to_chord_is_the_transposed_product_bit_for_bit() {
        let mut x = 0.123_f64;
        let mut next = || {
            // A plain linear congruential walk over [-5, 5), with exact zeros now and then.
            x = (x * 9301.0 + 49297.0) % 233280.0;
            if x < 20000.0 { 0.0 } else { x / 23328.0 - 5.0 }
        };
        for k in 0..20000 {
            let dim = 2 + k % 2;
            let z = |v: f64| if dim == 2 { 0.0 } else { v };
            let a = Vec3::new(next(), next(), z(next()));
            let b = Vec3::new(next(), next(), z(next()));
            let Some(f) = ChordFrame::between(dim, a, b) else {
                continue;
            };
            let f = if dim == 3 { f.rolled(next()) } else { f };
            let p = Vec3::new(next(), next(), z(next()));
            let product = f.rotation.transpose() * (p - f.origin) / f.scale;
            let c = f.to_chord(p);
            for i in 0..3 {
                assert_eq!(
                    c[i].to_bits(),
                    product[i].to_bits(),
                    "{k}: {c:?} vs {product:?}"
                );
            }
        }
    }

    #[test]
    fn zero_chord_has_no_frame() {
        assert!(ChordFrame::between(2, Vec3::zeros(), Vec3::zeros()).is_none());
    }
}
