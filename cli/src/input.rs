//! Reading demonstrations for the commands: the `--columns` and `--input-format` flags, and
//! `decomp-io`'s readers with hints for the user.

use std::path::Path;

pub use decomp_io::{Demonstration, Format, ReadOptions};

use crate::error::{CliError, CliResult, display};
use crate::io::read_text;

const CSV_HINT: &str = "expected CSV with a header x,y (or x,y,z, or numbered coordinates \
                        j1..jD; optional t, stroke) or 2-64 numbers per line; --columns \
                        x=COL,y=COL,... or dims=COL,COL,... picks other columns, --delimiter \
                        ,|;|tab|space and --decimal-comma force how it is split and read";
const JSON_HINT: &str = "expected a JSON array of points [[x, y], ...] or {\"x\": .., \"y\": .., \
                         \"t\": ..}, an array of strokes (arrays of points or {\"points\": [...]}), \
                         {\"strokes\": [...]}, or Quick, Draw!'s {\"drawing\": [...]} (docs/guide/src/json.md)";

/// Writes the notes of reading `demo` (the unit its times were read in) to standard error.
pub fn say_notes(demo: &Demonstration) {
    for note in &demo.notes {
        eprintln!("note: {}: {note}", demo.label);
    }
}

/// The kinds of note already said, for commands that read many files: a kind is a note's text
/// before its first ` (`, so `times read as milliseconds (...)` is said once for all files.
#[derive(Debug, Default)]
pub struct SaidOnce(std::sync::Mutex<std::collections::HashSet<String>>);

impl SaidOnce {
    /// Whether `note`'s kind is said for the first time (and marks it said).
    pub fn first_time(&self, note: &str) -> bool {
        let kind = note_kind(note).to_string();
        self.0.lock().map(|mut s| s.insert(kind)).unwrap_or(true)
    }
}

/// A note's kind: its text before the first ` (`.
pub fn note_kind(note: &str) -> &str {
    note.split(" (").next().unwrap_or(note)
}

/// Reads `path` (`-` for standard input).
pub fn read_demonstration(path: &Path, options: &ReadOptions) -> CliResult<Demonstration> {
    let text = read_text(path)?;
    let label = display(path);
    Demonstration::from_text(&text, &label, options).map_err(|e| {
        let format = options.format.unwrap_or_else(|| Format::guess(path, &text));
        let hint = match (&e, format) {
            (decomp_io::Error::Columns(_), _) => None,
            (_, Format::Json) => Some(JSON_HINT),
            _ => Some(CSV_HINT),
        };
        let error = CliError::in_file(path, e);
        match hint {
            Some(h) => error.hint(h),
            None => error,
        }
    })
}

/// Input flags shared by the commands that read demonstrations.
#[derive(Debug, Clone, clap::Args)]
pub struct ReadArgs {
    /// Columns: `x=COL,y=COL[,z=COL][,t=COL][,stroke=COL]`, COL a header name or a 1-based
    /// position (default: the header's x, y, z, t, stroke, or 2-3 unnamed columns); of JSON
    /// points, positions name array items (`x=1,y=2,t=3`) and names object fields.
    #[arg(long, value_name = "SPEC")]
    pub columns: Option<String>,
    /// Input format [default: from the extension, else JSON if it starts with `[` or `{`].
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub input_format: Option<InputFormatArg>,
    /// CSV delimiter: `,`, `;`, `tab` or `space` (runs of white space) [default: from the first
    /// line: a tab if it has one, else `;`, else `,`, else spaces].
    #[arg(long, value_name = "D", value_parser = parse_delimiter)]
    pub delimiter: Option<char>,
    /// Reads `0,5` as 0.5 whatever the delimiter (with `,`, such fields must be quoted, as
    /// spreadsheets write them) [default: with `;` and tab delimiters only].
    #[arg(long)]
    pub decimal_comma: bool,
    /// A pen column (a tablet's 0/1 pen-down flag or its pressure), by header name or 1-based
    /// position: only samples with the pen down are read, and a stroke ends where it lifts.
    #[arg(long, value_name = "COL")]
    pub pen: Option<String>,
    /// The pen is down where the pen column is above this value.
    #[arg(long, value_name = "V", default_value_t = 0.0, requires = "pen")]
    pub pen_threshold: f64,
    /// The unit of the time stamps: `s`, `ms`, `us`, `ns`, or `auto`: from the time column's
    /// name (`timestamp_ms`, ROS's `%time` in ns), from stamps that are dates (epoch
    /// milliseconds), else from the sampling rate nearest 200 Hz; said in a note. Results'
    /// times are in seconds.
    #[arg(long, value_name = "UNIT", default_value = "auto", value_parser = parse_time_unit)]
    pub time_unit: TimeUnitArg,
}

/// A `--time-unit` value: a unit, or `None` for `auto`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TimeUnitArg(pub Option<decomp_io::TimeUnit>);

fn parse_time_unit(s: &str) -> Result<TimeUnitArg, String> {
    decomp_io::TimeUnit::parse(s).map(TimeUnitArg)
}

/// `--delimiter` values.
fn parse_delimiter(s: &str) -> Result<char, String> {
    match s {
        "," | "comma" => Ok(','),
        ";" | "semicolon" => Ok(';'),
        "tab" | "\\t" | "\t" => Ok('\t'),
        "space" | "whitespace" | " " => Ok(' '),
        other => Err(format!(
            "`{other}` is not a delimiter: use `,`, `;`, `tab` or `space`"
        )),
    }
}

/// `--input-format` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum InputFormatArg {
    /// Delimited text.
    Csv,
    /// JSON points or strokes.
    Json,
}

impl ReadArgs {
    /// The reading options these flags ask for.
    pub fn options(&self) -> CliResult<ReadOptions> {
        let columns = self
            .columns
            .as_deref()
            .map(decomp_io::ColumnSpec::parse)
            .transpose()
            .map_err(|e| CliError::input(format!("--columns: {e}")))?;
        Ok(ReadOptions {
            format: self.input_format.map(|f| match f {
                InputFormatArg::Csv => Format::Csv,
                InputFormatArg::Json => Format::Json,
            }),
            columns,
            delimiter: self.delimiter,
            decimal_comma: self.decimal_comma.then_some(true),
            pen: self.pen.as_deref().map(decomp_io::Column::parse),
            pen_threshold: self.pen_threshold,
            time_unit: self.time_unit.0,
        })
    }
}
