//! The time limit: a run that runs out returns the decomposition it has, well formed, marked
//! `timeout`; a limit that is not reached changes nothing.

use std::time::Duration;

use decomp_core::{Decomposer, Options, Strategy, Termination};
use decomp_eval::{SyntheticSpec, synthetic_case};
use decomp_tests::assert_well_formed;

fn options(strategy: Strategy, limit: Option<f64>) -> Options {
    let o = Options::default().strategy(strategy);
    match limit {
        Some(t) => o.time_limit(Duration::from_secs_f64(t)),
        None => o,
    }
}

#[test]
fn a_run_out_of_time_returns_what_it_has() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let spec = SyntheticSpec {
        parts: 12,
        ..SyntheticSpec::default()
    };
    let t = synthetic_case(&set, &spec, 4, 0).unwrap().trajectory;
    let d = Decomposer::new(&set).unwrap();
    for strategy in [Strategy::Paper, Strategy::Refined, Strategy::Optimal] {
        // A limit that has passed before the first unit of work.
        let r = d
            .decompose_with(&t, &options(strategy, Some(1e-9)))
            .unwrap();
        assert_eq!(r.termination, Termination::Timeout, "{strategy:?}");
        assert_well_formed(&t, &r);
        // A limit far away: the same result as none.
        let free = d.decompose_with(&t, &options(strategy, None)).unwrap();
        let far = d.decompose_with(&t, &options(strategy, Some(1e6))).unwrap();
        assert_eq!(free, far, "{strategy:?}");
        assert_ne!(far.termination, Termination::Timeout);
    }
}

#[test]
fn a_time_limit_must_be_longer_than_zero() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let t = synthetic_case(&set, &SyntheticSpec::default(), 1, 0)
        .unwrap()
        .trajectory;
    let d = Decomposer::new(&set).unwrap();
    let e = d
        .decompose_with(&t, &options(Strategy::Refined, Some(0.0)))
        .unwrap_err();
    assert!(e.to_string().contains("time_limit"), "{e}");
    // In JSON (a classifier's model) the limit is seconds, checked as it is read.
    for bad in ["0.0", "-1.0", "1e999"] {
        let text = format!("{{\"time_limit\": {bad}}}");
        assert!(serde_json::from_str::<Options>(&text).is_err(), "{bad}");
    }
    let o: Options = serde_json::from_str("{\"time_limit\": 2.5}").unwrap();
    assert_eq!(o.time_limit, Some(Duration::from_millis(2500)));
    assert!(
        serde_json::to_string(&o)
            .unwrap()
            .contains("\"time_limit\":2.5")
    );
}
