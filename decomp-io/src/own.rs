//! Recognising decomp's own output among inputs: a folder that once received `decomp batch
//! --out` results holds result JSON files and a summary CSV, which are not demonstrations.

/// How a `decomp batch` summary table begins (its header's first columns).
pub const SUMMARY_HEADER: &str = "file,status,strokes,samples,segments";

/// What kind of decomp output `text` (a file's contents, or its first few kilobytes) is, if it
/// is one: `"a decomp result"` (the JSON that `decompose --json` and `batch` write: every record
/// has a `strategy` and a `stop_rule`, which no demonstration has) or `"a decomp batch
/// summary"`.
///
/// ```
/// use decomp_io::decomp_output;
/// assert_eq!(decomp_output("file,status,strokes,samples,segments,max_error\n"), Some("a decomp batch summary"));
/// assert_eq!(decomp_output("{\n  \"set\": \"minjerk-7\",\n  \"strategy\": \"refined\",\n  \"stop_rule\": \"within:1.25\""), Some("a decomp result"));
/// assert_eq!(decomp_output("x,y\n0,0\n1,1\n"), None);
/// assert_eq!(decomp_output("{\"points\": [[0, 0], [1, 1]]}"), None);
/// ```
pub fn decomp_output(text: &str) -> Option<&'static str> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text).trim_start();
    if text.starts_with(SUMMARY_HEADER) {
        return Some("a decomp batch summary");
    }
    let json = text.starts_with('{') || text.starts_with('[');
    (json && text.contains("\"strategy\"") && text.contains("\"stop_rule\""))
        .then_some("a decomp result")
}

/// [`decomp_output`] of the file at `path`, from its first 4 kB (`None` when it cannot be read:
/// reading it properly will say why).
pub fn decomp_output_file(path: &std::path::Path) -> Option<&'static str> {
    use std::io::Read;
    let mut head = Vec::with_capacity(4096);
    std::fs::File::open(path)
        .ok()?
        .take(4096)
        .read_to_end(&mut head)
        .ok()?;
    decomp_output(&String::from_utf8_lossy(&head))
}
