//! The short human summary of a decomposition.

use decomp_core::{Decomposition, Termination};

/// A few lines: input, set and brush, then totals, then one line per segment.
pub fn summary(label: &str, r: &Decomposition) -> String {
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
        "  {} segments{}, max error {:.4} ({:.2} brush), rmse {:.4}, {} iterations, {}\n",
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
    match r.termination {
        Termination::Converged => {}
        Termination::Timeout => {
            s += "  warning: the time limit (--timeout) ran out; the result is the solver's last state\n";
        }
        _ => {
            s += "  warning: the solver stopped before converging; the result is its last state\n";
        }
    }
    s += &format!(
        "  {:>3}  {:>11}  {:<22} {:>10}\n",
        "#", "samples", "primitive", "max error"
    );
    for (i, seg) in r.segments.iter().enumerate() {
        s += &format!(
            "  {:>3}  {:>11}  {:<22} {:>10.4}{}\n",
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
