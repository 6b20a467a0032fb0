//! One result drawn: the demonstration in grey, the reproduction in a colour per movement, a
//! ring at each rest, a dot for a one-sample stroke, small orientation frames along a pose's
//! path, the decomposition points as white dots,
//! optionally the primitives' names and the brush band, and a title.

use decomp_core::{DecompositionRecord, KindLabel, SegmentRecord};

use crate::canvas::{Mark, Region, Stroke};
use crate::font::{line_height, text_width};
use crate::labels::{self, LabelBox, Lines};
use crate::picture::Picture;
use crate::view::Cell;
use crate::{BLACK, Colour, PALETTE, View, View3, WHITE};

/// Stroke width of a movement's reproduction, pixels (tests find segments by it).
pub const SEGMENT_WIDTH: f64 = 2.0;
/// Stroke width of the demonstration, pixels.
pub const DEMONSTRATION_WIDTH: f64 = 6.0;
/// Colour of the demonstration.
pub const DEMONSTRATION: Colour = Colour::rgb(200, 200, 200);
/// Colour of a rest's ring.
pub const REST: Colour = Colour::rgb(90, 90, 90);
const NAME: Colour = Colour::rgb(60, 60, 60);
const TITLE_SIZE: f64 = 13.0;
const NAME_SIZE: f64 = 11.0;
/// Height of the title band, pixels.
const TOP: u32 = 28;
/// Space around a panel's drawing, pixels.
const MARGIN: u32 = 16;

/// What to draw besides the demonstration, the reproduction and the decomposition points.
#[derive(Debug, Clone, Copy)]
pub struct Style {
    /// Writes each segment's primitive name beside its middle.
    pub names: bool,
    /// Shades the brush band (width w) around the reproduction.
    pub brush: bool,
    /// The view of 3D data.
    pub view: View3,
    /// Draws y downwards (tablets' and screens' convention).
    pub flip_y: bool,
}

impl Default for Style {
    /// Names on, brush off, every view of 3D data, y up: what `decomp decompose --svg` draws.
    fn default() -> Self {
        Style {
            names: true,
            brush: false,
            view: View3::All,
            flip_y: false,
        }
    }
}

/// One panel: the strokes of a demonstration and their decompositions, with a title. Each
/// record must carry its demonstration samples ([`DecompositionRecord::with_demonstration`]).
pub struct Panel<'a> {
    /// Shown above the drawing (shortened from the left when too long).
    pub title: String,
    /// One record per stroke.
    pub strokes: &'a [DecompositionRecord],
    /// Extras.
    pub style: Style,
}

/// The title the command line gives a result: `LABEL | SET | STRATEGY | N segments`, `N`
/// counting movements, with ` | K strokes` for more than one stroke; without `LABEL | ` when
/// the label is empty.
pub fn title(label: &str, strokes: &[DecompositionRecord]) -> String {
    let segments: usize = strokes.iter().map(|r| r.movements()).sum();
    let set = strokes.first().map_or("", |r| r.set.as_str());
    let strategy = strokes.first().map_or("", |r| r.strategy.as_str());
    let s = if strokes.len() > 1 {
        format!(" | {} strokes", strokes.len())
    } else {
        String::new()
    };
    let label = if label.is_empty() {
        String::new()
    } else {
        format!("{label} | ")
    };
    format!("{label}{set} | {strategy} | {segments} segments{s}")
}

/// Orientation frames drawn along a pose's path: how many per stroke.
const FRAMES: usize = 9;
/// An orientation frame's axes are this fraction of the demonstration's largest side.
const FRAME_LENGTH: f64 = 0.06;
/// The frame axes' colours, x, y and z (Okabe and Ito's vermillion, bluish green and blue,
/// told apart by colour-blind readers too).
const AXES: [Colour; 3] = [
    Colour::rgb(213, 94, 0),
    Colour::rgb(0, 158, 115),
    Colour::rgb(0, 114, 178),
];

/// One axis of an orientation frame, in the panel's plane: from, to, and which axis.
type FrameAxis = (Vec<f64>, Vec<f64>, usize);

/// The orientation frames of the strokes that carry orientations (pose demonstrations), in
/// the plane of `view`: at `FRAMES` samples evenly spread over each stroke, the rotated unit
/// axes R e_x, R e_y, R e_z scaled to `FRAME_LENGTH` of the demonstration's largest side,
/// projected as the points are.
fn frames(strokes: &[DecompositionRecord], view: View3, flip_y: bool) -> Vec<FrameAxis> {
    let mut out = Vec::new();
    for r in strokes {
        let n = r.demonstration.len();
        if n == 0 || r.orientations.len() != n {
            continue;
        }
        let side = (0..3)
            .map(|c| {
                let (lo, hi) = r
                    .demonstration
                    .iter()
                    .map(|p| p.get(c).copied().unwrap_or(0.0))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                        (lo.min(v), hi.max(v))
                    });
                hi - lo
            })
            .fold(0.0, f64::max);
        let length = FRAME_LENGTH * side;
        let count = FRAMES.min(n);
        for j in 0..count {
            let k = if count > 1 {
                j * (n - 1) / (count - 1)
            } else {
                0
            };
            let p = &r.demonstration[k];
            let [x, y, z, w] = r.orientations[k];
            // The columns of the rotation matrix of the unit quaternion (w, x, y, z).
            let axes = [
                [
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y + w * z),
                    2.0 * (x * z - w * y),
                ],
                [
                    2.0 * (x * y - w * z),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z + w * x),
                ],
                [
                    2.0 * (x * z + w * y),
                    2.0 * (y * z - w * x),
                    1.0 - 2.0 * (x * x + y * y),
                ],
            ];
            let from: Vec<f64> = (0..3).map(|c| p.get(c).copied().unwrap_or(0.0)).collect();
            for (a, axis) in axes.iter().enumerate() {
                let to: Vec<f64> = (0..3).map(|c| from[c] + length * axis[c]).collect();
                out.push((view.project(&from, flip_y), view.project(&to, flip_y), a));
            }
        }
    }
    out
}

fn draw_panel(
    area: &mut Region<'_>,
    title: &str,
    strokes: &[DecompositionRecord],
    style: Style,
    frames: &[FrameAxis],
) {
    let size = area.size();
    let all = strokes.iter().flat_map(|r| {
        r.demonstration
            .iter()
            .chain(&r.reproduction)
            .map(Vec::as_slice)
    });
    let view = View::fit(all, size, TOP, MARGIN);
    let line = |pts: &[Vec<f64>]| pts.iter().map(|p| view.exact(p)).collect::<Vec<_>>();
    for r in strokes {
        area.polyline(
            &line(&r.demonstration),
            Stroke::new(DEMONSTRATION, DEMONSTRATION_WIDTH),
        );
    }
    if style.brush {
        for r in strokes {
            let width = (r.brush * view.scale()).round().clamp(1.0, 400.0);
            area.polyline(
                &line(&r.reproduction),
                Stroke::new(Colour::rgb(255, 221, 120).with_alpha(0.5), width),
            );
        }
    }
    let mut colour = 0;
    let mut number = 0;
    for r in strokes {
        for s in &r.segments {
            let title = segment_title(s, r.brush);
            let mark = Mark {
                segment: number,
                primitive: &s.primitive,
                title: &title,
            };
            number += 1;
            match s.kind() {
                KindLabel::Dot => {
                    // A stroke of one sample: a dot of the segment's colour.
                    if let Some(p) = r.reproduction.first() {
                        let fill = Some(PALETTE[colour % PALETTE.len()]);
                        area.marked_circle(view.px(p), 4.0, fill, None, &mark);
                    }
                    colour += 1;
                }
                KindLabel::Rest => {
                    // A rest: a grey ring where the trajectory stays still.
                    if let Some(p) = r.reproduction.get(s.start) {
                        let ring = Some(Stroke::new(REST, 2.0));
                        area.marked_circle(view.px(p), 7.0, None, ring, &mark);
                    }
                }
                _ => {
                    let end = s.end.min(r.reproduction.len().saturating_sub(1));
                    let pts = line(&r.reproduction[s.start.min(end)..=end]);
                    let stroke = Stroke::new(PALETTE[colour % PALETTE.len()], SEGMENT_WIDTH);
                    area.marked_polyline(&pts, stroke, &mark);
                    colour += 1;
                }
            }
        }
    }
    for (from, to, axis) in frames {
        area.polyline(
            &[view.exact(from), view.exact(to)],
            Stroke::new(AXES[*axis], 1.5),
        );
    }
    for r in strokes.iter().filter(|r| r.samples > 1) {
        for p in r
            .decomposition_points
            .iter()
            .filter_map(|&k| r.reproduction.get(k))
        {
            area.circle(view.px(p), 3.0, Some(WHITE), Some(Stroke::new(BLACK, 1.0)));
        }
    }
    if style.names {
        draw_names(area, strokes, &view);
    }
    let title = fitted(title, TITLE_SIZE, f64::from(size.0.saturating_sub(20)));
    area.text((10.0, 8.0), TITLE_SIZE, BLACK, &title);
}

/// What the pointer shows on a segment: its primitive, samples, transform, error (in brushes
/// of `brush`), times and, for a pose, the orientation's turn, for example `via(0.50,+0.10): samples 40-77, scale 17.9, turned
/// -158.2 deg, max error 0.26 (0.61 brush), 0.20-0.39 s`.
pub fn segment_title(s: &SegmentRecord, brush: f64) -> String {
    let times = match (s.t_start, s.t_end) {
        (Some(a), Some(b)) => format!(", {a:.2}-{b:.2} s"),
        _ => String::new(),
    };
    match s.kind() {
        KindLabel::Dot => format!("dot: sample {}", s.start),
        KindLabel::Rest => format!("rest: samples {}-{}{times}", s.start, s.end),
        _ => {
            let ratio = if brush > 0.0 {
                format!(" ({:.2} brush)", s.max_error / brush)
            } else {
                String::new()
            };
            let orientation = s.orientation.map_or(String::new(), |o| {
                format!(
                    ", orientation turns {:.1} deg (off by {:.1} deg at most)",
                    o.angle.to_degrees(),
                    o.max_error.to_degrees()
                )
            });
            format!(
                "{}: samples {}-{}, scale {:.3}, turned {:.1} deg{}, max error {:.3}{ratio}{times}{orientation}",
                s.primitive,
                s.start,
                s.end,
                s.transform.scale,
                s.transform.angle.to_degrees(),
                if s.transform.mirrored {
                    ", mirrored"
                } else {
                    ""
                },
                s.max_error,
            )
        }
    }
}

/// `text` shortened from the left (a path's folders go first), with `...` in front, until it is
/// at most `width` pixels wide at `size`.
fn fitted(text: &str, size: f64, width: f64) -> String {
    let fits = |t: &str| text_width(size, t) <= width;
    if fits(text) {
        return text.to_string();
    }
    // The input's folders first: `data/uci/a_01.csv | ...` becomes `.../a_01.csv | ...`.
    let (head, tail) = text.split_once(" | ").unwrap_or((text, ""));
    let text = match head.rsplit_once(['/', '\\']) {
        Some((_, name)) if tail.is_empty() => format!(".../{name}"),
        Some((_, name)) => format!(".../{name} | {tail}"),
        None => text.to_string(),
    };
    if fits(&text) {
        return text;
    }
    let chars: Vec<char> = text.chars().collect();
    (1..chars.len())
        .map(|skip| format!("...{}", chars[skip..].iter().collect::<String>()))
        .find(|short| fits(short))
        .unwrap_or_default()
}

/// Each movement's primitive name beside its middle, placed by [`labels::place`]: inside the
/// panel, clear of the title and of the names placed before it, and where a spot allows it
/// clear of the demonstration and the reproduction; a name with no such place is left out.
fn draw_names(area: &mut Region<'_>, strokes: &[DecompositionRecord], view: &View) {
    let (w_max, h_max) = (f64::from(area.size().0), f64::from(area.size().1));
    let h = line_height(NAME_SIZE).ceil();
    // The title band is taken, and so is the bottom line, for the note below.
    let mut placed: Vec<LabelBox> = vec![
        (0.0, 0.0, w_max, f64::from(TOP - 2)),
        (0.0, h_max - h - 2.0, w_max, h_max),
    ];
    let movements: Vec<&str> = strokes
        .iter()
        .flat_map(|r| &r.segments)
        .filter(|s| s.kind() == KindLabel::Movement)
        .map(|s| s.primitive.as_str())
        .collect();
    // Names that would cover the whole drawing are all left out: placed one by one they would
    // hide the lines they name.
    let cover: f64 = movements
        .iter()
        .map(|n| (text_width(NAME_SIZE, n) + 8.0) * (h + 8.0))
        .sum();
    let room = w_max * (h_max - f64::from(TOP));
    let mut drawn = 0;
    let strokes = if cover <= room { strokes } else { &[] };
    let pixels: Vec<Vec<(f64, f64)>> = strokes
        .iter()
        .flat_map(|r| [&r.demonstration, &r.reproduction])
        .map(|pts| pts.iter().map(|p| view.exact(p)).collect())
        .collect();
    let lines = Lines::new(pixels.iter().map(Vec::as_slice), DEMONSTRATION_WIDTH / 2.0);
    for r in strokes {
        for s in r
            .segments
            .iter()
            .filter(|s| s.kind() == KindLabel::Movement)
        {
            let Some(p) = r.reproduction.get((s.start + s.end) / 2) else {
                continue;
            };
            let w = text_width(NAME_SIZE, &s.primitive).ceil();
            if let Some(b) = labels::place(view.px(p), (w, h), (w_max, h_max), &mut placed, &lines)
            {
                area.text((b.0, b.1), NAME_SIZE, NAME, &s.primitive);
                drawn += 1;
            }
        }
    }
    // Say what was left out, at the bottom.
    let left_out = movements.len() - drawn;
    if left_out > 0 {
        let note = if drawn == 0 {
            format!("{left_out} names left out (no room)")
        } else {
            format!("{left_out} of {} names left out (no room)", movements.len())
        };
        let note = fitted(&note, NAME_SIZE, w_max - 20.0);
        area.text((10.0, h_max - h - 2.0), NAME_SIZE, NAME, &note);
    }
}

impl Picture for [Panel<'_>] {
    fn panels(&self) -> usize {
        self.len()
    }

    /// 2D data in one view (y flipped with [`Style::flip_y`], and then labelled); 3D data in
    /// each view of [`Style::view`], side by side and labelled; data in D >= 4 dimensions in the
    /// cells of [`View3::cells`] (by default the first two principal axes, then each coordinate
    /// against time), in a grid.
    ///
    /// With [`View3::Strip`], or by default for a 2D or 3D recording of [`View3::LONG`] samples
    /// or more, the path takes the upper half and each coordinate against time the lower, one
    /// row each, time across the whole width.
    fn draw(&self, k: usize, area: &mut Region<'_>) {
        let panel = &self[k];
        let dim = panel.strokes.iter().map(|r| r.dim).max().unwrap_or(2);
        let samples: usize = panel.strokes.iter().map(|r| r.samples).sum();
        let view = panel.style.view;
        if dim <= 3 && (view == View3::Strip || (view == View3::All && samples >= View3::LONG)) {
            let (_, height) = area.size();
            let top = height / 2;
            draw_views(panel, &mut area.rows(0, top), dim, View3::All);
            let mut strip = area.rows(top, height);
            let style = Style {
                names: false,
                brush: false,
                ..panel.style
            };
            // One row per coordinate, time across the whole width.
            for c in 0..dim {
                let mut row = strip.cell((c, 0), (dim, 1));
                let (w, h) = row.size();
                let aspect = f64::from(w.saturating_sub(2 * MARGIN).max(1))
                    / f64::from(h.saturating_sub(TOP + 2 * MARGIN).max(1));
                let strokes = crate::view::against_time(panel.strokes, c, aspect);
                let label = format!("{} against time", ["x", "y", "z"][c]);
                draw_panel(&mut row, &label, &strokes, style, &[]);
            }
            return;
        }
        draw_views(panel, area, dim, view);
    }
}

/// A panel's data in `view`: 2D in one view (y flipped with [`Style::flip_y`], and then
/// labelled); 3D in each view of `view`, side by side and labelled; D >= 4 in the cells of
/// [`View3::cells`], in a grid.
fn draw_views(panel: &Panel<'_>, area: &mut Region<'_>, dim: usize, view: View3) {
    if dim == 2 && !panel.style.flip_y {
        let frames = frames(panel.strokes, View3::Xy, false);
        return draw_panel(area, &panel.title, panel.strokes, panel.style, &frames);
    }
    let cells = if dim >= 3 {
        view.cells(dim)
    } else {
        vec![Cell::Plane(View3::Xy)]
    };
    let cols = if cells.len() <= 3 {
        cells.len()
    } else {
        (cells.len() as f64).sqrt().ceil() as usize
    };
    let rows = cells.len().div_ceil(cols.max(1));
    // Several cells: the title once across the whole width, each cell under it with its label.
    let (width, height) = area.size();
    let mut cells_area = if cells.len() > 1 {
        let title = fitted(
            &panel.title,
            TITLE_SIZE,
            f64::from(width.saturating_sub(20)),
        );
        area.text((10.0, 8.0), TITLE_SIZE, BLACK, &title);
        area.rows(TOP - 6, height)
    } else {
        area.rows(0, height)
    };
    for (i, cell) in cells.iter().enumerate() {
        let strokes = cell.records(panel.strokes, panel.style.flip_y);
        // Orientation frames where the cell is a plane of the positions.
        let frames = match cell {
            Cell::Plane(v) if dim <= 3 => frames(panel.strokes, *v, panel.style.flip_y),
            _ => Vec::new(),
        };
        let title = if cells.len() > 1 {
            cell.label()
        } else if dim == 2 {
            format!("{} (y down)", panel.title)
        } else {
            format!("{} - {}", panel.title, cell.label())
        };
        draw_panel(
            &mut cells_area.cell((i / cols, i % cols), (rows, cols)),
            &title,
            &strokes,
            panel.style,
            &frames,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_title_loses_its_folders_first_then_its_start() {
        let t = "data/uci/a_01.csv | minjerk-51 | refined | 4 segments";
        let short = fitted(
            t,
            13.0,
            text_width(13.0, ".../a_01.csv | minjerk-51 | refined | 4 segments"),
        );
        assert_eq!(short, ".../a_01.csv | minjerk-51 | refined | 4 segments");
        let shorter = fitted(t, 13.0, text_width(13.0, "...4 segments"));
        assert_eq!(shorter, "...4 segments");
        assert_eq!(fitted("short", 13.0, 500.0), "short");
    }
}
