//! The older set dialects, read through one conversion into the one format ([`SetSpec`]):
//! `MinJerkSpec(...)` (or the same fields unnamed, without a `source`) and `DmpSet(...)`.

use std::fmt;
use std::path::PathBuf;

use primitives_dmp::DmpSource;
use primitives_minjerk::{ViaGrid, ViaPoint};
use serde::Deserialize;

use crate::{Result, SetSpec, Source};

/// An older way of writing a set file, still read (as the one format it converts to).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Dialect {
    /// `MinJerkSpec(name, precision, straight, mirror, via_points, grid: Some(...))`, the
    /// minimum-jerk files before the one format (also with the top-level name left out).
    MinJerkSpec,
    /// `DmpSet(name, precision, mirror, source: Weights | Demonstrations | Imitate)`, what
    /// `decomp dmp learn` wrote before the one format.
    DmpSet,
}

impl fmt::Display for Dialect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Dialect::MinJerkSpec => "MinJerkSpec(...)",
            Dialect::DmpSet => "DmpSet(...)",
        })
    }
}

/// What a loader tells its user without failing: a set file written in an older dialect.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Note {
    /// The file.
    pub path: PathBuf,
    /// Its dialect.
    pub dialect: Dialect,
}

impl fmt::Display for Note {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = self.path.display();
        write!(
            f,
            "{path} is written in the older {} format; it reads as before, and \
             `decomp sets convert {path} --out NEW.ron` rewrites it in the one format (docs/sets.md)",
            self.dialect
        )
    }
}

/// A set description in the one format or an older dialect: the description in the one format,
/// and the dialect it was written in (`None` for the one format).
///
/// The conversion keeps every reading: a `MinJerkSpec` becomes a `MinJerk` source with its name,
/// precision and mirror flag; a `DmpSet` a `Dmp` source, named `dmp` when it named nothing and
/// imitates nothing (that dialect's default; the one format names such a set after its file).
///
/// ```
/// use primitives_learned::{read_description, Dialect};
/// let (spec, dialect) = read_description("MinJerkSpec(name: \"m\", precision: 0.05, via_points: [(x: 0.5, y: 0.2)])")?;
/// assert_eq!((spec.name.as_deref(), dialect), (Some("m"), Some(Dialect::MinJerkSpec)));
/// assert!(spec.to_ron().contains("source: MinJerk("));
/// let (_, dialect) = read_description("(source: MinJerk())")?;
/// assert_eq!(dialect, None);
/// # Ok::<(), primitives_learned::Error>(())
/// ```
pub fn read_description(text: &str) -> Result<(SetSpec, Option<Dialect>)> {
    match crate::top_level_name(text) {
        Some("MinJerkSpec") => return Ok((minjerk(text)?, Some(Dialect::MinJerkSpec))),
        Some("DmpSet") => return Ok((dmp(text)?, Some(Dialect::DmpSet))),
        _ => {}
    }
    match SetSpec::from_ron_str(text) {
        Ok(spec) => Ok((spec, None)),
        // An unnamed description without a source is the older minimum-jerk form; if it is not
        // that either, the one format's error says more.
        Err(e) if !text.contains("source") => minjerk(text)
            .map(|spec| (spec, Some(Dialect::MinJerkSpec)))
            .map_err(|_| e.into()),
        Err(e) => Err(e.into()),
    }
}

/// The older minimum-jerk form.
#[derive(Deserialize)]
#[serde(rename = "MinJerkSpec", deny_unknown_fields)]
struct OldMinJerk {
    name: String,
    precision: f64,
    #[serde(default = "yes")]
    straight: bool,
    #[serde(default)]
    mirror: bool,
    #[serde(default)]
    via_points: Vec<ViaPoint>,
    #[serde(default)]
    grid: Option<ViaGrid>,
}

fn yes() -> bool {
    true
}

fn minjerk(text: &str) -> Result<SetSpec> {
    let old: OldMinJerk = decomp_core::parse_ron(text)?;
    Ok(SetSpec {
        name: Some(old.name),
        precision: Some(old.precision),
        mirror: Some(old.mirror),
        source: Source::MinJerk {
            straight: old.straight,
            via_points: old.via_points,
            grid: old.grid,
        },
    })
}

/// The older DMP form.
#[derive(Deserialize)]
#[serde(rename = "DmpSet", deny_unknown_fields)]
struct OldDmp {
    #[serde(default, with = "decomp_core::bare")]
    name: Option<String>,
    #[serde(default, deserialize_with = "decomp_core::bare::positive")]
    precision: Option<f64>,
    #[serde(default, with = "decomp_core::bare")]
    mirror: Option<bool>,
    source: DmpSource,
}

fn dmp(text: &str) -> Result<SetSpec> {
    let old: OldDmp = decomp_core::parse_ron(text)?;
    let name = match (&old.name, &old.source) {
        (None, DmpSource::Imitate { .. }) => None,
        (None, _) => Some("dmp".to_string()),
        (Some(name), _) => Some(name.clone()),
    };
    Ok(SetSpec {
        name,
        precision: old.precision,
        mirror: old.mirror,
        source: Source::Dmp(old.source),
    })
}
