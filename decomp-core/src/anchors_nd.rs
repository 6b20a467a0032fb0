//! Least-squares anchors in D >= 4 dimensions: the Gauss-Newton of `anchors3d.rs` in R^D.
//!
//! Segment k draws sample i at x_i = P_k + |d| Q(d0 -> d) v_i, with d = P_{k+1} - P_k the chord,
//! v_i the sample's reproduction relative to the fit's first anchor in chord lengths, d0 the
//! fit's chord direction and Q(u -> w) the smallest rotation turning unit u onto unit w, which
//! in any dimension is
//!
//! Q x = x + 2 (u . x) w - ((u + w) . x) (u + w) / (1 + u . w),
//!
//! the identity on the directions orthogonal to u and w (so the primitive's lateral axes turn
//! no more than the chord does). Each step solves a block-tridiagonal system of D x D blocks.

use nalgebra::{DMatrix, DVector};

use crate::{ChordFrameNd, Segment, Trajectory};

/// Gauss-Newton steps at most.
const STEPS: usize = 8;

/// Q(u -> w) x (see the module docs); `None` when u and w are opposite.
fn turned(u: &DVector<f64>, w: &DVector<f64>, x: &DVector<f64>) -> Option<DVector<f64>> {
    let c = u.dot(w);
    if c <= -1.0 + 1e-9 {
        return None;
    }
    let s = u + w;
    Some(x + w * (2.0 * u.dot(x)) - &s * (s.dot(x) / (1.0 + c)))
}

/// One segment's placement model: the fit's chord direction and its reproduction relative to
/// the fit's first anchor, in chord lengths; and the fit's placement.
struct Model {
    d0: DVector<f64>,
    v: Vec<DVector<f64>>,
    placement: ChordFrameNd,
}

/// Solves the block-tridiagonal symmetric system of diagonal blocks `diag`, superdiagonal blocks
/// `upper` and right-hand side `rhs`; `None` when a block is singular or the answer not finite.
fn solve_blocks(
    diag: &[DMatrix<f64>],
    upper: &[DMatrix<f64>],
    rhs: &[DVector<f64>],
) -> Option<Vec<DVector<f64>>> {
    let m = diag.len();
    let mut inverses: Vec<DMatrix<f64>> = Vec::with_capacity(m);
    let mut y: Vec<DVector<f64>> = Vec::with_capacity(m);
    for j in 0..m {
        let (mut dj, mut yj) = (diag[j].clone(), rhs[j].clone());
        if j > 0 {
            let l = upper[j - 1].transpose() * &inverses[j - 1];
            dj -= &l * &upper[j - 1];
            yj -= &l * &y[j - 1];
        }
        inverses.push(dj.try_inverse()?);
        y.push(yj);
    }
    let mut x: Vec<DVector<f64>> = vec![DVector::zeros(rhs[0].len()); m];
    for j in (0..m).rev() {
        let mut v = y[j].clone();
        if j + 1 < m {
            v -= &upper[j] * &x[j + 1];
        }
        x[j] = &inverses[j] * v;
    }
    x.iter()
        .all(|v| v.iter().all(|c| c.is_finite()))
        .then_some(x)
}

/// Moves the anchors of a decomposition in D >= 4 dimensions to their least-squares positions;
/// `rows` is the reproduction, D numbers a sample; `unknown[k]` is the unknown of anchor k (a
/// dwell ties its two anchors). Returns `false` and changes nothing when a chord would collapse
/// or turn around, or the steps do not lower the squared error.
pub(crate) fn fit_anchors_nd(
    trajectory: &Trajectory,
    segments: &mut [Segment],
    rows: &mut [f64],
    unknown: &[usize],
) -> bool {
    let d = trajectory.dim();
    let sample = |i: usize| DVector::from_column_slice(trajectory.sample(i));
    let row = |rows: &[f64], i: usize| DVector::from_column_slice(&rows[i * d..(i + 1) * d]);
    let m = unknown[segments.len()] + 1;
    let mut models: Vec<Option<Model>> = Vec::with_capacity(segments.len());
    for s in segments.iter() {
        models.push(s.placement().map(|f| {
            let origin = DVector::from_column_slice(f.origin());
            Model {
                d0: DVector::from_column_slice(&f.axes()[0]),
                v: (s.start..=s.end)
                    .map(|i| (row(rows, i) - &origin) / f.scale())
                    .collect(),
                placement: f.clone(),
            }
        }));
    }
    let mut p: Vec<DVector<f64>> = vec![DVector::zeros(d); m];
    for (k, s) in segments.iter().enumerate() {
        p[unknown[k]] = sample(s.start);
    }
    p[unknown[segments.len()]] = sample(trajectory.len() - 1);
    let n_seg = segments.len();
    // The samples each segment answers for: the shared one goes to the later segment.
    let owned = |k: usize| {
        let s = &segments[k];
        s.start..if k + 1 == n_seg { s.end + 1 } else { s.end }
    };
    // Segment k's samples for anchors a, b; `None` when its chord collapses or turns around.
    let draw = |k: usize, a: &DVector<f64>, b: &DVector<f64>| -> Option<Vec<DVector<f64>>> {
        match &models[k] {
            None => Some(owned(k).map(|_| a.clone()).collect()),
            Some(model) => {
                let chord = b - a;
                let len = chord.norm();
                if !(len > 0.0 && len.is_finite()) {
                    return None;
                }
                let w = chord / len;
                let start = segments[k].start;
                owned(k)
                    .map(|i| Some(a + turned(&model.d0, &w, &model.v[i - start])? * len))
                    .collect()
            }
        }
    };
    let sse = |p: &[DVector<f64>]| -> Option<f64> {
        let mut total = 0.0;
        for k in 0..n_seg {
            let drawn = draw(k, &p[unknown[k]], &p[unknown[k + 1]])?;
            total += owned(k)
                .zip(&drawn)
                .map(|(i, x)| (sample(i) - x).norm_squared())
                .sum::<f64>();
        }
        Some(total)
    };
    let Some(start_sse) = sse(&p) else {
        return false;
    };
    let scale = trajectory.extent().max(f64::MIN_POSITIVE);
    let mut best = start_sse;
    for _ in 0..STEPS {
        let mut diag = vec![DMatrix::<f64>::zeros(d, d); m];
        let mut upper = vec![DMatrix::<f64>::zeros(d, d); m.saturating_sub(1)];
        let mut grad = vec![DVector::<f64>::zeros(d); m];
        for k in 0..n_seg {
            let (j0, j1) = (unknown[k], unknown[k + 1]);
            let (a, b) = (&p[j0], &p[j1]);
            let Some(base) = draw(k, a, b) else {
                return false;
            };
            // The Jacobian of every owned sample, D columns for a and D for b (central
            // differences; a dwell depends on a alone).
            let h = 1e-6 * (b - a).norm().max(1e-9 * scale);
            let mut ja = vec![DMatrix::<f64>::zeros(d, d); base.len()];
            let mut jb = ja.clone();
            for c in 0..2 * d {
                let mut e = DVector::zeros(d);
                e[c % d] = h;
                let (plus, minus) = if c < d {
                    (draw(k, &(a + &e), b), draw(k, &(a - &e), b))
                } else {
                    (draw(k, a, &(b + &e)), draw(k, a, &(b - &e)))
                };
                let (Some(plus), Some(minus)) = (plus, minus) else {
                    return false;
                };
                for (n, (x, y)) in plus.iter().zip(&minus).enumerate() {
                    let column = (x - y) / (2.0 * h);
                    let target = if c < d { &mut ja[n] } else { &mut jb[n] };
                    target.set_column(c % d, &column);
                }
            }
            for (n, i) in owned(k).enumerate() {
                let r = &base[n] - sample(i);
                if j0 == j1 {
                    let j = &ja[n] + &jb[n];
                    diag[j0] += j.transpose() * &j;
                    grad[j0] += j.transpose() * &r;
                    continue;
                }
                diag[j0] += ja[n].transpose() * &ja[n];
                diag[j1] += jb[n].transpose() * &jb[n];
                upper[j0] += ja[n].transpose() * &jb[n];
                grad[j0] += ja[n].transpose() * &r;
                grad[j1] += jb[n].transpose() * &r;
            }
        }
        let rhs: Vec<DVector<f64>> = grad.iter().map(|g| -g).collect();
        let Some(step) = solve_blocks(&diag, &upper, &rhs) else {
            break;
        };
        let trial: Vec<DVector<f64>> = p.iter().zip(&step).map(|(x, s)| x + s).collect();
        match sse(&trial) {
            Some(e) if e < best => {
                let moved = step.iter().map(|s| s.norm()).fold(0.0, f64::max);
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
    // Every new placement first, so that a collapsing chord leaves everything untouched.
    let mut placed = Vec::with_capacity(n_seg);
    for (k, model) in models.iter().enumerate() {
        let (a, b) = (&p[unknown[k]], &p[unknown[k + 1]]);
        placed.push(match model {
            None => None,
            Some(model) => {
                let chord = b - a;
                let len = chord.norm();
                if !(len > 0.0 && len.is_finite()) {
                    return false;
                }
                let w = chord / len;
                let mut axes = Vec::with_capacity(model.placement.axes().len());
                for axis in model.placement.axes() {
                    match turned(&model.d0, &w, &DVector::from_column_slice(axis)) {
                        Some(t) => axes.push(t.iter().copied().collect::<Vec<f64>>()),
                        None => return false,
                    }
                }
                Some((len, w, axes))
            }
        });
    }
    for (k, (s, placed)) in segments.iter_mut().zip(placed).enumerate() {
        let a = &p[unknown[k]];
        for (j, i) in (s.start..=s.end).enumerate() {
            let x = match (&models[k], &placed) {
                (Some(model), Some((len, w, _))) => {
                    // Drawn by `draw` above for every sample, so the turn exists.
                    turned(&model.d0, w, &model.v[j]).map_or_else(|| a.clone(), |t| a + t * *len)
                }
                _ => a.clone(),
            };
            rows[i * d..(i + 1) * d].copy_from_slice(x.as_slice());
        }
        if let Some((len, _, axes)) = placed {
            s.set_placement(ChordFrameNd::from_parts(
                a.iter().copied().collect(),
                len,
                axes,
            ));
        }
        s.measure_by(d, |i| {
            crate::trajectory::squared_distance(trajectory.sample(i), &rows[i * d..(i + 1) * d])
        });
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smallest_rotation_turns_u_onto_w_and_keeps_what_is_orthogonal() {
        let u = DVector::from_vec(vec![1.0, 0.0, 0.0, 0.0, 0.0]);
        let w = DVector::from_vec(vec![0.6, 0.8, 0.0, 0.0, 0.0]);
        assert!((turned(&u, &w, &u).unwrap() - &w).norm() < 1e-15);
        let x = DVector::from_vec(vec![0.0, 0.0, 1.0, -2.0, 0.5]);
        assert!((turned(&u, &w, &x).unwrap() - &x).norm() < 1e-15);
        // A rotation: lengths and angles kept.
        let y = DVector::from_vec(vec![0.3, -0.2, 0.7, 0.1, 0.4]);
        let (ty, tx) = (turned(&u, &w, &y).unwrap(), turned(&u, &w, &x).unwrap());
        assert!((ty.norm() - y.norm()).abs() < 1e-15);
        assert!((ty.dot(&tx) - y.dot(&x)).abs() < 1e-15);
        assert!(turned(&u, &(-&u), &x).is_none());
    }
}
