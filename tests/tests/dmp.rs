//! DMP sets next to the minimum-jerk sets they imitate: the same readings of the paper's test.

use decomp_core::{Decomposer, PrimitiveSource};
use decomp_eval::{SyntheticSpec, exact_recovery, synthetic_case};
use decomp_tests::assert_well_formed;
use primitives_dmp::{DmpConfig, DmpSet, Learner, Method};

#[test]
fn a_dmp_imitation_of_minjerk_51_reads_the_synthetic_test_as_the_original_does() {
    let s51 = primitives_minjerk::builtin("minjerk-51").unwrap();
    let learner = Learner::new(DmpConfig::with_basis(30), Method::Positions).unwrap();
    let dmps = DmpSet::imitate(&s51, &learner).unwrap();
    assert_eq!(
        (dmps.name(), dmps.len(), dmps.precision()),
        ("dmp-minjerk-51", 51, 0.025)
    );
    let original = Decomposer::new(&s51).unwrap();
    let imitation = Decomposer::new(&dmps).unwrap();
    let (mut exact_original, mut exact_imitation, mut same) = (0, 0, 0);
    let cases = 20;
    for i in 0..cases {
        let case = synthetic_case(&s51, &SyntheticSpec::default(), 1, i).unwrap();
        let a = original.decompose(&case.trajectory).unwrap();
        let b = imitation.decompose(&case.trajectory).unwrap();
        assert_well_formed(&case.trajectory, &b);
        exact_original += usize::from(exact_recovery(&a, &case.breakpoints));
        exact_imitation += usize::from(exact_recovery(&b, &case.breakpoints));
        let names = |r: &decomp_core::Decomposition| {
            r.segments
                .iter()
                .map(|s| s.name().to_string())
                .collect::<Vec<_>>()
        };
        // The same primitives, meeting within 1 % of the samples of each other.
        let (pa, pb) = (a.decomposition_points(), b.decomposition_points());
        let tol = 0.01 * case.trajectory.len() as f64;
        let close = pa.len() == pb.len()
            && pa
                .iter()
                .zip(&pb)
                .all(|(x, y)| (*x as f64 - *y as f64).abs() <= tol);
        same += usize::from(close && names(&a) == names(&b));
    }
    assert!(
        exact_imitation + 1 >= exact_original,
        "{exact_imitation} vs {exact_original}"
    );
    assert!(
        exact_imitation >= cases as usize * 9 / 10,
        "{exact_imitation} of {cases}"
    );
    assert!(
        same >= cases as usize * 9 / 10,
        "{same} of {cases} read as the same primitives at the same places"
    );
}
