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
    /// The coordinate columns in order, for samples of D >= 2 coordinates (`dims=j1,j2,...`: a
    /// joint-space demonstration); `x`, `y` and `z` are then its first three.
    pub dims: Option<Vec<Column>>,
}

impl ColumnSpec {
    /// Parses `x=COL,y=COL[,z=COL][,t=COL][,stroke=COL][,qx=COL,..,qw=COL]`, or
    /// `dims=COL,COL,...[,t=COL]...` for the coordinates of samples of any dimension in order
    /// (the columns after `dims=` up to the next `KEY=`), where COL is a header name or a
    /// 1-based column position.
    ///
    /// ```
    /// use decomp_io::{Column, ColumnSpec};
    /// let spec = ColumnSpec::parse("dims=j1,j2,j3,j4,t=time")?;
    /// assert_eq!(spec.dims.as_ref().map(Vec::len), Some(4));
    /// assert_eq!(spec.t, Some(Column::Name("time".into())));
    /// # Ok::<(), decomp_io::Error>(())
    /// ```
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = Error::Columns;
        let (mut x, mut y, mut z, mut t, mut stroke) = (None, None, None, None, None);
        let mut q: [Option<Column>; 4] = Default::default();
        let mut dims: Option<Vec<Column>> = None;
        let mut in_dims = false;
        for part in spec.split(',') {
            if in_dims && !part.contains('=') {
                let value = part.trim();
                if value.is_empty() {
                    return Err(bad("`dims` has an empty column".into()));
                }
                dims.get_or_insert_with(Vec::new).push(Column::parse(value));
                continue;
            }
            let (key, value) = part
                .split_once('=')
                .ok_or_else(|| bad(format!("`{part}` is not KEY=COLUMN")))?;
            in_dims = false;
            let value = value.trim();
            if value.is_empty() {
                return Err(bad(format!("`{part}` names no column")));
            }
            let slot = match key.trim().to_ascii_lowercase().as_str() {
                "dims" => {
                    if dims.is_some() {
                        return Err(bad("`dims` is given twice".into()));
                    }
                    dims = Some(vec![Column::parse(value)]);
                    in_dims = true;
                    continue;
                }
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
                        "unknown key `{other}` (expected x, y, z, dims, t, stroke or qx, qy, qz, qw)"
                    )));
                }
            };
            *slot = Some(Column::parse(value));
        }
        if let Some(d) = &dims {
            if x.is_some() || y.is_some() || z.is_some() {
                return Err(bad("give either dims=... or x, y (and z), not both".into()));
            }
            if !(2..=decomp_core::MAX_DIM).contains(&d.len()) {
                return Err(bad(format!(
                    "dims names {} columns; a sample has 2 to {} coordinates",
                    d.len(),
                    decomp_core::MAX_DIM
                )));
            }
            (x, y, z) = (Some(d[0].clone()), Some(d[1].clone()), d.get(2).cloned());
        }
        Ok(ColumnSpec {
            x: x.ok_or_else(|| bad("no x column given (x=NAME or x=POSITION)".into()))?,
            y: y.ok_or_else(|| bad("no y column given (y=NAME or y=POSITION)".into()))?,
            z,
            dims,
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
