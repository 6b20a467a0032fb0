//! Learning a repertoire from a corpus: a known set is recovered, the result depends only on the
//! seed, and bad requests are refused.

use decomp_core::{Pairing, PrimitiveSource, Trajectory, Vec3};
use decomp_eval::{SyntheticSpec, synthetic_case};
use primitives_learned::{
    RepertoireOptions, SampledSet, learn_repertoire, path_distance, shape_distance,
};

/// Six primitives far apart: the straight line, two arcs, a flat arc (or, `with_s`, an S - two
/// bumps, which the paper's 51-set reads as two segments), a bump late in time and one early.
fn known(with_s: bool) -> SampledSet {
    let curve = |i: usize, s: f64| -> Vec3 {
        let pi = std::f64::consts::PI;
        let y = match i {
            0 => 0.0,
            1 => 0.35 * (pi * s).sin(),
            2 => -0.35 * (pi * s).sin(),
            3 if with_s => 0.3 * (2.0 * pi * s).sin(),
            3 => 0.15 * (pi * s).sin(),
            4 => 0.5 * s * s * (1.0 - s) * 3.0,
            _ => -0.25 * (pi * s * s).sin(),
        };
        Vec3::new(s, y, 0.0)
    };
    let primitives = (0..6)
        .map(|i| {
            let pts = (0..=64).map(|k| curve(i, k as f64 / 64.0)).collect();
            (format!("k{i}"), pts)
        })
        .collect();
    SampledSet::new("known", 0.025, 2, primitives, true).unwrap()
}

fn corpus(set: &SampledSet, n: u64) -> Vec<Trajectory> {
    let spec = SyntheticSpec::default();
    (0..n)
        .map(|i| synthetic_case(set, &spec, 7, i).unwrap().trajectory)
        .collect()
}

fn options(size: usize) -> RepertoireOptions {
    RepertoireOptions {
        name: "learned".into(),
        size,
        precision: 0.025,
        ..RepertoireOptions::default()
    }
}

/// The nearest learned primitive to each of `truth`'s (shapes resampled by `pairings`), as a
/// mean squared distance between the chord-frame curves in chord lengths (1e-3 is an RMS gap of
/// 3 % of the chord): at equal times when the kept set's shapes were resampled by time, at equal
/// arc lengths ([`path_distance`]) when by arc length, since such a set keeps the paths and
/// not the speed along them.
fn recovery(truth: &SampledSet, pairings: &[Pairing]) -> (Pairing, Vec<f64>) {
    let data = corpus(truth, 40);
    let o = RepertoireOptions {
        pairings: pairings.to_vec(),
        ..options(6)
    };
    let learned = learn_repertoire(&data, &o, &|_| {}).unwrap();
    let set = &learned.set;
    assert_eq!(set.len(), 6);
    assert!(pairings.contains(&learned.pairing));
    let distance = match learned.pairing {
        Pairing::Time => shape_distance,
        _ => path_distance,
    };
    let nearest: Vec<f64> = (0..truth.len())
        .map(|i| {
            (0..set.len())
                .map(|j| distance(truth, i, set, j))
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    eprintln!(
        "{pairings:?}: kept {} shapes, nearest learned primitive {}",
        learned.pairing,
        scientific(&nearest)
    );
    (learned.pairing, nearest)
}

fn scientific(v: &[f64]) -> String {
    let each: Vec<String> = v.iter().map(|d| format!("{d:.1e}")).collect();
    each.join(", ")
}

#[test]
fn learning_recovers_a_known_set() {
    let (_, nearest) = recovery(&known(false), &primitives_learned::SHAPE_PAIRINGS);
    assert!(nearest.iter().all(|&d| d < 1e-3), "{nearest:?}");
}

/// Shapes resampled by time alone recover the primitives' timing too; by arc length alone,
/// their paths.
#[test]
fn either_pairing_alone_recovers_a_known_set() {
    for pairing in primitives_learned::SHAPE_PAIRINGS {
        let (kept, nearest) = recovery(&known(false), &[pairing]);
        assert_eq!(kept, pairing);
        assert!(nearest.iter().all(|&d| d < 1e-3), "{pairing}: {nearest:?}");
    }
}

/// An S is recovered too - found by joining the two arcs the first reading splits it into -
/// and the other five with it (measured: the S within 1e-8, the rest within 3e-5).
#[test]
fn learning_recovers_an_s_by_joining_its_halves() {
    let (_, nearest) = recovery(&known(true), &primitives_learned::SHAPE_PAIRINGS);
    assert!(nearest[3] < 1e-4, "the S: {nearest:?}");
    assert!(nearest.iter().all(|&d| d < 1e-3), "{nearest:?}");
}

/// Four shapes, three of them with their mirror images (straight; arc, late bump and flat arc,
/// each both ways): six primitives that fold into four.
fn mirrored_pairs() -> SampledSet {
    use std::f64::consts::PI;
    let shapes: [fn(f64) -> f64; 4] = [
        |_| 0.0,
        |s| 0.35 * (PI * s).sin(),
        |s| 1.5 * s * s * (1.0 - s),
        |s| 0.12 * (PI * s).sin(),
    ];
    let mut primitives = vec![];
    for (i, y) in shapes.iter().enumerate() {
        for side in if i == 0 { vec![1.0] } else { vec![1.0, -1.0] } {
            let pts = (0..=64)
                .map(|k| {
                    let s = k as f64 / 64.0;
                    Vec3::new(s, side * y(s), 0.0)
                })
                .collect();
            primitives.push((format!("k{}", primitives.len()), pts));
        }
    }
    SampledSet::new("pairs", 0.025, 2, primitives, true).unwrap()
}

/// With mirror images folded, a shape and its reflection are one primitive: four learned
/// primitives, read with their mirror images, recover all seven.
#[test]
fn learning_with_mirror_images_folds_reflections_together() {
    let truth = mirrored_pairs();
    let data = corpus(&truth, 40);
    let o = RepertoireOptions {
        mirror: true,
        ..options(4)
    };
    let learned = learn_repertoire(&data, &o, &|_| {}).unwrap();
    let set = &learned.set;
    assert_eq!(set.len(), 4);
    assert!(set.allows_mirror());
    assert_eq!(learned.spec.mirror, Some(true));
    let n = 257;
    let nearest: Vec<f64> = (0..truth.len())
        .map(|i| {
            let p = truth.sample(i, n);
            (0..set.len())
                .flat_map(|j| {
                    let q = set.sample(j, n);
                    [1.0, -1.0].map(|side| {
                        p.iter()
                            .zip(&q)
                            .map(|(a, b)| (a - Vec3::new(b.x, side * b.y, b.z)).norm_squared())
                            .sum::<f64>()
                            / n as f64
                    })
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    eprintln!(
        "mirror images: kept {} shapes, nearest learned primitive {}",
        learned.pairing,
        scientific(&nearest)
    );
    assert!(nearest.iter().all(|&d| d < 1e-3), "{nearest:?}");
}

#[test]
fn learning_depends_only_on_the_seed() {
    let truth = known(false);
    let data = corpus(&truth, 12);
    let run = |threads: usize, seed: u64| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                let o = RepertoireOptions { seed, ..options(5) };
                learn_repertoire(&data, &o, &|_| {}).unwrap().spec.to_ron()
            })
    };
    let one = run(1, 3);
    assert_eq!(one, run(2, 3));
    assert_eq!(one, run(1, 3));
}

#[test]
fn bad_requests_are_refused() {
    let truth = known(false);
    let data = corpus(&truth, 2);
    let err = |o: RepertoireOptions, d: &[Trajectory]| {
        learn_repertoire(d, &o, &|_| {})
            .expect_err("refused")
            .to_string()
    };
    assert!(err(options(6), &[]).contains("corpus is empty"));
    assert!(err(options(0), &data).contains("--size 0"));
    assert!(err(options(1), &data).contains("--size 1"));
    assert!(err(options(500), &data).contains("fewer than the 499 primitives"));
    let bad = RepertoireOptions {
        precision: -1.0,
        ..options(4)
    };
    assert!(err(bad, &data).contains("precision"));
    // `best` is no pairing (the type has no such value); an empty list is refused.
    let bad = RepertoireOptions {
        pairings: vec![],
        ..options(4)
    };
    assert!(err(bad, &data).contains("no pairing was given"));
    let flat = |t: &Trajectory| {
        let pts: Vec<Vec3> = t.points().to_vec();
        Trajectory::new(3, pts).unwrap()
    };
    let solid: Vec<Trajectory> = data.iter().map(flat).collect();
    let mirrored = RepertoireOptions {
        mirror: true,
        ..options(4)
    };
    assert!(err(mirrored, &solid).contains("mirror images apply to 2D sets"));
}

/// A joint-space corpus (the known set's primitives placed in R^7, three to an item) learns 3D
/// primitives, the shapes of its segments' folds, which read the corpus about as the truth does:
/// some three segments an item.
#[test]
fn a_joint_space_corpus_learns_the_shapes_of_its_folds() {
    let truth = known(false);
    let spec = SyntheticSpec {
        dim: 7,
        ..SyntheticSpec::default()
    };
    let data: Vec<Trajectory> = (0..20)
        .map(|i| synthetic_case(&truth, &spec, 7, i).unwrap().trajectory)
        .collect();
    assert_eq!(data[0].dim(), 7);
    let learned = learn_repertoire(&data, &options(6), &|_| {}).unwrap();
    assert_eq!((learned.set.len(), learned.set.dim()), (6, 3));
    let decomposer = decomp_core::Decomposer::new(&learned.set).unwrap();
    let segments: usize = data
        .iter()
        .map(|t| decomposer.decompose(t).unwrap().fitted_segments())
        .sum();
    let per_item = segments as f64 / data.len() as f64;
    eprintln!("{per_item} segments an item");
    assert!((3.0..=3.5).contains(&per_item), "{per_item}");
}
