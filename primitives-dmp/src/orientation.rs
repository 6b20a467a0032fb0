//! [`OrientationDmp`]: the orientation channel of a Cartesian (pose) DMP, a DMP on the
//! rotation vectors that lead from each orientation to the goal.

use std::sync::Arc;

use decomp_core::{CubicSpline, Orientations, Vec3};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion};

use crate::dmp::{check_rows, cubics, integrate};
use crate::dynamics::Model;
use crate::{DmpConfig, Error, FitError, GOAL_TOLERANCE, Learner, MIN_CHORD_FRACTION, Result};

/// Most integration steps one [`OrientationDmp::rollout`] may take.
const MAX_ROLLOUT_STEPS: usize = 10_000_000;

/// Below this turn (radians) the start and goal are one orientation and a similarity that
/// takes one turn to another does not exist.
const MIN_TURN: f64 = 1e-9;

/// The orientation channel of a Cartesian DMP, in the formulation of Koutras and Doulgeri ("A
/// correct formulation for the orientation dynamic movement primitives for robot control in
/// the Cartesian space", CoRL 2019): the DMP runs on e(s) = Log(q(s) g^-1), the rotation vector
/// (axis times angle, radians, world axes) from the orientation q(s) to the goal g, so that
/// q(s) = Exp(e(s)) g. With y = e - e(0), starting at 0 and attracted to the turn
/// G = -e(0) = Log(g q0^-1) (the rotation from the start q0 to g):
///
/// y'' = alpha_z (beta_z (G - y) - y') + f(x),  y(0) = 0, y'(0) = v0,
///
/// in normalised time s = t / tau, each of the three coordinates with the position DMP's
/// forcing term f and basis ([`DmpConfig`]). That system is linear in the weights, so it is
/// learned as a position DMP is (every [`crate::Method`], the exact first-order-hold
/// integration), converges to the goal for any weights as the phase decays, and never meets
/// the quaternion's sign ambiguity (a demonstration's quaternions are made sign-continuous
/// first, and Log takes angles up to 2 pi). Ude, Nemec, Petric and Morimoto (ICRA 2014; the
/// formulation of movement_primitives' `CartesianDMP`) drive the angular velocity instead,
/// tau omega' = alpha_z (beta_z Log(g q^-1) - tau omega) + f; the two agree for a turn about
/// one fixed axis (docs/algorithm.md, Section 18, has the comparison).
///
/// A learned orientation DMP is placed on a new start q0' and goal g' by the similarity S
/// taking its turn G to the new turn G' (the smallest rotation from G to G' times
/// |G'| / |G|): the system's solution is then S y(s), as a position DMP's is placed on a new
/// chord. A demonstration whose turn is under [`crate::MIN_CHORD_FRACTION`] of its largest
/// rotation from the start (a pour: tilt and back) has no such similarity; its DMP is
/// [`OrientationDmp::is_scaled`] false and keeps its learned rotations about the world axes,
/// attracted to whatever goal it is given.
///
/// ```
/// use primitives_dmp::{DmpConfig, OrientationDmp};
/// use decomp_core::Vec3;
/// // All weights zero: the spring alone turns the start to the goal about one axis.
/// let turn = Vec3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2); // 90 degrees about z
/// let dmp = OrientationDmp::from_weights(DmpConfig::with_basis(10), vec![vec![0.0; 10]; 3], Vec3::zeros(), turn, true)?;
/// let start = [0.0, 0.0, 0.0, 1.0];
/// let goal = [0.0, 0.0, std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2];
/// let end = dmp.orientation(start, goal, 1.0);
/// assert!((end[2] - goal[2]).abs() < 1e-12 && (end[3] - goal[3]).abs() < 1e-12);
/// let half = dmp.orientation(start, goal, 0.5);
/// assert!(half[0].abs() < 1e-12 && half[2] > 0.0 && half[2] < goal[2]);
/// # Ok::<(), primitives_dmp::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct OrientationDmp {
    model: Arc<Model>,
    weights: Vec<Vec<f64>>,
    start_velocity: Vec3,
    turn: Vec3,
    scaled: bool,
    /// Per grid interval, the Hermite cubic of y with the linear end correction folded in.
    cubics: Vec<[Vec3; 4]>,
    residual: Vec3,
}

impl PartialEq for OrientationDmp {
    fn eq(&self, other: &Self) -> bool {
        self.model.config == other.model.config
            && self.weights == other.weights
            && self.start_velocity == other.start_velocity
            && self.turn == other.turn
            && self.scaled == other.scaled
    }
}

/// An orientation DMP run in the world: samples at times k dt.
#[derive(Debug, Clone, PartialEq)]
pub struct OrientationRollout {
    /// Sample times from 0, in the unit of tau.
    pub times: Vec<f64>,
    /// Orientations `[x, y, z, w]`, sign-continuous.
    pub orientations: Vec<[f64; 4]>,
    /// Angular velocities omega (world axes, radians per time unit): q' = omega q / 2.
    pub angular_velocities: Vec<Vec3>,
}

impl OrientationDmp {
    /// An orientation DMP from its weights (three rows of `config.basis` values), its start
    /// velocity v0 = dy/ds (radians), the turn G it was learned for (radians) and whether it
    /// is placed by the similarity of turns ([`OrientationDmp::is_scaled`]).
    pub fn from_weights(
        config: DmpConfig,
        weights: Vec<Vec<f64>>,
        start_velocity: Vec3,
        turn: Vec3,
        scaled: bool,
    ) -> Result<Self> {
        config.validate()?;
        Self::with_model(
            Arc::new(Model::new(config)),
            weights,
            start_velocity,
            turn,
            scaled,
        )
    }

    /// An orientation DMP sharing the tables of `model`.
    pub(crate) fn with_model(
        model: Arc<Model>,
        weights: Vec<Vec<f64>>,
        start_velocity: Vec3,
        turn: Vec3,
        scaled: bool,
    ) -> Result<Self> {
        let n = model.config.basis;
        if weights.len() != 3 {
            return Err(Error::Weights(format!(
                "an orientation needs three rows of weights, got {}",
                weights.len()
            )));
        }
        check_rows(&weights, n, "orientation row")?;
        if !start_velocity
            .iter()
            .all(|v| v.is_finite() && v.abs() <= 1e6)
        {
            return Err(Error::Weights(format!(
                "the orientation's start velocity {:?} must be finite and at most 1e6",
                start_velocity.as_slice()
            )));
        }
        // Turns beyond 2 pi are not rotation vectors of a sign-continuous path.
        if !(turn.iter().all(|v| v.is_finite()) && turn.norm() < 2.0 * std::f64::consts::PI) {
            return Err(Error::Weights(format!(
                "the orientation's turn {:?} must be finite and under 2 pi radians",
                turn.as_slice()
            )));
        }
        let steps = model.config.steps;
        let (positions, velocities) = integrate(
            &model,
            &weights,
            start_velocity,
            turn,
            1.0 / steps as f64,
            steps,
        );
        let residual = turn - positions[steps];
        // Like a position DMP's goal miss, relative to the turn (an angle, at least one radian).
        let allowed = GOAL_TOLERANCE * turn.norm().max(1.0);
        if residual.norm().is_nan() || residual.norm() > allowed {
            return Err(Error::Weights(format!(
                "the orientation's rollout ends {:.3e} rad from its goal (at most {allowed:.1e}); \
                 the weights do not describe a turn to the goal",
                residual.norm()
            )));
        }
        Ok(OrientationDmp {
            cubics: cubics(&positions, &velocities, residual),
            model,
            weights,
            start_velocity,
            turn,
            scaled,
            residual,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &DmpConfig {
        &self.model.config
    }

    /// The weights, one row per rotation-vector coordinate.
    pub fn weights(&self) -> &[Vec<f64>] {
        &self.weights
    }

    /// The start velocity v0 = dy/ds at s = 0, radians.
    pub fn start_velocity(&self) -> Vec3 {
        self.start_velocity
    }

    /// The turn G = Log(g q0^-1) it was learned for, radians (world axes).
    pub fn turn(&self) -> Vec3 {
        self.turn
    }

    /// Whether it is placed on a new start and goal by the similarity of the turns (true) or
    /// keeps its learned rotations (a demonstration that ends about where it started).
    pub fn is_scaled(&self) -> bool {
        self.scaled
    }

    /// How far the raw rollout ends from the turn, radians (before the linear correction).
    pub fn goal_miss(&self) -> f64 {
        self.residual.norm()
    }

    /// The learned curve y(s) at normalised time s in [0, 1] (clamped): from 0 to the turn G,
    /// radians.
    pub fn curve(&self, s: f64) -> Vec3 {
        if s <= 0.0 {
            return Vec3::zeros();
        }
        if s >= 1.0 {
            return self.turn;
        }
        let u = s * self.cubics.len() as f64;
        let k = (u as usize).min(self.cubics.len() - 1);
        let [a0, a1, a2, a3] = self.cubics[k];
        let u = u - k as f64;
        a0 + (a1 + (a2 + a3 * u) * u) * u
    }

    /// The linear map S placing the learned curve between `start` and `goal` (the similarity
    /// of the turns, or the identity when the DMP is not scaled), and the new turn G'.
    fn placement(
        &self,
        start: [f64; 4],
        goal: [f64; 4],
    ) -> (Matrix3<f64>, Vec3, UnitQuaternion<f64>) {
        let (q0, g) = (unit(start), unit(goal));
        // Sign-continuous with the start, so that the turn is the short way round.
        let g = if q0.coords.dot(&g.coords) < 0.0 {
            UnitQuaternion::new_unchecked(-g.into_inner())
        } else {
            g
        };
        let new_turn = log(&(g * q0.inverse()));
        let s = if !self.by_similarity() {
            Matrix3::identity()
        } else if new_turn.norm() < MIN_TURN {
            Matrix3::zeros()
        } else {
            smallest_rotation(&self.turn, &new_turn) * (new_turn.norm() / self.turn.norm())
        };
        (s, new_turn, g)
    }

    /// The orientation `[x, y, z, w]` at normalised time s of the DMP placed between `start`
    /// and `goal` (any non-zero quaternions `[x, y, z, w]`; normalised here): Exp(S y(s) - G')
    /// g, which is `start` at s = 0 and `goal` at s = 1.
    pub fn orientation(&self, start: [f64; 4], goal: [f64; 4], s: f64) -> [f64; 4] {
        let mut out = [[0.0; 4]];
        self.orientations_into(start, goal, &[s], &mut out);
        out[0]
    }

    /// [`OrientationDmp::orientation`] at each normalised time of `s`, into `out` (same
    /// length), the placement computed once.
    pub fn orientations_into(
        &self,
        start: [f64; 4],
        goal: [f64; 4],
        s: &[f64],
        out: &mut [[f64; 4]],
    ) {
        let (m, new_turn, g) = self.placement(start, goal);
        let b = &self.model.goal_response;
        let end = b[b.len() - 1];
        for (o, &s) in out.iter_mut().zip(s) {
            let y = if self.by_similarity() || s <= 0.0 {
                m * self.curve(s)
            } else if s >= 1.0 {
                new_turn
            } else {
                // The same weights towards another goal: the system's solution moves by the
                // goal response b(s) times the change of goal (the system is linear), and what
                // b leaves at the end, 1 - b(1), is spread linearly as for the learned curve.
                let u = s * (b.len() - 1) as f64;
                let k = (u as usize).min(b.len() - 2);
                let bs = b[k] + (b[k + 1] - b[k]) * (u - k as f64);
                self.curve(s) + (new_turn - self.turn) * (bs + (1.0 - end) * s)
            };
            *o = coords(&(exp(&(y - new_turn)) * g));
        }
    }

    /// Whether the placement is the similarity of turns: scaled, with a turn to scale.
    fn by_similarity(&self) -> bool {
        self.scaled && self.turn.norm() >= MIN_TURN
    }

    /// Runs the orientation DMP in the world from `start` to `goal` over movement duration
    /// `tau`, sampled every `dt` for `duration` (which may exceed tau: the system settles at
    /// the goal as the phase decays), from the start velocity S v0 / tau. The dynamical system
    /// itself: no end correction. Angular velocities are omega = J(e) e' / tau with J the left
    /// Jacobian of SO(3) at e = y - G'.
    pub fn rollout(
        &self,
        start: [f64; 4],
        goal: [f64; 4],
        tau: f64,
        dt: f64,
        duration: f64,
    ) -> Result<OrientationRollout> {
        for (field, v) in [("tau", tau), ("dt", dt), ("duration", duration)] {
            if !(v.is_finite() && (v > 0.0 || field == "duration" && v == 0.0)) {
                return Err(Error::Rollout(format!(
                    "{field} must be finite and > 0, got {v}"
                )));
            }
        }
        for q in [start, goal] {
            let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            if !(n.is_finite() && n > 1e-12) {
                return Err(Error::Rollout(format!(
                    "the orientation {q:?} is not a non-zero quaternion"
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
        let (m, new_turn, g) = self.placement(start, goal);
        let weights: Vec<Vec<f64>> = (0..3)
            .map(|i| {
                (0..self.model.config.basis)
                    .map(|k| (0..3).map(|j| m[(i, j)] * self.weights[j][k]).sum())
                    .collect()
            })
            .collect();
        let (y, v) = integrate(
            &self.model,
            &weights,
            m * self.start_velocity,
            new_turn,
            dt / tau,
            steps,
        );
        let mut orientations = Vec::with_capacity(steps + 1);
        let mut angular_velocities = Vec::with_capacity(steps + 1);
        for (y, v) in y.iter().zip(&v) {
            let e = y - new_turn;
            orientations.push(coords(&(exp(&e) * g)));
            angular_velocities.push(left_jacobian(&e) * v / tau);
        }
        Ok(OrientationRollout {
            times: (0..=steps).map(|k| k as f64 * dt).collect(),
            orientations,
            angular_velocities,
        })
    }
}

/// Learns the orientation channel of a pose demonstration whose movement runs from sample
/// `first` to sample `last` at normalised times `s` (one per sample, 0 up to `first`, 1 from
/// `last`): the rotation vectors e_k = Log(q_k g^-1) to the goal g = q_last, less e_first, are
/// the curve from 0 to the turn G, resampled on the grid and learned by the learner's method.
/// The fit is the angle between each sample's orientation and the DMP's, radians.
pub(crate) fn learn_orientation(
    learner: &Learner,
    orientations: &Orientations,
    s: &[f64],
    first: usize,
    last: usize,
) -> Result<(OrientationDmp, FitError)> {
    let n = orientations.len();
    let q: Vec<UnitQuaternion<f64>> = (0..n).map(|k| unit(orientations.get(k))).collect();
    let g = q[last];
    let g_inverse = g.inverse();
    let e0 = log(&(q[first] * g_inverse));
    let y: Vec<Vec3> = (first..=last)
        .map(|k| log(&(q[k] * g_inverse)) - e0)
        .collect();
    // Log is continuous along a sign-continuous path until the path is a full turn away from
    // the goal; there the rotation vector jumps (its length from near 2 pi to near 0).
    for (j, w) in y.windows(2).enumerate() {
        let k = first + j;
        if (w[1] - w[0]).norm() > 2.0 * q[k].angle_to(&q[k + 1]) + 1.0 {
            return Err(Error::Orientation(format!(
                "between samples {k} and {} the orientation is a full turn (360 degrees) \
                 away from its end orientation; an orientation DMP learns movements that \
                 stay within a full turn of their goal: split the demonstration there",
                k + 1
            )));
        }
    }
    let turn = -e0;
    let extent = y.iter().map(|y| y.norm()).fold(0.0, f64::max);
    let scaled = turn.norm() >= MIN_TURN && turn.norm() >= MIN_CHORD_FRACTION * extent;
    let spline = CubicSpline::new(&s[first..=last], &y)?;
    let steps = learner.config().steps;
    let target: Vec<Vec3> = (0..=steps)
        .map(|k| spline.eval(k as f64 / steps as f64))
        .collect();
    let (weights, v0) = learner.solve(3, turn, &target)?;
    let dmp = OrientationDmp::with_model(learner.model().clone(), weights, v0, turn, scaled)?;
    let start = q[first];
    let mut max: f64 = 0.0;
    let mut sum = 0.0;
    for (&sk, qk) in s.iter().zip(&q) {
        let reproduced = exp(&(dmp.curve(sk) - turn)) * g;
        let d = reproduced.inverse() * qk;
        let angle = 2.0 * d.imag().norm().atan2(d.w.abs());
        max = max.max(angle);
        sum += angle * angle;
    }
    debug_assert!((exp(&(-turn)) * g).angle_to(&start) < 1e-9);
    Ok((
        dmp,
        FitError {
            max,
            rms: (sum / n as f64).sqrt(),
        },
    ))
}

/// The unit quaternion of `[x, y, z, w]` (non-zero; normalised).
pub(crate) fn unit(q: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]))
}

/// `[x, y, z, w]` of a unit quaternion.
pub(crate) fn coords(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.i, q.j, q.k, q.w]
}

/// Exp: the unit quaternion (cos(|e|/2), sin(|e|/2) e/|e|) of the rotation vector e (any length:
/// beyond pi the scalar part is negative, keeping a path's signs continuous).
pub(crate) fn exp(e: &Vec3) -> UnitQuaternion<f64> {
    let angle = e.norm();
    if angle < 1e-12 {
        return UnitQuaternion::new_normalize(Quaternion::new(
            1.0,
            e.x / 2.0,
            e.y / 2.0,
            e.z / 2.0,
        ));
    }
    let (s, c) = (angle / 2.0).sin_cos();
    let a = e * (s / angle);
    UnitQuaternion::new_unchecked(Quaternion::new(c, a.x, a.y, a.z))
}

/// Log: the rotation vector 2 atan2(|v|, w) v / |v| of the unit quaternion (w, v), the inverse
/// of [`exp`] for angles in [0, 2 pi): the sign of w is kept, so a sign-continuous path maps
/// to a continuous curve even where it turns past pi.
pub(crate) fn log(q: &UnitQuaternion<f64>) -> Vec3 {
    let v = q.imag();
    let n = v.norm();
    if n < 1e-12 {
        // Near the identity (w near 1): 2 v / w to first order.
        return v * (2.0 / q.w);
    }
    v * (2.0 * n.atan2(q.w) / n)
}

/// The smallest rotation taking the direction of `a` to that of `b` (both non-zero); a half
/// turn about an axis perpendicular to `a` when they are opposite.
fn smallest_rotation(a: &Vec3, b: &Vec3) -> Matrix3<f64> {
    if let Some(r) = Rotation3::rotation_between(a, b) {
        return r.into_inner();
    }
    let helper = if a.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let axis = nalgebra::Unit::new_normalize(a.cross(&helper));
    Rotation3::from_axis_angle(&axis, std::f64::consts::PI).into_inner()
}

/// The left Jacobian of SO(3) at e: omega = J(e) e' for R = Exp(e),
/// J = I + (1 - cos t) / t^2 [e]x + (t - sin t) / t^3 [e]x^2, t = |e|.
fn left_jacobian(e: &Vec3) -> Matrix3<f64> {
    let t = e.norm();
    let k = e.cross_matrix();
    if t < 1e-6 {
        return Matrix3::identity() + k * 0.5 + k * k / 6.0;
    }
    Matrix3::identity() + k * ((1.0 - t.cos()) / (t * t)) + k * k * ((t - t.sin()) / (t * t * t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_inverts_exp_up_to_two_pi() {
        for e in [
            Vec3::new(0.1, -0.2, 0.3),
            Vec3::new(0.0, 3.0, 0.0),
            Vec3::new(2.0, 2.0, 2.0), // 3.46 rad, past pi
            Vec3::new(1e-14, 0.0, 0.0),
        ] {
            assert!((log(&exp(&e)) - e).norm() < 1e-12, "{e:?}");
        }
    }

    /// The left Jacobian maps e' to the angular velocity: Exp(e + h e') Exp(e)^-1 = Exp(h omega).
    #[test]
    fn left_jacobian_gives_the_angular_velocity() {
        let e = Vec3::new(0.4, -1.1, 0.7);
        let de = Vec3::new(0.3, 0.2, -0.5);
        let h = 1e-6;
        let omega = log(&(exp(&(e + de * h)) * exp(&(e - de * h)).inverse())) / (2.0 * h);
        assert!((left_jacobian(&e) * de - omega).norm() < 1e-8);
    }

    #[test]
    fn smallest_rotation_handles_opposite_directions() {
        let a = Vec3::new(0.0, 0.0, 2.0);
        let r = smallest_rotation(&a, &(-a));
        assert!((r * a + a).norm() < 1e-12);
        let b = Vec3::new(1.0, 1.0, 0.0);
        assert!((smallest_rotation(&a, &b) * a.normalize() - b.normalize()).norm() < 1e-12);
    }
}
