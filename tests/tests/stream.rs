//! The streaming decomposer (issue 27): the same reading whatever the chunks, segments that are
//! final before the input ends, bounded memory, and clear errors.

use decomp_core::{
    Anchors, Brush, Decomposer, Error, FinalSegment, Options, STREAM_WINDOW, Sample, Stream,
    Trajectory,
};
use decomp_eval::{SyntheticSpec, synthetic_case};

fn streamed(t: &Trajectory, brush: f64, chunk: impl Fn(usize) -> usize) -> Vec<FinalSegment> {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let options = Options::default().brush(Brush::Width(brush));
    let mut stream = Stream::new(&set, options).unwrap();
    let mut out = Vec::new();
    let (mut k, mut call) = (0, 0);
    while k < t.len() {
        let end = (k + chunk(call)).min(t.len());
        for j in k..end {
            out.extend(stream.push(&Sample::at(t.sample(j))).unwrap());
        }
        k = end;
        call += 1;
    }
    let (rest, summary) = stream.finish().unwrap();
    out.extend(rest);
    assert_eq!(summary.samples, t.len());
    assert_eq!(summary.segments, out.len());
    out
}

#[test]
fn a_stream_reads_the_same_whatever_its_chunks_and_covers_every_sample() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let spec = SyntheticSpec {
        parts: 6,
        ..SyntheticSpec::default()
    };
    for index in 0..4 {
        let t = synthetic_case(&set, &spec, 3, index).unwrap().trajectory;
        let brush = Decomposer::new(&set).unwrap().decompose(&t).unwrap().brush;
        let one = streamed(&t, brush, |_| 1);
        let odd = streamed(&t, brush, |call| 1 + (call * 37) % 61);
        let whole = streamed(&t, brush, |_| usize::MAX);
        assert_eq!(one, odd, "case {index}");
        assert_eq!(one, whole, "case {index}");
        // Contiguous, from the first sample to the last, each accepted by the stop test, each
        // final when it was written and never before its own end.
        assert_eq!(one[0].segment.start, 0);
        assert_eq!(one.last().unwrap().segment.end, t.len() - 1);
        for w in one.windows(2) {
            assert_eq!(w[0].segment.end, w[1].segment.start);
            assert!(w[0].final_at <= w[1].final_at);
        }
        for s in &one {
            assert!(s.segment.accepted, "case {index}: {:?}", s.segment);
            assert!(s.final_at > s.segment.end);
            assert_eq!(
                (s.record.start, s.record.end),
                (s.segment.start, s.segment.end)
            );
        }
        // The movements but the last two are written before the input ends.
        assert!(one[..one.len() - 2].iter().any(|s| s.final_at < t.len()));
    }
}

#[test]
fn a_stream_finds_the_primitives_of_the_paper_test() {
    // Three primitives per trajectory: the offline reading recovers 97 of 100 exactly and the
    // stream 76 (`cargo run --release -p decomp-eval --example stream -- 100 3`); here the
    // first 20 cases, of which the stream must find at least two thirds.
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let spec = SyntheticSpec::default();
    let mut exact = 0;
    for index in 0..20 {
        let case = synthetic_case(&set, &spec, 1, index).unwrap();
        let t = &case.trajectory;
        let brush = Decomposer::new(&set).unwrap().decompose(t).unwrap().brush;
        let out = streamed(t, brush, |call| 1 + call % 50);
        let mut points: Vec<usize> = out.iter().map(|s| s.segment.start).collect();
        points.push(t.len() - 1);
        let tol = 0.01 * t.len() as f64;
        exact += usize::from(
            points.len() == case.breakpoints.len()
                && points
                    .iter()
                    .zip(&case.breakpoints)
                    .all(|(&a, &b)| (a as f64 - b as f64).abs() <= tol),
        );
    }
    assert!(3 * exact >= 2 * 20, "{exact} of 20");
}

#[test]
fn a_stream_holds_a_bounded_window_and_reads_strokes_and_dots() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    let options = Options::default().brush(Brush::DrawingArea(1.0));
    let mut stream = Stream::new(&set, options).unwrap();
    // A straight line three windows long: no decomposition point, yet the window stays bounded.
    let n = 3 * STREAM_WINDOW;
    let mut written = Vec::new();
    for k in 0..n {
        let p = [k as f64 / n as f64, 0.0];
        written.extend(stream.push(&Sample::at(&p)).unwrap());
        assert!(stream.pending() <= STREAM_WINDOW);
    }
    assert!(!written.is_empty());
    let tail = stream.end_stroke().unwrap();
    assert!(tail.iter().all(|s| s.stroke == 1));
    // A stroke of one sample is a dot, in stroke 2.
    stream.push(&Sample::at(&[0.5, 0.5])).unwrap();
    let dot = stream.end_stroke().unwrap();
    assert_eq!(dot.len(), 1);
    assert_eq!(dot[0].segment.kind, decomp_core::SegmentKind::Dot);
    assert_eq!((dot[0].segment.start, dot[0].stroke), (n, 2));
    let (rest, summary) = stream.finish().unwrap();
    assert!(rest.is_empty());
    assert_eq!((summary.samples, summary.strokes), (n + 1, 2));
}

#[test]
fn a_stream_refuses_what_it_cannot_read() {
    let set = primitives_minjerk::builtin("minjerk-7").unwrap();
    // No brush: the extent of a stream is not known.
    let e = Stream::new(&set, Options::default()).err().unwrap();
    assert!(
        e.to_string().contains("drawing area or the brush width"),
        "{e}"
    );
    let o = Options::default()
        .brush(Brush::Width(0.1))
        .anchors(Anchors::LeastSquares);
    assert!(Stream::new(&set, o).is_err());
    let o = Options::default().brush(Brush::Width(0.1));
    let mut s = Stream::new(&set, o).unwrap();
    s.push(&Sample::at(&[0.0, 0.0]).timed(0.0)).unwrap();
    let e = s
        .push(&Sample::at(&[f64::NAN, 0.0]).timed(0.1))
        .unwrap_err();
    assert!(matches!(e, Error::NonFinite { index: 1, .. }), "{e}");
    let e = s
        .push(&Sample::at(&[1.0, 0.0, 0.0]).timed(0.1))
        .unwrap_err();
    assert!(matches!(e, Error::RaggedSample { index: 1, .. }), "{e}");
    let e = s.push(&Sample::at(&[1.0, 0.0]).timed(0.0)).unwrap_err();
    assert!(
        matches!(e, Error::TimeNotIncreasing { index: 1, .. }),
        "{e}"
    );
    let e = s.push(&Sample::at(&[1.0, 0.0])).unwrap_err();
    assert!(e.to_string().contains("lacks a time stamp"), "{e}");
    // A refused sample changes nothing: the stream goes on.
    s.push(&Sample::at(&[1.0, 0.0]).timed(0.1)).unwrap();
    let (rest, summary) = s.finish().unwrap();
    assert_eq!((summary.samples, rest.len()), (2, 1));
}

#[test]
fn reading_ahead_covers_every_sample_and_changes_nothing() {
    let set = primitives_minjerk::builtin("minjerk-51").unwrap();
    let spec = SyntheticSpec {
        parts: 6,
        ..SyntheticSpec::default()
    };
    let t = synthetic_case(&set, &spec, 3, 1).unwrap().trajectory;
    let brush = Decomposer::new(&set).unwrap().decompose(&t).unwrap().brush;
    let options = Options::default().brush(Brush::Width(brush));
    let mut stream = Stream::new(&set, options).unwrap();
    let mut out = Vec::new();
    for k in 0..t.len() {
        out.extend(stream.push(&Sample::at(t.sample(k))).unwrap());
        let ahead = stream.read_ahead().unwrap();
        if stream.pending() >= 2 {
            // From the last final decomposition point to the newest sample, contiguous.
            let first = out.last().map_or(0, |s| s.segment.end);
            assert_eq!(ahead[0].start, first, "sample {k}");
            assert_eq!(ahead.last().unwrap().end, k, "sample {k}");
            assert!(ahead.windows(2).all(|w| w[0].end == w[1].start));
        } else {
            assert!(ahead.is_empty());
        }
    }
    let (rest, _) = stream.finish().unwrap();
    out.extend(rest);
    assert_eq!(out, streamed(&t, brush, |_| 1));
}
