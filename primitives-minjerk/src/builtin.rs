//! The built-in sets, shipped as RON files and loaded through [`MinJerkSet::from_ron_str`].

use crate::{Error, MinJerkSet, Result};

/// Names and RON sources of the built-in sets.
pub const BUILTIN: [(&str, &str); 2] = [
    ("minjerk-7", include_str!("../sets/minjerk-7.ron")),
    ("minjerk-51", include_str!("../sets/minjerk-51.ron")),
];

/// The built-in set called `name`: `minjerk-7` or `minjerk-51`.
///
/// ```
/// use decomp_core::PrimitiveSource;
/// assert_eq!(primitives_minjerk::builtin("minjerk-51")?.len(), 51);
/// assert!(primitives_minjerk::builtin("nope").is_err());
/// # Ok::<(), primitives_minjerk::Error>(())
/// ```
pub fn builtin(name: &str) -> Result<MinJerkSet> {
    let (_, text) = BUILTIN
        .iter()
        .find(|(n, _)| *n == name)
        .ok_or_else(|| Error::UnknownSet(name.to_string()))?;
    MinJerkSet::from_ron_str(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use decomp_core::PrimitiveSource;

    #[test]
    fn builtin_sets_are_the_defined_ones() {
        let s7 = builtin("minjerk-7").unwrap();
        assert_eq!(
            (s7.name(), s7.len(), s7.precision()),
            ("minjerk-7", 7, 0.05)
        );
        let mut ys: Vec<f64> = s7.curves()[1..].iter().map(|c| c.via().y).collect();
        ys.sort_by(f64::total_cmp);
        assert_eq!(ys, vec![-0.5, -0.25, -0.1, 0.1, 0.25, 0.5]);
        assert!(
            s7.curves()
                .iter()
                .all(|c| c.via().x == 0.5 && c.via_time() == 0.5)
        );

        let s51 = builtin("minjerk-51").unwrap();
        assert_eq!((s51.len(), s51.precision()), (51, 0.025));
        assert_eq!(s51.primitive_name(0), "straight");
        for x in [0.2, 0.35, 0.5, 0.65, 0.8] {
            for y in [0.1, 0.2, 0.3, 0.4, 0.5] {
                for sy in [y, -y] {
                    let n = s51
                        .curves()
                        .iter()
                        .filter(|c| c.via().x == x && c.via().y == sy)
                        .count();
                    assert_eq!(n, 1, "via ({x}, {sy})");
                }
            }
        }
        for name in ["minjerk-7", "minjerk-51"] {
            let s = builtin(name).unwrap();
            assert_eq!(s.dim(), 2);
            assert!(!s.allows_mirror());
        }
    }

    #[test]
    fn bad_descriptions_are_reported() {
        let e = MinJerkSet::from_ron_str(
            "(name: \"x\", precision: 0.1,\n  source: MinJerk(via_points: [(x: 0.5)]))",
        )
        .unwrap_err();
        assert!(
            matches!(e, Error::Ron(decomp_core::RonError { line: 2, .. })),
            "{e}"
        );
        let e = MinJerkSet::from_ron_str(
            "(name: \"x\", precision: 0.1, source: MinJerk(via_points: [(x: 0.5, y: 0.1, t: 1.0)]))",
        )
        .unwrap_err();
        assert!(e.to_string().contains("via time"), "{e}");
        let e = MinJerkSet::from_ron_str("(name: \"x\", precision: 0.0, source: MinJerk())")
            .unwrap_err();
        assert!(e.to_string().contains("precision"), "{e}");
        let e = MinJerkSet::from_ron_str(
            "(name: \"x\", precision: 0.1, source: MinJerk(straight: false))",
        )
        .unwrap_err();
        assert!(e.to_string().contains("no primitives"), "{e}");
        let e =
            MinJerkSet::from_ron_str("(name: \"x\", precision: 0.1, colour: 3, source: MinJerk())")
                .unwrap_err();
        assert!(matches!(e, Error::Ron { .. }), "{e}");
    }

    #[test]
    fn three_d_via_points_make_a_3d_set() {
        let s = MinJerkSet::from_ron_str(
            "(name: \"helix\", precision: 0.05, source: MinJerk(via_points: [(x: 0.5, y: 0.2, z: 0.2)]))",
        )
        .unwrap();
        assert_eq!(s.dim(), 3);
        assert_eq!(s.primitive_name(1), "via(0.50,+0.20,+0.20)");
    }
}
