//! A result as a table: one CSV row per segment, what `decomp decompose --format csv` prints
//! and what Python's `Result.to_dataframe()` reads.

use crate::ResultFile;

/// Quotes a CSV field when it holds a comma, a quote or a line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The segments of every stroke as CSV, one row per segment (strokes and segments numbered
/// from 1); for a joint-space demonstration
/// (D >= 4) the origin's other coordinates `origin_4 .. origin_D` after `kind`; for a pose
/// demonstration two more columns, the rotation each segment turns and its largest angular
/// error (radians).
pub fn segments_csv(file: &ResultFile) -> String {
    let poses = file
        .strokes()
        .iter()
        .any(|r| r.segments.iter().any(|s| s.orientation.is_some()));
    let dim = file.strokes().iter().map(|r| r.dim).max().unwrap_or(2);
    let mut out = String::from(
        "stroke,segment,start,end,primitive,primitive_index,origin_x,origin_y,origin_z,scale,angle,mirrored,max_error,mse,accepted,t_start,t_end,kind",
    );
    for j in 4..=dim {
        out += &format!(",origin_{j}");
    }
    out += if poses { ",turn,angular_error\n" } else { "\n" };
    for (k, r) in file.strokes().iter().enumerate() {
        for (i, s) in r.segments.iter().enumerate() {
            let o = &s.transform.origin;
            let c = |j: usize| o.get(j).copied().unwrap_or(0.0);
            let t = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
            out += &format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                k + 1,
                i + 1,
                s.start,
                s.end,
                csv_field(&s.primitive),
                s.primitive_index,
                c(0),
                c(1),
                c(2),
                s.transform.scale,
                s.transform.angle,
                s.transform.mirrored,
                s.max_error,
                s.mse,
                s.accepted,
                t(s.t_start),
                t(s.t_end),
                s.kind()
            );
            for j in 3..dim {
                out += &format!(",{}", c(j));
            }
            if poses {
                let (turn, off) = s
                    .orientation
                    .map_or((None, None), |o| (Some(o.angle), Some(o.max_error)));
                out += &format!(",{},{}", t(turn), t(off));
            }
            out.push('\n');
        }
    }
    out
}
