//! Reading inputs and writing results atomically.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{CliError, CliResult, display};

/// Reads the whole of `path` (`-` for standard input) as text.
pub fn read_text(path: &Path) -> CliResult<String> {
    decomp_io::read_text(path).map_err(|e| match e {
        decomp_io::Error::Io { message, .. } => CliError::in_file(path, message),
        other => CliError::in_file(path, other),
    })
}

/// Sizes rayon's global pool to `--jobs N` (one thread per core without it); 0 is refused.
pub fn threads(jobs: Option<usize>) -> CliResult {
    match jobs {
        Some(0) => Err(CliError::input("--jobs must be at least 1")),
        Some(j) => rayon::ThreadPoolBuilder::new()
            .num_threads(j)
            .build_global()
            .map_err(|e| CliError::runtime(e.to_string())),
        None => Ok(()),
    }
}

/// Checks, before any work, that `path` can be written: its folder exists (`-`, standard
/// output, always can). Catches a mistyped folder before a long run rather than after it.
pub fn check_writable(path: &Path) -> CliResult {
    if path == Path::new("-") {
        return Ok(());
    }
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !folder.is_dir() {
        return Err(CliError::input(format!(
            "{}: cannot write there: the folder {} does not exist",
            display(path),
            display(folder)
        )));
    }
    if path.is_dir() {
        return Err(CliError::input(format!(
            "{}: is a folder, not a file",
            display(path)
        )));
    }
    Ok(())
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so that
/// an interrupted run leaves either the old file or the new one, never half of it. `-` writes
/// to standard output.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> CliResult {
    if path == Path::new("-") {
        stdout_bytes(bytes);
        return Ok(());
    }
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Like [`write_atomic`], with the contents written by `write` into a buffered writer (so that
/// large output is never held in memory whole); `-` writes to standard output as it goes. A
/// failure of `write` or of the disk removes the temporary file.
pub fn write_atomic_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> CliResult {
    let failed =
        |e: std::io::Error| CliError::runtime(format!("{}: cannot write: {e}", display(path)));
    if path == Path::new("-") {
        let mut out = std::io::BufWriter::new(std::io::stdout().lock());
        let result = write(&mut out).and_then(|_| out.flush());
        return match result {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
            other => other.map_err(failed),
        };
    }
    let name = path
        .file_name()
        .ok_or_else(|| CliError::input(format!("{}: not a file name", display(path))))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}", std::process::id()));
    let tmp: PathBuf = path.with_file_name(tmp_name);
    let result = std::fs::File::create(&tmp)
        .and_then(|file| {
            let mut w = std::io::BufWriter::new(file);
            write(&mut w)?;
            w.flush()
        })
        .and_then(|_| std::fs::rename(&tmp, path));
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(failed(e));
    }
    Ok(())
}

/// Writes `text` to standard output. A closed pipe (`decomp ... | head`) ends the process
/// quietly with success, as other command-line tools do; any other failure exits with 1.
pub fn stdout(text: &str) {
    stdout_bytes(text.as_bytes());
}

/// Writes `bytes` to standard output, like [`stdout`].
pub fn stdout_bytes(bytes: &[u8]) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(bytes).and_then(|_| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("decomp: <stdout>: {e}");
        std::process::exit(i32::from(crate::error::EXIT_RUNTIME));
    }
}

/// `print!` through [`stdout`].
macro_rules! out {
    ($($t:tt)*) => { $crate::io::stdout(&format!($($t)*)) };
}

/// `println!` through [`stdout`].
macro_rules! outln {
    ($($t:tt)*) => { $crate::io::stdout(&format!("{}\n", format_args!($($t)*))) };
}

pub(crate) use {out, outln};
