//! Plugging in your own primitives: a set of circular arcs, and a drawing made of arcs read
//! back as arcs.
//!
//! ```text
//! cargo run -p decomp-core --example custom_set
//! ```
//!
//! A primitive set implements five methods of [`PrimitiveSource`]; everything else (the fit in
//! the chord frame, the brush, the stop test, the strategies) comes from decomp.

use std::f64::consts::PI;

use decomp_core::{Decomposer, PrimitiveSource, Strategy, Trajectory, Vec3};

/// Circular arcs from (0, 0) to (1, 0) bulging by `sagitta` chord lengths (0: the straight
/// line; > 0 to the left, < 0 to the right), traversed at constant speed.
struct Arcs {
    sagittas: Vec<f64>,
    names: Vec<String>,
}

impl Arcs {
    fn new(sagittas: &[f64]) -> Self {
        Arcs {
            sagittas: sagittas.to_vec(),
            names: sagittas.iter().map(|h| format!("arc({h:+.2})")).collect(),
        }
    }
}

impl PrimitiveSource for Arcs {
    fn name(&self) -> &str {
        "arcs"
    }

    fn precision(&self) -> f64 {
        0.03
    }

    fn len(&self) -> usize {
        self.sagittas.len()
    }

    fn primitive_name(&self, index: usize) -> &str {
        &self.names[index]
    }

    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let h = self.sagittas[index];
        for (o, &s) in out.iter_mut().zip(s) {
            *o = if h.abs() < 1e-12 {
                Vec3::new(s, 0.0, 0.0)
            } else {
                // The circle through (0, 0), (1/2, h), (1, 0): centre (1/2, k), radius r.
                let k = (h * h - 0.25) / (2.0 * h);
                let r = (0.25 + k * k).sqrt();
                let start = (-k).atan2(-0.5);
                let end = (-k).atan2(0.5);
                // Sweep the way that passes through (1/2, h).
                let mut sweep = end - start;
                if h > 0.0 && sweep > 0.0 {
                    sweep -= 2.0 * PI;
                } else if h < 0.0 && sweep < 0.0 {
                    sweep += 2.0 * PI;
                }
                let a = start + s * sweep;
                Vec3::new(0.5 + r * a.cos(), k + r * a.sin(), 0.0)
            };
        }
    }
}

fn main() -> Result<(), decomp_core::Error> {
    let set = Arcs::new(&[0.0, 0.1, -0.1, 0.25, -0.25, 0.5, -0.5]);
    set.validate()?;

    // A drawing: a half circle up, a straight stroke, a shallow arc down; 60 samples each,
    // sharing the junction samples.
    let parts = [
        (5, Vec3::new(0.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0)),
        (0, Vec3::new(2.0, 0.0, 0.0), Vec3::new(3.0, -1.0, 0.0)),
        (4, Vec3::new(3.0, -1.0, 0.0), Vec3::new(5.0, -1.0, 0.0)),
    ];
    let mut points = vec![Vec3::zeros()];
    for &(i, a, b) in &parts {
        let d = b - a;
        let s: Vec<f64> = (1..=60).map(|k| f64::from(k) / 60.0).collect();
        let mut c = vec![Vec3::zeros(); s.len()];
        set.eval_into(i, &s, &mut c);
        // Chord frame to the drawing: rotate e_x onto d and scale by |d|.
        points.extend(
            c.iter()
                .map(|c| a + Vec3::new(d.x * c.x - d.y * c.y, d.y * c.x + d.x * c.y, 0.0)),
        );
    }
    let drawing = Trajectory::new(2, points)?;

    for strategy in [Strategy::Paper, Strategy::Refined] {
        // `Box<dyn PrimitiveSource>` goes through the same solver as the concrete type.
        let boxed: Box<dyn PrimitiveSource> = Box::new(Arcs::new(&set.sagittas));
        let result = Decomposer::new(&boxed)?
            .strategy(strategy)
            .decompose(&drawing)?;
        println!(
            "{}: {} segments, max error {:.4} (brush {:.4})",
            strategy.as_str(),
            result.segments.len(),
            result.max_error,
            result.brush
        );
        for s in &result.segments {
            println!("  samples {:>3}..{:<3} {}", s.start, s.end, s.name());
        }
    }
    Ok(())
}
