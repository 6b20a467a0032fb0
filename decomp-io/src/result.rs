//! Result files: what `decomp decompose --json` and `decomp batch` write, and read back.

use decomp_core::{Decomposition, DecompositionRecord, SegmentRecord};
use serde::{Deserialize, Serialize};

use crate::{Demonstration, Error, Result};

/// A decomposed multi-stroke demonstration: one record per stroke, in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StrokesFile {
    /// The input, as named on the command line.
    pub input: String,
    /// One result per stroke.
    pub strokes: Vec<DecompositionRecord>,
}

/// A result file: a single record for a one-stroke input (the schema in docs/guide/src/json-result.md), or
/// [`StrokesFile`] for several strokes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ResultFile {
    /// Several strokes.
    Strokes(StrokesFile),
    /// One stroke.
    Single(Box<DecompositionRecord>),
}

/// The record of dot `d`, with the settings of `like` (a record of the same run).
fn dot_record(like: &DecompositionRecord, d: &crate::Dot) -> DecompositionRecord {
    let dim = like.dim;
    let p: Vec<f64> = d.point.as_slice()[..dim].to_vec();
    DecompositionRecord {
        set: like.set.clone(),
        strategy: like.strategy,
        alignment: like.alignment,
        stop_rule: like.stop_rule.clone(),
        precision: like.precision,
        brush: like.brush,
        noise: like.noise,
        anchors: like.anchors,
        dim,
        samples: 1,
        max_error: 0.0,
        rmse: 0.0,
        stop_level: like.stop_level,
        iterations: 0,
        termination: decomp_core::Termination::Converged,
        decomposition_points: vec![0],
        segments: vec![SegmentRecord::dot(0, &p, None)],
        reproduction: vec![p.clone()],
        history: Vec::new(),
        demonstration: vec![p],
        times: Vec::new(),
        orientations: Vec::new(),
    }
}

impl ResultFile {
    /// The file for `results` of the strokes of `demo`, each record with its samples.
    ///
    /// The demonstration's dots (strokes of a single sample) take their places among the
    /// strokes, each as a record of one sample and one segment marked `dot`, with the run's
    /// settings.
    pub fn new(demo: &Demonstration, results: &[Decomposition]) -> Self {
        let mut records: Vec<DecompositionRecord> = Vec::new();
        let mut dots = demo.dots.iter().peekable();
        for (k, (r, t)) in results.iter().zip(&demo.strokes).enumerate() {
            let record = r.to_record().with_demonstration(t);
            while let Some(d) = dots.next_if(|d| d.before <= k) {
                records.push(dot_record(&record, d));
            }
            records.push(record);
        }
        // Dots after the last stroke take its settings (borrowed: the record is large).
        let tail: Vec<DecompositionRecord> = match records.last() {
            Some(last) => dots.map(|d| dot_record(last, d)).collect(),
            None => Vec::new(),
        };
        records.extend(tail);
        if records.len() == 1 {
            ResultFile::Single(Box::new(records.remove(0)))
        } else {
            ResultFile::Strokes(StrokesFile {
                input: demo.label.clone(),
                strokes: records,
            })
        }
    }

    /// The per-stroke records.
    pub fn strokes(&self) -> &[DecompositionRecord] {
        match self {
            ResultFile::Strokes(s) => &s.strokes,
            ResultFile::Single(r) => std::slice::from_ref(r),
        }
    }

    /// This file without the per-sample arrays of its strokes
    /// ([`DecompositionRecord::compact`]): what `--compact` writes.
    pub fn compact(&self) -> Self {
        match self {
            ResultFile::Single(r) => ResultFile::Single(Box::new(r.compact())),
            ResultFile::Strokes(s) => ResultFile::Strokes(StrokesFile {
                input: s.input.clone(),
                strokes: s.strokes.iter().map(DecompositionRecord::compact).collect(),
            }),
        }
    }

    /// Whether a stroke is compact ([`DecompositionRecord::is_compact`]): the file holds the
    /// symbols but cannot be drawn.
    pub fn is_compact(&self) -> bool {
        self.strokes().iter().any(DecompositionRecord::is_compact)
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> Result<String> {
        let mut out = Vec::new();
        self.write_json(&mut out)?;
        String::from_utf8(out).map_err(|e| Error::Json {
            line: 0,
            column: 0,
            message: e.to_string(),
        })
    }

    /// Writes the result as [`to_json`](Self::to_json) does, straight to `w` (buffer it:
    /// the JSON is written a number at a time), without holding the text in memory: a
    /// decomposition of 10^6 samples is about 100 MB of JSON.
    pub fn write_json(&self, mut w: impl std::io::Write) -> Result<()> {
        let failed = |message: String| Error::Json {
            line: 0,
            column: 0,
            message,
        };
        serde_json::to_writer_pretty(&mut w, self).map_err(|e| failed(e.to_string()))?;
        w.write_all(b"\n").map_err(|e| failed(e.to_string()))
    }

    /// Reads a result file and checks that it can be drawn: every stroke has as many
    /// demonstration samples as reproduction points, every point at least two finite
    /// coordinates, every segment within the samples. Strokes are counted from 1. A compact
    /// file ([`ResultFile::compact`]) reads with its segments checked against its sample
    /// count; [`ResultFile::is_compact`] says it cannot be drawn.
    ///
    /// ```
    /// use decomp_io::ResultFile;
    /// let e = ResultFile::from_json("{\"points\": []}").unwrap_err();
    /// assert!(e.to_string().contains("not a decomp result"));
    /// ```
    pub fn from_json(text: &str) -> Result<Self> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let file: ResultFile = serde_json::from_str(text).map_err(|e| Error::Json {
            line: e.line(),
            column: e.column(),
            message: format!("not a decomp result: {e}"),
        })?;
        for (k, r) in file.strokes().iter().enumerate() {
            // A compact stroke has no per-sample arrays to check, only its segments.
            let n = if r.is_compact() {
                r.samples
            } else {
                r.reproduction.len()
            };
            let fail = |what: String| Error::Json {
                line: 0,
                column: 0,
                message: format!("stroke {}: {what}", k + 1),
            };
            if !r.is_compact() && r.demonstration.len() != n {
                return Err(fail(format!(
                    "{} demonstration samples for {n} reproduction points (results written \
                     before decomp 0.1 lack the demonstration; decompose again)",
                    r.demonstration.len()
                )));
            }
            if !r.times.is_empty() && r.times.len() != n {
                return Err(fail(format!(
                    "{} times for {n} reproduction points",
                    r.times.len()
                )));
            }
            let short = |p: &Vec<f64>| p.len() < 2 || p.iter().any(|v| !v.is_finite());
            if r.demonstration.iter().chain(&r.reproduction).any(short) {
                return Err(fail("a point has fewer than 2 finite coordinates".into()));
            }
            let outside = |s: &&SegmentRecord| {
                s.end >= n
                    || (s.start >= s.end
                        && !(s.kind() == decomp_core::KindLabel::Dot && s.start == s.end))
            };
            if let Some(s) = r.segments.iter().find(outside) {
                return Err(fail(format!(
                    "segment {}..{} lies outside the {n} samples",
                    s.start, s.end
                )));
            }
        }
        Ok(file)
    }
}
