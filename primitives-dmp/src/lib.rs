//! # primitives-dmp
//!
//! Dynamic Movement Primitives (discrete DMPs after Ijspeert, Nakanishi, Hoffmann, Pastor and
//! Schaal, "Dynamical movement primitives: learning attractor models for motor behaviors",
//! Neural Computation 25, 2013) learned from demonstrations, as [`PrimitiveSource`] sets for
//! decomp.
//!
//! In normalised time s = t / tau, with goal g, start y0 and phase x:
//!
//! - transformation system: tau z' = alpha_z (beta_z (g - y) - z) + f(x), tau y' = z;
//! - canonical system: tau x' = -alpha_x x, x(0) = 1;
//! - forcing term: f(x) = (sum_i psi_i(x) w_i / sum_i psi_i(x)) x |g - y0|, with Gaussian
//!   psi_i(x) = exp(-h_i (x - c_i)^2) centred at evenly spaced times ([`DmpConfig`]).
//!
//! Defaults: alpha_z = 25, beta_z = alpha_z / 4 (critically damped), alpha_x = ln 100 (the phase
//! ends at 1 %), 30 basis functions per dimension, 1000 integration steps.
//!
//! Every DMP here lives in the **chord frame** of decomp: a demonstration is mapped by the
//! similarity sending its start to 0 and its end to e_x ([`demonstration_frame`]), and the
//! forcing term is scaled by the chord length, not per axis by g_d - y0_d (which would vanish on
//! every axis where start and goal coincide - in the chord frame, all but x). A DMP thus stands
//! for a shape, placed on any chord by rotating and scaling, exactly what the decomposition
//! needs of a primitive.
//!
//! - [`Learner`]: learns a [`Dmp`] from a demonstration by a [`Method`] (least squares on the
//!   rolled-out positions by default; ridge or locally weighted regression on the forcing term).
//! - [`Dmp`]: tabulated once, evaluated at any normalised time, rolled out in the world with any
//!   duration tau ([`Dmp::rollout`]).
//! - [`DmpSet`]: named DMPs with a precision, a [`PrimitiveSource`]; built from demonstrations,
//!   by imitating another set ([`DmpSet::imitate`]) or from RON ([`DmpSetSpec`]).
//!
//! ```
//! use decomp_core::{decompose, Options, PrimitiveSource, Trajectory};
//! use primitives_dmp::{DmpConfig, DmpSet, Learner, Method};
//!
//! // Learn one DMP from a drawn arc, and read a trajectory made of two such arcs with it.
//! let arc: Vec<[f64; 2]> = (0..=100)
//!     .map(|k| { let t = std::f64::consts::PI * k as f64 / 100.0; [1.0 - t.cos(), 0.8 * t.sin()] })
//!     .collect();
//! let learner = Learner::new(DmpConfig::default(), Method::Positions)?;
//! let learned = learner.learn(&Trajectory::from_xy(&arc)?)?;
//! let set = DmpSet::new("arcs", 0.025, vec![("arc".into(), learned.dmp)])?;
//! let mut twice = arc.clone();
//! twice.extend(arc.iter().skip(1).map(|p| [p[0] + 2.0, p[1]]));
//! let result = decompose(&set, &Trajectory::from_xy(&twice)?, &Options::default())?;
//! assert_eq!(result.decomposition_points(), vec![0, 100, 200]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! [`PrimitiveSource`]: decomp_core::PrimitiveSource

mod config;
mod dmp;
mod dynamics;
mod error;
mod learn;
mod orientation;
mod set;
mod spec;

pub use config::{
    DEFAULT_ALPHA_X, DEFAULT_ALPHA_Z, DEFAULT_BASIS, DEFAULT_OVERLAP, DEFAULT_STEPS, DmpConfig,
};
pub use dmp::{Dmp, GOAL_TOLERANCE, Rollout};
pub use error::{Error, Result};
pub use learn::{
    FitError, LearnOptions, Learned, Learner, MIN_CHORD_FRACTION, Method, demonstration_frame,
};
pub use orientation::{OrientationDmp, OrientationRollout};
pub use set::DmpSet;
pub use spec::{
    DmpSetSource, DmpSetSpec, DmpSource, Dynamics, LearnSpec, NoResolver, OrientationSpec,
    ResolveError, Resolver, WeightsSpec,
};
