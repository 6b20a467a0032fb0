//! Choosing primitive sets by name or file, and the `sets` commands.

use std::path::Path;

use decomp_core::PrimitiveSource;
use primitives_minjerk::{BUILTIN, MinJerkSet};
use serde::Serialize;

use crate::error::{CliError, CliResult};

/// A primitive set chosen on the command line.
pub type BoxedSet = Box<dyn PrimitiveSource + Send + Sync>;

/// A built-in set by name, or a set described in a RON file.
pub fn resolve(name_or_path: &str) -> CliResult<BoxedSet> {
    if let Ok(set) = primitives_minjerk::builtin(name_or_path) {
        return Ok(Box::new(set));
    }
    let path = Path::new(name_or_path);
    if !path.exists() {
        let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
        return Err(CliError::input(format!(
            "no primitive set `{name_or_path}`: neither a built-in set nor a file"
        ))
        .hint(format!(
            "built-in sets: {}; or give the path of a .ron file",
            names.join(", ")
        )));
    }
    let set = MinJerkSet::from_ron_file(path).map_err(|e| CliError::in_file(path, e))?;
    Ok(Box::new(set))
}

/// `decomp sets list`: one line per built-in set.
pub fn list() -> CliResult<String> {
    let mut out = String::new();
    for (name, _) in BUILTIN {
        let set = resolve(name)?;
        out += &format!(
            "{:<12} {:>3} primitives  precision {:<6} {}D\n",
            name,
            set.len(),
            set.precision(),
            set.dim()
        );
    }
    out += "Any other set: give the path of a RON file (see primitives-minjerk/sets/*.ron).\n";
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
