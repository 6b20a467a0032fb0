//! Rests: a robot log that holds its pose between moves reads as moves and rests.

mod common;

use std::f64::consts::PI;

use common::{decomp, scratch, stderr, stdout};

/// A deterministic standard normal sequence (a linear congruential generator and Box-Muller).
fn normals(n: usize, mut state: u64) -> Vec<f64> {
    let mut uniform = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let (u, v) = (uniform(), uniform());
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        })
        .collect()
}

/// Minimum-jerk progress from 0 to 1.
fn min_jerk(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)
}

/// A 500 Hz log `time,px,py,pz,effort` (metres), noise sigma 0.2 mm: three one-second moves
/// between poses, with rests of 0.6 s and 0.8 s between them. Returns the text and the rests'
/// true times.
fn robot_log() -> (String, Vec<(f64, f64)>) {
    let poses = [
        [0.40, 0.00, 0.30],
        [0.55, 0.15, 0.25],
        [0.45, 0.30, 0.40],
        [0.30, 0.10, 0.30],
    ];
    // (start time, end time, from pose) of each move; rests between.
    let moves = [(0.0, 1.0, 0), (1.6, 2.6, 1), (3.4, 4.4, 2)];
    let rests = vec![(1.0, 1.6), (2.6, 3.4)];
    let n = 2200;
    let noise = normals(3 * n, 11);
    let mut text = String::from("time,px,py,pz,effort\n");
    for k in 0..n {
        let t = k as f64 / 500.0;
        let (t0, t1, from) = *moves.iter().rev().find(|m| t >= m.0).unwrap();
        let u = min_jerk((t - t0) / (t1 - t0));
        let (a, b) = (poses[from], poses[from + 1]);
        let p: Vec<f64> = (0..3)
            .map(|c| a[c] + (b[c] - a[c]) * u + 2e-4 * noise[3 * k + c])
            .collect();
        text += &format!(
            "{t:.3},{:.6},{:.6},{:.6},{:.2}\n",
            p[0],
            p[1],
            p[2],
            1.5 + u
        );
    }
    (text, rests)
}

const COLUMNS: &str = "x=px,y=py,z=pz,t=time";

#[test]
fn a_robot_log_reads_as_moves_and_rests() {
    let dir = scratch("rests");
    let (text, truth) = robot_log();
    let input = dir.join("log.csv");
    std::fs::write(&input, text).unwrap();
    let i = input.to_str().unwrap();
    let json = dir.join("log.json");
    let o = decomp(&[
        "decompose",
        i,
        "--columns",
        COLUMNS,
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("(2 rests)"), "{}", stdout(&o));
    assert!(stdout(&o).contains("still: no primitive fitted"));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let segments = r["segments"].as_array().unwrap();
    let rests: Vec<&serde_json::Value> = segments
        .iter()
        .filter(|s| s["rest"].as_bool() == Some(true))
        .collect();
    assert_eq!(rests.len(), 2, "{segments:#?}");
    for (s, (t0, t1)) in rests.iter().zip(&truth) {
        assert_eq!(s["primitive"], "rest");
        assert_eq!(s["transform"]["scale"], 0.0);
        // Found within 0.15 s of the true rest (the moves start and end slowly).
        let (a, b) = (s["t_start"].as_f64().unwrap(), s["t_end"].as_f64().unwrap());
        assert!(
            (a - t0).abs() < 0.15 && (b - t1).abs() < 0.15,
            "{a}..{b} vs {t0}..{t1}"
        );
        // A rest's samples lie in a box of side 8 sigma (1.6 mm), reproduced by their mean:
        // within the box's diagonal of it.
        assert!(
            s["max_error"].as_f64().unwrap() < 8.0 * 3f64.sqrt() * 2e-4,
            "{s}"
        );
    }
    // The segments cover the samples, contiguous; each move is read by primitives.
    assert_eq!(segments[0]["start"], 0);
    for w in segments.windows(2) {
        assert_eq!(w[0]["end"], w[1]["start"]);
    }
    assert!(segments.iter().filter(|s| s["rest"].is_null()).count() >= 3);
    // Every segment says its kind; the flag stays for older readers and agrees.
    for s in segments {
        let rest = s["rest"].as_bool() == Some(true);
        assert_eq!(s["kind"], if rest { "rest" } else { "movement" }, "{s}");
    }
    // The summary counts the movements (what every table calls segments) and names the rests.
    let movements = segments.iter().filter(|s| s["kind"] == "movement").count();
    assert!(
        stdout(&o).contains(&format!("{movements} segments (2 rests)")),
        "{}",
        stdout(&o)
    );
    // CSV rows name the rests.
    let o = decomp(&["decompose", i, "--columns", COLUMNS, "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = stdout(&o);
    assert!(csv.lines().next().unwrap().ends_with(",kind"));
    assert_eq!(csv.lines().filter(|l| l.ends_with(",rest")).count(), 2);
    // The picture draws a ring at each rest.
    let svg = dir.join("log.svg");
    let o = decomp(&[
        "decompose",
        i,
        "--columns",
        COLUMNS,
        "--svg",
        svg.to_str().unwrap(),
        "--view",
        "xy",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(svg.matches("stroke=\"#5A5A5A\"").count(), 2, "rest rings");
}

#[test]
fn min_rest_sets_the_shortest_rest_or_turns_rests_off() {
    let dir = scratch("min-rest");
    let (text, _) = robot_log();
    let input = dir.join("log.csv");
    std::fs::write(&input, text).unwrap();
    let i = input.to_str().unwrap();
    let rests = |flag: &str| {
        let o = decomp(&[
            "decompose",
            i,
            "--columns",
            COLUMNS,
            "--min-rest",
            flag,
            "--format",
            "csv",
        ]);
        assert!(o.status.success(), "{flag}: {}", stderr(&o));
        stdout(&o).lines().filter(|l| l.ends_with(",rest")).count()
    };
    assert_eq!(rests("off"), 0);
    // The rests of 0.6 s and 0.8 s read about 0.15 s longer (the moves end and start slowly,
    // within the noise): only the second lasts 0.9 s, neither 1.2 s.
    assert_eq!(rests("0.9s"), 1);
    assert_eq!(rests("1.2s"), 0);
    for bad in ["0s", "-1s", "fast", "1"] {
        let o = decomp(&["decompose", i, "--columns", COLUMNS, "--min-rest", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(stderr(&o).contains("--min-rest"), "{bad}: {}", stderr(&o));
    }
}

#[test]
fn an_animation_keeps_the_rests_and_ends_at_the_result() {
    let dir = scratch("rests-animate");
    let (text, _) = robot_log();
    let input = dir.join("log.csv");
    std::fs::write(&input, text).unwrap();
    let i = input.to_str().unwrap();
    let out = dir.join("steps.svg");
    let o = decomp(&["decompose", i, "--columns", COLUMNS, "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let result: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let kinds: Vec<&str> = result["segments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["kind"].as_str().unwrap())
        .collect();
    let movements = kinds.iter().filter(|k| **k == "movement").count();
    let rests = kinds.iter().filter(|k| **k == "rest").count();
    assert_eq!(rests, 2, "{kinds:?}");
    let o = decomp(&[
        "animate",
        i,
        "--columns",
        COLUMNS,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&out).unwrap();
    let frames: Vec<&str> = svg.split("<g class=\"frame\"").skip(1).collect();
    assert!(frames.len() > 1);
    // Every frame draws the two rests (a ring each, r = 7) in each of the three views of 3D
    // input; the last draws the result's movements too (a line per movement in each view).
    for f in &frames {
        assert_eq!(
            f.matches(" r=\"7\"").count(),
            2 * 3,
            "a frame without the rests"
        );
    }
    // Every segment's shape (a line per movement, a ring per rest) tells what it is.
    let last = frames.last().unwrap();
    assert_eq!(
        last.matches("<title>").count(),
        (movements + 2) * 3,
        "{last}"
    );
    assert_eq!(
        last.matches("<title>rest: samples").count(),
        2 * 3,
        "{last}"
    );
}

/// The robot log with its stamps rewritten: `column` names the time column, and each stamp t
/// (seconds) is written as `stamp(t)`.
fn restamped(column: &str, stamp: impl Fn(f64) -> String) -> String {
    let (text, _) = robot_log();
    let mut lines = text.lines();
    let header = lines.next().unwrap().replacen("time", column, 1);
    let mut out = header + "\n";
    for l in lines {
        let (t, rest) = l.split_once(',').unwrap();
        out += &format!("{},{rest}\n", stamp(t.parse().unwrap()));
    }
    out
}

#[test]
fn stamps_in_any_unit_read_as_seconds_and_say_so() {
    let dir = scratch("time-units");
    // A ROS export's epoch nanoseconds, a tablet's milliseconds named so, epoch milliseconds
    // under a plain `time`, and microseconds since start said with --time-unit.
    let start = 1_700_000_000.0;
    let cases: [(&str, String, &[&str], &str); 4] = [
        (
            "ros.csv",
            restamped("%time", |t| format!("{:.0}", (start + t) * 1e9)),
            &[],
            "times read as nanoseconds (from the column name `%time`",
        ),
        (
            "tablet.csv",
            restamped("timestamp_ms", |t| format!("{:.0}", t * 1e3)),
            &[],
            "times read as milliseconds (from the column name `timestamp_ms`",
        ),
        (
            "epoch.csv",
            restamped("time", |t| format!("{:.0}", (start + t) * 1e3)),
            &[],
            "times read as milliseconds (the stamps are dates; median step 2, 500 Hz)",
        ),
        (
            "us.csv",
            restamped("time", |t| format!("{:.0}", t * 1e6)),
            &["--time-unit", "us"],
            "times read as microseconds (given; median step 2000, 500 Hz)",
        ),
    ];
    let (_, truth) = robot_log();
    for (name, text, flags, note) in cases {
        let input = dir.join(name);
        std::fs::write(&input, text).unwrap();
        let json = dir.join(format!("{name}.json"));
        let column = if name == "ros.csv" {
            "%time"
        } else if name == "tablet.csv" {
            "timestamp_ms"
        } else {
            "time"
        };
        let columns = format!("x=px,y=py,z=pz,t={column}");
        let mut args = vec![
            "decompose",
            input.to_str().unwrap(),
            "--columns",
            &columns,
            "--json",
            json.to_str().unwrap(),
        ];
        args.extend_from_slice(flags);
        let o = decomp(&args);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(note), "{name}: {}", stderr(&o));
        assert!(stdout(&o).contains("(2 rests)"), "{name}: {}", stdout(&o));
        let r: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let t0 = r["segments"][0]["t_start"].as_f64().unwrap();
        let rests: Vec<(f64, f64)> = r["segments"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|s| s["kind"] == "rest")
            .map(|s| {
                let at = |k: &str| s[k].as_f64().unwrap() - t0;
                (at("t_start"), at("t_end"))
            })
            .collect();
        assert_eq!(rests.len(), 2, "{name}");
        for ((a, b), (t_a, t_b)) in rests.iter().zip(&truth) {
            assert!(
                (a - t_a).abs() < 0.15 && (b - t_b).abs() < 0.15,
                "{name}: {a}..{b} vs {t_a}..{t_b}"
            );
        }
    }
    // A unit that is not one is refused.
    let o = decomp(&["decompose", "x.csv", "--time-unit", "hours"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("not a time unit"), "{}", stderr(&o));
}

/// A 200 Hz log `t,x,y,z` of three bent reaches (1.2 s, minimum-jerk timing, bent sideways by a
/// hump, a wave and a bump) with still poses of 1 s before, between and after them, noise sigma
/// 0.5 mm; the reaches' true first and last lines (0-based samples).
fn reaching_log() -> (Vec<String>, Vec<(usize, usize)>) {
    /// From, to, the sideways bend's direction and amplitude, and its shape over the progress.
    type Reach = ([f64; 3], [f64; 3], [f64; 3], fn(f64) -> f64);
    let reaches: [Reach; 3] = [
        ([0.0, 0.0, 0.0], [0.3, 0.1, 0.05], [0.0, 0.08, 0.03], |s| {
            (PI * s).sin()
        }),
        (
            [0.3, 0.1, 0.05],
            [0.1, 0.35, 0.1],
            [0.06, 0.0, -0.02],
            |s| (2.0 * PI * s).sin(),
        ),
        ([0.1, 0.35, 0.1], [0.0, 0.0, 0.0], [0.0, 0.0, 0.07], |s| {
            (PI * s).sin().powi(2)
        }),
    ];
    let mut poses: Vec<[f64; 3]> = Vec::new();
    let mut truth = Vec::new();
    let still = |p: [f64; 3], poses: &mut Vec<[f64; 3]>| poses.extend(std::iter::repeat_n(p, 200));
    still(reaches[0].0, &mut poses);
    for (a, b, bend, shape) in reaches {
        let first = poses.len();
        for k in 0..=240 {
            let s = min_jerk(k as f64 / 240.0);
            poses.push(std::array::from_fn(|c| {
                a[c] + (b[c] - a[c]) * s + bend[c] * shape(s)
            }));
        }
        truth.push((first, poses.len() - 1));
        still(b, &mut poses);
    }
    let noise = normals(3 * poses.len(), 5);
    let lines = poses
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let q: Vec<String> = (0..3)
                .map(|c| format!("{:.6}", p[c] + 5e-4 * noise[3 * k + c]))
                .collect();
            format!("{:.3},{}", k as f64 / 200.0, q.join(","))
        })
        .collect();
    (lines, truth)
}

#[test]
fn dmps_learned_from_a_logs_own_reaches_read_it_back_as_those_reaches() {
    let dir = scratch("own-reaches");
    let (lines, truth) = reaching_log();
    let header = "t,x,y,z".to_string();
    let log = dir.join("log.csv");
    std::fs::write(
        &log,
        [header.clone()]
            .iter()
            .chain(&lines)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n"),
    )
    .unwrap();
    // Each reach as the log holds it, cut at its true first and last samples.
    let mut reach_files = Vec::new();
    for (i, &(a, b)) in truth.iter().enumerate() {
        let path = dir.join(format!("reach{}.csv", i + 1));
        let text = std::iter::once(&header)
            .chain(&lines[a..=b])
            .cloned()
            .collect::<Vec<_>>();
        std::fs::write(&path, text.join("\n")).unwrap();
        reach_files.push(path.display().to_string());
    }
    let set = dir.join("reaches.ron");
    let mut args = vec!["dmp", "learn"];
    args.extend(reach_files.iter().map(String::as_str));
    let set_s = set.display().to_string();
    args.extend(["--out", &set_s]);
    let o = decomp(&args);
    assert!(o.status.success(), "{}", stderr(&o));

    let o = decomp(&[
        "decompose",
        &log.display().to_string(),
        "--set",
        &set_s,
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let segments = r["segments"].as_array().unwrap();
    let read: Vec<(&str, u64, u64)> = segments
        .iter()
        .map(|s| {
            let name = if s["kind"] == "rest" {
                "rest"
            } else {
                s["primitive"].as_str().unwrap()
            };
            (
                name,
                s["start"].as_u64().unwrap(),
                s["end"].as_u64().unwrap(),
            )
        })
        .collect();
    let names: Vec<&str> = read.iter().map(|s| s.0).collect();
    assert_eq!(
        names,
        ["rest", "reach1", "rest", "reach2", "rest", "reach3", "rest"],
        "{read:?}"
    );
    // Each reach where the log has it, to within 0.2 s (40 samples) at either end: its first
    // and last tenths move less than the noise shows, and the rests beside it may keep or give
    // up those samples.
    for (k, &(a, b)) in truth.iter().enumerate() {
        let (_, start, end) = read[2 * k + 1];
        assert!(
            start.abs_diff(a as u64) <= 40 && end.abs_diff(b as u64) <= 40,
            "{read:?} vs {truth:?}"
        );
    }
    // The same in one step: a DMP per movement of the log, learned from the log itself.
    let own = dir.join("own.ron");
    let own_s = own.display().to_string();
    let log_s = log.display().to_string();
    let o = decomp(&["dmp", "learn", &log_s, "--movements", "--out", &own_s]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("3 DMPs"), "{}", stdout(&o));
    let o = decomp(&["decompose", &log_s, "--set", &own_s, "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let names: Vec<String> = r["segments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            if s["kind"] == "rest" {
                "rest".to_string()
            } else {
                s["primitive"].as_str().unwrap().to_string()
            }
        })
        .collect();
    assert_eq!(
        names,
        ["rest", "log-1", "rest", "log-2", "rest", "log-3", "rest"],
        "{r}"
    );
}
