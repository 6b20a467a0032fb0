//! # primitives-learned
//!
//! Primitive sets described in RON and loaded at run time, all through one [`Registry`]: the
//! paper's minimum-jerk sets and their DMP imitations by name, and set files of every kind -
//! minimum-jerk via-points, DMPs (`primitives-dmp`), sets sampled from data ([`SampledSet`]) and
//! plugin libraries ([`PluginSet`], loaded with libloading, only when allowed) - and repertoires
//! learned from a corpus of demonstrations ([`learn_repertoire`]).
//!
//! One call for library users: a name or path in, a boxed [`PrimitiveSource`] out.
//!
//! ```
//! use decomp_core::PrimitiveSource;
//! let set = primitives_learned::load("minjerk-51")?;
//! assert_eq!(set.len(), 51);
//! assert!(primitives_learned::load("no-such-set").is_err());
//! # Ok::<(), primitives_learned::Error>(())
//! ```
//!
//! The format ([`SetSpec`], `docs/sets.md`):
//!
//! ```ron
//! (
//!     name: "arcs",
//!     precision: 0.025,
//!     source: Sampled(
//!         primitives: [
//!             (name: "arc-a", points: [(0.0, 0.0), (0.25, 0.1), (0.5, 0.13), (0.75, 0.1), (1.0, 0.0)]),
//!         ],
//!     ),
//! )
//! ```
//!
//! [`PrimitiveSource`]: decomp_core::PrimitiveSource

mod cluster;
mod corpus;
mod dialect;
mod error;
#[cfg(feature = "plugins")]
mod plugin;
mod registry;
mod sampled;
mod shape;
mod spec;

pub use corpus::{
    FIRST_READINGS, Repertoire, RepertoireOptions, Round, SHAPE_PAIRINGS, learn_repertoire,
};
pub use dialect::{Dialect, Note, read_description};
pub use error::{Error, Result};
#[cfg(feature = "plugins")]
pub use plugin::{PLUGIN_SAMPLES, PluginSet};
pub use registry::{BoxedSet, MAX_NESTING, Registry, builtin_names, is_builtin, top_level_name};
pub use sampled::{MIN_POINTS, SampledPrimitive, SampledSet, check_points};
pub use shape::{SHAPE_POINTS, path_distance, shape_distance};
pub use spec::{Points, SampledEntry, SetSpec, Source};

/// The set called `name` (built-in) or described in the file `name`, plugins refused.
pub fn load(name: &str) -> Result<BoxedSet> {
    Registry::new().resolve(name)
}
