//! The `chart` tool end to end: a line per series, spreadsheet files, errors naming the line.

use std::process::Command;

fn chart(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_chart"))
        .args(args)
        .output()
        .expect("the chart binary runs")
}

#[test]
fn a_line_per_series_and_errors_that_say_what_is_wrong() {
    let dir = std::env::temp_dir().join(format!("decomp-chart-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let table = dir.join("t.csv");
    // A spreadsheet's byte-order mark and CRLF line ends, a series name with a comma (quoted).
    std::fs::write(
        &table,
        "\u{feff}series,samples,seconds\r\n\"a, one\",10,0.1\r\n\"a, one\",100,1\r\nb,10,0.2\r\nb,100,3\r\n",
    )
    .unwrap();
    let svg = dir.join("t.svg");
    let (t, s) = (table.to_str().unwrap(), svg.to_str().unwrap());
    let o = chart(&[
        t, "--x", "samples", "--y", "seconds", "--series", "series", "--log", "--svg", s,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    // A line per series and its key (the axes are thinner), both names there, four dots.
    assert_eq!(text.matches("stroke-width=\"2\"").count(), 2 + 2, "{text}");
    assert!(
        text.contains(">a, one</text>") && text.contains(">b</text>"),
        "{text}"
    );
    assert_eq!(text.matches("<circle").count(), 4);
    let err = |o: &std::process::Output| String::from_utf8_lossy(&o.stderr).into_owned();
    let o = chart(&[t, "--x", "samples", "--y", "time", "--svg", s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err(&o).contains("no `time` column; the columns are series, samples, seconds"),
        "{}",
        err(&o)
    );
    std::fs::write(&table, "x,y\n1,2\n2,two\n").unwrap();
    let o = chart(&[t, "--x", "x", "--y", "y", "--svg", s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err(&o).contains("line 3: `y` is `two`, not a number"),
        "{}",
        err(&o)
    );
    let o = chart(&[t, "--y", "y", "--svg", s]);
    assert!(err(&o).contains("--x is required"));
    let png = dir.join("t.png");
    std::fs::write(&table, "x,y\n1,2\n2,3\n").unwrap();
    let o = chart(&[t, "--x", "x", "--y", "y", "--png", png.to_str().unwrap()]);
    assert!(o.status.success(), "{}", err(&o));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    std::fs::remove_dir_all(&dir).ok();
}
