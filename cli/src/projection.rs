//! Which plane of the data a picture shows: the xy plane of 2D input (y up, or down for
//! tablets with `--flip-y`), and for 3D input three orthographic views side by side or one view
//! chosen by `--view`.

use decomp_core::DecompositionRecord;

/// A view of 3D data (`--view`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, clap::ValueEnum)]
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

    /// The 2D drawing coordinates of a point (y up) in this view, y negated with `flip_y`.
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
                let project = |pts: &mut Vec<Vec<f64>>| {
                    for p in pts.iter_mut() {
                        *p = self.project(p, flip_y);
                    }
                };
                project(&mut r.demonstration);
                project(&mut r.reproduction);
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
    }
}
