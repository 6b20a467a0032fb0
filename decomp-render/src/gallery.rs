//! A set's primitives side by side, each in its chord frame (the paper's Fig. 2).

use decomp_core::PrimitiveSource;

use crate::canvas::{Region, Stroke};
use crate::picture::Picture;
use crate::{BLACK, Colour, PALETTE, View};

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

    /// Whether the set has no primitive.
    pub fn is_empty(&self) -> bool {
        self.primitives.is_empty()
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

    fn draw(&self, k: usize, area: &mut Region<'_>) {
        let (name, pts) = &self.primitives[k];
        // A common frame for every panel, so that the shapes compare: x in [-0.1, 1.1] and
        // y in [-0.6, 0.6] chord lengths, widened if a primitive reaches further.
        let reach = pts.iter().map(|p| p[1].abs()).fold(0.6, f64::max);
        let corners = [vec![-0.1, -reach], vec![1.1, reach]];
        let view = View::fit(corners.iter().map(Vec::as_slice), area.size(), 18, 6);
        area.polyline(
            &[view.exact(&[0.0, 0.0]), view.exact(&[1.0, 0.0])],
            Stroke::new(Colour::rgb(210, 210, 210), 1.0),
        );
        let curve: Vec<(f64, f64)> = pts.iter().map(|p| view.exact(p)).collect();
        let mark = crate::Mark {
            segment: k,
            primitive: name,
            title: name,
        };
        area.marked_polyline(&curve, Stroke::new(PALETTE[0], crate::SEGMENT_WIDTH), &mark);
        for end in [[0.0, 0.0], [1.0, 0.0]] {
            area.circle(view.px(&end), 2.0, Some(BLACK), None);
        }
        area.text((4.0, 3.0), 10.0, BLACK, &format!("{k}: {name}"));
    }
}
