//! The short human summary of a decomposition.

use decomp_core::{Decomposition, DecompositionRecord, Termination};

/// A few lines: input, set and brush, then totals, then one line per segment; for a pose
/// demonstration (`record` with orientations) each segment's turn and angular error, degrees.
pub fn summary(label: &str, r: &Decomposition, record: Option<&DecompositionRecord>) -> String {
    let mut s = format!(
        "{label}: {} samples, {}D | set {} (precision {}, brush {:.4}, noise {:.2} brush) | strategy {}, {} alignment, {} stop test, anchors on {}\n",
        r.samples(),
        r.dim,
        r.set,
        r.precision,
        r.brush,
        if r.brush > 0.0 {
            r.noise / r.brush
        } else {
            0.0
        },
        r.strategy,
        r.alignment,
        r.stop_rule,
        r.anchors,
    );
    let ratio = if r.brush > 0.0 {
        r.max_error / r.brush
    } else {
        0.0
    };
    let rests = r.segments.len() - r.fitted_segments();
    s += &format!(
        "  {} segments{}, max error {:.4} ({:.2} brush, the reproduction's), rmse {:.4}, {} iterations, {}\n",
        r.fitted_segments(),
        match rests {
            0 => String::new(),
            1 => " (1 rest)".to_string(),
            k => format!(" ({k} rests)"),
        },
        r.max_error,
        ratio,
        r.rmse,
        r.iterations,
        r.termination
    );
    s += &stop_test_line(r);
    match r.termination {
        Termination::Converged => {}
        Termination::Timeout => {
            s += "  warning: the time limit (--timeout) ran out; the result is the solver's last state\n";
        }
        _ => {
            s += "  warning: the solver stopped before converging; the result is its last state\n";
        }
    }
    // A pose's segments: the rotation turned and the largest angular error, degrees.
    let turns: Option<Vec<Option<(f64, f64)>>> = record
        .filter(|rec| !rec.orientations.is_empty() && rec.segments.len() == r.segments.len())
        .map(|rec| {
            rec.segments
                .iter()
                .map(|seg| {
                    seg.orientation
                        .map(|o| (o.angle.to_degrees(), o.max_error.to_degrees()))
                })
                .collect()
        });
    s += &format!(
        "  {:>3}  {:>11}  {:<22} {:>10}{}\n",
        "#",
        "samples",
        "primitive",
        "max error",
        if turns.is_some() {
            "   turn deg  angle error"
        } else {
            ""
        }
    );
    for (i, seg) in r.segments.iter().enumerate() {
        let turn = match turns.as_ref().map(|t| t[i]) {
            Some(Some((angle, off))) => format!("  {angle:>9.2}  {off:>11.2}"),
            Some(None) => format!("  {:>9}  {:>11}", "-", "-"),
            None => String::new(),
        };
        s += &format!(
            "  {:>3}  {:>11}  {:<22} {:>10.4}{turn}{}\n",
            i + 1,
            format!("{}..{}", seg.start, seg.end),
            seg.name(),
            seg.max_error,
            if !seg.is_movement() {
                "  (still: no primitive fitted)"
            } else if seg.accepted {
                ""
            } else {
                "  (not accepted by the stop test)"
            }
        );
    }
    s
}

/// The stop test's own reading, in its unit: the largest aligned error of the segments' fits
/// in brushes beside what the test allows, and how many segments it accepted; a warning when
/// some fail it (the paper's loop stops when a split no longer lowers the error, features left).
fn stop_test_line(r: &Decomposition) -> String {
    let movements: Vec<_> = r
        .segments
        .iter()
        .filter(|s| s.primitive().is_some())
        .collect();
    if movements.is_empty() || r.brush <= 0.0 {
        return String::new();
    }
    let fit = movements.iter().map(|s| s.fit_error).fold(0.0, f64::max) / r.brush;
    let accepted = movements.iter().filter(|s| s.accepted).count();
    let allowed = r
        .stop_level
        .map(|l| format!(" (it allows {:.2})", l / r.brush))
        .unwrap_or_default();
    let mut s = format!(
        "  stop test {}: largest aligned error of the fits {fit:.2} brush{allowed}; {accepted} of {} segments accepted\n",
        r.stop_rule,
        movements.len()
    );
    if accepted < movements.len() {
        let failing = movements.len() - accepted;
        s += &format!(
            "  warning: {failing} {} the stop test: the reading ended with features left{}\n",
            if failing == 1 {
                "segment fails"
            } else {
                "segments fail"
            },
            if r.strategy == decomp_core::Strategy::Paper {
                " (the paper's loop stops where a split no longer lowers the error)"
            } else {
                ""
            }
        );
    }
    s
}
