//! Every kind of invalid input gives its own typed error, never a panic.

use decomp_core::{Brush, Error, Options, Trajectory, Vec3, decompose};

#[test]
fn each_invalid_trajectory_gives_its_error() {
    assert_eq!(Trajectory::from_xy(&[]), Err(Error::TooFewSamples(0)));
    assert_eq!(
        Trajectory::from_xy(&[[1.0, 2.0]]),
        Err(Error::TooFewSamples(1))
    );
    assert!(matches!(
        Trajectory::from_xyz(&[[0.0, 0.0, 0.0], [1.0, f64::INFINITY, 0.0]]),
        Err(Error::NonFinite {
            index: 1,
            what: "y"
        })
    ));
    assert_eq!(
        Trajectory::new(4, vec![Vec3::zeros(); 3]),
        Err(Error::Dimension(4))
    );
    let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]]).unwrap();
    assert!(matches!(
        t.clone().with_times(vec![0.0, 2.0, 1.0]),
        Err(Error::TimeNotIncreasing { index: 2, .. })
    ));
    assert!(matches!(
        t.clone().with_times(vec![0.0, f64::NAN, 1.0]),
        Err(Error::NonFinite {
            index: 1,
            what: "t"
        })
    ));
}

#[test]
fn each_invalid_csv_names_line_and_problem() {
    let cases = [
        ("", "empty"),
        ("x,y\n", "at least 2 samples"),
        ("x,y\n1,2\n", "at least 2 samples"),
        ("x,y\n1,2\n3\n", "line 3"),
        ("x,y\n1,2\n3,four\n", "line 3, column 2 (y)"),
        ("x,y\n1,2\n3,NaN\n", "not a finite number"),
        ("u,v\n1,2\n3,4\n", "no `x` column"),
        ("x,y,t\n1,2,0\n3,4,0\n", "every time stamp is 0"),
        (
            "x,y,t\n1,2,0\n3,4,1\n5,6,0.5\n",
            "line 4, column 3 (t): time 0.5 goes backwards",
        ),
        ("1,2,3,4\n5,6,7\n", "line 2: 3 fields, expected 4"),
    ];
    for (text, expected) in cases {
        let e = decomp_io::read_trajectory(text).unwrap_err();
        assert!(
            e.to_string().contains(expected),
            "{text:?}: `{e}` lacks `{expected}`"
        );
    }
}

#[test]
fn repeated_time_stamps_are_spread_to_the_next_one_and_every_sample_kept() {
    // A logger that stamps in whole milliseconds at 3 kHz: three samples per stamp.
    let text = "x,y,t\n0,0,0\n1,0,0\n2,0,0\n3,0,1\n4,0,1\n5,1,2\n6,1,2\n";
    let t = decomp_io::read_trajectory(text).unwrap();
    assert_eq!(t.len(), 7, "no sample dropped");
    let times: Vec<f64> = (0..t.len()).map(|k| t.time(k)).collect();
    // Runs spread evenly to the next stamp; the last run over the interval before it.
    let third = 1.0 / 3.0;
    let expected = [0.0, third, 2.0 * third, 1.0, 1.5, 2.0, 2.25];
    for (got, want) in times.iter().zip(expected) {
        assert!((got - want).abs() < 1e-12, "{times:?}");
    }
}

#[test]
fn invalid_options_are_errors() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]]).unwrap();
    for brush in [
        Brush::Width(0.0),
        Brush::Width(f64::NAN),
        Brush::DrawingArea(-1.0),
    ] {
        let mut o = Options::default();
        o.brush = brush;
        assert!(matches!(
            decompose(&set, &t, &o),
            Err(Error::InvalidOption { .. })
        ));
    }
    let mut o = Options::default();
    o.precision = Some(-0.1);
    assert!(matches!(
        decompose(&set, &t, &o),
        Err(Error::InvalidOption {
            name: "precision",
            ..
        })
    ));
}

#[test]
fn a_negative_noise_level_is_an_error() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]]).unwrap();
    for noise in [-1.0, f64::NAN, f64::INFINITY] {
        let mut o = Options::default();
        o.noise = Some(noise);
        assert!(matches!(
            decompose(&set, &t, &o),
            Err(Error::InvalidOption { name: "noise", .. })
        ));
    }
}

mod fuzz {
    use decomp_core::Decomposer;
    use decomp_io::{ColumnSpec, Error, read_strokes};
    use proptest::prelude::*;

    /// Lines made of the characters that matter to the reader: digits, signs, separators,
    /// letters of header names and of `inf`/`NaN`, comment marks and blank lines.
    fn line() -> impl Strategy<Value = String> {
        proptest::string::string_regex("[0-9xyztsrokeinfaN.,+# -]{0,24}").unwrap()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

        /// Any text either reads as strokes of at least two finite samples or is a parse
        /// error naming a line; it never panics.
        #[test]
        fn csv_reader_never_panics(lines in proptest::collection::vec(line(), 0..12),
                                   spec in proptest::option::of(
                                       proptest::string::string_regex("[xyzts]=[0-9a-z]{1,2}(,[xyzts]=[0-9a-z]{1,2}){0,3}").unwrap())) {
            let text = lines.join("\n");
            let spec = spec.and_then(|s| ColumnSpec::parse(&s).ok());
            match read_strokes(&text, spec.as_ref()) {
                Ok(strokes) => {
                    prop_assert!(!strokes.is_empty());
                    for s in &strokes {
                        prop_assert!(s.len() >= 2);
                        prop_assert!(s.points().iter().all(|p| p.iter().all(|v| v.is_finite())));
                    }
                }
                Err(Error::Csv { line, .. }) => prop_assert!(line <= lines.len().max(1)),
                Err(other) => prop_assert!(false, "unexpected error kind: {other}"),
            }
        }

        /// Whatever reads also decomposes, to a well-formed result or an error.
        #[test]
        fn whatever_reads_decomposes(pts in proptest::collection::vec((-1e3f64..1e3, -1e3f64..1e3), 2..40)) {
            let text: String = pts.iter().map(|(x, y)| format!("{x},{y}\n")).collect();
            let set = primitives_minjerk::builtin("minjerk-7").unwrap();
            let d = Decomposer::new(&set).unwrap();
            for s in read_strokes(&text, None).unwrap() {
                if let Ok(r) = d.decompose(&s) {
                    decomp_tests::assert_well_formed(&s, &r);
                }
            }
        }
    }
}

#[test]
fn coordinates_beyond_the_safe_range_are_rejected_with_their_place() {
    let e = Trajectory::from_xy(&[[0.0, 0.0], [1e200, 0.0]]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::OutOfRange {
                index: 1,
                what: "x",
                ..
            }
        ),
        "{e}"
    );
    let e = decomp_io::read_trajectory("x,y\n0,0\n1,-1e151\n").unwrap_err();
    assert!(
        matches!(
            e,
            decomp_io::Error::Csv {
                line: 3,
                column: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(Trajectory::from_xy(&[[0.0, 0.0], [1e150, -1e150]]).is_ok());
}
