//! Pictures end to end: SVG parsed and rasterised (resvg), PNG decoded, animations counted.

mod common;

use common::{
    SEGMENT_WIDTH, decomp, fixture, gif_frames, inspect_png, inspect_svg, result_json, scratch,
    stderr, stdout,
};

#[test]
fn decompose_draws_one_path_per_segment_in_svg_and_a_sized_png() {
    let dir = scratch("pictures");
    let input = fixture("uci/h_01.csv");
    let segments = result_json(&input, &[])["segments"]
        .as_array()
        .unwrap()
        .len();
    let (svg, png) = (dir.join("h.svg"), dir.join("h.png"));
    let o = decomp(&[
        "decompose",
        &input,
        "--svg",
        svg.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
        "--size",
        "320x240",
        "--no-names",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (paths, inked) = inspect_svg(&std::fs::read_to_string(&svg).unwrap(), SEGMENT_WIDTH);
    assert_eq!(paths, segments, "one path per segment");
    assert!(inked > 500, "the drawing shows: {inked} pixels");
    let (size, inked) = inspect_png(&std::fs::read(&png).unwrap());
    assert_eq!(size, (320, 240));
    assert!(inked > 500, "{inked} pixels drawn");
}

#[test]
fn plot_redraws_a_saved_result() {
    let dir = scratch("plot");
    let json = dir.join("w.json");
    let input = fixture("pbdlib/W_demo01.csv");
    let o = decomp(&["decompose", &input, "--json", json.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let result: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let segments = result["segments"].as_array().unwrap().len();
    let (svg, png) = (dir.join("w.svg"), dir.join("w.png"));
    let o = decomp(&[
        "plot",
        json.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
        "--draw-brush",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (paths, _) = inspect_svg(&std::fs::read_to_string(&svg).unwrap(), SEGMENT_WIDTH);
    assert_eq!(paths, segments);
    assert_eq!(inspect_png(&std::fs::read(&png).unwrap()).0, (640, 480));

    // A file that is not a result, and a result without its demonstration.
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{\"set\": 3}").unwrap();
    let o = decomp(&["plot", bad.to_str().unwrap(), "--svg", "x.svg"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not a decomp result"), "{}", stderr(&o));
    let mut stripped = result.clone();
    stripped.as_object_mut().unwrap().remove("demonstration");
    std::fs::write(&bad, stripped.to_string()).unwrap();
    let o = decomp(&["plot", bad.to_str().unwrap(), "--svg", "x.svg"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("demonstration"), "{}", stderr(&o));
    assert!(!std::path::Path::new("x.svg").exists());
}

#[test]
fn animation_has_one_frame_per_step_of_the_history() {
    let dir = scratch("animate");
    for strategy in ["paper", "refined"] {
        let input = fixture("uci/s_01.csv");
        let history = result_json(&input, &["--strategy", strategy])["history"]
            .as_array()
            .unwrap()
            .len();
        let (gif, svg) = (dir.join("s.gif"), dir.join("s.svg"));
        for out in [&gif, &svg] {
            let o = decomp(&[
                "animate",
                &input,
                "--out",
                out.to_str().unwrap(),
                "--strategy",
                strategy,
                "--size",
                "240x180",
            ]);
            assert!(o.status.success(), "{}", stderr(&o));
            assert!(stdout(&o).contains(&format!("{history} steps")));
        }
        assert_eq!(gif_frames(&std::fs::read(&gif).unwrap()), history);
        let text = std::fs::read_to_string(&svg).unwrap();
        assert_eq!(text.matches("<g class=\"frame\"").count(), history);
        let (_, inked) = inspect_svg(&text, SEGMENT_WIDTH);
        assert!(inked > 100);
    }
    let o = decomp(&["animate", &fixture("uci/s_01.csv"), "--out", "x.mp4"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains(".svg or .gif"));
}

#[test]
fn sets_show_lists_every_primitive_and_draws_a_gallery() {
    let dir = scratch("gallery");
    let svg = dir.join("g.svg");
    let o = decomp(&["sets", "show", "minjerk-7", "--svg", svg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.starts_with("minjerk-7: 7 primitives, precision 0.05"));
    assert!(text.contains("straight") && text.contains("via(0.50,+0.10)"));
    let (paths, inked) = inspect_svg(&std::fs::read_to_string(&svg).unwrap(), SEGMENT_WIDTH);
    assert_eq!(paths, 7, "one curve per primitive");
    assert!(inked > 200);
    let o = decomp(&["sets", "show", "no-such-set"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn a_picture_named_for_another_format_is_refused_before_any_work() {
    let dir = scratch("extension");
    let letter = fixture("uci/a_01.csv");
    for (flag, name, says) in [
        (
            "--png",
            "a.jpg",
            "--png writes PNG but the name ends in .jpg; name it .png",
        ),
        (
            "--svg",
            "a.png",
            "--svg writes SVG but the name ends in .png; name it .svg",
        ),
    ] {
        let path = dir.join(name);
        let json = dir.join("a.json");
        let o = decomp(&[
            "decompose",
            &letter,
            flag,
            path.to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2));
        assert!(stderr(&o).contains(says), "{}", stderr(&o));
        assert!(!path.exists() && !json.exists(), "nothing is written");
    }
    // Upper-case extensions are the same format.
    let path = dir.join("A.PNG");
    let o = decomp(&["decompose", &letter, "--png", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_3d_input_is_drawn_in_three_labelled_views_and_2d_can_be_flipped() {
    let dir = scratch("views");
    // A robot's move: a curve in xy while z rises, then a curve at constant height.
    let mut text = String::from("t,px,py,pz\n");
    for k in 0..400 {
        let t = k as f64 / 200.0;
        let z = 0.2 * (k.min(200) as f64 / 200.0);
        text += &format!(
            "{t},{:.5},{:.5},{z:.5}\n",
            0.3 * (2.0 * t).cos(),
            0.2 * (3.0 * t).sin()
        );
    }
    let input = dir.join("robot.csv");
    std::fs::write(&input, text).unwrap();
    let (i, svg) = (input.to_str().unwrap(), dir.join("r.svg"));
    let s = svg.to_str().unwrap();
    let columns = "x=px,y=py,z=pz,t=t";
    let o = decomp(&["decompose", i, "--columns", columns, "--svg", s]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in ["xy view", ">xz view<", ">yz view<"] {
        assert!(text.contains(label), "`{label}` missing");
    }
    let o = decomp(&[
        "decompose",
        i,
        "--columns",
        columns,
        "--svg",
        s,
        "--view",
        "xz",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("xz view") && !text.contains("yz view"));
    // 2D with y downwards: labelled, and the drawing is mirrored top to bottom.
    let first_y = |svg: &str| -> f64 {
        let p = svg.split("points=\"").nth(1).unwrap();
        p.split([' ', ',']).nth(1).unwrap().parse().unwrap()
    };
    let letter = fixture("uci/a_01.csv");
    decomp(&["decompose", &letter, "--svg", s]);
    let up = std::fs::read_to_string(&svg).unwrap();
    let o = decomp(&["decompose", &letter, "--svg", s, "--flip-y"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let down = std::fs::read_to_string(&svg).unwrap();
    assert!(down.contains("(y down)"));
    assert_ne!(first_y(&up), first_y(&down));
}

#[test]
fn names_stay_inside_the_picture_and_never_share_a_place() {
    let dir = scratch("labels");
    let svg = dir.join("w.svg");
    // A small picture of a letter of many segments (the 7-set reads more of them).
    let o = decomp(&[
        "decompose",
        &fixture("uci/b_01.csv"),
        "--set",
        "minjerk-7",
        "--svg",
        svg.to_str().unwrap(),
        "--size",
        "220x160",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    let attr = |tag: &str, name: &str| -> i32 {
        let v = tag.split(&format!(" {name}=\"")).nth(1).unwrap();
        v[..v.find('"').unwrap()].parse::<f64>().unwrap() as i32
    };
    let mut labels: Vec<(i32, i32)> = text
        .split("<text")
        .skip(1)
        .map(|t| (attr(t, "x"), attr(t, "y")))
        .collect();
    labels.pop(); // the title, drawn last
    // The title, too long for 220 pixels, is shortened from the left and keeps its end.
    let title = text.rsplit("<text").next().unwrap();
    let title = title
        .split('>')
        .nth(1)
        .unwrap()
        .split('<')
        .next()
        .unwrap()
        .trim();
    assert!(
        title.starts_with("...") && title.ends_with("segments"),
        "{title}"
    );
    assert!(!labels.is_empty());
    for (k, &(x, y)) in labels.iter().enumerate() {
        assert!(
            (0..220).contains(&x) && (26..160).contains(&y),
            "label at {x},{y}"
        );
        for &(x2, y2) in &labels[k + 1..] {
            assert!((x - x2).abs() >= 4 || (y - y2).abs() >= 4, "{labels:?}");
        }
    }
}

#[test]
fn svg_lines_keep_fractions_of_a_pixel_and_only_the_points_that_show() {
    let dir = scratch("subpixel");
    // 4000 samples of a gentle wave: about 10 samples per pixel of the 400-pixel-wide picture.
    let input = dir.join("dense.csv");
    let mut csv = String::from("x,y\n");
    for k in 0..4000 {
        let x = k as f64 / 3999.0;
        csv += &format!("{x},{}\n", 0.2 * (6.0 * x).sin());
    }
    std::fs::write(&input, csv).unwrap();
    let svg = dir.join("dense.svg");
    let o = decomp(&[
        "decompose",
        input.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    // The first polyline is the demonstration, drawn at the picture's resolution: of its 4000
    // samples only those that change the line by a tenth of a pixel, at positions with
    // fractions of a pixel, in the order drawn.
    let points = text.split("points=\"").nth(1).unwrap();
    let points = &points[..points.find('"').unwrap()];
    let xy: Vec<(f64, f64)> = points
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    assert!((10..1000).contains(&xy.len()), "{} points", xy.len());
    assert!(xy.windows(2).all(|w| w[1].0 > w[0].0), "x grows");
    let fractions = xy.iter().filter(|p| p.0.fract() != 0.0).count();
    assert!(fractions > xy.len() / 2, "{fractions} of {}", xy.len());
    // The sine through the kept points: every point of the wave between two kept points lies
    // within a tenth of a pixel of the straight line between them (the picture maps x and y
    // by one scale, so the wave's own points are known from the kept ones' x).
    let (first, last) = (xy[0], xy[xy.len() - 1]);
    let scale = (last.0 - first.0) / 1.0;
    let wave = |px: f64| {
        let x = (px - first.0) / scale;
        first.1 - scale * 0.2 * (6.0 * x).sin()
    };
    for w in xy.windows(2) {
        for k in 1..10 {
            let px = w[0].0 + (w[1].0 - w[0].0) * k as f64 / 10.0;
            let line = w[0].1 + (w[1].1 - w[0].1) * k as f64 / 10.0;
            assert!(
                (wave(px) - line).abs() < 0.1 + 0.02,
                "at {px}: {} vs {line}",
                wave(px)
            );
        }
    }
    // The picture still parses, with one path per segment.
    let (paths, _) = inspect_svg(&text, SEGMENT_WIDTH);
    assert!(paths >= 1);
}

#[test]
fn a_long_recording_draws_a_small_picture() {
    let dir = scratch("long-picture");
    // About 10^5 samples: a thousand primitives of the paper's test.
    let o = decomp(&[
        "generate",
        "--out",
        dir.to_str().unwrap(),
        "--count",
        "1",
        "--parts",
        "1000",
        "--seed",
        "3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let input = dir.join("synthetic-0000.csv");
    let (svg, png) = (dir.join("long.svg"), dir.join("long.png"));
    let o = decomp(&[
        "decompose",
        input.to_str().unwrap(),
        "--strategy",
        "paper",
        "--svg",
        svg.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.len() < 2_000_000, "{} bytes", text.len());
    // Every segment's name is drawn or counted in the note that says how many were left out.
    let texts: Vec<String> = text
        .split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split('>').nth(1)?.split('<').next()?.trim().to_string()))
        .collect();
    let names = texts
        .iter()
        .filter(|t| !(t.contains(" | ") || t.contains("against time") || t.contains("left out")))
        .count();
    let left_out = texts
        .iter()
        .find(|t| t.contains("names left out"))
        .map_or(0, |t| {
            t.split(' ').next().unwrap().parse::<usize>().unwrap()
        });
    let segments = stdout(&o)
        .lines()
        .nth(1)
        .and_then(|l| l.split_whitespace().next())
        .and_then(|n| n.parse::<usize>().ok())
        .unwrap();
    assert_eq!(names + left_out, segments, "{texts:?}");
    let (paths, _) = inspect_svg(&text, SEGMENT_WIDTH);
    assert!(paths > 20, "{paths} segment paths");
    let ((w, h), _) = inspect_png(&std::fs::read(&png).unwrap());
    assert_eq!((w, h), (640, 480));
}

#[test]
fn a_long_recording_or_the_strip_view_shows_each_coordinate_against_time() {
    let dir = scratch("strip");
    let labels = |svg: &std::path::Path| -> Vec<String> {
        let text = std::fs::read_to_string(svg).unwrap();
        text.split("<text")
            .skip(1)
            .filter_map(|t| Some(t.split('>').nth(1)?.split('<').next()?.trim().to_string()))
            .collect()
    };
    let letter = fixture("uci/a_01.csv");
    let short = dir.join("short.svg");
    let o = decomp(&["decompose", &letter, "--svg", short.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!labels(&short).iter().any(|l| l.contains("against time")));
    let strip = dir.join("strip.svg");
    let o = decomp(&[
        "decompose",
        &letter,
        "--svg",
        strip.to_str().unwrap(),
        "--view",
        "strip",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let found = labels(&strip);
    for l in ["x against time", "y against time"] {
        assert!(found.iter().any(|f| f == l), "{found:?}");
    }
    // The path and both strips each draw every segment.
    let (paths, _) = inspect_svg(&std::fs::read_to_string(&strip).unwrap(), SEGMENT_WIDTH);
    let (alone, _) = inspect_svg(&std::fs::read_to_string(&short).unwrap(), SEGMENT_WIDTH);
    assert_eq!(paths, 3 * alone);
    // A recording of 20 000 samples or more gets the strip without being asked.
    let long = dir.join("long.csv");
    let mut csv = String::from("x,y\n");
    for k in 0..20_000 {
        let t = k as f64 / 20_000.0 * 12.0;
        csv += &format!("{},{}\n", t.cos() * (1.0 + 0.3 * t), t.sin());
    }
    std::fs::write(&long, csv).unwrap();
    let svg = dir.join("long.svg");
    let o = decomp(&[
        "decompose",
        long.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(labels(&svg).iter().any(|l| l == "y against time"));
}
