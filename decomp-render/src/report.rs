//! A report to browse: one self-contained HTML page of many results (a batch, or several under
//! different sets or strategies), with a summary, a sortable and filterable gallery, and a
//! detail view per input whose segments tell what they are. Every picture in it is drawn by
//! [`crate::svg`], as `--svg` draws it.
//!
//! The page asks for nothing over the network (its content security policy forbids it): the
//! pictures, the style sheet and the script are inline. Without the script it shows the summary
//! and the gallery; the script adds sorting, filtering, pages, the detail view, hovering and
//! keyboard navigation. Stable hooks for tests and users' scripts: each input's row carries
//! `data-input="NAME"`; in the open detail view each segment's shape carries
//! `data-segment="K"` (K from 0, in order) and `data-primitive="NAME"`; thumbnails carry none.

use std::fmt::Write;

use decomp_core::DecompositionRecord;

use crate::svg::escape;
use crate::{Panel, RenderError, Style, svg, svg_with_hooks, title};

/// One decomposition of an input: the records of its strokes and where they came from.
#[derive(Debug, Clone, Copy)]
pub struct Reading<'a> {
    /// Where it was read (a result file's path).
    pub source: &'a str,
    /// The name its picture's title gives (the input's path, when the result knows it).
    pub label: &'a str,
    /// One record per stroke, each with its demonstration samples.
    pub strokes: &'a [DecompositionRecord],
}

/// One input of a report: its readings (several when it was decomposed under several sets or
/// strategies, shown side by side), or why none could be read.
#[derive(Debug, Clone)]
pub struct ReportInput<'a> {
    /// Its name, the row's `data-input` (a result file's stem, as `batch` names results).
    pub name: String,
    /// Its readings, in the order given.
    pub readings: Vec<Reading<'a>>,
    /// Why it failed (a batch's error, or a result file that could not be read).
    pub failure: Option<String>,
}

/// A table of figures shown in the report (an evaluation's rows), with a bar chart per
/// numeric column named in `charts`.
#[derive(Debug, Clone, Default)]
pub struct ReportTable {
    /// Its title (the file it came from).
    pub title: String,
    /// Column names.
    pub columns: Vec<String>,
    /// Rows of cells, as text.
    pub rows: Vec<Vec<String>>,
    /// Columns drawn as bar charts, one bar per row.
    pub charts: Vec<String>,
    /// Pictures shown after the charts: SVG documents (a chart of figures against set size).
    pub figures: Vec<String>,
}

/// Size of the detail view's pictures, pixels.
pub const DETAIL_SIZE: (u32, u32) = (640, 480);
/// Size of a thumbnail, pixels.
pub const THUMBNAIL_SIZE: (u32, u32) = (160, 120);
/// Rows a page of the gallery shows (the script pages larger reports).
pub const PAGE_ROWS: usize = 100;

const STYLE: &str = include_str!("report.css");
const SCRIPT: &str = include_str!("report.js");

/// The movements, the largest error in brushes and the termination of a reading.
fn figures(r: &Reading<'_>) -> (usize, f64, String) {
    let movements = r.strokes.iter().map(DecompositionRecord::movements).sum();
    let ratio = r
        .strokes
        .iter()
        .filter(|s| s.brush > 0.0)
        .map(|s| s.max_error / s.brush)
        .fold(0.0, f64::max);
    let mut ends: Vec<String> = r
        .strokes
        .iter()
        .map(|s| s.termination.to_string())
        .collect();
    ends.sort();
    ends.dedup();
    (movements, ratio, ends.join(", "))
}

fn style() -> Style {
    Style::default()
}

/// A reading's thumbnail: the picture without names or title, small.
fn thumbnail(r: &Reading<'_>) -> Result<String, RenderError> {
    let panels = [Panel {
        title: String::new(),
        strokes: r.strokes,
        style: Style {
            names: false,
            ..style()
        },
    }];
    svg(&panels[..], 1, THUMBNAIL_SIZE)
}

/// A reading's detail picture, with the hooks.
fn detail_picture(r: &Reading<'_>) -> Result<String, RenderError> {
    let panels = [Panel {
        title: title(r.label, r.strokes),
        strokes: r.strokes,
        style: style(),
    }];
    svg_with_hooks(&panels[..], 1, DETAIL_SIZE)
}

/// `v` with 3 significant decimals for tables.
fn num(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        format!("{v:.3}")
    } else {
        format!("{v:.3e}")
    }
}

/// The detail of one reading: its picture, its history slider and its segments' table.
fn reading_detail(out: &mut String, r: &Reading<'_>) -> Result<(), RenderError> {
    let (movements, ratio, ends) = figures(r);
    let first = r.strokes.first();
    let _ = write!(
        out,
        "<figure class=\"reading\"><figcaption>{} | {} | {movements} segments | max error {} brush | {}</figcaption>",
        escape(first.map_or("", |s| s.set.as_str())),
        escape(&first.map_or(String::new(), |s| s.strategy.to_string())),
        num(ratio),
        escape(&ends)
    );
    out.push_str(&detail_picture(r)?);
    out.push_str(
        "<p class=\"info\" aria-live=\"polite\">Point at or focus a segment to read it.</p>",
    );
    // The step-by-step history, stroke by stroke: the decomposition points after each step.
    for (k, s) in r.strokes.iter().enumerate() {
        if s.history.len() < 2 {
            continue;
        }
        let steps: Vec<String> = s
            .history
            .iter()
            .map(|h| {
                let points: Vec<String> = h.iter().map(usize::to_string).collect();
                format!("[{}]", points.join(","))
            })
            .collect();
        let _ = write!(
            out,
            "<div class=\"history\"><label>stroke {} history: step <output>{}</output> of {}<input type=\"range\" min=\"1\" max=\"{}\" value=\"{}\" data-history=\"[{}]\" data-samples=\"{}\"></label><svg class=\"ticks\" viewBox=\"0 0 1000 20\" preserveAspectRatio=\"none\" aria-hidden=\"true\"></svg><p class=\"points\"></p></div>",
            k + 1,
            s.history.len(),
            s.history.len(),
            s.history.len(),
            s.history.len(),
            escape(&steps.join(",")),
            s.samples
        );
    }
    out.push_str("<table class=\"segments\"><thead><tr><th>#</th><th>stroke</th><th>kind</th><th>primitive</th><th>samples</th><th>scale</th><th>turn (deg)</th><th>mirrored</th><th>max error</th><th>brush</th><th>times (s)</th><th>orientation turn (deg)</th></tr></thead><tbody>");
    let mut number = 0;
    for (k, s) in r.strokes.iter().enumerate() {
        for seg in &s.segments {
            let times = match (seg.t_start, seg.t_end) {
                (Some(a), Some(b)) => format!("{a:.3}-{b:.3}"),
                _ => String::new(),
            };
            let turn = seg
                .orientation
                .map_or(String::new(), |o| format!("{:.1}", o.angle.to_degrees()));
            let ratio = if s.brush > 0.0 {
                num(seg.max_error / s.brush)
            } else {
                String::new()
            };
            let _ = write!(
                out,
                "<tr data-row=\"{number}\" title=\"{}\"><td>{number}</td><td>{}</td><td>{}</td><td>{}</td><td>{}-{}</td><td>{}</td><td>{:.1}</td><td>{}</td><td>{}</td><td>{ratio}</td><td>{times}</td><td>{turn}</td></tr>",
                escape(&crate::segment_title(seg, s.brush)),
                k + 1,
                seg.kind(),
                escape(&seg.primitive),
                seg.start,
                seg.end,
                num(seg.transform.scale),
                seg.transform.angle.to_degrees(),
                if seg.transform.mirrored { "yes" } else { "" },
                num(seg.max_error),
            );
            number += 1;
        }
    }
    out.push_str("</tbody></table></figure>");
    Ok(())
}

/// The report page of `inputs` (and `tables`, an evaluation's figures), titled `heading`.
///
/// ```
/// use decomp_core::{Decomposer, Options, Trajectory};
/// use decomp_render::{Reading, ReportInput, report};
/// let set = primitives_minjerk::builtin("minjerk-7")?;
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.5], [2.0, 0.0], [3.0, -0.5], [4.0, 0.0]])?;
/// let record = Decomposer::new(&set)?.decompose(&t)?.to_record().with_demonstration(&t);
/// let strokes = [record];
/// let reading = Reading { source: "wave.json", label: "wave.csv", strokes: &strokes };
/// let inputs = [ReportInput { name: "wave".into(), readings: vec![reading], failure: None }];
/// let page = report("a wave", &inputs, &[])?;
/// assert!(page.starts_with("<!DOCTYPE html>") && page.contains(r#"data-input="wave""#));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn report(
    heading: &str,
    inputs: &[ReportInput<'_>],
    tables: &[ReportTable],
) -> Result<String, RenderError> {
    let mut out = String::with_capacity(64 * 1024 + inputs.len() * 24 * 1024);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{}</title><style>{STYLE}</style></head><body>",
        escape(heading)
    );
    let _ = write!(out, "<header><h1>{}</h1>", escape(heading));
    if !inputs.is_empty() {
        summary(&mut out, inputs);
    }
    out.push_str("</header><main>");
    for t in tables {
        table(&mut out, t)?;
    }
    if !inputs.is_empty() {
        gallery(&mut out, inputs)?;
    }
    out.push_str("</main>");
    // Each input's detail, parsed only when opened (a template is inert).
    for (k, input) in inputs.iter().enumerate() {
        if input.readings.is_empty() {
            continue;
        }
        let _ = write!(
            out,
            "<template id=\"detail-{k}\"><section class=\"detail-body\"><h2>{}</h2><div class=\"readings\">",
            escape(&input.name)
        );
        for r in &input.readings {
            reading_detail(&mut out, r)?;
        }
        out.push_str("</div></section></template>");
    }
    let _ = write!(
        out,
        "<script>const PAGE_ROWS = {PAGE_ROWS};\n{SCRIPT}</script></body></html>\n"
    );
    Ok(out)
}

/// The summary: inputs, failures, mean segments and errors, and how the readings ended.
fn summary(out: &mut String, inputs: &[ReportInput<'_>]) {
    let readings: Vec<&Reading<'_>> = inputs.iter().flat_map(|i| &i.readings).collect();
    let failures = inputs.iter().filter(|i| i.failure.is_some()).count();
    let n = readings.len().max(1) as f64;
    let figs: Vec<(usize, f64, String)> = readings.iter().map(|r| figures(r)).collect();
    let mean_segments = figs.iter().map(|f| f.0 as f64).sum::<f64>() / n;
    let mean_ratio = figs.iter().map(|f| f.1).sum::<f64>() / n;
    let within = figs.iter().filter(|f| f.1 <= 1.0).count();
    let mut ends: std::collections::BTreeMap<String, usize> = std::collections::BTreeMap::new();
    for r in &readings {
        for s in r.strokes {
            *ends.entry(s.termination.to_string()).or_default() += 1;
        }
    }
    let mut sets: Vec<String> = readings
        .iter()
        .filter_map(|r| r.strokes.first())
        .map(|s| format!("{} / {}", s.set, s.strategy))
        .collect();
    sets.sort();
    sets.dedup();
    let ends: Vec<String> = ends.iter().map(|(k, v)| format!("{k} {v}")).collect();
    let _ = write!(
        out,
        "<dl class=\"summary\"><div><dt>inputs</dt><dd id=\"count-inputs\">{}</dd></div><div><dt>readings</dt><dd>{}</dd></div><div><dt>failures</dt><dd id=\"count-failures\">{failures}</dd></div><div><dt>mean segments</dt><dd>{:.2}</dd></div><div><dt>mean max error</dt><dd>{:.2} brush</dd></div><div><dt>within the brush</dt><dd>{within} of {}</dd></div><div><dt>strokes ended</dt><dd>{}</dd></div><div><dt>sets / strategies</dt><dd>{}</dd></div></dl>",
        inputs.len(),
        readings.len(),
        mean_segments,
        mean_ratio,
        readings.len(),
        escape(&ends.join(", ")),
        escape(&sets.join("; "))
    );
}

/// The gallery: a row per input with its thumbnail and figures.
fn gallery(out: &mut String, inputs: &[ReportInput<'_>]) -> Result<(), RenderError> {
    out.push_str(
        "<section id=\"gallery\" aria-label=\"inputs\"><div class=\"tools\"><label>filter <input id=\"filter\" type=\"search\" placeholder=\"name, primitive or status\"></label> <span id=\"shown\"></span> <button id=\"prev\" type=\"button\">previous page</button> <button id=\"next\" type=\"button\">next page</button></div>\
         <div class=\"scroll\"><table id=\"inputs\"><thead><tr><th>picture</th>\
         <th data-key=\"name\" data-type=\"text\"><button type=\"button\">input</button></th>\
         <th data-key=\"strokes\"><button type=\"button\">strokes</button></th>\
         <th data-key=\"samples\"><button type=\"button\">samples</button></th>\
         <th data-key=\"segments\"><button type=\"button\">segments</button></th>\
         <th data-key=\"error\"><button type=\"button\">max error / brush</button></th>\
         <th data-key=\"status\" data-type=\"text\"><button type=\"button\">status</button></th>\
         <th>set / strategy</th></tr></thead><tbody>",
    );
    for (k, input) in inputs.iter().enumerate() {
        let first = input.readings.first();
        let (segments, ratio, ends) = first.map(figures).unwrap_or((0, 0.0, String::new()));
        let strokes = first.map_or(0, |r| r.strokes.len());
        let samples: usize = first.map_or(0, |r| r.strokes.iter().map(|s| s.samples).sum());
        let status = match &input.failure {
            Some(e) => format!("failed: {e}"),
            None => ends,
        };
        let mut words: Vec<&str> = input
            .readings
            .iter()
            .flat_map(|r| r.strokes.iter().flat_map(|s| &s.segments))
            .map(|s| s.primitive.as_str())
            .collect();
        words.sort_unstable();
        words.dedup();
        let _ = write!(
            out,
            "<tr data-input=\"{}\" data-index=\"{k}\" data-name=\"{}\" data-strokes=\"{strokes}\" data-samples=\"{samples}\" data-segments=\"{segments}\" data-error=\"{ratio}\" data-status=\"{}\" data-words=\"{}\" tabindex=\"0\"{}>",
            escape(&input.name),
            escape(&input.name),
            escape(&status),
            escape(&words.join(" ")),
            if input.failure.is_some() {
                " class=\"failed\""
            } else {
                ""
            }
        );
        out.push_str("<td class=\"thumb\">");
        if let Some(r) = first {
            out.push_str(&thumbnail(r)?);
        }
        let sets: Vec<String> = input
            .readings
            .iter()
            .filter_map(|r| r.strokes.first())
            .map(|s| format!("{} / {}", s.set, s.strategy))
            .collect();
        let _ = write!(
            out,
            "</td><td><a href=\"#input={}\">{}</a></td><td>{strokes}</td><td>{samples}</td><td>{segments}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&percent(&input.name)),
            escape(&input.name),
            if first.is_some() {
                num(ratio)
            } else {
                String::new()
            },
            escape(&status),
            escape(&sets.join("; "))
        );
    }
    out.push_str("</tbody></table></div></section><section id=\"detail\" aria-live=\"polite\" hidden><button id=\"close\" type=\"button\">close (Esc)</button><div id=\"detail-view\"></div></section>");
    Ok(())
}

/// An evaluation's table with a bar chart per charted column.
fn table(out: &mut String, t: &ReportTable) -> Result<(), RenderError> {
    let _ = write!(
        out,
        "<section class=\"figures\"><h2>{}</h2><div class=\"scroll\"><table><thead><tr>",
        escape(&t.title)
    );
    for c in &t.columns {
        let _ = write!(out, "<th>{}</th>", escape(c));
    }
    out.push_str("</tr></thead><tbody>");
    for row in &t.rows {
        out.push_str("<tr>");
        for c in row {
            let _ = write!(out, "<td>{}</td>", escape(c));
        }
        out.push_str("</tr>");
    }
    out.push_str("</tbody></table></div><div class=\"charts\">");
    for name in &t.charts {
        let Some(col) = t.columns.iter().position(|c| c == name) else {
            continue;
        };
        // A column `NAME_interval` of `[low, high]` cells gives each bar its interval.
        let interval = t
            .columns
            .iter()
            .position(|c| *c == format!("{name}_interval"));
        let bars: Vec<Bar> = t
            .rows
            .iter()
            .filter_map(|r| {
                let value: f64 = r.get(col)?.parse().ok()?;
                let range = interval.and_then(|k| {
                    let (low, high) = r.get(k)?.trim_matches(['[', ']']).split_once(", ")?;
                    Some((low.parse().ok()?, high.parse().ok()?))
                });
                Some(Bar {
                    label: label_of(t, r),
                    value,
                    range,
                })
            })
            .filter(|b| b.value.is_finite())
            .collect();
        out.push_str(&bar_chart(name, &bars));
    }
    for f in &t.figures {
        // An SVG document's own text, inline (its XML declaration, if any, left out).
        let start = f.find("<svg").unwrap_or(0);
        let _ = write!(out, "<figure class=\"chart\">{}</figure>", &f[start..]);
    }
    out.push_str("</div></section>");
    Ok(())
}

/// The name of a table's row in a chart: its leading text cells (before the first number),
/// without those every row shares.
fn label_of(t: &ReportTable, row: &[String]) -> String {
    let leading = row.iter().take_while(|c| c.parse::<f64>().is_err()).count();
    (0..leading)
        .filter(|&k| !row[k].is_empty() && t.rows.iter().any(|r| r.get(k) != row.get(k)))
        .map(|k| row[k].clone())
        .collect::<Vec<_>>()
        .join(" / ")
}

/// One bar of a chart: its label, its value and, when known, its interval.
struct Bar {
    label: String,
    value: f64,
    range: Option<(f64, f64)>,
}

/// A horizontal bar chart of `bars` as inline SVG, an interval drawn as a whisker across its bar.
fn bar_chart(name: &str, bars: &[Bar]) -> String {
    let max = bars
        .iter()
        .map(|b| b.value.abs().max(b.range.map_or(0.0, |r| r.1.abs())))
        .fold(0.0, f64::max);
    let (w, row) = (640.0, 22.0);
    let h = 30.0 + row * bars.len() as f64;
    let x = |v: f64| {
        if max > 0.0 {
            190.0 + 260.0 * v.abs() / max
        } else {
            190.0
        }
    };
    let mut s = format!(
        "<figure class=\"chart\"><figcaption>{}</figcaption><svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w} {h}\" width=\"{w}\" height=\"{h}\" role=\"img\" aria-label=\"{}\">",
        escape(name),
        escape(name)
    );
    for (k, b) in bars.iter().enumerate() {
        let y = 10.0 + row * k as f64;
        let colour = crate::PALETTE[k % crate::PALETTE.len()].hex();
        let range = b.range.map_or(String::new(), |(lo, hi)| {
            format!(" ({}-{})", num(lo), num(hi))
        });
        let end = b.range.map_or(x(b.value), |r| x(r.1).max(x(b.value)));
        let _ = write!(
            s,
            "<text x=\"0\" y=\"{}\" font-size=\"11\">{}</text><rect x=\"190\" y=\"{y}\" width=\"{:.1}\" height=\"14\" fill=\"{colour}\"><title>{}: {}{range}</title></rect>",
            y + 11.0,
            escape(&shorten(&b.label, 30)),
            x(b.value) - 190.0,
            escape(&b.label),
            num(b.value),
        );
        if let Some((lo, hi)) = b.range {
            let _ = write!(
                s,
                "<path d=\"M{:.1} {:.1}H{:.1}M{:.1} {:.1}V{:.1}M{:.1} {:.1}V{:.1}\" stroke=\"#222\" stroke-width=\"1.5\" fill=\"none\"/>",
                x(lo),
                y + 7.0,
                x(hi),
                x(lo),
                y + 3.0,
                y + 11.0,
                x(hi),
                y + 3.0,
                y + 11.0
            );
        }
        let _ = write!(
            s,
            "<text x=\"{:.1}\" y=\"{}\" font-size=\"11\">{}{range}</text>",
            end + 6.0,
            y + 11.0,
            num(b.value)
        );
    }
    s.push_str("</svg></figure>");
    s
}

fn shorten(s: &str, n: usize) -> String {
    let chars: Vec<char> = s.chars().collect();
    if chars.len() <= n {
        s.to_string()
    } else {
        format!(
            "...{}",
            chars[chars.len() - (n - 3)..].iter().collect::<String>()
        )
    }
}

/// `s` percent-encoded for a URL fragment (everything but unreserved characters).
fn percent(s: &str) -> String {
    let mut out = String::new();
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~".contains(&b) {
            out.push(b as char);
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
    out
}
