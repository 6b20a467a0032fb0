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
    heights: Vec<f64>,
    names: Vec<String>,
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
        let mut all = vec![0.0];
        all.extend(heights);
        Ok(Arcs {
            heights: all,
            names,
        })
    }

    /// The point of arc `h` at s, travelled at uniform speed along the arc.
    fn point(h: f64, s: f64) -> Vec3 {
        if h == 0.0 {
            return Vec3::new(s, 0.0, 0.0);
        }
        // Circle through (0, 0), (1, 0) and (0.5, h): centre (0.5, c), radius r.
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
        let a = start + sweep * s;
        Vec3::new(0.5 + r * a.cos(), c + r * a.sin(), 0.0)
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
        self.heights.len()
    }
    fn primitive_name(&self, index: usize) -> &str {
        &self.names[index]
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let h = self.heights[index];
        for (o, &s) in out.iter_mut().zip(s) {
            *o = if s <= 0.0 {
                Vec3::zeros()
            } else if s >= 1.0 {
                Vec3::x()
            } else {
                Self::point(h, s)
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
