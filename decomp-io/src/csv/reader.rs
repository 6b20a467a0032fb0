//! The record reader every CSV input goes through, a file's ([`super::read_pieces`]) or a
//! stream's ([`crate::CsvLines`]): the layout from the first record, then each record's
//! sample, and where strokes end.

use super::layout::{Layout, number, pen_column, resolve};
use super::{CsvOptions, Delimiter, Record};
use crate::{Error, Result};

/// One sample of a line: its coordinates (2 to 64), time stamp and orientation as read.
#[derive(Debug, Clone, PartialEq)]
pub struct LineSample {
    /// The coordinates: x, y (z) or the D columns of a joint-space sample.
    pub coords: Vec<f64>,
    /// The `t` column's value.
    pub time: Option<f64>,
    /// The orientation `[x, y, z, w]` (the `qx, qy, qz, qw` columns).
    pub orientation: Option<[f64; 4]>,
}

/// What a record said.
pub(crate) enum Said {
    /// A header.
    Nothing,
    /// A sample left out with the pen up: the stroke ends.
    PenUp,
    /// A sample; `new_stroke` when a stroke ended before it.
    Sample {
        sample: LineSample,
        new_stroke: bool,
    },
}

/// The reading state of a CSV input, record after record: the layout (delimiter, header,
/// columns) from the first record, and where strokes end. Files ([`read_pieces`]) and streams
/// ([`CsvLines`]) read through it, so both read a line alike.
pub(crate) struct Reader {
    options: CsvOptions,
    delimiter: Delimiter,
    pub(super) layout: Option<Layout>,
    pen: Option<usize>,
    stroke_value: Option<String>,
    blank_since_sample: bool,
    any_sample: bool,
    pub(super) header_line: usize,
    pub(super) pen_up: usize,
}

impl Reader {
    pub(crate) fn new(options: &CsvOptions, delimiter: Delimiter) -> Self {
        Reader {
            options: options.clone(),
            delimiter,
            layout: None,
            pen: None,
            stroke_value: None,
            blank_since_sample: false,
            any_sample: false,
            header_line: 1,
            pen_up: 0,
        }
    }

    /// Reads one record.
    pub(crate) fn record(&mut self, record: Record) -> Result<Said> {
        let Record {
            line: line_no,
            blank_before,
            fields: f,
        } = record;
        let delimiter = self.delimiter;
        self.blank_since_sample |= blank_before;
        if self.layout.is_none() {
            let numeric = f
                .iter()
                .all(|s| number(s, delimiter, self.options.decimal_comma).is_some());
            let header = (!numeric).then_some(f.as_slice());
            let columns = resolve(
                line_no,
                self.options.columns.as_ref(),
                header,
                f.len(),
                delimiter,
            )?;
            self.header_line = line_no;
            self.pen = match &self.options.pen {
                None => None,
                Some(col) => Some(pen_column(line_no, col, header, f.len())?),
            };
            self.layout = Some(Layout {
                delimiter,
                decimal_comma: self.options.decimal_comma,
                header: header.map(<[String]>::to_vec),
                columns,
                width: f.len(),
            });
            if !numeric {
                return Ok(Said::Nothing);
            }
        }
        let Some(l) = &self.layout else {
            return Ok(Said::Nothing);
        };
        let c = &l.columns;
        if f.len() != l.width {
            return Err(Error::Csv {
                line: line_no,
                column: 0,
                name: None,
                message: format!(
                    "{} fields, expected {} (separated by {})",
                    f.len(),
                    l.width,
                    delimiter.name()
                ),
            });
        }
        if let Some(k) = self.pen {
            // Pen up: the sample is left out and the stroke ends (a blank line's effect).
            if l.number(line_no, &f, k)? <= self.options.pen_threshold {
                self.pen_up += 1;
                self.blank_since_sample = true;
                return Ok(Said::PenUp);
            }
        }
        let new_stroke = match c.stroke {
            Some(k) => {
                let changed = self.stroke_value.as_ref().is_some_and(|p| *p != f[k]);
                self.stroke_value = Some(f[k].clone());
                changed
            }
            None => self.blank_since_sample && self.any_sample,
        };
        let coords = match &c.dims {
            Some(dims) => dims
                .iter()
                .map(|&k| l.number(line_no, &f, k))
                .collect::<Result<Vec<f64>>>()?,
            None => {
                let mut v = vec![l.number(line_no, &f, c.x)?, l.number(line_no, &f, c.y)?];
                if let Some(k) = c.z {
                    v.push(l.number(line_no, &f, k)?);
                }
                v
            }
        };
        let orientation = match c.q {
            Some(q) => {
                let v = [
                    l.number(line_no, &f, q[0])?,
                    l.number(line_no, &f, q[1])?,
                    l.number(line_no, &f, q[2])?,
                    l.number(line_no, &f, q[3])?,
                ];
                let length = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                if !(length > 1e-12 && length.is_finite()) {
                    return Err(l.error(
                        line_no,
                        q[3],
                        format!(
                            "the orientation ({}, {}, {}, {}) has length {length:e}: not a rotation",
                            v[0], v[1], v[2], v[3]
                        ),
                    ));
                }
                Some(v)
            }
            None => None,
        };
        let time = match (c.t, c.t_nanos) {
            (Some(k), None) => Some(l.number(line_no, &f, k)?),
            (Some(k), Some(n)) => {
                Some(l.number(line_no, &f, k)? + 1e-9 * l.number(line_no, &f, n)?)
            }
            (None, _) => None,
        };
        self.blank_since_sample = false;
        self.any_sample = true;
        Ok(Said::Sample {
            sample: LineSample {
                coords,
                time,
                orientation,
            },
            new_stroke,
        })
    }

    /// The delimiter lines are split by.
    pub(crate) fn delimiter(&self) -> Delimiter {
        self.delimiter
    }

    /// Whether the first record (the header, or the first sample) has been read.
    pub(crate) fn has_layout(&self) -> bool {
        self.layout.is_some()
    }

    /// The header name of the time column, when the layout has a header and a time column.
    pub(crate) fn time_column(&self) -> Option<&str> {
        let l = self.layout.as_ref()?;
        l.header.as_ref()?.get(l.columns.t?).map(String::as_str)
    }

    /// The error at `line`, column `k` (0-based) of the time column, after the layout is known.
    pub(crate) fn time_error(&self, line: usize, message: String) -> Error {
        match &self.layout {
            Some(l) => l.error(line, l.columns.t.unwrap_or(0), message),
            None => Error::Csv {
                line,
                column: 0,
                name: None,
                message,
            },
        }
    }
}
