//! Least-squares anchors in 3D: Gauss-Newton over the decomposition points' positions.
//!
//! Segment k draws sample i at x_i = P_k + |d| Q(d0 -> d) v_i, where d = P_{k+1} - P_k is the
//! chord, v_i the sample's paired primitive point relative to the first anchor in the fit that
//! found it (world axes, chord lengths), d0 that fit's chord direction and Q(d0 -> d) the
//! smallest rotation turning d0 onto d. Keeping Q minimal keeps the roll about the chord that the
//! fit chose. Unlike the planar case, x is not linear in the anchors, so the optimum is found by
//! Gauss-Newton steps from the samples, each a block-tridiagonal 3 x 3 system.

use crate::{Mat3, Segment, Trajectory, Vec3};

/// Gauss-Newton steps at most.
const STEPS: usize = 8;

/// The smallest rotation turning unit vector `u` onto unit vector `v`; `None` when they are
/// opposite (the rotation is not unique there).
pub(crate) fn align(u: Vec3, v: Vec3) -> Option<Mat3> {
    let c = u.dot(&v);
    if c <= -1.0 + 1e-9 {
        return None;
    }
    let w = u.cross(&v);
    let k = Mat3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0);
    Some(Mat3::identity() + k + k * k / (1.0 + c))
}

/// One segment's placement model.
struct Placement {
    /// Chord direction of the fit (unit).
    d0: Vec3,
    /// Paired primitive points relative to the fit's first anchor, in chord lengths.
    v: Vec<Vec3>,
}

impl Placement {
    /// The rotation and scale for anchors `a`, `b`.
    fn frame(&self, a: Vec3, b: Vec3) -> Option<(Mat3, f64)> {
        let d = b - a;
        let s = d.norm();
        if !(s > 0.0 && s.is_finite()) {
            return None;
        }
        Some((align(self.d0, d / s)?, s))
    }
}

/// Solves the block-tridiagonal symmetric system with diagonal blocks `diag`, superdiagonal
/// blocks `upper` (the subdiagonal ones are their transposes) and right-hand side `rhs`.
fn solve_blocks(diag: &[Mat3], upper: &[Mat3], rhs: &[Vec3]) -> Option<Vec<Vec3>> {
    let m = diag.len();
    let mut d = Vec::with_capacity(m);
    let mut y = Vec::with_capacity(m);
    for j in 0..m {
        let (mut dj, mut yj) = (diag[j], rhs[j]);
        if j > 0 {
            let inv: Mat3 = d[j - 1];
            let l = upper[j - 1].transpose() * inv;
            dj -= l * upper[j - 1];
            yj -= l * y[j - 1];
        }
        let inv = dj.try_inverse()?;
        d.push(inv);
        y.push(yj);
    }
    let mut x = vec![Vec3::zeros(); m];
    for j in (0..m).rev() {
        let mut v = y[j];
        if j + 1 < m {
            v -= upper[j] * x[j + 1];
        }
        x[j] = d[j] * v;
    }
    x.iter()
        .all(|v| v.iter().all(|c| c.is_finite()))
        .then_some(x)
}

/// Moves the anchors of a 3D decomposition to their least-squares positions; see the module
/// docs. `unknown[k]` is the unknown of anchor k (a dwell ties its two anchors). Returns
/// `false` and changes nothing when a chord would collapse or turn around, or the steps do not
/// lower the squared error.
pub(crate) fn fit_anchors_3d(
    trajectory: &Trajectory,
    segments: &mut [Segment],
    reproduction: &mut [Vec3],
    unknown: &[usize],
) -> bool {
    let m = unknown[segments.len()] + 1;
    let mut placements = Vec::with_capacity(segments.len());
    for s in segments.iter() {
        placements.push(s.frame().copied().map(|f| {
            Placement {
                d0: f.rotation.column(0).into_owned(),
                v: (s.start..=s.end)
                    .map(|i| (reproduction[i] - f.origin) / f.scale)
                    .collect(),
            }
        }));
    }
    let mut p = vec![Vec3::zeros(); m];
    for (k, s) in segments.iter().enumerate() {
        p[unknown[k]] = trajectory.point(s.start);
    }
    p[unknown[segments.len()]] = trajectory.point(trajectory.len() - 1);
    let n_seg = segments.len();
    // The samples each segment answers for: the shared one goes to the later segment.
    let owned = |k: usize| {
        let s = &segments[k];
        s.start..if k + 1 == n_seg { s.end + 1 } else { s.end }
    };
    let draw = |k: usize, a: Vec3, b: Vec3, out: &mut Vec<Vec3>| -> bool {
        out.clear();
        match &placements[k] {
            None => out.extend(owned(k).map(|_| a)),
            Some(pl) => {
                let Some((q, s)) = pl.frame(a, b) else {
                    return false;
                };
                out.extend(owned(k).map(|i| a + q * pl.v[i - segments[k].start] * s));
            }
        }
        true
    };
    let sse = |p: &[Vec3]| -> Option<f64> {
        let mut buf = Vec::new();
        let mut total = 0.0;
        for k in 0..n_seg {
            if !draw(k, p[unknown[k]], p[unknown[k + 1]], &mut buf) {
                return None;
            }
            total += owned(k)
                .zip(&buf)
                .map(|(i, x)| (trajectory.point(i) - x).norm_squared())
                .sum::<f64>();
        }
        Some(total)
    };
    let Some(start_sse) = sse(&p) else {
        return false;
    };
    let scale = trajectory.bounding_box().diagonal().max(f64::MIN_POSITIVE);
    let mut best = start_sse;
    let (mut base, mut plus, mut minus) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..STEPS {
        let mut diag = vec![Mat3::zeros(); m];
        let mut upper = vec![Mat3::zeros(); m.saturating_sub(1)];
        let mut grad = vec![Vec3::zeros(); m];
        for k in 0..n_seg {
            let (j0, j1) = (unknown[k], unknown[k + 1]);
            let (a, b) = (p[j0], p[j1]);
            if !draw(k, a, b, &mut base) {
                return false;
            }
            let len = base.len();
            // Columns of the Jacobian of every owned sample: 3 for a, 3 for b (central
            // differences; a dwell depends on a alone, with the identity as its Jacobian).
            let h = 1e-6 * (b - a).norm().max(1e-9 * scale);
            let mut cols: [Vec<Vec3>; 6] = Default::default();
            for (c, col) in cols.iter_mut().enumerate() {
                let mut e = Vec3::zeros();
                e[c % 3] = h;
                let (ap, bp, am, bm) = if c < 3 {
                    (a + e, b, a - e, b)
                } else {
                    (a, b + e, a, b - e)
                };
                if !draw(k, ap, bp, &mut plus) || !draw(k, am, bm, &mut minus) {
                    return false;
                }
                col.extend(plus.iter().zip(&minus).map(|(x, y)| (x - y) / (2.0 * h)));
            }
            for (n, i) in owned(k).enumerate().take(len) {
                let r = base[n] - trajectory.point(i);
                let ja = Mat3::from_columns(&[cols[0][n], cols[1][n], cols[2][n]]);
                let jb = Mat3::from_columns(&[cols[3][n], cols[4][n], cols[5][n]]);
                if j0 == j1 {
                    let j = ja + jb;
                    diag[j0] += j.transpose() * j;
                    grad[j0] += j.transpose() * r;
                    continue;
                }
                diag[j0] += ja.transpose() * ja;
                diag[j1] += jb.transpose() * jb;
                upper[j0] += ja.transpose() * jb;
                grad[j0] += ja.transpose() * r;
                grad[j1] += jb.transpose() * r;
            }
        }
        let rhs: Vec<Vec3> = grad.iter().map(|g| -g).collect();
        let Some(step) = solve_blocks(&diag, &upper, &rhs) else {
            break;
        };
        let trial: Vec<Vec3> = p.iter().zip(&step).map(|(x, d)| x + d).collect();
        match sse(&trial) {
            Some(e) if e < best => {
                let moved = step.iter().map(|d| d.norm()).fold(0.0, f64::max);
                p = trial;
                best = e;
                if moved < 1e-12 * scale {
                    break;
                }
            }
            _ => break,
        }
    }
    if best >= start_sse {
        return false;
    }
    // Every new frame first, so that a collapsing chord leaves everything untouched.
    let mut frames = Vec::with_capacity(n_seg);
    for (k, pl) in placements.iter().enumerate() {
        frames.push(match pl {
            Some(pl) => match pl.frame(p[unknown[k]], p[unknown[k + 1]]) {
                Some(qs) => Some(qs),
                None => return false,
            },
            None => None,
        });
    }
    for (k, (s, qs)) in segments.iter_mut().zip(frames).enumerate() {
        let a = p[unknown[k]];
        for (j, out) in reproduction[s.start..=s.end].iter_mut().enumerate() {
            *out = match (&placements[k], qs) {
                (Some(pl), Some((q, len))) => a + q * pl.v[j] * len,
                _ => a,
            };
        }
        if let (Some(old), Some((q, len))) = (s.frame().copied(), qs) {
            s.set_frame(Some(crate::ChordFrame {
                origin: a,
                scale: len,
                rotation: q * old.rotation,
                mirrored: old.mirrored,
            }));
        }
        s.measure(trajectory, reproduction);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn align_turns_one_direction_onto_another() {
        let u = Vec3::new(1.0, 2.0, -0.5).normalize();
        let v = Vec3::new(-0.3, 0.4, 2.0).normalize();
        let q = align(u, v).unwrap();
        assert!((q * u - v).norm() < 1e-12);
        assert!((q.transpose() * q - Mat3::identity()).norm() < 1e-12);
        assert!((q.determinant() - 1.0).abs() < 1e-12);
        assert!(align(u, -u).is_none());
    }

    #[test]
    fn block_solve_matches_a_dense_solve() {
        let d = [
            Mat3::new(4.0, 1.0, 0.0, 1.0, 5.0, 0.5, 0.0, 0.5, 3.0),
            Mat3::new(6.0, 0.2, 0.1, 0.2, 4.0, 0.0, 0.1, 0.0, 5.0),
        ];
        let u = [Mat3::new(0.5, 0.1, 0.0, 0.0, 0.3, 0.2, 0.1, 0.0, 0.4)];
        let r = [Vec3::new(1.0, 2.0, 3.0), Vec3::new(-1.0, 0.5, 2.0)];
        let x = solve_blocks(&d, &u, &r).unwrap();
        assert!((d[0] * x[0] + u[0] * x[1] - r[0]).norm() < 1e-12);
        assert!((u[0].transpose() * x[0] + d[1] * x[1] - r[1]).norm() < 1e-12);
    }
}
