//! Reads a handwritten letter with the paper's two minimum-jerk sets.
//!
//! ```text
//! cargo run --release -p primitives-minjerk --example read_letter            # a built-in "a"
//! cargo run --release -p primitives-minjerk --example read_letter -- my.csv  # your own CSV
//! ```

use decomp_core::Decomposer;

/// A UCI "a" shipped with the command's demo (CC BY 4.0, see `cli/demo/NOTICE.md`).
const LETTER: &str = include_str!("../../cli/demo/uci_a_01.csv");

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = match std::env::args().nth(1) {
        Some(path) => std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?,
        None => LETTER.to_string(),
    };
    let letter = decomp_io::read_trajectory(&text)?;
    for name in ["minjerk-7", "minjerk-51"] {
        let set = primitives_minjerk::builtin(name)?;
        let result = Decomposer::new(&set)?.decompose(&letter)?;
        println!(
            "{name}: {} primitives, max error {:.3} = {:.2} brush widths",
            result.segments.len(),
            result.max_error,
            result.max_error / result.brush
        );
        for s in &result.segments {
            let f = s.frame();
            println!(
                "  {:>4}..{:<4} {:<18} chord {:>7.3}, heading {:>6.1} deg",
                s.start,
                s.end,
                s.name(),
                f.map_or(0.0, |f| f.scale),
                f.map_or(0.0, |f| f.angle().to_degrees())
            );
        }
    }
    Ok(())
}
