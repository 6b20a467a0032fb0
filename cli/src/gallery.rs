//! `decomp sets show`: a set's primitives as a table and a gallery (the paper's Fig. 2).

use decomp_core::PrimitiveSource;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::render::{PALETTE, Picture, View, polyline};

/// Points drawn per primitive.
const SAMPLES: usize = 101;

/// Every primitive of a set in its chord frame, from (0, 0) to (1, 0).
pub struct Gallery {
    /// Name and sampled (x, y) points of each primitive.
    primitives: Vec<(String, Vec<Vec<f64>>)>,
}

impl Gallery {
    /// Samples every primitive of `set` (3D primitives are drawn in their xy plane).
    pub fn new(set: &dyn PrimitiveSource) -> Self {
        Gallery {
            primitives: (0..set.len())
                .map(|i| {
                    let pts = set
                        .sample(i, SAMPLES)
                        .iter()
                        .map(|p| vec![p.x, p.y])
                        .collect();
                    (set.primitive_name(i).to_string(), pts)
                })
                .collect(),
        }
    }

    /// Number of primitives.
    pub fn len(&self) -> usize {
        self.primitives.len()
    }

    /// One line per primitive: index, name, largest deviation from the chord (chord lengths)
    /// and arc length over chord length.
    pub fn table(&self) -> String {
        let mut out = format!(
            "{:>5}  {:<24} {:>10} {:>10}\n",
            "#", "primitive", "deviation", "arc/chord"
        );
        for (i, (name, pts)) in self.primitives.iter().enumerate() {
            let dev = pts.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
            let arc: f64 = pts
                .windows(2)
                .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
                .sum();
            out += &format!("{i:>5}  {name:<24} {dev:>10.3} {arc:>10.3}\n");
        }
        out
    }
}

impl Picture for Gallery {
    fn panels(&self) -> usize {
        self.primitives.len()
    }

    fn draw<DB: DrawingBackend>(
        &self,
        k: usize,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), String> {
        let (name, pts) = &self.primitives[k];
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        // A common frame for every panel, so that the shapes compare: x in [-0.1, 1.1] and
        // y in [-0.6, 0.6] chord lengths, widened if a primitive reaches further.
        let reach = pts.iter().map(|p| p[1].abs()).fold(0.6, f64::max);
        let corners = [vec![-0.1, -reach], vec![1.1, reach]];
        let view = View::fit(
            corners.iter().map(Vec::as_slice),
            area.dim_in_pixel(),
            18,
            6,
        );
        polyline(
            area,
            vec![view.exact(&[0.0, 0.0]), view.exact(&[1.0, 0.0])],
            RGBColor(210, 210, 210).stroke_width(1),
        )
        .map_err(e)?;
        polyline(
            area,
            pts.iter().map(|p| view.exact(p)).collect::<Vec<_>>(),
            PALETTE[0].stroke_width(2),
        )
        .map_err(e)?;
        for end in [[0.0, 0.0], [1.0, 0.0]] {
            area.draw(&Circle::new(view.px(&end), 2, BLACK.filled()))
                .map_err(e)?;
        }
        crate::text::draw_text(area, &format!("{k}: {name}"), (4, 3), 10.0, BLACK).map_err(e)?;
        Ok(())
    }
}
