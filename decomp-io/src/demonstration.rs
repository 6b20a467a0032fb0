//! A demonstration as a file holds it: one or more strokes, read from CSV or JSON, from a path
//! or standard input.

use std::io::Read;
use std::path::Path;

use decomp_core::{Trajectory, Vec3};

use crate::{ColumnSpec, Error, Result};

/// The input formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Format {
    /// Delimited text ([`crate::csv`]).
    Csv,
    /// A JSON array of points or of strokes ([`read_json_strokes`](crate::read_json_strokes)).
    Json,
}

impl Format {
    /// The format of a file named `name` holding `text`: from the extension (`.json`, `.ndjson`,
    /// `.jsonl`; `.csv`, `.txt`, `.tsv`), else JSON when the text starts with `[` or `{`, else
    /// CSV.
    pub fn guess(name: &Path, text: &str) -> Self {
        let ext = name
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("json" | "ndjson" | "jsonl") => Format::Json,
            Some("csv" | "txt" | "tsv") => Format::Csv,
            _ if text
                .trim_start_matches('\u{feff}')
                .trim_start()
                .starts_with(['[', '{']) =>
            {
                Format::Json
            }
            _ => Format::Csv,
        }
    }
}

/// How to read an input: its format (`None`: [`Format::guess`]) and which CSV columns hold
/// what.
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// The format; `None` guesses.
    pub format: Option<Format>,
    /// CSV columns (`x=COL,y=COL[,z=COL][,t=COL][,stroke=COL]`); an error for JSON input.
    pub columns: Option<ColumnSpec>,
    /// The CSV delimiter, forced (see [`CsvOptions`](crate::csv::CsvOptions)).
    pub delimiter: Option<char>,
    /// Whether a decimal comma is read, forced (see [`CsvOptions`](crate::csv::CsvOptions)).
    pub decimal_comma: Option<bool>,
    /// A pen column: only pen-down samples are kept, strokes split at pen lifts (see
    /// [`CsvOptions`](crate::csv::CsvOptions)).
    pub pen: Option<crate::Column>,
    /// The pen is down above this value.
    pub pen_threshold: f64,
    /// The unit of the time stamps; `None` decides it from the time column's name, from stamps
    /// that read as dates, or from the sampling rate ([`crate::choose_time_unit`]). The
    /// demonstration's times are in seconds.
    pub time_unit: Option<crate::TimeUnit>,
}

/// A demonstration: one or more strokes (pen-down movements), in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Demonstration {
    /// How the input is named in messages and results.
    pub label: String,
    /// The strokes, each at least two samples.
    pub strokes: Vec<Trajectory>,
    /// Strokes of a single sample (the dot of an i, a tap), which have no movement to read:
    /// kept in the result as dots, in their place among the strokes.
    pub dots: Vec<Dot>,
    /// What reading it decided that a user should hear of (the unit of its time stamps).
    pub notes: Vec<String>,
}

/// A stroke of a single sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Dot {
    /// How many strokes (of two or more samples) come before it in the input.
    pub before: usize,
    /// Where it is (z = 0 in 2D).
    pub point: Vec3,
    /// Where it was read: the 1-based line (CSV) or stroke (JSON), as `unit` says.
    pub at: usize,
    /// `"line"` or `"stroke"`: what `at` counts.
    pub unit: &'static str,
}

/// A stroke as read: a movement, or a single sample.
pub(crate) enum Piece {
    Stroke(Trajectory),
    Dot(Vec3),
}

impl Demonstration {
    /// A demonstration of `strokes` without dots.
    pub fn of_strokes(label: impl Into<String>, strokes: Vec<Trajectory>) -> Self {
        Demonstration {
            label: label.into(),
            strokes,
            dots: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// Splits read pieces into strokes and dots; at least one stroke is needed.
    fn from_pieces(label: &str, pieces: Vec<(Piece, usize)>, unit: &'static str) -> Result<Self> {
        let mut strokes = Vec::new();
        let mut dots = Vec::new();
        for (piece, at) in pieces {
            match piece {
                Piece::Stroke(t) => strokes.push(t),
                Piece::Dot(point) => dots.push(Dot {
                    before: strokes.len(),
                    point,
                    at,
                    unit,
                }),
            }
        }
        if strokes.is_empty() {
            let at = dots.first().map_or(1, |d| d.at);
            let message = "a trajectory needs at least 2 samples, found 1".to_string();
            return Err(if unit == "line" {
                Error::Csv {
                    line: at,
                    column: 0,
                    name: None,
                    message,
                }
            } else {
                Error::Json {
                    line: 0,
                    column: 0,
                    message,
                }
            });
        }
        Ok(Demonstration {
            label: label.to_string(),
            strokes,
            dots,
            notes: Vec::new(),
        })
    }
}

impl ReadOptions {
    /// The options of the CSV reader.
    pub fn csv(&self) -> crate::csv::CsvOptions {
        crate::csv::CsvOptions {
            columns: self.columns.clone(),
            delimiter: self.delimiter,
            decimal_comma: self.decimal_comma,
            pen: self.pen.clone(),
            pen_threshold: self.pen_threshold,
        }
    }
}

impl Demonstration {
    /// Reads `text`, the contents of the input named `label` (its extension guides the format).
    pub fn from_text(text: &str, label: &str, options: &ReadOptions) -> Result<Self> {
        let format = options
            .format
            .unwrap_or_else(|| Format::guess(Path::new(label), text));
        let (strokes, time_name, format_unit, notes) = match format {
            Format::Csv => {
                let (pieces, column, note) =
                    crate::csv::read_pieces_and_time_column(text, &options.csv())?;
                (pieces, column, None, note.into_iter().collect())
            }
            Format::Json => {
                if options.delimiter.is_some()
                    || options.decimal_comma.is_some()
                    || options.pen.is_some()
                {
                    return Err(Error::Columns(
                        "delimiter, decimal comma and pen apply to CSV input only, this is JSON"
                            .into(),
                    ));
                }
                let read = crate::json::read_json(text, options.columns.as_ref())?;
                (read.pieces, read.time_name, read.time_unit, read.notes)
            }
        };
        let unit = if format == Format::Csv {
            "line"
        } else {
            "stroke"
        };
        let mut d = Demonstration::from_pieces(label, strokes, unit)?;
        d.notes = notes;
        let given = match (options.time_unit, format_unit) {
            (Some(u), _) => Some((u, None)),
            (None, Some((u, why))) => Some((u, Some(why))),
            (None, None) => None,
        };
        d.read_times_in_seconds(given, time_name.as_deref(), format == Format::Json)?;
        Ok(d)
    }

    /// Converts the strokes' time stamps to seconds, in the unit given or chosen
    /// ([`crate::choose_time_unit`]), and notes how the unit was decided.
    /// `given` is the unit the user gave, or one the format fixes with the format's name;
    /// `column` names the stamps' column (a field of JSON points when `field`).
    fn read_times_in_seconds(
        &mut self,
        given: Option<(crate::TimeUnit, Option<&str>)>,
        column: Option<&str>,
        field: bool,
    ) -> Result<()> {
        let stamps: Vec<&[f64]> = self.strokes.iter().filter_map(|t| t.times()).collect();
        let Some(mut reading) = crate::choose_time_unit(given.map(|g| g.0), column, &stamps) else {
            return Ok(());
        };
        match given {
            Some((_, Some(format))) => reading.because = format.to_string(),
            _ if field => reading.because = reading.because.replacen("column", "field", 1),
            _ => {}
        }
        let factor = reading.unit.seconds();
        if factor != 1.0 {
            for t in &mut self.strokes {
                if let Some(times) = t.times() {
                    let seconds = times.iter().map(|x| x * factor).collect();
                    *t = t.clone().with_times(seconds)?;
                }
            }
        }
        self.notes.push(reading.note());
        Ok(())
    }
}

/// Reads the demonstration in `path` (`-`: standard input); errors name the file.
pub fn read_demonstration(path: &Path, options: &ReadOptions) -> Result<Demonstration> {
    let text = read_text(path)?;
    let label = path.display().to_string();
    Demonstration::from_text(&text, &label, options).map_err(|e| match e {
        Error::Io { .. } => e,
        other => Error::Io {
            path: label.clone(),
            message: other.to_string(),
        },
    })
}

/// The whole of `path` (`-`: standard input) as text. UTF-8 only (a byte-order mark is kept for
/// the readers to skip); UTF-16 and other encodings are refused with a message that says so.
pub fn read_text(path: &Path) -> Result<String> {
    let shown = path.display().to_string();
    let io = |message: String| Error::Io {
        path: shown.clone(),
        message,
    };
    let mut bytes = Vec::new();
    let read = if path == Path::new("-") {
        std::io::stdin().read_to_end(&mut bytes)
    } else {
        std::fs::File::open(path).and_then(|mut f| f.read_to_end(&mut bytes))
    };
    read.map_err(|e| io(e.to_string()))?;
    text(bytes).map_err(|e| io(e.to_string()))
}

/// `bytes` as UTF-8 text, or an encoding error that names what the bytes look like.
fn text(bytes: Vec<u8>) -> Result<String> {
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(Error::Encoding(
            "the text is UTF-16 (it starts with a UTF-16 byte-order mark); save it as UTF-8".into(),
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        Error::Encoding(format!(
            "line {line}: not UTF-8 text (byte {at} is not valid UTF-8); save it as UTF-8"
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encodings_are_accepted_or_refused_clearly() {
        assert_eq!(
            text(b"\xEF\xBB\xBFx,y\n".to_vec()).unwrap(),
            "\u{feff}x,y\n"
        );
        let e = text(vec![0xFF, 0xFE, b'x', 0]).unwrap_err().to_string();
        assert!(e.contains("UTF-16"), "{e}");
        let e = text(b"x,y\n0,0\n1,\xE9\n".to_vec())
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("line 3: not UTF-8"), "{e}");
    }

    #[test]
    fn the_format_is_guessed_from_the_name_then_the_text() {
        let d = |text: &str, label: &str| {
            Demonstration::from_text(text, label, &ReadOptions::default())
        };
        assert_eq!(d("[[0,0],[1,1]]", "-").unwrap().strokes.len(), 1);
        assert_eq!(d("0,0\n1,1\n", "a.txt").unwrap().strokes.len(), 1);
        assert!(d("[[0,0],[1,1]]", "a.csv").is_err());
        let columns = Some(ColumnSpec::parse("x=1,y=2").unwrap());
        let o = ReadOptions {
            columns,
            ..ReadOptions::default()
        };
        // Columns name the items of JSON points too; a delimiter means nothing there.
        let read = Demonstration::from_text("[[0,0,9],[1,1,9]]", "a.json", &o).unwrap();
        assert_eq!(read.strokes[0].dim(), 2);
        let o = ReadOptions {
            delimiter: Some(';'),
            ..ReadOptions::default()
        };
        let e = Demonstration::from_text("[[0,0],[1,1]]", "a.json", &o).unwrap_err();
        assert!(e.to_string().contains("CSV input only"), "{e}");
    }
}
