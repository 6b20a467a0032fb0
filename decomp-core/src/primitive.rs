//! The [`PrimitiveSource`] trait: a set of movement primitives drawn in the chord frame.

use std::sync::Arc;

use crate::{Error, Result, Vec3};

/// Most primitives a set may have. Tables cost about 100 kB per primitive (a set of this many
/// takes about 100 MB), and every fit tries each primitive, so larger sets are refused rather
/// than left to run out of memory or time; the paper's largest set has 51.
pub const MAX_PRIMITIVES: usize = 1000;

/// A set of movement primitives, each a curve c_i(s), s in [0, 1], in the **chord frame**:
/// c_i(0) = 0 and c_i(1) = e_x = (1, 0, 0). Fitting a primitive to a segment of a demonstration
/// rotates and scales this frame onto the segment's chord (see [`ChordFrame`](crate::ChordFrame)).
///
/// The parameter s is the primitive's normalised time. A 2D set leaves z = 0.
///
/// Five methods are required; the rest are provided. The set's *precision* (Section II-B of the
/// paper) is the width of the primitive's "brush" as a fraction of the drawing area's shortest
/// side: 0.05 for the paper's 7-set, 0.025 for its 51-set.
///
/// Blanket impls cover `&T`, `Box<T>` and `Arc<T>`, so `Box<dyn PrimitiveSource>` (from a plugin or a
/// RON file) runs through the same solver code as a concrete set.
///
/// ```
/// use decomp_core::{PrimitiveSource, Vec3};
///
/// /// One straight line and one half sine bump.
/// struct Bumps;
/// impl PrimitiveSource for Bumps {
///     fn name(&self) -> &str { "bumps" }
///     fn precision(&self) -> f64 { 0.05 }
///     fn len(&self) -> usize { 2 }
///     fn primitive_name(&self, index: usize) -> &str { ["line", "bump"][index] }
///     fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
///         for (o, &s) in out.iter_mut().zip(s) {
///             let y = if index == 1 { 0.3 * (std::f64::consts::PI * s).sin() } else { 0.0 };
///             *o = Vec3::new(s, y, 0.0);
///         }
///     }
/// }
///
/// let set = Bumps;
/// assert_eq!(set.index_of("bump"), Some(1));
/// assert!((set.eval(1, 0.5).y - 0.3).abs() < 1e-12);
/// set.validate()?;
/// let boxed: Box<dyn PrimitiveSource> = Box::new(Bumps);
/// assert_eq!(boxed.len(), 2);
/// # Ok::<(), decomp_core::Error>(())
/// ```
pub trait PrimitiveSource {
    /// The set's name, e.g. `minjerk-51`.
    fn name(&self) -> &str;

    /// Brush width as a fraction of the drawing area's shortest side (Section II-B), > 0.
    fn precision(&self) -> f64;

    /// Number of primitives in the set.
    fn len(&self) -> usize;

    /// Name of primitive `index`. Panics if `index >= self.len()`.
    fn primitive_name(&self, index: usize) -> &str;

    /// Evaluates primitive `index` at each parameter of `s` (in [0, 1]) into `out`, which has the
    /// same length as `s`. Must not allocate per call. Panics if `index >= self.len()`.
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]);

    /// Dimension of the primitives: 2 (z = 0, the default) or 3.
    fn dim(&self) -> usize {
        2
    }

    /// Whether mirror images (reflection about the chord, 2D) are also members of the set.
    fn allows_mirror(&self) -> bool {
        false
    }

    /// For a primitive that carries an orientation channel (a Cartesian DMP learned from a
    /// pose demonstration): the orientations `[x, y, z, w]` it reproduces at the normalised
    /// times `s` (in [0, 1]) when placed between the segment's end orientations `start` and
    /// `end`, written into `out` (same length as `s`); returns whether it did. The default, and
    /// a primitive without a channel, returns false: the segment then reproduces the geodesic
    /// between its end orientations (slerp). What is written must be finite unit quaternions,
    /// `start` at s = 0 and `end` at s = 1; anything else is treated as no channel.
    fn orientations_into(
        &self,
        index: usize,
        start: [f64; 4],
        end: [f64; 4],
        s: &[f64],
        out: &mut [[f64; 4]],
    ) -> bool {
        let _ = (index, start, end, s, out);
        false
    }

    /// Whether the set has no primitive.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Primitive `index` at one parameter `s`.
    ///
    /// # Panics
    /// If `index >= self.len()` (as [`PrimitiveSource::eval_into`]).
    fn eval(&self, index: usize, s: f64) -> Vec3 {
        let mut out = [Vec3::zeros()];
        self.eval_into(index, &[s], &mut out);
        out[0]
    }

    /// Primitive `index` at `n >= 2` uniform parameters s_k = k / (n - 1).
    ///
    /// # Panics
    /// If `index >= self.len()` (as [`PrimitiveSource::eval_into`]).
    fn sample(&self, index: usize, n: usize) -> Vec<Vec3> {
        let n = n.max(2);
        let s: Vec<f64> = (0..n).map(|k| k as f64 / (n - 1) as f64).collect();
        let mut out = vec![Vec3::zeros(); n];
        self.eval_into(index, &s, &mut out);
        out
    }

    /// The index of the primitive called `name`.
    fn index_of(&self, name: &str) -> Option<usize> {
        (0..self.len()).find(|&i| self.primitive_name(i) == name)
    }

    /// Checks the contract: at least one primitive, precision finite and > 0, dimension 2 or 3,
    /// every primitive finite and anchored (c(0) = 0, c(1) = e_x within 1e-9), z = 0 in 2D.
    fn validate(&self) -> Result<()> {
        let bad = |message: String| Error::InvalidSet {
            set: self.name().to_string(),
            message,
        };
        if self.is_empty() {
            return Err(bad("the set has no primitive".into()));
        }
        if self.len() > MAX_PRIMITIVES {
            return Err(bad(format!(
                "{} primitives: a set has at most {MAX_PRIMITIVES}",
                self.len()
            )));
        }
        let p = self.precision();
        if !(p.is_finite() && p > 0.0) {
            return Err(bad(format!("precision must be finite and > 0, got {p}")));
        }
        if self.dim() != 2 && self.dim() != 3 {
            return Err(bad(format!("dimension must be 2 or 3, got {}", self.dim())));
        }
        const N: usize = 65;
        for i in 0..self.len() {
            let pts = self.sample(i, N);
            let name = self.primitive_name(i);
            if pts.iter().any(|p| !p.iter().all(|v| v.is_finite())) {
                return Err(bad(format!("primitive `{name}` has non-finite points")));
            }
            if self.dim() == 2 && pts.iter().any(|p| p.z != 0.0) {
                return Err(bad(format!("primitive `{name}` of a 2D set has z != 0")));
            }
            if pts[0].norm() > 1e-9 || (pts[N - 1] - Vec3::x()).norm() > 1e-9 {
                return Err(bad(format!(
                    "primitive `{name}` must start at (0, 0) and end at (1, 0): starts at {:?}, ends at {:?}",
                    pts[0].as_slice(),
                    pts[N - 1].as_slice()
                )));
            }
        }
        Ok(())
    }
}

macro_rules! forward_source {
    ($($ty:ty),*) => {$(
        impl<T: PrimitiveSource + ?Sized> PrimitiveSource for $ty {
            fn name(&self) -> &str { (**self).name() }
            fn precision(&self) -> f64 { (**self).precision() }
            fn len(&self) -> usize { (**self).len() }
            fn primitive_name(&self, index: usize) -> &str { (**self).primitive_name(index) }
            fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
                (**self).eval_into(index, s, out)
            }
            fn dim(&self) -> usize { (**self).dim() }
            fn allows_mirror(&self) -> bool { (**self).allows_mirror() }
            fn orientations_into(
                &self,
                index: usize,
                start: [f64; 4],
                end: [f64; 4],
                s: &[f64],
                out: &mut [[f64; 4]],
            ) -> bool {
                (**self).orientations_into(index, start, end, s, out)
            }
        }
    )*};
}

forward_source!(&T, Box<T>, Arc<T>);
