//! How demonstration samples are paired with points of a primitive (Appendix A).

use crate::names::named_enum;

/// How the samples p_a .. p_b of a segment are paired with parameters of a primitive.
///
/// - `Time` (Appendix A of the paper): sample k is compared with the primitive at the same
///   normalised time u_k = (t_k - t_a) / (t_b - t_a); without time stamps t_k = k.
/// - `ArcLength`: u_k is the demonstration's normalised cumulative arc length, and the primitive is
///   evaluated where *its* normalised arc length equals u_k, so shapes are compared regardless of
///   the speed they were drawn at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum Alignment {
    /// Equal normalised time (the paper's choice).
    #[default]
    Time,
    /// Equal normalised arc length.
    ArcLength,
    /// Per segment, whichever of `Time` and `ArcLength` lets the best primitive fit with the
    /// smaller squared error (chosen like the roll and the mirror image: the reading that
    /// explains the segment best).
    Best,
}

named_enum!(Alignment, "alignment", {
    Time => "time", "Equal normalised time (the paper's Appendix A)";
    ArcLength => "arclength" | "arc-length", "Equal normalised arc length";
    Best => "best", "Per segment, time or arc length, whichever fits the best primitive better";
});

/// Writes u_k = (v_k - v_a) / (v_b - v_a) for k = a..=b into `out`, where `v` is the time or
/// cumulative arc length of each sample; falls back to uniform u when v_b == v_a.
pub(crate) fn normalised(v: impl Fn(usize) -> f64, a: usize, b: usize, out: &mut Vec<f64>) {
    out.clear();
    let (va, vb) = (v(a), v(b));
    let span = vb - va;
    if span > 0.0 {
        out.extend((a..=b).map(|k| ((v(k) - va) / span).clamp(0.0, 1.0)));
    } else {
        let m = (b - a) as f64;
        out.extend((a..=b).map(|k| (k - a) as f64 / m));
    }
    // Exact ends, whatever the rounding.
    out[0] = 0.0;
    if let Some(last) = out.last_mut() {
        *last = 1.0;
    }
}
