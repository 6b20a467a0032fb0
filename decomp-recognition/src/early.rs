//! Early recognition of a stream: the label of the reading so far, as the samples arrive
//! (`decomp stream --model`, Python's `decomp.Stream(model=...)`).

use decomp_core::{FinalSegment, PrimitiveSource, Segment, Stream};

use serde_json::{Value, json};

use crate::{Curve, Model, Prediction, Progress, Result, descriptor, segment_curve};

/// Labels a stream while it is read: show it each sample pushed into a [`Stream`]
/// ([`StreamLabels::observe`], which keeps its [`Progress`]) and, after each push, the stream
/// and the segments the push made final ([`StreamLabels::update`]); after
/// [`Stream::finish`], the rest ([`StreamLabels::finished`]). It labels the curve drawn by the
/// final segments followed by the samples not yet final as they read now (the stream's last
/// reading when it covers every sample read, else [`Stream::read_ahead`]), a partial
/// demonstration that has come as far as the samples observed ([`Model::nearest_partial`]),
/// and says so whenever a segment became final or the label changed. The label is recomputed
/// when segments became final and when the stream has grown by more than 1/64 of the samples
/// it had the last time (for a letter, every few samples; for a long stream O(log n) searches
/// between final segments). At the end, [`StreamLabels::last`] labels the whole reading
/// against the whole references ([`Model::nearest`], what `decomp classify predict` does).
///
/// ```
/// use decomp_core::{Brush, Options, Sample, Stream, Trajectory};
/// use decomp_recognition::{Model, StreamLabels};
/// let set = primitives_minjerk::builtin("minjerk-7")?;
/// let letter = |corner: [f64; 2]| {
///     let points: Vec<[f64; 2]> = (0..=60)
///         .map(|k| {
///             let t = k as f64 / 30.0;
///             if k <= 30 { [0.0, 1.0 - t] } else { [corner[0] * (t - 1.0), corner[1] * (t - 1.0)] }
///         })
///         .collect();
///     Trajectory::from_xy(&points).unwrap()
/// };
/// let items = vec![
///     ("l".to_string(), "L".to_string(), letter([1.0, 0.0])),
///     ("v".to_string(), "V".to_string(), letter([0.5, 1.0])),
/// ];
/// let model = Model::train(&set, &Options::default(), &items)?;
/// let mut labels = StreamLabels::new(model);
/// let mut stream = Stream::new(&set, Options::default().brush(Brush::DrawingArea(1.0)))?;
/// let mut said = Vec::new();
/// let l = letter([1.0, 0.0]);
/// for k in 0..l.len() {
///     let finals = stream.push(&Sample::at(l.sample(k)))?;
///     labels.observe(l.sample(k));
///     said.extend(labels.update(&stream, &finals)?);
/// }
/// let (rest, _) = stream.finish()?;
/// labels.finished(&set, &rest)?;
/// assert_eq!(labels.last()?.map(|p| p.label), Some("L".to_string()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct StreamLabels {
    model: Model,
    /// What the final segments drew.
    drawn: Option<Curve>,
    /// How far the samples observed have come.
    progress: Progress,
    /// The samples read when the label was last computed, and that label.
    computed_at: usize,
    label: Option<String>,
}

impl StreamLabels {
    /// Labels for a stream read with `model`'s set and options.
    pub fn new(model: Model) -> StreamLabels {
        StreamLabels {
            model,
            drawn: None,
            progress: Progress::new(),
            computed_at: 0,
            label: None,
        }
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// One more sample pushed into the stream (its coordinates), for the [`Progress`] that
    /// labels are judged with.
    pub fn observe(&mut self, coords: &[f64]) {
        self.progress.push(coords);
    }

    /// Takes the stream after a push and the segments the push made final; the label of the
    /// reading so far when a segment became final or the label changed, else None.
    pub fn update<S: PrimitiveSource>(
        &mut self,
        stream: &Stream<S>,
        finals: &[FinalSegment],
    ) -> Result<Option<Prediction>> {
        let set = stream.source();
        self.append_finals(set, finals);
        let read = stream.samples();
        let grown = read > self.computed_at + self.computed_at / 64;
        if finals.is_empty() && !grown {
            return Ok(None);
        }
        // The stream's last reading, or a reading of what is pending now when samples have
        // come since (a stroke's end leaves nothing pending).
        let last_reading = stream.in_progress();
        let covered = last_reading.last().map(|s| s.end + 1);
        let pending = if stream.pending() >= 2 && covered != Some(read) {
            stream.read_ahead()?
        } else {
            last_reading.to_vec()
        };
        self.label_with(set, &pending, read, !finals.is_empty())
    }

    /// Takes the segments [`Stream::finish`] gave (every one final); the label of the whole
    /// reading against the references' beginnings when it changed, else None.
    pub fn finished<S: PrimitiveSource + ?Sized>(
        &mut self,
        set: &S,
        rest: &[FinalSegment],
    ) -> Result<Option<Prediction>> {
        self.append_finals(set, rest);
        self.label_with(set, &[], self.computed_at, !rest.is_empty())
    }

    fn append_finals<S: PrimitiveSource + ?Sized>(&mut self, set: &S, finals: &[FinalSegment]) {
        for s in finals {
            let piece = segment_curve(set, &s.segment).unwrap_or_else(|| {
                let mut c = Curve::new(3.max(s.record.transform.origin.len()));
                c.push(&s.record.transform.origin);
                c
            });
            append(&mut self.drawn, piece);
        }
    }

    /// The label of the final segments' drawing followed by `pending`'s, computed at `read`
    /// samples; returned when it changed or `finalized`.
    fn label_with<S: PrimitiveSource + ?Sized>(
        &mut self,
        set: &S,
        pending: &[Segment],
        read: usize,
        finalized: bool,
    ) -> Result<Option<Prediction>> {
        let mut drawn = self.drawn.clone();
        for s in pending {
            if let Some(piece) = segment_curve(set, s) {
                append(&mut drawn, piece);
            }
        }
        let Some(drawn) = drawn else {
            return Ok(None);
        };
        self.computed_at = read;
        let p = self.model.nearest_partial(&drawn, &self.progress)?;
        let changed = self.label.as_deref() != Some(p.label.as_str());
        self.label = Some(p.label.clone());
        Ok((changed || finalized).then_some(p))
    }

    /// The label of the whole reading (the final segments' drawing) against the whole
    /// references; None before any segment is final.
    pub fn last(&self) -> Result<Option<Prediction>> {
        self.drawn
            .as_ref()
            .map(|d| self.model.nearest(&descriptor(d)))
            .transpose()
    }
}

/// `piece` drawn after `drawing` (it starts the drawing when there is none, or when the
/// widths differ: a stream is of one width).
fn append(drawing: &mut Option<Curve>, piece: Curve) {
    match drawing {
        Some(d) if d.width() == piece.width() => d.extend(&piece),
        _ => *drawing = Some(piece),
    }
}

impl Prediction {
    /// The label line `decomp stream --model` writes (and Python's `Stream.push` returns):
    /// `{"label", "at", "distance", "runner_up", "runner_up_distance"}`, `at` the samples read,
    /// and `"final": true` on the label of the whole reading (`last`).
    pub fn stream_line(&self, at: usize, last: bool) -> Value {
        let mut v = json!({
            "label": self.label,
            "at": at,
            "distance": self.distance,
            "runner_up": self.runner_up.as_ref().map(|r| r.0.clone()),
            "runner_up_distance": self.runner_up.as_ref().map(|r| r.1),
        });
        if last && let Some(o) = v.as_object_mut() {
            o.insert("final".into(), json!(true));
        }
        v
    }
}
