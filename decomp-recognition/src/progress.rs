//! How far a demonstration has come: the cues early recognition weighs, besides the shape
//! drawn so far, to judge which beginning of which reference a partial demonstration is
//! (issue 27; docs/algorithm.md, Section 19).

use decomp_core::Trajectory;

use crate::{Curve, DESCRIPTOR_POINTS};

/// The share of the samples so far over which [`Progress`] averages the speed: the speed is
/// an exponential average of the step lengths whose time constant is this share of the samples
/// read (at least one sample), so the pace means the same at any sampling rate.
pub const PACE_SHARE: f64 = 0.05;

/// How far a demonstration has come, measured on its samples as they arrive:
///
/// - `samples()`, n: the samples up to the last one that moved (the clock);
/// - `path_length()`, L: the length of the path the samples have drawn, in the data's units;
/// - `pace()`, σ = v n / L: the speed at the last sample that moved, v, over the mean speed so
///   far, L / n (1 at a steady speed, near 0 where the movement comes to rest), where v is the
///   exponential average v_k = v_(k-1) + (s_k - v_(k-1)) / max(1, [`PACE_SHARE`] k) of the step
///   lengths s_k up to sample k.
///
/// A reference keeps the same cues at each of its descriptor points ([`crate::Reference`]),
/// and [`crate::Model::nearest_partial`] compares them. Constant memory: a stream keeps one.
///
/// ```
/// use decomp_core::Trajectory;
/// use decomp_recognition::Progress;
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 0.0]])?;
/// let p = Progress::of(&t);
/// assert_eq!(p.samples(), 3);
/// assert_eq!(p.path_length(), 2.0);
/// assert!((p.pace() - 1.5).abs() < 1e-12); // steps of 1, a mean speed of 2 / 3
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Progress {
    /// Samples pushed.
    pushed: usize,
    /// The last sample pushed.
    last: Vec<f64>,
    /// Path length so far.
    length: f64,
    /// The averaged speed after the last sample pushed.
    speed: f64,
    /// Samples up to the last one that moved, and the averaged speed there.
    moving: usize,
    moving_speed: f64,
}

impl Progress {
    /// Nothing read yet.
    pub fn new() -> Progress {
        Progress::default()
    }

    /// The progress of a whole demonstration.
    pub fn of(t: &Trajectory) -> Progress {
        let mut p = Progress::new();
        for k in 0..t.len() {
            p.push(t.sample(k));
        }
        p
    }

    /// One more sample (its coordinates; a sample of another dimension than the last counts
    /// as a step of length 0).
    pub fn push(&mut self, coords: &[f64]) {
        self.pushed += 1;
        if self.pushed == 1 {
            self.moving = 1;
        } else if self.last.len() == coords.len() {
            let step = self
                .last
                .iter()
                .zip(coords)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt();
            if step.is_finite() {
                self.length += step;
                let tau = (PACE_SHARE * self.pushed as f64).max(1.0);
                self.speed += (step - self.speed) / tau;
                if step > 0.0 {
                    self.moving = self.pushed;
                    self.moving_speed = self.speed;
                }
            }
        }
        self.last.clear();
        self.last.extend_from_slice(coords);
    }

    /// n: the samples up to the last one that moved (1 for a demonstration that never moved,
    /// 0 before any sample).
    pub fn samples(&self) -> usize {
        self.moving
    }

    /// L: the length of the path drawn so far.
    pub fn path_length(&self) -> f64 {
        self.length
    }

    /// σ: the averaged speed at the last sample that moved over the mean speed so far (0 before
    /// the demonstration moved).
    pub fn pace(&self) -> f64 {
        if self.length > 0.0 {
            self.moving_speed * self.moving as f64 / self.length
        } else {
            0.0
        }
    }
}

/// For each of [`DESCRIPTOR_POINTS`] points uniform in arc length along the demonstration `t`:
/// how many of its samples lead up to it (from 1; fractions between samples), and the pace
/// ([`Progress::pace`]) there, interpolated between samples. What a [`crate::Reference`] keeps
/// (`elapsed` and `pace`), the k-th descriptor point taken to be reached when the demonstration
/// has covered the same share of its path. Measured on the samples rather than on the
/// reproduction, whose primitives may pair samples by arc length (a segment's last, still
/// samples all on its end) and then reach the end before the samples do.
pub(crate) fn course(t: &Trajectory) -> (Vec<f64>, Vec<f64>) {
    let mut p = Progress::new();
    let mut paces = Vec::with_capacity(t.len());
    for k in 0..t.len() {
        p.push(t.sample(k));
        // The pace if the demonstration ended here (its speed where it last moved).
        paces.push(p.pace());
    }
    let samples: Vec<f64> = (1..=t.len()).map(|k| k as f64).collect();
    let elapsed = crate::descriptor::resample_values_by_arc_length(
        &Curve::of_trajectory(t),
        &samples,
        DESCRIPTOR_POINTS,
    );
    let pace = elapsed
        .iter()
        .map(|&e| {
            let below = (e.floor() as usize).clamp(1, paces.len()) - 1;
            let above = (e.ceil() as usize).clamp(1, paces.len()) - 1;
            let share = e - e.floor();
            paces[below] + share * (paces[above] - paces[below])
        })
        .collect();
    (elapsed, pace)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A line of length 1 over `n` samples that start and stop at rest.
    fn eased(n: usize) -> Trajectory {
        let points: Vec<[f64; 2]> = (0..=n)
            .map(|k| {
                let u = k as f64 / n as f64;
                [(1.0 - (std::f64::consts::PI * u).cos()) / 2.0, 0.0]
            })
            .collect();
        Trajectory::from_xy(&points).unwrap()
    }

    #[test]
    fn the_pace_is_high_under_way_and_low_at_rest_at_any_rate() {
        for n in [60, 600] {
            let t = eased(n);
            let half = Progress::of(&t.part(0..n / 2 + 1).unwrap());
            let whole = Progress::of(&t);
            // Under way at half (the speed peaks there: pi/2 times the mean speed so far).
            assert!(half.pace() > 1.3, "{n}: {}", half.pace());
            assert!(whole.pace() < 0.3, "{n}: {}", whole.pace());
            assert!((whole.path_length() - 1.0).abs() < 1e-9);
        }
        // The same cue at ten times the rate, within a tenth.
        let a = Progress::of(&eased(60).part(0..31).unwrap()).pace();
        let b = Progress::of(&eased(600).part(0..301).unwrap()).pace();
        assert!((a - b).abs() < 0.1, "{a} {b}");
    }

    #[test]
    fn a_sample_pushed_is_a_sample_of_the_whole() {
        let t = eased(40);
        let mut p = Progress::new();
        assert_eq!((p.samples(), p.pace()), (0, 0.0));
        for k in 0..t.len() {
            p.push(t.sample(k));
        }
        assert_eq!(p, Progress::of(&t));
        // Still samples at the end count in neither the clock nor the pace.
        let mut still = p.clone();
        still.push(t.sample(t.len() - 1));
        assert_eq!((still.samples(), still.pace()), (p.samples(), p.pace()));
    }

    #[test]
    fn a_course_has_a_clock_and_a_pace_per_descriptor_point() {
        let (elapsed, pace) = course(&eased(200));
        assert_eq!(
            (elapsed.len(), pace.len()),
            (DESCRIPTOR_POINTS, DESCRIPTOR_POINTS)
        );
        assert!(elapsed.windows(2).all(|w| w[0] <= w[1]));
        // Half of the path is half of the samples (the easing is symmetric); fastest there.
        let mid = DESCRIPTOR_POINTS / 2;
        assert!(
            (elapsed[mid] / 201.0 - 0.5).abs() < 0.05,
            "{}",
            elapsed[mid]
        );
        assert!(pace[mid] > pace[DESCRIPTOR_POINTS - 1]);
    }
}
