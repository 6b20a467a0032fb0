//! Learning a [`Dmp`] from one demonstration: [`Learner`], [`Method`] and the chord frame of a
//! demonstration.

use std::fmt;
use std::str::FromStr;
use std::sync::Arc;

use decomp_core::{ChordFrame, CubicSpline, Trajectory, Vec3};
use faer::prelude::*;
use faer::{Mat, Side};
use serde::{Deserialize, Serialize};

use crate::dynamics::{Model, phase};
use crate::orientation::learn_orientation;
use crate::{Dmp, DmpConfig, Error, Result};

/// A demonstration whose chord is shorter than this fraction of its extent (the largest distance
/// of a sample from the start) has no usable chord frame: its shape would be magnified more than
/// 20 times and its start and end could swap with a little noise.
pub const MIN_CHORD_FRACTION: f64 = 0.05;

/// How the weights are found from a demonstration y_d(s) resampled on the integration grid.
///
/// - `Positions` (default): the rollout y(s) = g b(s) + sum_i w_i r_i(s) is affine in the weights
///   (b: the response to the goal alone, r_i: to basis i alone, both computed exactly on the grid),
///   so the weights minimising sum_k |y(s_k) - y_d(s_k)|^2 + lambda sum_i G_ii w_i^2 with y(1) = g
///   (G: the normal matrix) are one
///   regularised, constrained least-squares solve per dimension. No derivative of the data is
///   needed.
/// - `Ridge`: the classical target f_d = y_d'' - alpha_z (beta_z (g - y_d) - y_d') from smoothed
///   derivatives, fitted over all weights at once by ridge regression.
/// - `Lwr`: the same target fitted per basis function by locally weighted regression
///   (Ijspeert et al. 2013, Eq. 2.14).
///
/// `Ridge` and `Lwr` then move the weights by the smallest change (Euclidean) that makes the
/// rollout end at the goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Method {
    /// Least squares on the rolled-out positions.
    #[default]
    Positions,
    /// Ridge regression on the forcing term.
    Ridge,
    /// Locally weighted regression on the forcing term.
    Lwr,
}

impl Method {
    /// Every method, in the order above.
    pub const ALL: [Method; 3] = [Method::Positions, Method::Ridge, Method::Lwr];

    /// The method's name on the command line.
    pub fn as_str(&self) -> &'static str {
        match self {
            Method::Positions => "positions",
            Method::Ridge => "ridge",
            Method::Lwr => "lwr",
        }
    }

    /// The default regularisation lambda: the normal matrix G becomes G + lambda diag(G), each
    /// weight penalised relative to its own column (late basis functions act through a small
    /// phase and need large weights; a penalty shared by all would bend the movement's end).
    pub fn default_regularization(&self) -> f64 {
        match self {
            Method::Positions => 1e-9,
            Method::Ridge => 1e-6,
            Method::Lwr => 0.0,
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for Method {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Method::ALL
            .into_iter()
            .find(|m| m.as_str().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("unknown method `{s}` (positions, ridge, lwr)"))
    }
}

/// The chord frame of a demonstration: the similarity sending its first sample to 0 and its last
/// to e_x ([`ChordFrame::of_curve`]: in 3D the roll about the chord turns e_y towards the sample
/// farthest from the chord line, so that the learned shape does not depend on how the
/// demonstration was turned).
///
/// Fails with [`Error::NoChord`] when the chord is shorter than [`MIN_CHORD_FRACTION`] of the
/// extent.
///
/// ```
/// use decomp_core::{Trajectory, Vec3};
/// let t = Trajectory::from_xy(&[[1.0, 1.0], [2.0, 2.0], [1.0, 3.0]])?;
/// let f = primitives_dmp::demonstration_frame(&t)?;
/// assert!((f.to_chord(Vec3::new(2.0, 2.0, 0.0)) - Vec3::new(0.5, -0.5, 0.0)).norm() < 1e-12);
/// let closed = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 1.0], [0.0, 0.01]])?;
/// assert!(primitives_dmp::demonstration_frame(&closed).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn demonstration_frame(trajectory: &Trajectory) -> Result<ChordFrame> {
    if trajectory.is_wide() {
        // A DMP of this crate is a 2D or 3D curve in its chord frame.
        return Err(Error::JointSpace(trajectory.dim()));
    }
    let pts = trajectory.points();
    let (a, b) = (pts[0], pts[pts.len() - 1]);
    let chord = (b - a).norm();
    let extent = pts.iter().map(|p| (p - a).norm()).fold(0.0, f64::max);
    let no_chord = Error::NoChord { chord, extent };
    if chord < MIN_CHORD_FRACTION * extent || chord == 0.0 {
        return Err(no_chord);
    }
    ChordFrame::of_curve(trajectory.dim(), pts).ok_or(no_chord)
}

/// How well a learned DMP reproduces its demonstration: distances between the demonstration's
/// samples and the DMP at the same normalised times, in chord lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitError {
    /// Largest distance.
    pub max: f64,
    /// Root-mean-square distance.
    pub rms: f64,
}

/// A DMP learned from a demonstration, the frame that places it back on the demonstration, and
/// how well it does so.
#[derive(Debug, Clone)]
pub struct Learned {
    /// The DMP, in the chord frame; with an orientation channel ([`Dmp::orientation`]) when
    /// the demonstration is a pose demonstration.
    pub dmp: Dmp,
    /// The demonstration's chord frame ([`demonstration_frame`]).
    pub frame: ChordFrame,
    /// Reproduction error on the demonstration's own samples.
    pub fit: FitError,
    /// The orientation's reproduction error on the same samples, radians (pose
    /// demonstrations).
    pub orientation_fit: Option<FitError>,
}

/// How a [`Learner`] learns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LearnOptions {
    /// The method.
    pub method: Method,
    /// Regularisation lambda >= 0 (G + lambda diag(G)); `None`:
    /// [`Method::default_regularization`]. `Lwr` has none.
    pub regularization: Option<f64>,
    /// Whether the DMP starts at the demonstration's velocity (fitted by `Positions`, measured on
    /// the smoothed demonstration by `Ridge` and `Lwr`) rather than at rest. Default true: a
    /// demonstration cut from a longer movement starts moving, and one at rest gets v0 near 0.
    pub start_velocity: bool,
    /// Standard deviation, normalised time, of the Gaussian smoothing applied before
    /// differentiating for `Ridge` and `Lwr`; default 0.002 (two grid steps of the default grid).
    pub smoothing: f64,
    /// Whether identical samples at the start and end (the demonstrator at rest) are part of the
    /// movement; default false: the DMP learns the movement between them.
    pub keep_rest: bool,
}

impl Default for LearnOptions {
    fn default() -> Self {
        LearnOptions {
            method: Method::Positions,
            regularization: None,
            start_velocity: true,
            smoothing: 0.002,
            keep_rest: false,
        }
    }
}

/// The method-specific matrices, factored once per learner.
#[derive(Debug)]
enum Solver {
    /// Unit responses D = [r_1 .. r_N (v)] ((steps + 1) x unknowns), the Cholesky factor of
    /// G = D^T D + lambda diag(D^T D), and for the end constraint G^-1 c and c^T G^-1 c.
    Positions {
        design: Mat<f64>,
        llt: faer::linalg::solvers::Llt<f64>,
        gc: Vec<f64>,
        cgc: f64,
    },
    /// Cholesky factor of A^T A + lambda diag(A^T A) over the regressor table A.
    Ridge {
        llt: faer::linalg::solvers::Llt<f64>,
    },
    /// Per grid point and basis psi_i(x_k), and per basis sum_k psi_ik x_k^2.
    Lwr {
        psi: Vec<f64>,
        denominators: Vec<f64>,
    },
}

/// Learns DMPs of one configuration with one set of [`LearnOptions`]. Building a learner
/// tabulates the basis on the integration grid, the unit responses and the factored normal
/// matrix; every demonstration learned with it reuses them.
///
/// A demonstration is mapped to its chord frame ([`demonstration_frame`]); identical samples at
/// its start and end (the demonstrator at rest) are not part of the movement, which runs from the
/// last repeat of the first sample to the first repeat of the last (unless
/// [`LearnOptions::keep_rest`]). That movement is put in
/// normalised time s in [0, 1] (by its time stamps, else uniformly) and resampled on the grid
/// s_k = k / steps by a not-a-knot cubic spline ([`CubicSpline`]).
///
/// ```
/// use primitives_dmp::{DmpConfig, Learner, Method};
/// use decomp_core::Trajectory;
/// let pts: Vec<[f64; 2]> = (0..=200)
///     .map(|k| { let t = k as f64 / 200.0; [3.0 * t, (std::f64::consts::PI * t).sin()] })
///     .collect();
/// let learner = Learner::new(DmpConfig::with_basis(30), Method::Positions)?;
/// let learned = learner.learn(&Trajectory::from_xy(&pts)?)?;
/// assert!(learned.fit.max < 1e-3, "{:?}", learned.fit);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct Learner {
    model: Arc<Model>,
    options: LearnOptions,
    /// y(1) for w = e_i alone.
    end_row: Vec<f64>,
    /// The response to a unit start velocity alone, on the grid.
    velocity_response: Vec<f64>,
    solver: Solver,
}

impl Learner {
    /// A learner by `method` with the default options.
    pub fn new(config: DmpConfig, method: Method) -> Result<Self> {
        Self::with_options(
            config,
            LearnOptions {
                method,
                ..LearnOptions::default()
            },
        )
    }

    /// A learner with the given options.
    pub fn with_options(config: DmpConfig, options: LearnOptions) -> Result<Self> {
        config.validate()?;
        let method = options.method;
        let lambda = options
            .regularization
            .unwrap_or(method.default_regularization());
        if !(lambda.is_finite() && lambda >= 0.0) {
            return Err(Error::Config {
                field: "regularization",
                message: format!("must be finite and >= 0, got {lambda}"),
            });
        }
        if !(options.smoothing.is_finite() && options.smoothing >= 0.0) {
            return Err(Error::Config {
                field: "smoothing",
                message: format!("must be finite and >= 0, got {}", options.smoothing),
            });
        }
        let model = Arc::new(Model::new(config));
        let (m, n) = (model.grid_len(), model.basis.len());
        // Unit responses: the system from rest, no goal, forcing phi_i alone; then the free
        // response to a unit start velocity.
        let unknowns = n + usize::from(options.start_velocity);
        let mut design = Mat::<f64>::zeros(m, unknowns);
        let mut u = vec![0.0; m];
        let mut y = vec![0.0; m];
        let mut z = vec![0.0; m];
        for i in 0..n {
            model
                .step
                .propagate(0.0, model.regressors.col_as_slice(i), &mut y, &mut z);
            design.col_as_slice_mut(i).copy_from_slice(&y);
        }
        u.fill(0.0);
        let mut velocity_response = vec![0.0; m];
        model
            .step
            .propagate(1.0, &u, &mut velocity_response, &mut z);
        if options.start_velocity {
            design
                .col_as_slice_mut(n)
                .copy_from_slice(&velocity_response);
        }
        let end_row: Vec<f64> = (0..n).map(|i| design[(m - 1, i)]).collect();
        let solver = match method {
            Method::Positions => {
                let llt = factor(&design, lambda)?;
                let c = Mat::from_fn(unknowns, 1, |i, _| design[(m - 1, i)]);
                let gc = llt.solve(&c);
                let gc: Vec<f64> = (0..unknowns).map(|i| gc[(i, 0)]).collect();
                let cgc = (0..unknowns).map(|i| gc[i] * c[(i, 0)]).sum();
                Solver::Positions {
                    design,
                    llt,
                    gc,
                    cgc,
                }
            }
            Method::Ridge => Solver::Ridge {
                llt: factor(&model.regressors, lambda)?,
            },
            Method::Lwr => {
                let mut psi = vec![0.0; m * n];
                let mut denominators = vec![0.0; n];
                for (k, row) in psi.chunks_exact_mut(n).enumerate() {
                    let x = phase(&model.config, k as f64 / (m - 1) as f64);
                    model.basis.psi(x, row);
                    for (d, p) in denominators.iter_mut().zip(row.iter()) {
                        *d += p * x * x;
                    }
                }
                Solver::Lwr { psi, denominators }
            }
        };
        Ok(Learner {
            model,
            options,
            end_row,
            velocity_response,
            solver,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &DmpConfig {
        &self.model.config
    }

    /// The options.
    pub fn options(&self) -> &LearnOptions {
        &self.options
    }

    /// Learns a DMP from a demonstration (at least 2 samples, with a chord). A joint-space
    /// demonstration (D >= 4 coordinates) is folded into 3D about its chord first
    /// ([`Trajectory::folded`], as the decomposition reads N-D segments): the DMP is the shape
    /// of its fold, `frame` the fold's chord frame, and the fit's errors are bounds in R^D
    /// (the fold's largest distance from the demonstration added in quadrature).
    pub fn learn(&self, demonstration: &Trajectory) -> Result<Learned> {
        if demonstration.is_wide() {
            let (folded, off) = demonstration.folded()?;
            let mut learned = self.learn(&folded)?;
            let chord = demonstration.distance(0, demonstration.len() - 1);
            let off = off / chord;
            learned.fit.max = learned.fit.max.hypot(off);
            learned.fit.rms = learned.fit.rms.hypot(off);
            return Ok(learned);
        }
        let frame = demonstration_frame(demonstration)?;
        let pts = demonstration.points();
        let n = pts.len();
        // The movement runs from the last repeat of the first sample to the first repeat of the
        // last: identical samples at the ends are the demonstrator at rest, not moving.
        // A pose's sample is at rest when its orientation is unchanged too.
        let orientations = demonstration.orientations();
        let same = |a: usize, b: usize| {
            pts[a] == pts[b] && orientations.is_none_or(|o| o.get(a) == o.get(b))
        };
        let (first, last) = if self.options.keep_rest {
            (0, n - 1)
        } else {
            (
                (0..n).take_while(|&k| same(k, 0)).count() - 1,
                n - (0..n).rev().take_while(|&k| same(k, n - 1)).count(),
            )
        };
        let (t0, t1) = (demonstration.time(first), demonstration.time(last));
        let s: Vec<f64> = (0..n)
            .map(|k| ((demonstration.time(k) - t0) / (t1 - t0)).clamp(0.0, 1.0))
            .collect();
        let mut q: Vec<Vec3> = pts.iter().map(|&p| frame.to_chord(p)).collect();
        q[..=first].fill(Vec3::zeros());
        q[last..].fill(Vec3::x());
        let spline = CubicSpline::new(&s[first..=last], &q[first..=last])?;
        let steps = self.model.config.steps;
        let target: Vec<Vec3> = (0..=steps)
            .map(|k| spline.eval(k as f64 / steps as f64))
            .collect();
        let dmp = self.learn_chord(demonstration.dim(), &target)?;
        let mut max: f64 = 0.0;
        let mut sum = 0.0;
        for (&sk, qk) in s.iter().zip(&q) {
            let e = (dmp.position(sk) - qk).norm();
            max = max.max(e);
            sum += e * e;
        }
        let fit = FitError {
            max,
            rms: (sum / n as f64).sqrt(),
        };
        let (dmp, orientation_fit) = match orientations {
            Some(o) => {
                let (channel, fit) = learn_orientation(self, o, &s, first, last)?;
                (dmp.with_orientation(channel)?, Some(fit))
            }
            None => (dmp, None),
        };
        Ok(Learned {
            dmp,
            frame,
            fit,
            orientation_fit,
        })
    }

    /// Learns a DMP of dimension `dim` from a curve already in the chord frame, given at the
    /// grid s_k = k / steps (`steps + 1` points from 0 to e_x).
    pub fn learn_chord(&self, dim: usize, target: &[Vec3]) -> Result<Dmp> {
        if dim != 2 && dim != 3 {
            return Err(decomp_core::Error::Dimension(dim).into());
        }
        let (weights, v0) = self.solve(dim, Vec3::x(), target)?;
        Dmp::with_model(self.model.clone(), weights, v0)
    }

    /// The model the learner's DMPs share.
    pub(crate) fn model(&self) -> &Arc<Model> {
        &self.model
    }

    /// The weights (one row per dimension) and start velocity of the system that runs from 0
    /// towards `goal` along `target`, given at the grid s_k = k / steps (`steps + 1` points
    /// from 0 to `goal`), by the learner's method; the rollout ends at the goal.
    pub(crate) fn solve(
        &self,
        dim: usize,
        goal: Vec3,
        target: &[Vec3],
    ) -> Result<(Vec<Vec<f64>>, Vec3)> {
        let m = self.model.grid_len();
        if target.len() != m {
            return Err(Error::Weights(format!(
                "a chord-frame target needs {m} grid points, got {}",
                target.len()
            )));
        }
        if let Some(k) = target.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(Error::Weights(format!("target point {k} is not finite")));
        }
        let goal = |d: usize| goal[d];
        let beta = &self.model.goal_response;
        let n = self.model.basis.len();
        let m1 = m - 1;
        let (mut weights, v0): (Vec<Vec<f64>>, Vec3) = match &self.solver {
            Solver::Positions {
                design,
                llt,
                gc,
                cgc,
            } => {
                let r = Mat::from_fn(m, dim, |k, d| target[k][d] - goal(d) * beta[k]);
                let w0 = llt.solve(design.transpose() * &r);
                let unknowns = design.ncols();
                let mut v0 = Vec3::zeros();
                let weights = (0..dim)
                    .map(|d| {
                        let w: Vec<f64> = (0..unknowns).map(|i| w0[(i, d)]).collect();
                        let end: f64 = (0..unknowns).map(|i| design[(m1, i)] * w[i]).sum();
                        let miss = r[(m1, d)] - end;
                        let mut w: Vec<f64> =
                            w.iter().zip(gc).map(|(w, g)| w + g * miss / cgc).collect();
                        if unknowns > n {
                            v0[d] = w[n];
                            w.truncate(n);
                        }
                        w
                    })
                    .collect();
                (weights, v0)
            }
            Solver::Ridge { llt } => {
                let (f, v0) = self.forcing_target(dim, goal, target);
                let fm = Mat::from_fn(m, dim, |k, d| f[d][k]);
                let w = llt.solve(self.model.regressors.transpose() * &fm);
                let weights = (0..dim)
                    .map(|d| (0..n).map(|i| w[(i, d)]).collect())
                    .collect();
                (weights, v0)
            }
            Solver::Lwr { psi, denominators } => {
                let (f, v0) = self.forcing_target(dim, goal, target);
                let weights = (0..dim)
                    .map(|d| {
                        let mut num = vec![0.0; n];
                        for (k, row) in psi.chunks_exact(n).enumerate() {
                            let x = phase(&self.model.config, k as f64 / m1 as f64);
                            for (acc, p) in num.iter_mut().zip(row) {
                                *acc += p * x * f[d][k];
                            }
                        }
                        num.iter()
                            .zip(denominators)
                            .map(|(a, b)| if *b > 0.0 { a / b } else { 0.0 })
                            .collect()
                    })
                    .collect();
                (weights, v0)
            }
        };
        if self.options.method != Method::Positions {
            // The smallest weight change that ends the rollout at the goal.
            let cc = dot(&self.end_row, &self.end_row);
            let v_end = self.velocity_response[m1];
            for (d, w) in weights.iter_mut().enumerate() {
                let miss = goal(d) * (1.0 - beta[m1]) - v0[d] * v_end - dot(&self.end_row, w);
                w.iter_mut()
                    .zip(&self.end_row)
                    .for_each(|(w, c)| *w += c * miss / cc);
            }
        }
        Ok((weights, v0))
    }

    /// f_d = y'' - alpha_z (beta_z (g - y) - y') on the grid, from the target smoothed by a
    /// Gaussian (ends reflected through their end point, which keeps position and slope there)
    /// and central differences; and the start velocity (zero unless it is learned).
    fn forcing_target(
        &self,
        dim: usize,
        goal: impl Fn(usize) -> f64,
        target: &[Vec3],
    ) -> (Vec<Vec<f64>>, Vec3) {
        let c = &self.model.config;
        let m = target.len();
        let h = 1.0 / (m - 1) as f64;
        let sigma = self.options.smoothing / h;
        let mut v0 = Vec3::zeros();
        let f = (0..dim)
            .map(|d| {
                let y: Vec<f64> = smooth(&target.iter().map(|p| p[d]).collect::<Vec<_>>(), sigma);
                let v = gradient(&y, h);
                let a = gradient(&v, h);
                if self.options.start_velocity {
                    v0[d] = v[0];
                }
                let g = goal(d);
                (0..m)
                    .map(|k| a[k] - c.alpha_z * (c.beta_z() * (g - y[k]) - v[k]))
                    .collect()
            })
            .collect();
        (f, v0)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

/// Cholesky factor of G + lambda diag(G), G = A^T A.
fn factor(a: &Mat<f64>, lambda: f64) -> Result<faer::linalg::solvers::Llt<f64>> {
    let mut g = a.transpose() * a;
    for i in 0..g.nrows() {
        g[(i, i)] *= 1.0 + lambda;
    }
    g.llt(Side::Lower)
        .map_err(|e| Error::Singular(format!("{e:?}; raise the regularization")))
}

/// Gaussian smoothing with standard deviation `sigma` samples; ends reflected oddly.
fn smooth(y: &[f64], sigma: f64) -> Vec<f64> {
    if sigma < 0.1 {
        return y.to_vec();
    }
    let m = y.len() as isize;
    let radius = (4.0 * sigma).ceil() as isize;
    let kernel: Vec<f64> = (-radius..=radius)
        .map(|j| (-(j * j) as f64 / (2.0 * sigma * sigma)).exp())
        .collect();
    let norm: f64 = kernel.iter().sum();
    let at = |k: isize| -> f64 {
        if k < 0 {
            let r = (-k).min(m - 1);
            2.0 * y[0] - y[r as usize]
        } else if k >= m {
            let r = (2 * (m - 1) - k).max(0);
            2.0 * y[(m - 1) as usize] - y[r as usize]
        } else {
            y[k as usize]
        }
    };
    (0..m)
        .map(|k| {
            kernel
                .iter()
                .zip(-radius..=radius)
                .map(|(w, j)| w * at(k + j))
                .sum::<f64>()
                / norm
        })
        .collect()
}

/// Central differences inside, one-sided second-order differences at the ends.
fn gradient(y: &[f64], h: f64) -> Vec<f64> {
    let m = y.len();
    if m < 3 {
        let d = (y[m - 1] - y[0]) / (h * (m - 1).max(1) as f64);
        return vec![d; m];
    }
    let mut g = vec![0.0; m];
    g[0] = (-3.0 * y[0] + 4.0 * y[1] - y[2]) / (2.0 * h);
    g[m - 1] = (3.0 * y[m - 1] - 4.0 * y[m - 2] + y[m - 3]) / (2.0 * h);
    for k in 1..m - 1 {
        g[k] = (y[k + 1] - y[k - 1]) / (2.0 * h);
    }
    g
}
