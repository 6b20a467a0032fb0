//! [`CubicSpline`]: the C2 interpolating cubic through points given at increasing parameters.

use crate::{Error, Result, Vec3};

/// The C2 piecewise cubic x(t) through samples (t_k, x_k), k = 0..n-1, with t strictly increasing.
///
/// End conditions are **not-a-knot**: the third derivative is continuous across t_1 and t_{n-2},
/// so the first and last two pieces are one cubic each. Unlike the natural spline (x'' = 0 at the
/// ends, which bends every curve straight at its ends and errs by O(h^2) there), not-a-knot errs
/// by O(h^4) everywhere on smooth curves and needs no end derivative the data do not give. Two
/// samples give the straight line, three the parabola through them.
///
/// Each piece is evaluated in Hermite form from the end values and the slopes s_k = x'(t_k),
/// which solve the tridiagonal system of C2 continuity
///
/// dt_k s_{k-1} + 2 (dt_{k-1} + dt_k) s_k + dt_{k-1} s_{k+1} = 3 (dt_k m_{k-1} + dt_{k-1} m_k),
///
/// with dt_k = t_{k+1} - t_k and m_k = (x_{k+1} - x_k) / dt_k, closed by the two not-a-knot rows.
/// Outside [t_0, t_{n-1}] the end pieces are extended.
///
/// ```
/// use decomp_core::{CubicSpline, Vec3};
/// // Samples of the cubic x = t^3: the spline reproduces it exactly.
/// let t: Vec<f64> = (0..6).map(|k| k as f64 / 5.0).collect();
/// let x: Vec<Vec3> = t.iter().map(|&t| Vec3::new(t * t * t, t, 0.0)).collect();
/// let spline = CubicSpline::new(&t, &x)?;
/// assert!((spline.eval(0.33).x - 0.33f64.powi(3)).abs() < 1e-12);
/// assert!((spline.derivative(0.5).x - 0.75).abs() < 1e-12);
/// # Ok::<(), decomp_core::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    t: Vec<f64>,
    x: Vec<Vec3>,
    slope: Vec<Vec3>,
}

impl CubicSpline {
    /// The spline through `x[k]` at `t[k]`; needs two samples or more, finite values and strictly
    /// increasing `t`.
    pub fn new(t: &[f64], x: &[Vec3]) -> Result<Self> {
        let n = t.len();
        if x.len() != n {
            return Err(Error::TimeCount {
                times: n,
                samples: x.len(),
            });
        }
        if n < 2 {
            return Err(Error::TooFewSamples(n));
        }
        for (index, (&tk, xk)) in t.iter().zip(x).enumerate() {
            if !tk.is_finite() {
                return Err(Error::NonFinite { index, what: "t" });
            }
            if let Some(k) = (0..3).find(|&k| !xk[k].is_finite()) {
                return Err(Error::NonFinite {
                    index,
                    what: ["x", "y", "z"][k],
                });
            }
            if index > 0 && tk <= t[index - 1] {
                return Err(Error::TimeNotIncreasing {
                    index,
                    previous: t[index - 1],
                    value: tk,
                });
            }
        }
        let dt: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let m: Vec<Vec3> = x
            .windows(2)
            .zip(&dt)
            .map(|(w, &h)| (w[1] - w[0]) / h)
            .collect();
        let slope = match n {
            2 => vec![m[0], m[0]],
            3 => {
                // The parabola through three points: its slope at each sample.
                let (h0, h1) = (dt[0], dt[1]);
                let curvature = (m[1] - m[0]) / (h0 + h1);
                vec![
                    m[0] - curvature * h0,
                    m[0] + curvature * h0,
                    m[1] + curvature * h1,
                ]
            }
            _ => not_a_knot_slopes(&dt, &m),
        };
        Ok(CubicSpline {
            t: t.to_vec(),
            x: x.to_vec(),
            slope,
        })
    }

    /// The parameter range [t_0, t_{n-1}].
    pub fn domain(&self) -> (f64, f64) {
        (self.t[0], self.t[self.t.len() - 1])
    }

    /// The piece holding `t` (end pieces extended) and the local coordinate u in [0, 1] there.
    fn locate(&self, t: f64) -> (usize, f64, f64) {
        let last = self.t.len() - 2;
        let k = self
            .t
            .partition_point(|&tk| tk <= t)
            .saturating_sub(1)
            .min(last);
        let h = self.t[k + 1] - self.t[k];
        (k, (t - self.t[k]) / h, h)
    }

    /// x(t).
    pub fn eval(&self, t: f64) -> Vec3 {
        let (k, u, h) = self.locate(t);
        hermite(
            self.x[k],
            self.slope[k] * h,
            self.x[k + 1],
            self.slope[k + 1] * h,
            u,
        )
    }

    /// x'(t).
    pub fn derivative(&self, t: f64) -> Vec3 {
        let (k, u, h) = self.locate(t);
        let (p0, p1) = (self.x[k], self.x[k + 1]);
        let (v0, v1) = (self.slope[k] * h, self.slope[k + 1] * h);
        let d = (p0 - p1) * (6.0 * u * u - 6.0 * u)
            + v0 * (3.0 * u * u - 4.0 * u + 1.0)
            + v1 * (3.0 * u * u - 2.0 * u);
        d / h
    }

    /// x at each parameter of `t` into `out` (same length); `t` need not be sorted.
    pub fn eval_into(&self, t: &[f64], out: &mut [Vec3]) {
        for (o, &t) in out.iter_mut().zip(t) {
            *o = self.eval(t);
        }
    }
}

/// The cubic Hermite interpolant at u in [0, 1] between p0 and p1 with end tangents v0, v1
/// (derivatives with respect to the interval's own parameter, i.e. already multiplied by its
/// length): h(0) = p0, h(1) = p1, h'(0) = v0, h'(1) = v1.
///
/// ```
/// use decomp_core::{hermite, Vec3};
/// let p = hermite(Vec3::zeros(), Vec3::x(), Vec3::x(), Vec3::x(), 0.25);
/// assert!((p - Vec3::new(0.25, 0.0, 0.0)).norm() < 1e-15);
/// ```
pub fn hermite(p0: Vec3, v0: Vec3, p1: Vec3, v1: Vec3, u: f64) -> Vec3 {
    let u2 = u * u;
    let u3 = u2 * u;
    p0 * (2.0 * u3 - 3.0 * u2 + 1.0)
        + v0 * (u3 - 2.0 * u2 + u)
        + p1 * (3.0 * u2 - 2.0 * u3)
        + v1 * (u3 - u2)
}

/// Slopes of the not-a-knot spline (n >= 4 samples) by the Thomas algorithm. After eliminating the
/// first row every pivot is positive and at least as large as its off-diagonal neighbour on
/// the row below, so no pivoting is needed.
fn not_a_knot_slopes(dt: &[f64], m: &[Vec3]) -> Vec<Vec3> {
    let n = dt.len() + 1;
    let mut lower = vec![0.0; n];
    let mut diag = vec![0.0; n];
    let mut upper = vec![0.0; n];
    let mut rhs = vec![Vec3::zeros(); n];
    let d0 = dt[0] + dt[1];
    diag[0] = dt[1];
    upper[0] = d0;
    rhs[0] = (m[0] * ((dt[0] + 2.0 * d0) * dt[1]) + m[1] * (dt[0] * dt[0])) / d0;
    for k in 1..n - 1 {
        lower[k] = dt[k];
        diag[k] = 2.0 * (dt[k - 1] + dt[k]);
        upper[k] = dt[k - 1];
        rhs[k] = (m[k - 1] * dt[k] + m[k] * dt[k - 1]) * 3.0;
    }
    let (a, b) = (dt[n - 2], dt[n - 3]);
    let d1 = a + b;
    lower[n - 1] = d1;
    diag[n - 1] = b;
    rhs[n - 1] = (m[n - 3] * (a * a) + m[n - 2] * ((2.0 * d1 + a) * b)) / d1;
    for k in 1..n {
        let w = lower[k] / diag[k - 1];
        diag[k] -= w * upper[k - 1];
        let r = rhs[k - 1] * w;
        rhs[k] -= r;
    }
    let mut s = vec![Vec3::zeros(); n];
    s[n - 1] = rhs[n - 1] / diag[n - 1];
    for k in (0..n - 1).rev() {
        s[k] = (rhs[k] - s[k + 1] * upper[k]) / diag[k];
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(t: f64) -> Vec3 {
        Vec3::new(t.sin(), (2.0 * t).cos() * t, 0.3 * t * t)
    }

    #[test]
    fn cubics_are_reproduced_on_uneven_spacing() {
        let t = [0.0, 0.1, 0.35, 0.4, 0.8, 1.3, 1.31, 2.0];
        let f = |t: f64| Vec3::new(t * t * t - t, 2.0 - t * t, 0.5 * t);
        let x: Vec<Vec3> = t.iter().map(|&t| f(t)).collect();
        let s = CubicSpline::new(&t, &x).unwrap();
        for k in 0..=200 {
            let u = -0.2 + 2.4 * k as f64 / 200.0;
            assert!((s.eval(u) - f(u)).norm() < 1e-10, "t = {u}");
            let d = Vec3::new(3.0 * u * u - 1.0, -2.0 * u, 0.5);
            assert!((s.derivative(u) - d).norm() < 1e-9, "t = {u}");
        }
    }

    #[test]
    fn error_is_fourth_order() {
        let err = |n: usize| {
            let t: Vec<f64> = (0..n).map(|k| k as f64 / (n - 1) as f64).collect();
            let x: Vec<Vec3> = t.iter().map(|&t| curve(t)).collect();
            let s = CubicSpline::new(&t, &x).unwrap();
            (0..=1000)
                .map(|k| {
                    let u = k as f64 / 1000.0;
                    (s.eval(u) - curve(u)).norm()
                })
                .fold(0.0, f64::max)
        };
        let (coarse, fine) = (err(20), err(40));
        // Halving the spacing divides the error by about 2^4.
        assert!(coarse / fine > 12.0, "{coarse} / {fine}");
        assert!(err(100) < 1e-7);
    }

    #[test]
    fn few_samples_and_bad_input() {
        let two =
            CubicSpline::new(&[0.0, 2.0], &[Vec3::zeros(), Vec3::new(2.0, 4.0, 0.0)]).unwrap();
        assert!((two.eval(0.5) - Vec3::new(0.5, 1.0, 0.0)).norm() < 1e-15);
        let par = |t: f64| Vec3::new(t, t * t, 0.0);
        let t = [0.0, 0.3, 1.0];
        let three = CubicSpline::new(&t, &t.map(par)).unwrap();
        assert!((three.eval(0.7) - par(0.7)).norm() < 1e-12);
        assert!(CubicSpline::new(&[0.0], &[Vec3::zeros()]).is_err());
        let p = [Vec3::zeros(); 3];
        assert!(matches!(
            CubicSpline::new(&[0.0, 1.0, 1.0], &p),
            Err(Error::TimeNotIncreasing { index: 2, .. })
        ));
        let mut q = p;
        q[1].y = f64::NAN;
        assert!(matches!(
            CubicSpline::new(&[0.0, 1.0, 2.0], &q),
            Err(Error::NonFinite {
                index: 1,
                what: "y"
            })
        ));
    }
}
