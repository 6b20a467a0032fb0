//! Choosing primitive sets by name or file, and the `sets` commands.

use decomp_core::PrimitiveSource;
use std::path::Path;

use primitives_learned::{Error, Registry, builtin_names, read_description};
use serde::Serialize;

use crate::error::{CliError, CliResult};

/// A primitive set chosen on the command line.
pub type BoxedSet = primitives_learned::BoxedSet;

/// The registry of `primitives-learned` as the command line uses it: plugins only with
/// `--allow-plugins`, and a note on standard error for each file in an older dialect. Made once
/// in `main` and handed to every command that resolves a set.
pub fn registry(allow_plugins: bool) -> Registry {
    Registry::new()
        .allow_plugins(allow_plugins)
        .on_note(|note| eprintln!("decomp: note: {note}"))
}

/// A built-in set (the paper's sets need no permission and name no file).
pub fn builtin(name: &str) -> CliResult<BoxedSet> {
    resolve(&registry(false), name)
}

/// A built-in set by name, or a set described in a RON file (the one format of `docs/sets.md`;
/// files in the older `MinJerkSpec(...)` and `DmpSet(...)` dialects read alike, with a note).
pub fn resolve(registry: &Registry, name_or_path: &str) -> CliResult<BoxedSet> {
    registry.resolve(name_or_path).map_err(|e| {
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
    for name in builtin_names() {
        let set = builtin(&name)?;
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

/// `decomp sets convert OLD --out NEW`: a set file in an older dialect rewritten in the one
/// format, its leading comments kept. The set is built first, so nothing is written for a file
/// that does not load; a file already in the one format is copied unchanged.
pub fn convert(registry: &Registry, old: &Path, out: &Path) -> CliResult<String> {
    let shown = crate::error::display(old);
    let text =
        std::fs::read_to_string(old).map_err(|e| CliError::input(format!("{shown}: {e}")))?;
    let (spec, dialect) =
        read_description(&text).map_err(|e| CliError::input(format!("{shown}: {e}")))?;
    // Whatever the file names (other sets, demonstrations) must load as well.
    registry
        .clone()
        .on_note(|_| {})
        .load_file(old)
        .map_err(|e| CliError::input(e.to_string()))?;
    let Some(dialect) = dialect else {
        crate::io::write_atomic(out, text.as_bytes())?;
        return Ok(format!(
            "{shown} is already in the one format; copied unchanged to {}\n",
            crate::error::display(out)
        ));
    };
    let body = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let comments: String = body
        .lines()
        .take_while(|l| l.trim_start().starts_with("//"))
        .map(|l| format!("{l}\n"))
        .collect();
    let written = format!(
        "{comments}// Converted from the {dialect} format by `decomp sets convert`.\n{}",
        spec.to_ron()
    );
    crate::io::write_atomic(out, written.as_bytes())?;
    let mut note = format!(
        "{shown} ({dialect}) rewritten in the one format: {}\n",
        crate::error::display(out)
    );
    let folder = |p: &Path| {
        std::fs::canonicalize(
            p.parent()
                .filter(|f| !f.as_os_str().is_empty())
                .unwrap_or(Path::new(".")),
        )
        .ok()
    };
    if folder(old) != folder(out) && text.contains('"') && names_files(&spec) {
        note += "note: the file names other files, relative to its own folder; the new file is in \
                 another folder, so check those paths\n";
    }
    Ok(note)
}

/// Whether a description names other files (demonstrations, sets by path, CSV primitives).
fn names_files(spec: &primitives_learned::SetSpec) -> bool {
    use primitives_dmp::DmpSource;
    use primitives_learned::Source;
    match &spec.source {
        Source::Dmp(DmpSource::Demonstrations { .. }) | Source::Plugin { .. } => true,
        Source::Dmp(DmpSource::Imitate { set, .. }) => !primitives_learned::is_builtin(set),
        Source::Sampled { primitives, .. } => primitives.iter().any(|p| p.file.is_some()),
        _ => false,
    }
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
