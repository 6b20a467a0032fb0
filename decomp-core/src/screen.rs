//! Screening: every primitive of a set scored at once on a fixed grid of alignment parameters,
//! to shortlist the few that a long segment's fit scores on all its samples.

use crate::Vec3;

/// Intervals of the screening grid: primitives are compared at u = j / SCREEN, j = 0..=SCREEN.
pub(crate) const SCREEN: usize = 16;

/// Primitives whose screening sums are accumulated together, in registers.
const LANES: usize = 8;

/// One pairing's screening table: each primitive's point at the grid parameters u_j = j /
/// `SCREEN`, stored in blocks of `LANES` primitives (the set padded with zero curves to a
/// multiple of it), grid point by grid point within a block (the x of the block's primitives,
/// then their y, then their z), so that a block's sums stay in registers while the grid is
/// read in order; and each primitive's sum of squared norms.
///
/// With q~_j the segment's chord-frame samples at the same u_j (interpolated between samples),
/// primitive i's screening score is
///
/// S_i = sum_j |q~_j - c_i(u_j)|^2 = Q - 2 sum_j q~_j . c_i(u_j) + C_i,
///
/// Q = sum_j |q~_j|^2 and C_i = sum_j |c_i(u_j)|^2: one dot product per primitive. The mirror
/// image (2D) negates the y terms of the dot product; the roll about the chord (3D) is the
/// closed form of the full score, on the same sums.
#[derive(Debug, Clone)]
pub(crate) struct ScreenTable {
    primitives: usize,
    /// Block b, grid point j: x, y and z of the block's primitives at `3 LANES (b (SCREEN + 1)
    /// + j)`.
    points: Vec<f64>,
    /// Per primitive: C_i over x and y (what a planar score reads), and over z.
    planar_norms: Vec<f64>,
    z_norms: Vec<f64>,
}

impl ScreenTable {
    /// The table of `primitives` curves given by `at(i, j)`, primitive i at grid point j.
    pub(crate) fn new(primitives: usize, at: impl Fn(usize, usize) -> Vec3) -> Self {
        let n = primitives;
        let blocks = n.div_ceil(LANES);
        let mut points = vec![0.0; 3 * LANES * (SCREEN + 1) * blocks];
        let (mut planar_norms, mut z_norms) = (vec![0.0; n], vec![0.0; n]);
        for j in 0..=SCREEN {
            for i in 0..n {
                let c = at(i, j);
                let row = 3 * LANES * ((i / LANES) * (SCREEN + 1) + j);
                points[row + i % LANES] = c.x;
                points[row + LANES + i % LANES] = c.y;
                points[row + 2 * LANES + i % LANES] = c.z;
                planar_norms[i] += c.x * c.x + c.y * c.y;
                z_norms[i] += c.z * c.z;
            }
        }
        ScreenTable {
            primitives,
            points,
            planar_norms,
            z_norms,
        }
    }

    /// Every primitive's screening score against the grid samples `grid`, into `out` as
    /// (score, primitive): in the plane (x and y only, as a planar fit scores), the least over
    /// the mirror image when `mirror`; with `spatial` (3D) in space, the least over the roll
    /// about the chord.
    pub(crate) fn scores(
        &self,
        grid: &[Vec3; SCREEN + 1],
        mirror: bool,
        spatial: bool,
        out: &mut Vec<(f64, usize)>,
    ) {
        let n = self.primitives;
        let q2: f64 = grid
            .iter()
            .map(|q| q.x * q.x + q.y * q.y + if spatial { q.z * q.z } else { 0.0 })
            .sum();
        out.clear();
        let block_len = 3 * LANES * (SCREEN + 1);
        for (b, block) in self.points.chunks_exact(block_len).enumerate() {
            // Per primitive of the block: sum q.x c.x, sum q.y c.y (+ q.z c.z in 3D), and in
            // 3D sum (q.z c.y - q.y c.z), over the grid in order.
            let (mut along, mut across, mut twist) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            for (q, row) in grid.iter().zip(block.chunks_exact(3 * LANES)) {
                let (xs, ys, zs) = (&row[..LANES], &row[LANES..2 * LANES], &row[2 * LANES..]);
                for l in 0..LANES {
                    along[l] += q.x * xs[l];
                    across[l] += q.y * ys[l];
                }
                if spatial {
                    for l in 0..LANES {
                        across[l] += q.z * zs[l];
                        twist[l] += q.z * ys[l] - q.y * zs[l];
                    }
                }
            }
            for l in 0..LANES.min(n - b * LANES) {
                let i = b * LANES + l;
                let norm = self.planar_norms[i] + if spatial { self.z_norms[i] } else { 0.0 };
                let base = q2 + norm - 2.0 * along[l];
                let score = if spatial {
                    base - 2.0 * across[l].hypot(twist[l])
                } else if mirror {
                    base - 2.0 * across[l].abs()
                } else {
                    base - 2.0 * across[l]
                };
                out.push((score, i));
            }
        }
    }
}

/// The chord-frame samples `q` of a segment at the grid parameters u_j = j / `SCREEN`, linearly
/// interpolated between the samples whose alignment parameters `u` (non-decreasing, from 0 to 1)
/// enclose u_j.
pub(crate) fn resample(q: &[Vec3], u: &[f64], grid: &mut [Vec3; SCREEN + 1]) {
    let m = q.len().min(u.len());
    if m < 2 {
        grid.fill(q.first().copied().unwrap_or_else(Vec3::zeros));
        return;
    }
    // k: the last sample before the grid parameter (u_k < t, or k = 0), found by bisection
    // of the samples after the previous one's.
    let mut k = 0;
    for (j, g) in grid.iter_mut().enumerate() {
        let t = j as f64 / SCREEN as f64;
        k += u[k + 1..m - 1].partition_point(|&v| v < t);
        let (u0, u1) = (u[k], u[k + 1]);
        let f = if u1 > u0 {
            ((t - u0) / (u1 - u0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        *g = q[k] + (q[k + 1] - q[k]) * f;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three curves: a line, an arc up and its mirror image, in the plane; and a tilted arc.
    fn curve(i: usize, u: f64) -> Vec3 {
        let h = (std::f64::consts::PI * u).sin();
        match i {
            0 => Vec3::new(u, 0.0, 0.0),
            1 => Vec3::new(u, 0.3 * h, 0.0),
            2 => Vec3::new(u, -0.3 * h, 0.0),
            _ => Vec3::new(u, 0.2 * h, 0.2 * h),
        }
    }

    fn brute(i: usize, grid: &[Vec3; SCREEN + 1], mirror: bool, spatial: bool) -> f64 {
        let at = |j: usize| curve(i, j as f64 / SCREEN as f64);
        let flat = |v: Vec3| Vec3::new(v.x, v.y, 0.0);
        let planar: f64 = (0..=SCREEN)
            .map(|j| (flat(grid[j]) - flat(at(j))).norm_squared())
            .sum();
        if spatial {
            // The best roll about the chord (x axis), by a fine search.
            (0..3600)
                .map(|k| {
                    let (s, c) = (k as f64 * std::f64::consts::TAU / 3600.0).sin_cos();
                    (0..=SCREEN)
                        .map(|j| {
                            let p = at(j);
                            let r = Vec3::new(p.x, c * p.y - s * p.z, s * p.y + c * p.z);
                            (grid[j] - r).norm_squared()
                        })
                        .sum::<f64>()
                })
                .fold(f64::INFINITY, f64::min)
        } else if mirror {
            let flipped: f64 = (0..=SCREEN)
                .map(|j| {
                    let p = at(j);
                    (flat(grid[j]) - Vec3::new(p.x, -p.y, 0.0)).norm_squared()
                })
                .sum();
            planar.min(flipped)
        } else {
            planar
        }
    }

    #[test]
    fn the_dot_product_scores_are_the_sums_of_squares() {
        let table = ScreenTable::new(4, |i, j| curve(i, j as f64 / SCREEN as f64));
        let mut grid = [Vec3::zeros(); SCREEN + 1];
        for (j, g) in grid.iter_mut().enumerate() {
            let u = j as f64 / SCREEN as f64;
            *g = Vec3::new(u, 0.25 * (3.0 * u).sin(), 0.1 * u * u);
        }
        let mut out = Vec::new();
        for (mirror, spatial) in [(false, false), (true, false), (false, true)] {
            table.scores(&grid, mirror, spatial, &mut out);
            for &(s, i) in &out {
                let b = brute(i, &grid, mirror, spatial);
                let tolerance = if spatial { 1e-5 } else { 1e-12 };
                assert!(
                    (s - b).abs() < tolerance,
                    "{i} {mirror} {spatial}: {s} vs {b}"
                );
            }
        }
        // Mirroring lets the arc up fit a sample set drawn below the chord.
        grid.iter_mut()
            .for_each(|g| *g = Vec3::new(g.x, -g.y.abs(), 0.0));
        table.scores(&grid, true, false, &mut out);
        assert!((out[1].0 - out[2].0).abs() < 1e-12);
    }

    #[test]
    fn resampling_interpolates_between_the_enclosing_samples() {
        // Uneven parameters: u = s^2 over 40 samples of the line x = u, y = 2u.
        let u: Vec<f64> = (0..40).map(|k| (k as f64 / 39.0).powi(2)).collect();
        let q: Vec<Vec3> = u.iter().map(|&u| Vec3::new(u, 2.0 * u, 0.0)).collect();
        let mut grid = [Vec3::zeros(); SCREEN + 1];
        resample(&q, &u, &mut grid);
        for (j, g) in grid.iter().enumerate() {
            let t = j as f64 / SCREEN as f64;
            assert!(
                (g - Vec3::new(t, 2.0 * t, 0.0)).norm() < 1e-12,
                "{j}: {g:?}"
            );
        }
        // Repeated parameters (a pause) and two samples only.
        resample(&q[..2], &[0.0, 1.0], &mut grid);
        assert_eq!(grid[SCREEN], q[1]);
        resample(
            &[Vec3::x(), Vec3::y(), Vec3::z()],
            &[0.0, 0.0, 1.0],
            &mut grid,
        );
        assert_eq!(grid[0], Vec3::x());
        assert_eq!(grid[SCREEN], Vec3::z());
    }
}
