//! The unit of a file's time stamps: given, or told by the time column's name, by stamps that
//! read as a calendar date, or by the sampling rate the steps between stamps make (issue 29).
//! decomp's times are in seconds from here on: a result's `t_start`, `t_end`, `times` and rest
//! durations, and `--min-rest 0.25s`.

use std::fmt;

/// The unit of time stamps in an input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TimeUnit {
    /// Seconds.
    Seconds,
    /// Milliseconds (tablets, web apps, epoch milliseconds).
    Milliseconds,
    /// Microseconds.
    Microseconds,
    /// Nanoseconds (ROS: `%time` and `header.stamp`).
    Nanoseconds,
}

/// The sampling rates that are plausible for a demonstration, Hz: a rate outside them after the
/// unit is chosen is worth a warning.
pub const PLAUSIBLE_RATES: (f64, f64) = (1.0, 100_000.0);

/// The rate a unit is chosen nearest to (in ratio) when neither the column's name nor a calendar
/// date tells the unit: tablets sample at 100-240 Hz, arms log at 100-1000 Hz.
const TYPICAL_RATE: f64 = 200.0;

/// Stamps from 2000-01-01 to 2100-01-01, in seconds since 1970: a first stamp that falls here in
/// one unit is taken to be a date in that unit.
const EPOCH_RANGE: (f64, f64) = (946_684_800.0, 4_102_444_800.0);

impl TimeUnit {
    /// Every unit, from the largest.
    pub const ALL: [TimeUnit; 4] = [
        TimeUnit::Seconds,
        TimeUnit::Milliseconds,
        TimeUnit::Microseconds,
        TimeUnit::Nanoseconds,
    ];

    /// One of these in seconds.
    pub fn seconds(self) -> f64 {
        match self {
            TimeUnit::Seconds => 1.0,
            TimeUnit::Milliseconds => 1e-3,
            TimeUnit::Microseconds => 1e-6,
            TimeUnit::Nanoseconds => 1e-9,
        }
    }

    /// The unit's short name: `s`, `ms`, `us`, `ns`.
    pub fn short(self) -> &'static str {
        match self {
            TimeUnit::Seconds => "s",
            TimeUnit::Milliseconds => "ms",
            TimeUnit::Microseconds => "us",
            TimeUnit::Nanoseconds => "ns",
        }
    }

    /// `s`, `ms`, `us` (or `µs`), `ns`; `auto` is `None` (decided from the input).
    ///
    /// ```
    /// use decomp_io::TimeUnit;
    /// assert_eq!(TimeUnit::parse("ms"), Ok(Some(TimeUnit::Milliseconds)));
    /// assert_eq!(TimeUnit::parse("auto"), Ok(None));
    /// assert!(TimeUnit::parse("hours").is_err());
    /// ```
    pub fn parse(s: &str) -> Result<Option<TimeUnit>, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "auto" => Ok(None),
            "s" | "sec" | "seconds" => Ok(Some(TimeUnit::Seconds)),
            "ms" | "milliseconds" => Ok(Some(TimeUnit::Milliseconds)),
            "us" | "µs" | "microseconds" => Ok(Some(TimeUnit::Microseconds)),
            "ns" | "nanoseconds" => Ok(Some(TimeUnit::Nanoseconds)),
            other => Err(format!(
                "`{other}` is not a time unit: use s, ms, us, ns or auto"
            )),
        }
    }

    /// The unit a time column's header names, if it names one: a last word (split at anything
    /// but letters) `s`, `sec`, `secs`, `seconds`, `ms`, `msec`, `millis`, `milliseconds`, `us`,
    /// `usec`, `micros`, `microseconds`, `ns`, `nsec`, `nanos`, `nanoseconds` (`timestamp_ms`,
    /// `Time (s)`, `t[us]`), and ROS 1's `%time` and `field.header.stamp`, which are in
    /// nanoseconds.
    ///
    /// ```
    /// use decomp_io::TimeUnit;
    /// assert_eq!(TimeUnit::from_column_name("timestamp_ms"), Some(TimeUnit::Milliseconds));
    /// assert_eq!(TimeUnit::from_column_name("%time"), Some(TimeUnit::Nanoseconds));
    /// assert_eq!(TimeUnit::from_column_name("Time (s)"), Some(TimeUnit::Seconds));
    /// assert_eq!(TimeUnit::from_column_name("time"), None);
    /// ```
    pub fn from_column_name(name: &str) -> Option<TimeUnit> {
        let lower = name.trim().to_ascii_lowercase();
        if is_ros_stamp(&lower) {
            return Some(TimeUnit::Nanoseconds);
        }
        unit_word(words(&lower).last()?)
    }
}

/// ROS 1's stamp columns, in nanoseconds: `%time` and `field.header.stamp` (lower case).
fn is_ros_stamp(lower: &str) -> bool {
    lower == "%time" || lower.ends_with("header.stamp")
}

/// The words of a lower-case column name: its runs of letters.
fn words(lower: &str) -> Vec<&str> {
    lower
        .split(|c: char| !c.is_ascii_alphabetic() && c != 'µ')
        .filter(|w| !w.is_empty())
        .collect()
}

/// The unit a word of a column name is: `ms`, `seconds`, `nsec`, ...
fn unit_word(word: &str) -> Option<TimeUnit> {
    match word {
        "s" | "sec" | "secs" | "seconds" => Some(TimeUnit::Seconds),
        "ms" | "msec" | "millis" | "milliseconds" => Some(TimeUnit::Milliseconds),
        "us" | "µs" | "usec" | "micros" | "microseconds" => Some(TimeUnit::Microseconds),
        "ns" | "nsec" | "nanos" | "nanoseconds" => Some(TimeUnit::Nanoseconds),
        _ => None,
    }
}

impl TimeUnit {
    /// The unit in which `stamp` is a date from 2000 to 2100 (seconds, milliseconds,
    /// microseconds or nanoseconds since 1970), if one is.
    ///
    /// ```
    /// use decomp_io::TimeUnit;
    /// assert_eq!(TimeUnit::dated(1.7e12), Some(TimeUnit::Milliseconds));
    /// assert_eq!(TimeUnit::dated(12.5), None);
    /// ```
    pub fn dated(stamp: f64) -> Option<TimeUnit> {
        TimeUnit::ALL
            .into_iter()
            .find(|u| (EPOCH_RANGE.0..EPOCH_RANGE.1).contains(&(stamp * u.seconds())))
    }

    /// Whether a header names a time column (when none is `t` or `time`): `timestamp`, `stamp`
    /// or `elapsed`, or one of these or `t` or `time` followed by a unit (`timestamp_ms`,
    /// `time (s)`, `t_us`); ROS 1's `%time` and `field.header.stamp`.
    ///
    /// ```
    /// use decomp_io::TimeUnit;
    /// assert!(TimeUnit::is_time_column("timestamp_ms"));
    /// assert!(TimeUnit::is_time_column("Time (s)"));
    /// assert!(TimeUnit::is_time_column("%time"));
    /// assert!(!TimeUnit::is_time_column("x"));
    /// ```
    pub fn is_time_column(name: &str) -> bool {
        let lower = name.trim().to_ascii_lowercase();
        if is_ros_stamp(&lower) {
            return true;
        }
        let base = match words(&lower).as_slice() {
            [base] => *base,
            [base, unit] if unit_word(unit).is_some() => *base,
            _ => return false,
        };
        matches!(base, "t" | "time" | "timestamp" | "stamp" | "elapsed")
    }
}

impl fmt::Display for TimeUnit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            TimeUnit::Seconds => "seconds",
            TimeUnit::Milliseconds => "milliseconds",
            TimeUnit::Microseconds => "microseconds",
            TimeUnit::Nanoseconds => "nanoseconds",
        })
    }
}

/// How the unit of an input's stamps was decided, for the note that says so.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeReading {
    /// The unit.
    pub unit: TimeUnit,
    /// Why: `given`, `from the column name ...`, `a date`, or `from the sampling rate`.
    pub because: String,
    /// The median step between stamps, in the input's unit (0 with fewer than two stamps).
    pub median_step: f64,
    /// The sampling rate the median step makes in that unit, Hz (0 when unknown).
    pub rate: f64,
}

impl TimeReading {
    /// The note a command writes: `times read as milliseconds (from the column name
    /// `timestamp_ms`; median step 5, 200 Hz)`, with a warning when the rate is implausible.
    pub fn note(&self) -> String {
        let mut s = format!("times read as {} ({}", self.unit, self.because);
        if self.median_step > 0.0 {
            s += &format!(
                "; median step {}, {} Hz",
                trim(self.median_step),
                trim(self.rate)
            );
        }
        s += ")";
        if self.rate > 0.0 && !(PLAUSIBLE_RATES.0..=PLAUSIBLE_RATES.1).contains(&self.rate) {
            s += &format!(
                "; warning: {} Hz is not a plausible sampling rate - is --time-unit right?",
                trim(self.rate)
            );
        }
        s
    }
}

/// A number as a note writes it: at most 4 significant digits, no trailing zeros.
fn trim(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The unit of the stamps `strokes` (each stroke's stamps, in order): `given` if set, else the
/// unit the time column's name says ([`TimeUnit::from_column_name`]), else the unit in which
/// the first stamp is a date from 2000 to 2100 ([`TimeUnit::dated`]) at a sampling rate within
/// [`PLAUSIBLE_RATES`] (or with no step to tell a rate: a stream's first stamp), else the unit
/// whose sampling rate (1 / the median positive step) lies within [`PLAUSIBLE_RATES`] and is
/// nearest, in ratio, to 200 Hz; seconds when none is or there is no step. `None` without
/// stamps.
///
/// ```
/// use decomp_io::{TimeUnit, choose_time_unit};
/// // A tablet's stamps in milliseconds at 200 Hz, with an unnamed unit.
/// let stamps: Vec<f64> = (0..50).map(|k| 5.0 * k as f64).collect();
/// let r = choose_time_unit(None, Some("time"), &[&stamps]).unwrap();
/// assert_eq!(r.unit, TimeUnit::Milliseconds);
/// assert_eq!(r.rate, 200.0);
/// ```
pub fn choose_time_unit(
    given: Option<TimeUnit>,
    column: Option<&str>,
    strokes: &[&[f64]],
) -> Option<TimeReading> {
    let first = strokes.iter().find_map(|s| s.first().copied())?;
    let mut steps: Vec<f64> = strokes
        .iter()
        .flat_map(|s| s.windows(2).map(|w| w[1] - w[0]))
        .filter(|d| *d > 0.0 && d.is_finite())
        .collect();
    steps.sort_by(f64::total_cmp);
    let median_step = steps.get(steps.len() / 2).copied().unwrap_or(0.0);
    let rate_in = |u: TimeUnit| {
        if median_step > 0.0 {
            1.0 / (median_step * u.seconds())
        } else {
            0.0
        }
    };
    let reading = |unit: TimeUnit, because: String| TimeReading {
        unit,
        because,
        median_step,
        rate: rate_in(unit),
    };
    if let Some(unit) = given {
        return Some(reading(unit, "given".into()));
    }
    if let Some(name) = column
        && let Some(unit) = TimeUnit::from_column_name(name)
    {
        return Some(reading(unit, format!("from the column name `{name}`")));
    }
    let plausible_in = |u: TimeUnit| (PLAUSIBLE_RATES.0..=PLAUSIBLE_RATES.1).contains(&rate_in(u));
    // A date, at a plausible rate in the same unit (a counter since boot can look like a date
    // in the wrong unit, but not at a plausible rate too).
    if let Some(unit) = TimeUnit::dated(first).filter(|&u| median_step == 0.0 || plausible_in(u)) {
        return Some(reading(unit, "the stamps are dates".into()));
    }
    if median_step == 0.0 {
        return Some(reading(
            TimeUnit::Seconds,
            "no step between stamps tells the unit; --time-unit does".into(),
        ));
    }
    let plausible = TimeUnit::ALL
        .into_iter()
        .filter(|&u| plausible_in(u))
        .min_by(|&a, &b| {
            let off = |u| (rate_in(u) / TYPICAL_RATE).ln().abs();
            off(a).total_cmp(&off(b))
        });
    Some(match plausible {
        Some(unit) => reading(unit, "from the sampling rate".into()),
        None => reading(TimeUnit::Seconds, "no unit makes a plausible rate".into()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steady(step: f64, start: f64) -> Vec<f64> {
        (0..100).map(|k| start + step * k as f64).collect()
    }

    #[test]
    fn the_rate_tells_the_unit_of_common_loggers() {
        for (step, unit) in [
            (0.005, TimeUnit::Seconds),     // 200 Hz in s
            (0.001, TimeUnit::Seconds),     // 1 kHz in s
            (0.01, TimeUnit::Seconds),      // 100 Hz in s
            (5.0, TimeUnit::Milliseconds),  // a tablet at 200 Hz
            (33.0, TimeUnit::Milliseconds), // video at 30 Hz
            (1.0, TimeUnit::Milliseconds),  // 1 kHz in ms
            (1000.0, TimeUnit::Microseconds),
            (4166.0, TimeUnit::Microseconds),
            (2e6, TimeUnit::Nanoseconds), // 500 Hz in ns
        ] {
            let stamps = steady(step, 0.0);
            let r = choose_time_unit(None, Some("t"), &[&stamps]).unwrap();
            assert_eq!(r.unit, unit, "step {step}");
        }
    }

    #[test]
    fn names_and_dates_come_before_the_rate() {
        let ms = steady(5.0, 0.0);
        let r = choose_time_unit(None, Some("time_us"), &[&ms]).unwrap();
        assert_eq!(r.unit, TimeUnit::Microseconds);
        assert!(r.note().contains("warning"), "{}", r.note()); // 200 kHz
        // Epoch milliseconds and nanoseconds, under an unnamed column.
        let epoch_ms = steady(5.0, 1.7e12);
        let r = choose_time_unit(None, Some("Time"), &[&epoch_ms]).unwrap();
        assert_eq!((r.unit, r.rate), (TimeUnit::Milliseconds, 200.0));
        let epoch_ns = steady(2e6, 1.7e18);
        assert_eq!(
            choose_time_unit(None, None, &[&epoch_ns]).unwrap().unit,
            TimeUnit::Nanoseconds
        );
        // Given wins over all.
        let r = choose_time_unit(Some(TimeUnit::Seconds), Some("%time"), &[&epoch_ns]).unwrap();
        assert_eq!(r.unit, TimeUnit::Seconds);
        assert!(choose_time_unit(None, None, &[]).is_none());
        // One stamp (a stream's first): a date says its unit, else seconds.
        let one = choose_time_unit(None, None, &[&[1.7e12]]).unwrap();
        assert_eq!(one.unit, TimeUnit::Milliseconds);
        let one = choose_time_unit(None, None, &[&[5.0]]).unwrap();
        assert_eq!(one.unit, TimeUnit::Seconds);
        assert!(!one.note().contains("median step"), "{}", one.note());
    }

    #[test]
    fn a_note_says_what_was_chosen_and_why() {
        let stamps = steady(5.0, 0.0);
        let r = choose_time_unit(None, Some("timestamp_ms"), &[&stamps]).unwrap();
        assert_eq!(
            r.note(),
            "times read as milliseconds (from the column name `timestamp_ms`; median step 5, 200 Hz)"
        );
    }
}
