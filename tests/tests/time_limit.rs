//! The time limit: a run that runs out returns the decomposition it has, well formed, marked
//! `timeout`; a limit that is not reached changes nothing.

use decomp_core::{Decomposer, Options, Strategy, Termination};
use decomp_eval::{SyntheticSpec, synthetic_case};
use decomp_tests::assert_well_formed;

fn options(strategy: Strategy, limit: Option<f64>) -> Options {
    let mut o = Options::default();
    o.strategy = strategy;
    o.time_limit = limit;
    o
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
fn a_time_limit_must_be_a_positive_number_of_seconds() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let t = synthetic_case(&set, &SyntheticSpec::default(), 1, 0)
        .unwrap()
        .trajectory;
    let d = Decomposer::new(&set).unwrap();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = d
            .decompose_with(&t, &options(Strategy::Refined, Some(bad)))
            .unwrap_err();
        assert!(e.to_string().contains("time_limit"), "{e}");
    }
}
