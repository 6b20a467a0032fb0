//! From data to pixels: which plane of the data a picture shows ([`View3`]) and where a point of
//! that plane lands in a panel ([`View`]).

use decomp_core::DecompositionRecord;

/// Maps plane coordinates (x, y, y upwards) into a pixel box, keeping the aspect ratio:
/// `px = offset + (p - min) * scale`, y mirrored so that it grows upwards.
#[derive(Debug, Clone, Copy)]
pub struct View {
    min: (f64, f64),
    scale: f64,
    offset: (f64, f64),
    height: f64,
}

impl View {
    /// The view that fits `points` into `size` pixels below a title band of `top` pixels, with
    /// `margin` pixels on every side, centred. Non-finite extents fall back to the unit square.
    pub fn fit<'p>(
        points: impl Iterator<Item = &'p [f64]>,
        size: (u32, u32),
        top: u32,
        margin: u32,
    ) -> Self {
        let (mut x0, mut y0, mut x1, mut y1) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for p in points {
            x0 = x0.min(p[0]);
            y0 = y0.min(p[1]);
            x1 = x1.max(p[0]);
            y1 = y1.max(p[1]);
        }
        if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
            (x0, y0, x1, y1) = (0.0, 0.0, 1.0, 1.0);
        }
        let w = size.0.saturating_sub(2 * margin).max(1) as f64;
        let h = size.1.saturating_sub(top + 2 * margin).max(1) as f64;
        let (dx, dy) = ((x1 - x0).max(1e-12), (y1 - y0).max(1e-12));
        let scale = (w / dx).min(h / dy);
        View {
            min: (x0, y0),
            scale,
            offset: (
                margin as f64 + (w - dx * scale) / 2.0,
                (top + margin) as f64 + (h - dy * scale) / 2.0,
            ),
            height: dy * scale,
        }
    }

    /// Pixels per data unit.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The pixel position of a point (fractions kept).
    pub fn exact(&self, p: &[f64]) -> (f64, f64) {
        let x = self.offset.0 + (p[0] - self.min.0) * self.scale;
        let y = self.offset.1 + self.height - (p[1] - self.min.1) * self.scale;
        (x, y)
    }

    /// The pixel position of a point, on whole pixels (where marks and labels go).
    pub fn px(&self, p: &[f64]) -> (f64, f64) {
        let (x, y) = self.exact(p);
        (x.round(), y.round())
    }
}

/// A view of 3D data and of data in D >= 4 dimensions (the command line's `--view`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum View3 {
    /// 3D: the xy, xz and yz views side by side. D >= 4: the path on its first two principal
    /// axes, then each coordinate against time.
    #[default]
    All,
    /// Looking down the z axis.
    Xy,
    /// Looking along the y axis.
    Xz,
    /// Looking along the x axis.
    Yz,
    /// Isometric: the three axes at 120 degrees.
    Iso,
    /// The path on its first two principal axes (the plane of the samples' two largest
    /// variances), for any dimension.
    Principal,
    /// Each coordinate against time, one small panel per coordinate.
    Time,
    /// The path (in 3D its three views) above, each coordinate against time in a strip below:
    /// the course of a long recording, whose path alone cannot show its order. What 2D and 3D
    /// recordings of [`View3::LONG`] samples or more get from [`View3::All`].
    Strip,
}

/// One cell of a picture of data in any dimension: a plane [`View3`] of the first three
/// coordinates, the first two principal axes, or coordinate `c` against time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cell {
    /// A plane of the first three coordinates.
    Plane(View3),
    /// The first two principal axes.
    Principal,
    /// Coordinate `c` (0-based) against time.
    Time(usize),
}

impl View3 {
    /// Every view with its name, as `--view` and Python's `view=` spell it.
    pub const NAMES: [(&'static str, View3); 8] = [
        ("all", View3::All),
        ("xy", View3::Xy),
        ("xz", View3::Xz),
        ("yz", View3::Yz),
        ("iso", View3::Iso),
        ("pca", View3::Principal),
        ("time", View3::Time),
        ("strip", View3::Strip),
    ];

    /// Samples from which a 2D or 3D recording is drawn with its time strip by default
    /// ([`View3::Strip`]).
    pub const LONG: usize = 20_000;

    /// The view called `name` (see [`View3::NAMES`]); otherwise a message listing the names.
    pub fn parse(name: &str) -> Result<View3, String> {
        Self::NAMES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::NAMES.iter().map(|(n, _)| *n).collect();
                format!("view `{name}` is not one of {}", names.join(", "))
            })
    }

    /// The views a picture of 3D data shows for this choice.
    pub fn views(self) -> Vec<View3> {
        match self {
            View3::All | View3::Strip => vec![View3::Xy, View3::Xz, View3::Yz],
            v => vec![v],
        }
    }

    /// The cells a picture of data of dimension `dim` (3 or more) shows for this choice: in 3D
    /// the planes of [`View3::views`]; in D >= 4 by default the principal axes and each
    /// coordinate against time; `pca` and `time` in any dimension.
    pub fn cells(self, dim: usize) -> Vec<Cell> {
        let time = (0..dim).map(Cell::Time);
        match self {
            View3::Principal => vec![Cell::Principal],
            View3::Time => time.collect(),
            View3::All if dim > 3 => std::iter::once(Cell::Principal).chain(time).collect(),
            v => v.views().into_iter().map(Cell::Plane).collect(),
        }
    }

    /// The label drawn with the view.
    pub fn label(self) -> &'static str {
        match self {
            View3::All | View3::Xy => "xy view",
            View3::Xz => "xz view",
            View3::Yz => "yz view",
            View3::Iso => "isometric view",
            View3::Principal => "first two principal axes",
            View3::Time => "against time",
            View3::Strip => "xy view and against time",
        }
    }

    /// The plane coordinates (y up) of a point in this view, y negated first with `flip_y`.
    /// Isometric: `(x - y) cos 30°, z + (x + y) / 2`.
    pub fn project(self, p: &[f64], flip_y: bool) -> Vec<f64> {
        let c = |k: usize| p.get(k).copied().unwrap_or(0.0);
        let y = if flip_y { -c(1) } else { c(1) };
        match self {
            View3::All | View3::Xy => vec![c(0), y],
            View3::Xz => vec![c(0), c(2)],
            View3::Yz => vec![y, c(2)],
            View3::Iso => {
                let (s, h) = (30f64.to_radians().cos(), 0.5);
                vec![(c(0) - y) * s, c(2) + (c(0) + y) * h]
            }
            // Projections that need every sample are made by `Cell::records`.
            View3::Principal | View3::Time | View3::Strip => vec![c(0), y],
        }
    }

    /// `records` with their demonstration and reproduction projected into this view.
    pub fn records(
        self,
        records: &[DecompositionRecord],
        flip_y: bool,
    ) -> Vec<DecompositionRecord> {
        records
            .iter()
            .map(|r| {
                let mut r = r.clone();
                for p in r.demonstration.iter_mut().chain(r.reproduction.iter_mut()) {
                    *p = self.project(p, flip_y);
                }
                r
            })
            .collect()
    }
}

impl Cell {
    /// The label drawn with the cell.
    pub fn label(self) -> String {
        match self {
            Cell::Plane(v) => v.label().to_string(),
            Cell::Principal => "first two principal axes".into(),
            Cell::Time(c) => format!("x{} against time", c + 1),
        }
    }

    /// `records` (the strokes of one demonstration) with their demonstration and reproduction
    /// projected into this cell's plane.
    ///
    /// Principal axes: with m the samples' mean and v1, v2 the eigenvectors of their
    /// covariance with the largest eigenvalues (each signed so that its largest component is
    /// positive), a point p is drawn at ((p - m) . v1, (p - m) . v2); distances along the plane
    /// are distances in the data. Time: t (the record's times, else the sample index) scaled
    /// so that the stroke's duration spans 1.6 times the coordinate's range (a wide panel), and
    /// the coordinate upwards.
    pub fn records(
        self,
        records: &[DecompositionRecord],
        flip_y: bool,
    ) -> Vec<DecompositionRecord> {
        match self {
            Cell::Plane(v) => v.records(records, flip_y),
            Cell::Principal => {
                let axes = principal_axes(records);
                map_points(records, |_, p| {
                    let along = |a: &[f64]| p.iter().zip(a).map(|(p, a)| p * a).sum::<f64>();
                    vec![along(&axes[0]) - axes[2][0], along(&axes[1]) - axes[2][1]]
                })
            }
            Cell::Time(c) => against_time(records, c, 1.6),
        }
    }
}

/// `records` with coordinate `c` (0-based) drawn against time: t (the record's times, else the
/// sample index) scaled so that the strokes' duration spans `aspect` times the coordinate's
/// range, the coordinate upwards.
pub(crate) fn against_time(
    records: &[DecompositionRecord],
    c: usize,
    aspect: f64,
) -> Vec<DecompositionRecord> {
    let (lo, hi) = records
        .iter()
        .flat_map(|r| r.demonstration.iter().chain(&r.reproduction))
        .filter_map(|p| p.get(c))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let range = if hi > lo { hi - lo } else { 1.0 };
    let clock = |r: &DecompositionRecord, k: usize| r.times.get(k).copied().unwrap_or(k as f64);
    let (t0, t1) = records
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |acc, r| {
            let n = r.demonstration.len().max(r.reproduction.len());
            if n == 0 {
                return acc;
            }
            (acc.0.min(clock(r, 0)), acc.1.max(clock(r, n - 1)))
        });
    let span = if t1 > t0 { t1 - t0 } else { 1.0 };
    map_points(records, |(r, k), p| {
        let t = (clock(r, k) - t0) / span * aspect * range;
        vec![t, p.get(c).copied().unwrap_or(0.0)]
    })
}

/// `records` with every point of their demonstration and reproduction replaced by
/// `f((record, sample index), point)`.
fn map_points(
    records: &[DecompositionRecord],
    f: impl Fn((&DecompositionRecord, usize), &[f64]) -> Vec<f64>,
) -> Vec<DecompositionRecord> {
    records
        .iter()
        .map(|r| {
            let mut out = r.clone();
            for (k, p) in out.demonstration.iter_mut().enumerate() {
                *p = f((r, k), p);
            }
            for (k, p) in out.reproduction.iter_mut().enumerate() {
                *p = f((r, k), p);
            }
            out
        })
        .collect()
}

/// The two leading principal axes of the records' demonstration samples and, third, the
/// mean's coordinates along them.
fn principal_axes(records: &[DecompositionRecord]) -> [Vec<f64>; 3] {
    let samples: Vec<&Vec<f64>> = records.iter().flat_map(|r| &r.demonstration).collect();
    let d = samples.iter().map(|p| p.len()).max().unwrap_or(2).max(2);
    let n = samples.len().max(1) as f64;
    let mut mean = vec![0.0; d];
    for p in &samples {
        for (m, v) in mean.iter_mut().zip(p.iter()) {
            *m += v / n;
        }
    }
    let mut cov = nalgebra::DMatrix::<f64>::zeros(d, d);
    for p in &samples {
        let x = nalgebra::DVector::from_fn(d, |i, _| p.get(i).copied().unwrap_or(0.0) - mean[i]);
        cov += &x * x.transpose();
    }
    let eig = nalgebra::SymmetricEigen::new(cov);
    let mut order: Vec<usize> = (0..d).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[j].total_cmp(&eig.eigenvalues[i]));
    let axis = |k: usize| -> Vec<f64> {
        let v: Vec<f64> = eig.eigenvectors.column(order[k]).iter().copied().collect();
        let big = v
            .iter()
            .copied()
            .fold(0.0, |b: f64, x| if x.abs() > b.abs() { x } else { b });
        let sign = if big < 0.0 { -1.0 } else { 1.0 };
        v.iter().map(|x| x * sign).collect()
    };
    let (u, v) = (axis(0), axis(1));
    let at = |a: &[f64]| mean.iter().zip(a).map(|(m, a)| m * a).sum::<f64>();
    let centre = vec![at(&u), at(&v)];
    [u, v, centre]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_view_keeps_its_two_axes() {
        let p = [1.0, 2.0, 3.0];
        assert_eq!(View3::Xy.project(&p, false), vec![1.0, 2.0]);
        assert_eq!(View3::Xy.project(&p, true), vec![1.0, -2.0]);
        assert_eq!(View3::Xz.project(&p, false), vec![1.0, 3.0]);
        assert_eq!(View3::Yz.project(&p, false), vec![2.0, 3.0]);
        // Isometric: a move along z goes straight up the picture.
        let up = View3::Iso.project(&[0.0, 0.0, 1.0], false);
        assert!(up[0].abs() < 1e-12 && (up[1] - 1.0).abs() < 1e-12);
        assert_eq!(View3::All.views().len(), 3);
        for (name, v) in View3::NAMES {
            assert_eq!(View3::parse(name), Ok(v));
        }
        assert_eq!(
            View3::parse("side").unwrap_err(),
            "view `side` is not one of all, xy, xz, yz, iso, pca, time, strip"
        );
    }

    #[test]
    fn data_in_d_dimensions_shows_its_principal_plane_and_each_coordinate_against_time() {
        assert_eq!(View3::All.cells(7).len(), 8);
        assert_eq!(
            View3::All.cells(3),
            vec![
                Cell::Plane(View3::Xy),
                Cell::Plane(View3::Xz),
                Cell::Plane(View3::Yz)
            ]
        );
        assert_eq!(
            View3::Time.cells(4),
            (0..4).map(Cell::Time).collect::<Vec<_>>()
        );
        assert_eq!(View3::Principal.cells(12), vec![Cell::Principal]);
        // A planar path in R^5: the principal plane keeps its distances.
        let (u, v) = ([0.6, 0.0, 0.8, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, 0.0]);
        let plane: Vec<(f64, f64)> = (0..20)
            .map(|k| {
                let t = k as f64 / 19.0;
                (3.0 * t, (t * 6.0).sin())
            })
            .collect();
        let demonstration: Vec<Vec<f64>> = plane
            .iter()
            .map(|&(a, b)| (0..5).map(|i| 1.0 + a * u[i] + b * v[i]).collect())
            .collect();
        let record = DecompositionRecord {
            demonstration: demonstration.clone(),
            reproduction: demonstration,
            times: (0..20).map(|k| 0.1 * k as f64).collect(),
            ..serde_json::from_str::<DecompositionRecord>(EMPTY).unwrap()
        };
        let flat = Cell::Principal.records(std::slice::from_ref(&record), false);
        let d = |p: &[f64], q: &[f64]| {
            p.iter()
                .zip(q)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        for j in 0..20 {
            let (a, b) = (plane[0], plane[j]);
            let truth = ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
            assert!((d(&flat[0].demonstration[0], &flat[0].demonstration[j]) - truth).abs() < 1e-9);
        }
        // Against time: the coordinate upwards, time to the right.
        let timed = Cell::Time(2).records(std::slice::from_ref(&record), false);
        for (p, q) in timed[0].demonstration.iter().zip(&record.demonstration) {
            assert_eq!(p[1], q[2]);
        }
        assert!(timed[0].demonstration.windows(2).all(|w| w[1][0] > w[0][0]));
    }

    /// A record with no samples and no segments.
    const EMPTY: &str = r#"{"set":"s","strategy":"refined","alignment":"best","stop_rule":"within:1.25","precision":0.025,"brush":0.1,"dim":5,"samples":0,"max_error":0,"rmse":0,"iterations":0,"termination":"converged","decomposition_points":[],"segments":[],"reproduction":[],"history":[]}"#;

    #[test]
    fn a_view_keeps_the_aspect_ratio_and_puts_y_up() {
        let pts = [vec![0.0, 0.0], vec![2.0, 1.0]];
        let v = View::fit(pts.iter().map(Vec::as_slice), (220, 120), 0, 10);
        assert_eq!(v.scale(), 100.0);
        assert_eq!(v.exact(&[0.0, 0.0]), (10.0, 110.0));
        assert_eq!(v.exact(&[2.0, 1.0]), (210.0, 10.0));
    }
}
