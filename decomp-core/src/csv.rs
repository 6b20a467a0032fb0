//! Reading trajectories from delimited text (CSV).
//!
//! Accepted input: an optional header naming the columns `x`, `y`, optionally `z`, `t` (or
//! `time`) and `stroke` (in any order, case-insensitive; other columns are ignored), then one
//! sample per line. Fields are separated by commas, or by white space on lines without a comma.
//! Without a header, two columns are `x,y` and three are `x,y,z`; other layouts need a
//! [`ColumnSpec`]. Lines starting with `#` are skipped.
//!
//! A file may hold several strokes (pen-down movements): a new stroke starts where the `stroke`
//! column changes value, or after one or more blank lines between samples. [`read_strokes`]
//! returns them in order; [`Trajectory::from_csv_str`] accepts one stroke only.

use crate::{Error, Result, Trajectory, Vec3};

fn fields(line: &str) -> Vec<(usize, &str)> {
    // (1-based column of the field start, trimmed field)
    let mut out = Vec::new();
    if line.contains(',') {
        let mut start = 0;
        for part in line.split(',') {
            let lead = part.len() - part.trim_start().len();
            out.push((start + lead + 1, part.trim()));
            start += part.len() + 1;
        }
    } else {
        let mut offset = 0;
        for part in line.split_whitespace() {
            let pos = line[offset..].find(part).map_or(offset, |p| p + offset);
            out.push((pos + 1, part));
            offset = pos + part.len();
        }
    }
    out
}

/// One column of a [`ColumnSpec`]: a header name or a 1-based position.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Column {
    /// The column whose header is this name (case-insensitive).
    Name(String),
    /// The column at this 1-based position (works with or without a header).
    Position(usize),
}

impl Column {
    fn parse(s: &str) -> Self {
        match s.parse::<usize>() {
            Ok(k) if k > 0 => Column::Position(k),
            _ => Column::Name(s.to_string()),
        }
    }
}

/// Which columns hold x, y and optionally z, the time stamp and the stroke.
///
/// ```
/// use decomp_core::csv::{Column, ColumnSpec};
/// let spec = ColumnSpec::parse("x=px,y=py,t=3")?;
/// assert_eq!(spec.x, Column::Name("px".into()));
/// assert_eq!(spec.t, Some(Column::Position(3)));
/// assert!(ColumnSpec::parse("y=2").is_err()); // x is required
/// # Ok::<(), decomp_core::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ColumnSpec {
    /// The x column.
    pub x: Column,
    /// The y column.
    pub y: Column,
    /// The z column (3D input).
    pub z: Option<Column>,
    /// The time-stamp column.
    pub t: Option<Column>,
    /// The stroke column: consecutive samples with the same value form one stroke.
    pub stroke: Option<Column>,
}

impl ColumnSpec {
    /// Parses `x=COL,y=COL[,z=COL][,t=COL][,stroke=COL]`, where COL is a header name or a
    /// 1-based column position.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = |message: String| Error::InvalidOption {
            name: "columns",
            message,
        };
        let (mut x, mut y, mut z, mut t, mut stroke) = (None, None, None, None, None);
        for part in spec.split(',') {
            let (key, value) = part
                .split_once('=')
                .ok_or_else(|| bad(format!("`{part}` is not KEY=COLUMN")))?;
            let value = value.trim();
            if value.is_empty() {
                return Err(bad(format!("`{part}` names no column")));
            }
            let slot = match key.trim().to_ascii_lowercase().as_str() {
                "x" => &mut x,
                "y" => &mut y,
                "z" => &mut z,
                "t" | "time" => &mut t,
                "stroke" => &mut stroke,
                other => {
                    return Err(bad(format!(
                        "unknown key `{other}` (expected x, y, z, t or stroke)"
                    )));
                }
            };
            *slot = Some(Column::parse(value));
        }
        Ok(ColumnSpec {
            x: x.ok_or_else(|| bad("no x column given (x=NAME or x=POSITION)".into()))?,
            y: y.ok_or_else(|| bad("no y column given (y=NAME or y=POSITION)".into()))?,
            z,
            t,
            stroke,
        })
    }
}

/// Resolved 0-based column positions.
#[derive(Debug, Clone, Copy)]
struct Columns {
    x: usize,
    y: usize,
    z: Option<usize>,
    t: Option<usize>,
    stroke: Option<usize>,
}

fn resolve(
    line_no: usize,
    spec: Option<&ColumnSpec>,
    header: Option<&[(usize, &str)]>,
    width: usize,
) -> Result<Columns> {
    let err = |message: String| Error::Parse {
        line: line_no,
        column: 0,
        message,
    };
    let find = |want: &str| {
        header.and_then(|h| {
            h.iter()
                .position(|(_, n)| n.trim_matches('"').eq_ignore_ascii_case(want))
        })
    };
    let Some(spec) = spec else {
        return match header {
            Some(_) => {
                let missing = |w: &str| {
                    err(format!(
                        "the header has no `{w}` column (expected x,y[,z][,t][,stroke])"
                    ))
                };
                Ok(Columns {
                    x: find("x").ok_or_else(|| missing("x"))?,
                    y: find("y").ok_or_else(|| missing("y"))?,
                    z: find("z"),
                    t: find("t").or_else(|| find("time")),
                    stroke: find("stroke"),
                })
            }
            None => match width {
                2 => Ok(Columns {
                    x: 0,
                    y: 1,
                    z: None,
                    t: None,
                    stroke: None,
                }),
                3 => Ok(Columns {
                    x: 0,
                    y: 1,
                    z: Some(2),
                    t: None,
                    stroke: None,
                }),
                n => Err(err(format!(
                    "{n} columns without a header; expected 2 (x,y) or 3 (x,y,z), or name the columns (x=1,y=2,...)"
                ))),
            },
        };
    };
    let one = |c: &Column| -> Result<usize> {
        match c {
            Column::Position(k) if *k <= width => Ok(k - 1),
            Column::Position(k) => Err(err(format!(
                "column {k} does not exist: the line has {width} fields"
            ))),
            Column::Name(n) => match header {
                Some(_) => find(n).ok_or_else(|| err(format!("the header has no `{n}` column"))),
                None => Err(err(format!(
                    "column `{n}` is named, but the input has no header"
                ))),
            },
        }
    };
    let opt = |c: &Option<Column>| c.as_ref().map(one).transpose();
    Ok(Columns {
        x: one(&spec.x)?,
        y: one(&spec.y)?,
        z: opt(&spec.z)?,
        t: opt(&spec.t)?,
        stroke: opt(&spec.stroke)?,
    })
}

/// A stroke being read: its samples, time stamps and where it started.
struct Builder {
    points: Vec<Vec3>,
    times: Vec<f64>,
    first_line: usize,
    last_line: usize,
}

impl Builder {
    fn finish(self, cols: &Columns) -> Result<Trajectory> {
        let at = |message: String| Error::Parse {
            line: self.last_line,
            column: 0,
            message,
        };
        if self.points.len() < 2 {
            return Err(at(format!(
                "a trajectory needs at least 2 samples, found {} (stroke starting at line {})",
                self.points.len(),
                self.first_line
            )));
        }
        let dim = if cols.z.is_some() { 3 } else { 2 };
        let traj = Trajectory::new(dim, self.points)?;
        if cols.t.is_some() {
            traj.with_times(self.times)
        } else {
            Ok(traj)
        }
    }
}

/// Reads every stroke of CSV text (see the [module docs](crate::csv)); `columns` overrides the
/// header. Errors name the 1-based line and column of the first problem.
///
/// ```
/// use decomp_core::csv::read_strokes;
/// let text = "x,y\n0,0\n1,1\n2,0\n\n5,5\n6,5\n";
/// let strokes = read_strokes(text, None)?;
/// assert_eq!(strokes.iter().map(|s| s.len()).collect::<Vec<_>>(), vec![3, 2]);
/// let text = "stroke,x,y\n1,0,0\n1,1,1\n2,4,4\n2,5,5\n";
/// assert_eq!(read_strokes(text, None)?.len(), 2);
/// # Ok::<(), decomp_core::Error>(())
/// ```
pub fn read_strokes(text: &str, columns: Option<&ColumnSpec>) -> Result<Vec<Trajectory>> {
    Ok(read_located(text, columns)?
        .into_iter()
        .map(|(t, _)| t)
        .collect())
}

/// The strokes with the line each starts on.
fn read_located(text: &str, columns: Option<&ColumnSpec>) -> Result<Vec<(Trajectory, usize)>> {
    let mut cols: Option<Columns> = None;
    let mut strokes = Vec::new();
    let mut current: Option<Builder> = None;
    let mut blank_since_sample = false;
    let mut stroke_value: Option<String> = None;
    // Every line has as many fields as the first (the header, or the first sample).
    let mut width = 0;
    let mut header_line = 1;
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = raw.trim();
        if line.is_empty() {
            blank_since_sample = true;
            continue;
        }
        if line.starts_with('#') {
            continue;
        }
        let f = fields(line);
        let c = match cols {
            Some(c) => c,
            None => {
                let numeric = f.iter().all(|(_, s)| s.parse::<f64>().is_ok());
                let header = (!numeric).then_some(f.as_slice());
                let c = resolve(line_no, columns, header, f.len())?;
                cols = Some(c);
                width = f.len();
                header_line = line_no;
                if !numeric {
                    continue;
                }
                c
            }
        };
        if f.len() != width {
            return Err(Error::Parse {
                line: line_no,
                column: 0,
                message: format!("{} fields, expected {width}", f.len()),
            });
        }
        let num = |k: usize| -> Result<f64> {
            let (column, s) = f[k];
            let v: f64 = s.parse().map_err(|_| Error::Parse {
                line: line_no,
                column,
                message: format!("`{s}` is not a number"),
            })?;
            if !v.is_finite() {
                Err(Error::Parse {
                    line: line_no,
                    column,
                    message: format!("`{s}` is not a finite number"),
                })
            } else if v.abs() > crate::MAX_COORDINATE {
                Err(Error::Parse {
                    line: line_no,
                    column,
                    message: format!("`{s}` is beyond +-1e150; rescale the input"),
                })
            } else {
                Ok(v)
            }
        };
        let new_stroke = match c.stroke {
            Some(k) => {
                let v = f[k].1.to_string();
                let changed = stroke_value.as_ref().is_some_and(|p| *p != v);
                stroke_value = Some(v);
                changed
            }
            None => blank_since_sample && current.is_some(),
        };
        blank_since_sample = false;
        if new_stroke && let Some(b) = current.take() {
            let first = b.first_line;
            strokes.push((b.finish(&c)?, first));
        }
        let b = current.get_or_insert_with(|| Builder {
            points: Vec::new(),
            times: Vec::new(),
            first_line: line_no,
            last_line: line_no,
        });
        b.last_line = line_no;
        let z = match c.z {
            Some(k) => num(k)?,
            None => 0.0,
        };
        b.points.push(Vec3::new(num(c.x)?, num(c.y)?, z));
        if let Some(k) = c.t {
            let t = num(k)?;
            if let Some(&prev) = b.times.last()
                && t <= prev
            {
                return Err(Error::Parse {
                    line: line_no,
                    column: f[k].0,
                    message: format!("time {t} does not increase (previous {prev})"),
                });
            }
            b.times.push(t);
        }
    }
    let (c, b) = match (cols, current) {
        (Some(c), Some(b)) => (c, b),
        (Some(_), None) => {
            return Err(Error::Parse {
                line: header_line,
                column: 0,
                message: "a trajectory needs at least 2 samples, found 0 after the header".into(),
            });
        }
        _ => {
            return Err(Error::Parse {
                line: 1,
                column: 0,
                message: "no samples: the input is empty".into(),
            });
        }
    };
    let first = b.first_line;
    strokes.push((b.finish(&c)?, first));
    Ok(strokes)
}

impl Trajectory {
    /// Parses a one-stroke trajectory from CSV text (see the [module docs](crate::csv) for the
    /// format; [`read_strokes`] reads several strokes).
    ///
    /// Errors name the 1-based line and column of the first problem.
    ///
    /// ```
    /// use decomp_core::Trajectory;
    /// let t = Trajectory::from_csv_str("x,y,t\n0,0,0\n1,2,0.5\n2,0,1.5\n")?;
    /// assert_eq!((t.len(), t.dim()), (3, 2));
    /// assert_eq!(t.time(2), 1.5);
    /// let bad = Trajectory::from_csv_str("x,y\n0,0\n1,oops\n").unwrap_err();
    /// assert_eq!(bad.to_string(), "line 3, column 3: `oops` is not a number");
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn from_csv_str(text: &str) -> Result<Self> {
        let mut strokes = read_located(text, None)?;
        if let Some(&(_, line)) = strokes.get(1) {
            return Err(Error::Parse {
                line,
                column: 0,
                message: format!(
                    "a second stroke starts here (of {}; a blank line or a new stroke value \
                     separates them); read several strokes with csv::read_strokes",
                    strokes.len()
                ),
            });
        }
        Ok(strokes.remove(0).0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_strokes_and_named_columns() {
        let text = "id,px,py,time\n7,0,0,0\n7,1,1,1\n8,5,5,2\n8,6,5,3\n8,7,4,4\n";
        let spec = ColumnSpec::parse("x=px,y=py,t=time,stroke=id").unwrap();
        let s = read_strokes(text, Some(&spec)).unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!((s[0].len(), s[1].len()), (2, 3));
        assert_eq!(s[1].time(0), 2.0);
        // Positions work without a header.
        let spec = ColumnSpec::parse("x=2,y=3").unwrap();
        let s = read_strokes("9,0,0\n9,1,1\n", Some(&spec)).unwrap();
        assert_eq!(s[0].point(1), Vec3::new(1.0, 1.0, 0.0));
        // A one-stroke reader points at the second stroke.
        let e = Trajectory::from_csv_str("x,y\n0,0\n1,1\n\n\n2,2\n3,3\n").unwrap_err();
        assert!(matches!(e, Error::Parse { line: 6, .. }), "{e}");
        // Trailing and leading blank lines are not strokes.
        assert!(Trajectory::from_csv_str("\nx,y\n0,0\n1,1\n\n").is_ok());
        let e = read_strokes("x,y\n0,0\n1,1\n\n2,2\n", None).unwrap_err();
        assert!(e.to_string().contains("at least 2 samples"), "{e}");
        let e = read_strokes("1,2\n", Some(&ColumnSpec::parse("x=a,y=b").unwrap())).unwrap_err();
        assert!(e.to_string().contains("no header"), "{e}");
        let e = read_strokes("1,2\n", Some(&ColumnSpec::parse("x=1,y=3").unwrap())).unwrap_err();
        assert!(e.to_string().contains("column 3 does not exist"), "{e}");
    }

    #[test]
    fn reads_headers_and_headerless() {
        let t = Trajectory::from_csv_str("0 0\n1 1\n2 0\n").unwrap();
        assert_eq!(t.dim(), 2);
        let t = Trajectory::from_csv_str("# comment\nz,x,y\n1,0,0\n2,1,1\n").unwrap();
        assert_eq!(t.dim(), 3);
        assert_eq!(t.point(1), Vec3::new(1.0, 1.0, 2.0));
        let t = Trajectory::from_csv_str("1,2,3\n4,5,6\n").unwrap();
        assert_eq!(t.dim(), 3);
    }

    #[test]
    fn reports_line_and_column() {
        let e = Trajectory::from_csv_str("x,y\n0,0\n1\n").unwrap_err();
        assert!(matches!(e, Error::Parse { line: 3, .. }), "{e}");
        let e = Trajectory::from_csv_str("a,b\n0,0\n").unwrap_err();
        assert!(e.to_string().contains("no `x` column"), "{e}");
        let e = Trajectory::from_csv_str("x,y\n0,0\n").unwrap_err();
        assert!(e.to_string().contains("at least 2 samples"), "{e}");
        let e = Trajectory::from_csv_str("").unwrap_err();
        assert!(e.to_string().contains("empty"), "{e}");
        let e = Trajectory::from_csv_str("x,y,t\n0,0,1\n1,1,1\n").unwrap_err();
        assert!(
            matches!(
                e,
                Error::Parse {
                    line: 3,
                    column: 5,
                    ..
                }
            ),
            "{e}"
        );
        let e = Trajectory::from_csv_str("x,y\n0,inf\n1,1\n").unwrap_err();
        assert!(
            matches!(
                e,
                Error::Parse {
                    line: 2,
                    column: 3,
                    ..
                }
            ),
            "{e}"
        );
        let e = Trajectory::from_csv_str("1,2,3,4\n").unwrap_err();
        assert!(e.to_string().contains("4 columns"), "{e}");
    }
}
