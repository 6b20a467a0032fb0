//! The CSV reader on arbitrary bytes, under every option it has: it returns a demonstration or
//! an error, never panics; a demonstration it returns is valid.
#![no_main]

use decomp_io::{Demonstration, Format, ReadOptions};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&flags, rest)) = data.split_first() else {
        return;
    };
    // Text as a user's file arrives: decoded as UTF-8 lossily, like the command line does for
    // files that are mostly text.
    let text = String::from_utf8_lossy(rest);
    let options = ReadOptions {
        format: Some(Format::Csv),
        delimiter: match flags & 3 {
            1 => Some(';'),
            2 => Some('\t'),
            3 => Some(','),
            _ => None,
        },
        decimal_comma: match (flags >> 2) & 3 {
            1 => Some(true),
            2 => Some(false),
            _ => None,
        },
        pen: None,
        pen_threshold: 0.5,
        ..ReadOptions::default()
    };
    if let Ok(demo) = Demonstration::from_text(&text, "fuzz.csv", &options) {
        for t in &demo.strokes {
            assert!(t.len() >= 2);
            assert!(t.points().iter().all(|p| p.iter().all(|v| v.is_finite())));
        }
    }
});
