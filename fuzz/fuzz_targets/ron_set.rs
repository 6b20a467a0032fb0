//! The RON set loader on arbitrary text, every source kind (minimum-jerk, DMP, sampled,
//! learned, plugin, composed): a set or an error. Plugins are not allowed, and files the text
//! names are looked for in a folder that does not exist, so nothing outside the text is read.
#![no_main]

use std::path::Path;

use decomp_core::{PrimitiveSource, Vec3};
use libfuzzer_sys::fuzz_target;
use primitives_learned::Registry;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let registry = Registry::default();
    if let Ok(set) = registry.from_ron_str(&text, Path::new("/nonexistent/decomp-fuzz")) {
        // A set that loads evaluates to finite points that start at the chord's origin.
        let s = [0.0, 0.5, 1.0];
        let mut out = [Vec3::zeros(); 3];
        for i in 0..set.len().min(8) {
            set.eval_into(i, &s, &mut out);
            assert!(out.iter().all(|p| p.iter().all(|v| v.is_finite())), "{i}");
        }
    }
});
