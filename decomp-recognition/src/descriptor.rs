//! Shape descriptors: a curve resampled by arc length, centred and scaled, so that curves of any
//! sampling, size and position compare point by point. Every classifier of the recognition
//! crate compares descriptors.

use decomp_core::Vec3;

/// Points per shape descriptor.
pub const DESCRIPTOR_POINTS: usize = 64;

/// A shape descriptor: the curve resampled to `DESCRIPTOR_POINTS` points uniformly in arc
/// length, centred on its mean and scaled to unit RMS distance from it.
pub fn descriptor(points: &[Vec3]) -> Vec<Vec3> {
    let out = resample_by_arc_length(points, DESCRIPTOR_POINTS);
    let (mean, scale) = normalisation(&out);
    out.iter().map(|p| (p - mean) * scale).collect()
}

/// The centre (mean) of `points` and the factor that scales their RMS distance from it to 1
/// (1 when they all coincide): `descriptor` maps p to (p - centre) x factor.
pub fn normalisation(points: &[Vec3]) -> (Vec3, f64) {
    let n = points.len().max(1) as f64;
    let mean = points.iter().sum::<Vec3>() / n;
    let rms = (points
        .iter()
        .map(|p| (p - mean).norm_squared())
        .sum::<f64>()
        / n)
        .sqrt();
    (mean, if rms > 0.0 { 1.0 / rms } else { 1.0 })
}

/// `n` points at uniform arc length along the polyline `points`, its first and last included
/// (all at the first point when the polyline has no length; `n` zeros when it is empty).
pub fn resample_by_arc_length(points: &[Vec3], n: usize) -> Vec<Vec3> {
    if points.is_empty() {
        return vec![Vec3::zeros(); n];
    }
    let mut cum = Vec::with_capacity(points.len());
    let mut acc = 0.0;
    cum.push(0.0);
    for w in points.windows(2) {
        acc += (w[1] - w[0]).norm();
        cum.push(acc);
    }
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let target = acc * k as f64 / (n.max(2) - 1) as f64;
        while j + 1 < cum.len() - 1 && cum[j + 1] < target {
            j += 1;
        }
        let p = if acc == 0.0 || j + 1 >= points.len() {
            points[j.min(points.len() - 1)]
        } else {
            let span = cum[j + 1] - cum[j];
            let f = if span > 0.0 {
                ((target - cum[j]) / span).clamp(0.0, 1.0)
            } else {
                0.0
            };
            points[j] + (points[j + 1] - points[j]) * f
        };
        out.push(p);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(r: f64, n: usize, phase: f64) -> Vec<Vec3> {
        (0..n)
            .map(|k| {
                let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                Vec3::new(r * a.cos() + 3.0, r * a.sin(), 0.0)
            })
            .collect()
    }

    #[test]
    fn descriptor_is_centred_unit_rms_and_scale_free() {
        let d = descriptor(&circle(5.0, 50, 0.0));
        assert_eq!(d.len(), DESCRIPTOR_POINTS);
        let mean = d.iter().sum::<Vec3>() / d.len() as f64;
        assert!(mean.norm() < 1e-9);
        let rms = (d.iter().map(|p| p.norm_squared()).sum::<f64>() / d.len() as f64).sqrt();
        assert!((rms - 1.0).abs() < 1e-9);
        let small = descriptor(&circle(0.1, 50, 0.0));
        assert!(d.iter().zip(&small).all(|(a, b)| (a - b).norm() < 1e-9));
    }
}
