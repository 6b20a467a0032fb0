//! The beginnings of a set's primitives, each as a primitive of its own: what a movement still
//! in progress can be read as ([`crate::Stream`] asks whether a stream's last samples are one).

use crate::anchors3d::align;
use crate::{MAX_PRIMITIVES, Mat3, PrimitiveSource, Vec3};

/// The shortest beginning tried, as a fraction of the primitive's parameter.
const SHORTEST: f64 = 0.25;
/// Most beginnings per primitive.
const MOST: usize = 16;
/// A beginning whose chord is shorter than this (a primitive that loops back) is left out: it
/// has no chord frame.
const MIN_CHORD: f64 = 0.05;

/// For each primitive c of a set and a grid of fractions sigma in [`SHORTEST`, 1], the
/// beginning c(sigma s), s in [0, 1], carried by the similarity that takes its chord
/// c(0) -> c(sigma) to the unit chord (so it is a primitive: it starts at 0 and ends at e_x).
/// sigma = 1 is the primitive itself.
pub(crate) struct Prefixes<S> {
    set: S,
    /// (primitive, sigma, the similarity's linear part) per beginning.
    entries: Vec<(usize, f64, Mat3)>,
    names: Vec<String>,
    name: String,
}

impl<S: PrimitiveSource> Prefixes<S> {
    pub(crate) fn new(set: S) -> Self {
        let per = (MAX_PRIMITIVES / set.len().max(1)).clamp(1, MOST);
        let mut entries = Vec::with_capacity(per * set.len());
        let mut names = Vec::with_capacity(per * set.len());
        for i in 0..set.len() {
            for j in 0..per {
                let sigma = if per == 1 {
                    1.0
                } else {
                    1.0 - (1.0 - SHORTEST) * j as f64 / (per - 1) as f64
                };
                let chord = set.eval(i, sigma) - set.eval(i, 0.0);
                let length = chord.norm();
                if length < MIN_CHORD {
                    continue;
                }
                entries.push((i, sigma, to_unit_chord(chord / length) / length));
                names.push(format!("{}@{sigma:.3}", set.primitive_name(i)));
            }
        }
        let name = format!("beginnings of {}", set.name());
        Prefixes {
            set,
            entries,
            names,
            name,
        }
    }

    /// The set whose beginnings these are.
    pub(crate) fn set(&self) -> &S {
        &self.set
    }
}

/// The rotation taking the unit vector `u` to e_x: the smallest one, or about e_z by pi when
/// u = -e_x.
fn to_unit_chord(u: Vec3) -> Mat3 {
    align(u, Vec3::x()).unwrap_or_else(|| Mat3::from_diagonal(&Vec3::new(-1.0, -1.0, 1.0)))
}

impl<S: PrimitiveSource> PrimitiveSource for Prefixes<S> {
    fn name(&self) -> &str {
        &self.name
    }
    fn precision(&self) -> f64 {
        self.set.precision()
    }
    fn len(&self) -> usize {
        self.entries.len()
    }
    fn primitive_name(&self, index: usize) -> &str {
        &self.names[index]
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let (i, sigma, m) = self.entries[index];
        let scaled: Vec<f64> = s.iter().map(|s| sigma * s).collect();
        self.set.eval_into(i, &scaled, out);
        let origin = self.set.eval(i, 0.0);
        for p in out.iter_mut() {
            *p = m * (*p - origin);
        }
    }
    fn dim(&self) -> usize {
        self.set.dim()
    }
    fn allows_mirror(&self) -> bool {
        self.set.allows_mirror()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Arc;
    impl PrimitiveSource for Arc {
        fn name(&self) -> &str {
            "arc"
        }
        fn precision(&self) -> f64 {
            0.05
        }
        fn len(&self) -> usize {
            1
        }
        fn primitive_name(&self, _: usize) -> &str {
            "half circle"
        }
        fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
            for (o, &s) in out.iter_mut().zip(s) {
                let a = std::f64::consts::PI * (1.0 - s);
                *o = Vec3::new(0.5 + 0.5 * a.cos(), 0.5 * a.sin(), 0.0);
            }
        }
    }

    #[test]
    fn every_beginning_is_an_anchored_primitive() {
        let p = Prefixes::new(&Arc);
        assert_eq!(p.len(), MOST);
        assert!(p.validate().is_ok());
        // sigma = 1 is the arc itself; each other beginning is the arc's first part, on its
        // own chord: its midpoint is as far from its start, in chords, as the arc's c(sigma/2).
        assert!((p.eval(0, 0.5) - Arc.eval(0, 0.5)).norm() < 1e-12);
        for (k, &(_, sigma, _)) in p.entries.iter().enumerate() {
            let chord = (Arc.eval(0, sigma) - Arc.eval(0, 0.0)).norm();
            let expected = (Arc.eval(0, sigma / 2.0) - Arc.eval(0, 0.0)).norm() / chord;
            assert!(
                (p.eval(k, 0.5).norm() - expected).abs() < 1e-12,
                "sigma {sigma}"
            );
        }
    }
}
