//! Which demonstration files a list of inputs names: files as given, folders walked, glob
//! patterns expanded. The one walker of the command line's `batch`, `classify`, `eval` and
//! `learn` and of the benchmarks.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use crate::{Error, Result, decomp_output_file};

/// The demonstration files named by a list of inputs, and what was left out.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InputFiles {
    /// The files to read, in order: each argument's files sorted by path, duplicates kept once.
    pub files: Vec<PathBuf>,
    /// Files left out because they are decomp's own output, with what each is (a result of an
    /// earlier `batch --out` into the same folder, a batch summary).
    pub own_output: Vec<(PathBuf, &'static str)>,
}

/// Whether a folder walk or a pattern takes the file at `path`: a `.csv`, `.json`, `.ndjson` or
/// `.jsonl` file (any case) whose name starts with neither `_` nor `.` (an index, a hidden
/// file) and is not `truth.json` (a synthetic series' truth). A file named explicitly is taken whatever its name.
///
/// ```
/// use std::path::Path;
/// use decomp_io::is_data_file;
/// assert!(is_data_file(Path::new("letters/a_01.CSV")));
/// assert!(!is_data_file(Path::new("letters/_index.csv")));
/// assert!(!is_data_file(Path::new("letters/truth.json")));
/// assert!(!is_data_file(Path::new("letters/notes.txt")));
/// ```
pub fn is_data_file(path: &Path) -> bool {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    !name.starts_with(['_', '.'])
        && name != "truth.json"
        && matches!(ext.as_deref(), Some("csv" | "json" | "ndjson" | "jsonl"))
}

/// Whether `path` lies inside the folder `skip` (canonical).
fn inside(path: &Path, skip: Option<&Path>) -> bool {
    skip.zip(path.canonicalize().ok())
        .is_some_and(|(s, c)| c.starts_with(s))
}

fn walk(dir: &Path, skip: Option<&Path>, out: &mut Vec<PathBuf>) -> Result<()> {
    if inside(dir, skip) {
        return Ok(());
    }
    let entries = std::fs::read_dir(dir).map_err(|e| Error::Io {
        path: dir.display().to_string(),
        message: e.to_string(),
    })?;
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        let hidden = p
            .file_name()
            .and_then(|n| n.to_str())
            .is_some_and(|n| n.starts_with('.'));
        if p.is_dir() {
            if !hidden {
                walk(&p, skip, out)?;
            }
        } else if is_data_file(&p) {
            out.push(p);
        }
    }
    Ok(())
}

/// The files named by `inputs`: a file as given; a folder walked recursively (sorted, hidden
/// folders and files that [`is_data_file`] refuses left out, and the folder `skip` - an output
/// folder inside an input folder - not entered); a glob pattern (`*`, `?`, `[`) expanded to
/// the data files it matches, sorted. Duplicates are kept once; decomp's own output
/// ([`decomp_output_file`]) is left out and listed. An input that names nothing, a pattern that
/// matches no data file, and a list that ends up empty are errors.
///
/// ```
/// # let dir = std::env::temp_dir().join(format!("decomp-inputs-doc-{}", std::process::id()));
/// # std::fs::create_dir_all(dir.join("b"))?;
/// # for f in ["a.csv", "b/c.json", "_index.csv", "notes.txt"] { std::fs::write(dir.join(f), "x,y\n0,0\n1,1\n")?; }
/// let found = decomp_io::find_inputs(&[dir.to_str().unwrap()], None)?;
/// let names: Vec<_> = found.files.iter().map(|p| p.strip_prefix(&dir).unwrap().to_owned()).collect();
/// assert_eq!(names, [std::path::Path::new("a.csv"), std::path::Path::new("b/c.json")]);
/// assert!(decomp_io::find_inputs(&[dir.join("nothing.csv").to_str().unwrap()], None).is_err());
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn find_inputs<S: AsRef<str>>(inputs: &[S], skip: Option<&Path>) -> Result<InputFiles> {
    let mut files = Vec::new();
    for arg in inputs {
        let arg = arg.as_ref();
        let path = Path::new(arg);
        if path.is_dir() {
            walk(path, skip, &mut files)?;
        } else if path.exists() {
            files.push(path.to_path_buf());
        } else if arg.contains(['*', '?', '[']) {
            let paths =
                glob::glob(arg).map_err(|e| Error::Inputs(format!("bad pattern `{arg}`: {e}")))?;
            let mut found: Vec<PathBuf> = paths
                .filter_map(std::result::Result::ok)
                .filter(|p| p.is_file() && is_data_file(p) && !inside(p, skip))
                .collect();
            if found.is_empty() {
                return Err(Error::Inputs(format!(
                    "`{arg}` matches no .csv or .json file"
                )));
            }
            found.sort();
            files.append(&mut found);
        } else {
            return Err(Error::Inputs(format!("{arg}: no such file or folder")));
        }
    }
    let mut seen = HashSet::new();
    files.retain(|p| seen.insert(p.clone()));
    let mut own_output = Vec::new();
    files.retain(|p| match decomp_output_file(p) {
        Some(kind) => {
            own_output.push((p.clone(), kind));
            false
        }
        None => true,
    });
    if files.is_empty() {
        let note = match own_output.len() {
            0 => String::new(),
            n => format!(" ({n} files skipped as decomp's own output)"),
        };
        return Err(Error::Inputs(format!(
            "no input files found (.csv or .json){note}"
        )));
    }
    Ok(InputFiles { files, own_output })
}
