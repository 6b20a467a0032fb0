//! Orientations: the second channel of a pose demonstration (an end effector's position and
//! its orientation per sample). A segment reproduces its orientation as the geodesic between
//! its end orientations, with the segment's own timing; the stop test also asks that the
//! angular error stay within a tolerance (issue 26; docs/algorithm.md Section 17).

use nalgebra::{Quaternion, UnitQuaternion};

use crate::{Error, Result};

/// One unit quaternion per sample, written `[x, y, z, w]` (the vector part first, as ROS
/// and most loggers write it). Validated as it is made: every quaternion finite and of
/// non-zero length, normalised, and its sign chosen so that neighbouring samples are within
/// 90 degrees of each other on the quaternion sphere (q and -q are one orientation, and loggers
/// mix them: a sign flip never changes a reading).
///
/// ```
/// use decomp_core::Orientations;
/// let half_turn_z = [0.0, 0.0, 1.0, 0.0];
/// let o = Orientations::new(&[[0.0, 0.0, 0.0, 2.0], [0.0, 0.0, -0.7071, -0.7071], half_turn_z])?;
/// assert_eq!(o.get(0), [0.0, 0.0, 0.0, 1.0]); // normalised
/// assert!(o.get(1)[3] > 0.0); // the sign flipped back
/// assert!((o.angle(0, 2) - std::f64::consts::PI).abs() < 1e-12);
/// assert!(Orientations::new(&[[0.0; 4], [0.0, 0.0, 0.0, 1.0]]).is_err());
/// # Ok::<(), decomp_core::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Orientations {
    q: Vec<UnitQuaternion<f64>>,
}

/// What a segment's reproduction does with the orientation: from `start` to `end` along the
/// geodesic, `angle` radians in all, missing the demonstration by at most `max_error` radians
/// (at sample `worst`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentOrientation {
    /// The orientation at the segment's first sample, `[x, y, z, w]`.
    pub start: [f64; 4],
    /// The orientation at its last sample.
    pub end: [f64; 4],
    /// The rotation turned from start to end, radians in [0, pi].
    pub angle: f64,
    /// The largest angle between a sample's orientation and the reproduction's, radians.
    pub max_error: f64,
    /// The sample where it is largest (the segment's first when every error is 0).
    pub worst: usize,
    /// The sum over the segment's samples of the squared angular error, radians squared.
    pub squared_sum: f64,
}

/// The angle of the rotation between two unit quaternions, in [0, pi]: 2 atan2(|v|, |w|) of
/// a^-1 b (stable near 0 and near pi, unlike 2 acos).
fn angle_between(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.imag().norm().atan2(d.w.abs())
}

impl Orientations {
    /// Orientations from `[x, y, z, w]` rows, one per sample.
    pub fn new(rows: &[[f64; 4]]) -> Result<Self> {
        let mut q: Vec<UnitQuaternion<f64>> = Vec::with_capacity(rows.len());
        for (index, r) in rows.iter().enumerate() {
            let raw = Quaternion::new(r[3], r[0], r[1], r[2]);
            let length = raw.norm();
            if !r.iter().all(|x| x.is_finite()) {
                return Err(Error::Orientation {
                    index,
                    message: "is not four finite numbers".into(),
                });
            }
            if !(length > 1e-12 && length.is_finite()) {
                return Err(Error::Orientation {
                    index,
                    message: format!("has length {length:e}: not a rotation"),
                });
            }
            let mut unit = UnitQuaternion::new_unchecked(raw / length);
            if let Some(previous) = q.last()
                && previous.coords.dot(&unit.coords) < 0.0
            {
                unit = UnitQuaternion::new_unchecked(-unit.into_inner());
            }
            q.push(unit);
        }
        Ok(Orientations { q })
    }

    /// Number of samples.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.q.len()
    }

    /// The orientation of sample `k`, `[x, y, z, w]`.
    ///
    /// # Panics
    /// If `k >= self.len()`.
    pub fn get(&self, k: usize) -> [f64; 4] {
        let q = &self.q[k];
        [q.i, q.j, q.k, q.w]
    }

    /// The rotation between samples `i` and `j`, radians in [0, pi].
    pub fn angle(&self, i: usize, j: usize) -> f64 {
        angle_between(&self.q[i], &self.q[j])
    }

    /// The samples at `indices`, in that order, each sign chosen again to follow its new
    /// predecessor (samples taken apart may be more than 90 degrees apart on the sphere).
    pub(crate) fn pick(&self, indices: &[usize]) -> Orientations {
        let mut q: Vec<UnitQuaternion<f64>> = Vec::with_capacity(indices.len());
        for &k in indices {
            let mut unit = self.q[k];
            if let Some(previous) = q.last()
                && previous.coords.dot(&unit.coords) < 0.0
            {
                unit = UnitQuaternion::new_unchecked(-unit.into_inner());
            }
            q.push(unit);
        }
        Orientations { q }
    }

    /// Samples `start..=end` of their own.
    pub(crate) fn section(&self, start: usize, end: usize) -> Orientations {
        Orientations {
            q: self.q[start..=end].to_vec(),
        }
    }

    /// The orientation the segment [a, b] reproduces at each of its samples: the geodesic
    /// (slerp) from q_a to q_b at s_k = (t_k - t_a) / (t_b - t_a), with `time(k)` the sample's
    /// time; and how far each sample is from it.
    pub fn segment(&self, a: usize, b: usize, time: impl Fn(usize) -> f64) -> SegmentOrientation {
        let (qa, qb) = (&self.q[a], &self.q[b]);
        let span = time(b) - time(a);
        let reproduced = (a + 1..b).map(|k| {
            let s = if span > 0.0 {
                ((time(k) - time(a)) / span).clamp(0.0, 1.0)
            } else {
                0.0
            };
            // Neighbours are sign-aligned, but q_a and q_b may still be more than 90 degrees
            // apart on the sphere; `slerp` takes the shorter way, as a rotation should.
            (k, qa.try_slerp(qb, s, 1e-12).unwrap_or(*qa))
        });
        self.measure(a, b, reproduced)
    }

    /// As [`Orientations::segment`], but the segment reproduces what `profile(start, end, s,
    /// out)` writes for the normalised times s of its inner samples when it returns true (a
    /// primitive's own orientation channel, [`crate::PrimitiveSource::orientations_into`]);
    /// the geodesic when it returns false or writes anything but finite unit quaternions.
    pub fn segment_by(
        &self,
        a: usize,
        b: usize,
        time: impl Fn(usize) -> f64,
        profile: impl FnOnce([f64; 4], [f64; 4], &[f64], &mut [[f64; 4]]) -> bool,
    ) -> SegmentOrientation {
        if b <= a + 1 {
            return self.segment(a, b, time);
        }
        let span = time(b) - time(a);
        let s: Vec<f64> = (a + 1..b)
            .map(|k| {
                if span > 0.0 {
                    ((time(k) - time(a)) / span).clamp(0.0, 1.0)
                } else {
                    0.0
                }
            })
            .collect();
        let mut own = vec![[0.0; 4]; s.len()];
        let unit = |q: &[f64; 4]| {
            q.iter().all(|v| v.is_finite())
                && (q.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-6
        };
        if !(profile(self.get(a), self.get(b), &s, &mut own) && own.iter().all(unit)) {
            return self.segment(a, b, time);
        }
        let reproduced = own.iter().zip(a + 1..b).map(|(q, k)| {
            let r = UnitQuaternion::new_normalize(Quaternion::new(q[3], q[0], q[1], q[2]));
            (k, r)
        });
        self.measure(a, b, reproduced)
    }

    /// The segment [a, b]'s orientation against what it `reproduced` at its inner samples
    /// (sample index, orientation).
    fn measure(
        &self,
        a: usize,
        b: usize,
        reproduced: impl Iterator<Item = (usize, UnitQuaternion<f64>)>,
    ) -> SegmentOrientation {
        let (mut max_error, mut worst, mut squared_sum) = (0.0, a, 0.0);
        for (k, r) in reproduced {
            let e = angle_between(&r, &self.q[k]);
            squared_sum += e * e;
            if e > max_error {
                max_error = e;
                worst = k;
            }
        }
        let (qa, qb) = (&self.q[a], &self.q[b]);
        SegmentOrientation {
            start: self.get(a),
            end: self.get(b),
            angle: angle_between(qa, qb),
            max_error,
            worst,
            squared_sum,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn about(axis: Vector3<f64>, angle: f64) -> [f64; 4] {
        let q = UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle);
        [q.i, q.j, q.k, q.w]
    }

    #[test]
    fn a_turn_at_constant_speed_is_reproduced_exactly() {
        let rows: Vec<[f64; 4]> = (0..=20)
            .map(|k| about(Vector3::new(1.0, 2.0, 0.5), 0.1 * k as f64))
            .collect();
        let o = Orientations::new(&rows).unwrap();
        let s = o.segment(0, 20, |k| k as f64);
        assert!((s.angle - 2.0).abs() < 1e-12 && s.max_error < 1e-12);
        // Timing matters: the same turn sampled at uneven times misses mid-way.
        let uneven = o.segment(0, 20, |k| (k * k) as f64);
        assert!(uneven.max_error > 0.3);
    }

    #[test]
    fn a_change_of_axis_shows_as_angular_error_at_the_change() {
        let mut rows: Vec<[f64; 4]> = Vec::new();
        let first = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 1.0);
        for k in 0..=10 {
            let q = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.1 * k as f64);
            rows.push([q.i, q.j, q.k, q.w]);
        }
        for k in 1..=10 {
            let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.1 * k as f64) * first;
            rows.push([q.i, q.j, q.k, q.w]);
        }
        let o = Orientations::new(&rows).unwrap();
        let whole = o.segment(0, 20, |k| k as f64);
        assert!(whole.max_error > 0.3, "{whole:?}");
        assert!((9..=11).contains(&whole.worst), "{whole:?}");
        let (a, b) = (
            o.segment(0, 10, |k| k as f64),
            o.segment(10, 20, |k| k as f64),
        );
        assert!(a.max_error < 1e-12 && b.max_error < 1e-12);
        assert!((a.angle + b.angle - 2.0).abs() < 1e-12);
    }

    #[test]
    fn signs_and_lengths_never_change_a_reading() {
        let rows: Vec<[f64; 4]> = (0..=8)
            .map(|k| about(Vector3::new(0.0, 1.0, 1.0), 0.3 * k as f64))
            .collect();
        let flipped: Vec<[f64; 4]> = rows
            .iter()
            .enumerate()
            .map(|(k, r)| {
                let f = if k % 3 == 1 { -2.5 } else { 0.5 };
                r.map(|x| x * f)
            })
            .collect();
        let (a, b) = (
            Orientations::new(&rows).unwrap(),
            Orientations::new(&flipped).unwrap(),
        );
        let (sa, sb) = (a.segment(0, 8, |k| k as f64), b.segment(0, 8, |k| k as f64));
        assert!((sa.angle - sb.angle).abs() < 1e-12);
        assert!((sa.max_error - sb.max_error).abs() < 1e-12);
        // Samples taken apart (decimation) keep their rotations and follow their new
        // neighbours' signs.
        let picked = b.pick(&[0, 4, 8]);
        assert!((picked.angle(0, 2) - a.angle(0, 8)).abs() < 1e-12);
        assert!((0..2).all(|k| picked.q[k].coords.dot(&picked.q[k + 1].coords) >= 0.0));
        let e = Orientations::new(&[[0.0, 0.0, 0.0, 1.0], [f64::NAN, 0.0, 0.0, 1.0]]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "sample 1: orientation is not four finite numbers"
        );
    }
}
