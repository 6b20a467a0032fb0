//! Minimum-jerk primitive sets: the paper's 7 and 51, and user-defined ones from RON.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::{Error, MinJerkCurve, Result};
use decomp_core::{PrimitiveSource, SetSpec, Vec3};

fn default_time() -> f64 {
    0.5
}

fn default_true() -> bool {
    true
}

/// One via-point of a set description: the primitive through (x, y[, z]) at time t.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViaPoint {
    /// Chord-frame x of the via-point (the chord runs from 0 to 1).
    pub x: f64,
    /// Chord-frame y of the via-point.
    pub y: f64,
    /// Chord-frame z of the via-point (3D sets).
    #[serde(default)]
    pub z: f64,
    /// Via time in (0, 1); the paper's sets use 0.5.
    #[serde(default = "default_time")]
    pub t: f64,
}

/// A grid of via-points: every combination of `x` and `y`, all at time `t`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViaGrid {
    /// Via-point x values.
    pub x: Vec<f64>,
    /// Via-point y values.
    pub y: Vec<f64>,
    /// Via time in (0, 1).
    #[serde(default = "default_time")]
    pub t: f64,
}

/// The minimum-jerk family's source in the one set format ([`SetSpec`]):
///
/// ```ron
/// (
///     name: "my-set",
///     precision: 0.04,
///     mirror: false,             // also allow reflections about the chord (default false)
///     source: MinJerk(
///         straight: true,        // include the straight line (default true)
///         via_points: [(x: 0.5, y: 0.3), (x: 0.4, y: -0.2, t: 0.45)],
///         grid: (x: [0.3, 0.7], y: [0.15]),
///     ),
/// )
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum MinJerkSource {
    /// Minimum-jerk via-point curves (the paper's Appendix A).
    MinJerk {
        /// Whether the straight line (via-point (0.5, 0) at t = 0.5) is the first primitive.
        #[serde(default = "default_true")]
        straight: bool,
        /// Explicit via-points `(x: 0.5, y: 0.3[, z: 0.1][, t: 0.45])`.
        #[serde(default)]
        via_points: Vec<ViaPoint>,
        /// A grid of via-points `(x: [...], y: [...][, t: 0.5])`, every combination, added after
        /// the explicit ones.
        #[serde(
            default,
            with = "decomp_core::bare",
            skip_serializing_if = "Option::is_none"
        )]
        grid: Option<ViaGrid>,
    },
}

/// Everything a minimum-jerk set is built from, every default resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct MinJerkSpec {
    /// The set's name.
    pub name: String,
    /// Brush width as a fraction of the drawing area (Section II-B).
    pub precision: f64,
    /// Whether the straight line (via-point (0.5, 0) at t = 0.5) is the first primitive.
    pub straight: bool,
    /// Whether mirror images about the chord are members too.
    pub mirror: bool,
    /// Explicit via-points.
    pub via_points: Vec<ViaPoint>,
    /// A grid of via-points, added after the explicit ones.
    pub grid: Option<ViaGrid>,
}

impl MinJerkSpec {
    /// The set a description in the one format asks for; a set without a name is called
    /// `default_name`, one without a precision gets [`decomp_core::DEFAULT_PRECISION`].
    pub fn from_set_spec(spec: &SetSpec<MinJerkSource>, default_name: &str) -> Self {
        let MinJerkSource::MinJerk {
            straight,
            via_points,
            grid,
        } = &spec.source;
        MinJerkSpec {
            name: spec.name.clone().unwrap_or_else(|| default_name.into()),
            precision: spec.precision_or_default(),
            straight: *straight,
            mirror: spec.mirror.unwrap_or(false),
            via_points: via_points.clone(),
            grid: grid.clone(),
        }
    }
}

/// A set of minimum-jerk via-point primitives (the paper's Appendix A).
///
/// ```
/// use decomp_core::PrimitiveSource;
/// let set = primitives_minjerk::builtin("minjerk-7")?;
/// assert_eq!((set.len(), set.precision()), (7, 0.05));
/// assert_eq!(set.primitive_name(0), "straight");
/// let custom = primitives_minjerk::MinJerkSet::from_ron_str(
///     r#"(name: "two", precision: 0.1, source: MinJerk(via_points: [(x: 0.5, y: 0.2)]))"#)?;
/// assert_eq!(custom.primitive_name(1), "via(0.50,+0.20)");
/// # Ok::<(), primitives_minjerk::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MinJerkSet {
    name: String,
    precision: f64,
    mirror: bool,
    dim: usize,
    curves: Vec<MinJerkCurve>,
    names: Vec<String>,
}

fn via_name(v: &ViaPoint) -> String {
    let mut s = format!("via({:.2},{:+.2}", v.x, v.y);
    if v.z != 0.0 {
        s += &format!(",{:+.2}", v.z);
    }
    s.push(')');
    if v.t != 0.5 {
        s += &format!("@{:.2}", v.t);
    }
    s
}

impl MinJerkSet {
    /// Builds the set a description asks for.
    pub fn from_spec(spec: &MinJerkSpec) -> Result<Self> {
        let invalid = |message: String| Error::InvalidSpec {
            set: spec.name.clone(),
            message,
        };
        let count = usize::from(spec.straight)
            .saturating_add(spec.via_points.len())
            .saturating_add(
                spec.grid
                    .as_ref()
                    .map_or(0, |g| g.x.len().saturating_mul(g.y.len())),
            );
        if count > decomp_core::MAX_PRIMITIVES {
            return Err(invalid(format!(
                "{count} primitives: a set has at most {}",
                decomp_core::MAX_PRIMITIVES
            )));
        }
        let mut vias = Vec::new();
        if spec.straight {
            vias.push(ViaPoint {
                x: 0.5,
                y: 0.0,
                z: 0.0,
                t: 0.5,
            });
        }
        vias.extend(spec.via_points.iter().copied());
        if let Some(g) = &spec.grid {
            for &x in &g.x {
                for &y in &g.y {
                    vias.push(ViaPoint {
                        x,
                        y,
                        z: 0.0,
                        t: g.t,
                    });
                }
            }
        }
        if vias.is_empty() {
            return Err(invalid(
                "no primitives: give via_points, a grid or straight: true".into(),
            ));
        }
        let mut curves = Vec::with_capacity(vias.len());
        let mut names: Vec<String> = Vec::with_capacity(vias.len());
        for (i, v) in vias.iter().enumerate() {
            let curve = MinJerkCurve::new(Vec3::new(v.x, v.y, v.z), v.t).map_err(|e| match e {
                Error::InvalidSpec { message, .. } => invalid(format!("via-point {i}: {message}")),
                other => other,
            })?;
            let name = if spec.straight && i == 0 {
                "straight".to_string()
            } else {
                via_name(v)
            };
            if names.contains(&name) {
                return Err(invalid(format!("via-point {i} repeats `{name}`")));
            }
            names.push(name);
            curves.push(curve);
        }
        let dim = if vias.iter().any(|v| v.z != 0.0) {
            3
        } else {
            2
        };
        let set = MinJerkSet {
            name: spec.name.clone(),
            precision: spec.precision,
            mirror: spec.mirror,
            dim,
            curves,
            names,
        };
        set.validate()?;
        Ok(set)
    }

    /// Parses a description in the one set format ([`SetSpec`] with a [`MinJerkSource`]) and
    /// builds the set; a set without a name is called `minjerk`.
    pub fn from_ron_str(text: &str) -> Result<Self> {
        let spec = SetSpec::<MinJerkSource>::from_ron_str(text)?;
        Self::from_spec(&MinJerkSpec::from_set_spec(&spec, "minjerk"))
    }

    /// Reads and builds the set described in a RON file.
    pub fn from_ron_file(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_ron_str(&text)
    }

    /// The curves, in order.
    pub fn curves(&self) -> &[MinJerkCurve] {
        &self.curves
    }
}

impl PrimitiveSource for MinJerkSet {
    fn name(&self) -> &str {
        &self.name
    }

    fn precision(&self) -> f64 {
        self.precision
    }

    fn len(&self) -> usize {
        self.curves.len()
    }

    fn primitive_name(&self, index: usize) -> &str {
        &self.names[index]
    }

    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let c = &self.curves[index];
        for (o, &t) in out.iter_mut().zip(s) {
            // The ends are exact by construction; snap them so rounding never shows.
            *o = if t <= 0.0 {
                Vec3::zeros()
            } else if t >= 1.0 {
                Vec3::x()
            } else {
                c.position_fast(t)
            };
        }
    }

    fn dim(&self) -> usize {
        self.dim
    }

    fn allows_mirror(&self) -> bool {
        self.mirror
    }
}
