//! The chord frame in D dimensions: how a planar or spatial primitive is laid on a segment of a
//! trajectory in R^D (a joint-space demonstration), by least squares (issue 26; the math is in
//! docs/algorithm.md, Section 1).

use nalgebra::{DMatrix, Matrix2};

use crate::Vec3;

/// A chord frame in R^D (D >= 2): a segment's first sample `origin`, its chord length `scale`,
/// and orthonormal `axes` - the chord direction e1, then the directions a primitive's y (and z)
/// are laid along.
///
/// A sample p of the segment has, in chord units, q = (p - origin) / scale = x e1 + w with w
/// orthogonal to the chord. A planar primitive c(s) = (c_x, c_y, 0) laid in the plane
/// span(e1, u) has, at fixed pairing of samples and primitive points,
///
/// sum_k |q_k - c_x,k e1 - c_y,k u|^2 = sum (x_k - c_x,k)^2 + sum (|w_k|^2 + c_y,k^2) - 2 u . m,
/// m = sum_k c_y,k w_k,
///
/// least at u = m / |m| ([`ChordFrameNd::fit_plane`]); in 3D that is the roll of
/// [`crate::ChordFrame`], in 2D the choice of mirror image. A spatial primitive needs two
/// directions (u, v): the orthogonal Procrustes problem of M = sum_k w_k (c_y,k, c_z,k)^T,
/// whose best value is the sum of M's two singular values ([`ChordFrameNd::fit_space`]).
///
/// ```
/// use decomp_core::{ChordFrameNd, Vec3};
/// // A bump from (0, 0, 0, 0) to (2, 0, 0, 0) that rises along the fourth axis.
/// let samples = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, 2.0, 0.0, 0.0, 0.0];
/// let curve = [Vec3::zeros(), Vec3::new(0.5, 0.25, 0.0), Vec3::x()];
/// let frame = ChordFrameNd::between(&samples[..4], &samples[8..]).unwrap();
/// let (placed, error) = frame.fit_plane(&samples, &curve);
/// assert!(error < 1e-24);
/// assert!((placed.axes()[1][3] - 1.0).abs() < 1e-12);
/// assert_eq!(placed.to_world(curve[1]), vec![1.0, 0.0, 0.0, 0.5]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ChordFrameNd {
    origin: Vec<f64>,
    scale: f64,
    axes: Vec<Vec<f64>>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

impl ChordFrameNd {
    /// The frame whose chord runs from `a` to `b` (of one length D >= 2), with no lateral axis
    /// yet; `None` when they coincide, differ in length or are not finite.
    pub fn between(a: &[f64], b: &[f64]) -> Option<Self> {
        if a.len() != b.len() || a.len() < 2 {
            return None;
        }
        let d: Vec<f64> = b.iter().zip(a).map(|(b, a)| b - a).collect();
        let scale = norm(&d);
        if !(scale > 0.0 && scale.is_finite()) {
            return None;
        }
        Some(ChordFrameNd {
            origin: a.to_vec(),
            scale,
            axes: vec![d.iter().map(|x| x / scale).collect()],
        })
    }

    /// A frame from its parts: `axes` orthonormal, of the length of `origin`.
    pub(crate) fn from_parts(origin: Vec<f64>, scale: f64, axes: Vec<Vec<f64>>) -> Self {
        ChordFrameNd {
            origin,
            scale,
            axes,
        }
    }

    /// The dimension D.
    pub fn dim(&self) -> usize {
        self.origin.len()
    }

    /// The chord length |b - a|, in input units.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Where c(0) lands: the segment's first sample.
    pub fn origin(&self) -> &[f64] {
        &self.origin
    }

    /// The frame's orthonormal axes: the chord direction, then the lateral directions fitted
    /// (one after [`ChordFrameNd::fit_plane`], two after [`ChordFrameNd::fit_space`]).
    pub fn axes(&self) -> &[Vec<f64>] {
        &self.axes
    }

    /// `p` in chord units split along the chord: x = q . e1, and the lateral part w = q - x e1
    /// written to `w` (length D).
    pub fn split(&self, p: &[f64], w: &mut [f64]) -> f64 {
        for ((w, p), o) in w.iter_mut().zip(p).zip(&self.origin) {
            *w = (p - o) / self.scale;
        }
        let e1 = &self.axes[0];
        let x = dot(w, e1);
        for (w, e) in w.iter_mut().zip(e1) {
            *w -= x * e;
        }
        x
    }

    /// The sums of the least-squares fits over `samples` (n points of D numbers, flat) paired
    /// with `curve` (the primitive's chord-frame points, one per sample): sum (x - c_x)^2,
    /// sum (|w|^2 + c_y^2 + c_z^2), and the lateral parts of the samples.
    fn sums(&self, samples: &[f64], curve: &[Vec3]) -> (f64, f64, Vec<Vec<f64>>) {
        let d = self.dim();
        let (mut along, mut lateral) = (0.0, 0.0);
        let mut ws = Vec::with_capacity(curve.len());
        for (p, c) in samples.chunks_exact(d).zip(curve) {
            let mut w = vec![0.0; d];
            let x = self.split(p, &mut w);
            along += (x - c.x).powi(2);
            lateral += dot(&w, &w) + c.y * c.y + c.z * c.z;
            ws.push(w);
        }
        (along, lateral, ws)
    }

    /// A planar primitive (`curve`'s z ignored, taken as 0) laid on the samples by least
    /// squares: the frame with the lateral axis u = m / |m|, m = sum_k c_y,k w_k, and the
    /// squared error sum_k |q_k - c_k|^2 in chord units at that u. With m = 0 (a straight
    /// primitive, or samples on the chord) any u is as good; the coordinate axis least aligned
    /// with the chord is taken, made orthogonal to it.
    pub fn fit_plane(&self, samples: &[f64], curve: &[Vec3]) -> (ChordFrameNd, f64) {
        let flat: Vec<Vec3> = curve.iter().map(|c| Vec3::new(c.x, c.y, 0.0)).collect();
        let (along, lateral, ws) = self.sums(samples, &flat);
        let mut m = vec![0.0; self.dim()];
        for (w, c) in ws.iter().zip(&flat) {
            for (m, w) in m.iter_mut().zip(w) {
                *m += c.y * w;
            }
        }
        let length = norm(&m);
        let u = if length > 1e-12 * (lateral.sqrt() + 1.0) {
            m.iter().map(|x| x / length).collect()
        } else {
            self.perpendicular(&self.axes)
        };
        let mut frame = self.clone();
        frame.axes.truncate(1);
        frame.axes.push(u);
        (frame, (along + lateral - 2.0 * length).max(0.0))
    }

    /// A spatial primitive laid on the samples by least squares (D >= 4): the lateral axes
    /// (u, v) = M (M^T M)^(-1/2), M = sum_k w_k (c_y,k, c_z,k)^T, and the squared error
    /// sum (x - c_x)^2 + sum (|w|^2 + c_y^2 + c_z^2) - 2 (sigma_1 + sigma_2). In D >= 4 the
    /// frame's reflection is reached by a rotation, so mirror images add nothing. `None` below
    /// four dimensions (3D uses [`crate::ChordFrame`]'s roll, where a reflection is not a
    /// rotation).
    pub fn fit_space(&self, samples: &[f64], curve: &[Vec3]) -> Option<(ChordFrameNd, f64)> {
        let d = self.dim();
        if d < 4 {
            return None;
        }
        let (along, lateral, ws) = self.sums(samples, curve);
        let (mut my, mut mz) = (vec![0.0; d], vec![0.0; d]);
        for (w, c) in ws.iter().zip(curve) {
            for ((y, z), w) in my.iter_mut().zip(mz.iter_mut()).zip(w) {
                *y += c.y * w;
                *z += c.z * w;
            }
        }
        // S = M^T M, symmetric 2 x 2; its eigenvalues are the squared singular values of M.
        let s = Matrix2::new(dot(&my, &my), dot(&my, &mz), dot(&my, &mz), dot(&mz, &mz));
        let eigen = s.symmetric_eigen();
        let tiny = 1e-24 * (lateral + 1.0).powi(2);
        let mut order = [0, 1];
        order.sort_by(|&i, &j| eigen.eigenvalues[j].total_cmp(&eigen.eigenvalues[i]));
        let mut frame = self.clone();
        frame.axes.truncate(1);
        let mut total = 0.0;
        let mut directions: Vec<(Vec<f64>, [f64; 2])> = Vec::new();
        for &i in &order {
            let lambda = eigen.eigenvalues[i];
            let v = eigen.eigenvectors.column(i);
            if lambda > tiny {
                let sigma = lambda.sqrt();
                total += sigma;
                // M v / sigma: a unit vector orthogonal to the chord.
                let dir: Vec<f64> = my
                    .iter()
                    .zip(&mz)
                    .map(|(y, z)| (y * v[0] + z * v[1]) / sigma)
                    .collect();
                directions.push((dir, [v[0], v[1]]));
            } else {
                let mut all = frame.axes.clone();
                all.extend(directions.iter().map(|(d, _)| d.clone()));
                directions.push((self.perpendicular(&all), [v[0], v[1]]));
            }
        }
        // U = sum_i (M v_i / sigma_i) v_i^T: the images of the primitive's y and z axes.
        let (mut u, mut w) = (vec![0.0; d], vec![0.0; d]);
        for (dir, v) in &directions {
            for ((u, w), x) in u.iter_mut().zip(w.iter_mut()).zip(dir) {
                *u += x * v[0];
                *w += x * v[1];
            }
        }
        frame.axes.push(u);
        frame.axes.push(w);
        Some((frame, (along + lateral - 2.0 * total).max(0.0)))
    }

    /// A unit vector orthogonal to every one of `axes`: the coordinate axis least aligned with
    /// them, made orthogonal by Gram-Schmidt.
    fn perpendicular(&self, axes: &[Vec<f64>]) -> Vec<f64> {
        let d = self.dim();
        let mut best: Option<(f64, Vec<f64>)> = None;
        for k in 0..d {
            let mut e = vec![0.0; d];
            e[k] = 1.0;
            for a in axes {
                let f = dot(&e, a);
                for (e, a) in e.iter_mut().zip(a) {
                    *e -= f * a;
                }
            }
            let n = norm(&e);
            if best.as_ref().is_none_or(|(b, _)| n > *b + 1e-12) {
                best = Some((n, e));
            }
        }
        let (n, e) = best.unwrap_or((1.0, vec![0.0; d]));
        e.iter().map(|x| x / n).collect()
    }

    /// Maps a chord-frame point to R^D: origin + scale (c_x e1 + c_y u + c_z v), the axes that
    /// the frame has (a frame without lateral axes draws only c_x).
    pub fn to_world(&self, c: Vec3) -> Vec<f64> {
        let mut p = self.origin.clone();
        for (axis, t) in self.axes.iter().zip([c.x, c.y, c.z]) {
            for (p, a) in p.iter_mut().zip(axis) {
                *p += self.scale * t * a;
            }
        }
        p
    }

    /// `p` in the frame's coordinates: its components (chord units) along the frame's axes (0
    /// for axes it lacks), and its distance from the subspace they span. The distance of p to
    /// any point c of a primitive laid in this frame is scale x sqrt(|coordinates - c|^2 +
    /// residual^2): the fitter measures in 3D whatever D is.
    pub fn to_chord(&self, p: &[f64]) -> (Vec3, f64) {
        let mut q: Vec<f64> = p
            .iter()
            .zip(&self.origin)
            .map(|(p, o)| (p - o) / self.scale)
            .collect();
        let mut c = [0.0; 3];
        for (axis, c) in self.axes.iter().zip(c.iter_mut()) {
            *c = dot(&q, axis);
            for (q, a) in q.iter_mut().zip(axis) {
                *q -= *c * a;
            }
        }
        (Vec3::new(c[0], c[1], c[2]), norm(&q))
    }

    /// The D x D rotation from chord-frame axes to input axes: its first columns are the
    /// frame's axes, the rest completes them to an orthonormal basis (coordinate axes made
    /// orthogonal, least aligned first), the last column's sign chosen so that the determinant
    /// is +1 when the completion has a column to turn.
    pub fn rotation(&self) -> DMatrix<f64> {
        let d = self.dim();
        let mut columns = self.axes.clone();
        while columns.len() < d {
            let e = self.perpendicular(&columns);
            columns.push(e);
        }
        let mut r = DMatrix::from_fn(d, d, |i, j| columns[j][i]);
        if self.axes.len() < d && r.determinant() < 0.0 {
            r.column_mut(d - 1).neg_mut();
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ChordFrame;
    use nalgebra::DVector;
    use std::f64::consts::{PI, TAU};

    /// A deterministic orthogonal D x D matrix (QR of a fixed pseudo-random matrix).
    fn rotation(d: usize, seed: u64) -> DMatrix<f64> {
        let mut state = seed;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let a = DMatrix::from_fn(d, d, |_, _| next());
        a.qr().q()
    }

    /// A 3D segment and a planar primitive's points paired with its samples.
    fn segment() -> (Vec<Vec3>, Vec<Vec3>) {
        let samples: Vec<Vec3> = (0..=20)
            .map(|k| {
                let s = k as f64 / 20.0;
                Vec3::new(
                    3.0 * s + 0.1,
                    0.8 * (s * 3.1).sin(),
                    0.5 * s * (1.0 - s) + 0.2,
                )
            })
            .collect();
        let curve: Vec<Vec3> = (0..=20)
            .map(|k| {
                let s = k as f64 / 20.0;
                Vec3::new(s + 0.05 * (s * TAU).sin(), 0.3 * (s * PI).sin(), 0.0)
            })
            .collect();
        (samples, curve)
    }

    /// `points` placed in R^d: the first three coordinates, zeros after, turned by `r`.
    fn embedded(points: &[Vec3], r: &DMatrix<f64>) -> Vec<f64> {
        let d = r.nrows();
        points
            .iter()
            .flat_map(|p| {
                let mut v = DVector::zeros(d);
                v[0] = p.x;
                v[1] = p.y;
                v[2] = p.z;
                (r * v).iter().copied().collect::<Vec<_>>()
            })
            .collect()
    }

    #[test]
    fn a_3d_segment_turned_into_r7_fits_as_the_3d_roll_does() {
        let (samples, curve) = segment();
        // The 3D roll's least squared error (docs/algorithm.md Section 1).
        let base = ChordFrame::between(3, samples[0], samples[20]).unwrap();
        let (mut sx, mut syz, mut a, mut b) = (0.0, 0.0, 0.0, 0.0);
        for (p, c) in samples.iter().zip(&curve) {
            let q = base.to_chord(*p);
            sx += (q.x - c.x).powi(2);
            syz += q.y * q.y + q.z * q.z + c.y * c.y;
            a += q.y * c.y;
            b += q.z * c.y;
        }
        let roll = sx + syz - 2.0 * a.hypot(b);
        for (d, seed) in [(3, 1), (7, 2), (12, 3), (64, 4)] {
            let r = rotation(d, seed);
            let flat = embedded(&samples, &r);
            let frame = ChordFrameNd::between(&flat[..d], &flat[20 * d..]).unwrap();
            let (placed, error) = frame.fit_plane(&flat, &curve);
            assert!(
                (error - roll).abs() < 1e-9 * roll.max(1.0),
                "{d}: {error} {roll}"
            );
            // The error is what the placed primitive misses by, sample by sample.
            let direct: f64 = flat
                .chunks_exact(d)
                .zip(&curve)
                .map(|(p, c)| {
                    let x = placed.to_world(*c);
                    p.iter().zip(&x).map(|(p, x)| (p - x).powi(2)).sum::<f64>()
                })
                .sum::<f64>()
                / placed.scale().powi(2);
            assert!((direct - error).abs() < 1e-9, "{d}: {direct} {error}");
        }
    }

    #[test]
    fn distances_in_the_frame_are_distances_in_r_d() {
        let (samples, curve) = segment();
        let d = 9;
        let r = rotation(d, 5);
        let mut flat = embedded(&samples, &r);
        // Move the samples off the primitive's subspace too.
        for (k, x) in flat.iter_mut().enumerate() {
            *x += 0.01 * ((k * 7919) % 13) as f64;
        }
        let frame = ChordFrameNd::between(&flat[..d], &flat[20 * d..]).unwrap();
        let (placed, _) = frame.fit_plane(&flat, &curve);
        for p in flat.chunks_exact(d) {
            let (q, residual) = placed.to_chord(p);
            for c in &curve {
                let world = placed.to_world(*c);
                let exact: f64 = p.iter().zip(&world).map(|(p, x)| (p - x).powi(2)).sum();
                let framed = placed.scale().powi(2) * ((q - c).norm_squared() + residual.powi(2));
                assert!((exact - framed).abs() < 1e-9 * exact.max(1.0));
            }
        }
    }

    #[test]
    fn a_spatial_primitive_is_found_in_any_orientation() {
        let curve: Vec<Vec3> = (0..=16)
            .map(|k| {
                let s = k as f64 / 16.0;
                Vec3::new(s, 0.3 * (s * PI).sin(), 0.2 * (s * TAU).sin())
            })
            .collect();
        for (d, seed) in [(4, 6), (7, 7), (12, 8)] {
            let r = rotation(d, seed);
            let scaled: Vec<Vec3> = curve.iter().map(|c| c * 2.5).collect();
            let flat = embedded(&scaled, &r);
            let frame = ChordFrameNd::between(&flat[..d], &flat[16 * d..]).unwrap();
            let (placed, error) = frame.fit_space(&flat, &curve).unwrap();
            assert!(error < 1e-18, "{d}: {error}");
            for (p, c) in flat.chunks_exact(d).zip(&curve) {
                let x = placed.to_world(*c);
                assert!(p.iter().zip(&x).all(|(p, x)| (p - x).abs() < 1e-9));
            }
        }
        // Its mirror image too: in four dimensions a reflection of the frame is a rotation.
        let mirrored: Vec<Vec3> = curve
            .iter()
            .map(|c| Vec3::new(c.x, c.y, -c.z) * 2.5)
            .collect();
        let flat = embedded(&mirrored, &rotation(4, 10));
        let frame = ChordFrameNd::between(&flat[..4], &flat[16 * 4..]).unwrap();
        assert!(frame.fit_space(&flat, &curve).unwrap().1 < 1e-18);
        let frame = ChordFrameNd::between(&[0.0, 0.0, 0.0], &[1.0, 0.0, 0.0]).unwrap();
        assert!(frame.fit_space(&[0.0; 6], &curve[..2]).is_none());
    }

    #[test]
    fn the_rotation_is_orthonormal_and_starts_with_the_axes() {
        let (samples, curve) = segment();
        for d in [2, 3, 5, 8] {
            let r = rotation(d.max(3), 9);
            let flat = embedded(&samples, &r);
            let flat: Vec<f64> = if d == 2 {
                samples.iter().flat_map(|p| [p.x, p.y]).collect()
            } else {
                flat
            };
            let frame = ChordFrameNd::between(&flat[..d], &flat[20 * d..]).unwrap();
            let (placed, _) = frame.fit_plane(&flat, &curve);
            let rot = placed.rotation();
            let identity = rot.transpose() * &rot;
            assert!((identity - DMatrix::identity(d, d)).norm() < 1e-12);
            assert!((rot.determinant() - 1.0).abs() < 1e-9 || placed.axes().len() == d);
            for (j, axis) in placed.axes().iter().enumerate() {
                assert!(
                    axis.iter()
                        .enumerate()
                        .all(|(i, a)| (rot[(i, j)] - a).abs() < 1e-15)
                );
            }
        }
        // A straight primitive on samples along the chord: any perpendicular will do.
        let line = ChordFrameNd::between(&[0.0; 5], &[1.0, 1.0, 0.0, 0.0, 0.0]).unwrap();
        let pts = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0];
        let (placed, error) = line.fit_plane(&pts, &[Vec3::zeros(), Vec3::x()]);
        assert!(error < 1e-24 && dot(&placed.axes()[0], &placed.axes()[1]).abs() < 1e-15);
        assert!(ChordFrameNd::between(&[1.0, 2.0], &[1.0, 2.0]).is_none());
        assert!(ChordFrameNd::between(&[1.0, 2.0], &[1.0, 2.0, 3.0]).is_none());
    }
}
