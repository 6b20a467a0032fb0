//! The transformation system discretised exactly, and the tables a [`DmpConfig`] shares between
//! all DMPs that use it.

use faer::Mat;
use nalgebra::Matrix4;

use crate::DmpConfig;
use crate::config::Basis;

/// One step of the transformation system in normalised time (tau = 1), exact for an input that
/// is linear over the step (first-order hold):
///
/// [y, z]_{k+1} = A [y, z]_k + b0 u_k + b1 u_{k+1},  u = alpha_z beta_z g + f.
///
/// The matrices come from the exponential of the augmented system
/// d/dt [y, z, u, u'] = [[0, 1, 0, 0], [-alpha_z beta_z, -alpha_z, 1, 0], [0, 0, 0, 1], 0].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Step {
    a: [[f64; 2]; 2],
    b0: [f64; 2],
    b1: [f64; 2],
}

impl Step {
    /// The step of length `h` (normalised time).
    pub(crate) fn new(config: &DmpConfig, h: f64) -> Self {
        let (az, bz) = (config.alpha_z, config.beta_z());
        #[rustfmt::skip]
        let m = Matrix4::new(
            0.0, 1.0, 0.0, 0.0,
            -az * bz, -az, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            0.0, 0.0, 0.0, 0.0,
        ) * h;
        let e = m.exp();
        // s(h) = E11 s + E12 u_k + E13 u', with u' = (u_{k+1} - u_k) / h.
        let g0 = [e[(0, 2)] - e[(0, 3)] / h, e[(1, 2)] - e[(1, 3)] / h];
        let g1 = [e[(0, 3)] / h, e[(1, 3)] / h];
        Step {
            a: [[e[(0, 0)], e[(0, 1)]], [e[(1, 0)], e[(1, 1)]]],
            b0: g0,
            b1: g1,
        }
    }

    /// Advances the state (y, z) by one step under inputs u_k, u_{k+1}.
    #[inline]
    pub(crate) fn advance(&self, y: f64, z: f64, u0: f64, u1: f64) -> (f64, f64) {
        (
            self.a[0][0] * y + self.a[0][1] * z + self.b0[0] * u0 + self.b1[0] * u1,
            self.a[1][0] * y + self.a[1][1] * z + self.b0[1] * u0 + self.b1[1] * u1,
        )
    }

    /// Runs the system from y = 0, z = `z0` under inputs `u`, writing y and z (= dy/dt) at each
    /// input's time.
    pub(crate) fn propagate(&self, z0: f64, u: &[f64], y: &mut [f64], z: &mut [f64]) {
        let (mut yk, mut zk) = (0.0, z0);
        y[0] = 0.0;
        z[0] = z0;
        for k in 1..u.len() {
            (yk, zk) = self.advance(yk, zk, u[k - 1], u[k]);
            y[k] = yk;
            z[k] = zk;
        }
    }
}

/// What every DMP of one configuration shares: the basis, the exact step of the integration grid
/// s_k = k / steps, the forcing regressors at the grid and the response to the goal alone.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Model {
    pub(crate) config: DmpConfig,
    pub(crate) basis: Basis,
    pub(crate) step: Step,
    /// Row k, column i: phi_i(x(s_k)) ((steps + 1) x N).
    pub(crate) regressors: Mat<f64>,
    /// Position of the system driven by the goal g = 1 alone (no forcing), at the grid.
    pub(crate) goal_response: Vec<f64>,
}

impl Model {
    /// Tabulates `config`, which must be valid.
    pub(crate) fn new(config: DmpConfig) -> Self {
        let basis = Basis::new(&config);
        let n = basis.len();
        let m = config.steps;
        let mut regressors = Mat::<f64>::zeros(m + 1, n);
        let mut row = vec![0.0; n];
        for k in 0..=m {
            basis.regressors(phase(&config, k as f64 / m as f64), &mut row);
            for (i, v) in row.iter().enumerate() {
                regressors[(k, i)] = *v;
            }
        }
        let step = Step::new(&config, 1.0 / m as f64);
        let u = vec![config.alpha_z * config.beta_z(); m + 1];
        let mut goal_response = vec![0.0; m + 1];
        let mut z = vec![0.0; m + 1];
        step.propagate(0.0, &u, &mut goal_response, &mut z);
        Model {
            config,
            basis,
            step,
            regressors,
            goal_response,
        }
    }

    /// Grid points s_k, k = 0..=steps.
    pub(crate) fn grid_len(&self) -> usize {
        self.config.steps + 1
    }
}

/// The phase x(s) = exp(-alpha_x s) at normalised time s.
pub(crate) fn phase(config: &DmpConfig, s: f64) -> f64 {
    (-config.alpha_x * s).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step agrees with a fine RK4 integration of the continuous system under a smooth input.
    #[test]
    fn exact_step_matches_rk4() {
        let c = DmpConfig::default();
        let u = |t: f64| 40.0 * (7.0 * t).sin() + 156.25;
        let (az, bz) = (c.alpha_z, c.beta_z());
        let rhs = |t: f64, y: f64, z: f64| (z, az * (-bz * y - z) + u(t));
        let (mut y, mut z) = (0.0, 0.0);
        let n = 100_000;
        let h = 1.0 / n as f64;
        for k in 0..n {
            let t = k as f64 * h;
            let k1 = rhs(t, y, z);
            let k2 = rhs(t + h / 2.0, y + h / 2.0 * k1.0, z + h / 2.0 * k1.1);
            let k3 = rhs(t + h / 2.0, y + h / 2.0 * k2.0, z + h / 2.0 * k2.1);
            let k4 = rhs(t + h, y + h * k3.0, z + h * k3.1);
            y += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            z += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        let step = Step::new(&c, 1e-3);
        let inputs: Vec<f64> = (0..=1000).map(|k| u(k as f64 * 1e-3)).collect();
        let mut ys = vec![0.0; 1001];
        let mut zs = vec![0.0; 1001];
        step.propagate(0.0, &inputs, &mut ys, &mut zs);
        // First-order hold errs by O(h^2) in the input: about 1e-6 here.
        assert!((ys[1000] - y).abs() < 1e-6, "{} vs {y}", ys[1000]);
        assert!((zs[1000] - z).abs() < 1e-5, "{} vs {z}", zs[1000]);
    }

    #[test]
    fn goal_response_settles_at_the_goal() {
        let m = Model::new(DmpConfig::default());
        let end = m.goal_response[m.grid_len() - 1];
        assert!((end - 1.0).abs() < 1e-3, "{end}");
        assert!(m.goal_response.windows(2).all(|w| w[1] >= w[0]));
    }
}
