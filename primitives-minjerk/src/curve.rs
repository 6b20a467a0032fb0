//! Minimum-jerk curves through one via-point (Flash and Hogan 1985).

use nalgebra::{SMatrix, SVector};

use crate::{Error, Result};
use decomp_core::Vec3;

/// A minimum-jerk movement from (0, 0, 0) at t = 0 to (1, 0, 0) at t = 1, at rest at both ends
/// (zero velocity and acceleration), passing through the via-point v at time t_v in (0, 1).
///
/// It minimises the jerk integral J = int_0^1 |x'''(t)|^2 dt. The Euler-Lagrange equation gives
/// x^(6) = 0 on each side of the via-point, so each axis is two quintic pieces; the optimum is
/// C4-continuous at t_v (only the fifth derivative jumps). The twelve coefficients per axis solve
///
/// - p1(0) = 0, p1'(0) = 0, p1''(0) = 0;  p2(1) = e, p2'(1) = 0, p2''(1) = 0;
/// - p1(t_v) = p2(t_v) = v;  p1^(k)(t_v) = p2^(k)(t_v) for k = 1..4.
///
/// With v = (0.5, 0) at t_v = 0.5 the constraint is inactive and the curve is the straight
/// point-to-point optimum x = 10 t^3 - 15 t^4 + 6 t^5.
///
/// ```
/// use primitives_minjerk::MinJerkCurve;
/// use decomp_core::Vec3;
/// let c = MinJerkCurve::new(Vec3::new(0.5, 0.25, 0.0), 0.5)?;
/// assert!((c.position(0.5) - Vec3::new(0.5, 0.25, 0.0)).norm() < 1e-12);
/// assert!((c.position(1.0) - Vec3::x()).norm() < 1e-12);
/// assert!(c.derivative(0.0, 1).norm() < 1e-12);
/// # Ok::<(), primitives_minjerk::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MinJerkCurve {
    via: Vec3,
    via_time: f64,
    /// coeffs[axis][piece][power]
    coeffs: [[[f64; 6]; 2]; 3],
}

/// d^k/dt^k t^i at t.
fn mono(i: usize, k: usize, t: f64) -> f64 {
    if i < k {
        return 0.0;
    }
    let falling: f64 = ((i - k + 1)..=i).map(|f| f as f64).product();
    falling * t.powi((i - k) as i32)
}

impl MinJerkCurve {
    /// The minimum-jerk curve through `via` at time `via_time`, which must lie in (0, 1).
    pub fn new(via: Vec3, via_time: f64) -> Result<Self> {
        if !(via_time > 0.0 && via_time < 1.0) {
            return Err(Error::InvalidSpec {
                set: String::new(),
                message: format!("via time must lie in (0, 1), got {via_time}"),
            });
        }
        if !via.iter().all(|v| v.is_finite()) {
            return Err(Error::InvalidSpec {
                set: String::new(),
                message: "via-point coordinates must be finite".into(),
            });
        }
        let tv = via_time;
        let mut m = SMatrix::<f64, 12, 12>::zeros();
        // Rows 0-2: start at rest; unknowns 0..6 are piece 1, 6..12 piece 2.
        for k in 0..3 {
            for i in 0..6 {
                m[(k, i)] = mono(i, k, 0.0);
                m[(3 + k, 6 + i)] = mono(i, k, 1.0);
            }
        }
        for i in 0..6 {
            m[(6, i)] = mono(i, 0, tv);
            m[(7, 6 + i)] = mono(i, 0, tv);
            for k in 1..=4 {
                m[(7 + k, i)] = mono(i, k, tv);
                m[(7 + k, 6 + i)] = -mono(i, k, tv);
            }
        }
        let lu = m.lu();
        let mut coeffs = [[[0.0; 6]; 2]; 3];
        for (axis, c) in coeffs.iter_mut().enumerate() {
            let mut rhs = SVector::<f64, 12>::zeros();
            rhs[3] = if axis == 0 { 1.0 } else { 0.0 };
            rhs[6] = via[axis];
            rhs[7] = via[axis];
            let sol = lu.solve(&rhs).ok_or_else(|| Error::InvalidSpec {
                set: String::new(),
                message: format!("singular minimum-jerk system for via time {tv}"),
            })?;
            for i in 0..6 {
                c[0][i] = sol[i];
                c[1][i] = sol[6 + i];
            }
        }
        Ok(MinJerkCurve {
            via,
            via_time,
            coeffs,
        })
    }

    /// The via-point.
    pub fn via(&self) -> Vec3 {
        self.via
    }

    /// The via time t_v.
    pub fn via_time(&self) -> f64 {
        self.via_time
    }

    /// Position at time t in [0, 1].
    pub fn position(&self, t: f64) -> Vec3 {
        self.derivative(t, 0)
    }

    /// The `order`-th time derivative at t (order 0 is the position). At t_v the left piece is used.
    pub fn derivative(&self, t: f64, order: usize) -> Vec3 {
        let piece = usize::from(t > self.via_time);
        let mut out = Vec3::zeros();
        for axis in 0..3 {
            let c = &self.coeffs[axis][piece];
            out[axis] = (order..6).map(|i| c[i] * mono(i, order, t)).sum();
        }
        out
    }

    /// Position at t, by Horner's rule (the hot path of [`PrimitiveSource::eval_into`]).
    ///
    /// [`PrimitiveSource::eval_into`]: decomp_core::PrimitiveSource::eval_into
    #[inline]
    pub fn position_fast(&self, t: f64) -> Vec3 {
        let piece = usize::from(t > self.via_time);
        let h = |c: &[f64; 6]| ((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
        Vec3::new(
            h(&self.coeffs[0][piece]),
            h(&self.coeffs[1][piece]),
            h(&self.coeffs[2][piece]),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    #[test]
    fn straight_line_is_point_to_point_optimum() {
        let c = MinJerkCurve::new(Vec3::new(0.5, 0.0, 0.0), 0.5).unwrap();
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            let x = 10.0 * t.powi(3) - 15.0 * t.powi(4) + 6.0 * t.powi(5);
            let p = c.position(t);
            assert!((p.x - x).abs() < 1e-12 && p.y.abs() < 1e-12, "t {t}: {p:?}");
        }
    }

    #[test]
    fn boundary_conditions_and_c4_continuity() {
        let c = MinJerkCurve::new(Vec3::new(0.35, -0.4, 0.2), 0.4).unwrap();
        assert!((c.position(0.4) - Vec3::new(0.35, -0.4, 0.2)).norm() < 1e-12);
        for order in 1..=2 {
            assert!(c.derivative(0.0, order).norm() < 1e-10);
            assert!(c.derivative(1.0, order).norm() < 1e-10);
        }
        let eps = 1e-9;
        for order in 0..=4 {
            let jump = c.derivative(0.4 + eps, order) - c.derivative(0.4, order);
            assert!(jump.norm() < 1e-5, "order {order} jumps by {}", jump.norm());
        }
        assert!((c.position_fast(0.7) - c.position(0.7)).norm() < 1e-12);
    }

    /// Independent check: minimise the discretised jerk integral sum ((D^3 x)_i / h^3)^2 h over a
    /// uniform grid, subject to the same end and via conditions, as an equality-constrained least
    /// squares problem solved through its KKT system.
    fn discrete_minimum(via: f64, end: f64, tv: f64, n: usize) -> Vec<f64> {
        let h = 1.0 / n as f64;
        let nv = n + 1;
        let iv = (tv * n as f64).round() as usize;
        // Constraints: x0 = x1 = x2 = 0 (rest), x_{n-2} = x_{n-1} = x_n = end, x_iv = via.
        let cons: Vec<(usize, f64)> = vec![
            (0, 0.0),
            (1, 0.0),
            (2, 0.0),
            (n - 2, end),
            (n - 1, end),
            (n, end),
            (iv, via),
        ];
        let rows = nv - 3;
        let mut d = DMatrix::<f64>::zeros(rows, nv);
        for i in 0..rows {
            let w = h.powf(-2.5); // (1/h^3) * sqrt(h)
            d[(i, i)] = -w;
            d[(i, i + 1)] = 3.0 * w;
            d[(i, i + 2)] = -3.0 * w;
            d[(i, i + 3)] = w;
        }
        let q = d.transpose() * &d;
        let m = cons.len();
        let mut kkt = DMatrix::<f64>::zeros(nv + m, nv + m);
        let mut rhs = DVector::<f64>::zeros(nv + m);
        kkt.view_mut((0, 0), (nv, nv)).copy_from(&q);
        for (r, &(i, v)) in cons.iter().enumerate() {
            kkt[(nv + r, i)] = 1.0;
            kkt[(i, nv + r)] = 1.0;
            rhs[nv + r] = v;
        }
        let sol = kkt.lu().solve(&rhs).unwrap();
        sol.iter().take(nv).copied().collect()
    }

    #[test]
    fn matches_numerical_minimisation_of_jerk() {
        for &(vx, vy, tv) in &[(0.5, 0.5, 0.5), (0.2, -0.3, 0.5), (0.8, 0.1, 0.6)] {
            let c = MinJerkCurve::new(Vec3::new(vx, vy, 0.0), tv).unwrap();
            let n = 400;
            let xs = discrete_minimum(vx, 1.0, tv, n);
            let ys = discrete_minimum(vy, 0.0, tv, n);
            let mut worst: f64 = 0.0;
            for i in 0..=n {
                let p = c.position(i as f64 / n as f64);
                worst = worst.max((p.x - xs[i]).abs()).max((p.y - ys[i]).abs());
            }
            assert!(worst < 5e-3, "via ({vx}, {vy}) at {tv}: deviation {worst}");
        }
    }
}
