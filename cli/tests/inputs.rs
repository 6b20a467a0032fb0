//! Input formats end to end: headers, chosen columns, JSON, several strokes, output formats.

mod common;

use common::{decomp, fixture, result_json, scratch, stderr, stdout};

/// The samples of a fixture CSV (header x,y).
fn samples(name: &str) -> Vec<(String, String)> {
    std::fs::read_to_string(fixture(name))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let (x, y) = l.split_once(',').unwrap();
            (x.to_string(), y.to_string())
        })
        .collect()
}

fn points(v: &serde_json::Value) -> Vec<usize> {
    v["decomposition_points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_u64().unwrap() as usize)
        .collect()
}

#[test]
fn the_same_samples_read_the_same_in_every_format() {
    let dir = scratch("formats");
    let s = samples("pbdlib/S_demo01.csv");
    let reference = points(&result_json(&fixture("pbdlib/S_demo01.csv"), &[]));

    // No header.
    let bare = dir.join("bare.csv");
    let text: String = s.iter().map(|(x, y)| format!("{x} {y}\n")).collect();
    std::fs::write(&bare, text).unwrap();
    // Other columns, named on the command line.
    let named = dir.join("named.csv");
    let text: String = std::iter::once("id,py,px\n".to_string())
        .chain(s.iter().map(|(x, y)| format!("7,{y},{x}\n")))
        .collect();
    std::fs::write(&named, text).unwrap();
    // JSON points.
    let json = dir.join("points.json");
    let pts: Vec<String> = s.iter().map(|(x, y)| format!("[{x},{y}]")).collect();
    std::fs::write(&json, format!("[{}]", pts.join(","))).unwrap();

    assert_eq!(points(&result_json(bare.to_str().unwrap(), &[])), reference);
    assert_eq!(
        points(&result_json(
            named.to_str().unwrap(),
            &["--columns", "x=px,y=py"]
        )),
        reference
    );
    assert_eq!(
        points(&result_json(
            named.to_str().unwrap(),
            &["--columns", "x=3,y=2"]
        )),
        reference
    );
    assert_eq!(points(&result_json(json.to_str().unwrap(), &[])), reference);
    // As spreadsheets write it: quoted numbers; and in a comma-decimal locale, `;` between
    // fields, decimal commas, a byte-order mark and CRLF line ends.
    let quoted = dir.join("quoted.csv");
    let text: String = std::iter::once("\"x\",\"y\"\n".to_string())
        .chain(s.iter().map(|(x, y)| format!("\"{x}\",\"{y}\"\n")))
        .collect();
    std::fs::write(&quoted, text).unwrap();
    assert_eq!(
        points(&result_json(quoted.to_str().unwrap(), &[])),
        reference
    );
    let locale = dir.join("locale.csv");
    let text: String = std::iter::once("\u{feff}X;Y\r\n".to_string())
        .chain(
            s.iter()
                .map(|(x, y)| format!("{};{}\r\n", x.replace('.', ","), y.replace('.', ","))),
        )
        .collect();
    std::fs::write(&locale, text).unwrap();
    assert_eq!(
        points(&result_json(locale.to_str().unwrap(), &[])),
        reference
    );

    let o = decomp(&[
        "decompose",
        named.to_str().unwrap(),
        "--columns",
        "x=px,y=nope",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no `nope` column"), "{}", stderr(&o));
}

#[test]
fn strokes_split_by_blank_lines_or_a_stroke_column_give_one_result() {
    let dir = scratch("strokes");
    let (a, b) = (samples("uci/a_01.csv"), samples("uci/b_01.csv"));
    let blank = dir.join("blank.csv");
    let mut text = String::from("x,y\n");
    for (x, y) in &a {
        text += &format!("{x},{y}\n");
    }
    text += "\n";
    for (x, y) in &b {
        text += &format!("{x},{y}\n");
    }
    std::fs::write(&blank, text).unwrap();
    let column = dir.join("column.csv");
    let mut text = String::from("stroke,x,y\n");
    for (x, y) in &a {
        text += &format!("1,{x},{y}\n");
    }
    for (x, y) in &b {
        text += &format!("2,{x},{y}\n");
    }
    std::fs::write(&column, text).unwrap();

    let r1 = result_json(blank.to_str().unwrap(), &[]);
    let r2 = result_json(column.to_str().unwrap(), &[]);
    let strokes = r1["strokes"].as_array().unwrap();
    assert_eq!(strokes.len(), 2);
    assert_eq!(strokes[0]["samples"], a.len());
    assert_eq!(strokes[1]["samples"], b.len());
    assert_eq!(r1["strokes"], r2["strokes"]);
    // The strokes share one drawing area, hence one brush.
    assert_eq!(strokes[0]["brush"], strokes[1]["brush"]);

    let o = decomp(&["decompose", blank.to_str().unwrap(), "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let segments: usize = strokes
        .iter()
        .map(|s| s["segments"].as_array().unwrap().len())
        .sum();
    let text = stdout(&o);
    assert_eq!(text.lines().count(), segments + 1);
    assert!(text.starts_with("stroke,segment,start,end,primitive,"));
    assert!(text.lines().last().unwrap().starts_with("2,"));

    let o = decomp(&["decompose", blank.to_str().unwrap()]);
    assert!(stdout(&o).contains("stroke 2: "), "{}", stdout(&o));
}

#[test]
fn bad_json_names_the_line_and_column() {
    let dir = scratch("badjson");
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "[[0, 0],\n [1, 1],\n [2, ]]\n").unwrap();
    let o = decomp(&["decompose", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("bad.json: line 3, column"), "{e}");
    assert!(e.contains("hint:"), "{e}");
}

#[test]
fn a_logger_with_repeated_stamps_reads_and_each_segment_carries_its_times() {
    let dir = scratch("times");
    // Two samples per 2 ms stamp, as a logger at 1 kHz with a 2 ms clock writes them.
    let mut text = String::from("time,px,py\r\n");
    for k in 0..300 {
        let u = k as f64 / 299.0;
        let t = (k / 2) as f64 * 0.002;
        text += &format!("{t:.3},{:.5},{:.5}\r\n", (3.0 * u).cos(), (5.0 * u).sin());
    }
    let input = dir.join("log.csv");
    std::fs::write(&input, &text).unwrap();
    let i = input.to_str().unwrap();
    let o = decomp(&[
        "decompose",
        i,
        "--columns",
        "x=px,y=py,t=time",
        "--json",
        "-",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let times: Vec<f64> = r["times"]
        .as_array()
        .expect("the times are kept")
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(times.len(), 300, "every sample kept");
    assert!(times.windows(2).all(|w| w[1] > w[0]), "spread to increase");
    // Each segment starts and ends at the times of its end samples.
    for s in r["segments"].as_array().unwrap() {
        let (a, b) = (s["start"].as_u64().unwrap(), s["end"].as_u64().unwrap());
        assert_eq!(s["t_start"].as_f64(), Some(times[a as usize]));
        assert_eq!(s["t_end"].as_f64(), Some(times[b as usize]));
    }
    // Time going backwards is still an error naming the line.
    std::fs::write(&input, "t,x,y\n0,0,0\n1,1,1\n0.5,2,0\n").unwrap();
    let o = decomp(&["decompose", i]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("line 4, column 1 (t): time 0.5 goes backwards"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_delimiter_and_the_decimal_comma_can_be_forced() {
    let dir = scratch("delimiter");
    // Quoted decimal commas in a comma-separated export: refused unless told, then read.
    let quoted = dir.join("quoted.csv");
    std::fs::write(&quoted, "x,y\n\"0,5\",\"1\"\n\"1\",\"2,5\"\n\"2\",\"0\"\n").unwrap();
    let q = quoted.to_str().unwrap();
    let o = decomp(&["decompose", q]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--decimal-comma"),
        "the hint names the flag"
    );
    let o = decomp(&["decompose", q, "--decimal-comma", "--json", "-"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(r["demonstration"][0][0].as_f64(), Some(0.5));
    // A `;` in a header name makes `;` the detected delimiter of a comma-separated file.
    let odd = dir.join("odd.csv");
    std::fs::write(&odd, "pos x (mm;raw),pos y\n0,0\n1,1\n2,0\n").unwrap();
    let t = odd.to_str().unwrap();
    let o = decomp(&["decompose", t, "--columns", "x=1,y=2"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = decomp(&["decompose", t, "--columns", "x=1,y=2", "--delimiter", ","]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = decomp(&["decompose", t, "--delimiter", "|"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("use `,`, `;`, `tab` or `space`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_pen_column_keeps_the_pen_down_samples_and_splits_strokes_where_it_lifts() {
    let dir = scratch("pen");
    // A tablet's export: x, y, a 0/1 pen flag and the pressure; 20 hover samples in the middle.
    let mut text = String::from("x,y,pen,pressure\n");
    for k in 0..200 {
        let u = k as f64 / 199.0;
        let down = !(90..110).contains(&k);
        let (pen, pressure) = if down { (1, 512) } else { (0, 0) };
        text += &format!(
            "{:.4},{:.4},{pen},{pressure}\n",
            (3.0 * u).cos(),
            (5.0 * u).sin()
        );
    }
    let input = dir.join("tablet.csv");
    std::fs::write(&input, &text).unwrap();
    let i = input.to_str().unwrap();
    for pen in [
        &["--pen", "pen"][..],
        &["--pen", "4", "--pen-threshold", "100"],
    ] {
        let mut args = vec!["decompose", i, "--json", "-"];
        args.extend_from_slice(pen);
        let o = decomp(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        let strokes = r["strokes"].as_array().expect("two strokes");
        let sizes: Vec<usize> = strokes
            .iter()
            .map(|s| s["demonstration"].as_array().unwrap().len())
            .collect();
        assert_eq!(
            sizes,
            vec![90, 90],
            "{pen:?}: the hover samples are left out"
        );
    }
    // Without --pen the hover samples are part of one stroke.
    let o = decomp(&["decompose", i, "--json", "-"]);
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(r["samples"], 200);
    // Every sample up, or a pen column that is not there: clear errors.
    std::fs::write(&input, "x,y,pen\n0,0,0\n1,1,0\n").unwrap();
    let o = decomp(&["decompose", i, "--pen", "pen"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no pen-down samples: all 2 have the pen column at or below 0"));
    let o = decomp(&["decompose", i, "--pen", "nib"]);
    assert!(stderr(&o).contains("no pen column `nib`; the columns are x, y, pen"));
}

#[test]
fn a_stroke_of_one_sample_is_kept_as_a_dot_in_its_place() {
    let dir = scratch("dots");
    // An "i": its stem, then the dot (one sample), then another stroke.
    let csv = dir.join("i.csv");
    std::fs::write(
        &csv,
        "x,y,stroke\n0,0,1\n0.1,1,1\n0.2,2,1\n0.1,3,2\n1,0,3\n1.5,1,3\n2,0,3\n",
    )
    .unwrap();
    let json = dir.join("i.json");
    std::fs::write(
        &json,
        "[[[0,0],[0.1,1],[0.2,2]], [[0.1,3]], [[1,0],[1.5,1],[2,0]]]",
    )
    .unwrap();
    for input in [&csv, &json] {
        let result = dir.join("r.json");
        let o = decomp(&[
            "decompose",
            input.to_str().unwrap(),
            "--json",
            result.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stderr(&o).contains("stroke 2"), "{}", stderr(&o));
        assert!(stderr(&o).contains("is a single sample: kept as a dot"));
        // The text counts strokes in the input's order.
        assert!(stdout(&o).contains("stroke 3:"), "{}", stdout(&o));
        let r: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&result).unwrap()).unwrap();
        let strokes = r["strokes"].as_array().unwrap();
        assert_eq!(strokes.len(), 3);
        let dot = &strokes[1];
        assert_eq!(dot["samples"], 1);
        assert_eq!(dot["segments"][0]["dot"], true);
        assert_eq!(dot["segments"][0]["kind"], "dot");
        assert_eq!(strokes[0]["segments"][0]["kind"], "movement");
        assert_eq!(dot["demonstration"][0][1].as_f64(), Some(3.0));
        assert!(strokes[0]["segments"][0].get("dot").is_none());
        // The result draws again on its own.
        let svg = dir.join("r.svg");
        let o = decomp(&[
            "plot",
            result.to_str().unwrap(),
            "--svg",
            svg.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    // A file of one sample has no movement at all: still an error.
    std::fs::write(&csv, "x,y\n1,2\n").unwrap();
    let o = decomp(&["decompose", csv.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("at least 2 samples, found 1"),
        "{}",
        stderr(&o)
    );
}

/// A pose log: a straight reach along x while the hand turns 60 degrees about x, then 60 about
/// z, with quaternion columns `qx, qy, qz, qw` as a logger writes them (scalar last, signs
/// flipping now and then).
#[test]
fn a_pose_log_reads_its_orientation_and_splits_where_the_turn_changes() {
    let dir = scratch("poses");
    let (n, turn) = (200usize, 60f64.to_radians());
    let mut text = String::from("t,x,y,z,qx,qy,qz,qw\n");
    for k in 0..=n {
        let f = k as f64 / (n / 2) as f64;
        // [x, y, z, w] of a turn about x by a, then about z by b after x by `turn`.
        let (a, b) = if k <= n / 2 {
            (turn * f, 0.0)
        } else {
            (turn, turn * (f - 1.0))
        };
        let (sa, ca) = (a / 2.0).sin_cos();
        let (sb, cb) = (b / 2.0).sin_cos();
        // q = q_z(b) * q_x(a)
        let mut q = [cb * sa, sb * sa, sb * ca, cb * ca];
        if k % 9 == 4 {
            q = q.map(|v| -v);
        }
        let x = 0.3 * k as f64 / n as f64;
        text += &format!(
            "{},{x},0.1,0.2,{},{},{},{}\n",
            0.01 * k as f64,
            q[0],
            q[1],
            q[2],
            q[3]
        );
    }
    let path = dir.join("reach.csv");
    std::fs::write(&path, text).unwrap();
    let r = result_json(path.to_str().unwrap(), &["--set", "minjerk-7"]);
    let record = &r["strokes"][0];
    let record = if record.is_null() { &r } else { record };
    assert_eq!(points(record), vec![0, 100, 200], "{record}");
    let angles: Vec<f64> = record["segments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["orientation"]["angle"].as_f64().unwrap())
        .collect();
    assert!(angles.iter().all(|a| (a - turn).abs() < 1e-6), "{angles:?}");
    // A tolerance above the whole reach's angular error reads one movement.
    let loose = result_json(
        path.to_str().unwrap(),
        &["--set", "minjerk-7", "--angle-tolerance", "60"],
    );
    let loose = if loose["strokes"][0].is_null() {
        &loose
    } else {
        &loose["strokes"][0]
    };
    assert_eq!(points(loose), vec![0, 200]);
    // The CSV output gains the turn and the angular error of each segment.
    let o = decomp(&[
        "decompose",
        path.to_str().unwrap(),
        "--set",
        "minjerk-7",
        "--format",
        "csv",
    ]);
    let csv = stdout(&o);
    let mut lines = csv.lines();
    assert!(
        lines.next().unwrap().ends_with(",kind,turn,angular_error"),
        "{csv}"
    );
    let turn: f64 = lines
        .next()
        .unwrap()
        .split(',')
        .nth(18)
        .unwrap()
        .parse()
        .unwrap();
    assert!((turn - 60f64.to_radians()).abs() < 1e-6, "{csv}");
    // The text summary gives each segment's turn and angular error in degrees, and the
    // picture draws orientation frames along the path (their x axes in vermillion).
    let svg = dir.join("reach.svg");
    let o = decomp(&[
        "decompose",
        path.to_str().unwrap(),
        "--set",
        "minjerk-7",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    let text = stdout(&o);
    assert!(text.contains("turn deg  angle error"), "{text}");
    let rows: Vec<&str> = text.lines().filter(|l| l.contains("straight")).collect();
    assert_eq!(rows.len(), 2, "{text}");
    for row in rows {
        let cells: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(cells[cells.len() - 2], "60.00", "{row}");
    }
    let picture = std::fs::read_to_string(&svg).unwrap();
    let frames = picture.matches("#D55E00").count();
    // Nine frames in each of the three views.
    assert_eq!(frames, 27, "{frames}");
    let plain = dir.join("plain.csv");
    let positions: String = std::fs::read_to_string(&path)
        .unwrap()
        .lines()
        .map(|l| l.split(',').take(4).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    std::fs::write(&plain, positions).unwrap();
    let o = decomp(&[
        "decompose",
        plain.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!std::fs::read_to_string(&svg).unwrap().contains("#D55E00"));
    assert!(!stdout(&o).contains("turn deg"));
    // A quaternion of zero length is refused, naming its line.
    std::fs::write(&path, "x,y,qx,qy,qz,qw\n0,0,0,0,0,1\n1,0,0,0,0,0\n").unwrap();
    let o = decomp(&["decompose", path.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("line 3, column 6 (qw)"),
        "{}",
        stderr(&o)
    );
}

/// Two minimum-jerk reaches of a 7-joint arm, as CSV lines `t,j1..j7`.
fn arm_reaches() -> Vec<String> {
    let blend = |s: f64| 10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5);
    let (a, b, c) = (
        [0.0; 7],
        [0.5, -0.3, 0.2, 0.8, 0.1, -0.4, 0.3],
        [0.2, 0.4, -0.2, 1.2, 0.5, 0.0, -0.1],
    );
    (0..=200)
        .map(|k| {
            let (from, to, s) = if k <= 100 {
                (a, b, blend(k as f64 / 100.0))
            } else {
                (b, c, blend((k - 100) as f64 / 100.0))
            };
            let joints: Vec<String> = (0..7)
                .map(|j| format!("{}", from[j] + (to[j] - from[j]) * s))
                .collect();
            format!("{},{}", k as f64 * 0.01, joints.join(","))
        })
        .collect()
}

#[test]
fn a_joint_space_log_reads_by_its_header_by_named_columns_and_without_a_header() {
    let dir = scratch("joints");
    let lines = arm_reaches();
    let named = dir.join("arm.csv");
    std::fs::write(
        &named,
        format!("t,j1,j2,j3,j4,j5,j6,j7\n{}\n", lines.join("\n")),
    )
    .unwrap();
    let r = result_json(named.to_str().unwrap(), &[]);
    assert_eq!(r["dim"], 7);
    assert_eq!(points(&r), vec![0, 100, 200]);
    for s in r["segments"].as_array().unwrap() {
        let rotation = s["transform"]["rotation"].as_array().unwrap();
        assert_eq!(rotation.len(), 7);
        assert!(
            rotation
                .iter()
                .all(|row| row.as_array().unwrap().len() == 7)
        );
        assert_eq!(s["transform"]["origin"].as_array().unwrap().len(), 7);
    }
    assert!(
        r["reproduction"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p.as_array().unwrap().len() == 7)
    );
    // Other names, picked with dims=..., and the same numbers without a header.
    let other = dir.join("other.csv");
    std::fs::write(
        &other,
        format!("time,a,b,c,d,e,f,g\n{}\n", lines.join("\n")),
    )
    .unwrap();
    let spec = "dims=a,b,c,d,e,f,g,t=time";
    assert_eq!(
        points(&result_json(other.to_str().unwrap(), &["--columns", spec])),
        vec![0, 100, 200]
    );
    let bare = dir.join("bare.csv");
    let joints_only: Vec<String> = lines
        .iter()
        .map(|l| l.split_once(',').unwrap().1.to_string())
        .collect();
    std::fs::write(&bare, joints_only.join("\n")).unwrap();
    let r = result_json(bare.to_str().unwrap(), &[]);
    assert_eq!(
        (r["dim"].as_u64(), points(&r)),
        (Some(7), vec![0, 100, 200])
    );
    // The segments CSV carries the origin's seven coordinates.
    let o = decomp(&["decompose", named.to_str().unwrap(), "--format", "csv"]);
    let text = stdout(&o);
    let header = text.lines().next().unwrap();
    assert!(
        header.ends_with(",kind,origin_4,origin_5,origin_6,origin_7"),
        "{header}"
    );
    let second = text.lines().nth(2).unwrap();
    assert!(second.ends_with(",0.8,0.1,-0.4,0.3"), "{second}");
    // The picture: principal axes and each joint against time.
    let svg = dir.join("arm.svg");
    let o = decomp(&[
        "decompose",
        named.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("first two principal axes") && text.contains("x7 against time"));
    // A ragged line and a missing dims column are named.
    let ragged = dir.join("ragged.csv");
    std::fs::write(&ragged, "1,2,3,4,5\n1,2,3,4\n").unwrap();
    let o = decomp(&["decompose", ragged.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("line 2: 4 fields, expected 5"),
        "{}",
        stderr(&o)
    );
    let o = decomp(&[
        "decompose",
        other.to_str().unwrap(),
        "--columns",
        "dims=a,b,h",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no `h` column"), "{}", stderr(&o));
}

#[test]
fn generate_lays_primitives_in_r_d_and_eval_reads_them() {
    let dir = scratch("generate-dim");
    let out = dir.join("joints");
    let o = decomp(&[
        "generate",
        "--out",
        out.to_str().unwrap(),
        "--dim",
        "12",
        "--count",
        "4",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let first = std::fs::read_to_string(out.join("synthetic-0000.csv")).unwrap();
    assert!(first.starts_with("x1,x2,x3,x4,x5,x6,x7,x8,x9,x10,x11,x12\n"));
    let json = dir.join("eval.json");
    let o = decomp(&[
        "eval",
        out.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = decomp(&["generate", "--out", out.to_str().unwrap(), "--dim", "65"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("dimension must lie in 2..=64"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_ros_pose_export_reads_without_columns() {
    // `rostopic echo -p /pose > pose.csv`: `%time` in epoch nanoseconds, header fields, a text
    // frame id, the position and the orientation of a geometry_msgs/PoseStamped, at 500 Hz.
    let mut text = String::from(
        "%time,field.header.seq,field.header.stamp,field.header.frame_id,\
         field.pose.position.x,field.pose.position.y,field.pose.position.z,\
         field.pose.orientation.x,field.pose.orientation.y,field.pose.orientation.z,\
         field.pose.orientation.w\n",
    );
    let start: u64 = 1_700_000_000_000_000_000;
    for k in 0..600u64 {
        let stamp = start + k * 2_000_000;
        let u = k as f64 / 599.0;
        let half = 0.25 * u; // a turn of 0.5 rad about z, half-angle
        text += &format!(
            "{stamp},{k},{stamp},base_link,{:.6},{:.6},{:.6},0,0,{:.6},{:.6}\n",
            0.4 + 0.2 * (3.0 * u).cos(),
            0.1 * (5.0 * u).sin(),
            0.3 + 0.05 * u,
            half.sin(),
            half.cos()
        );
    }
    let dir = scratch("ros-export");
    let input = dir.join("pose.csv");
    std::fs::write(&input, text).unwrap();
    let json = dir.join("pose.json");
    let o = decomp(&[
        "decompose",
        input.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("times read as nanoseconds (from the column name `%time`"),
        "{}",
        stderr(&o)
    );
    assert!(stdout(&o).contains("600 samples, 3D"), "{}", stdout(&o));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(r["dim"], 3);
    let segments = r["segments"].as_array().unwrap();
    // Seconds: 599 steps of 2 ms (stamps this large carry about 0.3 us of rounding).
    let t0 = segments[0]["t_start"].as_f64().unwrap();
    let t1 = segments.last().unwrap()["t_end"].as_f64().unwrap();
    assert!((t0 - 1.7e9).abs() < 1e-3, "{t0}");
    assert!((t1 - t0 - 1.198).abs() < 1e-5, "{}", t1 - t0);
    // The orientation was read (a pose demonstration's segments carry their turn).
    assert!(r.to_string().contains("orientation"), "{r}");
}
