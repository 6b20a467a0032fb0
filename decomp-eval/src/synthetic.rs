//! Synthetic trajectories drawn by known primitives: the paper's Section III-B test.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use decomp_core::{ChordFrame, PrimitiveSource, Trajectory, Vec3};

use crate::{Error, Result};

/// How synthetic trajectories are drawn. `Default` is the paper's Section III-B test: three
/// primitives per trajectory, chord lengths uniform in [0.5, 1.5], heading changes uniform in
/// [-2, 2] rad, 100 samples per unit of chord length, no noise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SyntheticSpec {
    /// Primitives per trajectory (K).
    pub parts: usize,
    /// Chord lengths are uniform in this range.
    pub chord: (f64, f64),
    /// Heading changes between consecutive chords are uniform in [-turn, turn] radians.
    pub turn: f64,
    /// Samples per unit of chord length.
    pub samples_per_unit: f64,
    /// Uniform noise of +-noise x (the bounding box's longest side) per coordinate; 0.01 is the
    /// paper's +-1 %.
    pub noise: f64,
    /// Dimension D of the trajectories (2 <= D <= 64). In 2D the paper's test; in D >= 3 each
    /// primitive is laid in a plane through its chord: the chord turns by an angle uniform in
    /// [-turn, turn] towards a uniformly random perpendicular direction, and the plane's second
    /// direction is uniformly random among those perpendicular to the chord.
    pub dim: usize,
}

impl Default for SyntheticSpec {
    fn default() -> Self {
        SyntheticSpec {
            parts: 3,
            chord: (0.5, 1.5),
            turn: 2.0,
            samples_per_unit: 100.0,
            noise: 0.0,
            dim: 2,
        }
    }
}

/// One synthetic trajectory and the truth it was drawn from.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntheticCase {
    /// The trajectory (noisy when the spec asks for noise).
    pub trajectory: Trajectory,
    /// The trajectory before noise.
    pub clean: Trajectory,
    /// True decomposition points, 0 and n - 1 included.
    pub breakpoints: Vec<usize>,
    /// Index of each part's primitive in the set.
    pub primitives: Vec<usize>,
}

/// Draws case `index` of the series `seed`: every case has its own ChaCha8 stream, so a case
/// does not depend on how many others are drawn, and a seed gives the same data on every machine.
///
/// ```
/// use decomp_eval::{SyntheticSpec, synthetic_case};
/// let set = primitives_minjerk::builtin("minjerk-51")?;
/// let a = synthetic_case(&set, &SyntheticSpec::default(), 7, 3)?;
/// assert_eq!(a, synthetic_case(&set, &SyntheticSpec::default(), 7, 3)?);
/// assert_eq!(a.breakpoints.len(), 4);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn synthetic_case<S: PrimitiveSource + ?Sized>(
    set: &S,
    spec: &SyntheticSpec,
    seed: u64,
    index: u64,
) -> Result<SyntheticCase> {
    spec.check()?;
    if set.dim() != 2 || set.is_empty() {
        return Err(Error::Spec(format!(
            "set `{}` must be a non-empty 2D set",
            set.name()
        )));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index);
    if spec.dim != 2 {
        return synthetic_case_nd(set, spec, &mut rng);
    }
    let mut heading = rng.random_range(0.0..std::f64::consts::TAU);
    let mut pts = vec![Vec3::zeros()];
    let mut breakpoints = vec![0];
    let mut primitives = Vec::with_capacity(spec.parts);
    let (lo, hi) = spec.chord;
    for part in 0..spec.parts.max(1) {
        if part > 0 {
            heading += rng.random_range(-spec.turn..=spec.turn);
        }
        let len = if hi > lo {
            rng.random_range(lo..hi)
        } else {
            lo
        };
        let i = rng.random_range(0..set.len());
        let a = *pts.last().unwrap_or(&Vec3::zeros());
        let b = a + Vec3::new(heading.cos(), heading.sin(), 0.0) * len;
        let steps = ((spec.samples_per_unit * len).round() as usize).max(2);
        if let Some(frame) = ChordFrame::between(2, a, b) {
            let curve = set.sample(i, steps + 1);
            pts.extend(curve[1..steps].iter().map(|c| frame.to_world(*c)));
        }
        pts.push(b);
        breakpoints.push(pts.len() - 1);
        primitives.push(i);
    }
    let clean =
        Trajectory::new(2, pts.clone()).unwrap_or_else(|_| unreachable!("finite, >= 2 samples"));
    let trajectory = if spec.noise > 0.0 {
        jitter(
            &mut pts,
            2,
            spec.noise * clean.bounding_box().longest_side(2),
            &mut rng,
        );
        Trajectory::new(2, pts)?
    } else {
        clean.clone()
    };
    Ok(SyntheticCase {
        trajectory,
        clean,
        breakpoints,
        primitives,
    })
}

/// A standard normal number (Box-Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random_range(0.0..std::f64::consts::TAU);
    (-2.0 * u.ln()).sqrt() * v.cos()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A unit vector of R^D uniformly distributed on the sphere, orthogonal to every one of
/// `against` (unit, orthogonal to each other).
fn random_direction(d: usize, against: &[&[f64]], rng: &mut ChaCha8Rng) -> Vec<f64> {
    loop {
        let mut v: Vec<f64> = (0..d).map(|_| normal(rng)).collect();
        for a in against {
            let f = dot(&v, a);
            v.iter_mut().zip(a.iter()).for_each(|(v, a)| *v -= f * a);
        }
        let n = dot(&v, &v).sqrt();
        if n > 1e-6 {
            return v.iter().map(|v| v / n).collect();
        }
    }
}

/// [`synthetic_case`] in D >= 3 dimensions ([`SyntheticSpec::dim`]).
fn synthetic_case_nd<S: PrimitiveSource + ?Sized>(
    set: &S,
    spec: &SyntheticSpec,
    rng: &mut ChaCha8Rng,
) -> Result<SyntheticCase> {
    let d = spec.dim;
    let mut direction = random_direction(d, &[], rng);
    let mut coords = vec![0.0; d];
    let mut breakpoints = vec![0];
    let mut primitives = Vec::with_capacity(spec.parts);
    let (lo, hi) = spec.chord;
    for part in 0..spec.parts.max(1) {
        if part > 0 {
            let towards = random_direction(d, &[&direction], rng);
            let (s, c) = rng.random_range(-spec.turn..=spec.turn).sin_cos();
            direction = direction
                .iter()
                .zip(&towards)
                .map(|(e, p)| c * e + s * p)
                .collect();
        }
        let len = if hi > lo {
            rng.random_range(lo..hi)
        } else {
            lo
        };
        let i = rng.random_range(0..set.len());
        let lateral = random_direction(d, &[&direction], rng);
        let a = coords[coords.len() - d..].to_vec();
        let steps = ((spec.samples_per_unit * len).round() as usize).max(2);
        let curve = set.sample(i, steps + 1);
        for c in &curve[1..steps] {
            coords.extend((0..d).map(|k| a[k] + len * (c.x * direction[k] + c.y * lateral[k])));
        }
        coords.extend((0..d).map(|k| a[k] + len * direction[k]));
        breakpoints.push(coords.len() / d - 1);
        primitives.push(i);
    }
    let clean = Trajectory::from_flat(d, coords)?;
    let trajectory = with_noise_nd(&clean, spec.noise, rng)?;
    Ok(SyntheticCase {
        trajectory,
        clean,
        breakpoints,
        primitives,
    })
}

/// `trajectory` (any dimension) with uniform noise of +-`noise` x its longest side on every
/// coordinate, times kept.
fn with_noise_nd(trajectory: &Trajectory, noise: f64, rng: &mut ChaCha8Rng) -> Result<Trajectory> {
    if noise == 0.0 {
        return Ok(trajectory.clone());
    }
    let d = trajectory.dim();
    let n = trajectory.len();
    let longest = trajectory.sides().into_iter().fold(0.0, f64::max);
    let amplitude = noise * longest;
    let mut coords = Vec::with_capacity(n * d);
    for k in 0..n {
        for &v in trajectory.sample(k) {
            coords.push(v + rng.random_range(-amplitude..=amplitude));
        }
    }
    let t = Trajectory::from_flat(d, coords)?;
    Ok(match trajectory.times() {
        Some(times) => t.with_times(times.to_vec())?,
        None => t,
    })
}

/// Adds uniform noise of +-`amplitude` to each of the first `dim` coordinates of every point.
fn jitter(points: &mut [Vec3], dim: usize, amplitude: f64, rng: &mut ChaCha8Rng) {
    if amplitude > 0.0 {
        for p in points {
            for c in 0..dim {
                p[c] += rng.random_range(-amplitude..=amplitude);
            }
        }
    }
}

/// `trajectory` with the synthetic series' noise model added: uniform noise of
/// +-`noise` x (the bounding box's longest side) on every coordinate of every sample (0.01 is
/// the paper's +-1 %), drawn from ChaCha8 stream `index` of `seed`, so that each item of a
/// dataset gets its own reproducible noise. Times are kept.
///
/// ```
/// use decomp_core::Trajectory;
/// use decomp_eval::with_noise;
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.5], [2.0, 0.0]])?;
/// let noisy = with_noise(&t, 0.01, 7, 0)?;
/// let moved = t.points().iter().zip(noisy.points()).map(|(a, b)| (a - b).amax());
/// assert!(moved.fold(0.0, f64::max) <= 0.02);
/// assert_eq!(noisy, with_noise(&t, 0.01, 7, 0)?);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn with_noise(
    trajectory: &Trajectory,
    noise: f64,
    seed: u64,
    index: u64,
) -> Result<Trajectory> {
    if !(noise.is_finite() && noise >= 0.0) {
        return Err(Error::Spec(format!(
            "noise must be finite and >= 0, got {noise}"
        )));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index);
    if trajectory.is_wide() {
        return with_noise_nd(trajectory, noise, &mut rng);
    }
    let dim = trajectory.dim();
    let mut pts = trajectory.points().to_vec();
    jitter(
        &mut pts,
        dim,
        noise * trajectory.bounding_box().longest_side(dim),
        &mut rng,
    );
    let t = Trajectory::new(dim, pts)?;
    Ok(match trajectory.times() {
        Some(times) => t.with_times(times.to_vec())?,
        None => t,
    })
}

impl SyntheticSpec {
    /// Checks that the settings can be drawn from.
    pub fn check(&self) -> Result<()> {
        let bad = |m: String| Err(Error::Spec(m));
        let (lo, hi) = self.chord;
        if self.parts == 0 {
            return bad("parts must be at least 1".into());
        }
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi >= lo) {
            return bad(format!(
                "chord range must satisfy 0 < lo <= hi, got ({lo}, {hi})"
            ));
        }
        if !(self.turn.is_finite() && self.turn >= 0.0) {
            return bad(format!("turn must be finite and >= 0, got {}", self.turn));
        }
        if !(self.samples_per_unit.is_finite() && self.samples_per_unit > 0.0) {
            return bad(format!(
                "samples per unit must be > 0, got {}",
                self.samples_per_unit
            ));
        }
        if !(self.noise.is_finite() && self.noise >= 0.0) {
            return bad(format!("noise must be finite and >= 0, got {}", self.noise));
        }
        if !(2..=decomp_core::MAX_DIM).contains(&self.dim) {
            return bad(format!(
                "dimension must lie in 2..={}, got {}",
                decomp_core::MAX_DIM,
                self.dim
            ));
        }
        Ok(())
    }
}
