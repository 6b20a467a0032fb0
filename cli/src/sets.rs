//! Choosing primitive sets by name or file, and the `sets` commands.

use std::path::Path;

use decomp_core::PrimitiveSource;
use primitives_dmp::DmpSetSpec;
use primitives_minjerk::{BUILTIN, MinJerkSet};
use serde::Serialize;

use crate::error::{CliError, CliResult};
use crate::io::read_text;

/// A primitive set chosen on the command line.
pub type BoxedSet = Box<dyn PrimitiveSource + Send + Sync>;

/// How deep set files may imitate each other (a file imitating itself would never end).
const MAX_NESTING: usize = 8;

/// A built-in set by name, or a set described in a RON file: a minimum-jerk description
/// (`MinJerkSpec(...)` or unnamed) or a DMP set (`DmpSet(...)`), told apart by the top-level name.
pub fn resolve(name_or_path: &str) -> CliResult<BoxedSet> {
    resolve_at(name_or_path, Path::new(""), 0)
}

/// [`resolve`] for a name written in a set file in `base`, `depth` files deep.
fn resolve_at(name_or_path: &str, base: &Path, depth: usize) -> CliResult<BoxedSet> {
    if let Ok(set) = primitives_minjerk::builtin(name_or_path) {
        return Ok(Box::new(set));
    }
    let path = base.join(name_or_path);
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
    let text = read_text(&path)?;
    if top_level_name(&text) == Some("DmpSet") {
        if depth >= MAX_NESTING {
            return Err(CliError::in_file(
                &path,
                format!("sets imitate each other more than {MAX_NESTING} files deep (a cycle?)"),
            ));
        }
        let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let imitate = |name: &str, folder: &Path| {
            resolve_at(name, folder, depth + 1).map_err(|e| e.to_string())
        };
        let set = DmpSetSpec::from_ron_str(&text)
            .and_then(|spec| spec.build(&dir, Some(&imitate)))
            .map_err(|e| CliError::in_file(&path, e))?;
        return Ok(Box::new(set));
    }
    let set = MinJerkSet::from_ron_str(&text).map_err(|e| CliError::in_file(&path, e))?;
    Ok(Box::new(set))
}

/// The name before the first `(` of a RON text (`MinJerkSpec`, `DmpSet`), after a byte-order
/// mark, white space, comments and `#![...]` attributes; `None` for an unnamed struct.
pub fn top_level_name(text: &str) -> Option<&str> {
    let mut rest = text.strip_prefix('\u{feff}').unwrap_or(text);
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("//") {
            rest = r.split_once('\n').map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix("/*") {
            rest = r.split_once("*/").map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix("#!") {
            rest = r.split_once(']').map_or("", |(_, r)| r);
        } else {
            break;
        }
    }
    let end = rest
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(rest.len());
    let (name, after) = rest.split_at(end);
    (!name.is_empty() && after.trim_start().starts_with('(')).then_some(name)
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
    out += "Any other set: give the path of a RON file - a minimum-jerk set (see \
            primitives-minjerk/sets/*.ron) or a DMP set (DmpSet(...), e.g. from `decomp dmp learn`).\n";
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

#[cfg(test)]
mod tests {
    use super::top_level_name;

    #[test]
    fn top_level_names() {
        assert_eq!(top_level_name("DmpSet(name: \"x\")"), Some("DmpSet"));
        assert_eq!(
            top_level_name(
                "\u{feff}// a set\n/* more */\n#![enable(implicit_some)]\n MinJerkSpec ("
            ),
            Some("MinJerkSpec")
        );
        assert_eq!(top_level_name("(name: \"x\")"), None);
        assert_eq!(top_level_name("DmpSet"), None);
        assert_eq!(top_level_name(""), None);
        assert_eq!(top_level_name("/* never closed"), None);
    }
}
