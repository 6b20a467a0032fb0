//! `decomp report`: the page's content and hooks, read as text on every machine, and the page
//! driven in a real browser (headless Chromium through WebDriver) where one is installed.

mod common;
#[path = "common/webdriver.rs"]
mod webdriver;

use std::path::Path;

use common::{decomp, fixture, scratch, stderr, stdout};
use webdriver::Browser;

/// The `batch` results of the fixture's 40 letters with `set`, in `dir/name`.
fn batch(dir: &Path, name: &str, set: &str) -> std::path::PathBuf {
    let out = dir.join(name);
    let o = decomp(&[
        "batch",
        &fixture("uci"),
        "--out",
        out.to_str().unwrap(),
        "--set",
        set,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    out
}

/// The segments' primitive names of a result file, in order.
fn primitives(result: &Path) -> Vec<String> {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(result).unwrap()).unwrap();
    v["segments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["primitive"].as_str().unwrap().to_string())
        .collect()
}

/// The values of attribute `name` in `text`, in order.
fn attributes<'a>(text: &'a str, name: &str) -> Vec<&'a str> {
    let key = format!(" {name}=\"");
    text.split(&key)
        .skip(1)
        .map(|s| &s[..s.find('"').unwrap()])
        .collect()
}

#[test]
fn a_report_holds_a_row_per_input_and_a_detail_per_input_with_its_segments() {
    let dir = scratch("report-page");
    let r7 = batch(&dir, "r7", "minjerk-7");
    let page = dir.join("letters.html");
    let o = decomp(&[
        "report",
        r7.to_str().unwrap(),
        "--out",
        page.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("report of 40 inputs (40 readings)"),
        "{}",
        stdout(&o)
    );
    let text = std::fs::read_to_string(&page).unwrap();
    // Self-contained: no address to fetch anything from, and a policy that forbids it.
    assert!(text.contains("default-src 'none'"));
    for fetch in ["src=\"http", "href=\"http", "url(http", "@import"] {
        assert!(!text.contains(fetch), "{fetch}");
    }
    let rows = attributes(&text, "data-input");
    assert_eq!(rows.len(), 40);
    assert!(rows.contains(&"a_01") && rows.contains(&"z_02"), "{rows:?}");
    // The gallery's thumbnails carry no segment hooks: they all lie in the detail templates,
    // one shape per segment, in order, named by the result's primitives.
    let (_, details) = text.split_once("<template").unwrap();
    let gallery = &text[text.find("<section id=\"gallery\"").unwrap()..];
    let gallery = &gallery[..gallery.find("</section>").unwrap()];
    assert_eq!(attributes(gallery, "data-input").len(), 40);
    assert!(
        !gallery.contains(" data-segment=\""),
        "thumbnails carry no hooks"
    );
    let a = details
        .split("<template")
        .find(|t| t.contains("<h2>a_01</h2>"))
        .unwrap();
    let expected = primitives(&r7.join("a_01.json"));
    let numbers: Vec<String> = attributes(a, "data-segment")
        .iter()
        .map(|s| s.to_string())
        .collect();
    let names: Vec<&str> = attributes(a, "data-primitive");
    assert_eq!(
        numbers,
        (0..expected.len())
            .map(|k| k.to_string())
            .collect::<Vec<_>>()
    );
    assert_eq!(names, expected);
    // Side by side: the same inputs under another set are a second reading of each row.
    let r51 = batch(&dir, "r51", "minjerk-51");
    let eval = dir.join("eval.json");
    let o = decomp(&[
        "eval",
        &fixture("uci"),
        "--sets",
        "minjerk-7,minjerk-51",
        "--json",
        eval.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let both = dir.join("both.html");
    let o = decomp(&[
        "report",
        r7.to_str().unwrap(),
        r51.to_str().unwrap(),
        eval.to_str().unwrap(),
        "--out",
        both.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("report of 40 inputs (80 readings)"),
        "{}",
        stdout(&o)
    );
    let text = std::fs::read_to_string(&both).unwrap();
    let a = text
        .split("<template")
        .find(|t| t.contains("<h2>a_01</h2>"))
        .unwrap();
    assert_eq!(a.matches("<figure class=\"reading\">").count(), 2);
    assert!(a.contains("minjerk-7 | refined") && a.contains("minjerk-51 | refined"));
    assert!(text.contains("evaluation: ") && text.contains("mean_segments"));
    // An evaluation's own page: its table, a bar chart per main figure and the chart of
    // segments against set size.
    let page = dir.join("eval.html");
    let o = decomp(&[
        "eval",
        &fixture("uci"),
        "--sets",
        "minjerk-7,minjerk-51",
        "--report",
        page.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&page).unwrap();
    assert!(
        text.contains("<figcaption>mean_segments</figcaption>"),
        "a bar chart"
    );
    assert_eq!(text.matches("<tr><td>").count(), 2, "a row per set");
    assert!(text.matches("<svg").count() >= 3, "the charts");
    // A recognition evaluation's accuracy is drawn with its interval.
    let classify = dir.join("classify.json");
    let o = decomp(&[
        "eval",
        &fixture("uci"),
        "--classify",
        "--json",
        classify.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = dir.join("classify.html");
    let o = decomp(&[
        "report",
        classify.to_str().unwrap(),
        "--out",
        page.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&page).unwrap();
    assert!(text.contains("<figcaption>accuracy</figcaption>"));
    let chart = text
        .split("<figcaption>accuracy</figcaption>")
        .nth(1)
        .unwrap();
    let chart = &chart[..chart.find("</figure>").unwrap()];
    assert_eq!(
        chart.matches("<rect").count(),
        chart.matches("<path d=\"M").count(),
        "a whisker a bar"
    );
    // A failed input of a batch is a row that says why; a file that is no result is refused.
    let bad = dir.join("bad");
    std::fs::create_dir_all(&bad).unwrap();
    std::fs::write(bad.join("broken.csv"), "x,y\n0,0\n1,oops\n").unwrap();
    std::fs::copy(fixture("uci/a_01.csv"), bad.join("a_01.csv")).unwrap();
    let rb = dir.join("rb");
    let o = decomp(&[
        "batch",
        bad.to_str().unwrap(),
        "--out",
        rb.to_str().unwrap(),
        "--report",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let text = std::fs::read_to_string(rb.join("report.html")).unwrap();
    assert_eq!(attributes(&text, "data-input"), ["a_01", "broken"]);
    assert!(
        text.contains("failed: ") && text.contains("line 3"),
        "the failure says why"
    );
    let o = decomp(&[
        "report",
        fixture("uci/a_01.csv").as_str(),
        "--out",
        dir.join("x.html").to_str().unwrap(),
    ]);
    assert!(
        o.status.success(),
        "a CSV given by name is listed as a failure: {}",
        stderr(&o)
    );
    let o = decomp(&[
        "report",
        dir.join("nothing").to_str().unwrap(),
        "--out",
        dir.join("y.html").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!dir.join("y.html").exists(), "nothing half-written");
}

#[test]
fn the_200_uci_letters_make_a_report_under_5_mb() {
    let dir = scratch("report-size");
    let out = dir.join("r");
    let data = format!("{}/../data/uci_chartraj", env!("CARGO_MANIFEST_DIR"));
    let o = decomp(&["batch", &data, "--out", out.to_str().unwrap(), "--report"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert_eq!(attributes(&page, "data-input").len(), 200);
    assert!(page.len() < 5_000_000, "{} bytes", page.len());
}

#[test]
fn the_report_works_in_a_real_browser() {
    let Some((chromium, _)) = webdriver::available() else {
        eprintln!(
            "SKIPPED the browser test: no chromium and chromedriver (Debian: apt-get install chromium chromium-driver)"
        );
        return;
    };
    let dir = scratch("report-browser");
    let r7 = batch(&dir, "r7", "minjerk-7");
    let page = dir.join("letters.html");
    let o = decomp(&[
        "report",
        r7.to_str().unwrap(),
        "--out",
        page.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let browser = match Browser::start((1280, 800)) {
        Ok(b) => b,
        Err(e) => panic!(
            "{} is installed but does not start: {e}",
            chromium.display()
        ),
    };
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    browser.open(&url).unwrap();
    // Loaded with no console error and no request for anything.
    let errors: Vec<_> = browser
        .console()
        .unwrap()
        .into_iter()
        .filter(|(level, _)| level == "SEVERE")
        .collect();
    assert!(errors.is_empty(), "{errors:?}");
    let requests = browser
        .run("return performance.getEntriesByType('resource').map(e => e.name);")
        .unwrap();
    assert_eq!(requests, serde_json::json!([]), "requests: {requests}");
    let rows = browser
        .run("return document.querySelectorAll('#inputs tbody tr[data-input]').length;")
        .unwrap();
    assert_eq!(rows, 40);
    let shots = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-screenshots");
    std::fs::create_dir_all(&shots).unwrap();
    let gallery = browser.screenshot().unwrap();
    assert!(gallery.starts_with(b"\x89PNG"), "a PNG");
    std::fs::write(shots.join("gallery.png"), &gallery).unwrap();
    // Sorting by segments orders the rows.
    browser.click("th[data-key=segments] button").unwrap();
    let counts = browser
        .run("return Array.from(document.querySelectorAll('#inputs tbody tr')).filter(r => !r.hidden).map(r => Number(r.dataset.segments));")
        .unwrap();
    let counts: Vec<f64> = serde_json::from_value(counts).unwrap();
    assert_eq!(counts.len(), 40);
    assert!(counts.windows(2).all(|w| w[0] <= w[1]), "{counts:?}");
    browser.click("th[data-key=segments] button").unwrap();
    let counts = browser
        .run("return Array.from(document.querySelectorAll('#inputs tbody tr')).filter(r => !r.hidden).map(r => Number(r.dataset.segments));")
        .unwrap();
    let counts: Vec<f64> = serde_json::from_value(counts).unwrap();
    assert!(
        counts.windows(2).all(|w| w[0] >= w[1]),
        "descending the second time: {counts:?}"
    );
    // Opening an input shows one shape per segment, with the result's primitive names.
    browser.click("tr[data-input=a_01]").unwrap();
    let shapes = browser
        .run("return Array.from(document.querySelectorAll('#detail-view [data-segment]')).map(e => [e.getAttribute('data-segment'), e.getAttribute('data-primitive')]);")
        .unwrap();
    let shapes: Vec<(String, String)> = serde_json::from_value(shapes).unwrap();
    let expected = primitives(&r7.join("a_01.json"));
    assert_eq!(
        shapes.iter().map(|s| s.1.clone()).collect::<Vec<_>>(),
        expected
    );
    assert_eq!(
        shapes.iter().map(|s| s.0.clone()).collect::<Vec<_>>(),
        (0..expected.len())
            .map(|k| k.to_string())
            .collect::<Vec<_>>()
    );
    // Focusing a segment tells what it is.
    browser
        .run("document.querySelector('#detail-view [data-segment=\"1\"]').focus(); return 0;")
        .unwrap();
    let info = browser
        .run("return document.querySelector('#detail-view .info').textContent;")
        .unwrap();
    let info = info.as_str().unwrap_or_default().to_string();
    assert!(
        info.starts_with("segment 1: ") && info.contains(&expected[1]) && info.contains("scale"),
        "{info}"
    );
    std::fs::write(shots.join("detail.png"), browser.screenshot().unwrap()).unwrap();
    // The keyboard: Escape closes, the arrows move between rows, Enter opens.
    browser
        .keys("#detail-view [data-segment=\"1\"]", "\u{E00C}")
        .unwrap();
    let hidden = browser
        .run("return document.getElementById('detail').hidden;")
        .unwrap();
    assert_eq!(hidden, true);
    browser.keys("tr[data-input=a_01]", "\u{E015}").unwrap();
    let focused = browser
        .run("return document.activeElement.dataset.input;")
        .unwrap();
    assert_ne!(focused, "a_01");
    let focused = focused.as_str().unwrap().to_string();
    browser
        .keys(&format!("tr[data-input={focused}]"), "\u{E007}")
        .unwrap();
    let title = browser
        .run("return document.querySelector('#detail-view h2').textContent;")
        .unwrap();
    assert_eq!(title, focused.as_str());
    // The address names the open input, and opens it when the page is loaded from it.
    browser.open(&format!("{url}#input=b_02")).unwrap();
    browser.run("location.reload(); return 0;").unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    let title = browser
        .run("return document.querySelector('#detail-view h2') && document.querySelector('#detail-view h2').textContent;")
        .unwrap();
    assert_eq!(title, "b_02");
    // A phone-width window: nothing wider than the window but the table's own scroller.
    browser.resize((390, 844)).unwrap();
    browser.open(&url).unwrap();
    let overflow = browser
        .run("return document.documentElement.scrollWidth - window.innerWidth;")
        .unwrap();
    assert!(overflow.as_f64().unwrap() <= 1.0, "{overflow}");
    std::fs::write(shots.join("phone.png"), browser.screenshot().unwrap()).unwrap();
    let errors: Vec<_> = browser
        .console()
        .unwrap()
        .into_iter()
        .filter(|(level, _)| level == "SEVERE")
        .collect();
    assert!(errors.is_empty(), "{errors:?}");
    eprintln!("screenshots of the report: {}", shots.display());
}

#[test]
fn a_3d_reading_hooks_each_segment_once_across_its_three_views() {
    let dir = scratch("report-3d");
    let data = dir.join("syn3");
    let o = decomp(&[
        "generate",
        "--out",
        data.to_str().unwrap(),
        "--count",
        "2",
        "--parts",
        "3",
        "--dim",
        "3",
        "--seed",
        "4",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = dir.join("r");
    let o = decomp(&[
        "batch",
        data.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--report",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(out.join("report.html")).unwrap();
    let detail = text
        .split("<template")
        .find(|t| t.contains("<h2>synthetic-0000</h2>"))
        .unwrap();
    let expected = primitives(&out.join("synthetic-0000.json"));
    let numbers: Vec<String> = attributes(detail, "data-segment")
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(
        numbers,
        (0..expected.len())
            .map(|k| k.to_string())
            .collect::<Vec<_>>()
    );
    assert_eq!(attributes(detail, "data-primitive"), expected);
    // The two other views draw each segment too, hooked to it by data-also.
    assert_eq!(attributes(detail, "data-also").len(), 2 * expected.len());
}
