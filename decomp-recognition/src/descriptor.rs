//! Shape descriptors: a curve resampled by arc length, centred and scaled, so that curves of any
//! sampling, size and position compare point by point. Every classifier of the recognition
//! crate compares descriptors.

use crate::Curve;
use crate::curve::squared_distance;

/// Points per shape descriptor.
pub const DESCRIPTOR_POINTS: usize = 64;

/// A shape descriptor: the curve resampled to `DESCRIPTOR_POINTS` points uniformly in arc
/// length, centred on its mean and scaled to unit RMS distance from it (in the curve's own
/// width: 3 for plane and space curves, D for curves in R^D).
///
/// ```
/// use decomp_core::Vec3;
/// use decomp_recognition::{Curve, DESCRIPTOR_POINTS, descriptor};
/// let line: Vec<Vec3> = (0..5).map(|k| Vec3::new(10.0 + k as f64, 0.0, 0.0)).collect();
/// let d = descriptor(&Curve::from_points(&line));
/// assert_eq!(d.len(), DESCRIPTOR_POINTS);
/// assert!((d.point(0)[0] + d.point(DESCRIPTOR_POINTS - 1)[0]).abs() < 1e-12);
/// ```
pub fn descriptor(curve: &Curve) -> Curve {
    let out = resample_by_arc_length(curve, DESCRIPTOR_POINTS);
    let (mean, scale) = normalisation(&out);
    out.normalised(&mean, scale)
}

/// The centre (mean) of a curve's points and the factor that scales their RMS distance from it
/// to 1 (1 when they all coincide): `descriptor` maps p to (p - centre) x factor.
pub fn normalisation(curve: &Curve) -> (Vec<f64>, f64) {
    let n = curve.len().max(1) as f64;
    let mut mean = vec![0.0; curve.width()];
    for p in curve.points() {
        for (m, x) in mean.iter_mut().zip(p) {
            *m += x;
        }
    }
    for m in &mut mean {
        *m /= n;
    }
    let rms = (curve
        .points()
        .map(|p| squared_distance(p, &mean))
        .sum::<f64>()
        / n)
        .sqrt();
    (mean, if rms > 0.0 { 1.0 / rms } else { 1.0 })
}

/// `n` points at uniform arc length along the polyline `curve`, its first and last included
/// (all at the first point when the polyline has no length; `n` zeros when it is empty).
pub fn resample_by_arc_length(curve: &Curve, n: usize) -> Curve {
    let mut out = Curve::new(curve.width());
    if curve.is_empty() {
        for _ in 0..n {
            out.push(&[]);
        }
        return out;
    }
    let mut p = vec![0.0; curve.width()];
    for (j, f) in arc_positions(curve, n) {
        let a = curve.point(j);
        if f == 0.0 {
            out.push(a);
        } else {
            let b = curve.point(j + 1);
            for ((p, a), b) in p.iter_mut().zip(a).zip(b) {
                *p = a + (b - a) * f;
            }
            out.push(&p);
        }
    }
    out
}

/// The value of `values` (one per point of `curve`) at the `n` points of
/// [`resample_by_arc_length`], interpolated as the points are.
pub(crate) fn resample_values_by_arc_length(curve: &Curve, values: &[f64], n: usize) -> Vec<f64> {
    if curve.is_empty() || values.len() != curve.len() {
        return vec![0.0; n];
    }
    arc_positions(curve, n)
        .into_iter()
        .map(|(j, f)| {
            if f == 0.0 {
                values[j]
            } else {
                values[j] + (values[j + 1] - values[j]) * f
            }
        })
        .collect()
}

/// Where `n` points at uniform arc length fall on the non-empty polyline `curve`: for each, the
/// index j of the polyline point before it and the fraction f in [0, 1] of the way from point j
/// to point j + 1 (f = 0 when j is the last point).
fn arc_positions(curve: &Curve, n: usize) -> Vec<(usize, f64)> {
    let len = curve.len();
    let mut cum = Vec::with_capacity(len);
    let mut acc = 0.0;
    cum.push(0.0);
    for k in 1..len {
        acc += squared_distance(curve.point(k), curve.point(k - 1)).sqrt();
        cum.push(acc);
    }
    let mut j = 0;
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let target = acc * k as f64 / (n.max(2) - 1) as f64;
        while j + 1 < cum.len() - 1 && cum[j + 1] < target {
            j += 1;
        }
        if acc == 0.0 || j + 1 >= len {
            out.push((j.min(len - 1), 0.0));
        } else {
            let span = cum[j + 1] - cum[j];
            let f = if span > 0.0 {
                ((target - cum[j]) / span).clamp(0.0, 1.0)
            } else {
                0.0
            };
            out.push((j, f));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use decomp_core::Vec3;

    fn circle(r: f64, n: usize, phase: f64) -> Curve {
        let points: Vec<Vec3> = (0..n)
            .map(|k| {
                let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                Vec3::new(r * a.cos() + 3.0, r * a.sin(), 0.0)
            })
            .collect();
        Curve::from_points(&points)
    }

    fn rms(d: &Curve) -> f64 {
        (d.points()
            .map(|p| p.iter().map(|x| x * x).sum::<f64>())
            .sum::<f64>()
            / d.len() as f64)
            .sqrt()
    }

    #[test]
    fn descriptor_is_centred_unit_rms_and_scale_free() {
        let d = descriptor(&circle(5.0, 50, 0.0));
        assert_eq!(d.len(), DESCRIPTOR_POINTS);
        let (mean, _) = normalisation(&d);
        assert!(mean.iter().all(|m| m.abs() < 1e-9));
        assert!((rms(&d) - 1.0).abs() < 1e-9);
        let small = descriptor(&circle(0.1, 50, 0.0));
        assert!(d.squared_distance(&small) < 1e-18);
    }

    #[test]
    fn a_curve_in_seven_dimensions_has_the_descriptor_of_its_plane_copy() {
        // The circle laid in R^7 on the plane of coordinates 2 and 5: the same shape, so its
        // descriptor's coordinates on that plane are the plane circle's.
        let plane = circle(2.0, 40, 0.3);
        let mut wide = Curve::new(7);
        for p in plane.points() {
            let mut q = [1.5; 7];
            q[2] += p[0];
            q[5] += p[1];
            wide.push(&q);
        }
        let (a, b) = (descriptor(&plane), descriptor(&wide));
        assert_eq!((b.len(), b.width()), (DESCRIPTOR_POINTS, 7));
        assert!((rms(&b) - 1.0).abs() < 1e-9);
        for (p, q) in a.points().zip(b.points()) {
            assert!((p[0] - q[2]).abs() < 1e-9 && (p[1] - q[5]).abs() < 1e-9);
            assert!([0, 1, 3, 4, 6].iter().all(|&i| q[i].abs() < 1e-9));
        }
    }
}
