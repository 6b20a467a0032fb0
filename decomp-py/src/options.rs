//! The solver's keyword arguments, read as `decomp decompose` reads its flags.

use decomp_core::{Alignment, Anchors, Brush, Options, RestRule, StopRule, Strategy};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error;

/// The options of `strategy` and the keyword arguments in `kwargs` (an unknown keyword is an
/// error that lists the known ones).
pub(crate) fn solver_options(
    strategy: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Options> {
    const KNOWN: [&str; 12] = [
        "align",
        "stop_rule",
        "tolerance",
        "precision",
        "drawing_area",
        "brush",
        "area_floor",
        "noise",
        "anchors",
        "min_rest",
        "timeout",
        "max_iterations",
    ];
    let mut o = Options::default();
    o.strategy = strategy.parse::<Strategy>().map_err(error)?;
    let Some(kwargs) = kwargs else {
        return Ok(o);
    };
    let get = |name: &str| -> PyResult<Option<Bound<'_, PyAny>>> {
        Ok(kwargs.get_item(name)?.filter(|v| !v.is_none()))
    };
    for key in kwargs.keys() {
        let key: String = key.extract()?;
        if !KNOWN.contains(&key.as_str()) {
            return Err(error(format!(
                "unknown option `{key}`; expected one of: {}",
                KNOWN.join(", ")
            )));
        }
    }
    let number = |name: &str| -> PyResult<Option<f64>> {
        get(name)?
            .map(|v| {
                v.extract::<f64>()
                    .map_err(|_| error(format!("{name} must be a number")))
            })
            .transpose()
    };
    if let Some(v) = get("align")? {
        o.alignment = Some(v.extract::<String>()?.parse::<Alignment>().map_err(error)?);
    }
    let tolerance = number("tolerance")?.unwrap_or(StopRule::DEFAULT_TOLERANCE);
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(error(format!(
            "tolerance must be finite and > 0, got {tolerance}"
        )));
    }
    if let Some(v) = get("stop_rule")? {
        let rule = v.extract::<String>()?.parse::<StopRule>().map_err(error)?;
        o.stop_rule = Some(match rule {
            StopRule::Within(_) => StopRule::Within(tolerance),
            other => other,
        });
    }
    o.precision = number("precision")?;
    o.brush = match (
        number("brush")?,
        number("drawing_area")?,
        number("area_floor")?,
    ) {
        (Some(w), _, _) => Brush::Width(w),
        (None, Some(side), _) => Brush::DrawingArea(side),
        (None, None, Some(f)) => Brush::Floored(f),
        (None, None, None) => Brush::Auto,
    };
    if let Some(v) = get("noise")? {
        o.noise = match v.extract::<String>() {
            Ok(s) if s == "auto" => None,
            _ => Some(
                v.extract::<f64>()
                    .map_err(|_| error("noise must be \"auto\" or a number >= 0"))?,
            ),
        };
    }
    if let Some(v) = get("anchors")? {
        o.anchors = Some(v.extract::<String>()?.parse::<Anchors>().map_err(error)?);
    }
    if let Some(v) = get("min_rest")? {
        o.rests = if let Ok(false) = v.extract::<bool>() {
            None
        } else if let Ok(text) = v.extract::<String>() {
            RestRule::parse(&text).map_err(error)?
        } else {
            return Err(error(
                "min_rest must be False or a string like \"0.5s\", \"80\" or \"0.5s,80\"",
            ));
        };
    }
    if let Some(t) = number("timeout")? {
        if !(t.is_finite() && t > 0.0) {
            return Err(error(format!(
                "option `time_limit` (timeout): must be a finite number of seconds > 0, got {t}"
            )));
        }
        o.time_limit = Some(std::time::Duration::from_secs_f64(t.min(1e9)));
    }
    if let Some(v) = get("max_iterations")? {
        o.max_iterations = Some(
            v.extract::<usize>()
                .map_err(|_| error("max_iterations must be a whole number >= 0"))?,
        );
    }
    Ok(o)
}
