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
