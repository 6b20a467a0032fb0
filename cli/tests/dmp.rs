//! `decomp dmp learn` and DMP set files wherever a set is accepted.

mod common;

use common::{decomp, fixture, scratch, stderr, stdout};

#[test]
fn learned_set_decomposes_its_own_letter() {
    let dir = scratch("dmp-learn");
    let out = dir.join("letters.ron");
    let letters: Vec<String> = ["S", "C", "N", "W"]
        .iter()
        .map(|l| fixture(&format!("pbdlib/{l}_demo01.csv")))
        .collect();
    let mut args = vec!["dmp", "learn"];
    args.extend(letters.iter().map(String::as_str));
    args.extend(["--out", out.to_str().unwrap(), "--basis", "30"]);
    let o = decomp(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = stdout(&o);
    for name in ["S_demo01", "C_demo01", "N_demo01", "W_demo01"] {
        assert!(table.contains(name), "{table}");
    }
    assert!(table.contains("4 DMPs"), "{table}");
    let text = std::fs::read_to_string(&out).unwrap();
    // The one set format, as every set file.
    assert!(
        text.starts_with("(") && text.contains("source: Dmp(Weights("),
        "{text}"
    );

    // The set loads wherever a set is accepted: a letter it learned reads as that one DMP.
    let o = decomp(&[
        "decompose",
        &letters[1],
        "--set",
        out.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["set"], "letters");
    let segments = r["segments"].as_array().unwrap();
    assert_eq!(segments.len(), 1, "{r}");
    assert_eq!(segments[0]["primitive"], "C_demo01");

    // `sets sample` prints it in the chord frame; `sets show` describes and draws it.
    let o = decomp(&["sets", "sample", out.to_str().unwrap(), "--samples", "5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let sampled: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let points = sampled["primitives"][0]["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    assert_eq!(points[0], serde_json::json!([0.0, 0.0]));
    assert_eq!(points[4], serde_json::json!([1.0, 0.0]));
    let svg = dir.join("letters.svg");
    let o = decomp(&[
        "sets",
        "show",
        out.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (paths, inked) = common::inspect_svg(
        &std::fs::read_to_string(&svg).unwrap(),
        common::SEGMENT_WIDTH,
    );
    assert_eq!(paths, 4);
    assert!(inked > 100);
}

#[test]
fn an_imitating_set_file_resolves_the_set_it_names() {
    let dir = scratch("dmp-imitate");
    let file = dir.join("seven.ron");
    std::fs::write(
        &file,
        "// the 7-set as DMPs\nDmpSet(name: \"seven\", source: Imitate(set: \"minjerk-7\", basis: 20))\n",
    )
    .unwrap();
    let o = decomp(&["sets", "show", file.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let shown = stdout(&o);
    assert!(
        shown.starts_with("seven: 7 primitives, precision 0.05"),
        "{shown}"
    );
    // The older dialect reads, with a note naming the file and the command that rewrites it.
    assert!(
        stderr(&o).contains("note: ")
            && stderr(&o).contains(file.to_str().unwrap())
            && stderr(&o).contains("decomp sets convert"),
        "{}",
        stderr(&o)
    );
    // Converted, it is the same set in the one format, its comment kept, and reads without a note.
    let new = dir.join("seven-new.ron");
    let o = decomp(&[
        "sets",
        "convert",
        file.to_str().unwrap(),
        "--out",
        new.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&new).unwrap();
    assert!(text.starts_with("// the 7-set as DMPs\n"), "{text}");
    assert!(text.contains("source: Dmp(Imitate("), "{text}");
    let o = decomp(&["sets", "show", new.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), shown);
    assert!(!stderr(&o).contains("note"), "{}", stderr(&o));
    // A file that imitates itself is stopped, with the file named.
    std::fs::write(&file, "(source: Dmp(Imitate(set: \"seven.ron\")))").unwrap();
    let o = decomp(&["sets", "show", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("in a cycle") && stderr(&o).contains("seven.ron -> "),
        "{}",
        stderr(&o)
    );
    // Converting a file that does not load writes nothing.
    let none = dir.join("none.ron");
    let o = decomp(&[
        "sets",
        "convert",
        file.to_str().unwrap(),
        "--out",
        none.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!none.exists());
}

#[test]
fn bad_demonstrations_and_files_exit_2_and_write_nothing() {
    let dir = scratch("dmp-bad");
    let out = dir.join("set.ron");
    let out_s = out.to_str().unwrap();
    // A closed stroke (the UCI "o" nearly closes; a circle closes exactly).
    let circle = dir.join("circle.csv");
    let mut text = String::from("x,y\n");
    for k in 0..=64 {
        let a = std::f64::consts::TAU * k as f64 / 64.0;
        text += &format!("{},{}\n", a.cos(), a.sin());
    }
    std::fs::write(&circle, &text).unwrap();
    let two = dir.join("two.csv");
    std::fs::write(&two, "x,y\n0,0\n1,1\n2,0\n\n5,5\n6,6\n").unwrap();
    let letter = fixture("pbdlib/S_demo01.csv");
    for (args, needle) in [
        (vec![circle.to_str().unwrap()], "circle.csv: start and end"),
        (vec![two.to_str().unwrap()], "two.csv: has 2 strokes"),
        (
            vec![letter.as_str(), letter.as_str()],
            "a second demonstration named `S_demo01`",
        ),
        (
            vec![letter.as_str(), "--basis", "1"],
            "--basis must be 2 to 500",
        ),
        (vec![letter.as_str(), "--precision", "0"], "--precision"),
        (vec!["missing.csv"], "missing.csv"),
    ] {
        let mut all = vec!["dmp", "learn"];
        all.extend(args);
        all.extend(["--out", out_s]);
        let o = decomp(&all);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{all:?}: {}", stderr(&o));
        assert!(!out.exists(), "{all:?} wrote {out_s}");
    }
    // A broken set file is reported with its line and column.
    let bad = dir.join("bad.ron");
    std::fs::write(
        &bad,
        "(\n  precision: 0.02,\n  source: Dmp(Weights(primitives: 3)),\n)",
    )
    .unwrap();
    let o = decomp(&["decompose", &letter, "--set", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("bad.ron: line 3, column"),
        "{}",
        stderr(&o)
    );
}

/// A pose log `t,x,y,z,qx,qy,qz,qw` at 100 Hz: a reach with a bend while the wrist turns
/// `turn` radians about z and tilts about x on the way.
fn pose_log(turn: f64) -> String {
    let mut text = String::from("t,x,y,z,qx,qy,qz,qw\n");
    let n = 150;
    for k in 0..n {
        let t = k as f64 / (n - 1) as f64;
        let s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
        let (x, y, z) = (0.3 * s, 0.05 * (std::f64::consts::PI * s).sin(), 0.2);
        // Rotation vector (0.4 sin(pi s), 0, turn s), as a quaternion.
        let (ax, az) = (0.4 * (std::f64::consts::PI * s).sin(), turn * s);
        let angle = (ax * ax + az * az).sqrt();
        let (sin, cos) = (angle / 2.0).sin_cos();
        let (qx, qz) = if angle > 0.0 {
            (ax / angle * sin, az / angle * sin)
        } else {
            (0.0, 0.0)
        };
        text.push_str(&format!(
            "{:.2},{x:.6},{y:.6},{z:.6},{qx:.9},0,{qz:.9},{cos:.9}\n",
            k as f64 * 0.01
        ));
    }
    text
}

#[test]
fn a_pose_log_learns_a_cartesian_dmp() {
    let dir = scratch("dmp-pose");
    let log = dir.join("reach.csv");
    std::fs::write(&log, pose_log(1.2)).unwrap();
    let out = dir.join("reaches.ron");
    let o = decomp(&[
        "dmp",
        "learn",
        log.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = stdout(&o);
    assert!(
        table.contains("max angle") && table.contains("1 with orientation"),
        "{table}"
    );
    // The angle column: a smooth turn is reproduced to well under a degree.
    let row = table.lines().find(|l| l.starts_with("reach")).unwrap();
    let degrees: f64 = row.split_whitespace().nth(6).unwrap().parse().unwrap();
    assert!(degrees < 0.5, "{row}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.contains("orientation: Some((") && text.contains("turn: ["),
        "{text}"
    );
    // The set reads its own log back as the one reach it learned.
    let o = decomp(&[
        "decompose",
        log.to_str().unwrap(),
        "--set",
        out.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let segments = r["segments"].as_array().unwrap();
    assert_eq!(segments.len(), 1, "{r}");
    assert_eq!(segments[0]["primitive"], "reach");
}

#[test]
fn a_pose_log_a_full_turn_from_its_end_is_refused_naming_the_file() {
    let dir = scratch("dmp-screw");
    let log = dir.join("screw.csv");
    // One and a half turns about z: the first samples are more than a full turn from the end.
    std::fs::write(&log, pose_log(3.0 * std::f64::consts::PI)).unwrap();
    let out = dir.join("screw.ron");
    let o = decomp(&[
        "dmp",
        "learn",
        log.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("screw.csv") && e.contains("full turn"), "{e}");
    assert!(!out.exists());
}

/// A 7-joint reach from `from` to `to` (101 samples at 100 Hz, minimum-jerk timing) bent
/// sideways along `bend` by `shape(s)`, as CSV lines `t,j1..j7` from time `t0`.
fn joint_reach(
    from: [f64; 7],
    to: [f64; 7],
    bend: [f64; 7],
    shape: impl Fn(f64) -> f64,
    t0: f64,
) -> Vec<String> {
    (0..=100)
        .map(|k| {
            let t = k as f64 / 100.0;
            let s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
            let q: Vec<String> = (0..7)
                .map(|j| format!("{}", from[j] + (to[j] - from[j]) * s + bend[j] * shape(s)))
                .collect();
            format!("{},{}", t0 + k as f64 * 0.01, q.join(","))
        })
        .collect()
}

#[test]
fn joint_space_demonstrations_learn_dmps_that_read_an_arm_log_back() {
    let dir = scratch("dmp-joints");
    let pi = std::f64::consts::PI;
    let a = [0.0; 7];
    let b = [0.6, -0.3, 0.2, 0.9, 0.1, -0.4, 0.3];
    let c = [0.1, 0.5, -0.3, 1.3, 0.6, 0.1, -0.2];
    let (bend1, bend2) = (
        [0.0, 0.3, 0.3, 0.0, -0.2, 0.0, 0.1],
        [0.2, 0.0, 0.1, -0.3, 0.0, 0.2, 0.0],
    );
    let hump = |s: f64| (pi * s).sin();
    let wave = |s: f64| (2.0 * pi * s).sin();
    let header = "t,j1,j2,j3,j4,j5,j6,j7\n";
    let hump_file = dir.join("hump.csv");
    let wave_file = dir.join("wave.csv");
    std::fs::write(
        &hump_file,
        header.to_string() + &joint_reach(a, b, bend1, hump, 0.0).join("\n"),
    )
    .unwrap();
    std::fs::write(
        &wave_file,
        header.to_string() + &joint_reach(a, c, bend2, wave, 0.0).join("\n"),
    )
    .unwrap();
    let set = dir.join("arm.ron");
    let o = decomp(&[
        "dmp",
        "learn",
        hump_file.to_str().unwrap(),
        wave_file.to_str().unwrap(),
        "--out",
        set.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("2 DMPs"), "{}", stdout(&o));
    // A log of the two movements in turn: the hump, then the wave from where the hump ended
    // (the wave's demonstration moved through joint space).
    let shifted: [f64; 7] = std::array::from_fn(|j| b[j] + c[j] - a[j]);
    let mut log = joint_reach(a, b, bend1, hump, 0.0);
    let second = joint_reach(b, shifted, bend2, wave, 1.0);
    log.extend(second.into_iter().skip(1));
    let path = dir.join("log.csv");
    std::fs::write(&path, header.to_string() + &log.join("\n")).unwrap();
    let o = decomp(&[
        "decompose",
        path.to_str().unwrap(),
        "--set",
        set.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let names: Vec<&str> = r["segments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["primitive"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["hump", "wave"], "{r}");
    // Split where the arm all but stops between them (samples 99 to 101 move about 1e-5 rad).
    let points = r["decomposition_points"].as_array().unwrap();
    let split = points[1].as_u64().unwrap();
    assert!(points.len() == 3 && split.abs_diff(100) <= 2, "{points:?}");
}
