//! Which CSV columns hold x, y and optionally z, the time stamp and the stroke.

use crate::{Error, Result};

/// One column of a [`ColumnSpec`]: a header name or a 1-based position.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Column {
    /// The column whose header is this name (case-insensitive).
    Name(String),
    /// The column at this 1-based position (works with or without a header).
    Position(usize),
}

impl Column {
    /// A 1-based position when `s` is a positive integer, else a header name.
    ///
    /// ```
    /// use decomp_io::Column;
    /// assert_eq!(Column::parse("3"), Column::Position(3));
    /// assert_eq!(Column::parse("pen"), Column::Name("pen".into()));
    /// ```
    pub fn parse(s: &str) -> Self {
        match s.parse::<usize>() {
            Ok(k) if k > 0 => Column::Position(k),
            _ => Column::Name(s.to_string()),
        }
    }
}

/// Which columns hold x, y and optionally z, the time stamp and the stroke.
///
/// ```
/// use decomp_io::{Column, ColumnSpec};
/// let spec = ColumnSpec::parse("x=px,y=py,t=3")?;
/// assert_eq!(spec.x, Column::Name("px".into()));
/// assert_eq!(spec.t, Some(Column::Position(3)));
/// assert!(ColumnSpec::parse("y=2").is_err()); // x is required
/// # Ok::<(), decomp_io::Error>(())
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
    /// The orientation's columns `[qx, qy, qz, qw]` (a pose demonstration), all four or none.
    pub q: Option<[Column; 4]>,
}

impl ColumnSpec {
    /// Parses `x=COL,y=COL[,z=COL][,t=COL][,stroke=COL]`, where COL is a header name or a
    /// 1-based column position.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = Error::Columns;
        let (mut x, mut y, mut z, mut t, mut stroke) = (None, None, None, None, None);
        let mut q: [Option<Column>; 4] = Default::default();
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
                "qx" => &mut q[0],
                "qy" => &mut q[1],
                "qz" => &mut q[2],
                "qw" => &mut q[3],
                other => {
                    return Err(bad(format!(
                        "unknown key `{other}` (expected x, y, z, t, stroke or qx, qy, qz, qw)"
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
            q: match q {
                [Some(a), Some(b), Some(c), Some(d)] => Some([a, b, c, d]),
                [None, None, None, None] => None,
                _ => {
                    return Err(bad("an orientation needs all four of qx, qy, qz, qw".into()));
                }
            },
        })
    }
}
