//! [`Dmp`]: one learned DMP in the chord frame, tabulated once and evaluated at any time.

use std::sync::Arc;

use decomp_core::{ChordFrame, Vec3};

use crate::dynamics::{Model, Step, phase};
use crate::{DmpConfig, Error, OrientationDmp, Result};

/// How far from its goal a DMP's rollout may end, in chord lengths.
pub const GOAL_TOLERANCE: f64 = 1e-3;

/// Most integration steps one [`Dmp::rollout`] may take.
const MAX_ROLLOUT_STEPS: usize = 10_000_000;

/// A DMP of dimension 2 or 3 in the **chord frame**: it starts at y0 = 0 with velocity v0 (zero
/// for a movement from rest; a demonstration cut from a longer movement starts moving) and is
/// attracted to g = e_x, with the forcing term scaled by the chord length |g - y0| = 1 (never per
/// axis by g_d - y0_d, which vanishes on every axis but x here). Weights are one row of
/// [`DmpConfig::basis`] values per dimension.
///
/// The DMP is integrated once over its movement (normalised time s in [0, 1], tau = 1) on the
/// grid s_k = k / steps by the exact first-order-hold step, and evaluated between grid points by
/// cubic Hermite interpolation of position and velocity (error O(h^4)). The rollout ends within
/// [`GOAL_TOLERANCE`] of the goal (learning makes it exact; weights loaded from elsewhere are
/// checked), and what is left, r = e_x - y(1), is spread linearly over the movement:
/// c(s) = y(s) + s r. That keeps the curve continuous and c(1) = e_x exactly; snapping only the
/// last sample would make it jump.
///
/// In the world a DMP is placed by a [`ChordFrame`]: with start y0, goal g and frame scale
/// |g - y0|, the rollout is y0 + |g - y0| R c(t / tau) - the similarity of the chord-frame curve,
/// because the system is linear and its forcing term turns and scales with the chord.
///
/// ```
/// use primitives_dmp::{Dmp, DmpConfig};
/// use decomp_core::Vec3;
/// // All weights zero: the spring alone, a straight path to the goal.
/// let dmp = Dmp::from_weights(DmpConfig::with_basis(10), vec![vec![0.0; 10]; 2])?;
/// let p = dmp.position(0.5);
/// assert!(p.y.abs() < 1e-12 && p.x > 0.5);
/// assert_eq!(dmp.position(1.0), Vec3::x());
/// # Ok::<(), primitives_dmp::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Dmp {
    model: Arc<Model>,
    dim: usize,
    weights: Vec<Vec<f64>>,
    start_velocity: Vec3,
    /// Per grid interval k: the cubic a0 + u a1 + u^2 a2 + u^3 a3, u in [0, 1], of the Hermite
    /// interpolant with the linear end correction folded in.
    cubics: Vec<[Vec3; 4]>,
    residual: Vec3,
    /// The orientation channel of a Cartesian (pose) DMP.
    orientation: Option<Box<OrientationDmp>>,
}

impl PartialEq for Dmp {
    fn eq(&self, other: &Self) -> bool {
        self.model.config == other.model.config
            && self.weights == other.weights
            && self.start_velocity == other.start_velocity
            && self.orientation == other.orientation
    }
}

/// A DMP run in the world: samples at times k dt, with positions and velocities.
#[derive(Debug, Clone, PartialEq)]
pub struct Rollout {
    /// Sample times, seconds (or whatever unit tau is in), from 0.
    pub times: Vec<f64>,
    /// Positions, world units.
    pub positions: Vec<Vec3>,
    /// Velocities, world units per time unit.
    pub velocities: Vec<Vec3>,
}

impl Dmp {
    /// A DMP from rest, from its weights: one row of `config.basis` values per dimension (2 or 3
    /// rows).
    pub fn from_weights(config: DmpConfig, weights: Vec<Vec<f64>>) -> Result<Self> {
        Self::new(config, weights, Vec3::zeros())
    }

    /// A DMP from its weights and its start velocity v0 = dy/ds at s = 0 (chord frame; z = 0 in
    /// 2D).
    pub fn new(config: DmpConfig, weights: Vec<Vec<f64>>, start_velocity: Vec3) -> Result<Self> {
        config.validate()?;
        Self::with_model(Arc::new(Model::new(config)), weights, start_velocity)
    }

    /// A DMP sharing the tables of `model`.
    pub(crate) fn with_model(
        model: Arc<Model>,
        weights: Vec<Vec<f64>>,
        start_velocity: Vec3,
    ) -> Result<Self> {
        let dim = weights.len();
        let n = model.config.basis;
        if dim != 2 && dim != 3 {
            return Err(Error::Weights(format!(
                "need one row of weights per dimension (2 or 3 rows), got {dim}"
            )));
        }
        check_rows(&weights, n, "row")?;
        let v0 = start_velocity;
        if !v0.iter().all(|v| v.is_finite() && v.abs() <= 1e6) || dim == 2 && v0.z != 0.0 {
            return Err(Error::Weights(format!(
                "the start velocity {:?} must be finite, at most 1e6, and have z = 0 in 2D",
                v0.as_slice()
            )));
        }
        let steps = model.config.steps;
        let (positions, velocities) =
            integrate(&model, &weights, v0, Vec3::x(), 1.0 / steps as f64, steps);
        let residual = Vec3::x() - positions[steps];
        if residual.norm() > GOAL_TOLERANCE || !residual.norm().is_finite() {
            return Err(Error::GoalMiss {
                distance: residual.norm(),
            });
        }
        Ok(Dmp {
            model,
            dim,
            weights,
            start_velocity,
            cubics: cubics(&positions, &velocities, residual),
            residual,
            orientation: None,
        })
    }

    /// The DMP with an orientation channel: a Cartesian DMP, which reproduces a pose
    /// demonstration's orientations as well as its positions. The channel must have the same
    /// configuration (one phase drives both).
    pub fn with_orientation(mut self, orientation: OrientationDmp) -> Result<Self> {
        if orientation.config() != self.config() {
            return Err(Error::Weights(
                "the orientation channel has another configuration than the positions".into(),
            ));
        }
        self.orientation = Some(Box::new(orientation));
        Ok(self)
    }

    /// The orientation channel, for a Cartesian DMP learned from a pose demonstration.
    pub fn orientation(&self) -> Option<&OrientationDmp> {
        self.orientation.as_deref()
    }

    /// The configuration.
    pub fn config(&self) -> &DmpConfig {
        &self.model.config
    }

    /// Dimension, 2 or 3.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The weights, one row per dimension.
    pub fn weights(&self) -> &[Vec<f64>] {
        &self.weights
    }

    /// The start velocity v0 = dy/ds at s = 0, chord frame.
    pub fn start_velocity(&self) -> Vec3 {
        self.start_velocity
    }

    /// How far the raw rollout ends from the goal (before the linear correction), chord lengths.
    pub fn goal_miss(&self) -> f64 {
        self.residual.norm()
    }

    /// The curve c(s) at normalised time s in [0, 1] (clamped), chord frame.
    pub fn position(&self, s: f64) -> Vec3 {
        if s <= 0.0 {
            return Vec3::zeros();
        }
        if s >= 1.0 {
            return Vec3::x();
        }
        let u = s * self.cubics.len() as f64;
        let k = (u as usize).min(self.cubics.len() - 1);
        let [a0, a1, a2, a3] = self.cubics[k];
        let u = u - k as f64;
        a0 + (a1 + (a2 + a3 * u) * u) * u
    }

    /// The curve at each time of `s` into `out` (same length).
    pub fn positions_into(&self, s: &[f64], out: &mut [Vec3]) {
        for (o, &s) in out.iter_mut().zip(s) {
            *o = self.position(s);
        }
    }

    /// The forcing term f(x) at phase x (chord frame, one value per dimension).
    pub fn forcing(&self, x: f64) -> Vec3 {
        let mut phi = vec![0.0; self.model.basis.len()];
        self.model.basis.regressors(x, &mut phi);
        let mut f = Vec3::zeros();
        for (d, w) in self.weights.iter().enumerate() {
            f[d] = phi.iter().zip(w).map(|(p, w)| p * w).sum();
        }
        f
    }

    /// Runs the DMP in the world: from `frame`'s origin (at its start velocity) towards its chord's end, over
    /// movement duration `tau`, sampled every `dt` for `duration` (which may exceed tau: the
    /// system then settles at the goal as the phase decays). Positions are
    /// `frame.to_world(y(t / tau))`, velocities the matching derivatives. The linear end
    /// correction of [`Dmp::position`] is not applied: this is the dynamical system itself.
    ///
    /// ```
    /// use primitives_dmp::{Dmp, DmpConfig};
    /// use decomp_core::{ChordFrame, Vec3};
    /// let dmp = Dmp::from_weights(DmpConfig::with_basis(10), vec![vec![0.0; 10]; 2])?;
    /// let frame = ChordFrame::between(2, Vec3::zeros(), Vec3::new(0.0, 2.0, 0.0)).unwrap();
    /// let run = dmp.rollout(&frame, 2.0, 0.01, 4.0)?;
    /// assert_eq!(run.times.len(), 401);
    /// assert!((run.positions[400] - Vec3::new(0.0, 2.0, 0.0)).norm() < 1e-6);
    /// # Ok::<(), primitives_dmp::Error>(())
    /// ```
    pub fn rollout(&self, frame: &ChordFrame, tau: f64, dt: f64, duration: f64) -> Result<Rollout> {
        for (field, v) in [("tau", tau), ("dt", dt), ("duration", duration)] {
            if !(v.is_finite() && (v > 0.0 || field == "duration" && v == 0.0)) {
                return Err(Error::Rollout(format!(
                    "{field} must be finite and > 0, got {v}"
                )));
            }
        }
        let steps = (duration / dt).round();
        if steps > MAX_ROLLOUT_STEPS as f64 {
            return Err(Error::Rollout(format!(
                "duration / dt = {steps} steps, more than {MAX_ROLLOUT_STEPS}"
            )));
        }
        let steps = steps as usize;
        let chord = integrate(
            &self.model,
            &self.weights,
            self.start_velocity,
            Vec3::x(),
            dt / tau,
            steps,
        );
        let origin = frame.to_world(Vec3::zeros());
        Ok(Rollout {
            times: (0..=steps).map(|k| k as f64 * dt).collect(),
            positions: chord.0.iter().map(|&p| frame.to_world(p)).collect(),
            velocities: chord
                .1
                .iter()
                .map(|&v| (frame.to_world(v) - origin) / tau)
                .collect(),
        })
    }

    /// The chord-frame rollout on `steps` steps of normalised length 1 / steps over the movement:
    /// positions and velocities (d/ds) at s_k = k / steps.
    pub fn rollout_chord(&self, steps: usize) -> (Vec<Vec3>, Vec<Vec3>) {
        integrate(
            &self.model,
            &self.weights,
            self.start_velocity,
            Vec3::x(),
            1.0 / steps.max(1) as f64,
            steps.max(1),
        )
    }
}

/// Checks that every row of `weights` has `n` finite weights of at most 1e12; `what` names a
/// row in the message ("row", "orientation row").
pub(crate) fn check_rows(weights: &[Vec<f64>], n: usize, what: &str) -> Result<()> {
    for (d, row) in weights.iter().enumerate() {
        if row.len() != n {
            return Err(Error::Weights(format!(
                "{what} {d} has {} weights, the configuration has {n} basis functions",
                row.len()
            )));
        }
        if let Some(i) = row.iter().position(|w| !w.is_finite() || w.abs() > 1e12) {
            return Err(Error::Weights(format!(
                "{what} {d}, weight {i} = {} is not a finite number of at most 1e12",
                row[i]
            )));
        }
    }
    Ok(())
}

/// The power-basis cubics of the Hermite interpolant of positions p and velocities v (d/ds) on the
/// uniform grid, plus the correction s r: on interval k, with h = 1 / steps,
/// a0 = p_k + k h r, a1 = h (v_k + r), a2 = 3 (p_{k+1} - p_k) - h (2 v_k + v_{k+1}),
/// a3 = 2 (p_k - p_{k+1}) + h (v_k + v_{k+1}).
pub(crate) fn cubics(p: &[Vec3], v: &[Vec3], r: Vec3) -> Vec<[Vec3; 4]> {
    let h = 1.0 / (p.len() - 1) as f64;
    (0..p.len() - 1)
        .map(|k| {
            let (p0, p1, v0, v1) = (p[k], p[k + 1], v[k] * h, v[k + 1] * h);
            [
                p0 + r * (k as f64 * h),
                v0 + r * h,
                (p1 - p0) * 3.0 - v0 * 2.0 - v1,
                (p0 - p1) * 2.0 + v0 + v1,
            ]
        })
        .collect()
}

/// Integrates the system from 0 at velocity `v0` towards `goal` (e_x in the chord frame) for
/// `steps` steps of normalised length `h`: positions and velocities d/ds at each step. On the model's own grid the forcing
/// comes from the tabulated regressors; elsewhere (other steps, or past the
/// movement's end) the regressors are computed.
pub(crate) fn integrate(
    model: &Model,
    weights: &[Vec<f64>],
    v0: Vec3,
    goal: Vec3,
    h: f64,
    steps: usize,
) -> (Vec<Vec3>, Vec<Vec3>) {
    let config = &model.config;
    let on_grid = (h * config.steps as f64 - 1.0).abs() < 1e-12;
    let step = if on_grid {
        model.step
    } else {
        Step::new(config, h)
    };
    let (dim, n) = (weights.len(), model.basis.len());
    let tabulated = if on_grid {
        (steps + 1).min(config.steps + 1)
    } else {
        0
    };
    // forcing[d][k] = sum_i phi_i(x_k) w_di, as one axpy per basis function over the table.
    let mut forcing = vec![vec![0.0; steps + 1]; dim];
    for i in 0..n {
        let column = &model.regressors.col_as_slice(i)[..tabulated];
        for (f, w) in forcing.iter_mut().zip(weights) {
            let wi = w[i];
            for (fk, phi) in f.iter_mut().zip(column) {
                *fk += phi * wi;
            }
        }
    }
    let mut phi = vec![0.0; n];
    for k in tabulated..=steps {
        model
            .basis
            .regressors(phase(config, k as f64 * h), &mut phi);
        for (f, w) in forcing.iter_mut().zip(weights) {
            f[k] = phi.iter().zip(w).map(|(p, w)| p * w).sum();
        }
    }
    let spring = config.alpha_z * config.beta_z();
    let mut positions = vec![Vec3::zeros(); steps + 1];
    let mut velocities = vec![Vec3::zeros(); steps + 1];
    velocities[0] = v0;
    for d in 0..dim {
        let goal = spring * goal[d];
        let f = &forcing[d];
        let (mut y, mut z) = (0.0, v0[d]);
        for k in 1..=steps {
            (y, z) = step.advance(y, z, goal + f[k - 1], goal + f[k]);
            positions[k][d] = y;
            velocities[k][d] = z;
        }
    }
    (positions, velocities)
}
