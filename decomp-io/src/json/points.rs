//! What a JSON point holds where: every number of an array a coordinate (`[x, y]`, `[x, y, z]`,
//! `[j1, ..., jD]`), or named values - the fields of an object point (`{"x": .., "y": ..,
//! "t": ..}`) or the items of an array point that a `fields` key or `--columns` names
//! (`[x, y, t]` with `"fields": ["x", "y", "t"]` or `--columns x=1,y=2,t=3`).

use decomp_core::MAX_DIM;
use serde_json::{Map, Value};

use crate::{Column, ColumnSpec, TimeUnit};

/// Where a point keeps one value.
#[derive(Debug, Clone, PartialEq)]
enum Key {
    /// An item of an array point, 0-based.
    Item(usize),
    /// A field of an object point (its name as the first point spells it; matched ignoring
    /// case).
    Field(String),
}

impl Key {
    fn of(column: &Column) -> Key {
        match column {
            Column::Position(k) => Key::Item(k - 1),
            Column::Name(n) => Key::Field(n.clone()),
        }
    }

    fn shown(&self) -> String {
        match self {
            Key::Item(i) => format!("item {}", i + 1),
            Key::Field(n) => format!("`{n}`"),
        }
    }
}

/// What a document's points hold where.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Layout {
    /// The coordinates' keys in order; `None`: every item of an array point is a coordinate.
    coords: Option<Vec<Key>>,
    /// The time stamp's key.
    time: Option<Key>,
    /// The orientation's keys, x, y, z, w.
    orientation: Option<[Key; 4]>,
}

/// One point's values.
#[derive(Debug)]
pub(super) struct Point {
    pub coords: Vec<f64>,
    pub time: Option<f64>,
    pub orientation: Option<[f64; 4]>,
}

impl Layout {
    /// Every number of an array point a coordinate.
    pub fn coordinates() -> Self {
        Layout {
            coords: None,
            time: None,
            orientation: None,
        }
    }

    /// The layout `--columns` gives: positions name items of array points, names fields of
    /// object points.
    pub fn from_columns(spec: &ColumnSpec) -> Result<Self, String> {
        if spec.stroke.is_some() {
            return Err("`stroke=` applies to CSV; JSON strokes are arrays of points".into());
        }
        let coords = match &spec.dims {
            Some(d) => d.iter().map(Key::of).collect(),
            None => std::iter::once(&spec.x)
                .chain([&spec.y])
                .chain(spec.z.as_ref())
                .map(Key::of)
                .collect(),
        };
        Ok(Layout {
            coords: Some(coords),
            time: spec.t.as_ref().map(Key::of),
            orientation: spec.q.as_ref().map(|q| q.each_ref().map(Key::of)),
        })
    }

    /// The layout of array points whose items a document's `fields` key names, in order:
    /// `x`, `y`, `z` are coordinates, a time name (`t`, `time`, `timestamp_ms`, ...) the stamp,
    /// `qx`, `qy`, `qz`, `qw` the orientation; other names are left unread.
    pub fn from_field_names(fields: &Value) -> Result<Self, String> {
        let names = fields
            .as_array()
            .and_then(|a| a.iter().map(Value::as_str).collect::<Option<Vec<&str>>>())
            .ok_or("`fields` must be an array of names, for example [\"x\", \"y\", \"t\"]")?;
        let keyed: Vec<(String, Key)> = names
            .iter()
            .enumerate()
            .map(|(i, n)| (n.to_string(), Key::Item(i)))
            .collect();
        Layout::named_in(&keyed).map_err(|e| format!("`fields`: {e}"))
    }

    /// The layout of object points read off the first one's fields: `x`, `y` (and `z`), a time
    /// field (`t`, `time`, `timestamp`, with a unit or not), `qx`, `qy`, `qz`, `qw`.
    pub fn from_object(first: &Map<String, Value>) -> Result<Self, String> {
        let keyed: Vec<(String, Key)> = first
            .keys()
            .map(|k| (k.clone(), Key::Field(k.clone())))
            .collect();
        Layout::named_in(&keyed).map_err(|e| {
            let fields: Vec<&str> = first.keys().map(String::as_str).collect();
            format!(
                "point 1: {e} (its fields: {}; --columns x=NAME,y=NAME names others)",
                fields.join(", ")
            )
        })
    }

    /// The layout of values named `keyed`.
    fn named_in(keyed: &[(String, Key)]) -> Result<Self, String> {
        let find = |name: &str| {
            keyed
                .iter()
                .find(|(n, _)| n.trim().eq_ignore_ascii_case(name))
                .map(|(_, k)| k.clone())
        };
        let (Some(x), Some(y)) = (find("x"), find("y")) else {
            return Err("no `x` and `y`".into());
        };
        let mut coords = vec![x, y];
        coords.extend(find("z"));
        let time = keyed
            .iter()
            .find(|(n, _)| TimeUnit::is_time_column(n))
            .map(|(_, k)| k.clone());
        let q = ["qx", "qy", "qz", "qw"].map(find);
        let orientation = match q {
            [Some(a), Some(b), Some(c), Some(d)] => Some([a, b, c, d]),
            [None, None, None, None] => None,
            _ => return Err("an orientation needs all four of qx, qy, qz, qw".into()),
        };
        Ok(Layout {
            coords: Some(coords),
            time,
            orientation,
        })
    }

    /// The time stamp's name, for the unit it says (`timestamp_ms`); `None` for an item.
    pub fn time_name(&self) -> Option<&str> {
        match &self.time {
            Some(Key::Field(n)) => Some(n),
            _ => None,
        }
    }

    /// Whether points carry time stamps.
    pub fn timed(&self) -> bool {
        self.time.is_some()
    }

    /// Whether points carry orientations.
    pub fn oriented(&self) -> bool {
        self.orientation.is_some()
    }

    /// What the layout reads, for a note: `coordinates from x, y; time from time`; `None` when
    /// every number is a coordinate.
    pub fn note(&self) -> Option<String> {
        let coords = self.coords.as_ref()?;
        let shown = |keys: &[Key]| keys.iter().map(Key::shown).collect::<Vec<_>>().join(", ");
        let mut s = format!("coordinates from {}", shown(coords));
        if let Some(t) = &self.time {
            s += &format!("; time from {}", t.shown());
        }
        if let Some(q) = &self.orientation {
            s += &format!("; orientation from {}", shown(q));
        }
        Some(s)
    }

    /// Reads point `n` (1-based).
    pub fn read(&self, p: &Value, n: usize) -> Result<Point, String> {
        let value = |key: &Key| -> Result<f64, String> {
            let v = match (key, p) {
                (Key::Item(i), Value::Array(a)) => a.get(*i).ok_or_else(|| {
                    format!(
                        "point {n} has {} items; {} is missing",
                        a.len(),
                        key.shown()
                    )
                })?,
                (Key::Field(f), Value::Object(m)) => {
                    field(m, f).ok_or_else(|| format!("point {n} has no {}", key.shown()))?
                }
                (Key::Field(_), Value::Array(_)) => {
                    return Err(format!(
                        "point {n} is an array, whose values have no names; give positions \
                         (--columns x=1,y=2,t=3)"
                    ));
                }
                (Key::Item(_), Value::Object(_)) => {
                    return Err(format!(
                        "point {n} is an object; name its fields (--columns x=NAME,y=NAME)"
                    ));
                }
                _ => return Err(not_a_point(n)),
            };
            v.as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("point {n}: {} is not a finite number: {v}", key.shown()))
        };
        let coords = match &self.coords {
            None => match p {
                Value::Array(a) => a
                    .iter()
                    .map(|c| c.as_f64().filter(|v| v.is_finite()))
                    .collect::<Option<Vec<f64>>>()
                    .ok_or_else(|| format!("point {n}: coordinates must be finite numbers"))?,
                Value::Object(_) => {
                    return Err(format!(
                        "point {n} is an object, and the first point an array"
                    ));
                }
                _ => return Err(not_a_point(n)),
            },
            Some(keys) => keys.iter().map(value).collect::<Result<_, _>>()?,
        };
        if !(2..=MAX_DIM).contains(&coords.len()) {
            return Err(format!(
                "point {n} has {} coordinates; expected 2 to {MAX_DIM}",
                coords.len()
            ));
        }
        let time = self.time.as_ref().map(value).transpose()?;
        let orientation = match &self.orientation {
            None => None,
            Some([a, b, c, d]) => Some([value(a)?, value(b)?, value(c)?, value(d)?]),
        };
        Ok(Point {
            coords,
            time,
            orientation,
        })
    }
}

/// The field `name` of `m`, spelled as given or in another case.
fn field<'a>(m: &'a Map<String, Value>, name: &str) -> Option<&'a Value> {
    m.get(name).or_else(|| {
        m.iter()
            .find(|(k, _)| k.trim().eq_ignore_ascii_case(name.trim()))
            .map(|(_, v)| v)
    })
}

fn not_a_point(n: usize) -> String {
    format!("point {n} is not an array of 2 to {MAX_DIM} numbers or an object with x and y")
}

/// Whether `v` is a point rather than a stroke: an array that starts with a number, or an
/// object without a `points` field.
pub(super) fn is_point(v: &Value) -> bool {
    match v {
        Value::Array(a) => a.first().is_some_and(Value::is_number),
        Value::Object(m) => !m.contains_key("points"),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(layout: &Layout, text: &str) -> Result<Point, String> {
        layout.read(&serde_json::from_str(text).unwrap(), 1)
    }

    #[test]
    fn object_points_name_their_values() {
        let first: Value =
            serde_json::from_str(r#"{"X": 1, "y": 2, "time": 5, "p": 0.3}"#).unwrap();
        let layout = Layout::from_object(first.as_object().unwrap()).unwrap();
        let p = layout.read(&first, 1).unwrap();
        assert_eq!((p.coords, p.time), (vec![1.0, 2.0], Some(5.0)));
        assert_eq!(layout.time_name(), Some("time"));
        assert_eq!(
            layout.note().unwrap(),
            "coordinates from `X`, `y`; time from `time`"
        );
        let e = point(&layout, r#"{"x": 1, "time": 2}"#).unwrap_err();
        assert_eq!(e, "point 1 has no `y`");
        let e = point(&layout, r#"{"x": 1, "y": "a", "time": 2}"#).unwrap_err();
        assert!(e.contains("`y` is not a finite number"), "{e}");
        let lone: Value = serde_json::from_str(r#"{"a": 1, "b": 2}"#).unwrap();
        let e = Layout::from_object(lone.as_object().unwrap()).unwrap_err();
        assert!(e.contains("its fields: a, b"), "{e}");
    }

    #[test]
    fn a_third_item_is_time_only_when_named() {
        let triple = r#"[1, 2, 3]"#;
        assert_eq!(
            point(&Layout::coordinates(), triple).unwrap().coords.len(),
            3
        );
        let fields: Value = serde_json::from_str(r#"["x", "y", "t"]"#).unwrap();
        let layout = Layout::from_field_names(&fields).unwrap();
        let p = point(&layout, triple).unwrap();
        assert_eq!((p.coords, p.time), (vec![1.0, 2.0], Some(3.0)));
        let spec = ColumnSpec::parse("x=1,y=2,t=3").unwrap();
        let p = point(&Layout::from_columns(&spec).unwrap(), triple).unwrap();
        assert_eq!(p.time, Some(3.0));
        let e = point(&layout, "[1, 2]").unwrap_err();
        assert_eq!(e, "point 1 has 2 items; item 3 is missing");
        let spec = ColumnSpec::parse("x=px,y=py").unwrap();
        let e = point(&Layout::from_columns(&spec).unwrap(), triple).unwrap_err();
        assert!(e.contains("give positions"), "{e}");
    }
}
