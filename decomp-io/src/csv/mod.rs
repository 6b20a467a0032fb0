//! Reading trajectories from delimited text (CSV).
//!
//! Accepted input: an optional header naming the columns `x`, `y`, optionally `z`, `t` (or
//! `time`), `stroke`, and an orientation as the four columns `qx`, `qy`, `qz`, `qw` (a pose
//! demonstration; in any order, case-insensitive; other columns are ignored), then one sample per
//! line. Without a header, two columns are `x,y`, three are `x,y,z`, and 4 to 64 are the
//! coordinates of a sample of that many dimensions (a joint-space demonstration); other layouts
//! need a [`ColumnSpec`] (`dims=j1,j2,...` names a joint-space sample's coordinates in order).
//!
//! A header without `x` and `y` whose columns are numbered under one prefix (`t,j1,..,j7`,
//! `time,joint_0,..,joint_6`) reads those columns as the coordinates, ordered by number (1, 2,
//! .. or 0, 1, .., no gaps); numbered columns under two prefixes (positions and velocities)
//! are an error that asks for `dims=`. Lines starting with `#` are skipped; a UTF-8 byte-order mark and CRLF
//! line ends are accepted.
//!
//! The delimiter is taken from the first line that is not blank or a comment: a tab if it has
//! one, else `;`, else `,`, else runs of white space. Fields may be quoted (`"0.5"`), as
//! spreadsheets write them; with `;` or tab delimiters a decimal comma (`0,5`, as spreadsheets in
//! many locales write numbers) reads as a decimal point. Quoted fields are split by the `csv`
//! crate; white-space-separated text, which it does not read, by `split_whitespace`.
//!
//! Times (a `t` column) must never decrease. Repeated stamps, which loggers write when they
//! sample faster than their clock ticks, are spread evenly over the interval to the next stamp
//! (every sample kept, so sample indices stay those of the file); a time that goes backwards is
//! an error naming its line.
//!
//! A file may hold several strokes (pen-down movements): a new stroke starts where the `stroke`
//! column changes value, or after one or more blank lines between samples. [`read_strokes`]
//! returns them in order; [`read_trajectory`] accepts one stroke only. With a pen column
//! ([`CsvOptions::pen`]: a tablet's pen-down flag or pressure) only the samples with the pen down
//! are read, and a stroke ends wherever the pen lifts; sample indices then count the samples
//! read.

use decomp_core::{Orientations, Trajectory, Vec3};

use crate::demonstration::Piece;
use crate::{Column, ColumnSpec, Error, Result};

mod layout;
mod reader;

use layout::Columns;

pub use reader::LineSample;
pub(crate) use reader::{Reader, Said};

/// What to force when reading delimited text, instead of detecting it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CsvOptions {
    /// Which columns hold what (default: the header's names, or 2-3 unnamed columns).
    pub columns: Option<ColumnSpec>,
    /// The delimiter: `,`, `;`, `\t`, or ` ` for runs of white space (default: detected from
    /// the first line).
    pub delimiter: Option<char>,
    /// Whether `0,5` is a number (default: with `;` and tab delimiters, and for quoted fields
    /// never with `,`; `Some(true)` reads a quoted `"0,5"` under `,` too, `Some(false)` never).
    pub decimal_comma: Option<bool>,
    /// A pen column (a tablet's pen-down flag or pressure): only samples whose value exceeds
    /// `pen_threshold` are kept, and a stroke ends wherever the pen lifts.
    pub pen: Option<Column>,
    /// The pen is down where the pen column is above this (default 0: any positive value).
    pub pen_threshold: f64,
}

/// How the fields of a line are separated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Delimiter {
    /// One byte: `,`, `;` or a tab.
    Byte(u8),
    /// Runs of white space.
    Whitespace,
}

impl Delimiter {
    /// The delimiter of a file whose first line is `line`.
    pub(crate) fn detect(line: &str) -> Self {
        [b'\t', b';', b',']
            .into_iter()
            .find(|&b| line.as_bytes().contains(&b))
            .map_or(Delimiter::Whitespace, Delimiter::Byte)
    }

    /// The delimiter a user named.
    pub(crate) fn named(c: char) -> Result<Self> {
        match c {
            ',' | ';' | '\t' => Ok(Delimiter::Byte(c as u8)),
            ' ' => Ok(Delimiter::Whitespace),
            other => Err(Error::Csv {
                line: 0,
                column: 0,
                name: None,
                message: format!(
                    "the delimiter must be `,`, `;`, a tab or white space, got {other:?}"
                ),
            }),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Delimiter::Byte(b'\t') => "tabs",
            Delimiter::Byte(b';') => "`;`",
            Delimiter::Byte(_) => "`,`",
            Delimiter::Whitespace => "spaces",
        }
    }
}

/// One line of samples (or the header): its 1-based line, whether blank lines came before it
/// (since the previous record), and its fields, trimmed and unquoted.
pub(crate) struct Record {
    pub(crate) line: usize,
    pub(crate) blank_before: bool,
    pub(crate) fields: Vec<String>,
}

/// Every record of `text` (blank lines and `#` comments left out), split by `delimiter`, one at
/// a time: by one `csv` reader over the whole text for byte delimiters, by `split_whitespace`
/// otherwise (no crate splits on runs of white space).
enum Records<'t> {
    Whitespace {
        lines: std::iter::Enumerate<std::str::Lines<'t>>,
    },
    Csv {
        text: &'t str,
        reader: csv::Reader<&'t [u8]>,
        record: csv::StringRecord,
        done: bool,
    },
}

impl<'t> Records<'t> {
    fn new(text: &'t str, delimiter: Delimiter) -> Self {
        match delimiter {
            Delimiter::Whitespace => Records::Whitespace {
                lines: text.lines().enumerate(),
            },
            Delimiter::Byte(b) => Records::Csv {
                text,
                reader: csv::ReaderBuilder::new()
                    .has_headers(false)
                    .flexible(true)
                    .delimiter(b)
                    .comment(Some(b'#'))
                    .from_reader(text.as_bytes()),
                record: csv::StringRecord::new(),
                done: false,
            },
        }
    }
}

impl Iterator for Records<'_> {
    type Item = Result<Record>;

    fn next(&mut self) -> Option<Result<Record>> {
        let mut blank = false;
        match self {
            Records::Whitespace { lines } => {
                for (i, raw) in lines.by_ref() {
                    let line = raw.trim();
                    if line.is_empty() {
                        blank = true;
                    } else if !line.starts_with('#') {
                        return Some(Ok(Record {
                            line: i + 1,
                            blank_before: blank,
                            fields: line.split_whitespace().map(str::to_string).collect(),
                        }));
                    }
                }
                None
            }
            Records::Csv {
                text,
                reader,
                record,
                done,
            } => loop {
                if *done {
                    return None;
                }
                match reader.read_record(record) {
                    Ok(true) => {}
                    Ok(false) => {
                        *done = true;
                        return None;
                    }
                    Err(e) => {
                        *done = true;
                        return Some(Err(Error::Csv {
                            line: e.position().map_or(0, csv::Position::line) as usize,
                            column: 0,
                            name: None,
                            message: e.to_string(),
                        }));
                    }
                }
                // The reader skips empty lines and comments silently, and a record's position
                // is where the reading started: find the record's own line, noting blank lines
                // on the way.
                let (line, skipped_blank) = match record.position() {
                    Some(p) => locate(text, p.byte() as usize, p.line() as usize),
                    None => (0, false),
                };
                blank |= skipped_blank;
                // Fields are trimmed here, as `str::trim` trims (the reader's own trimming,
                // which does the same, builds a new record per line).
                if record.len() == 1 && record[0].trim().is_empty() {
                    // A line of white space only.
                    blank = true;
                    continue;
                }
                if record.get(0).is_some_and(|f| f.trim().starts_with('#')) {
                    // A comment after leading white space (the reader takes `#` in the first
                    // column only).
                    continue;
                }
                return Some(Ok(Record {
                    line,
                    blank_before: blank,
                    fields: record.iter().map(|f| f.trim().to_string()).collect(),
                }));
            },
        }
    }
}

/// From byte `at`, on line `line`, past blank and comment lines: the line the next record starts
/// on, and whether a blank line was passed.
fn locate(text: &str, at: usize, mut line: usize) -> (usize, bool) {
    let mut blank = false;
    let mut rest = text.get(at..).unwrap_or("");
    // The reader ends a record at the `\r` of a CRLF, so the `\n` is still ahead: the end of
    // that line, not a blank one.
    if at > 0 && text.as_bytes()[at - 1] == b'\r' && rest.starts_with('\n') {
        rest = &rest[1..];
        line += 1;
    }
    for raw in rest.split_inclusive('\n') {
        let content = raw.trim();
        if content.is_empty() && raw.ends_with('\n') {
            blank = true;
        } else if !content.starts_with('#') {
            break;
        }
        line += 1;
    }
    (line, blank)
}

/// A stroke being read: its samples, time stamps and where it started.
struct Builder {
    points: Vec<Vec3>,
    /// The samples' coordinates in D >= 4 dimensions, row after row.
    coords: Vec<f64>,
    times: Vec<f64>,
    orientations: Vec<[f64; 4]>,
    first_line: usize,
    last_line: usize,
}

impl Builder {
    /// The stroke, or a dot when it has a single sample.
    fn finish(self, cols: &Columns) -> Result<Piece> {
        if self.points.len() < 2 {
            return Ok(Piece::Dot(self.points[0]));
        }
        let mut traj = match &cols.dims {
            Some(dims) => Trajectory::from_flat(dims.len(), self.coords)?,
            None => Trajectory::new(if cols.z.is_some() { 3 } else { 2 }, self.points)?,
        };
        if cols.q.is_some() {
            // Every quaternion was checked as its line was read.
            traj = traj.with_orientations(Orientations::new(&self.orientations)?)?;
        }
        Ok(if cols.t.is_some() {
            let mut times = self.times;
            spread_repeated(&mut times).map_err(|message| Error::Csv {
                line: self.first_line,
                column: 0,
                name: None,
                message,
            })?;
            Piece::Stroke(traj.with_times(times)?)
        } else {
            Piece::Stroke(traj)
        })
    }
}

/// Spreads runs of repeated time stamps (loggers that stamp faster than their clock ticks write
/// them) evenly over the interval to the next stamp: a run of r samples stamped t, followed by
/// a sample stamped t', becomes t, t + (t' - t) / r, ..., t + (r - 1) (t' - t) / r. A run at the
/// end of the stroke is spread over the interval before it. Every sample is kept, so sample
/// indices stay those of the file. `times` must never decrease; an error when every stamp is
/// the same (the time says nothing then).
pub(crate) fn spread_repeated(times: &mut [f64]) -> std::result::Result<(), String> {
    let n = times.len();
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && times[j] == times[i] {
            j += 1;
        }
        let run = j - i;
        if run > 1 {
            let t = times[i];
            let step = if j < n {
                (times[j] - t) / run as f64
            } else if i > 0 {
                (t - times[i - 1]) / run as f64
            } else {
                return Err(format!("every time stamp is {t}: the times say nothing"));
            };
            for (k, v) in times[i..j].iter_mut().enumerate() {
                *v = t + k as f64 * step;
            }
        }
        i = j;
    }
    Ok(())
}

/// Reads every stroke of CSV text (see the [module docs](crate::csv)); `columns` overrides the
/// header. Errors name the 1-based line and field of the first problem.
///
/// ```
/// use decomp_io::read_strokes;
/// let text = "x,y\n0,0\n1,1\n2,0\n\n5,5\n6,5\n";
/// let strokes = read_strokes(text, None)?;
/// assert_eq!(strokes.iter().map(|s| s.len()).collect::<Vec<_>>(), vec![3, 2]);
/// let text = "stroke,x,y\n1,0,0\n1,1,1\n2,4,4\n2,5,5\n";
/// assert_eq!(read_strokes(text, None)?.len(), 2);
/// // A spreadsheet's export in a comma-decimal locale, with a byte-order mark.
/// let text = "\u{feff}x;y\r\n\"0,5\";1\r\n1,5;2\r\n";
/// assert_eq!(read_strokes(text, None)?[0].point(0).x, 0.5);
/// # Ok::<(), decomp_io::Error>(())
/// ```
pub fn read_strokes(text: &str, columns: Option<&ColumnSpec>) -> Result<Vec<Trajectory>> {
    read_strokes_with(
        text,
        &CsvOptions {
            columns: columns.cloned(),
            ..CsvOptions::default()
        },
    )
}

/// [`read_strokes`] with the delimiter or the decimal comma forced ([`CsvOptions`]).
///
/// ```
/// use decomp_io::csv::{CsvOptions, read_strokes_with};
/// // Quoted decimal commas in a comma-separated file: numbers only when told.
/// let text = "x,y\n\"0,5\",\"1,0\"\n\"2,5\",\"3,0\"\n";
/// assert!(read_strokes_with(text, &CsvOptions::default()).is_err());
/// let forced = CsvOptions { decimal_comma: Some(true), ..CsvOptions::default() };
/// assert_eq!(read_strokes_with(text, &forced)?[0].point(1).x, 2.5);
/// # Ok::<(), decomp_io::Error>(())
/// ```
pub fn read_strokes_with(text: &str, options: &CsvOptions) -> Result<Vec<Trajectory>> {
    Ok(strokes_only(read_pieces(text, options)?)?
        .into_iter()
        .map(|(t, _)| t)
        .collect())
}

/// The strokes of `pieces`, or the error of the first single-sample stroke.
fn strokes_only(pieces: Vec<(Piece, usize)>) -> Result<Vec<(Trajectory, usize)>> {
    pieces
        .into_iter()
        .map(|(p, line)| match p {
            Piece::Stroke(t) => Ok((t, line)),
            Piece::Dot(_) => Err(Error::Csv {
                line,
                column: 0,
                name: None,
                message: format!(
                    "a trajectory needs at least 2 samples, found 1 (stroke starting at line {line})"
                ),
            }),
        })
        .collect()
}

/// The strokes and dots of an input, each with the line it starts on.
pub(crate) type Pieces = Vec<(Piece, usize)>;

/// The strokes and single samples, with the line each starts on.
pub(crate) fn read_pieces(text: &str, options: &CsvOptions) -> Result<Pieces> {
    Ok(read_pieces_and_time_column(text, options)?.0)
}

/// [`read_pieces`], the header name of the time column when there is one (which may say the
/// stamps' unit, [`crate::TimeUnit::from_column_name`]), and a note of the columns read when a
/// rule chose them (pose fields, numbered joints, a stamp in two columns).
pub(crate) fn read_pieces_and_time_column(
    text: &str,
    options: &CsvOptions,
) -> Result<(Pieces, Option<String>, Option<String>)> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut strokes = Vec::new();
    let mut current: Option<Builder> = None;
    let Some(first) = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
    else {
        return Err(Error::Csv {
            line: 1,
            column: 0,
            name: None,
            message: "no samples: the input is empty".into(),
        });
    };
    let delimiter = match options.delimiter {
        Some(c) => Delimiter::named(c)?,
        None => Delimiter::detect(first),
    };
    let mut reader = Reader::new(options, delimiter);
    for record in Records::new(text, delimiter) {
        let record = record?;
        let line_no = record.line;
        let Said::Sample { sample, new_stroke } = reader.record(record)? else {
            continue;
        };
        let Some(l) = &reader.layout else { continue };
        let c = &l.columns;
        if new_stroke && let Some(b) = current.take() {
            let first = b.first_line;
            strokes.push((b.finish(c)?, first));
        }
        let b = current.get_or_insert_with(|| Builder {
            points: Vec::new(),
            coords: Vec::new(),
            times: Vec::new(),
            orientations: Vec::new(),
            first_line: line_no,
            last_line: line_no,
        });
        b.last_line = line_no;
        let p = &sample.coords;
        b.points
            .push(Vec3::new(p[0], p[1], p.get(2).copied().unwrap_or(0.0)));
        if c.dims.is_some() {
            b.coords.extend_from_slice(p);
        }
        if let Some(q) = sample.orientation {
            b.orientations.push(q);
        }
        if let Some(t) = sample.time {
            if let Some(&prev) = b.times.last()
                && t < prev
            {
                return Err(reader.time_error(
                    line_no,
                    format!("time {t} goes backwards (previous {prev})"),
                ));
            }
            b.times.push(t);
        }
    }
    let empty = |line, message: &str| Error::Csv {
        line,
        column: 0,
        name: None,
        message: message.into(),
    };
    match (reader.layout, current) {
        (Some(l), Some(b)) => {
            let first = b.first_line;
            strokes.push((b.finish(&l.columns)?, first));
            let time_column = l
                .columns
                .t
                .and_then(|k| l.header.as_ref().and_then(|h| h.get(k).cloned()));
            Ok((strokes, time_column, l.note()))
        }
        (Some(_), None) if reader.pen_up > 0 => Err(empty(
            reader.header_line,
            &format!(
                "no pen-down samples: all {} have the pen column at or below {}",
                reader.pen_up, options.pen_threshold
            ),
        )),
        (Some(_), None) => Err(empty(
            reader.header_line,
            "a trajectory needs at least 2 samples, found 0 after the header",
        )),
        _ => Err(empty(1, "no samples: the input is empty")),
    }
}

/// Parses a one-stroke trajectory from CSV text (see the [module docs](crate::csv) for the
/// format; [`read_strokes`] reads several strokes). Errors name the 1-based line and field of
/// the first problem.
///
/// ```
/// use decomp_io::read_trajectory;
/// let t = read_trajectory("x,y,t\n0,0,0\n1,2,0.5\n2,0,1.5\n")?;
/// assert_eq!((t.len(), t.dim()), (3, 2));
/// assert_eq!(t.time(2), 1.5);
/// let bad = read_trajectory("x,y\n0,0\n1,oops\n").unwrap_err();
/// assert_eq!(bad.to_string(), "line 3, column 2 (y): `oops` is not a number");
/// # Ok::<(), decomp_io::Error>(())
/// ```
pub fn read_trajectory(text: &str) -> Result<Trajectory> {
    let mut strokes = strokes_only(read_pieces(text, &CsvOptions::default())?)?;
    if let Some(&(_, line)) = strokes.get(1) {
        return Err(Error::Csv {
            line,
            column: 0,
            name: None,
            message: format!(
                "a second stroke starts here (of {}; a blank line or a new stroke value \
                 separates them); read several strokes with read_strokes",
                strokes.len()
            ),
        });
    }
    Ok(strokes.remove(0).0)
}

/// `traj` as CSV text: a header `x,y[,z][,t][,qx,qy,qz,qw]` (`t` when it has time stamps, the
/// quaternion when it has orientations) and one sample per line, numbers written so that they
/// read back exactly.
///
/// ```
/// use decomp_core::Trajectory;
/// use decomp_io::{read_trajectory, write_csv};
/// let t = Trajectory::from_xy(&[[0.0, 0.1], [1.0 / 3.0, 2.0]])?;
/// assert_eq!(read_trajectory(&write_csv(&t))?, t);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_csv(traj: &Trajectory) -> String {
    let dim = traj.dim();
    let timed = traj.times().is_some();
    let mut out = if traj.is_wide() {
        (1..=dim)
            .map(|k| format!("x{k}"))
            .collect::<Vec<_>>()
            .join(",")
    } else {
        ["x", "y", "z"][..dim].join(",")
    };
    out.push_str(if timed { ",t" } else { "" });
    let orientations = traj.orientations();
    if orientations.is_some() {
        out.push_str(",qx,qy,qz,qw");
    }
    out.push('\n');
    for k in 0..traj.len() {
        let fields: Vec<String> = traj.sample(k).iter().map(f64::to_string).collect();
        out.push_str(&fields.join(","));
        if timed {
            out.push_str(&format!(",{}", traj.time(k)));
        }
        if let Some(o) = orientations {
            for x in o.get(k) {
                out.push_str(&format!(",{x}"));
            }
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_strokes_and_named_columns() {
        let text = "# a comment\ntime,px,py,stroke\n0,0,0,a\n1,1,0,a\n2,2,1,b\n3,3,1,b\n";
        let spec = ColumnSpec::parse("x=px,y=py,t=time,stroke=stroke").unwrap();
        let s = read_strokes(text, Some(&spec)).unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[1].time(0), 2.0);
        assert!(
            read_strokes(text, None)
                .unwrap_err()
                .to_string()
                .contains("`time`, `px`")
        );
    }

    #[test]
    fn reads_orientations_by_name_and_refuses_broken_ones() {
        let text =
            "T,QW,x,qx,y,qz,qy\n0,1,0,0,0,0,0\n1,0.7071068,1,0,0,0.7071068,0\n2,0,2,0,0,-1,0\n";
        let t = read_trajectory(text).unwrap();
        let o = t.orientations().unwrap();
        assert_eq!(o.len(), 3);
        assert!((o.angle(0, 2) - std::f64::consts::PI).abs() < 1e-6);
        // The sign of the last sample was flipped to follow its neighbour.
        assert!(o.get(2)[2] > 0.0);
        assert_eq!(read_trajectory(&write_csv(&t)).unwrap(), t);
        let partial = read_trajectory("x,y,qx,qw\n0,0,0,1\n1,0,0,1\n").unwrap_err();
        assert!(
            partial.to_string().contains("lacks `qy`, `qz`"),
            "{partial}"
        );
        let zero = read_trajectory("x,y,qx,qy,qz,qw\n0,0,0,0,0,1\n1,0,0,0,0,0\n").unwrap_err();
        assert!(
            zero.to_string()
                .starts_with("line 3, column 6 (qw): the orientation (0, 0, 0, 0)"),
            "{zero}"
        );
        let spec = ColumnSpec::parse("x=1,y=2,qw=3,qx=4,qy=5,qz=6").unwrap();
        let s = read_strokes("0,0,1,0,0,0\n1,1,1,0,0,0\n", Some(&spec)).unwrap();
        assert_eq!(s[0].orientations().unwrap().get(1), [0.0, 0.0, 0.0, 1.0]);
        assert!(ColumnSpec::parse("x=1,y=2,qw=3").is_err());
    }

    #[test]
    fn reads_headers_and_headerless() {
        assert_eq!(read_trajectory("0 0\n1 1\n2 0\n").unwrap().len(), 3);
        assert_eq!(read_trajectory("0\t0\t0\n1\t1\t1\n").unwrap().dim(), 3);
        assert_eq!(read_trajectory("X,Y\n0,0\n1,1\n").unwrap().len(), 2);
        // Four to 64 numbers a line: the coordinates of a sample of that dimension.
        let t = read_trajectory("1,2,3,4\n5,6,7,8\n").unwrap();
        assert_eq!((t.len(), t.dim()), (2, 4));
        assert_eq!(t.sample(1), &[5.0, 6.0, 7.0, 8.0]);
        let wide: String = (0..2)
            .map(|k| vec![k.to_string(); 65].join(",") + "\n")
            .collect();
        let e = read_trajectory(&wide).unwrap_err().to_string();
        assert!(e.contains("65 columns without a header"), "{e}");
    }

    #[test]
    fn reads_joint_space_samples_by_header_rule_and_by_dims() {
        // The header rule: t and the numbered columns j1..j7, in any order of the file.
        let text = "t,j2,j1,j3,j4,j5,j6,j7\n0,2,1,3,4,5,6,7\n0.5,2.5,1.5,3,4,5,6,7\n";
        let t = read_trajectory(text).unwrap();
        assert_eq!((t.len(), t.dim()), (2, 7));
        assert_eq!(t.sample(1), &[1.5, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0]);
        assert_eq!(t.time(1), 0.5);
        // Numbered from 0, with separators (a ROS-style export).
        let ros = "time,joint_0,joint_1,joint_2,joint_3\n0,1,2,3,4\n1,2,3,4,5\n";
        assert_eq!(
            read_trajectory(ros).unwrap().sample(0),
            &[1.0, 2.0, 3.0, 4.0]
        );
        // Positions and velocities: the file does not say which are the coordinates.
        let two = "t,p1,p2,p3,p4,v1,v2,v3,v4\n0,1,2,3,4,0,0,0,0\n1,2,3,4,5,1,1,1,1\n";
        let e = read_trajectory(two).unwrap_err().to_string();
        assert!(
            e.contains("numbered columns of 2 kinds") && e.contains("dims="),
            "{e}"
        );
        let options = CsvOptions {
            columns: Some(ColumnSpec::parse("dims=p1,p2,p3,p4,t=t").unwrap()),
            ..CsvOptions::default()
        };
        let t = read_strokes_with(two, &options).unwrap().remove(0);
        assert_eq!(t.sample(1), &[2.0, 3.0, 4.0, 5.0]);
        assert_eq!(t.time(1), 1.0);
        // A gap in the numbers.
        let gap = "j1,j2,j4,j5\n0,0,0,0\n1,1,1,1\n";
        let e = read_trajectory(gap).unwrap_err().to_string();
        assert!(e.contains("without gaps"), "{e}");
        // NaN and ragged lines name their line.
        let e = read_trajectory("1,2,3,4\n5,NaN,7,8\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("line 2, column 2"), "{e}");
        // Written and read back.
        let t = read_trajectory("1,2,3,4,5\n5,6,7,8,9.25\n").unwrap();
        assert_eq!(read_trajectory(&write_csv(&t)).unwrap(), t);
    }

    #[test]
    fn reads_quoted_fields_and_spreadsheet_locales() {
        let t = read_trajectory("\"x\",\"y\"\n\"0\",\"1\"\n\"2\",\"3\"\n").unwrap();
        assert_eq!(t.point(1), Vec3::new(2.0, 3.0, 0.0));
        let t = read_trajectory("\u{feff}X;Y\r\n0,5;1\r\n1,5;\"2,25\"\r\n").unwrap();
        assert_eq!(t.point(1), Vec3::new(1.5, 2.25, 0.0));
        // With commas as delimiters a quoted decimal comma is not a number.
        let e = read_trajectory("x,y\n\"0,5\",1\n1,2\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("`0,5` is not a number"), "{e}");
    }

    #[test]
    fn reports_line_and_field() {
        let e = read_trajectory("x,y\n0,0\n1,2,3\n")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "line 3: 3 fields, expected 2 (separated by `,`)");
        let e = read_trajectory("x,y,t\n0,0,1\n1,1,0\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("line 3, column 3 (t): time 0 goes backwards"),
            "{e}"
        );
        let e = read_trajectory("x,y\n0,0\n").unwrap_err().to_string();
        assert!(e.contains("at least 2 samples, found 1"), "{e}");
        let e = read_trajectory("").unwrap_err().to_string();
        assert!(e.contains("empty"), "{e}");
        let e = read_trajectory("x,y\n0,0\n1,1\n\n2,2\n3,3\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("line 5: a second stroke"), "{e}");
        // Line ends of either kind, comments and blank lines counted alike.
        for end in ["\n", "\r\n"] {
            let text = [
                "x,y",
                "# c",
                "0,0",
                "  # indented",
                "1,1",
                "",
                "2,2",
                "3,oops",
            ]
            .join(end);
            let e = read_strokes(&text, None).unwrap_err().to_string();
            assert_eq!(e, "line 8, column 2 (y): `oops` is not a number", "{end:?}");
            let ok = text.replace("oops", "3");
            assert_eq!(read_strokes(&ok, None).unwrap().len(), 2, "{end:?}");
        }
    }

    proptest::proptest! {
        /// Any text reads as strokes or gives a message; no panic.
        #[test]
        fn reader_never_panics(text in "[0-9a-z.,;\"\t \n#-]{0,80}") {
            if let Ok(strokes) = read_strokes(&text, None) {
                proptest::prop_assert!(strokes.iter().all(|s| s.len() >= 2));
            }
        }

        /// Written trajectories read back exactly.
        #[test]
        fn write_then_read(points in proptest::collection::vec((-1e6f64..1e6, -1e6f64..1e6), 2..20)) {
            let pts: Vec<[f64; 2]> = points.iter().map(|&(x, y)| [x, y]).collect();
            let t = Trajectory::from_xy(&pts).unwrap();
            proptest::prop_assert_eq!(read_trajectory(&write_csv(&t)).unwrap(), t);
        }
    }
}
