//! Google's Quick, Draw! drawings: an object per line whose `drawing` holds the strokes, each
//! `[[x0, x1, ...], [y0, y1, ...]]` (the simplified files) or `[[x...], [y...], [t...]]` (the
//! raw files: t in milliseconds since the drawing's first point). y grows downwards, as on a
//! screen.

use serde_json::{Map, Value};

use super::Stroke;

/// The strokes of a drawing object, each with its 1-based number, and whether they carry times.
pub(super) fn strokes(m: &Map<String, Value>) -> Result<(Vec<Stroke>, bool), String> {
    let Some(Value::Array(drawing)) = m.get("drawing") else {
        return Err("`drawing` must be an array of strokes [[x...], [y...], [t...]]".into());
    };
    if drawing.is_empty() {
        return Err("no samples: `drawing` is empty".into());
    }
    let mut timed = None;
    let mut out = Vec::with_capacity(drawing.len());
    for (k, s) in drawing.iter().enumerate() {
        let number = k + 1;
        let at = |e: String| {
            if drawing.len() > 1 {
                format!("stroke {number}: {e}")
            } else {
                e
            }
        };
        let rows = s
            .as_array()
            .filter(|a| (2..=3).contains(&a.len()))
            .ok_or_else(|| at("expected [[x...], [y...]] or [[x...], [y...], [t...]]".into()))?;
        let rows = rows
            .iter()
            .enumerate()
            .map(|(r, v)| {
                v.as_array()
                    .and_then(|a| {
                        a.iter()
                            .map(|c| c.as_f64().filter(|x| x.is_finite()))
                            .collect::<Option<Vec<f64>>>()
                    })
                    .ok_or_else(|| at(format!("{} must be finite numbers", ["x", "y", "t"][r])))
            })
            .collect::<Result<Vec<Vec<f64>>, String>>()?;
        let has_times = rows.len() == 3;
        if *timed.get_or_insert(has_times) != has_times {
            return Err(at(format!(
                "{} times, the first stroke {}",
                if has_times { "has" } else { "lacks" },
                if has_times { "none" } else { "has them" }
            )));
        }
        let n = rows[0].len();
        if rows.iter().any(|r| r.len() != n) {
            let lengths: Vec<String> = rows.iter().map(|r| r.len().to_string()).collect();
            return Err(at(format!(
                "its rows have {} values; x, y (and t) need one each per point",
                lengths.join(", ")
            )));
        }
        if n == 0 {
            return Err(at("a stroke needs at least one point, found 0".into()));
        }
        out.push(Stroke {
            number,
            coords: (0..n).flat_map(|i| [rows[0][i], rows[1][i]]).collect(),
            dim: 2,
            times: has_times.then(|| rows[2].clone()),
            orientations: None,
        });
    }
    Ok((out, timed.unwrap_or(false)))
}

/// The note for a drawing: what it is of, and the screen's y.
pub(super) fn note(m: &Map<String, Value>) -> String {
    let word = m
        .get("word")
        .and_then(Value::as_str)
        .map(|w| format!(" of \"{w}\""))
        .unwrap_or_default();
    format!("a Quick, Draw! drawing{word}: y grows downwards, as on a screen")
}
