//! # decomp-io
//!
//! decomp's inputs and results as files: demonstrations in CSV ([`read_strokes`],
//! [`read_trajectory`], [`write_csv`]) or JSON ([`read_json_strokes`]), read from a path or
//! standard input with the format guessed ([`read_demonstration`]), as a [`Demonstration`] of
//! one or more strokes (which `Decomposer::decompose_drawing` reads with one brush); and result
//! files, checked before use ([`ResultFile`]).
//!
//! ```
//! use decomp_io::{Demonstration, Format, ReadOptions};
//! let demo = Demonstration::from_text("x,y\n0,0\n1,1\n2,0\n", "letter.csv", &ReadOptions::default())?;
//! assert_eq!((demo.strokes.len(), demo.strokes[0].len()), (1, 3));
//! # Ok::<(), decomp_io::Error>(())
//! ```

mod columns;
pub mod csv;
mod demonstration;
mod error;
mod inputs;
mod json;
mod lines;
mod own;
mod result;
mod segments_csv;
mod time_unit;

pub use columns::{Column, ColumnSpec};
pub use csv::{read_strokes, read_trajectory, write_csv};
pub use demonstration::{Demonstration, Dot, Format, ReadOptions, read_demonstration, read_text};
pub use error::{Error, Result};
pub use inputs::{InputFiles, find_inputs, is_data_file};
pub use json::read_json_strokes;
pub use lines::{CsvLines, LineEvent, json_line};
pub use own::{SUMMARY_HEADER, decomp_output, decomp_output_file};
pub use result::{ResultFile, StrokesFile};
pub use segments_csv::{csv_field, segments_csv};
pub use time_unit::{PLAUSIBLE_RATES, TimeReading, TimeUnit, choose_time_unit};
