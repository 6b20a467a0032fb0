//! [`DmpConfig`]: gains, basis functions and integration step of a DMP, and the basis itself.

use serde::{Deserialize, Serialize};

use crate::{Error, Result};

/// Default number of basis functions per dimension.
pub const DEFAULT_BASIS: usize = 30;
/// Default spring gain alpha_z.
pub const DEFAULT_ALPHA_Z: f64 = 25.0;
/// Default phase decay alpha_x = ln 100: the phase falls from 1 to 1 % over the movement.
pub const DEFAULT_ALPHA_X: f64 = std::f64::consts::LN_10 * 2.0;
/// Default height at which neighbouring basis functions cross: e^(-1/4), the usual widths
/// h_i = 1 / (c_{i+1} - c_i)^2.
pub const DEFAULT_OVERLAP: f64 = 0.778_800_783_071_404_9;
/// Default integration steps over the movement (normalised time step 1e-3).
pub const DEFAULT_STEPS: usize = 1000;

const MAX_BASIS: usize = 500;
const MAX_STEPS: usize = 1_000_000;
const MAX_TABLE: usize = 10_000_000;

fn default_basis() -> usize {
    DEFAULT_BASIS
}
fn default_alpha_z() -> f64 {
    DEFAULT_ALPHA_Z
}
fn default_alpha_x() -> f64 {
    DEFAULT_ALPHA_X
}
fn default_steps() -> usize {
    DEFAULT_STEPS
}
fn default_overlap() -> f64 {
    DEFAULT_OVERLAP
}

/// The parameters of a discrete DMP (Ijspeert et al. 2013) in normalised time.
///
/// Transformation system, canonical system and forcing term, with tau the movement's duration:
///
/// - tau z' = alpha_z (beta_z (g - y) - z) + f(x),  tau y' = z
/// - tau x' = -alpha_x x, x(0) = 1
/// - f(x) = (sum_i psi_i(x) w_i / sum_i psi_i(x)) x |g - y0|,  psi_i(x) = exp(-h_i (x - c_i)^2)
///
/// The centres c_i = exp(-alpha_x t_i) sit at evenly spaced times t_i = i / (N - 1) of the
/// movement, and the widths come from the spacing: h_i = 1 / (c_{i+1} - c_i)^2 (the last basis
/// takes its neighbour's width), so neighbours cross at exp(-1/4) of their peak. A DMP of
/// decomp lives in the chord frame, where y0 = 0, g = e_x and |g - y0| = 1.
///
/// Defaults: `basis` 30, `alpha_z` 25, `beta_z` alpha_z / 4 (critical damping), `alpha_x` ln 100
/// (x(tau) = 0.01), `steps` 1000 (the integration grid, normalised step 1e-3).
///
/// ```
/// use primitives_dmp::DmpConfig;
/// let c = DmpConfig::default();
/// assert_eq!((c.basis, c.alpha_z, c.beta_z(), c.steps), (30, 25.0, 6.25, 1000));
/// assert!(((-c.alpha_x).exp() - 0.01).abs() < 1e-12);
/// assert!(DmpConfig { basis: 1, ..c }.validate().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DmpConfig {
    /// Number N of Gaussian basis functions per dimension, 2 to 500.
    #[serde(default = "default_basis")]
    pub basis: usize,
    /// Spring gain alpha_z > 0.
    #[serde(default = "default_alpha_z")]
    pub alpha_z: f64,
    /// Damper gain beta_z > 0; `None` means alpha_z / 4 (critical damping).
    #[serde(default, skip_serializing_if = "Option::is_none", rename = "beta_z")]
    pub beta: Option<f64>,
    /// Phase decay alpha_x > 0.
    #[serde(default = "default_alpha_x")]
    pub alpha_x: f64,
    /// Height in (0, 1) at which neighbouring basis functions cross: the widths are
    /// h_i = -4 ln(overlap) / (c_{i+1} - c_i)^2.
    #[serde(default = "default_overlap")]
    pub overlap: f64,
    /// Integration steps over the movement's duration, 10 to 1 000 000, with (steps + 1) x basis at
    /// most 10 000 000 (the tables' size).
    #[serde(default = "default_steps")]
    pub steps: usize,
}

impl Default for DmpConfig {
    fn default() -> Self {
        DmpConfig {
            basis: DEFAULT_BASIS,
            alpha_z: DEFAULT_ALPHA_Z,
            beta: None,
            alpha_x: DEFAULT_ALPHA_X,
            overlap: DEFAULT_OVERLAP,
            steps: DEFAULT_STEPS,
        }
    }
}

impl DmpConfig {
    /// The default configuration with `basis` basis functions.
    pub fn with_basis(basis: usize) -> Self {
        DmpConfig {
            basis,
            ..Self::default()
        }
    }

    /// The damper gain beta_z.
    pub fn beta_z(&self) -> f64 {
        self.beta.unwrap_or(self.alpha_z / 4.0)
    }

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &'static str, message: String| Err(Error::Config { field, message });
        if !(2..=MAX_BASIS).contains(&self.basis) {
            return bad(
                "basis",
                format!("must be 2 to {MAX_BASIS}, got {}", self.basis),
            );
        }
        for (field, v, max) in [
            ("alpha_z", self.alpha_z, 1e4),
            ("beta_z", self.beta_z(), 1e4),
            ("alpha_x", self.alpha_x, 100.0),
        ] {
            if !(v.is_finite() && v > 0.0 && v <= max) {
                return bad(field, format!("must be finite, > 0 and <= {max}, got {v}"));
            }
        }
        if !(self.overlap > 0.01 && self.overlap < 0.99) {
            return bad(
                "overlap",
                format!("must be between 0.01 and 0.99, got {}", self.overlap),
            );
        }
        if !(10..=MAX_STEPS).contains(&self.steps) {
            return bad(
                "steps",
                format!("must be 10 to {MAX_STEPS}, got {}", self.steps),
            );
        }
        // The tables are (steps + 1) x basis numbers; keep them under 80 MB.
        if (self.steps + 1) * self.basis > MAX_TABLE {
            return bad(
                "steps",
                format!(
                    "x basis = {} x {} needs tables over {MAX_TABLE} numbers; use fewer",
                    self.steps, self.basis
                ),
            );
        }
        Ok(())
    }
}

/// The Gaussian basis of the forcing term: centres and widths in phase x.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Basis {
    centres: Vec<f64>,
    widths: Vec<f64>,
}

impl Basis {
    pub(crate) fn new(config: &DmpConfig) -> Self {
        let n = config.basis;
        let centres: Vec<f64> = (0..n)
            .map(|i| (-config.alpha_x * i as f64 / (n - 1) as f64).exp())
            .collect();
        let mut widths: Vec<f64> = centres
            .windows(2)
            .map(|w| -4.0 * config.overlap.ln() / (w[1] - w[0]).powi(2))
            .collect();
        widths.push(widths[n - 2]);
        Basis { centres, widths }
    }

    pub(crate) fn len(&self) -> usize {
        self.centres.len()
    }

    /// The unnormalised activations psi_i(x).
    pub(crate) fn psi(&self, x: f64, out: &mut [f64]) {
        for ((o, &c), &h) in out.iter_mut().zip(&self.centres).zip(&self.widths) {
            *o = (-h * (x - c) * (x - c)).exp();
        }
    }

    /// The forcing regressors phi_i(x) = psi_i(x) x / sum_j psi_j(x), so that f = phi . w.
    ///
    /// Computed as exp(-(e_i - e_min)) with e_i = h_i (x - c_i)^2, which cancels in the ratio and
    /// never underflows (far past the movement's end every psi_i does); terms below e^-40 of the
    /// largest are zero without an exponential, changing the sum by less than 4e-18 of itself.
    pub(crate) fn regressors(&self, x: f64, out: &mut [f64]) {
        let mut least = f64::INFINITY;
        for ((o, &c), &h) in out.iter_mut().zip(&self.centres).zip(&self.widths) {
            *o = h * (x - c) * (x - c);
            least = least.min(*o);
        }
        let mut sum = 0.0;
        for o in out.iter_mut() {
            let e = *o - least;
            *o = if e > 40.0 { 0.0 } else { (-e).exp() };
            sum += *o;
        }
        // The largest term is 1, so the sum is at least 1.
        let scale = x / sum;
        out.iter_mut().for_each(|o| *o *= scale);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_covers_the_movement() {
        let c = DmpConfig::default();
        let b = Basis::new(&c);
        assert_eq!(b.len(), 30);
        let mut out = vec![0.0; 30];
        for k in 0..=100 {
            let x = (-c.alpha_x * k as f64 / 100.0).exp();
            b.psi(x, &mut out);
            assert!(out.iter().sum::<f64>() > c.overlap - 1e-12);
            b.regressors(x, &mut out);
            assert!((out.iter().sum::<f64>() - x).abs() < 1e-12);
        }
    }

    #[test]
    fn bad_parameters_name_their_field() {
        let c = DmpConfig::default();
        for (bad, field) in [
            (DmpConfig { alpha_z: -1.0, ..c }, "alpha_z"),
            (
                DmpConfig {
                    beta: Some(f64::NAN),
                    ..c
                },
                "beta_z",
            ),
            (DmpConfig { alpha_x: 0.0, ..c }, "alpha_x"),
            (DmpConfig { steps: 5, ..c }, "steps"),
            (DmpConfig { overlap: 1.0, ..c }, "overlap"),
            (
                DmpConfig {
                    steps: 1_000_000,
                    basis: 50,
                    ..c
                },
                "steps",
            ),
            (DmpConfig { basis: 10_000, ..c }, "basis"),
        ] {
            match bad.validate() {
                Err(Error::Config { field: f, .. }) => assert_eq!(f, field),
                other => panic!("{other:?}"),
            }
        }
    }
}
