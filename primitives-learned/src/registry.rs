//! [`Registry`]: every set - built-in names and RON files of every kind - behind one call.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use decomp_core::{PrimitiveSource, Trajectory};
use primitives_dmp::{DmpConfig, DmpSet, DmpSetSource, Learner, Method, ResolveError, Resolver};
use primitives_minjerk::{MinJerkSet, MinJerkSource, MinJerkSpec};

use crate::dialect::{Note, read_description};
use crate::spec::{SetSpec, Source};
use crate::{Error, Result, SampledSet};

/// A primitive set chosen at run time.
pub type BoxedSet = Box<dyn PrimitiveSource + Send + Sync>;

/// How deep set files may name each other (a chain of files, each imitating the next).
pub const MAX_NESTING: usize = 8;

/// Basis functions of the built-in DMP imitations.
const BUILTIN_DMP_BASIS: usize = 30;

/// Prefix of the built-in DMP imitations' names (`dmp-minjerk-7`).
const DMP_PREFIX: &str = "dmp-";

/// The built-in sets, in order: the paper's minimum-jerk sets (`primitives_minjerk::BUILTIN`, the
/// one list) and their imitations by DMPs with 30 basis functions (`dmp-` before each name).
///
/// ```
/// assert_eq!(primitives_learned::builtin_names(), ["minjerk-7", "minjerk-51", "dmp-minjerk-7", "dmp-minjerk-51"]);
/// ```
pub fn builtin_names() -> Vec<String> {
    let minjerk = primitives_minjerk::BUILTIN.iter().map(|(name, _)| *name);
    minjerk
        .clone()
        .map(str::to_string)
        .chain(minjerk.map(|name| format!("{DMP_PREFIX}{name}")))
        .collect()
}

/// Whether `name` is a built-in set's name.
pub fn is_builtin(name: &str) -> bool {
    let minjerk = |n: &str| primitives_minjerk::BUILTIN.iter().any(|(b, _)| *b == n);
    minjerk(name) || name.strip_prefix(DMP_PREFIX).is_some_and(minjerk)
}

/// Where a registry sends its [`Note`]s.
type NoteSink = Arc<dyn Fn(&Note) + Send + Sync>;

/// Resolves set names and set files. Built-in names come first; anything else is a path to a RON
/// file in the one format of [`SetSpec`] (`(name: ..., source: ...)`). Files in the older
/// dialects (`MinJerkSpec(...)`, `DmpSet(...)`) read as before, through one conversion
/// ([`read_description`]), and are reported to [`Registry::on_note`].
///
/// A file that names a plugin is refused unless plugins are allowed
/// ([`Registry::allow_plugins`]): a set file downloaded from elsewhere must not run code by
/// itself. Files that name each other in a cycle are refused ([`Error::Cycle`]), found by their
/// resolved paths.
///
/// ```
/// use decomp_core::PrimitiveSource;
/// let registry = primitives_learned::Registry::new();
/// let set = registry.resolve("minjerk-7")?;
/// assert_eq!((set.len(), set.precision()), (7, 0.05));
/// let arcs = registry.from_ron_str(
///     "(name: \"arc\", source: Sampled(primitives: [(name: \"a\", points: [(0.0, 0.0), (0.3, 0.2), (0.7, 0.2), (1.0, 0.0)])]))",
///     ".".as_ref(),
/// )?;
/// assert_eq!((arcs.name(), arcs.precision()), ("arc", 0.025));
/// # Ok::<(), primitives_learned::Error>(())
/// ```
#[derive(Clone, Default)]
pub struct Registry {
    allow_plugins: bool,
    on_note: Option<NoteSink>,
}

impl std::fmt::Debug for Registry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Registry")
            .field("allow_plugins", &self.allow_plugins)
            .field("on_note", &self.on_note.is_some())
            .finish()
    }
}

impl Registry {
    /// A registry of the built-in sets; plugins refused.
    pub fn new() -> Self {
        Registry::default()
    }

    /// Whether set files may load plugins (shared libraries that run arbitrary code).
    pub fn allow_plugins(mut self, allow: bool) -> Self {
        self.allow_plugins = allow;
        self
    }

    /// Whether plugins are allowed.
    pub fn plugins_allowed(&self) -> bool {
        self.allow_plugins
    }

    /// Calls `f` with each [`Note`] while loading (a file in an older dialect); without it,
    /// notes are dropped.
    pub fn on_note(mut self, f: impl Fn(&Note) + Send + Sync + 'static) -> Self {
        self.on_note = Some(Arc::new(f));
        self
    }

    /// The built-in set called `name`, if any ([`builtin_names`]).
    pub fn builtin(&self, name: &str) -> Option<Result<BoxedSet>> {
        if !is_builtin(name) {
            return None;
        }
        Some(match name.strip_prefix(DMP_PREFIX) {
            Some(imitated) if is_builtin(imitated) => (|| {
                let source = primitives_minjerk::builtin(imitated)?;
                let learner =
                    Learner::new(DmpConfig::with_basis(BUILTIN_DMP_BASIS), Method::Positions)?;
                let set: BoxedSet = Box::new(DmpSet::imitate(&source, &learner)?);
                Ok(set)
            })(),
            _ => primitives_minjerk::builtin(name)
                .map(|s| -> BoxedSet { Box::new(s) })
                .map_err(Into::into),
        })
    }

    /// A built-in name, or the path of a set file.
    pub fn resolve(&self, name_or_path: &str) -> Result<BoxedSet> {
        self.resolve_at(name_or_path, Path::new(""), &[])
            .map_err(collapse_cycle)
    }

    /// [`Registry::resolve`] for a name written in a set file in folder `base`; `chain` holds
    /// the resolved paths of the files being loaded, outermost first.
    fn resolve_at(&self, name_or_path: &str, base: &Path, chain: &[PathBuf]) -> Result<BoxedSet> {
        if let Some(set) = self.builtin(name_or_path) {
            return set;
        }
        let path = base.join(name_or_path);
        if !path.is_file() {
            return Err(Error::UnknownSet {
                name: name_or_path.to_string(),
                builtins: builtin_names().join(", "),
            });
        }
        self.load_file_at(&path, chain)
    }

    /// Reads and builds the set described in `path`.
    pub fn load_file(&self, path: &Path) -> Result<BoxedSet> {
        self.load_file_at(path, &[]).map_err(collapse_cycle)
    }

    fn load_file_at(&self, path: &Path, chain: &[PathBuf]) -> Result<BoxedSet> {
        let resolved = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        if chain.contains(&resolved) {
            let mut files: Vec<String> = chain.iter().map(|p| p.display().to_string()).collect();
            files.push(resolved.display().to_string());
            return Err(Error::Cycle { files });
        }
        if chain.len() >= MAX_NESTING {
            return Err(Error::TooDeep(MAX_NESTING).in_file(path));
        }
        let mut chain = chain.to_vec();
        chain.push(resolved);
        let text =
            std::fs::read_to_string(path).map_err(|e| Error::Io(e.to_string()).in_file(path))?;
        let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "set".into());
        let built = read_description(&text).and_then(|(spec, dialect)| {
            if let (Some(dialect), Some(f)) = (dialect, &self.on_note) {
                f(&Note {
                    path: path.to_path_buf(),
                    dialect,
                });
            }
            self.build_at(&spec, &base, &stem, &chain)
        });
        built.map_err(|e| match e {
            // Errors in files the description names carry their own path already, and a cycle
            // names every file of it.
            e @ (Error::InFile { .. } | Error::Cycle { .. }) => e,
            e => e.in_file(path),
        })
    }

    /// Builds the set a description describes (in the one format or an older dialect); files it
    /// names are found relative to `base`.
    pub fn from_ron_str(&self, text: &str, base: &Path) -> Result<BoxedSet> {
        let (spec, _) = read_description(text)?;
        self.build_at(&spec, base, "set", &[])
            .map_err(collapse_cycle)
    }

    /// Builds a parsed description; files it names are found relative to `base`, and a set without
    /// a name is called `default_name`.
    pub fn build(&self, spec: &SetSpec, base: &Path, default_name: &str) -> Result<BoxedSet> {
        self.build_at(spec, base, default_name, &[])
            .map_err(collapse_cycle)
    }

    fn build_at(
        &self,
        spec: &SetSpec,
        base: &Path,
        default_name: &str,
        chain: &[PathBuf],
    ) -> Result<BoxedSet> {
        let name = spec
            .name
            .clone()
            .unwrap_or_else(|| default_name.to_string());
        let precision = spec.precision_or_default();
        let mirror = spec.mirror.unwrap_or(false);
        Ok(match &spec.source {
            Source::MinJerk {
                straight,
                via_points,
                grid,
            } => {
                let minjerk = spec.with_source(MinJerkSource::MinJerk {
                    straight: *straight,
                    via_points: via_points.clone(),
                    grid: grid.clone(),
                });
                Box::new(MinJerkSet::from_spec(&MinJerkSpec::from_set_spec(
                    &minjerk,
                    default_name,
                ))?)
            }
            Source::Dmp(source) => {
                let dmp = spec.with_source(DmpSetSource::Dmp(source.clone()));
                let resolver = DmpResolver {
                    registry: self,
                    chain,
                };
                let mut set = DmpSet::from_spec(&dmp, base, &resolver)?;
                if spec.name.is_none()
                    && !matches!(source, primitives_dmp::DmpSource::Imitate { .. })
                {
                    set = set.with_name(name);
                }
                Box::new(set)
            }
            Source::Sampled {
                normalized,
                primitives,
            } => {
                let mut named = Vec::with_capacity(primitives.len());
                let mut dim = None;
                for e in primitives {
                    let (d, points) = match (&e.points, &e.file) {
                        (Some(p), _) => (p.dim, p.points.clone()),
                        (None, Some(file)) => {
                            // The same single-stroke reader as DMP demonstration files.
                            let path = base.join(file);
                            let t =
                                read_one_stroke(&path).map_err(|message| Error::InvalidSet {
                                    set: name.clone(),
                                    message: format!("{}: {message}", path.display()),
                                })?;
                            (t.dim(), t.points().to_vec())
                        }
                        (None, None) => {
                            return Err(Error::InvalidSet {
                                set: name,
                                message: format!("primitive `{}` needs points or a file", e.name),
                            });
                        }
                    };
                    if *dim.get_or_insert(d) != d {
                        return Err(Error::InvalidSet {
                            set: name,
                            message: format!(
                                "primitive `{}` is {d}D, the first is {}D",
                                e.name,
                                dim.unwrap_or(d)
                            ),
                        });
                    }
                    named.push((e.name.clone(), points));
                }
                Box::new(
                    SampledSet::new(name, precision, dim.unwrap_or(2), named, *normalized)?
                        .with_mirror(mirror),
                )
            }
            Source::Plugin { path, config } => {
                let library: PathBuf = base.join(path);
                if !self.allow_plugins {
                    return Err(Error::Plugin {
                        plugin: library.display().to_string(),
                        message:
                            "the set file names a plugin, which runs code of its own; refused \
                                  because plugins are not allowed (pass --allow-plugins, or \
                                  Registry::allow_plugins(true), if you trust this library)"
                                .into(),
                    });
                }
                #[cfg(feature = "plugins")]
                {
                    crate::plugin::load(
                        &library,
                        config,
                        spec.name.as_deref().unwrap_or(""),
                        spec.precision,
                        spec.mirror,
                    )?
                }
                #[cfg(not(feature = "plugins"))]
                {
                    let _ = config;
                    return Err(Error::Plugin {
                        plugin: library.display().to_string(),
                        message: "this build of decomp has no plugin loader (it was built \
                                  without the `plugins` feature of primitives-learned)"
                            .into(),
                    });
                }
            }
        })
    }
}

/// A cycle found deep inside `e` (handed through DMP imitations and files), reported alone: it
/// names every file of the cycle.
fn collapse_cycle(e: Error) -> Error {
    fn find(e: &Error) -> Option<&Error> {
        match e {
            Error::Cycle { .. } => Some(e),
            Error::InFile { source, .. } => find(source),
            Error::Dmp(primitives_dmp::Error::Imitate { source, .. }) => {
                source.downcast_ref::<Error>().and_then(find)
            }
            _ => None,
        }
    }
    find(&e).cloned().unwrap_or(e)
}

/// The name before the first `(` of a RON text (`MinJerkSpec`, `DmpSet`, `Set`), after a
/// byte-order mark, white space, comments and `#![...]` attributes; `None` for an unnamed struct.
///
/// ```
/// use primitives_learned::top_level_name;
/// assert_eq!(top_level_name("// a set\nDmpSet(source: ...)"), Some("DmpSet"));
/// assert_eq!(top_level_name("(name: \"x\")"), None);
/// ```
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

/// What a DMP description names, found by the registry: sets (with the chain of files being
/// loaded, so that cycles are found), demonstrations read with `decomp-io`.
struct DmpResolver<'r> {
    registry: &'r Registry,
    chain: &'r [PathBuf],
}

impl Resolver for DmpResolver<'_> {
    fn set(
        &self,
        name: &str,
        base: &Path,
    ) -> std::result::Result<Box<dyn PrimitiveSource + Send + Sync>, ResolveError> {
        self.registry
            .resolve_at(name, base, self.chain)
            .map_err(|e| ResolveError(Arc::new(e)))
    }

    fn demonstration(&self, path: &Path) -> std::result::Result<Trajectory, ResolveError> {
        read_one_stroke(path).map_err(ResolveError::message)
    }
}

/// The one stroke of the demonstration file `path` (CSV or JSON, as `decomp` reads inputs).
fn read_one_stroke(path: &Path) -> std::result::Result<Trajectory, String> {
    let text = decomp_io::read_text(path).map_err(|e| match e {
        decomp_io::Error::Io { message, .. } => message,
        other => other.to_string(),
    })?;
    let demo = decomp_io::Demonstration::from_text(
        &text,
        &path.display().to_string(),
        &decomp_io::ReadOptions::default(),
    )
    .map_err(|e| e.to_string())?;
    let mut strokes = demo.strokes;
    if strokes.len() != 1 {
        return Err(format!(
            "has {} strokes; one is needed (a primitive is one movement)",
            strokes.len()
        ));
    }
    Ok(strokes.remove(0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A set file naming a plugin: refused unless allowed, and in a build without the loader
    /// refused even when allowed, with the reason.
    #[test]
    fn a_plugin_is_refused_unless_allowed_and_built_in() {
        let text = "(name: \"p\", source: Plugin(path: \"libnone.so\"))";
        let e = Registry::new()
            .from_ron_str(text, Path::new("."))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.contains("--allow-plugins"), "{e}");
        let e = Registry::new()
            .allow_plugins(true)
            .from_ron_str(text, Path::new("."))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        if cfg!(feature = "plugins") {
            assert!(e.contains("no such file"), "{e}");
        } else {
            assert!(e.contains("no plugin loader"), "{e}");
        }
    }
}
