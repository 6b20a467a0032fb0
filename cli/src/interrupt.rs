//! Ctrl-C (SIGINT) and SIGTERM during long commands: the first signal asks the command to stop
//! after the work in progress, so that every file it writes is whole; a second one ends the
//! process at once (files are still written atomically, so none is half-written).

use std::sync::atomic::{AtomicBool, Ordering};

/// Exit code after an interruption (128 + SIGINT, as shells report it).
pub const EXIT_INTERRUPTED: u8 = 130;

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Installs the handler (once per process; later calls do nothing).
pub fn install() {
    // An error means a handler is installed already (ours, from an earlier call).
    let _ = ctrlc::set_handler(|| {
        if INTERRUPTED.swap(true, Ordering::SeqCst) {
            eprintln!("decomp: interrupted again: stopping now");
            std::process::exit(i32::from(EXIT_INTERRUPTED));
        }
        eprintln!(
            "decomp: interrupted: finishing the inputs in progress (interrupt again to stop at once)"
        );
    });
}

/// Whether an interruption was asked for.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}
