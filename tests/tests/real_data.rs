//! Every real handwriting fixture decomposes into a well-formed result, with each paper set,
//! each stop test and each alignment.

use std::path::Path;

use decomp_core::{Alignment, Decomposer, StopRule, Trajectory};
use decomp_tests::assert_well_formed;

fn fixtures(dir: &str) -> Vec<(String, Trajectory)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(dir);
    let mut files: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "csv") && !p.ends_with("_index.csv"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let t = decomp_io::read_trajectory(&text).unwrap();
            (p.file_name().unwrap().to_string_lossy().into_owned(), t)
        })
        .collect()
}

#[test]
fn all_fixtures_decompose_well_formed() {
    let all: Vec<_> = fixtures("uci")
        .into_iter()
        .chain(fixtures("pbdlib"))
        .collect();
    assert_eq!(all.len(), 66);
    for name in ["minjerk-7", "minjerk-51"] {
        let set = primitives_minjerk::builtin(name).unwrap();
        for rule in StopRule::ALL {
            for align in [Alignment::Time, Alignment::ArcLength] {
                let d = Decomposer::new(&set)
                    .unwrap()
                    .stop_rule(rule)
                    .alignment(align);
                for (file, t) in &all {
                    let r = d.decompose(t).unwrap_or_else(|e| panic!("{file}: {e}"));
                    assert_well_formed(t, &r);
                    if matches!(rule, StopRule::Band | StopRule::Within(_)) {
                        // Under the band rule, an accepted segment keeps every sample within
                        // half a brush of the primitive's curve.
                        for s in r.segments.iter().filter(|s| s.accepted) {
                            assert!(!s.out_of_focus, "{file}: accepted segment out of focus");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn optimal_never_needs_more_segments_than_refined() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let refined = Decomposer::new(&set).unwrap();
    let optimal = Decomposer::new(&set)
        .unwrap()
        .strategy(decomp_core::Strategy::Optimal);
    // Every fourth fixture keeps the test quick; most are longer than the 121 samples at which
    // the optimal strategy starts to thin its candidates (below, it tries every sample).
    for (file, t) in fixtures("uci").iter().chain(&fixtures("pbdlib")).step_by(4) {
        let r = refined.decompose(t).unwrap();
        let o = optimal.decompose(t).unwrap();
        assert_well_formed(t, &o);
        if r.segments.iter().all(|s| s.accepted) {
            assert!(
                o.segments.len() <= r.segments.len(),
                "{file}: optimal {} > refined {}",
                o.segments.len(),
                r.segments.len()
            );
            assert!(o.segments.iter().all(|s| s.accepted), "{file}");
        }
    }
}
