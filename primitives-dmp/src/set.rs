//! [`DmpSet`]: named DMPs with a precision, as a primitive set.

use std::sync::Arc;

use decomp_core::{PrimitiveSource, Trajectory, Vec3};

use crate::dynamics::Model;
use crate::{Dmp, DmpConfig, Error, FitError, Learner, OrientationDmp, Result, WeightsSpec};

/// A primitive set of DMPs: every primitive is a [`Dmp`] in the chord frame, all of one
/// dimension, each with a unique name.
///
/// ```
/// use decomp_core::PrimitiveSource;
/// use primitives_dmp::{DmpConfig, DmpSet, Learner, Method};
/// # let arc = |k: usize| { let t = std::f64::consts::PI * k as f64 / 50.0; [1.0 - t.cos(), t.sin()] };
/// # let pts: Vec<[f64; 2]> = (0..=50).map(arc).collect();
/// let learner = Learner::new(DmpConfig::with_basis(20), Method::Positions)?;
/// let demo = decomp_core::Trajectory::from_xy(&pts)?;
/// let (set, fits) = DmpSet::from_demonstrations("mine", 0.03, &[("arc".into(), demo)], &learner)?;
/// assert_eq!((set.len(), set.primitive_name(0), set.precision()), (1, "arc", 0.03));
/// assert!(fits[0].max < 1e-3);
/// let again = DmpSet::from_ron_str(&set.to_ron(), ".".as_ref())?;
/// assert_eq!(again.sample(0, 33), set.sample(0, 33));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct DmpSet {
    name: String,
    precision: f64,
    mirror: bool,
    dim: usize,
    dmps: Vec<Dmp>,
    names: Vec<String>,
}

impl DmpSet {
    /// A set of the given DMPs, checked against the [`PrimitiveSource`] contract.
    pub fn new(
        name: impl Into<String>,
        precision: f64,
        primitives: Vec<(String, Dmp)>,
    ) -> Result<Self> {
        let name = name.into();
        let invalid = |message: String| Error::InvalidSpec {
            set: name.clone(),
            message,
        };
        if primitives.len() > decomp_core::MAX_PRIMITIVES {
            return Err(invalid(format!(
                "{} primitives: a set has at most {}",
                primitives.len(),
                decomp_core::MAX_PRIMITIVES
            )));
        }
        let dim = primitives.first().map_or(2, |(_, d)| d.dim());
        let mut names: Vec<String> = Vec::with_capacity(primitives.len());
        let mut dmps = Vec::with_capacity(primitives.len());
        for (n, d) in primitives {
            if n.trim().is_empty() {
                return Err(invalid(format!(
                    "primitive {} has an empty name",
                    names.len()
                )));
            }
            if names.contains(&n) {
                return Err(invalid(format!("two primitives are called `{n}`")));
            }
            if d.dim() != dim {
                return Err(invalid(format!(
                    "primitive `{n}` is {}D, the first is {dim}D",
                    d.dim()
                )));
            }
            names.push(n);
            dmps.push(d);
        }
        let set = DmpSet {
            name,
            precision,
            mirror: false,
            dim,
            dmps,
            names,
        };
        set.validate()?;
        Ok(set)
    }

    /// Builds a set from weights (and start velocities), all DMPs of one configuration sharing
    /// its tables.
    pub fn from_weights(
        name: impl Into<String>,
        precision: f64,
        config: DmpConfig,
        primitives: &[WeightsSpec],
    ) -> Result<Self> {
        config.validate()?;
        let name = name.into();
        let model = Arc::new(Model::new(config));
        let dmps = primitives
            .iter()
            .map(|p| {
                let bad = |message: String| Error::InvalidSpec {
                    set: name.clone(),
                    message: format!("primitive `{}`: {message}", p.name),
                };
                let v = &p.start_velocity;
                if !(v.is_empty() || v.len() == p.weights.len()) {
                    return Err(bad(format!(
                        "start_velocity has {} values for {} dimensions",
                        v.len(),
                        p.weights.len()
                    )));
                }
                let v0 = Vec3::from_fn(|d, _| v.get(d).copied().unwrap_or(0.0));
                let mut dmp = Dmp::with_model(model.clone(), p.weights.clone(), v0)
                    .map_err(|e| bad(e.to_string()))?;
                if let Some(o) = &p.orientation {
                    let v = &o.start_velocity;
                    if !(v.is_empty() || v.len() == 3) {
                        return Err(bad(format!(
                            "the orientation's start_velocity has {} values, not 3",
                            v.len()
                        )));
                    }
                    let v0 = Vec3::from_fn(|d, _| v.get(d).copied().unwrap_or(0.0));
                    let [x, y, z] = o.turn[..] else {
                        return Err(bad(format!(
                            "the orientation's turn has {} values, not 3",
                            o.turn.len()
                        )));
                    };
                    let channel = OrientationDmp::with_model(
                        model.clone(),
                        o.weights.clone(),
                        v0,
                        Vec3::new(x, y, z),
                        o.scaled,
                    )
                    .map_err(|e| bad(e.to_string()))?;
                    dmp = dmp
                        .with_orientation(channel)
                        .map_err(|e| bad(e.to_string()))?;
                }
                Ok((p.name.clone(), dmp))
            })
            .collect::<Result<Vec<_>>>()?;
        Self::new(name, precision, dmps)
    }

    /// Whether mirror images about the chord are members too (default false).
    pub fn with_mirror(mut self, mirror: bool) -> Self {
        self.mirror = mirror;
        self
    }

    /// The set with another precision (finite, > 0).
    pub fn with_precision(mut self, precision: f64) -> Result<Self> {
        self.precision = precision;
        self.validate()?;
        Ok(self)
    }

    /// Renames the set.
    pub fn with_name(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }

    /// A DMP version of another set: each primitive sampled on the learner's grid and learned,
    /// keeping the set's names, precision, dimension and mirror images. Named `dmp-<source>`.
    ///
    /// ```
    /// use decomp_core::PrimitiveSource;
    /// use primitives_dmp::{DmpConfig, DmpSet, Learner, Method};
    /// # struct Bump;
    /// # impl PrimitiveSource for Bump {
    /// #     fn name(&self) -> &str { "bump" }
    /// #     fn precision(&self) -> f64 { 0.05 }
    /// #     fn len(&self) -> usize { 1 }
    /// #     fn primitive_name(&self, _: usize) -> &str { "bump" }
    /// #     fn eval_into(&self, _: usize, s: &[f64], out: &mut [decomp_core::Vec3]) {
    /// #         for (o, &s) in out.iter_mut().zip(s) { *o = decomp_core::Vec3::new(s, 0.3 * (std::f64::consts::PI * s).sin(), 0.0); }
    /// #     }
    /// # }
    /// let learner = Learner::new(DmpConfig::default(), Method::Positions)?;
    /// let dmps = DmpSet::imitate(&Bump, &learner)?;
    /// assert_eq!((dmps.name(), dmps.primitive_name(0)), ("dmp-bump", "bump"));
    /// assert!((dmps.eval(0, 0.5) - Bump.eval(0, 0.5)).norm() < 1e-3);
    /// # Ok::<(), primitives_dmp::Error>(())
    /// ```
    pub fn imitate<S: PrimitiveSource + ?Sized>(source: &S, learner: &Learner) -> Result<Self> {
        source.validate()?;
        let steps = learner.config().steps;
        let s: Vec<f64> = (0..=steps).map(|k| k as f64 / steps as f64).collect();
        let mut target = vec![Vec3::zeros(); s.len()];
        let mut dmps = Vec::with_capacity(source.len());
        for i in 0..source.len() {
            source.eval_into(i, &s, &mut target);
            let dmp = learner.learn_chord(source.dim(), &target)?;
            dmps.push((source.primitive_name(i).to_string(), dmp));
        }
        Ok(
            Self::new(format!("dmp-{}", source.name()), source.precision(), dmps)?
                .with_mirror(source.allows_mirror()),
        )
    }

    /// A set of one DMP per named demonstration, and how well each reproduces its demonstration.
    pub fn from_demonstrations(
        name: impl Into<String>,
        precision: f64,
        demonstrations: &[(String, Trajectory)],
        learner: &Learner,
    ) -> Result<(Self, Vec<FitError>)> {
        let mut dmps = Vec::with_capacity(demonstrations.len());
        let mut fits = Vec::with_capacity(demonstrations.len());
        for (n, demo) in demonstrations {
            let learned = learner.learn(demo).map_err(|e| Error::Demonstration {
                path: n.clone(),
                message: e.to_string(),
            })?;
            fits.push(learned.fit);
            dmps.push((n.clone(), learned.dmp));
        }
        Ok((Self::new(name, precision, dmps)?, fits))
    }

    /// Primitive `index` as a DMP.
    pub fn dmp(&self, index: usize) -> &Dmp {
        &self.dmps[index]
    }

    /// The DMPs, in order.
    pub fn dmps(&self) -> &[Dmp] {
        &self.dmps
    }
}

impl PrimitiveSource for DmpSet {
    fn name(&self) -> &str {
        &self.name
    }

    fn precision(&self) -> f64 {
        self.precision
    }

    fn len(&self) -> usize {
        self.dmps.len()
    }

    fn primitive_name(&self, index: usize) -> &str {
        &self.names[index]
    }

    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        self.dmps[index].positions_into(s, out);
    }

    fn dim(&self) -> usize {
        self.dim
    }

    /// A Cartesian DMP's orientation channel placed between the segment's end orientations.
    fn orientations_into(
        &self,
        index: usize,
        start: [f64; 4],
        end: [f64; 4],
        s: &[f64],
        out: &mut [[f64; 4]],
    ) -> bool {
        match self.dmps[index].orientation() {
            Some(channel) => {
                channel.orientations_into(start, end, s, out);
                true
            }
            None => false,
        }
    }

    fn allows_mirror(&self) -> bool {
        self.mirror
    }
}
