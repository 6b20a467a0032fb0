//! The one RON format for every set: [`SetSpec`] and its [`Source`]s.

use decomp_core::Vec3;
use primitives_dmp::DmpSource;
use primitives_minjerk::{ViaGrid, ViaPoint};
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::{SerializeSeq, SerializeTuple, Serializer};
use serde::{Deserialize, Serialize};

use crate::sampled::check_points;

/// A primitive set as written in a RON file, in the one format of every family:
///
/// ```ron
/// (
///     name: "arcs",          // default: the file's stem
///     precision: 0.025,      // brush width / drawing area; default 0.025 (an imitated set's own)
///     mirror: false,         // mirror images about the chord are members too; default false
///     source: Sampled(primitives: [(name: "arc", points: [(0.0, 0.0), (0.5, 0.2), (1.0, 0.0), (1.5, -0.1)])]),
/// )
/// ```
///
/// `source` is one of `MinJerk(...)`, `Dmp(...)`, `Sampled(...)`, `Plugin(...)` ([`Source`];
/// `docs/sets.md` has an example of each). The top-level name `Set` may be written or left out.
/// Unknown fields, wrong types and bad values are errors with line, column and the field
/// ([`decomp_core::SetSpec::from_ron_str`]); [`decomp_core::SetSpec::to_ron`] writes it back.
pub type SetSpec = decomp_core::SetSpec<Source>;

/// Where a [`SetSpec`]'s primitives come from.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub enum Source {
    /// Minimum-jerk via-point curves (the paper's Appendix A; `primitives-minjerk`).
    MinJerk {
        /// Whether the straight line is the first primitive (default true).
        #[serde(default = "yes")]
        straight: bool,
        /// Explicit via-points `(x: 0.5, y: 0.3[, z: 0.1][, t: 0.45])`.
        #[serde(default)]
        via_points: Vec<ViaPoint>,
        /// A grid of via-points `(x: [...], y: [...][, t: 0.5])`, every combination.
        #[serde(
            default,
            with = "decomp_core::bare",
            skip_serializing_if = "Option::is_none"
        )]
        grid: Option<ViaGrid>,
    },
    /// Dynamic Movement Primitives (`primitives-dmp`): `Weights(...)`, `Demonstrations(...)` or
    /// `Imitate(set: "minjerk-51", basis: 30)`.
    Dmp(DmpSource),
    /// Primitives given as points at uniform normalised times.
    Sampled {
        /// Whether the points are already in the chord frame (from (0, 0) to (1, 0)); by default
        /// each primitive is mapped there by its own end points.
        #[serde(default)]
        normalized: bool,
        /// The primitives.
        #[serde(deserialize_with = "unique_names")]
        primitives: Vec<SampledEntry>,
    },
    /// A generator in a shared library (see `docs/sets.md`); runs only when plugins are allowed.
    Plugin {
        /// The library, relative to the description's folder.
        path: String,
        /// Handed to the plugin's constructor.
        #[serde(default)]
        config: String,
    },
}

/// One sampled primitive: its points, or a CSV file of them (relative to the description).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SampledEntry {
    /// The primitive's name.
    pub name: String,
    /// Points `(x, y)` or `(x, y, z)`, at uniform normalised times.
    #[serde(
        default,
        with = "decomp_core::bare",
        skip_serializing_if = "Option::is_none"
    )]
    pub points: Option<Points>,
    /// A CSV file of the points, read as `decomp decompose` reads inputs.
    #[serde(
        default,
        with = "decomp_core::bare",
        skip_serializing_if = "Option::is_none"
    )]
    pub file: Option<String>,
}

/// The points of a sampled primitive, checked as they are read: at least four, all of one
/// dimension (2 or 3), finite, with distinct ends.
#[derive(Debug, Clone, PartialEq)]
pub struct Points {
    /// Dimension, 2 or 3.
    pub dim: usize,
    /// The points (z = 0 in 2D).
    pub points: Vec<Vec3>,
}

/// One point: a tuple or list of 2 or 3 numbers.
struct Point(Vec<f64>);

impl<'de> Deserialize<'de> for Point {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Point;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a point (x, y) or (x, y, z)")
            }
            fn visit_seq<A: SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> std::result::Result<Point, A::Error> {
                let mut v = vec![];
                while let Some(x) = seq.next_element::<f64>()? {
                    v.push(x);
                }
                Ok(Point(v))
            }
        }
        d.deserialize_any(V)
    }
}

impl<'de> Deserialize<'de> for Points {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let raw =
            Vec::<Point>::deserialize(d).map_err(|e| de::Error::custom(format!("points: {e}")))?;
        let dim = raw.first().map_or(2, |p| p.0.len());
        if dim != 2 && dim != 3 {
            return Err(de::Error::custom(format!(
                "points: a point has 2 or 3 coordinates, the first has {dim}"
            )));
        }
        let mut points = Vec::with_capacity(raw.len());
        for (k, p) in raw.iter().enumerate() {
            if p.0.len() != dim {
                return Err(de::Error::custom(format!(
                    "points: point {k} has {} coordinates, the first has {dim}",
                    p.0.len()
                )));
            }
            points.push(Vec3::new(
                p.0[0],
                p.0[1],
                if dim == 3 { p.0[2] } else { 0.0 },
            ));
        }
        // Whether normalised or not, a primitive's ends must differ.
        check_points(dim, &points, false).map_err(|m| de::Error::custom(format!("points: {m}")))?;
        Ok(Points { dim, points })
    }
}

impl Serialize for Points {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        struct Tuple<'a>(&'a [f64]);
        impl Serialize for Tuple<'_> {
            fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
                let mut t = s.serialize_tuple(self.0.len())?;
                for v in self.0 {
                    t.serialize_element(v)?;
                }
                t.end()
            }
        }
        let mut seq = s.serialize_seq(Some(self.points.len()))?;
        for p in &self.points {
            seq.serialize_element(&Tuple(&p.as_slice()[..self.dim]))?;
        }
        seq.end()
    }
}

fn yes() -> bool {
    true
}

fn unique_names<'de, D: Deserializer<'de>>(
    d: D,
) -> std::result::Result<Vec<SampledEntry>, D::Error> {
    let entries = Vec::<SampledEntry>::deserialize(d)?;
    if entries.is_empty() {
        return Err(de::Error::custom("primitives: the set has no primitive"));
    }
    if entries.len() > decomp_core::MAX_PRIMITIVES {
        return Err(de::Error::custom(format!(
            "primitives: {} primitives, a set has at most {}",
            entries.len(),
            decomp_core::MAX_PRIMITIVES
        )));
    }
    let mut seen = std::collections::HashSet::new();
    for (k, e) in entries.iter().enumerate() {
        if e.name.trim().is_empty() {
            return Err(de::Error::custom(format!(
                "primitives: primitive {k} has an empty name"
            )));
        }
        if !seen.insert(e.name.as_str()) {
            return Err(de::Error::custom(format!(
                "primitives: two primitives are called `{}`",
                e.name
            )));
        }
        match (&e.points, &e.file) {
            (Some(_), Some(_)) => {
                return Err(de::Error::custom(format!(
                    "primitives: `{}` has both points and a file; give one",
                    e.name
                )));
            }
            (None, None) => {
                return Err(de::Error::custom(format!(
                    "primitives: `{}` needs points or a file",
                    e.name
                )));
            }
            _ => {}
        }
    }
    Ok(entries)
}
