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

/// A view of 3D data (the command line's `--view`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum View3 {
    /// The xy, xz and yz views side by side.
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
}

impl View3 {
    /// Every view with its name, as `--view` and Python's `view=` spell it.
    pub const NAMES: [(&'static str, View3); 5] = [
        ("all", View3::All),
        ("xy", View3::Xy),
        ("xz", View3::Xz),
        ("yz", View3::Yz),
        ("iso", View3::Iso),
    ];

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
            View3::All => vec![View3::Xy, View3::Xz, View3::Yz],
            v => vec![v],
        }
    }

    /// The label drawn with the view.
    pub fn label(self) -> &'static str {
        match self {
            View3::All | View3::Xy => "xy view",
            View3::Xz => "xz view",
            View3::Yz => "yz view",
            View3::Iso => "isometric view",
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
            "view `side` is not one of all, xy, xz, yz, iso"
        );
    }

    #[test]
    fn a_view_keeps_the_aspect_ratio_and_puts_y_up() {
        let pts = [vec![0.0, 0.0], vec![2.0, 1.0]];
        let v = View::fit(pts.iter().map(Vec::as_slice), (220, 120), 0, 10);
        assert_eq!(v.scale(), 100.0);
        assert_eq!(v.exact(&[0.0, 0.0]), (10.0, 110.0));
        assert_eq!(v.exact(&[2.0, 1.0]), (210.0, 10.0));
    }
}
