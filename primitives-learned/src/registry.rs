//! [`Registry`]: every set - built-in names and RON files of every kind - behind one call.

use std::path::{Path, PathBuf};

use decomp_core::{PrimitiveSource, Trajectory};
use primitives_dmp::{DmpConfig, DmpSet, DmpSetSpec, Learner, Method};
use primitives_minjerk::{MinJerkSet, MinJerkSpec};

use crate::spec::{DEFAULT_PRECISION, SetSpec, Source};
use crate::{Error, Result, SampledSet};

/// A primitive set chosen at run time.
pub type BoxedSet = Box<dyn PrimitiveSource + Send + Sync>;

/// How deep set files may name each other (a file imitating itself would never end).
pub const MAX_NESTING: usize = 8;

/// Basis functions of the built-in DMP imitations.
const BUILTIN_DMP_BASIS: usize = 30;

/// The built-in sets: the paper's minimum-jerk sets and their DMP imitations.
pub const BUILTIN_NAMES: [&str; 4] = ["minjerk-7", "minjerk-51", "dmp-minjerk-7", "dmp-minjerk-51"];

/// Resolves set names and set files. Built-in names come first; anything else is a path to a RON
/// file: the one format of [`SetSpec`] (`(name: ..., source: ...)`), or the older
/// `MinJerkSpec(...)` and `DmpSet(...)` files, told apart by their top-level name.
///
/// A file that names a plugin is refused unless plugins are allowed
/// ([`Registry::allow_plugins`]): a set file downloaded from elsewhere must not run code by
/// itself.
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
#[derive(Debug, Clone, Default)]
pub struct Registry {
    allow_plugins: bool,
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

    /// The built-in set called `name`, if any.
    pub fn builtin(&self, name: &str) -> Option<Result<BoxedSet>> {
        let boxed = |s: MinJerkSet| -> BoxedSet { Box::new(s) };
        match name {
            "minjerk-7" | "minjerk-51" => Some(
                primitives_minjerk::builtin(name)
                    .map(boxed)
                    .map_err(Into::into),
            ),
            "dmp-minjerk-7" | "dmp-minjerk-51" => Some((|| {
                let source = primitives_minjerk::builtin(&name[4..])?;
                let learner =
                    Learner::new(DmpConfig::with_basis(BUILTIN_DMP_BASIS), Method::Positions)?;
                let set: BoxedSet = Box::new(DmpSet::imitate(&source, &learner)?);
                Ok(set)
            })()),
            _ => None,
        }
    }

    /// A built-in name, or the path of a set file.
    pub fn resolve(&self, name_or_path: &str) -> Result<BoxedSet> {
        self.resolve_at(name_or_path, Path::new(""), 0)
    }

    /// [`Registry::resolve`] for a name written in a set file in folder `base`, `depth` files
    /// deep.
    fn resolve_at(&self, name_or_path: &str, base: &Path, depth: usize) -> Result<BoxedSet> {
        if let Some(set) = self.builtin(name_or_path) {
            return set;
        }
        let path = base.join(name_or_path);
        if !path.is_file() {
            return Err(Error::UnknownSet {
                name: name_or_path.to_string(),
                builtins: BUILTIN_NAMES.join(", "),
            });
        }
        if depth >= MAX_NESTING {
            return Err(Error::TooDeep(MAX_NESTING).in_file(&path));
        }
        self.load_file_at(&path, depth)
    }

    /// Reads and builds the set described in `path`.
    pub fn load_file(&self, path: &Path) -> Result<BoxedSet> {
        self.load_file_at(path, 0)
    }

    fn load_file_at(&self, path: &Path, depth: usize) -> Result<BoxedSet> {
        let text =
            std::fs::read_to_string(path).map_err(|e| Error::Io(e.to_string()).in_file(path))?;
        let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "set".into());
        self.parse(&text, &base, &stem, depth).map_err(|e| match e {
            // A cycle is reported once, at the first file, not once per file of the chain.
            e if too_deep(&e) => Error::TooDeep(MAX_NESTING).in_file(path),
            // Errors in files the description names carry their own path already.
            e @ Error::InFile { .. } => e,
            e => e.in_file(path),
        })
    }

    /// Builds the set a description describes; files it names are found relative to `base`.
    pub fn from_ron_str(&self, text: &str, base: &Path) -> Result<BoxedSet> {
        self.parse(text, base, "set", 0)
    }

    fn parse(&self, text: &str, base: &Path, default_name: &str, depth: usize) -> Result<BoxedSet> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        match top_level_name(text) {
            Some("MinJerkSpec") => return Ok(Box::new(MinJerkSet::from_ron_str(text)?)),
            Some("DmpSet") => {
                let spec = DmpSetSpec::from_ron_str(text)?;
                return Ok(Box::new(self.build_dmp(spec, base, depth)?));
            }
            _ => {}
        }
        match SetSpec::from_ron_str(text) {
            Ok(spec) => self.build_at(&spec, base, default_name, depth),
            // An unnamed description without a source is the older minimum-jerk form.
            Err(e) if !text.contains("source") => match MinJerkSet::from_ron_str(text) {
                Ok(set) => Ok(Box::new(set)),
                Err(_) => Err(e),
            },
            Err(e) => Err(e),
        }
    }

    fn build_dmp(&self, spec: DmpSetSpec, base: &Path, depth: usize) -> Result<DmpSet> {
        Ok(spec.build(
            base,
            &DmpResolver {
                registry: self,
                depth,
            },
        )?)
    }

    /// Builds a parsed description; files it names are found relative to `base`, and a set without
    /// a name is called `default_name`.
    pub fn build(&self, spec: &SetSpec, base: &Path, default_name: &str) -> Result<BoxedSet> {
        self.build_at(spec, base, default_name, 0)
    }

    fn build_at(
        &self,
        spec: &SetSpec,
        base: &Path,
        default_name: &str,
        depth: usize,
    ) -> Result<BoxedSet> {
        let name = spec
            .name
            .clone()
            .unwrap_or_else(|| default_name.to_string());
        let precision = spec.precision.unwrap_or(DEFAULT_PRECISION);
        let mirror = spec.mirror.unwrap_or(false);
        Ok(match &spec.source {
            Source::MinJerk {
                straight,
                via_points,
                grid,
            } => Box::new(MinJerkSet::from_spec(&MinJerkSpec {
                name,
                precision,
                straight: *straight,
                mirror,
                via_points: via_points.clone(),
                grid: grid.clone(),
            })?),
            Source::Dmp(source) => {
                let dmp = DmpSetSpec {
                    name: spec.name.clone(),
                    precision: spec.precision,
                    mirror: spec.mirror,
                    source: source.clone(),
                };
                let mut set = self.build_dmp(dmp, base, depth)?;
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
                crate::plugin::load(
                    &library,
                    config,
                    spec.name.as_deref().unwrap_or(""),
                    spec.precision,
                    spec.mirror,
                )?
            }
        })
    }
}

/// Whether `e` says that set files name each other too deep (directly, in a file, or handed
/// through a DMP set's imitation).
fn too_deep(e: &Error) -> bool {
    match e {
        Error::TooDeep(_) => true,
        Error::InFile { source, .. } => too_deep(source),
        Error::Dmp(primitives_dmp::Error::Imitate { message, .. }) => {
            *message == Error::TooDeep(MAX_NESTING).to_string()
        }
        _ => false,
    }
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

/// What a DMP description names, found by the registry: sets one level deeper (so that cycles
/// end at [`MAX_NESTING`]), demonstrations read with `decomp-io`.
struct DmpResolver<'r> {
    registry: &'r Registry,
    depth: usize,
}

impl primitives_dmp::Resolver for DmpResolver<'_> {
    fn set(
        &self,
        name: &str,
        base: &Path,
    ) -> std::result::Result<Box<dyn PrimitiveSource + Send + Sync>, String> {
        self.registry
            .resolve_at(name, base, self.depth + 1)
            .map_err(|e| {
                if too_deep(&e) {
                    Error::TooDeep(MAX_NESTING).to_string()
                } else {
                    e.to_string()
                }
            })
    }

    fn demonstration(&self, path: &Path) -> std::result::Result<Trajectory, String> {
        read_one_stroke(path)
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
