//! Reading a demonstration line by line as it arrives (a logger's pipe): CSV as the file reader
//! reads it ([`crate::csv`]), and JSON lines, one array of coordinates per line.

use crate::csv::{CsvOptions, Delimiter, LineSample, Reader, Record, Said};
use crate::{Error, Result};

/// What a line of a stream said.
#[derive(Debug, Clone, PartialEq)]
pub enum LineEvent {
    /// A sample, and the 1-based line it was read from.
    Sample {
        /// The sample.
        sample: LineSample,
        /// Its line.
        line: usize,
    },
    /// The stroke ends (a blank line, a pen lift, a new value in the stroke column).
    StrokeEnd,
}

/// A CSV input read one line at a time: the first line that is not blank or a comment gives
/// the delimiter and the header (or none), as for a file; blank lines, the pen column and the
/// stroke column end strokes. A time stamp repeated by a logger's coarse clock is spread over
/// the interval to the next one, as for a file, so a sample with a time is handed on when the
/// next time is known (one sample later) or the stroke ends. Quoted fields may not span lines.
///
/// ```
/// use decomp_io::csv::CsvOptions;
/// use decomp_io::{CsvLines, LineEvent};
/// let mut lines = CsvLines::new(&CsvOptions::default());
/// let mut samples = 0;
/// for text in ["x,y", "0,0", "1,1", "", "5,5"] {
///     for event in lines.push(text)? {
///         samples += usize::from(matches!(event, LineEvent::Sample { .. }));
///     }
/// }
/// assert_eq!(samples, 3);
/// assert!(lines.push("5,oops").unwrap_err().to_string().starts_with("line 6, column 2 (y)"));
/// # Ok::<(), decomp_io::Error>(())
/// ```
pub struct CsvLines {
    options: CsvOptions,
    reader: Option<Reader>,
    line: usize,
    blank: bool,
    open: bool,
    /// Samples stamped alike, waiting for the next stamp.
    run: Vec<(LineSample, usize)>,
    /// The last time handed on in this stroke.
    last_time: Option<f64>,
}

impl CsvLines {
    /// A reader with `options` (columns, delimiter, decimal comma, pen).
    pub fn new(options: &CsvOptions) -> Self {
        CsvLines {
            options: options.clone(),
            reader: None,
            line: 0,
            blank: false,
            open: false,
            run: Vec::new(),
            last_time: None,
        }
    }

    /// The header name of the time column, once the layout is known and has one.
    pub fn time_column(&self) -> Option<&str> {
        self.reader.as_ref()?.time_column()
    }

    /// Lines read so far.
    pub fn lines(&self) -> usize {
        self.line
    }

    /// Whether the layout is known: the first line that is not blank or a comment (a header,
    /// or the first sample) has been read.
    pub fn has_layout(&self) -> bool {
        self.reader.as_ref().is_some_and(Reader::has_layout)
    }

    /// Reads the next line (its line end may be left on): the samples and stroke ends it
    /// completes. An error names the line; the line is then skipped, and reading may go on.
    pub fn push(&mut self, text: &str) -> Result<Vec<LineEvent>> {
        self.line += 1;
        let line = self.line;
        let mut text = text.trim_end_matches(['\n', '\r']);
        if line == 1 {
            text = text.strip_prefix('\u{feff}').unwrap_or(text);
        }
        let trimmed = text.trim();
        if trimmed.is_empty() {
            self.blank = true;
            return Ok(if self.open {
                self.end_stroke()?
            } else {
                Vec::new()
            });
        }
        if trimmed.starts_with('#') {
            return Ok(Vec::new());
        }
        if self.reader.is_none() {
            let delimiter = match self.options.delimiter {
                Some(c) => Delimiter::named(c)?,
                None => Delimiter::detect(trimmed),
            };
            self.reader = Some(Reader::new(&self.options, delimiter));
        }
        let reader = self.reader.as_mut().ok_or_else(|| internal(line))?;
        let fields = split(trimmed, reader.delimiter(), line)?;
        let record = Record {
            line,
            blank_before: std::mem::take(&mut self.blank),
            fields,
        };
        let said = match reader.record(record) {
            Ok(said) => said,
            Err(e) => {
                // A bad first line leaves the layout unknown: the next line is read as first.
                if self.reader.as_ref().is_some_and(|r| !r.has_layout()) {
                    self.reader = None;
                }
                return Err(e);
            }
        };
        match said {
            Said::Nothing => Ok(Vec::new()),
            Said::PenUp if self.open => self.end_stroke(),
            Said::PenUp => Ok(Vec::new()),
            Said::Sample { sample, new_stroke } => {
                let mut out = Vec::new();
                if new_stroke && self.open {
                    out.extend(self.end_stroke()?);
                }
                out.extend(self.sample(sample, line)?);
                Ok(out)
            }
        }
    }

    /// The end of the input: the samples still held and the last stroke's end.
    pub fn finish(&mut self) -> Result<Vec<LineEvent>> {
        if self.open {
            self.end_stroke()
        } else {
            Ok(Vec::new())
        }
    }

    /// A sample read at `line`: handed on at once without a time, else when the next time is
    /// known.
    fn sample(&mut self, sample: LineSample, line: usize) -> Result<Vec<LineEvent>> {
        self.open = true;
        let Some(t) = sample.time else {
            return Ok(vec![LineEvent::Sample { sample, line }]);
        };
        let held = self.run.last().and_then(|(s, _)| s.time).or(self.last_time);
        if let Some(previous) = held
            && t < previous
        {
            let message = format!("time {t} goes backwards (previous {previous})");
            return Err(self.time_error(line, message));
        }
        let mut out = Vec::new();
        if self
            .run
            .first()
            .and_then(|(s, _)| s.time)
            .is_some_and(|t0| t > t0)
        {
            out = self.release(Some(t))?;
        }
        self.run.push((sample, line));
        Ok(out)
    }

    /// Hands on the run of samples stamped alike, spread evenly up to `next` (the next stamp),
    /// or over the interval before them at a stroke's end.
    fn release(&mut self, next: Option<f64>) -> Result<Vec<LineEvent>> {
        let run = std::mem::take(&mut self.run);
        let Some(t0) = run.first().and_then(|(s, _)| s.time) else {
            return Ok(Vec::new());
        };
        let r = run.len() as f64;
        let step = match (next, self.last_time) {
            _ if run.len() == 1 => 0.0,
            (Some(next), _) => (next - t0) / r,
            (None, Some(before)) => (t0 - before) / r,
            (None, None) => {
                let line = run[0].1;
                return Err(self.time_error(
                    line,
                    format!("every time stamp of the stroke is {t0}: the times say nothing"),
                ));
            }
        };
        let out = run
            .into_iter()
            .enumerate()
            .map(|(k, (mut sample, line))| {
                let t = t0 + k as f64 * step;
                sample.time = Some(t);
                self.last_time = Some(t);
                LineEvent::Sample { sample, line }
            })
            .collect();
        Ok(out)
    }

    fn end_stroke(&mut self) -> Result<Vec<LineEvent>> {
        let released = self.release(None);
        self.open = false;
        self.last_time = None;
        let mut out = released?;
        out.push(LineEvent::StrokeEnd);
        Ok(out)
    }

    fn time_error(&self, line: usize, message: String) -> Error {
        match &self.reader {
            Some(r) => r.time_error(line, message),
            None => Error::Csv {
                line,
                column: 0,
                name: None,
                message,
            },
        }
    }
}

fn internal(line: usize) -> Error {
    Error::Csv {
        line,
        column: 0,
        name: None,
        message: "no reader".into(),
    }
}

/// The fields of one line, trimmed and unquoted.
fn split(line: &str, delimiter: Delimiter, number: usize) -> Result<Vec<String>> {
    match delimiter {
        Delimiter::Whitespace => Ok(line.split_whitespace().map(str::to_string).collect()),
        // Without quotes a line's fields are what lies between its delimiters, as the CSV
        // reader would find them; building a reader per line would cost more than the reading.
        Delimiter::Byte(b) if b.is_ascii() && !line.contains('"') => Ok(line
            .split(char::from(b))
            .map(|f| f.trim().to_string())
            .collect()),
        Delimiter::Byte(b) => {
            let mut reader = csv::ReaderBuilder::new()
                .has_headers(false)
                .flexible(true)
                .delimiter(b)
                .from_reader(line.as_bytes());
            let mut record = csv::StringRecord::new();
            match reader.read_record(&mut record) {
                Ok(_) => Ok(record.iter().map(|f| f.trim().to_string()).collect()),
                Err(e) => Err(Error::Csv {
                    line: number,
                    column: 0,
                    name: None,
                    message: e.to_string(),
                }),
            }
        }
    }
}

/// One line of a JSON-lines stream: an array of 2 to 64 numbers (a sample's coordinates), or
/// an empty array or `null` (the stroke ends); blank lines end strokes too.
///
/// ```
/// use decomp_io::json_line;
/// assert_eq!(json_line("[1, 2.5]", 1)?, Some(vec![1.0, 2.5]));
/// assert_eq!(json_line("[]", 2)?, None);
/// assert!(json_line("[1, \"a\"]", 3).is_err());
/// # Ok::<(), decomp_io::Error>(())
/// ```
pub fn json_line(text: &str, line: usize) -> Result<Option<Vec<f64>>> {
    let err = |message: String| Error::Json {
        line,
        column: 0,
        message,
    };
    let text = text.trim().trim_start_matches('\u{feff}');
    if text.is_empty() || text == "null" {
        return Ok(None);
    }
    // The common line, an array of numbers, read without a JSON tree; anything else is read
    // again as a tree to say what is wrong with it.
    let coords = match serde_json::from_str::<Vec<f64>>(text) {
        Ok(coords) => coords,
        Err(_) => json_tree_coordinates(text, line)?,
    };
    if coords.is_empty() {
        return Ok(None);
    }
    if !(2..=decomp_core::MAX_DIM).contains(&coords.len()) {
        return Err(err(format!(
            "{} coordinates; a sample has 2 to {}",
            coords.len(),
            decomp_core::MAX_DIM
        )));
    }
    Ok(Some(coords))
}

/// The coordinates of a JSON line that is not a plain array of numbers, or what is wrong with it.
fn json_tree_coordinates(text: &str, line: usize) -> Result<Vec<f64>> {
    let err = |message: String| Error::Json {
        line,
        column: 0,
        message,
    };
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| Error::Json {
        line,
        column: e.column(),
        message: {
            let m = e.to_string();
            let what = m
                .rsplit_once(" at line ")
                .map_or(m.as_str(), |(what, _)| what);
            format!("not JSON: {what}")
        },
    })?;
    let Some(items) = value.as_array() else {
        return Err(err("expected an array of coordinates [x, y, ...]".into()));
    };
    items
        .iter()
        .enumerate()
        .map(|(k, v)| {
            v.as_f64()
                .ok_or_else(|| err(format!("coordinate {} is not a number: {v}", k + 1)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_splits_as_the_csv_reader_splits_it() {
        for line in [
            "1, 2 ,3",
            "a,,b",
            "1;2;3",
            " 4 ",
            "x,\"y, z\",w",
            "\"q\"\"r\",1",
        ] {
            for b in [b',', b';'] {
                let fast = split(line, Delimiter::Byte(b), 1).unwrap();
                let mut reader = csv::ReaderBuilder::new()
                    .has_headers(false)
                    .flexible(true)
                    .delimiter(b)
                    .from_reader(line.as_bytes());
                let mut record = csv::StringRecord::new();
                reader.read_record(&mut record).unwrap();
                let slow: Vec<String> = record.iter().map(|f| f.trim().to_string()).collect();
                assert_eq!(fast, slow, "{line:?} split on {:?}", char::from(b));
            }
        }
    }
}
