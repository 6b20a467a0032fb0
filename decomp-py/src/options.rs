//! The solver's keyword arguments, made from the one table of solver options in the core
//! (`decomp_core::SOLVER_OPTIONS`), from which the command line's flags are made too: each
//! keyword is a flag's name with `_` for `-`, with the same default, values and checks.

use decomp_core::{OptionValues, Options, SOLVER_OPTIONS, STRATEGY};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

use crate::error;

/// A keyword's value as the command line would write it: a string as it is, an integer or a
/// float in its shortest exact decimal form, `False` as `off`; `None` means "not given".
fn value_text(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Option<String>> {
    if v.is_none() {
        return Ok(None);
    }
    if v.is_instance_of::<PyBool>() {
        return match v.extract::<bool>()? {
            false => Ok(Some("off".to_string())),
            true => Err(error(format!(
                "option `{name}`: True is not a value; give one (see decomp.solver_options())"
            ))),
        };
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(Some(v.str()?.to_string()));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(Some(format!("{}", v.extract::<f64>()?)));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Some(v.extract::<String>()?));
    }
    Err(error(format!(
        "option `{name}`: expected a string or a number, got {}",
        v.get_type().name()?
    )))
}

/// The options of `strategy` (None: the default) and the keyword arguments in `kwargs`; an
/// unknown keyword is an error that lists the known ones.
pub(crate) fn solver_options(
    strategy: Option<&str>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Options> {
    let mut values = OptionValues::default();
    if let Some(s) = strategy {
        values.set(STRATEGY, s).map_err(error)?;
    }
    if let Some(kwargs) = kwargs {
        for (key, value) in kwargs.iter() {
            let key: String = key.extract()?;
            if decomp_core::solver_option(&key).is_none() {
                // Refused, with the list of the known options.
                values.set(&key, "").map_err(error)?;
            }
            if let Some(text) = value_text(&key, &value)? {
                values.set(&key, text).map_err(error)?;
            }
        }
    }
    values.options().map_err(error)
}

/// Every solver option as a dict: `name` (the keyword), `flag` (the command line's), `default`
/// (the value, or None when the strategy, set or demonstration decides it), `decided` (how it
/// is decided, or None), `values` (the names a choice takes) and `help`.
#[pyfunction]
#[pyo3(name = "solver_options")]
pub(crate) fn solver_options_table(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    SOLVER_OPTIONS
        .iter()
        .map(|o| {
            let d = PyDict::new(py);
            d.set_item("name", o.name)?;
            d.set_item("flag", o.flag())?;
            d.set_item("default", o.default.value())?;
            let decided = match o.default {
                decomp_core::OptionDefault::Decided(how) => Some(how),
                _ => None,
            };
            d.set_item("decided", decided)?;
            let names: Vec<&str> = (o.values)().into_iter().map(|(n, _)| n).collect();
            d.set_item("values", names)?;
            d.set_item("help", o.help)?;
            Ok(d)
        })
        .collect()
}
