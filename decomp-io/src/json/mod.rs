//! Reading demonstrations from JSON: an array of points, an array of strokes, an object with a
//! `strokes` (or `points`) field, or a Quick, Draw! drawing (`{"drawing": ...}`, one per line).
//!
//! A point is an array whose numbers are all coordinates (`[x, y]`, `[x, y, z]`: an array of
//! triples is 3D), or an object that names its values (`{"x": .., "y": .., "t": ..}`: `x`, `y`,
//! `z`, a time field as a CSV header names a time column, `qx`, `qy`, `qz`, `qw`). The items of
//! array points are something other than coordinates only when the document says so (`"fields":
//! ["x", "y", "t"]`) or the user does (`--columns x=1,y=2,t=3`). A stroke is an array of points
//! or an object with a `points` field (a web drawing app's stroke, with its colour and width).

mod points;
mod quickdraw;

use decomp_core::{Orientations, Trajectory, Vec3};
use serde_json::Value;

use self::points::{Layout, is_point};
use crate::demonstration::Piece;
use crate::{ColumnSpec, Error, Result, TimeUnit};

/// Reads the strokes of JSON text (`docs/guide/src/json.md` lists the forms): `[[x, y], ...]`
/// (one stroke), `[[[x, y], ...], ...]` (several), `{"strokes": [...]}` / `{"points": [...]}`,
/// points as arrays or objects. A pose demonstration's object adds `"orientations"`:
/// quaternions `[x, y, z, w]`, one per point (with `points`), or one array of them per stroke
/// (with `strokes`). Strokes and points are counted from 1 in messages, as lines are.
///
/// ```
/// use decomp_io::read_json_strokes;
/// assert_eq!(read_json_strokes("[[0,0],[1,1],[2,0]]")?.len(), 1);
/// let timed = read_json_strokes(r#"[{"x": 0, "y": 0, "t": 0}, {"x": 1, "y": 1, "t": 0.01}]"#)?;
/// assert_eq!(timed[0].times(), Some(&[0.0, 0.01][..]));
/// let e = read_json_strokes("[[0,0],[1,\"a\"]]").unwrap_err();
/// assert_eq!(e.to_string(), "point 2: coordinates must be finite numbers");
/// # Ok::<(), decomp_io::Error>(())
/// ```
pub fn read_json_strokes(text: &str) -> Result<Vec<Trajectory>> {
    read_json(text, None)?
        .pieces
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

/// What a JSON document held.
pub(crate) struct JsonRead {
    /// The strokes and single samples, with each one's 1-based stroke number.
    pub pieces: Vec<(Piece, usize)>,
    /// The name of the time stamps' field, for the unit it may say (`timestamp_ms`).
    pub time_name: Option<String>,
    /// The unit the format fixes for its stamps, and the format's name.
    pub time_unit: Option<(TimeUnit, &'static str)>,
    /// What the reading decided that a user should hear of.
    pub notes: Vec<String>,
}

/// One stroke's values before it is a trajectory.
pub(super) struct Stroke {
    /// Its 1-based number.
    pub number: usize,
    /// The coordinates, `dim` per point.
    pub coords: Vec<f64>,
    pub dim: usize,
    pub times: Option<Vec<f64>>,
    pub orientations: Option<Vec<[f64; 4]>>,
}

/// Reads JSON text, with `columns` naming what points hold (`--columns`).
pub(crate) fn read_json(text: &str, columns: Option<&ColumnSpec>) -> Result<JsonRead> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut values = serde_json::Deserializer::from_str(text).into_iter::<Value>();
    let located = |e: serde_json::Error| Error::Json {
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    };
    let first = match values.next() {
        None => {
            return Err(Error::Json {
                line: 0,
                column: 0,
                message: "no JSON value: the text is empty".into(),
            });
        }
        Some(v) => v.map_err(located)?,
    };
    // More values after the first: JSON lines, one drawing per line (Quick, Draw!'s files).
    let rest = &text[values.byte_offset()..];
    let more = rest.lines().filter(|l| !l.trim().is_empty()).count();
    let plain = |message: String| Error::Json {
        line: 0,
        column: 0,
        message,
    };
    if more > 0 && !first.is_object() {
        let line = text[..values.byte_offset()].lines().count().max(1);
        return Err(Error::Json {
            line: line + rest.lines().position(|l| !l.trim().is_empty()).unwrap_or(0),
            column: 0,
            message: "trailing characters after the JSON value".into(),
        });
    }
    let mut read = document(&first, columns).map_err(plain)?;
    if more > 0 {
        read.notes.push(format!(
            "the file holds {} JSON objects, one per line; the first is read (`decomp batch` \
             reads each line of an .ndjson or .jsonl file as an input)",
            more + 1
        ));
    }
    Ok(read)
}

/// Reads one JSON document.
fn document(v: &Value, columns: Option<&ColumnSpec>) -> std::result::Result<JsonRead, String> {
    if let Value::Object(m) = v
        && m.contains_key("drawing")
    {
        if columns.is_some() {
            return Err("--columns does not apply to a Quick, Draw! drawing".into());
        }
        let (strokes, timed) = quickdraw::strokes(m)?;
        return Ok(JsonRead {
            pieces: pieces(strokes, false)?,
            time_name: None,
            time_unit: timed.then_some((TimeUnit::Milliseconds, "Quick, Draw!'s unit")),
            notes: vec![quickdraw::note(m)],
        });
    }
    let (body, orientations, fields) = match v {
        Value::Object(m) => {
            let body = match (m.get("strokes"), m.get("points")) {
                (Some(s), _) => s,
                (None, Some(p)) => p,
                (None, None) => {
                    return Err("an object needs a `strokes`, `points` or `drawing` field".into());
                }
            };
            let per_stroke = m.contains_key("strokes");
            (
                body,
                m.get("orientations").map(|o| (o, per_stroke)),
                m.get("fields"),
            )
        }
        other => (other, None, None),
    };
    let point_lists = point_lists(body)?;
    let layout = match (columns, fields) {
        (Some(spec), _) => Layout::from_columns(spec)?,
        (None, Some(f)) => Layout::from_field_names(f)?,
        (None, None) => match point_lists.iter().find_map(|(_, p)| p.first()) {
            Some(Value::Object(first)) => Layout::from_object(first)?,
            _ => Layout::coordinates(),
        },
    };
    if layout.oriented() && orientations.is_some() {
        return Err("orientations are given twice: in the points and in `orientations`".into());
    }
    let several = point_lists.len() > 1;
    let mut strokes = Vec::with_capacity(point_lists.len());
    for (number, points) in point_lists {
        let s = stroke(points, number, &layout).map_err(|e| {
            if several {
                format!("stroke {number}: {e}")
            } else {
                e
            }
        })?;
        strokes.push(s);
    }
    let mut pieces = pieces(strokes, several)?;
    if let Some((o, per_stroke)) = orientations {
        pieces = with_orientations(pieces, o, per_stroke)?;
    }
    Ok(JsonRead {
        pieces,
        time_name: layout.time_name().map(str::to_string),
        time_unit: None,
        notes: layout
            .note()
            .map(|n| format!("JSON points: {n}"))
            .into_iter()
            .collect(),
    })
}

/// The point arrays of a document's body, each with its 1-based stroke number: the body itself
/// when it is an array of points, else each of its strokes (arrays of points, or objects with a
/// `points` field).
fn point_lists(body: &Value) -> std::result::Result<Vec<(usize, &[Value])>, String> {
    let Value::Array(items) = body else {
        return Err("not an array".into());
    };
    match items.first() {
        None => Err("no samples: the array is empty".into()),
        Some(first) if is_point(first) => Ok(vec![(1, items.as_slice())]),
        Some(_) => items
            .iter()
            .enumerate()
            .map(|(k, s)| match s {
                Value::Array(a) => Ok((k + 1, a.as_slice())),
                Value::Object(m) => match m.get("points") {
                    Some(Value::Array(a)) => Ok((k + 1, a.as_slice())),
                    _ => Err(format!("stroke {}: `points` is not an array", k + 1)),
                },
                _ => Err(format!("stroke {} is not an array of points", k + 1)),
            })
            .collect(),
    }
}

/// The values of one stroke's points, read with `layout`.
fn stroke(points: &[Value], number: usize, layout: &Layout) -> std::result::Result<Stroke, String> {
    let mut dim = None;
    let mut coords = Vec::with_capacity(2 * points.len());
    let mut times = layout.timed().then(|| Vec::with_capacity(points.len()));
    let mut orientations = layout.oriented().then(|| Vec::with_capacity(points.len()));
    for (i, p) in points.iter().enumerate() {
        let n = i + 1;
        let point = layout.read(p, n)?;
        match dim {
            None => dim = Some(point.coords.len()),
            Some(d) if d != point.coords.len() => {
                return Err(format!(
                    "point {n} has {} coordinates, the first has {d}",
                    point.coords.len()
                ));
            }
            _ => {}
        }
        coords.extend_from_slice(&point.coords);
        if let (Some(ts), Some(t)) = (times.as_mut(), point.time) {
            if let Some(&previous) = ts.last()
                && t < previous
            {
                return Err(format!(
                    "point {n}: time {t} comes before the previous, {previous}"
                ));
            }
            ts.push(t);
        }
        if let (Some(os), Some(q)) = (orientations.as_mut(), point.orientation) {
            os.push(q);
        }
    }
    Ok(Stroke {
        number,
        coords,
        dim: dim.unwrap_or(2),
        times,
        orientations,
    })
}

/// The strokes as trajectories, or dots when they hold one point; `several` prefixes messages
/// with the stroke's number.
fn pieces(strokes: Vec<Stroke>, several: bool) -> std::result::Result<Vec<(Piece, usize)>, String> {
    strokes
        .into_iter()
        .map(|s| {
            let number = s.number;
            piece(s).map(|p| (p, number)).map_err(|e| {
                if several {
                    format!("stroke {number}: {e}")
                } else {
                    e
                }
            })
        })
        .collect()
}

fn piece(s: Stroke) -> std::result::Result<Piece, String> {
    let dim = s.dim;
    match s.coords.len() / dim {
        0 => return Err("a trajectory needs at least 2 samples, found 0".into()),
        1 => {
            let c = &s.coords;
            return Ok(Piece::Dot(Vec3::new(
                c[0],
                c[1],
                c.get(2).copied().unwrap_or(0.0),
            )));
        }
        _ => {}
    }
    let mut t = Trajectory::from_flat(dim, s.coords).map_err(|e| e.to_string())?;
    if let Some(mut times) = s.times {
        crate::csv::spread_repeated(&mut times)?;
        t = t.with_times(times).map_err(|e| e.to_string())?;
    }
    if let Some(rows) = s.orientations {
        let o = Orientations::new(&rows).map_err(orientation_message)?;
        t = t.with_orientations(o).map_err(|e| e.to_string())?;
    }
    Ok(Piece::Stroke(t))
}

fn orientation_message(e: decomp_core::Error) -> String {
    match e {
        decomp_core::Error::Orientation { index, message } => {
            format!("orientation {}: {message}", index + 1)
        }
        e => e.to_string(),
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
            let o = Orientations::new(&rows).map_err(|e| at(orientation_message(e)))?;
            let t = t.with_orientations(o).map_err(|e| at(e.to_string()))?;
            Ok((Piece::Stroke(t), k))
        })
        .collect()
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
