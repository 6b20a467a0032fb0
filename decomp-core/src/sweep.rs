//! Every primitive of a set scored at once on a short planar segment: the set's tables laid out
//! entry by entry, so that one sample's contribution to every primitive's score is a run of
//! arithmetic over contiguous memory.

use crate::Vec3;
use crate::prepared::{DENSE, TablePos};

/// One pairing's table (uniform time or uniform arc length) of a set, x and y only, entry by
/// entry: for entry j, the x of every primitive's point j, then the y, then the x and y of the
/// step to point j + 1.
///
/// [`PlanarSweep::scores`] computes, for every primitive i at once, the two sums
/// sum_k |q_k - c_i(u_k)|^2 and sum_k |q_k - M c_i(u_k)|^2 (M the mirror image about the chord)
/// with exactly the arithmetic of a single primitive's score, sample by sample in the same
/// order, so the sums are the same bit for bit. Without the bound a single score checks, it
/// reads every sample of every primitive, which costs less than scoring primitive by primitive
/// on segments short enough (a few tens of samples) that the bound would cut little.
#[derive(Debug, Clone)]
pub(crate) struct PlanarSweep {
    primitives: usize,
    /// Entry j of 4 n values at 4 j n: x, y, step x, step y of every primitive.
    entries: Vec<f64>,
}

impl PlanarSweep {
    /// The sweep table of `primitives` tables of `DENSE - 1` (point, step) pairs each, one after
    /// the other in `ramps`.
    pub(crate) fn new(primitives: usize, ramps: &[[Vec3; 2]]) -> Self {
        let n = primitives;
        let mut entries = vec![0.0; 4 * n * (DENSE - 1)];
        for (i, table) in ramps.chunks_exact(DENSE - 1).take(n).enumerate() {
            for (j, [point, step]) in table.iter().enumerate() {
                let e = &mut entries[4 * j * n..4 * (j + 1) * n];
                e[i] = point.x;
                e[n + i] = point.y;
                e[2 * n + i] = step.x;
                e[3 * n + i] = step.y;
            }
        }
        PlanarSweep {
            primitives,
            entries,
        }
    }

    /// Every primitive's planar squared error against chord-frame samples `q` at table
    /// positions `at`: plain into `plain`, mirrored into `mirrored`, primitive by primitive.
    pub(crate) fn scores(
        &self,
        q: &[Vec3],
        at: &[TablePos],
        plain: &mut Vec<f64>,
        mirrored: &mut Vec<f64>,
    ) {
        let n = self.primitives;
        plain.clear();
        plain.resize(n, 0.0);
        mirrored.clear();
        mirrored.resize(n, 0.0);
        let (plain, mirrored) = (&mut plain[..n], &mut mirrored[..n]);
        for (q, at) in q.iter().zip(at) {
            let (j, f) = at.entry();
            let e = &self.entries[4 * j * n..4 * (j + 1) * n];
            let (px, py, sx, sy) = (&e[..n], &e[n..2 * n], &e[2 * n..3 * n], &e[3 * n..]);
            for i in 0..n {
                let (cx, cy) = (px[i] + sx[i] * f, py[i] + sy[i] * f);
                let dx = (q.x - cx).powi(2);
                plain[i] += dx + (q.y - cy).powi(2);
                mirrored[i] += dx + (q.y + cy).powi(2);
            }
        }
    }
}
