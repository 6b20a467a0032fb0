//! The JSON readers on arbitrary text: demonstrations (points or strokes) and result files.
#![no_main]

use decomp_io::{Demonstration, Format, ReadOptions, ResultFile};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let options = ReadOptions {
        format: Some(Format::Json),
        ..ReadOptions::default()
    };
    if let Ok(demo) = Demonstration::from_text(&text, "fuzz.json", &options) {
        assert!(demo.strokes.iter().all(|t| t.len() >= 2));
    }
    if let Ok(file) = ResultFile::from_json(&text) {
        // A result that reads back can be drawn: its checks held.
        for r in file.strokes() {
            assert_eq!(r.demonstration.len(), r.reproduction.len());
        }
    }
});
