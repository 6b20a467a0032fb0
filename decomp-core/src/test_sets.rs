//! Primitive sets for the crate's unit tests.

use crate::{PrimitiveSource, Vec3};

/// A line and two sine bumps of height `height`, up and down (y = +-height sin(pi s)); mirror
/// images allowed or not.
pub(crate) struct Bumps {
    pub(crate) height: f64,
    pub(crate) mirror: bool,
}

impl Bumps {
    /// Bumps of height 0.2, no mirror images.
    pub(crate) const PLAIN: Bumps = Bumps {
        height: 0.2,
        mirror: false,
    };
}

impl PrimitiveSource for Bumps {
    fn name(&self) -> &str {
        "bumps"
    }
    fn precision(&self) -> f64 {
        0.05
    }
    fn len(&self) -> usize {
        3
    }
    fn primitive_name(&self, index: usize) -> &str {
        ["line", "up", "down"][index]
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let h = [0.0, self.height, -self.height][index];
        for (o, &s) in out.iter_mut().zip(s) {
            *o = Vec3::new(s, h * (std::f64::consts::PI * s).sin(), 0.0);
        }
    }
    fn allows_mirror(&self) -> bool {
        self.mirror
    }
}

/// `count` planar waves y = h sin(pi w s) with x = s + g sin(2 pi s): heights, wave numbers
/// and stretches varied from primitive to primitive, so that a set of many alike primitives
/// (as the 51-set is) falls into groups; mirror images allowed or not.
pub(crate) struct Waves {
    pub(crate) count: usize,
    pub(crate) mirror: bool,
}

impl Waves {
    fn shape(index: usize) -> (f64, f64, f64) {
        let height = 0.05 + 0.04 * (index % 5) as f64;
        let waves = 1.0 + (index / 5 % 3) as f64;
        let stretch = 0.03 * (index / 15) as f64;
        (height, waves, stretch)
    }
}

impl PrimitiveSource for Waves {
    fn name(&self) -> &str {
        "waves"
    }
    fn precision(&self) -> f64 {
        0.05
    }
    fn len(&self) -> usize {
        self.count
    }
    fn primitive_name(&self, _: usize) -> &str {
        "wave"
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let (h, w, g) = Self::shape(index);
        let pi = std::f64::consts::PI;
        for (o, &s) in out.iter_mut().zip(s) {
            *o = Vec3::new(s + g * (2.0 * pi * s).sin(), h * (pi * w * s).sin(), 0.0);
        }
    }
    fn allows_mirror(&self) -> bool {
        self.mirror
    }
}
