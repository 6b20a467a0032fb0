//! Retention: how recognisable reproductions stay, by nearest-neighbour classification.

use decomp_recognition::{Curve, descriptor};

/// Leave-one-out nearest-neighbour accuracy: each `queries[i]` is labelled by its nearest
/// `references[j]`, j != i (descriptor distance), and compared with `labels[i]`.
pub fn nearest_neighbour_accuracy(
    queries: &[Curve],
    references: &[Curve],
    labels: &[String],
) -> f64 {
    if queries.is_empty() {
        return 0.0;
    }
    let mut right = 0;
    for (i, q) in queries.iter().enumerate() {
        let nearest = references
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(j, r)| (q.squared_distance(r), j))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, j)) = nearest
            && labels[j] == labels[i]
        {
            right += 1;
        }
    }
    right as f64 / queries.len() as f64
}

/// Accuracy of the originals, accuracy of the reproductions (each classified among the *other*
/// originals), and retention = the second divided by the first.
pub fn retention(
    originals: &[Curve],
    reproductions: &[Curve],
    labels: &[String],
) -> (f64, f64, f64) {
    let read = |c: &[Curve]| -> Vec<Curve> { c.iter().map(descriptor).collect() };
    let (base, rep) = (read(originals), read(reproductions));
    let a0 = nearest_neighbour_accuracy(&base, &base, labels);
    let a1 = nearest_neighbour_accuracy(&rep, &base, labels);
    (a0, a1, if a0 > 0.0 { a1 / a0 } else { 0.0 })
}

#[cfg(test)]
mod tests {
    use super::*;
    use decomp_core::Vec3;

    fn circle(r: f64, n: usize, phase: f64) -> Curve {
        let points: Vec<Vec3> = (0..n)
            .map(|k| {
                let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                Vec3::new(r * a.cos() + 3.0, r * a.sin(), 0.0)
            })
            .collect();
        Curve::from_points(&points)
    }

    fn line(len: f64, n: usize) -> Curve {
        let points: Vec<Vec3> = (0..n)
            .map(|k| Vec3::new(len * k as f64 / n as f64, 0.5, 0.0))
            .collect();
        Curve::from_points(&points)
    }

    #[test]
    fn classification_and_retention() {
        let originals = vec![
            circle(1.0, 40, 0.0),
            circle(2.0, 60, 0.0),
            line(1.0, 30),
            line(3.0, 20),
        ];
        let labels: Vec<String> = ["o", "o", "l", "l"].iter().map(|s| s.to_string()).collect();
        // Reproductions that keep the shapes are classified as well as the originals.
        let (a0, a1, r) = retention(&originals, &originals, &labels);
        assert_eq!((a0, a1, r), (1.0, 1.0, 1.0));
        // Reproductions that turn every circle into a line lose the circles.
        let bad = vec![line(1.0, 40), line(2.0, 60), line(1.0, 30), line(3.0, 20)];
        let (_, a1, r) = retention(&originals, &bad, &labels);
        assert_eq!((a1, r), (0.5, 0.5));
    }
}
