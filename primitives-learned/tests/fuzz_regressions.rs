//! Inputs on which the fuzzer (`fuzz/`, docs/reliability.md) once found a crash: each must now
//! load or give an error.

use std::path::Path;

use primitives_learned::Registry;

#[test]
fn every_crash_the_fuzzer_found_in_the_set_loader_is_an_error_now() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/regressions/ron_set");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let bytes = std::fs::read(entry.unwrap().path()).unwrap();
        // As the fuzz target reads it.
        let text = String::from_utf8_lossy(&bytes);
        let _ = Registry::default().from_ron_str(&text, Path::new("/nonexistent/decomp-fuzz"));
        seen += 1;
    }
    assert!(seen >= 1, "the regression inputs are in {}", dir.display());
}
