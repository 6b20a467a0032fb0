//! Reading demonstrations: CSV (with or without a header, chosen columns, several strokes) or
//! JSON arrays of points, from a file or standard input.

use std::path::Path;

use decomp_core::csv::{ColumnSpec, read_strokes};
use decomp_core::{Trajectory, Vec3};
use serde_json::Value;

use crate::error::{CliError, CliResult, display};
use crate::io::read_text;

/// The input formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Delimited text.
    Csv,
    /// A JSON array of points or of strokes.
    Json,
}

/// How to read an input: its format (`None`: from the extension, else from the first character)
/// and which CSV columns hold what.
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// The format; `None` guesses.
    pub format: Option<Format>,
    /// CSV columns (`x=COL,y=COL[,z=COL][,t=COL][,stroke=COL]`).
    pub columns: Option<ColumnSpec>,
}

/// A demonstration: one or more strokes, in order.
#[derive(Debug, Clone)]
pub struct Demonstration {
    /// How the input is named in messages and results.
    pub label: String,
    /// The strokes (pen-down movements).
    pub strokes: Vec<Trajectory>,
}

const CSV_HINT: &str = "expected CSV with a header x,y (or x,y,z; optional t, stroke) or 2-3 \
                        numbers per line; --columns x=COL,y=COL,... picks other columns";
const JSON_HINT: &str = "expected a JSON array of points [[x, y], ...], an array of strokes \
                         [[[x, y], ...], ...], or {\"strokes\": [...]}";

/// Reads `path` (`-` for standard input).
pub fn read_demonstration(path: &Path, options: &ReadOptions) -> CliResult<Demonstration> {
    let text = read_text(path)?;
    let format = options.format.unwrap_or_else(|| {
        let by_ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match by_ext.as_deref() {
            Some("json") => Format::Json,
            Some("csv") | Some("txt") | Some("tsv") => Format::Csv,
            _ if text.trim_start().starts_with(['[', '{']) => Format::Json,
            _ => Format::Csv,
        }
    });
    let strokes = match format {
        Format::Csv => read_strokes(&text, options.columns.as_ref())
            .map_err(|e| CliError::in_file(path, e).hint(CSV_HINT))?,
        Format::Json => {
            if options.columns.is_some() {
                return Err(CliError::input(format!(
                    "{}: --columns applies to CSV input only",
                    display(path)
                )));
            }
            json_strokes(&text).map_err(|e| CliError::in_file(path, e).hint(JSON_HINT))?
        }
    };
    Ok(Demonstration {
        label: display(path),
        strokes,
    })
}

/// Parses JSON input into strokes; errors name the line and column where serde_json knows them.
fn json_strokes(text: &str) -> Result<Vec<Trajectory>, String> {
    let v: Value = serde_json::from_str(text)
        .map_err(|e| format!("line {}, column {}: {e}", e.line(), e.column()))?;
    let body = match &v {
        Value::Object(m) => match (m.get("strokes"), m.get("points")) {
            (Some(s), _) => s,
            (None, Some(p)) => p,
            (None, None) => return Err("an object needs a `strokes` or `points` field".into()),
        },
        other => other,
    };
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
                _ => Err(format!("stroke {k} is not an array of points")),
            })
            .collect::<Result<_, _>>()?,
    };
    strokes
        .into_iter()
        .enumerate()
        .map(|(k, s)| json_stroke(s).map_err(|e| format!("stroke {k}: {e}")))
        .collect()
}

fn json_stroke(points: &[Value]) -> Result<Trajectory, String> {
    let mut dim = None;
    let mut out = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        let coords: Vec<f64> = match p {
            Value::Array(a) => a
                .iter()
                .map(|c| c.as_f64().filter(|v| v.is_finite()))
                .collect::<Option<_>>()
                .ok_or_else(|| format!("point {i}: coordinates must be finite numbers"))?,
            _ => return Err(format!("point {i} is not an array of 2 or 3 numbers")),
        };
        if !(2..=3).contains(&coords.len()) {
            return Err(format!(
                "point {i} has {} coordinates; expected 2 or 3",
                coords.len()
            ));
        }
        match dim {
            None => dim = Some(coords.len()),
            Some(d) if d != coords.len() => {
                return Err(format!(
                    "point {i} has {} coordinates, the first has {d}",
                    coords.len()
                ));
            }
            _ => {}
        }
        out.push(Vec3::new(
            coords[0],
            coords[1],
            coords.get(2).copied().unwrap_or(0.0),
        ));
    }
    if out.len() < 2 {
        return Err(format!(
            "a trajectory needs at least 2 samples, found {}",
            out.len()
        ));
    }
    Trajectory::new(dim.unwrap_or(2), out).map_err(|e| e.to_string())
}

/// Input flags shared by the commands that read demonstrations.
#[derive(Debug, Clone, clap::Args)]
pub struct ReadArgs {
    /// CSV columns: `x=COL,y=COL[,z=COL][,t=COL][,stroke=COL]`, COL a header name or a 1-based
    /// position (default: the header's x, y, z, t, stroke, or 2-3 unnamed columns).
    #[arg(long, value_name = "SPEC")]
    pub columns: Option<String>,
    /// Input format [default: from the extension, else JSON if it starts with `[` or `{`].
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub input_format: Option<InputFormatArg>,
}

/// `--input-format` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum InputFormatArg {
    /// Delimited text.
    Csv,
    /// JSON points or strokes.
    Json,
}

impl ReadArgs {
    /// The reading options these flags ask for.
    pub fn options(&self) -> CliResult<ReadOptions> {
        let columns = self
            .columns
            .as_deref()
            .map(ColumnSpec::parse)
            .transpose()
            .map_err(|e| match e {
                decomp_core::Error::InvalidOption { message, .. } => {
                    CliError::input(format!("--columns: {message}"))
                }
                e => CliError::input(format!("--columns: {e}")),
            })?;
        Ok(ReadOptions {
            format: self.input_format.map(|f| match f {
                InputFormatArg::Csv => Format::Csv,
                InputFormatArg::Json => Format::Json,
            }),
            columns,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_points_strokes_and_errors() {
        assert_eq!(json_strokes("[[0,0],[1,1],[2,0]]").unwrap().len(), 1);
        let s = json_strokes(r#"{"strokes": [[[0,0,0],[1,1,1]], [[5,5,5],[6,6,6]]]}"#).unwrap();
        assert_eq!((s.len(), s[1].dim()), (2, 3));
        let e = json_strokes("[[0,0],\n[1,\"a\"]]").unwrap_err();
        assert!(e.contains("point 1"), "{e}");
        let e = json_strokes("[[0,0],\n[1,").unwrap_err();
        assert!(e.starts_with("line 2"), "{e}");
        assert!(json_strokes("[[0,0]]").unwrap_err().contains("at least 2"));
        assert!(
            json_strokes("[[0,0],[1,1,1]]")
                .unwrap_err()
                .contains("the first has 2")
        );
    }

    proptest::proptest! {
        /// Any text of JSON-ish characters reads as strokes or gives a message; no panic.
        #[test]
        fn json_reader_never_panics(text in "[\\[\\]{}0-9.,:e\" -]{0,40}") {
            if let Ok(strokes) = json_strokes(&text) {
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
            if let Ok(read) = json_strokes(&text) {
                for s in &read {
                    proptest::prop_assert!(s.len() >= 2);
                    proptest::prop_assert!(s.points().iter().all(|p| p.iter().all(|v| v.is_finite())));
                }
            }
        }
    }
}
