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
        ("x,y\n1,2\n3,four\n", "line 3, column 3"),
        ("x,y\n1,2\n3,NaN\n", "not a finite number"),
        ("u,v\n1,2\n3,4\n", "no `x` column"),
        ("x,y,t\n1,2,0\n3,4,0\n", "does not increase"),
        ("1,2,3,4\n5,6,7,8\n", "4 columns"),
    ];
    for (text, expected) in cases {
        let e = Trajectory::from_csv_str(text).unwrap_err();
        assert!(
            e.to_string().contains(expected),
            "{text:?}: `{e}` lacks `{expected}`"
        );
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
