//! The layout of a CSV input, as its first record gives it: the columns that hold the
//! coordinates, time, stroke, orientation and pen, and how a field is read as a number.

use super::Delimiter;
use crate::{Column, ColumnSpec, Error, Result};
use decomp_core::{MAX_COORDINATE, MAX_DIM};

/// Resolved 0-based column positions.
#[derive(Debug, Clone)]
pub(super) struct Columns {
    /// The coordinate columns of a sample of D >= 4 dimensions, in order (`x`, `y`, `z` are then
    /// the first three).
    pub(super) dims: Option<Vec<usize>>,
    pub(super) x: usize,
    pub(super) y: usize,
    pub(super) z: Option<usize>,
    pub(super) t: Option<usize>,
    /// A column of nanoseconds added to the time column's seconds: a stamp written as two
    /// integers (ROS 2's `stamp.sec` and `stamp.nanosec`, ROS 1's `stamp.secs` and `stamp.nsecs`).
    pub(super) t_nanos: Option<usize>,
    pub(super) stroke: Option<usize>,
    /// The orientation's qx, qy, qz, qw columns.
    pub(super) q: Option<[usize; 4]>,
}

/// The names of the orientation's columns, in the order `[x, y, z, w]`.
pub(super) const QUATERNION: [&str; 4] = ["qx", "qy", "qz", "qw"];

/// The layout of the file: delimiter, header and columns, as found on its first line.
pub(super) struct Layout {
    pub(super) delimiter: Delimiter,
    pub(super) decimal_comma: Option<bool>,
    pub(super) header: Option<Vec<String>>,
    pub(super) columns: Columns,
    pub(super) width: usize,
}

impl Layout {
    /// The error at `line`, field `k` (0-based).
    pub(super) fn error(&self, line: usize, k: usize, message: String) -> Error {
        Error::Csv {
            line,
            column: k + 1,
            name: self.header.as_ref().and_then(|h| h.get(k).cloned()),
            message,
        }
    }

    /// What the header's columns were read as, when a rule chose them rather than their plain
    /// names (`x`, `y`, `z`, `t` or `time`, `stroke`, `qx` .. `qw`): `columns read: x
    /// `field.pose.position.x`, ...; 9 other columns left unread`.
    pub(super) fn note(&self) -> Option<String> {
        let h = self.header.as_ref()?;
        let c = &self.columns;
        let name = |k: usize| h.get(k).map_or("", |n| n.trim());
        let mut roles: Vec<(&str, usize)> = Vec::new();
        match &c.dims {
            Some(_) => {}
            None => {
                roles.extend([("x", c.x), ("y", c.y)]);
                roles.extend(c.z.map(|z| ("z", z)));
            }
        }
        roles.extend(c.t.map(|t| ("t", t)));
        roles.extend(c.t_nanos.map(|n| ("+ 1e-9 x", n)));
        roles.extend(c.stroke.map(|s| ("stroke", s)));
        if let Some(q) = c.q {
            roles.extend(QUATERNION.into_iter().zip(q));
        }
        let plain = |role: &str, k: usize| {
            let n = name(k);
            n.eq_ignore_ascii_case(role) || (role == "t" && n.eq_ignore_ascii_case("time"))
        };
        if c.dims.is_none() && roles.iter().all(|&(r, k)| plain(r, k)) {
            return None;
        }
        let mut parts: Vec<String> = Vec::new();
        if let Some(d) = &c.dims {
            parts.push(format!(
                "{} coordinates `{}` .. `{}`",
                d.len(),
                name(d[0]),
                name(d[d.len() - 1])
            ));
        }
        for &(r, k) in &roles {
            match (r, parts.last_mut()) {
                // The nanoseconds go with the seconds: `t `stamp.sec` + 1e-9 x `stamp.nanosec``.
                ("+ 1e-9 x", Some(last)) => *last += &format!(" + 1e-9 x `{}`", name(k)),
                _ => parts.push(format!("{r} `{}`", name(k))),
            }
        }
        let used = roles.len() + c.dims.as_ref().map_or(0, Vec::len);
        let mut s = format!("columns read: {}", parts.join(", "));
        if h.len() > used {
            s += &format!("; {} other columns left unread", h.len() - used);
        }
        Some(s)
    }

    /// Field `k` of `fields` as a finite coordinate.
    pub(super) fn number(&self, line: usize, fields: &[String], k: usize) -> Result<f64> {
        let s = &fields[k];
        let v = number(s, self.delimiter, self.decimal_comma)
            .ok_or_else(|| self.error(line, k, format!("`{s}` is not a number")))?;
        if !v.is_finite() {
            Err(self.error(line, k, format!("`{s}` is not a finite number")))
        } else if v.abs() > MAX_COORDINATE {
            Err(self.error(
                line,
                k,
                format!("`{s}` is beyond +-1e150; rescale the input"),
            ))
        } else {
            Ok(v)
        }
    }
}

/// `s` as a number; with a delimiter other than `,` (or `decimal_comma` forced on), one decimal
/// comma reads as a point; never with `decimal_comma` forced off.
pub(super) fn number(s: &str, delimiter: Delimiter, decimal_comma: Option<bool>) -> Option<f64> {
    s.parse().ok().or_else(|| {
        let allowed = decimal_comma.unwrap_or(delimiter != Delimiter::Byte(b','));
        let comma = allowed && s.matches(',').count() == 1;
        (comma && !s.contains('.'))
            .then(|| s.replace(',', ".").parse().ok())
            .flatten()
    })
}

/// What a robot export's pose field holds, named by its last two parts (split at `.`, `/` or
/// `_`): `position` or `translation` then `x`, `y`, `z` is that coordinate (ROS 1 `rostopic
/// echo -p`'s `field.pose.position.x`, a transform's `translation.x`, pandas' `position_x`);
/// `orientation` or `rotation` then `x`, `y`, `z`, `w` is that component of the orientation
/// (`qx` .. `qw`).
pub(super) fn pose_field(name: &str) -> Option<&'static str> {
    let lower = name.trim().to_ascii_lowercase();
    let mut parts = lower.rsplit(['.', '/', '_']).filter(|p| !p.is_empty());
    let (axis, parent) = (parts.next()?, parts.next()?);
    match (parent, axis) {
        ("position" | "translation", "x") => Some("x"),
        ("position" | "translation", "y") => Some("y"),
        ("position" | "translation", "z") => Some("z"),
        ("orientation" | "rotation", "x") => Some("qx"),
        ("orientation" | "rotation", "y") => Some("qy"),
        ("orientation" | "rotation", "z") => Some("qz"),
        ("orientation" | "rotation", "w") => Some("qw"),
        _ => None,
    }
}

/// A time stamp written as whole seconds and nanoseconds in two columns of one prefix:
/// `header.stamp.sec` and `header.stamp.nanosec` (ROS 2), `header.stamp.secs` and
/// `header.stamp.nsecs` (ROS 1 exports), split at `.`, `/` or `_`; their 0-based positions.
fn stamp_pair(header: &[String]) -> Option<(usize, usize)> {
    let split = |name: &str| -> Option<(String, String)> {
        let lower = name.trim().to_ascii_lowercase();
        let cut = lower.rfind(['.', '/', '_'])?;
        let (prefix, last) = (&lower[..cut], &lower[cut + 1..]);
        prefix
            .ends_with("stamp")
            .then(|| (prefix.to_string(), last.to_string()))
    };
    header.iter().enumerate().find_map(|(s, name)| {
        let (prefix, last) = split(name)?;
        let nanos = match last.as_str() {
            "sec" => ["nanosec", "nsec"],
            "secs" => ["nsecs", "nanosecs"],
            _ => return None,
        };
        let n = header.iter().position(|other| {
            split(other).is_some_and(|(p, l)| p == prefix && nanos.contains(&l.as_str()))
        })?;
        Some((s, n))
    })
}

pub(super) fn resolve(
    line: usize,
    spec: Option<&ColumnSpec>,
    header: Option<&[String]>,
    width: usize,
    delimiter: Delimiter,
) -> Result<Columns> {
    let err = |message: String| Error::Csv {
        line,
        column: 0,
        name: None,
        message,
    };
    // A column named `want`, else (for a coordinate or an orientation component) a robot
    // export's pose field of that axis ([`pose_field`]).
    let find = |want: &str| {
        header.and_then(|h| {
            h.iter()
                .position(|n| n.eq_ignore_ascii_case(want))
                .or_else(|| h.iter().position(|n| pose_field(n) == Some(want)))
        })
    };
    let found = || {
        header.map_or_else(String::new, |h| {
            // A few names say what the file holds; thousands would bury the message.
            const SHOWN: usize = 16;
            let mut names: Vec<String> = h.iter().take(SHOWN).map(|n| format!("`{n}`")).collect();
            if h.len() > SHOWN {
                names.push(format!("and {} more", h.len() - SHOWN));
            }
            format!(
                "; it has {} (separated by {})",
                names.join(", "),
                delimiter.name()
            )
        })
    };
    let Some(spec) = spec else {
        return match header {
            Some(_) => {
                let missing = |w: &str| {
                    err(format!(
                        "the header has no `{w}` column (expected x,y[,z][,t][,stroke], or \
                         numbered coordinates such as j1..j7){}",
                        found()
                    ))
                };
                let q = QUATERNION.map(find);
                let q = match q {
                    [Some(x), Some(y), Some(z), Some(w)] => Some([x, y, z, w]),
                    [None, None, None, None] => None,
                    _ => {
                        let lacking: Vec<&str> = QUATERNION
                            .iter()
                            .zip(q)
                            .filter(|(_, c)| c.is_none())
                            .map(|(n, _)| *n)
                            .collect();
                        return Err(err(format!(
                            "the header names part of an orientation: it lacks `{}` (an \
                             orientation is the four columns qx, qy, qz, qw){}",
                            lacking.join("`, `"),
                            found()
                        )));
                    }
                };
                let pair = header.and_then(stamp_pair);
                let (t, t_nanos) = match (find("t").or_else(|| find("time")), pair) {
                    (Some(t), _) => (Some(t), None),
                    (None, Some((sec, nanos))) => (Some(sec), Some(nanos)),
                    (None, None) => (
                        header.and_then(|h| {
                            h.iter().position(|n| crate::TimeUnit::is_time_column(n))
                        }),
                        None,
                    ),
                };
                let stroke = find("stroke");
                if let (None, None, Some(h)) = (find("x"), find("y"), header) {
                    // No x and y: numbered coordinates (j1 .. j7), the documented rule.
                    if let Some(dims) = numbered(h).map_err(|m| err(format!("{m}{}", found())))? {
                        let mut c = coordinates(dims, t, stroke, q);
                        c.t_nanos = t_nanos;
                        return Ok(c);
                    }
                }
                Ok(Columns {
                    dims: None,
                    x: find("x").ok_or_else(|| missing("x"))?,
                    y: find("y").ok_or_else(|| missing("y"))?,
                    z: find("z"),
                    t,
                    t_nanos,
                    stroke,
                    q,
                })
            }
            None => match width {
                2 | 3 => Ok(Columns {
                    dims: None,
                    x: 0,
                    y: 1,
                    z: (width == 3).then_some(2),
                    t: None,
                    t_nanos: None,
                    stroke: None,
                    q: None,
                }),
                4..=MAX_DIM => Ok(coordinates((0..width).collect(), None, None, None)),
                n => Err(err(format!(
                    "{n} columns without a header (separated by {}); a sample has 2 to {MAX_DIM} coordinates: name the columns (x=1,y=2,... or dims=1,2,...)",
                    delimiter.name()
                ))),
            },
        };
    };
    let one = |c: &Column| -> Result<usize> {
        match c {
            Column::Position(k) if *k <= width => Ok(k - 1),
            Column::Position(k) => Err(err(format!(
                "column {k} does not exist: the line has {width} fields (separated by {})",
                delimiter.name()
            ))),
            Column::Name(n) => match header {
                Some(_) => {
                    find(n).ok_or_else(|| err(format!("the header has no `{n}` column{}", found())))
                }
                None => Err(err(format!(
                    "column `{n}` is named, but the input has no header"
                ))),
            },
        }
    };
    let opt = |c: &Option<Column>| c.as_ref().map(one).transpose();
    let q = match &spec.q {
        Some(q) => Some([one(&q[0])?, one(&q[1])?, one(&q[2])?, one(&q[3])?]),
        None => None,
    };
    if let Some(dims) = &spec.dims {
        let dims = dims.iter().map(one).collect::<Result<Vec<usize>>>()?;
        if !(2..=MAX_DIM).contains(&dims.len()) {
            return Err(err(format!(
                "`dims` names {} columns; a sample has 2 to {MAX_DIM} coordinates",
                dims.len()
            )));
        }
        if dims.len() <= 3 {
            return Ok(Columns {
                dims: None,
                x: dims[0],
                y: dims[1],
                z: dims.get(2).copied(),
                t: opt(&spec.t)?,
                t_nanos: None,
                stroke: opt(&spec.stroke)?,
                q,
            });
        }
        return Ok(coordinates(dims, opt(&spec.t)?, opt(&spec.stroke)?, q));
    }
    Ok(Columns {
        dims: None,
        x: one(&spec.x)?,
        y: one(&spec.y)?,
        z: opt(&spec.z)?,
        t: opt(&spec.t)?,
        t_nanos: None,
        stroke: opt(&spec.stroke)?,
        q,
    })
}

/// The columns of samples of D >= 2 coordinates `dims` (positions, in order).
pub(super) fn coordinates(
    dims: Vec<usize>,
    t: Option<usize>,
    stroke: Option<usize>,
    q: Option<[usize; 4]>,
) -> Columns {
    Columns {
        x: dims[0],
        y: dims[1],
        z: dims.get(2).copied(),
        dims: (dims.len() > 3).then_some(dims),
        t,
        t_nanos: None,
        stroke,
        q,
    }
}

/// The rule for a header without `x` and `y`: the coordinates are the columns named by one
/// prefix and consecutive numbers (`j1 .. j7`, `joint_0 .. joint_6`, `position1 ..`), ordered by
/// number. `Ok(None)` when no column is so named; an error when two prefixes are (positions
/// and velocities: `--columns dims=...` says which) or the numbers have gaps.
pub(super) fn numbered(header: &[String]) -> std::result::Result<Option<Vec<usize>>, String> {
    let mut groups: Vec<(String, Vec<(u32, usize)>)> = Vec::new();
    for (k, name) in header.iter().enumerate() {
        let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
        if digits == 0 || digits == name.len() {
            continue;
        }
        let (prefix, number) = name.split_at(name.len() - digits);
        let Ok(number) = number.parse::<u32>() else {
            continue;
        };
        let prefix = prefix
            .trim_end_matches(['_', ' ', '-', '.'])
            .to_ascii_lowercase();
        match groups.iter_mut().find(|(p, _)| *p == prefix) {
            Some((_, members)) => members.push((number, k)),
            None => groups.push((prefix, vec![(number, k)])),
        }
    }
    groups.retain(|(_, members)| members.len() >= 2);
    match groups.as_mut_slice() {
        [] => Ok(None),
        [(prefix, members)] => {
            members.sort_unstable();
            let first = members[0].0;
            let consecutive = members
                .iter()
                .enumerate()
                .all(|(i, &(n, _))| n == first + i as u32);
            if !consecutive || first > 1 {
                return Err(format!(
                    "the numbered columns `{prefix}..` are not numbered 1, 2, .. (or 0, 1, ..) without gaps: name the coordinates with --columns dims=..."
                ));
            }
            if members.len() > MAX_DIM {
                return Err(format!(
                    "{} columns `{prefix}..`: a sample has at most {MAX_DIM} coordinates",
                    members.len()
                ));
            }
            Ok(Some(members.iter().map(|&(_, k)| k).collect()))
        }
        several => Err(format!(
            "the header has numbered columns of {} kinds ({}): name the coordinates with --columns dims=...",
            several.len(),
            several
                .iter()
                .map(|(p, m)| format!("`{p}` x {}", m.len()))
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

/// The 0-based index of the pen column `col`, given the header (if any) and the line's width.
pub(super) fn pen_column(
    line: usize,
    col: &Column,
    header: Option<&[String]>,
    width: usize,
) -> Result<usize> {
    let err = |message: String| Error::Csv {
        line,
        column: 0,
        name: None,
        message,
    };
    match col {
        Column::Position(k) if *k <= width => Ok(k - 1),
        Column::Position(k) => Err(err(format!(
            "the pen column {k} is beyond the {width} columns"
        ))),
        Column::Name(n) => header
            .and_then(|h| h.iter().position(|c| c.eq_ignore_ascii_case(n)))
            .ok_or_else(|| {
                err(match header {
                    Some(h) => format!("no pen column `{n}`; the columns are {}", h.join(", ")),
                    None => {
                        format!("no pen column `{n}`: the file has no header (give a position)")
                    }
                })
            }),
    }
}

#[cfg(test)]
mod tests {
    use super::{pose_field, stamp_pair};

    #[test]
    fn a_stamp_in_two_columns_is_found_by_its_prefix() {
        let h = |names: &[&str]| names.iter().map(|n| n.to_string()).collect::<Vec<_>>();
        let ros2 = h(&[
            "",
            "header.stamp.sec",
            "header.stamp.nanosec",
            "pose.position.x",
        ]);
        assert_eq!(stamp_pair(&ros2), Some((1, 2)));
        let ros1 = h(&[
            "Time",
            "header.seq",
            "header.stamp.secs",
            "header.stamp.nsecs",
        ]);
        assert_eq!(stamp_pair(&ros1), Some((2, 3)));
        assert_eq!(stamp_pair(&h(&["a.stamp.sec", "b.stamp.nanosec"])), None);
        assert_eq!(stamp_pair(&h(&["sec", "nanosec"])), None);
    }

    #[test]
    fn pose_fields_name_coordinates_and_orientation_components() {
        assert_eq!(pose_field("field.pose.position.x"), Some("x"));
        assert_eq!(pose_field("field.transform.translation.z"), Some("z"));
        assert_eq!(pose_field("position_y"), Some("y"));
        assert_eq!(pose_field("/pose/orientation/w"), Some("qw"));
        assert_eq!(pose_field("field.pose.orientation.x"), Some("qx"));
        assert_eq!(pose_field("field.twist.linear.x"), None);
        assert_eq!(pose_field("velocity_x"), None);
        assert_eq!(pose_field("x"), None);
    }
}
