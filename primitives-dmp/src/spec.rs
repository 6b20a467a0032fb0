//! DMP sets in the one set format: [`DmpSetSpec`] and its three sources - weights,
//! demonstrations, another set.

use std::path::Path;

use std::sync::Arc;

use decomp_core::{PrimitiveSource, SetSpec, Trajectory, Vec3};
use serde::{Deserialize, Deserializer, Serialize};

use crate::{DEFAULT_BASIS, DmpConfig, DmpSet, Error, LearnOptions, Learner, Method, Result};

/// What a [`Resolver`] could not do: the resolver's own error, kept whole so that its caller can
/// look inside (`primitives_learned::Registry` finds its cycles there).
#[derive(Debug, Clone)]
pub struct ResolveError(pub Arc<dyn std::error::Error + Send + Sync>);

impl ResolveError {
    /// An error that is only a message.
    pub fn message(message: impl Into<String>) -> Self {
        #[derive(Debug)]
        struct Message(String);
        impl std::fmt::Display for Message {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(&self.0)
            }
        }
        impl std::error::Error for Message {}
        ResolveError(Arc::new(Message(message.into())))
    }

    /// The resolver's error as the type it was made as, if it is a `T`.
    pub fn downcast_ref<T: std::error::Error + 'static>(&self) -> Option<&T> {
        self.0.downcast_ref::<T>()
    }
}

impl std::fmt::Display for ResolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for ResolveError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.0.source()
    }
}

/// Two errors are equal when they say the same.
impl PartialEq for ResolveError {
    fn eq(&self, other: &Self) -> bool {
        self.to_string() == other.to_string()
    }
}

/// What building a description needs from outside this crate: the set a
/// [`DmpSource::Imitate`] names and the demonstrations a [`DmpSource::Demonstrations`] lists.
/// Both default to refusing; [`NoResolver`] builds descriptions by weights only, and
/// `primitives_learned::Registry` resolves set names and files and reads demonstrations with
/// `decomp-io`.
pub trait Resolver {
    /// The set named `name` (as written in the description), relative to the description's
    /// folder `base`.
    fn set(
        &self,
        name: &str,
        base: &Path,
    ) -> std::result::Result<Box<dyn PrimitiveSource + Send + Sync>, ResolveError> {
        let _ = (name, base);
        Err(ResolveError::message(
            "this loader cannot resolve other sets",
        ))
    }

    /// The one-stroke demonstration in the file `path`.
    fn demonstration(&self, path: &Path) -> std::result::Result<Trajectory, ResolveError> {
        let _ = path;
        Err(ResolveError::message(
            "this loader cannot read demonstration files (load the set through \
             primitives_learned::Registry)",
        ))
    }
}

/// A [`Resolver`] that resolves nothing: descriptions by weights only.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoResolver;

impl Resolver for NoResolver {}

/// The DMP family's source in the one set format: `source: Dmp(...)`.
///
/// ```ron
/// (
///     name: "letters",           // default "dmp", or "dmp-<set>" when imitating
///     precision: 0.025,          // default 0.025, or the imitated set's
///     mirror: false,             // default false, or the imitated set's
///     source: Dmp(Demonstrations(files: ["a.csv", "b.csv"], basis: 30, learn: (method: Positions))),
/// )
/// ```
///
/// The [`DmpSource`] inside is one of:
/// - `Weights(dynamics: (...), primitives: [(name: "a", weights: [[...], [...]])])`: learned
///   weights, one row per dimension (what [`DmpSet::to_ron`] writes; reloads bit for bit);
/// - `Demonstrations(files: [...], basis: 30, dynamics: (...), learn: (method: Positions))`: one
///   DMP per CSV file (paths relative to the description's folder), named after the file;
/// - `Imitate(set: "minjerk-51", basis: 30, ...)`: a DMP version of another set.
///
/// `dynamics: (alpha_z: 25.0, beta_z: 6.25, alpha_x: 4.605, overlap: 0.7788, steps: 1000)` and
/// `learn: (method: Positions, regularization: 1e-9, start_velocity: true)` are optional, every
/// field with its default ([`DmpConfig`], [`LearnOptions`]). Unknown fields, wrong types and bad
/// values are errors with line and column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum DmpSetSource {
    /// Dynamic Movement Primitives.
    Dmp(DmpSource),
}

/// A DMP set as written in a RON file: the one set format with a [`DmpSetSource`].
pub type DmpSetSpec = SetSpec<DmpSetSource>;

/// Where the DMPs of a [`DmpSetSpec`] come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum DmpSource {
    /// Learned weights.
    Weights {
        /// Gains and integration grid.
        #[serde(default)]
        dynamics: Dynamics,
        /// The DMPs, each with its name.
        primitives: Vec<WeightsSpec>,
    },
    /// Demonstrations to learn from, one DMP each.
    Demonstrations {
        /// CSV files, relative to the description's folder.
        files: Vec<String>,
        /// Basis functions per dimension.
        #[serde(default = "default_basis", deserialize_with = "basis_count")]
        basis: usize,
        /// Gains and integration grid.
        #[serde(default)]
        dynamics: Dynamics,
        /// How weights are learned.
        #[serde(default)]
        learn: LearnSpec,
    },
    /// Another set, imitated primitive by primitive.
    Imitate {
        /// A set name or a set file (relative to the description's folder).
        set: String,
        /// Basis functions per dimension.
        #[serde(default = "default_basis", deserialize_with = "basis_count")]
        basis: usize,
        /// Gains and integration grid.
        #[serde(default)]
        dynamics: Dynamics,
        /// How weights are learned.
        #[serde(default)]
        learn: LearnSpec,
    },
}

/// How the DMPs of a set description are learned ([`LearnOptions`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LearnSpec {
    /// The method.
    #[serde(default)]
    pub method: Method,
    /// Regularisation lambda: G + lambda diag(G) (default per method).
    #[serde(
        default,
        deserialize_with = "non_negative_opt",
        serialize_with = "decomp_core::bare::serialize",
        skip_serializing_if = "Option::is_none"
    )]
    pub regularization: Option<f64>,
    /// Whether the DMPs start at the demonstrations' velocity (default true) or at rest.
    #[serde(default = "default_true")]
    pub start_velocity: bool,
}

impl Default for LearnSpec {
    fn default() -> Self {
        LearnSpec {
            method: Method::default(),
            regularization: None,
            start_velocity: true,
        }
    }
}

fn default_true() -> bool {
    true
}

/// One DMP's weights: one row of basis weights per dimension.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeightsSpec {
    /// The primitive's name.
    pub name: String,
    /// One row per dimension (2 or 3), each with one weight per basis function.
    #[serde(deserialize_with = "finite_rows")]
    pub weights: Vec<Vec<f64>>,
    /// Start velocity dy/ds at s = 0 in the chord frame, one value per dimension (default rest).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub start_velocity: Vec<f64>,
    /// The orientation channel of a Cartesian DMP (learned from a pose demonstration).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<OrientationSpec>,
}

/// The orientation channel of a Cartesian DMP ([`crate::OrientationDmp`]): three rows of
/// weights on the rotation vector to the goal, radians.
///
/// ```ron
/// orientation: (weights: [[...], [...], [...]], start_velocity: [0.1, 0.0, -0.2], turn: [0.0, 0.0, 1.5708], scaled: true)
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrientationSpec {
    /// One row per rotation-vector coordinate, one weight per basis function.
    #[serde(deserialize_with = "finite_rows")]
    pub weights: Vec<Vec<f64>>,
    /// Start velocity dy/ds at s = 0, radians (three values; default rest).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub start_velocity: Vec<f64>,
    /// The turn Log(g q0^-1) the channel was learned for, radians (three values).
    pub turn: Vec<f64>,
    /// Whether it is placed on a new start and goal by the similarity of turns (default true).
    #[serde(default = "default_true")]
    pub scaled: bool,
}

/// Gains and integration grid of a [`DmpConfig`], without the basis count.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dynamics {
    /// Spring gain alpha_z.
    #[serde(default = "default_alpha_z", deserialize_with = "positive")]
    pub alpha_z: f64,
    /// Damper gain beta_z (default alpha_z / 4).
    #[serde(
        default,
        deserialize_with = "positive_opt",
        serialize_with = "decomp_core::bare::serialize",
        skip_serializing_if = "Option::is_none"
    )]
    pub beta_z: Option<f64>,
    /// Phase decay alpha_x.
    #[serde(default = "default_alpha_x", deserialize_with = "positive")]
    pub alpha_x: f64,
    /// Height at which neighbouring basis functions cross, in (0, 1).
    #[serde(default = "default_overlap")]
    pub overlap: f64,
    /// Integration steps over the movement.
    #[serde(default = "default_steps")]
    pub steps: usize,
}

impl Default for Dynamics {
    fn default() -> Self {
        Dynamics::of(&DmpConfig::default())
    }
}

impl Dynamics {
    /// The dynamics of a configuration.
    pub fn of(config: &DmpConfig) -> Self {
        Dynamics {
            alpha_z: config.alpha_z,
            beta_z: config.beta,
            alpha_x: config.alpha_x,
            overlap: config.overlap,
            steps: config.steps,
        }
    }

    /// The configuration with `basis` basis functions.
    pub fn config(&self, basis: usize) -> DmpConfig {
        DmpConfig {
            basis,
            alpha_z: self.alpha_z,
            beta: self.beta_z,
            alpha_x: self.alpha_x,
            overlap: self.overlap,
            steps: self.steps,
        }
    }
}

fn default_basis() -> usize {
    DEFAULT_BASIS
}
fn default_alpha_z() -> f64 {
    crate::DEFAULT_ALPHA_Z
}
fn default_alpha_x() -> f64 {
    crate::DEFAULT_ALPHA_X
}
fn default_steps() -> usize {
    crate::DEFAULT_STEPS
}
fn default_overlap() -> f64 {
    crate::DEFAULT_OVERLAP
}

fn positive<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<f64, D::Error> {
    let v = f64::deserialize(d)?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(serde::de::Error::custom(format!(
            "must be a finite number > 0, got {v}"
        )))
    }
}

fn positive_opt<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<Option<f64>, D::Error> {
    positive(d).map(Some)
}

fn non_negative_opt<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<Option<f64>, D::Error> {
    let v = f64::deserialize(d)?;
    if v.is_finite() && v >= 0.0 {
        Ok(Some(v))
    } else {
        Err(serde::de::Error::custom(format!(
            "must be a finite number >= 0, got {v}"
        )))
    }
}

fn basis_count<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<usize, D::Error> {
    let v = usize::deserialize(d)?;
    DmpConfig::with_basis(v)
        .validate()
        .map(|_| v)
        .map_err(serde::de::Error::custom)
}

fn finite_rows<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<Vec<Vec<f64>>, D::Error> {
    let rows = Vec::<Vec<f64>>::deserialize(d)?;
    for (r, row) in rows.iter().enumerate() {
        if let Some(i) = row.iter().position(|w| !w.is_finite()) {
            return Err(serde::de::Error::custom(format!(
                "weight {i} of row {r} is not finite"
            )));
        }
    }
    Ok(rows)
}

fn learner(config: DmpConfig, options: &LearnSpec) -> Result<Learner> {
    Learner::with_options(
        config,
        LearnOptions {
            method: options.method,
            regularization: options.regularization,
            start_velocity: options.start_velocity,
            ..LearnOptions::default()
        },
    )
}

impl DmpSet {
    /// The set as a description with its weights (reloads bit for bit).
    pub fn to_spec(&self) -> DmpSetSpec {
        let config = self.dmps().first().map(|d| *d.config()).unwrap_or_default();
        DmpSetSpec {
            name: Some(self.name().to_string()),
            precision: Some(self.precision()),
            mirror: Some(self.allows_mirror()),
            source: DmpSetSource::Dmp(DmpSource::Weights {
                dynamics: Dynamics::of(&config),
                primitives: (0..self.len())
                    .map(|i| {
                        let dmp = self.dmp(i);
                        let v0 = dmp.start_velocity();
                        WeightsSpec {
                            name: self.primitive_name(i).to_string(),
                            weights: dmp.weights().to_vec(),
                            start_velocity: if v0 == Vec3::zeros() {
                                vec![]
                            } else {
                                v0.as_slice()[..dmp.dim()].to_vec()
                            },
                            orientation: dmp.orientation().map(|o| {
                                let v0 = o.start_velocity();
                                OrientationSpec {
                                    weights: o.weights().to_vec(),
                                    start_velocity: if v0 == Vec3::zeros() {
                                        vec![]
                                    } else {
                                        v0.as_slice().to_vec()
                                    },
                                    turn: o.turn().as_slice().to_vec(),
                                    scaled: o.is_scaled(),
                                }
                            }),
                        }
                    })
                    .collect(),
            }),
        }
    }

    /// The set as RON in the one set format (`source: Dmp(Weights(...))`).
    pub fn to_ron(&self) -> String {
        self.to_spec().to_ron()
    }

    /// Parses and builds a description given by weights; `Demonstrations` and `Imitate` need
    /// [`DmpSet::from_ron_with`] and a [`Resolver`]. `base` is the description's folder.
    pub fn from_ron_str(text: &str, base: &Path) -> Result<Self> {
        Self::from_ron_with(text, base, &NoResolver)
    }

    /// Parses and builds a description, finding what it names with `resolver`.
    pub fn from_ron_with(text: &str, base: &Path, resolver: &dyn Resolver) -> Result<Self> {
        Self::from_spec(&DmpSetSpec::from_ron_str(text)?, base, resolver)
    }

    /// Builds the set. Demonstration files and imitated set files are found relative to `base`
    /// (the description's folder) by `resolver`.
    pub fn from_spec(spec: &DmpSetSpec, base: &Path, resolver: &dyn Resolver) -> Result<Self> {
        let DmpSetSource::Dmp(source) = &spec.source;
        let set_name = spec.name.clone().unwrap_or_else(|| "dmp".into());
        let precision = spec.precision_or_default();
        let set = match source {
            DmpSource::Weights {
                dynamics,
                primitives,
            } => {
                let basis = primitives
                    .first()
                    .and_then(|p| p.weights.first())
                    .map_or(0, Vec::len);
                if primitives.is_empty() {
                    return Err(Error::InvalidSpec {
                        set: set_name,
                        message: "no primitives".into(),
                    });
                }
                Self::from_weights(set_name, precision, dynamics.config(basis), primitives)?
            }
            DmpSource::Demonstrations {
                files,
                basis,
                dynamics,
                learn,
            } => {
                if files.is_empty() {
                    return Err(Error::InvalidSpec {
                        set: set_name,
                        message: "no demonstration files".into(),
                    });
                }
                let learner = learner(dynamics.config(*basis), learn)?;
                let demos = files
                    .iter()
                    .map(|f| {
                        let path = base.join(f);
                        let name = path
                            .file_stem()
                            .map_or_else(|| f.clone(), |s| s.to_string_lossy().into_owned());
                        resolver
                            .demonstration(&path)
                            .map(|t| (name, t))
                            .map_err(|e| Error::Demonstration {
                                path: path.display().to_string(),
                                message: e.to_string(),
                            })
                    })
                    .collect::<Result<Vec<_>>>()?;
                Self::from_demonstrations(set_name, precision, &demos, &learner)?.0
            }
            DmpSource::Imitate {
                set,
                basis,
                dynamics,
                learn,
            } => {
                let source = resolver.set(set, base).map_err(|source| Error::Imitate {
                    set: set.clone(),
                    source,
                })?;
                let learner = learner(dynamics.config(*basis), learn)?;
                let mut out = Self::imitate(&source, &learner)?;
                if let Some(name) = &spec.name {
                    out = out.with_name(name.clone());
                }
                if let Some(p) = spec.precision {
                    out = out.with_precision(p)?;
                }
                out
            }
        };
        Ok(match spec.mirror {
            Some(m) => set.with_mirror(m),
            None => set,
        })
    }

    /// Reads, parses and builds the description in `path`, finding what it names with
    /// `resolver`.
    pub fn from_ron_file(path: &Path, resolver: &dyn Resolver) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::from_ron_with(&text, base, resolver)
    }
}
