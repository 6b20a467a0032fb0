//! A small SVG drawing of a result for notebooks (`Result._repr_svg_`): the demonstration in
//! grey, the reproduction in a colour per segment, the decomposition points as dots, y up.

use std::fmt::Write;

use decomp_core::DecompositionRecord;

/// Segment colours (Tableau 10), as the command line's pictures use them.
const PALETTE: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// The drawing, `width` x `height` pixels, of the xy plane.
pub(crate) fn draw(r: &DecompositionRecord, width: f64, height: f64) -> String {
    let all = r.demonstration.iter().chain(&r.reproduction);
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in all {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let margin = 12.0;
    let scale = ((width - 2.0 * margin) / (x1 - x0).max(1e-300))
        .min((height - 2.0 * margin) / (y1 - y0).max(1e-300));
    let px = |p: &[f64]| {
        (
            margin + (p[0] - x0) * scale,
            height - margin - (p[1] - y0) * scale,
        )
    };
    let line = |pts: &[Vec<f64>]| {
        pts.iter().fold(String::new(), |mut s, p| {
            let (x, y) = px(p);
            let _ = write!(s, "{x:.2},{y:.2} ");
            s
        })
    };
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {width} {height}\"><rect width=\"100%\" height=\"100%\" fill=\"white\"/>"
    );
    let _ = write!(
        out,
        "<polyline fill=\"none\" stroke=\"#c8c8c8\" stroke-width=\"6\" \
         stroke-linejoin=\"round\" points=\"{}\"/>",
        line(&r.demonstration)
    );
    for (k, s) in r.segments.iter().enumerate() {
        let end = s.end.min(r.reproduction.len().saturating_sub(1));
        let pts = &r.reproduction[s.start.min(end)..=end];
        let _ = write!(
            out,
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\" points=\"{}\"><title>{}</title></polyline>",
            PALETTE[k % PALETTE.len()],
            line(pts),
            escape(&s.primitive)
        );
    }
    for &k in &r.decomposition_points {
        if let Some(p) = r.reproduction.get(k) {
            let (x, y) = px(p);
            let _ = write!(
                out,
                "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"3\" fill=\"white\" stroke=\"black\"/>"
            );
        }
    }
    out.push_str("</svg>");
    out
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
