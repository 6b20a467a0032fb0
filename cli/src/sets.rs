//! Choosing primitive sets by name or file, and the `sets` commands.

use std::sync::atomic::{AtomicBool, Ordering};

use decomp_core::PrimitiveSource;
use primitives_learned::{BUILTIN_NAMES, Error, Registry};
use serde::Serialize;

use crate::error::{CliError, CliResult};

/// A primitive set chosen on the command line.
pub type BoxedSet = primitives_learned::BoxedSet;

/// Whether the user passed `--allow-plugins`.
static ALLOW_PLUGINS: AtomicBool = AtomicBool::new(false);

/// Lets set files load plugins from now on (the `--allow-plugins` flag).
pub fn allow_plugins() {
    ALLOW_PLUGINS.store(true, Ordering::Relaxed);
}

/// A built-in set by name, or a set described in a RON file of any kind (the one format of
/// `docs/sets.md`, or `MinJerkSpec(...)` and `DmpSet(...)` files), through the registry of
/// `primitives-learned`.
pub fn resolve(name_or_path: &str) -> CliResult<BoxedSet> {
    Registry::new()
        .allow_plugins(ALLOW_PLUGINS.load(Ordering::Relaxed))
        .resolve(name_or_path)
        .map_err(|e| {
            let hint = match &e {
                Error::UnknownSet { builtins, .. } => Some(format!(
                    "built-in sets: {builtins}; or give the path of a .ron file"
                )),
                Error::InFile { source, .. } if matches!(**source, Error::Plugin { .. }) => Some(
                    "plugins run code of their own: pass --allow-plugins only for libraries you \
                     trust"
                        .to_string(),
                ),
                _ => None,
            };
            let error = CliError::input(e.to_string());
            match hint {
                Some(h) => error.hint(h),
                None => error,
            }
        })
}

/// `decomp sets list`: one line per built-in set.
pub fn list() -> CliResult<String> {
    let mut out = String::new();
    for name in BUILTIN_NAMES {
        let set = resolve(name)?;
        out += &format!(
            "{:<14} {:>3} primitives  precision {:<6} {}D\n",
            name,
            set.len(),
            set.precision(),
            set.dim()
        );
    }
    out += "Any other set: give the path of a RON file (docs/sets.md; examples in sets/): \
            minimum-jerk, DMP (e.g. from `decomp dmp learn`), sampled from data, or a plugin \
            (with --allow-plugins).\n";
    Ok(out)
}

/// The head of `decomp sets show`: name, size, precision, dimension, mirror images.
pub fn describe(set: &dyn PrimitiveSource) -> String {
    format!(
        "{}: {} primitives, precision {} (brush = precision x shortest side of the drawing area), {}D, mirror images {}\n",
        set.name(),
        set.len(),
        set.precision(),
        set.dim(),
        if set.allows_mirror() {
            "allowed"
        } else {
            "not allowed"
        }
    )
}

#[derive(Serialize)]
struct SampledPrimitive {
    name: String,
    points: Vec<Vec<f64>>,
}

#[derive(Serialize)]
struct SampledSet {
    name: String,
    precision: f64,
    primitives: Vec<SampledPrimitive>,
}

/// `decomp sets sample`: every primitive at `samples` uniform parameters, as JSON.
pub fn sample(set: &dyn PrimitiveSource, samples: usize) -> CliResult<String> {
    if samples < 2 {
        return Err(CliError::input(format!(
            "--samples must be at least 2, got {samples}"
        )));
    }
    let dim = set.dim();
    let out = SampledSet {
        name: set.name().to_string(),
        precision: set.precision(),
        primitives: (0..set.len())
            .map(|i| SampledPrimitive {
                name: set.primitive_name(i).to_string(),
                points: set
                    .sample(i, samples)
                    .iter()
                    .map(|p| p.as_slice()[..dim].to_vec())
                    .collect(),
            })
            .collect(),
    };
    serde_json::to_string_pretty(&out)
        .map(|s| s + "\n")
        .map_err(|e| CliError::runtime(e.to_string()))
}
