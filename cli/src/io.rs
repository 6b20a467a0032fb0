//! Reading inputs and writing results atomically.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use decomp_core::Trajectory;

use crate::error::{CliError, CliResult, display};

/// Reads the whole of `path` (`-` for standard input) as text.
pub fn read_text(path: &Path) -> CliResult<String> {
    let mut text = String::new();
    let res = if path == Path::new("-") {
        std::io::stdin().read_to_string(&mut text).map(|_| ())
    } else {
        std::fs::File::open(path).and_then(|mut f| f.read_to_string(&mut text).map(|_| ()))
    };
    res.map_err(|e| CliError::in_file(path, e))?;
    Ok(text)
}

/// Reads a trajectory from a CSV file (`-` for standard input).
pub fn read_trajectory(path: &Path) -> CliResult<Trajectory> {
    let text = read_text(path)?;
    Trajectory::from_csv_str(&text).map_err(|e| {
        CliError::in_file(path, e)
            .hint("expected CSV with a header x,y (or x,y,z; optional t) or 2-3 numbers per line")
    })
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so that
/// an interrupted run leaves either the old file or the new one, never half of it. `-` writes
/// to standard output.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> CliResult {
    if path == Path::new("-") {
        let mut out = std::io::stdout().lock();
        return out
            .write_all(bytes)
            .and_then(|_| out.flush())
            .map_err(|e| CliError::runtime(format!("<stdout>: {e}")));
    }
    let name = path
        .file_name()
        .ok_or_else(|| CliError::input(format!("{}: not a file name", display(path))))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}", std::process::id()));
    let tmp: PathBuf = path.with_file_name(tmp_name);
    let result = std::fs::write(&tmp, bytes).and_then(|_| std::fs::rename(&tmp, path));
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(CliError::runtime(format!(
            "{}: cannot write: {e}",
            display(path)
        )));
    }
    Ok(())
}
