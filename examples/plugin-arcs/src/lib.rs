//! An example decomp plugin: circular arcs through (0, 0) and (1, 0) whose heights (sagittas, in
//! chord lengths) come from the config string, e.g. `"0.1, 0.25, -0.25"` (default
//! `0.1, 0.2, 0.3, 0.4, -0.1, -0.2, -0.3, -0.4`), plus the straight line.
//!
//! Built as a `cdylib`, it is loaded by a set file such as
//! `(name: "arcs", source: Plugin(path: "libplugin_arcs.so", config: "0.2, -0.2"))`
//! with `decomp --allow-plugins` (see `docs/sets.md`). The whole plugin is the
//! [`PrimitiveSource`] below and one line, `decomp_plugin::export_set!(make)`.

use decomp_core::{PrimitiveSource, Vec3};

/// Circular arcs of the given heights, and the straight line first.
#[derive(Debug, Clone)]
pub struct Arcs {
    /// Per primitive: its arc, `None` for the straight line.
    arcs: Vec<Option<Arc>>,
    names: Vec<String>,
}

/// A circular arc from (0, 0) to (1, 0) through (0.5, h): centre (0.5, c), radius r, travelled
/// at uniform speed from the angle `start` through `sweep` radians.
#[derive(Debug, Clone, Copy)]
struct Arc {
    r: f64,
    c: f64,
    start: f64,
    sweep: f64,
}

impl Arc {
    /// The arc of height `h` (non-zero, |h| < 0.5).
    fn new(h: f64) -> Self {
        let r = (0.25 + h * h) / (2.0 * h.abs());
        let c = h.signum() * (h.abs() - r);
        let start = (0.0 - c).atan2(-0.5);
        let end = (0.0 - c).atan2(0.5);
        let mut sweep = end - start;
        // The arc passes through (0.5, h): sweep the way that does.
        if h > 0.0 && sweep > 0.0 {
            sweep -= std::f64::consts::TAU;
        }
        if h < 0.0 && sweep < 0.0 {
            sweep += std::f64::consts::TAU;
        }
        Arc { r, c, start, sweep }
    }

    /// The point at s in [0, 1].
    fn point(&self, s: f64) -> Vec3 {
        let a = self.start + self.sweep * s;
        Vec3::new(0.5 + self.r * a.cos(), self.c + self.r * a.sin(), 0.0)
    }
}

impl Arcs {
    /// Arcs of heights `h` (|h| < 0.5: at most a half circle), the straight line first.
    pub fn new(heights: Vec<f64>) -> Result<Self, String> {
        if let Some(h) = heights
            .iter()
            .find(|h| !(h.is_finite() && h.abs() < 0.5 && **h != 0.0))
        {
            return Err(format!(
                "an arc's height must be finite, non-zero and under 0.5 in size, got {h}"
            ));
        }
        let mut names = vec!["straight".to_string()];
        names.extend(heights.iter().map(|h| format!("arc{h:+.2}")));
        let mut arcs = vec![None];
        arcs.extend(heights.into_iter().map(|h| Some(Arc::new(h))));
        Ok(Arcs { arcs, names })
    }
}

impl PrimitiveSource for Arcs {
    fn name(&self) -> &str {
        "plugin-arcs"
    }
    fn precision(&self) -> f64 {
        0.025
    }
    fn len(&self) -> usize {
        self.arcs.len()
    }
    fn primitive_name(&self, index: usize) -> &str {
        &self.names[index]
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let arc = self.arcs[index];
        for (o, &s) in out.iter_mut().zip(s) {
            *o = if s <= 0.0 {
                Vec3::zeros()
            } else if s >= 1.0 {
                Vec3::x()
            } else {
                match &arc {
                    Some(arc) => arc.point(s),
                    None => Vec3::new(s, 0.0, 0.0),
                }
            };
        }
    }
}

/// The plugin's constructor: heights from the config string.
pub fn make(config: &str) -> Result<Arcs, String> {
    let config = config.trim();
    if config.is_empty() {
        return Arcs::new(vec![0.1, 0.2, 0.3, 0.4, -0.1, -0.2, -0.3, -0.4]);
    }
    let heights = config
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{}` is not a number", v.trim()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Arcs::new(heights)
}

decomp_plugin::export_set!(make);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arcs_pass_the_contract_and_reach_their_height() {
        let arcs = make("").unwrap();
        arcs.validate().unwrap();
        for (i, h) in [(1, 0.1), (4, 0.4), (8, -0.4)] {
            assert!((arcs.eval(i, 0.5).y - h).abs() < 1e-12, "{i}");
        }
        assert!(make("0.7").is_err());
        assert!(make("x").is_err());
    }
}
