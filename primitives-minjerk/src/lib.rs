//! # primitives-minjerk
//!
//! Minimum-jerk via-point primitives (Flash and Hogan 1985) as [`PrimitiveSource`] sets for
//! decomp: the paper's 7-set and 51-set ([`builtin`]) and sets users describe in RON
//! in the one set format ([`MinJerkSet::from_ron_str`], [`MinJerkSource`]).
//!
//! ```
//! use decomp_core::{decompose, Options, PrimitiveSource, Trajectory};
//! let set = primitives_minjerk::builtin("minjerk-51")?;
//! // One primitive of the set, drawn from (0, 0) to (2, 0).
//! let pts: Vec<[f64; 2]> = set.sample(20, 101).iter().map(|p| [2.0 * p.x, 2.0 * p.y]).collect();
//! let result = decompose(&set, &Trajectory::from_xy(&pts)?, &Options::default())?;
//! assert_eq!(result.segments.len(), 1);
//! assert_eq!(result.segments[0].primitive(), Some(20));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! [`PrimitiveSource`]: decomp_core::PrimitiveSource

mod builtin;
mod curve;
mod error;
mod set;

pub use builtin::{BUILTIN, builtin};
pub use curve::MinJerkCurve;
pub use error::{Error, Result};
pub use set::{MinJerkSet, MinJerkSource, MinJerkSpec, ViaGrid, ViaPoint};
