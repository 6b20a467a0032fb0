//! Reading trajectories from delimited text (CSV).
//!
//! Accepted input: an optional header naming the columns `x`, `y`, optionally `z` and `t` (in any
//! order, case-insensitive; other columns are ignored), then one sample per line. Fields are
//! separated by commas, or by white space on lines without a comma. Without a header, two columns
//! are `x,y` and three are `x,y,z` (time stamps need a header). Blank lines and lines starting with
//! `#` are skipped.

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

#[derive(Debug, Clone, Copy)]
struct Columns {
    x: usize,
    y: usize,
    z: Option<usize>,
    t: Option<usize>,
    width: usize,
}

fn parse_header(line_no: usize, names: &[(usize, &str)]) -> Result<Columns> {
    let find = |want: &str| {
        names
            .iter()
            .position(|(_, n)| n.trim_matches('"').eq_ignore_ascii_case(want))
    };
    let missing = |what: &str| Error::Parse {
        line: line_no,
        column: 0,
        message: format!("the header has no `{what}` column (expected x,y[,z][,t])"),
    };
    Ok(Columns {
        x: find("x").ok_or_else(|| missing("x"))?,
        y: find("y").ok_or_else(|| missing("y"))?,
        z: find("z"),
        t: find("t"),
        width: names.len(),
    })
}

impl Trajectory {
    /// Parses a trajectory from CSV text (see the [module docs](crate::csv) for the format).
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
        let mut columns: Option<Columns> = None;
        let mut points = Vec::new();
        let mut times = Vec::new();
        let mut last_line = 0;
        for (i, raw) in text.lines().enumerate() {
            let line_no = i + 1;
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            last_line = line_no;
            let f = fields(line);
            let cols = match columns {
                Some(c) => c,
                None => {
                    let numeric = f.iter().all(|(_, s)| s.parse::<f64>().is_ok());
                    let c = if numeric {
                        match f.len() {
                            2 => Columns {
                                x: 0,
                                y: 1,
                                z: None,
                                t: None,
                                width: 2,
                            },
                            3 => Columns {
                                x: 0,
                                y: 1,
                                z: Some(2),
                                t: None,
                                width: 3,
                            },
                            n => {
                                return Err(Error::Parse {
                                    line: line_no,
                                    column: 0,
                                    message: format!(
                                        "{n} columns without a header; expected 2 (x,y) or 3 (x,y,z)"
                                    ),
                                });
                            }
                        }
                    } else {
                        parse_header(line_no, &f)?
                    };
                    columns = Some(c);
                    if !numeric {
                        continue;
                    }
                    c
                }
            };
            if f.len() != cols.width {
                return Err(Error::Parse {
                    line: line_no,
                    column: 0,
                    message: format!("{} fields, expected {}", f.len(), cols.width),
                });
            }
            let num = |k: usize| -> Result<f64> {
                let (column, s) = f[k];
                let v: f64 = s.parse().map_err(|_| Error::Parse {
                    line: line_no,
                    column,
                    message: format!("`{s}` is not a number"),
                })?;
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(Error::Parse {
                        line: line_no,
                        column,
                        message: format!("`{s}` is not a finite number"),
                    })
                }
            };
            let z = match cols.z {
                Some(k) => num(k)?,
                None => 0.0,
            };
            points.push(Vec3::new(num(cols.x)?, num(cols.y)?, z));
            if let Some(k) = cols.t {
                let t = num(k)?;
                if let Some(&prev) = times.last()
                    && t <= prev
                {
                    return Err(Error::Parse {
                        line: line_no,
                        column: f[k].0,
                        message: format!("time {t} does not increase (previous {prev})"),
                    });
                }
                times.push(t);
            }
        }
        let Some(cols) = columns else {
            return Err(Error::Parse {
                line: 1,
                column: 0,
                message: "no samples: the input is empty".into(),
            });
        };
        if points.len() < 2 {
            return Err(Error::Parse {
                line: last_line.max(1),
                column: 0,
                message: format!(
                    "a trajectory needs at least 2 samples, found {}",
                    points.len()
                ),
            });
        }
        let dim = if cols.z.is_some() { 3 } else { 2 };
        let traj = Trajectory::new(dim, points)?;
        if cols.t.is_some() {
            traj.with_times(times)
        } else {
            Ok(traj)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
