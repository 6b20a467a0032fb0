//! Reading demonstrations from JSON: an array of points, an array of strokes, or an object with
//! a `strokes` (or `points`) field.

use decomp_core::{MAX_DIM, Orientations, Trajectory, Vec3};
use serde_json::Value;

use crate::demonstration::Piece;
use crate::{Error, Result};

/// Reads the strokes of JSON text: `[[x, y], ...]` (one stroke), `[[[x, y], ...], ...]` (several),
/// or `{"strokes": [...]}` / `{"points": [...]}`; points have 2 or 3 finite coordinates. A pose
/// demonstration's object adds `"orientations"`: quaternions `[x, y, z, w]`, one per point (with
/// `points`), or one array of them per stroke (with `strokes`). Strokes and points are counted
/// from 1 in messages, as lines are.
///
/// ```
/// use decomp_io::read_json_strokes;
/// assert_eq!(read_json_strokes("[[0,0],[1,1],[2,0]]")?.len(), 1);
/// let e = read_json_strokes("[[0,0],[1,\"a\"]]").unwrap_err();
/// assert_eq!(e.to_string(), "point 2: coordinates must be finite numbers");
/// # Ok::<(), decomp_io::Error>(())
/// ```
pub fn read_json_strokes(text: &str) -> Result<Vec<Trajectory>> {
    read_json_pieces(text)?
        .into_iter()
        .map(|(p, k)| match p {
            Piece::Stroke(t) => Ok(t),
            Piece::Dot(_) => Err(Error::Json {
                line: 0,
                column: 0,
                message: format!("stroke {k}: a trajectory needs at least 2 samples, found 1"),
            }),
        })
        .collect()
}

/// The strokes and single samples of JSON text, with each one's 1-based stroke number.
pub(crate) fn read_json_pieces(text: &str) -> Result<Vec<(Piece, usize)>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let v: Value = serde_json::from_str(text).map_err(|e| Error::Json {
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })?;
    strokes(&v).map_err(|message| Error::Json {
        line: 0,
        column: 0,
        message,
    })
}

fn strokes(v: &Value) -> std::result::Result<Vec<(Piece, usize)>, String> {
    let (body, orientations) = match v {
        Value::Object(m) => match (m.get("strokes"), m.get("points")) {
            (Some(s), _) => (s, m.get("orientations").map(|o| (o, true))),
            (None, Some(p)) => (p, m.get("orientations").map(|o| (o, false))),
            (None, None) => return Err("an object needs a `strokes` or `points` field".into()),
        },
        other => (other, None),
    };
    let pieces = pieces(body)?;
    match orientations {
        None => Ok(pieces),
        Some((o, per_stroke)) => with_orientations(pieces, o, per_stroke),
    }
}

/// `pieces` with the `orientations` of the object attached: one array of quaternions per stroke
/// (`per_stroke`), or one array for the only stroke.
fn with_orientations(
    pieces: Vec<(Piece, usize)>,
    o: &Value,
    per_stroke: bool,
) -> std::result::Result<Vec<(Piece, usize)>, String> {
    let lists: Vec<&Value> = match (per_stroke, o) {
        (true, Value::Array(a)) => a.iter().collect(),
        (false, v) => vec![v],
        (true, _) => return Err("`orientations` must be an array (one per stroke)".into()),
    };
    if lists.len() != pieces.len() {
        return Err(format!(
            "`orientations` has {} arrays for {} strokes",
            lists.len(),
            pieces.len()
        ));
    }
    let several = pieces.len() > 1;
    pieces
        .into_iter()
        .zip(lists)
        .map(|((piece, k), list)| {
            let at = |e: String| {
                if several {
                    format!("stroke {k}: {e}")
                } else {
                    e
                }
            };
            let Piece::Stroke(t) = piece else {
                return Ok((piece, k));
            };
            let Value::Array(items) = list else {
                return Err(at("`orientations` is not an array of [x, y, z, w]".into()));
            };
            let mut rows = Vec::with_capacity(items.len());
            for (i, q) in items.iter().enumerate() {
                let row = q
                    .as_array()
                    .filter(|a| a.len() == 4)
                    .and_then(|a| {
                        a.iter()
                            .map(|c| c.as_f64().filter(|v| v.is_finite()))
                            .collect::<Option<Vec<f64>>>()
                    })
                    .ok_or_else(|| {
                        at(format!(
                            "orientation {}: expected [x, y, z, w], four finite numbers",
                            i + 1
                        ))
                    })?;
                rows.push([row[0], row[1], row[2], row[3]]);
            }
            if rows.len() != t.len() {
                return Err(at(format!(
                    "{} orientations for {} points",
                    rows.len(),
                    t.len()
                )));
            }
            let o = Orientations::new(&rows).map_err(|e| match e {
                decomp_core::Error::Orientation { index, message } => {
                    at(format!("orientation {}: {message}", index + 1))
                }
                e => at(e.to_string()),
            })?;
            let t = t.with_orientations(o).map_err(|e| at(e.to_string()))?;
            Ok((Piece::Stroke(t), k))
        })
        .collect()
}

fn pieces(body: &Value) -> std::result::Result<Vec<(Piece, usize)>, String> {
    let Value::Array(items) = body else {
        return Err("not an array".into());
    };
    let is_point =
        |v: &Value| matches!(v, Value::Array(a) if a.first().is_some_and(Value::is_number));
    let strokes: Vec<&Vec<Value>> = match items.first() {
        None => return Err("no samples: the array is empty".into()),
        Some(first) if is_point(first) => vec![items],
        Some(_) => items
            .iter()
            .enumerate()
            .map(|(k, s)| match s {
                Value::Array(a) => Ok(a),
                _ => Err(format!("stroke {} is not an array of points", k + 1)),
            })
            .collect::<std::result::Result<_, _>>()?,
    };
    let several = strokes.len() > 1;
    strokes
        .into_iter()
        .enumerate()
        .map(|(k, s)| {
            stroke(s).map(|p| (p, k + 1)).map_err(|e| {
                if several {
                    format!("stroke {}: {e}", k + 1)
                } else {
                    e
                }
            })
        })
        .collect()
}

fn stroke(points: &[Value]) -> std::result::Result<Piece, String> {
    let mut dim = None;
    let mut flat = Vec::with_capacity(2 * points.len());
    for (i, p) in points.iter().enumerate() {
        let n = i + 1;
        let coords: Vec<f64> = match p {
            Value::Array(a) => a
                .iter()
                .map(|c| c.as_f64().filter(|v| v.is_finite()))
                .collect::<Option<_>>()
                .ok_or_else(|| format!("point {n}: coordinates must be finite numbers"))?,
            _ => return Err(format!("point {n} is not an array of 2 to 64 numbers")),
        };
        if !(2..=MAX_DIM).contains(&coords.len()) {
            return Err(format!(
                "point {n} has {} coordinates; expected 2 to {MAX_DIM}",
                coords.len()
            ));
        }
        match dim {
            None => dim = Some(coords.len()),
            Some(d) if d != coords.len() => {
                return Err(format!(
                    "point {n} has {} coordinates, the first has {d}",
                    coords.len()
                ));
            }
            _ => {}
        }
        flat.extend_from_slice(&coords);
    }
    let dim = dim.unwrap_or(2);
    match flat.len() / dim {
        0 => Err("a trajectory needs at least 2 samples, found 0".into()),
        1 => Ok(Piece::Dot(Vec3::new(
            flat[0],
            flat[1],
            flat.get(2).copied().unwrap_or(0.0),
        ))),
        _ => Trajectory::from_flat(dim, flat)
            .map(Piece::Stroke)
            .map_err(|e| e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(text: &str) -> String {
        read_json_strokes(text).unwrap_err().to_string()
    }

    #[test]
    fn json_points_strokes_and_errors() {
        assert_eq!(read_json_strokes("[[0,0],[1,1],[2,0]]").unwrap().len(), 1);
        let s =
            read_json_strokes(r#"{"strokes": [[[0,0,0],[1,1,1]], [[5,5,5],[6,6,6]]]}"#).unwrap();
        assert_eq!((s.len(), s[1].dim()), (2, 3));
        assert!(message("[[0,0],\n[1,\"a\"]]").contains("point 2"));
        assert!(message("[[0,0],\n[1,").starts_with("line 2"));
        assert!(message("[[0,0]]").contains("at least 2"));
        assert!(message("[[0,0],[1,1,1]]").contains("the first has 2"));
        let e = message(r#"{"strokes": [[[0,0],[1,1]], [[5,5]]]}"#);
        assert!(e.starts_with("stroke 2: "), "{e}");
        assert_eq!(read_json_strokes("\u{feff}[[0,0],[1,1]]").unwrap().len(), 1);
    }

    #[test]
    fn json_poses_carry_orientations() {
        let one = read_json_strokes(
            r#"{"points": [[0,0],[1,0]], "orientations": [[0,0,0,1],[0,0,-0.6,-0.8]]}"#,
        )
        .unwrap();
        // The sign follows the neighbour's.
        assert_eq!(one[0].orientations().unwrap().get(1), [0.0, 0.0, 0.6, 0.8]);
        let two = read_json_strokes(
            r#"{"strokes": [[[0,0],[1,0]], [[2,0],[3,0]]], "orientations": [[[0,0,0,1],[0,0,0,1]], [[1,0,0,0],[1,0,0,0]]]}"#,
        )
        .unwrap();
        assert_eq!(two[1].orientations().unwrap().get(0), [1.0, 0.0, 0.0, 0.0]);
        let e = message(r#"{"points": [[0,0],[1,0]], "orientations": [[0,0,0,1]]}"#);
        assert_eq!(e, "1 orientations for 2 points");
        let e = message(r#"{"points": [[0,0],[1,0]], "orientations": [[0,0,0,1],[0,0,0,0]]}"#);
        assert!(e.starts_with("orientation 2: has length"), "{e}");
        let e = message(
            r#"{"strokes": [[[0,0],[1,0]], [[2,0],[3,0]]], "orientations": [[[0,0,0,1],[0,0,0,1]], [[1,0,0],[1,0,0,0]]]}"#,
        );
        assert!(e.starts_with("stroke 2: orientation 1: expected"), "{e}");
    }

    proptest::proptest! {
        /// Any text of JSON-ish characters reads as strokes or gives a message; no panic.
        #[test]
        fn json_reader_never_panics(text in "[\\[\\]{}0-9.,:e\" -]{0,40}") {
            if let Ok(strokes) = read_json_strokes(&text) {
                proptest::prop_assert!(strokes.iter().all(|s| s.len() >= 2));
            }
        }

        /// Arrays of points of any length and size, as strokes or not.
        #[test]
        fn json_points_of_any_shape(points in proptest::collection::vec(
                proptest::collection::vec(-1e300f64..1e300, 0..5), 0..6),
                strokes in proptest::bool::ANY) {
            let one = serde_json::to_string(&points).unwrap();
            let text = if strokes { format!("{{\"strokes\": [{one}, {one}]}}") } else { one };
            if let Ok(read) = read_json_strokes(&text) {
                for s in &read {
                    proptest::prop_assert!(s.len() >= 2);
                    proptest::prop_assert!(s.points().iter().all(|p| p.iter().all(|v| v.is_finite())));
                }
            }
        }
    }
}
