//! The solver's options as people write them: one table ([`SOLVER_OPTIONS`]) of names,
//! defaults, value syntax and help, from which the command line's flags and the Python
//! package's keyword arguments are both made, and one reading of them ([`OptionValues`]) into
//! [`Options`].
//!
//! An option called `stop_rule` is the flag `--stop-rule` and the keyword `stop_rule=`; its
//! value is text as the command line takes it (`"within"`, `"1.25"`, `"0.25s,50"`, `"off"`),
//! into which the Python package turns its numbers, strings and `False`.

use std::time::Duration;

use crate::{Alignment, Anchors, Brush, Error, Options, RestRule, Result, StopRule, Strategy};

/// The kind of value an option takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ValueKind {
    /// One of the names [`OptionSpec::values`] lists.
    Name,
    /// A number.
    Number,
    /// A whole number >= 0.
    Count,
    /// Text with a syntax of its own (described by the help).
    Text,
}

/// An option's default.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OptionDefault {
    /// This value, as written.
    Value(&'static str),
    /// Decided when the run starts (by the strategy, the set or the demonstration); the text says
    /// how.
    Decided(&'static str),
}

impl OptionDefault {
    /// The default value's text, if it is one value.
    pub fn value(self) -> Option<&'static str> {
        match self {
            OptionDefault::Value(v) => Some(v),
            OptionDefault::Decided(_) => None,
        }
    }

    /// The default as help text shows it: the value, or how it is decided.
    pub fn describe(self) -> &'static str {
        match self {
            OptionDefault::Value(v) | OptionDefault::Decided(v) => v,
        }
    }
}

/// One solver option: its name, value, default and help.
#[derive(Debug, Clone, Copy)]
pub struct OptionSpec {
    /// The name: the Python keyword, and with `-` for `_` the command line's flag.
    pub name: &'static str,
    /// The value's placeholder in help (`F`, `auto|SIGMA`).
    pub value_name: &'static str,
    /// What kind of value it takes.
    pub kind: ValueKind,
    /// For [`ValueKind::Name`]: every name with a line of help.
    pub values: fn() -> Vec<(&'static str, &'static str)>,
    /// The default.
    pub default: OptionDefault,
    /// One or two sentences of help.
    pub help: &'static str,
    /// Options it cannot be given with.
    pub conflicts: &'static [&'static str],
}

impl OptionSpec {
    /// The command line's flag: `--` and the name with `-` for `_`.
    pub fn flag(&self) -> String {
        format!("--{}", self.name.replace('_', "-"))
    }
}

fn no_values() -> Vec<(&'static str, &'static str)> {
    Vec::new()
}

const fn spec(
    name: &'static str,
    value_name: &'static str,
    kind: ValueKind,
    default: OptionDefault,
    help: &'static str,
) -> OptionSpec {
    OptionSpec {
        name,
        value_name,
        kind,
        values: no_values,
        default,
        help,
        conflicts: &[],
    }
}

/// The name of the primitive set's option; the caller resolves the set (by its registry).
pub const SET: &str = "set";
/// The name of the strategy's option.
pub const STRATEGY: &str = "strategy";

/// Every solver option, in the order help lists them. `set` names a primitive set, which the
/// caller resolves; every other option is read by [`OptionValues::options`].
///
/// ```
/// use decomp_core::{OptionDefault, SOLVER_OPTIONS};
/// let tolerance = SOLVER_OPTIONS.iter().find(|o| o.name == "tolerance").unwrap();
/// assert_eq!(tolerance.flag(), "--tolerance");
/// assert_eq!(tolerance.default, OptionDefault::Value("1.25"));
/// ```
pub const SOLVER_OPTIONS: &[OptionSpec] = &[
    spec(
        SET,
        "NAME|PATH",
        ValueKind::Text,
        OptionDefault::Value("minjerk-51"),
        "Primitive set: a built-in name (minjerk-51, minjerk-7) or the path of a RON file.",
    ),
    OptionSpec {
        values: || {
            Strategy::ALL
                .iter()
                .map(|s| (s.as_str(), s.about()))
                .collect()
        },
        ..spec(
            STRATEGY,
            "NAME",
            ValueKind::Name,
            OptionDefault::Value("refined"),
            "Search strategy.",
        )
    },
    OptionSpec {
        values: || {
            Alignment::ALL
                .iter()
                .map(|a| (a.as_str(), a.about()))
                .collect()
        },
        ..spec(
            "align",
            "NAME",
            ValueKind::Name,
            OptionDefault::Decided("arclength for paper, best for refined and optimal"),
            "How samples are paired with primitive points.",
        )
    },
    OptionSpec {
        values: || {
            StopRule::ALL
                .iter()
                .map(|r| (r.kind(), r.about()))
                .collect()
        },
        ..spec(
            "stop_rule",
            "NAME",
            ValueKind::Name,
            OptionDefault::Decided("crossing for paper, within for refined and optimal"),
            "The stop test.",
        )
    },
    spec(
        "tolerance",
        "F",
        ValueKind::Number,
        OptionDefault::Value("1.25"),
        "Tolerance of the stop rule `within`: the largest aligned error accepted, in brush widths.",
    ),
    spec(
        "precision",
        "F",
        ValueKind::Number,
        OptionDefault::Decided("the set's"),
        "Overrides the set's precision (brush width as a fraction of the drawing area).",
    ),
    OptionSpec {
        conflicts: &["brush"],
        ..spec(
            "drawing_area",
            "LEN",
            ValueKind::Number,
            OptionDefault::Decided("from the demonstration"),
            "Shortest side of the drawing area, input units.",
        )
    },
    spec(
        "brush",
        "W",
        ValueKind::Number,
        OptionDefault::Decided("precision x drawing area"),
        "Brush width in input units (overrides precision and drawing area).",
    ),
    OptionSpec {
        conflicts: &["brush", "drawing_area"],
        ..spec(
            "area_floor",
            "F",
            ValueKind::Number,
            OptionDefault::Decided("0.5"),
            "The automatic drawing area is at least F times as wide as long.",
        )
    },
    spec(
        "noise",
        "auto|SIGMA",
        ValueKind::Text,
        OptionDefault::Value("auto"),
        "Measurement noise sigma in input units that the within test allows 3 sigma for; `auto` \
         estimates it from the demonstration, 0 treats the data as exact.",
    ),
    OptionSpec {
        values: || {
            Anchors::ALL
                .iter()
                .map(|a| (a.as_str(), a.about()))
                .collect()
        },
        ..spec(
            "anchors",
            "NAME",
            ValueKind::Name,
            OptionDefault::Decided("samples for paper, least-squares for refined and optimal"),
            "Where the primitives' ends lie.",
        )
    },
    spec(
        "min_rest",
        "SECONDSs|SAMPLES|off",
        ValueKind::Text,
        OptionDefault::Value("0.25s,50"),
        "Shortest rest (the trajectory still within 4 sigma of its noise): `0.5s` for inputs \
         with times, `80` samples for inputs without, both as `0.5s,80`, or `off` to read every \
         sample as movement.",
    ),
    spec(
        "timeout",
        "SECONDS",
        ValueKind::Number,
        OptionDefault::Decided("none"),
        "Time limit per trajectory (each stroke of an input), seconds: a run that runs out keeps \
         the decomposition it has, marked `termination: timeout`.",
    ),
    spec(
        "angle_tolerance",
        "DEG",
        ValueKind::Number,
        OptionDefault::Value("15"),
        "For poses (inputs with orientations): the largest angle, degrees, by which a sample's \
         orientation may leave its segment's (the turn between the segment's ends, or a \
         Cartesian DMP's own orientation channel) before the segment is split.",
    ),
    spec(
        "max_iterations",
        "N",
        ValueKind::Count,
        OptionDefault::Decided("4 n + 100 for n samples"),
        "Caps the iterations of the strategy's main loop; a capped run keeps what it has, marked \
         `termination: iteration-cap`.",
    ),
];

/// The option called `name`.
pub fn solver_option(name: &str) -> Option<&'static OptionSpec> {
    SOLVER_OPTIONS.iter().find(|o| o.name == name)
}

/// Solver options given by name, as text: what a command line or a keyword call supplied.
/// Options not given take their defaults when read.
///
/// ```
/// use decomp_core::{OptionValues, StopRule, Strategy};
/// let mut given = OptionValues::default();
/// given.set("strategy", "paper")?;
/// given.set("stop_rule", "within")?;
/// given.set("tolerance", "2")?;
/// let o = given.options()?;
/// assert_eq!((o.strategy, o.stop_rule), (Strategy::Paper, Some(StopRule::Within(2.0))));
/// assert!(given.set("colour", "red").is_err());
/// # Ok::<(), decomp_core::Error>(())
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OptionValues {
    given: Vec<(&'static str, String)>,
}

fn invalid(name: &'static str, message: String) -> Error {
    Error::InvalidOption { name, message }
}

impl OptionValues {
    /// Gives option `name` the value `text` (a later value replaces an earlier one); an unknown
    /// name is an error listing the known ones.
    pub fn set(&mut self, name: &str, text: impl Into<String>) -> Result<()> {
        let spec = solver_option(name).ok_or_else(|| Error::UnknownName {
            kind: "option",
            name: name.to_string(),
            expected: SOLVER_OPTIONS
                .iter()
                .map(|o| o.name)
                .collect::<Vec<_>>()
                .join(", "),
        })?;
        self.given.retain(|(n, _)| *n != spec.name);
        self.given.push((spec.name, text.into()));
        Ok(())
    }

    /// The value given to `name`, if one was.
    pub fn given(&self, name: &str) -> Option<&str> {
        self.given
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    }

    /// The value of `name`: given, or its default value.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.given(name)
            .or_else(|| solver_option(name).and_then(|o| o.default.value()))
    }

    fn number(&self, name: &'static str) -> Result<Option<f64>> {
        self.get(name)
            .map(|v| {
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| invalid(name, format!("must be a number, got `{v}`")))
            })
            .transpose()
    }

    fn parsed<T: std::str::FromStr<Err = Error>>(&self, name: &'static str) -> Result<Option<T>> {
        self.get(name).map(|v| v.trim().parse::<T>()).transpose()
    }

    /// The options these values ask for, checked: every value in its option's syntax and
    /// range, no two conflicting options given together.
    pub fn options(&self) -> Result<Options> {
        for (name, _) in &self.given {
            let spec = solver_option(name)
                .ok_or_else(|| invalid("options", format!("unknown `{name}`")))?;
            if let Some(other) = spec.conflicts.iter().find(|c| self.given(c).is_some()) {
                return Err(invalid(spec.name, format!("cannot be given with {other}")));
            }
        }
        let mut o = Options::default();
        if let Some(s) = self.parsed::<Strategy>(STRATEGY)? {
            o.strategy = s;
        }
        o.alignment = self.parsed::<Alignment>("align")?;
        let tolerance = self
            .number("tolerance")?
            .unwrap_or(StopRule::DEFAULT_TOLERANCE);
        if !(tolerance.is_finite() && tolerance > 0.0) {
            return Err(invalid(
                "tolerance",
                format!("must be finite and > 0, got {tolerance}"),
            ));
        }
        o.stop_rule = self.parsed::<StopRule>("stop_rule")?.map(|r| match r {
            StopRule::Within(_) => StopRule::Within(tolerance),
            other => other,
        });
        o.precision = self.number("precision")?;
        o.brush = match (
            self.number("brush")?,
            self.number("drawing_area")?,
            self.number("area_floor")?,
        ) {
            (Some(w), _, _) => Brush::Width(w),
            (None, Some(side), _) => Brush::DrawingArea(side),
            (None, None, Some(f)) => Brush::Floored(f),
            (None, None, None) => Brush::Auto,
        };
        o.noise = match self.get("noise").map(str::trim) {
            None | Some("auto") => None,
            Some(v) => match v.parse::<f64>() {
                Ok(sigma) if sigma.is_finite() && sigma >= 0.0 => Some(sigma),
                _ => {
                    return Err(invalid(
                        "noise",
                        format!("must be `auto` or a finite number >= 0, got `{v}`"),
                    ));
                }
            },
        };
        o.anchors = self.parsed::<Anchors>("anchors")?;
        if let Some(text) = self.get("min_rest") {
            o.rests = RestRule::parse(text).map_err(|e| match e {
                Error::InvalidOption { message, .. } => invalid("min_rest", message),
                e => e,
            })?;
        }
        if let Some(t) = self.number("timeout")? {
            if !(t.is_finite() && t > 0.0) {
                return Err(invalid(
                    "timeout",
                    format!("must be a finite number of seconds > 0, got {t}"),
                ));
            }
            o.time_limit = Some(Duration::from_secs_f64(t.min(1e9)));
        }
        if let Some(deg) = self.number("angle_tolerance")? {
            if !(deg.is_finite() && deg > 0.0 && deg <= 180.0) {
                return Err(invalid(
                    "angle_tolerance",
                    format!("must be a number of degrees in (0, 180], got {deg}"),
                ));
            }
            o.angle_tolerance = deg.to_radians();
        }
        if let Some(v) = self.get("max_iterations") {
            let cap = v.trim().parse::<usize>().map_err(|_| {
                invalid(
                    "max_iterations",
                    format!("must be a whole number >= 0, got `{v}`"),
                )
            })?;
            o.max_iterations = Some(cap);
        }
        Ok(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_read_as_the_default_options() {
        assert_eq!(
            OptionValues::default().options().unwrap(),
            Options::default()
        );
        // Every default value, given explicitly, reads the same.
        let mut all = OptionValues::default();
        for o in SOLVER_OPTIONS.iter().filter(|o| o.name != SET) {
            if let Some(v) = o.default.value() {
                all.set(o.name, v).unwrap();
            }
        }
        assert_eq!(all.options().unwrap(), Options::default());
        assert_eq!(
            RestRule::parse("0.25s,50").unwrap(),
            Some(RestRule::default())
        );
        assert_eq!(
            solver_option("tolerance").unwrap().default.value(),
            Some(StopRule::DEFAULT_TOLERANCE.to_string().as_str())
        );
        assert_eq!(
            solver_option(STRATEGY).unwrap().default.value(),
            Some(Strategy::default().as_str())
        );
        assert_eq!(
            solver_option("area_floor").unwrap().default.describe(),
            crate::SHORT_SIDE_FLOOR.to_string()
        );
    }

    #[test]
    fn each_value_is_checked_and_named() {
        let bad = [
            ("tolerance", "-1", "must be finite and > 0"),
            ("tolerance", "x", "must be a number, got `x`"),
            ("noise", "-2", "must be `auto` or a finite number >= 0"),
            ("min_rest", "soon", "expected `off`"),
            ("timeout", "0", "must be a finite number of seconds > 0"),
            ("max_iterations", "2.5", "must be a whole number >= 0"),
            ("align", "sideways", "unknown alignment `sideways`"),
        ];
        for (name, value, says) in bad {
            let mut v = OptionValues::default();
            v.set(name, value).unwrap();
            let e = v.options().unwrap_err().to_string();
            assert!(e.contains(says), "{name}={value}: {e}");
            if !says.starts_with("unknown") {
                assert!(e.contains(&format!("`{name}`")), "{e}");
            }
        }
        let mut v = OptionValues::default();
        v.set("brush", "0.1").unwrap();
        v.set("drawing_area", "3").unwrap();
        assert!(
            v.options()
                .unwrap_err()
                .to_string()
                .contains("cannot be given with brush")
        );
        let e = OptionValues::default()
            .set("colour", "red")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("unknown option `colour`; expected one of: set, strategy, align"),
            "{e}"
        );
    }

    #[test]
    fn names_are_unique_and_conflicts_name_options() {
        for (k, o) in SOLVER_OPTIONS.iter().enumerate() {
            assert!(
                SOLVER_OPTIONS[k + 1..].iter().all(|p| p.name != o.name),
                "{}",
                o.name
            );
            assert!(o.conflicts.iter().all(|c| solver_option(c).is_some()));
            assert_eq!(
                o.kind == ValueKind::Name,
                !(o.values)().is_empty(),
                "{}",
                o.name
            );
        }
        let mut v = OptionValues::default();
        v.set("min_rest", "off").unwrap();
        v.set("max_iterations", "7").unwrap();
        let o = v.options().unwrap();
        assert_eq!((o.rests, o.max_iterations), (None, Some(7)));
    }
}
