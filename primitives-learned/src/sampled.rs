//! [`SampledSet`]: primitives given as points, evaluated at any time by a C2 cubic spline.

use decomp_core::{ChordFrame, CubicSpline, PrimitiveSource, Vec3};

use crate::{Error, Result};

/// Fewest points a sampled primitive may have: the not-a-knot spline is one cubic per end pair of
/// intervals, so four points are the least that make it a spline rather than one polynomial.
pub const MIN_POINTS: usize = 4;

/// One primitive given by points at uniform normalised times s_k = k / (n - 1), in the chord
/// frame, evaluated between them by the not-a-knot cubic spline ([`CubicSpline`]): C2, exact on
/// cubics, error O(h^4) on smooth curves (about 1e-8 of the chord for an arc sampled at 100
/// points). Not-a-knot rather than natural end conditions: a natural spline forces zero curvature
/// at both ends, which bends every curved primitive there (error O(h^2), 1e-5 of the chord at 100
/// points), and clamped ends would need end slopes the points do not give.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledPrimitive {
    spline: CubicSpline,
}

impl SampledPrimitive {
    /// A primitive from `points` of dimension `dim` (2: z = 0). Unless `normalized`, the points
    /// are mapped to the chord frame by their own end points ([`ChordFrame::of_curve`]); if
    /// `normalized`, they must already start at 0 and end at e_x (within 1e-9).
    pub fn new(dim: usize, points: &[Vec3], normalized: bool) -> std::result::Result<Self, String> {
        check_points(dim, points, normalized)?;
        let n = points.len();
        let mut q: Vec<Vec3> = if normalized {
            points.to_vec()
        } else {
            // check_points made sure the ends differ.
            let frame = ChordFrame::of_curve(dim, points).ok_or("start and end coincide")?;
            points.iter().map(|&p| frame.to_chord(p)).collect()
        };
        q[0] = Vec3::zeros();
        q[n - 1] = Vec3::x();
        let s: Vec<f64> = (0..n).map(|k| k as f64 / (n - 1) as f64).collect();
        let spline = CubicSpline::new(&s, &q).map_err(|e| e.to_string())?;
        Ok(SampledPrimitive { spline })
    }

    /// The curve at normalised time s (clamped to [0, 1]).
    pub fn position(&self, s: f64) -> Vec3 {
        if s <= 0.0 {
            Vec3::zeros()
        } else if s >= 1.0 {
            Vec3::x()
        } else {
            self.spline.eval(s)
        }
    }
}

/// Checks what a sampled primitive needs of its points: at least [`MIN_POINTS`], finite, z = 0
/// in 2D, distinct ends (normalised: at 0 and e_x). Messages say what is wrong.
pub fn check_points(
    dim: usize,
    points: &[Vec3],
    normalized: bool,
) -> std::result::Result<(), String> {
    if points.len() < MIN_POINTS {
        return Err(format!(
            "a sampled primitive needs at least {MIN_POINTS} points, got {}",
            points.len()
        ));
    }
    if let Some(k) = points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
        return Err(format!("point {k} is not finite"));
    }
    if let Some(k) = points.iter().position(|p| p.z != 0.0).filter(|_| dim == 2) {
        return Err(format!("point {k} has z = {} in a 2D set", points[k].z));
    }
    let (a, b) = (points[0], points[points.len() - 1]);
    if normalized {
        if a.norm() > 1e-9 || (b - Vec3::x()).norm() > 1e-9 {
            return Err(format!(
                "normalized points must start at (0, 0) and end at (1, 0), got {:?} and {:?}",
                &a.as_slice()[..dim],
                &b.as_slice()[..dim]
            ));
        }
        return Ok(());
    }
    let extent = points.iter().map(|p| (p - a).norm()).fold(0.0, f64::max);
    if (b - a).norm() <= 1e-9 * extent || extent == 0.0 {
        return Err("start and end coincide: the primitive has no chord to be placed on".into());
    }
    Ok(())
}

/// A primitive set of [`SampledPrimitive`]s, all of one dimension, each with a unique name.
///
/// ```
/// use decomp_core::{PrimitiveSource, Vec3};
/// use primitives_learned::SampledSet;
/// let arc: Vec<Vec3> = (0..=20)
///     .map(|k| { let a = std::f64::consts::PI * k as f64 / 20.0; Vec3::new(1.0 - a.cos(), 0.5 * a.sin(), 0.0) })
///     .collect();
/// let set = SampledSet::new("arcs", 0.025, 2, vec![("arc".into(), arc)], false)?;
/// // The points run from (0, 0) to (2, 0); in the chord frame that halves them.
/// assert!((set.eval(0, 0.5) - Vec3::new(0.5, 0.25, 0.0)).norm() < 1e-12);
/// # Ok::<(), primitives_learned::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SampledSet {
    name: String,
    precision: f64,
    mirror: bool,
    dim: usize,
    primitives: Vec<SampledPrimitive>,
    names: Vec<String>,
}

impl SampledSet {
    /// A set from named point lists (see [`SampledPrimitive::new`]).
    pub fn new(
        name: impl Into<String>,
        precision: f64,
        dim: usize,
        primitives: Vec<(String, Vec<Vec3>)>,
        normalized: bool,
    ) -> Result<Self> {
        let name = name.into();
        let invalid = |message: String| Error::InvalidSet {
            set: name.clone(),
            message,
        };
        if dim != 2 && dim != 3 {
            return Err(invalid(format!("dimension must be 2 or 3, got {dim}")));
        }
        if primitives.len() > decomp_core::MAX_PRIMITIVES {
            return Err(invalid(format!(
                "{} primitives: a set has at most {}",
                primitives.len(),
                decomp_core::MAX_PRIMITIVES
            )));
        }
        let mut names: Vec<String> = vec![];
        let mut built = vec![];
        for (n, points) in primitives {
            if names.contains(&n) {
                return Err(invalid(format!("two primitives are called `{n}`")));
            }
            let p = SampledPrimitive::new(dim, &points, normalized)
                .map_err(|m| invalid(format!("primitive `{n}`: {m}")))?;
            names.push(n);
            built.push(p);
        }
        let set = SampledSet {
            name,
            precision,
            mirror: false,
            dim,
            primitives: built,
            names,
        };
        set.validate()?;
        Ok(set)
    }

    /// Whether mirror images about the chord are members too (default false).
    pub fn with_mirror(mut self, mirror: bool) -> Self {
        self.mirror = mirror;
        self
    }
}

impl PrimitiveSource for SampledSet {
    fn name(&self) -> &str {
        &self.name
    }

    fn precision(&self) -> f64 {
        self.precision
    }

    fn len(&self) -> usize {
        self.primitives.len()
    }

    fn primitive_name(&self, index: usize) -> &str {
        &self.names[index]
    }

    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let p = &self.primitives[index];
        for (o, &s) in out.iter_mut().zip(s) {
            *o = p.position(s);
        }
    }

    fn dim(&self) -> usize {
        self.dim
    }

    fn allows_mirror(&self) -> bool {
        self.mirror
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arc(n: usize, chord: f64, turn: f64) -> Vec<Vec3> {
        let (s, c) = turn.sin_cos();
        (0..n)
            .map(|k| {
                let a = std::f64::consts::PI * k as f64 / (n - 1) as f64;
                let (x, y) = (chord * 0.5 * (1.0 - a.cos()), chord * 0.3 * a.sin());
                Vec3::new(c * x - s * y + 4.0, s * x + c * y - 1.0, 0.0)
            })
            .collect()
    }

    /// Smooth curves sampled at 100 points are reproduced within 1e-6 of the chord (the
    /// parameter is the sample index, so compare with the curve at the same parameter).
    #[test]
    fn smooth_curves_at_100_points_are_accurate_to_1e_6() {
        let truth = |s: f64| {
            let a = std::f64::consts::PI * s;
            Vec3::new(0.5 * (1.0 - a.cos()), 0.3 * a.sin(), 0.0)
        };
        let p = SampledPrimitive::new(2, &arc(100, 7.0, 0.8), false).unwrap();
        let worst = (0..=5000)
            .map(|k| {
                let s = k as f64 / 5000.0;
                (p.position(s) - truth(s)).norm()
            })
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "{worst}");
        // 3D: a helix-like curve out of the plane.
        let curve = |s: f64| Vec3::new(2.0 * s, (3.0 * s).sin(), 0.4 * (1.0 - (2.0 * s).cos()));
        let pts: Vec<Vec3> = (0..100).map(|k| curve(k as f64 / 99.0)).collect();
        let p3 = SampledPrimitive::new(3, &pts, false).unwrap();
        let frame = ChordFrame::of_curve(3, &pts).unwrap();
        let worst = (0..=5000)
            .map(|k| {
                let s = k as f64 / 5000.0;
                (frame.to_world(p3.position(s)) - curve(s)).norm() / frame.scale
            })
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn bad_points_are_refused_with_a_reason() {
        let ok = arc(10, 1.0, 0.0);
        assert!(
            check_points(2, &ok[..3], false)
                .unwrap_err()
                .contains("at least 4")
        );
        let mut nan = ok.clone();
        nan[2].y = f64::NAN;
        assert!(
            check_points(2, &nan, false)
                .unwrap_err()
                .contains("point 2")
        );
        let mut closed = ok.clone();
        closed[9] = closed[0];
        assert!(
            check_points(2, &closed, false)
                .unwrap_err()
                .contains("coincide")
        );
        assert!(
            check_points(2, &ok, true)
                .unwrap_err()
                .contains("normalized")
        );
        let dup = SampledSet::new(
            "d",
            0.1,
            2,
            vec![("a".into(), ok.clone()), ("a".into(), ok)],
            false,
        );
        assert!(dup.unwrap_err().to_string().contains("two primitives"));
    }
}
