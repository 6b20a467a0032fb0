//! A segment of a trajectory in D >= 4 dimensions folded into three: the chord and the two
//! directions in which the segment's samples leave it most, so that the fitter measures in 3D
//! whatever D is (docs/algorithm.md, Section 1, "D dimensions").

use nalgebra::{DMatrix, SymmetricEigen};

use crate::{ChordFrame, ChordFrameNd, Trajectory, Vec3};

/// Where the fitter reads a segment's samples: the trajectory itself (2D, 3D), or a segment's
/// fold (D >= 4). A sample's distance from a point c of the three-dimensional space it is read
/// in is sqrt(|at(k) - c|^2 + off(k)).
pub(super) trait Samples {
    /// Sample `k` (an index of the trajectory) in the space the fit is made in.
    fn at(&self, k: usize) -> Vec3;
    /// The squared distance of sample `k` from that space.
    fn off(&self, k: usize) -> f64;
}

impl Samples for Trajectory {
    #[inline]
    fn at(&self, k: usize) -> Vec3 {
        self.point(k)
    }

    #[inline]
    fn off(&self, _: usize) -> f64 {
        0.0
    }
}

/// Segment [a, b] of a trajectory in R^D folded into R^3: with e1 the chord direction and w_k
/// the part of p_k - p_a orthogonal to it, v1 and v2 are the two leading eigenvectors of the
/// lateral scatter S = sum_k w_k w_k^T (the plane through the chord that the samples lie
/// closest to, by least squares), and sample k is read as
///
/// P_k = ((p_k - p_a) . e1, w_k . v1, w_k . v2), residual_k = |w_k|^2 - (w_k . v1)^2 - (w_k . v2)^2.
///
/// Distances between P_k and points of the folded space, with the residual added, are distances
/// in R^D; a primitive laid in the folded space (rolled about the chord) is laid in R^D by
/// [`Fold::to_world`]. A segment whose lateral motion spans at most two directions (a planar
/// primitive laid anywhere in R^D, a spatial one in a 3D subspace through its chord) folds
/// without residual, and its fit is the 3D fit exactly.
#[derive(Debug, Default)]
pub(super) struct Fold {
    /// The first sample of the segment.
    a: usize,
    /// p_a, D coordinates.
    origin: Vec<f64>,
    /// e1, v1, v2: D coordinates each, orthonormal.
    axes: [Vec<f64>; 3],
    /// P_a .. P_b.
    points: Vec<Vec3>,
    /// residual_a .. residual_b.
    residual: Vec<f64>,
}

impl Samples for Fold {
    #[inline]
    fn at(&self, k: usize) -> Vec3 {
        self.points[k - self.a]
    }

    #[inline]
    fn off(&self, k: usize) -> f64 {
        self.residual[k - self.a]
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl Fold {
    /// Folds segment [a, b] of `traj` (a < b, chord of positive length).
    pub(super) fn fill(&mut self, traj: &Trajectory, a: usize, b: usize) {
        let d = traj.dim();
        let pa = traj.sample(a);
        self.a = a;
        self.origin.clear();
        self.origin.extend_from_slice(pa);
        let chord: Vec<f64> = traj.sample(b).iter().zip(pa).map(|(b, a)| b - a).collect();
        let length = dot(&chord, &chord).sqrt();
        let e1: Vec<f64> = chord.iter().map(|c| c / length).collect();
        // The lateral parts w_k and their scatter.
        let m = b - a + 1;
        let mut lateral = DMatrix::<f64>::zeros(d, m);
        let mut along = Vec::with_capacity(m);
        for (j, k) in (a..=b).enumerate() {
            let r: Vec<f64> = traj.sample(k).iter().zip(pa).map(|(p, a)| p - a).collect();
            let x = dot(&r, &e1);
            along.push(x);
            for (i, (r, e)) in r.iter().zip(&e1).enumerate() {
                lateral[(i, j)] = r - x * e;
            }
        }
        let scatter = &lateral * lateral.transpose();
        let eig = SymmetricEigen::new(scatter);
        let mut order: Vec<usize> = (0..d).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[j].total_cmp(&eig.eigenvalues[i]));
        // The leading eigenvectors, made orthogonal to the chord and each other (exactly so in
        // exact arithmetic, S e1 = 0); coordinate axes complete a segment with fewer than two
        // lateral directions.
        let mut axes = vec![e1];
        let candidates = order
            .iter()
            .map(|&i| {
                eig.eigenvectors
                    .column(i)
                    .iter()
                    .copied()
                    .collect::<Vec<f64>>()
            })
            .chain((0..d).map(|i| (0..d).map(|j| f64::from(u8::from(i == j))).collect()));
        for mut v in candidates {
            if axes.len() == 3 {
                break;
            }
            for axis in &axes {
                let f = dot(&v, axis);
                v.iter_mut().zip(axis).for_each(|(v, a)| *v -= f * a);
            }
            let n = dot(&v, &v).sqrt();
            if n > 0.5 {
                axes.push(v.iter().map(|v| v / n).collect());
            }
        }
        self.points.clear();
        self.residual.clear();
        for (j, &x) in along.iter().enumerate() {
            let w = lateral.column(j);
            let (y, z) = (
                w.iter().zip(&axes[1]).map(|(w, a)| w * a).sum::<f64>(),
                w.iter().zip(&axes[2]).map(|(w, a)| w * a).sum::<f64>(),
            );
            self.points.push(Vec3::new(x, y, z));
            self.residual
                .push((w.norm_squared() - y * y - z * z).max(0.0));
        }
        // The ends exactly: the chord runs along the first axis.
        self.points[0] = Vec3::zeros();
        self.residual[0] = 0.0;
        self.points[m - 1] = Vec3::new(length, 0.0, 0.0);
        self.residual[m - 1] = 0.0;
        let mut it = axes.into_iter();
        for slot in &mut self.axes {
            *slot = it.next().unwrap_or_default();
        }
    }

    /// The chord frame of the folded segment: from P_a = 0 to P_b = (|p_b - p_a|, 0, 0).
    pub(super) fn frame(length: f64) -> Option<ChordFrame> {
        ChordFrame::between(3, Vec3::zeros(), Vec3::new(length, 0.0, 0.0))
    }

    /// A point of the folded space in R^D, appended to `out`: p_a + X e1 + Y v1 + Z v2.
    pub(super) fn to_world(&self, p: Vec3, out: &mut Vec<f64>) {
        let [e1, v1, v2] = &self.axes;
        out.extend(
            self.origin
                .iter()
                .zip(e1.iter().zip(v1.iter().zip(v2)))
                .map(|(o, (e, (u, v)))| o + p.x * e + p.y * u + p.z * v),
        );
    }

    /// `frame` (a placement in the folded space) as a placement in R^D: its axes' images.
    pub(super) fn placement(&self, frame: &ChordFrame) -> ChordFrameNd {
        let [e1, v1, v2] = &self.axes;
        let axes = (0..3)
            .map(|c| {
                let sign = if c == 1 && frame.mirrored { -1.0 } else { 1.0 };
                let r = frame.rotation.column(c);
                (0..e1.len())
                    .map(|i| sign * (r[0] * e1[i] + r[1] * v1[i] + r[2] * v2[i]))
                    .collect()
            })
            .collect();
        ChordFrameNd::from_parts(self.origin.clone(), frame.scale, axes)
    }
}

impl Trajectory {
    /// The whole trajectory folded into R^3 about its chord, as the fitter reads a segment of
    /// a trajectory in D >= 4 dimensions (docs/algorithm.md Section 1): sample k at
    /// ((p_k - p_0) . e1, w_k . v1, w_k . v2), with e1 the chord direction and v1, v2 the two
    /// directions the samples leave it most; times and orientations kept. Also the largest
    /// distance of a sample from that space (0 when the movement spans at most three
    /// directions through its chord). A 2D or 3D trajectory is returned as it is, with 0.
    ///
    /// ```
    /// use decomp_core::Trajectory;
    /// // A planar arc laid in R^5 along the coordinates 2 and 4.
    /// let rows: Vec<[f64; 5]> = (0..=20)
    ///     .map(|k| { let t = std::f64::consts::PI * k as f64 / 20.0;
    ///                [1.0, 1.0 - t.cos(), 0.0, t.sin(), 2.0] })
    ///     .collect();
    /// let (folded, off) = Trajectory::from_rows(&rows)?.folded()?;
    /// assert_eq!(folded.dim(), 3);
    /// assert!(off < 1e-12);
    /// assert!((folded.point(20).x - 2.0).abs() < 1e-12); // the chord, along x
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn folded(&self) -> crate::Result<(Trajectory, f64)> {
        let n = self.len();
        if !self.is_wide() {
            return Ok((self.clone(), 0.0));
        }
        if self.distance(0, n - 1) == 0.0 {
            return Err(crate::Error::NoChord("a fold into 3D"));
        }
        let mut fold = Fold::default();
        fold.fill(self, 0, n - 1);
        let off = fold.residual.iter().fold(0.0f64, |m, r| m.max(*r)).sqrt();
        let mut folded = Trajectory::new(3, fold.points)?;
        if let Some(times) = self.times() {
            folded = folded.with_times(times.to_vec())?;
        }
        if let Some(o) = self.orientations() {
            folded = folded.with_orientations(o.clone())?;
        }
        Ok((folded, off))
    }
}
