//! How demonstration samples are paired with points of a primitive (Appendix A).

use crate::names::named_enum;

/// How the samples p_a .. p_b of a segment are paired with parameters of a primitive: one
/// [`Pairing`], or per segment the better of the two (`Best`).
///
/// No value is the default of its own: each strategy has one
/// ([`Strategy::default_alignment`](crate::Strategy::default_alignment): arc length for
/// `paper`, best for `refined` and `optimal`), which an unset
/// [`Options::alignment`](crate::Options::alignment) takes.
///
/// - `Time` (Appendix A of the paper): sample k is compared with the primitive at the same
///   normalised time u_k = (t_k - t_a) / (t_b - t_a); without time stamps t_k = k.
/// - `ArcLength`: u_k is the demonstration's normalised cumulative arc length, and the primitive is
///   evaluated where *its* normalised arc length equals u_k, so shapes are compared regardless of
///   the speed they were drawn at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Alignment {
    /// Equal normalised time (the paper's choice).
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

impl Alignment {
    /// The one pairing this alignment uses; `None` for `Best`, which tries both.
    pub fn pairing(self) -> Option<Pairing> {
        match self {
            Alignment::Time => Some(Pairing::Time),
            Alignment::ArcLength => Some(Pairing::ArcLength),
            Alignment::Best => None,
        }
    }
}

/// One way of pairing a segment's samples with a primitive's parameters: what a fit used
/// ([`Alignment`] may leave the choice to each segment; a fit always made one).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Pairing {
    /// Sample k with the primitive at the same normalised time.
    Time,
    /// Sample k with the primitive where its normalised arc length is the sample's.
    ArcLength,
}

named_enum!(Pairing, "pairing", {
    Time => "time", "Equal normalised time (the paper's Appendix A)";
    ArcLength => "arclength" | "arc-length", "Equal normalised arc length";
});

impl From<Pairing> for Alignment {
    fn from(p: Pairing) -> Self {
        match p {
            Pairing::Time => Alignment::Time,
            Pairing::ArcLength => Alignment::ArcLength,
        }
    }
}

/// Writes u_k = (v_k - v_a) / (v_b - v_a) into `out` for the values `v` = v_a ..= v_b of a
/// segment's samples (their time or cumulative arc length); falls back to uniform u when
/// v_b == v_a.
pub(crate) fn normalised(v: &[f64], out: &mut Vec<f64>) {
    out.clear();
    let (Some(&va), Some(&vb)) = (v.first(), v.last()) else {
        return;
    };
    let span = vb - va;
    if span > 0.0 {
        out.extend(v.iter().map(|&x| ((x - va) / span).clamp(0.0, 1.0)));
    } else {
        let m = (v.len() - 1) as f64;
        out.extend((0..v.len()).map(|k| k as f64 / m));
    }
    // Exact ends, whatever the rounding.
    out[0] = 0.0;
    if let Some(last) = out.last_mut() {
        *last = 1.0;
    }
}
