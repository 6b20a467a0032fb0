//! [`SetSpec`]: the one RON format of a primitive set, `(name, precision, mirror, source: ...)`,
//! generic over the family's source, and the parser every family reads it with.

use serde::de::{self, DeserializeOwned, Deserializer};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

/// Precision of a set whose description names none (and whose source gives none): the paper's
/// finer brush, its 51-set's (Section II-B: 2.5 % of the drawing area's shortest side).
pub const DEFAULT_PRECISION: f64 = 0.025;

/// A primitive set as written in a RON file, whatever family its primitives come from:
///
/// ```ron
/// (
///     name: "arcs",          // default: chosen by the loader (a file's stem)
///     precision: 0.025,      // brush width / shortest side of the drawing area
///     mirror: false,         // mirror images about the chord are members too
///     source: Sampled(...),  // the family: MinJerk(...), Dmp(...), Sampled(...), Plugin(...)
/// )
/// ```
///
/// `S` is the family's source: an enum whose variant names the family (`primitives-minjerk`
/// reads `SetSpec<MinJerkSource>`, `primitives-dmp` `SetSpec<DmpSetSource>`, the registry of
/// `primitives-learned` every family at once). The top-level name `Set` may be written or left
/// out; unknown fields are errors; a precision must be a finite number > 0.
///
/// ```
/// use decomp_core::SetSpec;
/// #[derive(Debug, PartialEq, serde::Deserialize, serde::Serialize)]
/// enum Family { Line { length: f64 } }
/// let spec: SetSpec<Family> = SetSpec::from_ron_str("(name: \"l\", source: Line(length: 2.0))")?;
/// assert_eq!((spec.name.as_deref(), spec.precision), (Some("l"), None));
/// assert_eq!(spec.precision_or_default(), decomp_core::DEFAULT_PRECISION);
/// assert_eq!(SetSpec::from_ron_str(&spec.to_ron())?, spec);
/// let e = SetSpec::<Family>::from_ron_str("(precision: -1.0, source: Line(length: 2.0))").unwrap_err();
/// assert!(e.message.contains("precision"), "{e}");
/// # Ok::<(), decomp_core::RonError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(rename = "Set", deny_unknown_fields)]
pub struct SetSpec<S> {
    /// The set's name.
    #[serde(default, with = "bare", skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Brush width as a fraction of the drawing area's shortest side (Section II-B).
    #[serde(
        default,
        deserialize_with = "bare::positive",
        serialize_with = "bare::serialize",
        skip_serializing_if = "Option::is_none"
    )]
    pub precision: Option<f64>,
    /// Whether mirror images about the chord are members too.
    #[serde(default, with = "bare", skip_serializing_if = "Option::is_none")]
    pub mirror: Option<bool>,
    /// Where the primitives come from.
    pub source: S,
}

impl<S> SetSpec<S> {
    /// A description of `source` with every other field left to its default.
    pub fn new(source: S) -> Self {
        SetSpec {
            name: None,
            precision: None,
            mirror: None,
            source,
        }
    }

    /// The same name, precision and mirror flag with another source.
    pub fn with_source<T>(&self, source: T) -> SetSpec<T> {
        SetSpec {
            name: self.name.clone(),
            precision: self.precision,
            mirror: self.mirror,
            source,
        }
    }

    /// The precision, or [`DEFAULT_PRECISION`] when none is written.
    pub fn precision_or_default(&self) -> f64 {
        self.precision.unwrap_or(DEFAULT_PRECISION)
    }
}

impl<S: Serialize + DeserializeOwned> SetSpec<S> {
    /// Parses a description (a leading byte-order mark is skipped); errors name the line, the
    /// column and, where the parser's words do not, the field.
    pub fn from_ron_str(text: &str) -> Result<Self, RonError> {
        parse_ron(text)
    }

    /// The description as RON, without a top-level name (parses back to an equal description).
    pub fn to_ron(&self) -> String {
        let config = ron::ser::PrettyConfig::new().depth_limit(5);
        // Plain data with finite numbers always serialises.
        ron::ser::to_string_pretty(self, config).unwrap_or_default() + "\n"
    }
}

/// A RON text that does not parse into what it should describe; 1-based line and column.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}, column {column}: {message}")]
pub struct RonError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// What is wrong, naming the field where the parser knows it.
    pub message: String,
}

/// Parses RON text into `T` (a leading byte-order mark is skipped), naming the field of an error
/// where the parser's own words ("Expected float") do not.
pub fn parse_ron<T: DeserializeOwned>(text: &str) -> Result<T, RonError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    ron::from_str(text).map_err(|e| {
        let (line, column) = (e.span.start.line, e.span.start.col);
        let mut message = e.code.to_string();
        if !message.contains('`')
            && let Some(field) = field_before(text, line, column)
        {
            message = format!("{field}: {message}");
        }
        RonError {
            line,
            column,
            message,
        }
    })
}

/// The name of the field whose value starts before 1-based (`line`, `column`) of `text`: the
/// last `identifier:` before that place.
fn field_before(text: &str, line: usize, column: usize) -> Option<&str> {
    let start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let rest = text.get(start..)?;
    let offset = rest
        .char_indices()
        .nth(column.saturating_sub(1))
        .map_or(rest.len(), |(i, _)| i);
    let before = &text[..start + offset];
    let mut search = before;
    while let Some(colon) = search.rfind(':') {
        let head = search[..colon].trim_end();
        // Just after the last character that cannot be in an identifier (which may be wider
        // than a byte).
        let ident_start = head
            .char_indices()
            .rfind(|&(_, c)| !(c.is_ascii_alphanumeric() || c == '_'))
            .map_or(0, |(i, c)| i + c.len_utf8());
        let ident = &head[ident_start..];
        if !ident.is_empty() && !ident.starts_with(|c: char| c.is_ascii_digit()) {
            return Some(ident);
        }
        search = &search[..colon];
    }
    None
}

/// Optional fields written as the bare value (`precision: 0.05`, not `Some(0.05)`):
/// `#[serde(default, with = "decomp_core::bare", skip_serializing_if = "Option::is_none")]`.
pub mod bare {
    use super::*;

    /// Reads the bare value as `Some`.
    pub fn deserialize<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
        d: D,
    ) -> Result<Option<T>, D::Error> {
        T::deserialize(d).map(Some)
    }

    /// Writes the value bare (only called when present).
    pub fn serialize<S: Serializer, T: Serialize>(
        value: &Option<T>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        match value {
            Some(v) => v.serialize(s),
            None => s.serialize_none(),
        }
    }

    /// Reads a precision: a finite number > 0.
    pub fn positive<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        let v = f64::deserialize(d).map_err(|e| de::Error::custom(format!("precision: {e}")))?;
        if v.is_finite() && v > 0.0 {
            Ok(Some(v))
        } else {
            Err(de::Error::custom(format!(
                "precision must be a finite number > 0, got {v}"
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
    enum Family {
        Line { length: f64 },
    }

    #[test]
    fn the_envelope_reads_and_writes_every_field() {
        let text = "\u{feff}// a set\nSet(name: \"l\", precision: 0.05, mirror: true, source: Line(length: 1.5))";
        let spec: SetSpec<Family> = SetSpec::from_ron_str(text).unwrap();
        assert_eq!(
            spec,
            SetSpec {
                name: Some("l".into()),
                precision: Some(0.05),
                mirror: Some(true),
                source: Family::Line { length: 1.5 }
            }
        );
        let written = spec.to_ron();
        assert!(written.starts_with('('), "{written}");
        assert_eq!(SetSpec::from_ron_str(&written), Ok(spec));
    }

    #[test]
    fn errors_name_line_column_and_field() {
        let e = SetSpec::<Family>::from_ron_str(
            "(name: \"x\",\n precision: \"big\",\n source: Line(length: 1.0))",
        )
        .unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.message.contains("precision"), "{e}");
        let e =
            SetSpec::<Family>::from_ron_str("(colour: 3, source: Line(length: 1.0))").unwrap_err();
        assert!(e.message.contains("colour"), "{e}");
        for bad in ["0.0", "-1.0", "inf", "NaN"] {
            let text = format!("(precision: {bad}, source: Line(length: 1.0))");
            assert!(SetSpec::<Family>::from_ron_str(&text).is_err(), "{bad}");
        }
    }
}
