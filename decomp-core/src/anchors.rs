//! Where the primitives' ends are placed: on the decomposition points' samples, or where they
//! explain all samples best.

use crate::names::named_enum;
use crate::{ChordFrame, Segment, Trajectory, Vec3};
use nalgebra::Complex;

/// Where the ends of the fitted primitives (the anchors) lie.
///
/// The paper fits each primitive between the segment's first and last sample, so the
/// reproduction passes through the demonstration at every decomposition point. With noisy
/// data each primitive then inherits the noise of two single samples. `LeastSquares` keeps the
/// segmentation, the primitives and the way samples are paired with them, and moves the anchors
/// P_0 .. P_m (one per decomposition point, the trajectory's ends included) to minimise the
/// total squared error of all samples. In 2D, writing points as complex numbers, the primitive
/// of segment k pairs sample i with a chord-frame point z_i (z = 0 at the start, 1 at the end),
/// and its reproduction is x_hat_i = (1 - z_i) P_k + z_i P_{k+1}: linear in the anchors, so the
/// optimum solves a tridiagonal Hermitian system. A dwell (zero chord) ties its two anchors.
///
/// In 3D the chord's rotation (keeping the fitted roll) makes the placement non-linear in the
/// anchors; Gauss-Newton steps from the samples find the optimum there. On exact data the
/// samples already are the optimum, so nothing changes.
///
/// ```
/// use decomp_core::Anchors;
/// assert_eq!("least-squares".parse::<Anchors>().unwrap(), Anchors::LeastSquares);
/// assert_eq!(Anchors::Samples.to_string(), "samples");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum Anchors {
    /// On the decomposition points' samples (the paper's placement).
    #[default]
    Samples,
    /// Where they minimise the squared error of all samples.
    LeastSquares,
}

named_enum!(Anchors, "anchors", {
    Samples => "samples", "On the decomposition points' samples (the paper's placement)";
    LeastSquares => "least-squares" | "lsq", "Where they explain all samples best (least squares)";
});

fn complex(p: Vec3) -> Complex<f64> {
    Complex::new(p.x, p.y)
}

/// Moves the anchors of a decomposition to their least-squares positions, updating the
/// segments' frames and errors and the reproduction (3D: [`crate::anchors3d`]). Returns `false`
/// (and changes nothing) when a chord would collapse or the system is singular.
/// unknown[k]: the unknown that anchor k maps to (a dwell ties its end to its start).
fn unknowns(segments: &[Segment]) -> Vec<usize> {
    let mut unknown = Vec::with_capacity(segments.len() + 1);
    unknown.push(0usize);
    for s in segments {
        let last = *unknown.last().unwrap_or(&0);
        unknown.push(if s.frame().is_some() { last + 1 } else { last });
    }
    unknown
}

/// [`fit_anchors`] of a trajectory in D >= 4 dimensions, whose reproduction `rows` holds D
/// numbers a sample (`anchors_nd.rs`).
pub(crate) fn fit_anchors_wide(
    trajectory: &Trajectory,
    segments: &mut [Segment],
    rows: &mut [f64],
) -> bool {
    if segments.is_empty() || !trajectory.is_wide() {
        return false;
    }
    let unknown = unknowns(segments);
    crate::anchors_nd::fit_anchors_nd(trajectory, segments, rows, &unknown)
}

pub(crate) fn fit_anchors(
    trajectory: &Trajectory,
    segments: &mut [Segment],
    reproduction: &mut [Vec3],
) -> bool {
    // In D >= 4 dimensions the reproduction is `fit_anchors_wide`'s.
    if segments.is_empty() || trajectory.is_wide() {
        return false;
    }
    let unknown = unknowns(segments);
    if trajectory.dim() == 3 {
        return crate::anchors3d::fit_anchors_3d(trajectory, segments, reproduction, &unknown);
    }
    let m = unknown[segments.len()] + 1;
    // Chord-frame coordinate z of every sample (as a complex number), from the current fit.
    let n = trajectory.len();
    let mut z = vec![Complex::new(0.0, 0.0); n];
    for s in segments.iter() {
        if s.frame().is_none() {
            continue;
        }
        // The frame exists, so the chord d is not zero.
        let a = complex(trajectory.point(s.start));
        let d = complex(trajectory.point(s.end)) - a;
        for i in s.start..=s.end {
            z[i] = (complex(reproduction[i]) - a) / d;
        }
    }
    // Normal equations: diag[j], upper[j] = A[j][j+1], rhs[j].
    let mut diag = vec![0.0f64; m];
    let mut upper = vec![Complex::new(0.0, 0.0); m.saturating_sub(1)];
    let mut rhs = vec![Complex::new(0.0, 0.0); m];
    for (k, s) in segments.iter().enumerate() {
        let (j0, j1) = (unknown[k], unknown[k + 1]);
        let last = if k + 1 == segments.len() {
            s.end
        } else {
            s.end - 1
        };
        let range = s.start..=last.max(s.start);
        for (i, &zi) in range.clone().zip(&z[range]) {
            let x = complex(trajectory.point(i));
            if j0 == j1 {
                diag[j0] += 1.0;
                rhs[j0] += x;
                continue;
            }
            let (c0, c1) = (Complex::new(1.0, 0.0) - zi, zi);
            diag[j0] += c0.norm_sqr();
            diag[j1] += c1.norm_sqr();
            upper[j0] += c0.conj() * c1;
            rhs[j0] += c0.conj() * x;
            rhs[j1] += c1.conj() * x;
        }
    }
    let Some(p) = solve_hermitian_tridiagonal(&diag, &upper, &rhs) else {
        return false;
    };
    // New frames first, so that a collapsing chord leaves everything untouched.
    let mut frames = Vec::with_capacity(segments.len());
    for (k, s) in segments.iter().enumerate() {
        let (a, b) = (p[unknown[k]], p[unknown[k + 1]]);
        frames.push(match s.frame().copied() {
            Some(old) => {
                let f =
                    ChordFrame::between(2, Vec3::new(a.re, a.im, 0.0), Vec3::new(b.re, b.im, 0.0));
                match f {
                    Some(f) => Some(f.mirror(old.mirrored)),
                    None => return false,
                }
            }
            None => None,
        });
    }
    for (k, (s, frame)) in segments.iter_mut().zip(frames).enumerate() {
        let (a, b) = (p[unknown[k]], p[unknown[k + 1]]);
        for i in s.start..=s.end {
            // z[end] belongs to the next segment (where it is 0); here the end is z = 1.
            let zi = if i == s.end {
                Complex::new(1.0, 0.0)
            } else {
                z[i]
            };
            let x_hat = if s.frame().is_some() {
                (Complex::new(1.0, 0.0) - zi) * a + zi * b
            } else {
                a
            };
            reproduction[i] = Vec3::new(x_hat.re, x_hat.im, 0.0);
        }
        s.set_frame(frame);
        s.measure(trajectory, reproduction);
    }
    true
}

/// Solves A x = r for a Hermitian positive definite tridiagonal A (real diagonal `diag`,
/// superdiagonal `upper`, subdiagonal its conjugate) by elimination without pivoting, which is
/// stable for positive definite matrices. `None` when a pivot is not positive.
fn solve_hermitian_tridiagonal(
    diag: &[f64],
    upper: &[Complex<f64>],
    rhs: &[Complex<f64>],
) -> Option<Vec<Complex<f64>>> {
    let m = diag.len();
    let mut d = vec![0.0f64; m];
    let mut y = vec![Complex::new(0.0, 0.0); m];
    for j in 0..m {
        let (mut dj, mut yj) = (diag[j], rhs[j]);
        if j > 0 {
            let l = upper[j - 1].conj() / d[j - 1];
            dj -= (l * upper[j - 1]).re;
            yj -= l * y[j - 1];
        }
        let positive = dj.is_finite() && dj > 1e-12 * diag[j].max(f64::MIN_POSITIVE);
        if !positive {
            return None;
        }
        d[j] = dj;
        y[j] = yj;
    }
    let mut x = vec![Complex::new(0.0, 0.0); m];
    for j in (0..m).rev() {
        let mut v = y[j];
        if j + 1 < m {
            v -= upper[j] * x[j + 1];
        }
        x[j] = v / d[j];
    }
    x.iter()
        .all(|v| v.re.is_finite() && v.im.is_finite())
        .then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tridiagonal_solve_matches_dense() {
        let diag = [4.0, 5.0, 6.0];
        let upper = [Complex::new(1.0, 1.0), Complex::new(-0.5, 2.0)];
        let rhs = [
            Complex::new(1.0, 0.0),
            Complex::new(0.0, 1.0),
            Complex::new(2.0, -1.0),
        ];
        let x = solve_hermitian_tridiagonal(&diag, &upper, &rhs).unwrap();
        // Multiply back.
        for j in 0..3 {
            let mut v = x[j] * diag[j];
            if j > 0 {
                v += upper[j - 1].conj() * x[j - 1];
            }
            if j < 2 {
                v += upper[j] * x[j + 1];
            }
            assert!((v - rhs[j]).norm() < 1e-12);
        }
    }
}
