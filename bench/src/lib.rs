//! # decomp-bench
//!
//! Fixed inputs, every primitive set and the peers for decomp's benchmarks: the criterion
//! benchmark (`cargo bench -p decomp-bench`) and the report (`cargo run --release -p
//! decomp-bench --bin report`, which writes `docs/benchmarks.md`).
//!
//! Inputs: the paper's synthetic test (three minjerk-51 primitives), a real letter (a UCI "a"),
//! the same letter resampled to 1000 samples (the size of the speed targets), a long
//! trajectory (ten primitives resampled to 10 000 samples) and a word of five letters
//! written as strokes. Sets: minjerk-7, minjerk-51, a DMP set, a sampled set and the example
//! plugin when it is built. Peers, on the same polylines at half the brush: geo's
//! Ramer-Douglas-Peucker and kurbo's `simplify_bezpath` (subdivide and optimize levels).

use std::path::{Path, PathBuf};

use decomp_core::{CubicSpline, Trajectory, Vec3};
use decomp_eval::{SyntheticSpec, synthetic_case};
use geo::Simplify;
use kurbo::simplify::{SimplifyOptLevel, SimplifyOptions, simplify_bezpath};
use kurbo::{BezPath, PathEl, Point};

/// A boxed error for the benchmarks' setup.
pub type BoxError = Box<dyn std::error::Error + Send + Sync>;

/// A fixed input: a name and its strokes.
pub struct Input {
    /// Short name, as in the report.
    pub name: &'static str,
    /// The strokes (one for all but the word).
    pub strokes: Vec<Trajectory>,
}

impl Input {
    /// Samples over all strokes.
    pub fn samples(&self) -> usize {
        self.strokes.iter().map(Trajectory::len).sum()
    }

    /// The strokes as one demonstration (as the command line reads a file).
    pub fn demonstration(&self) -> decomp_io::Demonstration {
        decomp_io::Demonstration::of_strokes(self.name, self.strokes.clone())
    }
}

/// The repository's root (this crate lives in `bench/`).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn letter(name: &str) -> Result<Trajectory, BoxError> {
    let path = root().join("tests/fixtures/uci").join(name);
    Ok(decomp_io::read_trajectory(&std::fs::read_to_string(path)?)?)
}

/// `traj` resampled to `n` samples at uniform time by its not-a-knot cubic spline.
fn resampled(traj: &Trajectory, n: usize) -> Result<Trajectory, BoxError> {
    let t: Vec<f64> = (0..traj.len()).map(|k| traj.time(k)).collect();
    let spline = CubicSpline::new(&t, traj.points())?;
    let (a, b) = spline.domain();
    let ts: Vec<f64> = (0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
        .collect();
    let mut points = vec![Vec3::zeros(); n];
    spline.eval_into(&ts, &mut points);
    Ok(Trajectory::new(traj.dim(), points)?)
}

/// The five fixed inputs.
pub fn inputs() -> Result<Vec<Input>, BoxError> {
    let s51 = primitives_learned::Registry::new().resolve("minjerk-51")?;
    let synthetic = synthetic_case(&s51, &SyntheticSpec::default(), 1, 0)?.trajectory;
    let ten = SyntheticSpec {
        parts: 10,
        ..SyntheticSpec::default()
    };
    let long = resampled(&synthetic_case(&s51, &ten, 1, 0)?.trajectory, 10_000)?;
    // A word: five letters side by side, each its own stroke.
    let mut word = Vec::new();
    for (k, name) in ["c_01.csv", "a_01.csv", "b_01.csv", "d_01.csv", "e_01.csv"]
        .iter()
        .enumerate()
    {
        let t = letter(name)?;
        let b = t.bounding_box();
        let shift = Vec3::new(k as f64 * 1.2 * (b.max.x - b.min.x) - b.min.x, 0.0, 0.0);
        let points = t.points().iter().map(|p| p + shift).collect();
        word.push(Trajectory::new(2, points)?);
    }
    Ok(vec![
        Input {
            name: "synthetic-3",
            strokes: vec![synthetic],
        },
        Input {
            name: "letter-a",
            strokes: vec![letter("a_01.csv")?],
        },
        Input {
            name: "letter-1000",
            strokes: vec![resampled(&letter("a_01.csv")?, 1000)?],
        },
        Input {
            name: "long-10k",
            strokes: vec![long],
        },
        Input {
            name: "word-5",
            strokes: word,
        },
    ])
}

/// The repository's 40 UCI characters (`tests/fixtures/uci`, two of each of 20 letters), one
/// input each, in file order.
pub fn uci_letters() -> Result<Vec<(String, Trajectory)>, BoxError> {
    let data = decomp_eval::Dataset::load(&root().join("tests/fixtures/uci"))?;
    Ok(data
        .items
        .into_iter()
        .map(|i| (i.name, i.trajectory))
        .collect())
}

/// A set of the benchmarks: its label and the set.
pub struct BenchSet {
    /// Label in the report.
    pub label: String,
    /// The built-in name or RON file it was resolved from.
    pub source: String,
    /// The set.
    pub set: primitives_learned::BoxedSet,
}

/// Every set that exists: minjerk-7, minjerk-51, a DMP set (`sets/dmp-minjerk-7.ron`), a sampled
/// set (`sets/arcs.ron`) and the example plugin (`sets/plugin-arcs.ron`) when its library is
/// built (`cargo build --release -p plugin-arcs`); the second list names the sets left out and
/// why.
pub fn sets() -> Result<(Vec<BenchSet>, Vec<String>), BoxError> {
    let registry = primitives_learned::Registry::new().allow_plugins(true);
    let mut out = Vec::new();
    let mut missing = Vec::new();
    for (label, name) in [
        ("minjerk-7", "minjerk-7".to_string()),
        ("minjerk-51", "minjerk-51".to_string()),
        (
            "dmp-minjerk-7",
            root().join("sets/dmp-minjerk-7.ron").display().to_string(),
        ),
        (
            "sampled-arcs",
            root().join("sets/arcs.ron").display().to_string(),
        ),
        (
            "plugin-arcs",
            root().join("sets/plugin-arcs.ron").display().to_string(),
        ),
    ] {
        match registry.resolve(&name) {
            Ok(set) => out.push(BenchSet {
                label: label.into(),
                source: name,
                set,
            }),
            Err(e) if label == "plugin-arcs" => missing.push(format!("{label}: {e}")),
            Err(e) => return Err(e.into()),
        }
    }
    Ok((out, missing))
}

/// The xy polyline of a stroke.
fn xy(traj: &Trajectory) -> Vec<(f64, f64)> {
    traj.points().iter().map(|p| (p.x, p.y)).collect()
}

/// Ramer-Douglas-Peucker (geo) at tolerance `eps`: line segments over all strokes.
pub fn rdp(strokes: &[Trajectory], eps: f64) -> usize {
    strokes
        .iter()
        .map(|t| {
            let kept = geo::LineString::from(xy(t)).simplify(eps).0.len();
            kept.saturating_sub(1)
        })
        .sum()
}

/// kurbo's `simplify_bezpath` at accuracy `eps` (`optimize`: the optimize level, else
/// subdivide): the cubic segments and the straight ones of its output, over all strokes. The
/// polyline goes in as the Catmull-Rom spline through its samples (tangent (p_{k+1} - p_{k-1}) /
/// 2, so the path is smooth at the samples): kurbo passes line segments through unchanged and
/// keeps every corner, so a polyline itself would not be simplified.
pub fn kurbo_segments(strokes: &[Trajectory], eps: f64, optimize: bool) -> (usize, usize) {
    let level = if optimize {
        SimplifyOptLevel::Optimize
    } else {
        SimplifyOptLevel::Subdivide
    };
    let options = SimplifyOptions::default().opt_level(level);
    let (mut cubics, mut lines) = (0, 0);
    for t in strokes {
        let pts = xy(t);
        let mut path = BezPath::new();
        path.move_to(Point::new(pts[0].0, pts[0].1));
        let p: Vec<Point> = pts.iter().map(|&(x, y)| Point::new(x, y)).collect();
        let n = p.len();
        for k in 0..n - 1 {
            let (before, after) = (p[k.saturating_sub(1)], p[(k + 2).min(n - 1)]);
            let c1 = p[k] + (p[k + 1] - before) / 6.0;
            let c2 = p[k + 1] - (after - p[k]) / 6.0;
            path.curve_to(c1, c2, p[k + 1]);
        }
        for e in simplify_bezpath(path.elements().iter().copied(), eps, &options).elements() {
            match e {
                PathEl::CurveTo(..) | PathEl::QuadTo(..) => cubics += 1,
                PathEl::LineTo(..) => lines += 1,
                _ => {}
            }
        }
    }
    (cubics, lines)
}

/// The brush the 51-set gives an input (its drawing's automatic brush): the scale the peers'
/// tolerance is set from.
pub fn brush(input: &Input) -> Result<f64, BoxError> {
    let set = primitives_learned::Registry::new().resolve("minjerk-51")?;
    let d = decomp_core::Decomposer::new(&set)?;
    let r = d.decompose_drawing(&input.strokes, &decomp_core::Options::default())?;
    Ok(r.first().map_or(0.0, |r| r.brush))
}
