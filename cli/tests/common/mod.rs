//! Helpers shared by the command-line tests: running the binary, scratch folders, fixtures and
//! reading the pictures it draws.
#![allow(dead_code)]

pub mod examples;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `decomp` with `args`.
pub fn decomp(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_decomp"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs `decomp` with `args` and `input` on its standard input.
pub fn decomp_with_stdin(args: &[&str], input: &[u8]) -> Output {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_decomp"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    // A child that exits before reading everything closes the pipe; its output says why.
    let _ = child.stdin.take().expect("piped").write_all(input);
    child.wait_with_output().expect("the binary ends")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh empty folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("decomp-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The path of a file under `tests/fixtures`.
pub fn fixture(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures")
        .join(name)
        .display()
        .to_string()
}

/// Stroke width the renderer gives a segment's reproduction (and a gallery's primitive).
pub const SEGMENT_WIDTH: f32 = 2.0;

fn count_paths(group: &resvg::usvg::Group, width: f32, out: &mut usize) {
    for node in group.children() {
        match node {
            resvg::usvg::Node::Group(g) => count_paths(g, width, out),
            resvg::usvg::Node::Path(p)
                if p.stroke()
                    .is_some_and(|s| (s.width().get() - width).abs() < 1e-3) =>
            {
                *out += 1;
            }
            _ => {}
        }
    }
}

/// Parses an SVG with usvg, rasterises it with resvg, and returns the number of stroked paths
/// of the given width and the number of non-white pixels.
pub fn inspect_svg(text: &str, width: f32) -> (usize, usize) {
    let tree =
        resvg::usvg::Tree::from_str(text, &resvg::usvg::Options::default()).expect("a valid SVG");
    let mut paths = 0;
    count_paths(tree.root(), width, &mut paths);
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    let inked = pixmap
        .pixels()
        .iter()
        .filter(|p| p.alpha() > 0 && (p.red() < 250 || p.green() < 250 || p.blue() < 250))
        .count();
    (paths, inked)
}

/// Decodes a PNG: its size and the number of non-white pixels.
pub fn inspect_png(bytes: &[u8]) -> ((u32, u32), usize) {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("a valid PNG");
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let inked = buf[..info.buffer_size()]
        .chunks(channels)
        .filter(|p| p[..3].iter().any(|&c| c < 250))
        .count();
    ((info.width, info.height), inked)
}

/// The number of frames of a GIF.
pub fn gif_frames(bytes: &[u8]) -> usize {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options
        .read_info(std::io::Cursor::new(bytes))
        .expect("a valid GIF");
    let mut n = 0;
    while decoder
        .read_next_frame()
        .expect("a readable frame")
        .is_some()
    {
        n += 1;
    }
    n
}

/// The JSON result of `decomp decompose INPUT --format json EXTRA...`.
pub fn result_json(input: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["decompose", input, "--format", "json"];
    args.extend_from_slice(extra);
    let o = decomp(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("stdout is only JSON")
}
