//! Measurement noise: how far a demonstration's samples scatter about the movement they record.

use crate::Trajectory;

/// How many noise standard deviations the built-in tolerance test adds to its brush bound
/// ([`crate::StopRule::Within`]): a segment is accepted when its largest aligned error is at
/// most t w + `NOISE_ALLOWANCE` sigma. Chosen by measurement, see `docs/algorithm.md`.
pub const NOISE_ALLOWANCE: f64 = 3.0;

/// The measurement noise the stop test allows for, input units, when `sigma` is measured per
/// coordinate of samples of `dim` coordinates: sigma scaled by
/// `noise_allowance(dim) / NOISE_ALLOWANCE`, so that the test's `NOISE_ALLOWANCE` sigma becomes
/// [`noise_allowance`] sigma (the same in 2D and 3D).
pub(crate) fn allowed_noise(sigma: f64, dim: usize) -> f64 {
    sigma * (noise_allowance(dim) / NOISE_ALLOWANCE)
}

/// The noise allowance for samples of `dim` coordinates, in units of the per-coordinate sigma:
/// [`NOISE_ALLOWANCE`] in 2D and 3D; in D >= 4 dimensions the level that the Euclidean norm of D
/// independent N(0, sigma^2) coordinates exceeds as rarely as that of two exceeds 3 sigma
/// (probability e^(-9/2), about 1.1 %): sqrt of the chi-square quantile, by the Wilson-Hilferty
/// approximation D (1 - 2 / (9 D) + z sqrt(2 / (9 D)))^3 with z chosen so that D = 2 gives 3
/// exactly. About 4.27 for D = 7 and 5.09 for D = 12 (docs/algorithm.md, Section 1).
pub fn noise_allowance(dim: usize) -> f64 {
    if dim <= 3 {
        return NOISE_ALLOWANCE;
    }
    let d = dim as f64;
    // (1 - 1/9 + z / 3)^3 = 9 / 2 for D = 2.
    let z = 3.0 * (4.5f64.cbrt() - 8.0 / 9.0);
    let h = 2.0 / (9.0 * d);
    (d * (1.0 - h + z * h.sqrt()).powi(3)).sqrt()
}

/// Fewest samples from which the noise is estimated; shorter trajectories are taken as exact.
/// The medians behind the estimate need a few dozen differences to mean anything: on a handful
/// of samples the stroke's own shape would pass for noise.
pub const MIN_NOISE_SAMPLES: usize = 16;

/// Scale factor from the median absolute value to the standard deviation of a normal variable.
const MAD_TO_SIGMA: f64 = 1.482_602_218_505_602;

impl Trajectory {
    /// A robust estimate of the measurement noise, sigma per coordinate in input units.
    ///
    /// For samples x_k = c(t_k) + n_k of a smooth movement c with independent noise n_k of
    /// standard deviation sigma, the second difference at lag h,
    /// d_k = x_{k-h} - 2 x_k + x_{k+h}, is h^2 c'' dt^2 plus noise of variance 6 sigma^2. With
    /// m_h the median absolute d over all samples and coordinates, scaled to a standard deviation
    /// (x 1.4826), m_h^2 = h^4 s^2 + 6 sigma^2 where s is the typical c'' dt^2; lags 1 and 2
    /// give sigma^2 = (16 m_1^2 - m_2^2) / 90, clamped at 0. The second lag removes the
    /// curvature of sparsely sampled strokes, which lag 1 alone would count as noise; the
    /// medians ignore the few large differences at corners and pen jumps. The estimate is 0 for
    /// fewer than [`MIN_NOISE_SAMPLES`] samples.
    ///
    /// ```
    /// use decomp_core::Trajectory;
    /// // A parabola sampled sparsely: second differences are all equal, and no noise is left.
    /// let parabola: Vec<[f64; 2]> = (0..20).map(|k| [k as f64, (k * k) as f64]).collect();
    /// assert!(Trajectory::from_xy(&parabola)?.noise_sigma() < 1e-12);
    /// // A line jittered by +-0.5 in turn: noise is found.
    /// let jitter: Vec<[f64; 2]> = (0..20)
    ///     .map(|k| { let j = if k % 2 == 0 { 0.5 } else { -0.5 }; [k as f64 + j, 2.0 * k as f64 - j] })
    ///     .collect();
    /// assert!(Trajectory::from_xy(&jitter)?.noise_sigma() > 0.3);
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn noise_sigma(&self) -> f64 {
        if self.is_wide() {
            return self.wide_noise_sigma();
        }
        let p = self.points();
        if p.len() < MIN_NOISE_SAMPLES {
            return 0.0;
        }
        let dim = self.dim();
        let median_abs = |lag: usize| {
            let mut d: Vec<f64> = (lag..p.len() - lag)
                .flat_map(|k| {
                    let s = p[k - lag] - 2.0 * p[k] + p[k + lag];
                    (0..dim).map(move |c| s[c].abs())
                })
                .collect();
            let mid = d.len() / 2;
            let (_, median, _) = d.select_nth_unstable_by(mid, f64::total_cmp);
            *median * MAD_TO_SIGMA
        };
        let (m1, m2) = (median_abs(1), median_abs(2));
        // m_h^2 = h^4 s^2 + 6 sigma^2 for a locally constant c'' dt^2 = s.
        ((16.0 * m1 * m1 - m2 * m2) / 90.0).max(0.0).sqrt()
    }

    /// [`Trajectory::noise_sigma`] in D >= 4 dimensions: the same estimate over every
    /// coordinate's second differences.
    fn wide_noise_sigma(&self) -> f64 {
        let n = self.len();
        if n < MIN_NOISE_SAMPLES {
            return 0.0;
        }
        let median_abs = |lag: usize| {
            let mut d: Vec<f64> = (lag..n - lag)
                .flat_map(|k| {
                    let (a, p, b) = (self.sample(k - lag), self.sample(k), self.sample(k + lag));
                    (0..self.dim()).map(move |c| (a[c] - 2.0 * p[c] + b[c]).abs())
                })
                .collect();
            let mid = d.len() / 2;
            let (_, median, _) = d.select_nth_unstable_by(mid, f64::total_cmp);
            *median * MAD_TO_SIGMA
        };
        let (m1, m2) = (median_abs(1), median_abs(2));
        ((16.0 * m1 * m1 - m2 * m2) / 90.0).max(0.0).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use crate::Trajectory;

    /// A deterministic uniform sequence in [-1, 1] (a linear congruential generator).
    fn uniform(n: usize, mut state: u64) -> Vec<f64> {
        (0..n)
            .map(|_| {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            })
            .collect()
    }

    #[test]
    fn estimates_uniform_noise_on_a_circle() {
        let n = 2000;
        let a = 0.02;
        let (nx, ny) = (uniform(n, 1), uniform(n, 2));
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let t = k as f64 / n as f64 * std::f64::consts::TAU;
                [t.cos() + a * nx[k], t.sin() + a * ny[k]]
            })
            .collect();
        let sigma = a / 3f64.sqrt();
        let est = Trajectory::from_xy(&pts).unwrap().noise_sigma();
        assert!(
            (est / sigma - 1.0).abs() < 0.15,
            "estimate {est}, true {sigma}"
        );
    }

    /// P(chi^2_D > x): the regularised upper incomplete gamma Q(D / 2, x / 2), by its series.
    fn chi_square_tail(d: usize, x: f64) -> f64 {
        let (s, h) = (d as f64 / 2.0, x / 2.0);
        // Gamma(s + 1) for integer and half-integer s.
        let mut gamma = if d.is_multiple_of(2) {
            1.0
        } else {
            std::f64::consts::PI.sqrt() / 2.0
        };
        let mut k = if d.is_multiple_of(2) { 1.0 } else { 1.5 };
        while k <= s + 1e-9 {
            gamma *= k;
            k += 1.0;
        }
        let (mut term, mut sum) = (1.0, 1.0);
        for k in 1..500 {
            term *= h / (s + k as f64);
            sum += term;
        }
        1.0 - h.powf(s) * (-h).exp() / gamma * sum
    }

    #[test]
    fn the_noise_allowance_in_d_is_as_rare_as_three_sigma_in_2d() {
        use super::{NOISE_ALLOWANCE, noise_allowance};
        assert_eq!(noise_allowance(2), NOISE_ALLOWANCE);
        assert_eq!(noise_allowance(3), NOISE_ALLOWANCE);
        let rare = chi_square_tail(2, 9.0);
        assert!((rare - (-4.5f64).exp()).abs() < 1e-12);
        for d in [4, 7, 12, 64] {
            let a = noise_allowance(d);
            let tail = chi_square_tail(d, a * a);
            assert!(
                (tail / rare - 1.0).abs() < 0.1,
                "D = {d}: {a}, tail {tail} vs {rare}"
            );
            assert!(a > noise_allowance(d - 1));
        }
    }

    #[test]
    fn smooth_dense_curve_has_almost_no_noise() {
        let pts: Vec<[f64; 2]> = (0..500)
            .map(|k| {
                let t = k as f64 / 500.0 * std::f64::consts::TAU;
                [t.cos(), (2.0 * t).sin()]
            })
            .collect();
        assert!(Trajectory::from_xy(&pts).unwrap().noise_sigma() < 1e-3);
    }
}
