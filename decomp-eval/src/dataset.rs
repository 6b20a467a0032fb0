//! Datasets to evaluate on: folders of demonstration files (with truth or labels when present)
//! and synthetic series drawn on the fly.

use std::path::Path;

use serde::{Deserialize, Serialize};

use decomp_core::{PrimitiveSource, Trajectory};

use crate::{Error, Result, SyntheticSpec, synthetic_case};

/// One trajectory of a dataset, with what is known about it.
#[derive(Debug, Clone)]
pub struct Item {
    /// File name (or `synthetic-NNNN`).
    pub name: String,
    /// The demonstration.
    pub trajectory: Trajectory,
    /// The generating decomposition points, when known.
    pub truth: Option<Vec<usize>>,
    /// The trajectory before noise was added, when known.
    pub clean: Option<Trajectory>,
    /// A class label (e.g. the character), when known.
    pub label: Option<String>,
}

/// A named list of items.
#[derive(Debug, Clone)]
pub struct Dataset {
    /// Shown in reports.
    pub name: String,
    /// The items, in a fixed order.
    pub items: Vec<Item>,
    /// Files of the folder that could not be read, and why (a report counts them as failed).
    pub unreadable: Vec<NotRead>,
    /// Files of the folder left out because they are decomp's own output (a batch summary).
    pub skipped: Vec<NotRead>,
    /// What reading a file decided that a user should hear of (`file` its name, `reason` the
    /// note: the unit of its times, the columns a rule chose).
    pub notes: Vec<NotRead>,
}

/// A file of a dataset folder that was not read, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct NotRead {
    /// The file's name.
    pub file: String,
    /// Why it was not read.
    pub reason: String,
}

/// The truth file that `decomp generate` writes next to the CSV files.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthFile {
    /// How the data was drawn.
    pub spec: SyntheticSpec,
    /// The series seed.
    pub seed: u64,
    /// The set the primitives were taken from.
    pub set: String,
    /// One entry per trajectory file.
    pub trajectories: Vec<TruthEntry>,
}

/// The truth about one generated trajectory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthEntry {
    /// The CSV file, relative to the truth file.
    pub file: String,
    /// Decomposition points, 0 and n - 1 included.
    pub breakpoints: Vec<usize>,
    /// Primitive names, one per segment.
    pub primitives: Vec<String>,
    /// The clean curve, when noise was added.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clean: Option<Vec<Vec<f64>>>,
}

/// Name of the truth file in a generated folder.
pub const TRUTH_FILE: &str = "truth.json";
/// Name of the label index in a labelled folder (columns `file` and `char` or `label`).
pub const INDEX_FILE: &str = "_index.csv";

fn io_err(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::Input {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

impl Dataset {
    /// Splits the items at random into a training part of `round(train_fraction x n)` items and
    /// a test part of the rest, both in their original order. The same seed gives the same split
    /// of the same dataset on every machine, so that a set learned on one part (`decomp learn`)
    /// is judged on the other (`decomp eval`).
    ///
    /// ```
    /// use decomp_eval::Dataset;
    /// let none = Dataset { name: "none".into(), items: vec![], unreadable: vec![], skipped: vec![], notes: vec![] };
    /// let (train, test) = none.split(0.5, 1);
    /// assert!(train.items.is_empty() && test.items.is_empty());
    /// ```
    pub fn split(&self, train_fraction: f64, seed: u64) -> (Dataset, Dataset) {
        use rand::SeedableRng;
        use rand::seq::SliceRandom;
        let n = self.items.len();
        let mut order: Vec<usize> = (0..n).collect();
        order.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(seed));
        let k = ((train_fraction.clamp(0.0, 1.0) * n as f64).round() as usize).min(n);
        let mut train: Vec<usize> = order[..k].to_vec();
        let mut test: Vec<usize> = order[k..].to_vec();
        train.sort_unstable();
        test.sort_unstable();
        let part = |idx: &[usize], what: &str| Dataset {
            name: format!(
                "{} ({what} {:.0} %, seed {seed})",
                self.name,
                100.0 * idx.len() as f64 / n.max(1) as f64
            ),
            items: idx.iter().map(|&i| self.items[i].clone()).collect(),
            unreadable: self.unreadable.clone(),
            skipped: self.skipped.clone(),
            notes: self.notes.clone(),
        };
        (part(&train, "train"), part(&test, "test"))
    }

    /// `count` synthetic trajectories of series `seed` drawn from `set`.
    pub fn synthetic<S: PrimitiveSource + ?Sized>(
        set: &S,
        spec: &SyntheticSpec,
        count: usize,
        seed: u64,
    ) -> Result<Self> {
        let mut items = Vec::with_capacity(count);
        for i in 0..count {
            let c = synthetic_case(set, spec, seed, i as u64)?;
            items.push(Item {
                name: format!("synthetic-{i:04}"),
                trajectory: c.trajectory,
                truth: Some(c.breakpoints),
                clean: (spec.noise > 0.0).then_some(c.clean),
                label: None,
            });
        }
        Ok(Dataset {
            name: format!(
                "synthetic:{count}:{seed}{}",
                if spec.noise > 0.0 {
                    format!(":{}", spec.noise)
                } else {
                    String::new()
                }
            ),
            items,
            unreadable: Vec::new(),
            skipped: Vec::new(),
            notes: Vec::new(),
        })
    }

    /// Every demonstration file under `dir`, found as `decomp batch` finds them
    /// ([`decomp_io::find_inputs`]: `.csv` and `.json` files, sub-folders walked, names starting
    /// with `_` or `.` left out), each named by its path relative to `dir`; with `truth.json`
    /// and `_index.csv` of `dir` when present. Without either, files all named `LABEL_...`
    /// (`A_demo01.csv`) are labelled by that prefix. A file that cannot be read as a one-stroke
    /// trajectory is listed in `unreadable` with the reason, decomp's own output (a batch
    /// result or summary) in `skipped`; a folder without one readable file is an error.
    pub fn load(dir: &Path) -> Result<Self> {
        Dataset::load_with(dir, &decomp_io::ReadOptions::default())
    }

    /// [`Dataset::load`], each file read with `options` (columns, delimiter, pen, time unit),
    /// as `decomp batch` reads its inputs.
    pub fn load_with(dir: &Path, options: &decomp_io::ReadOptions) -> Result<Self> {
        if !dir.is_dir() {
            return Err(io_err(dir, "not a folder"));
        }
        let found =
            decomp_io::find_inputs(&[dir.to_string_lossy()], None).map_err(|e| match e {
                decomp_io::Error::Inputs(message) => io_err(dir, message),
                other => io_err(dir, other),
            })?;
        let name_of = |path: &Path| {
            let relative = path.strip_prefix(dir).unwrap_or(path);
            let parts: Vec<String> = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            parts.join("/")
        };
        let skipped: Vec<NotRead> = found
            .own_output
            .iter()
            .map(|(path, kind)| NotRead {
                file: name_of(path),
                reason: kind.to_string(),
            })
            .collect();
        let truth: Option<TruthFile> = {
            let p = dir.join(TRUTH_FILE);
            if p.exists() {
                let text = std::fs::read_to_string(&p).map_err(|e| io_err(&p, e))?;
                Some(serde_json::from_str(&text).map_err(|e| {
                    io_err(&p, format!("line {}, column {}: {e}", e.line(), e.column()))
                })?)
            } else {
                None
            }
        };
        let labels = read_labels(&dir.join(INDEX_FILE))?;
        let mut items = Vec::with_capacity(found.files.len());
        let mut unreadable = Vec::new();
        let mut notes = Vec::new();
        for path in &found.files {
            let name = name_of(path);
            let trajectory = match read_one_stroke(path, options) {
                Ok((t, said)) => {
                    notes.extend(said.into_iter().map(|reason| NotRead {
                        file: name.clone(),
                        reason,
                    }));
                    t
                }
                Err(reason) => {
                    unreadable.push(NotRead { file: name, reason });
                    continue;
                }
            };
            let entry = truth
                .as_ref()
                .and_then(|t| t.trajectories.iter().find(|e| e.file == name));
            let clean = match entry.and_then(|e| e.clean.as_ref()) {
                Some(c) => Some(
                    Trajectory::from_rows(c)
                        .map_err(|e| io_err(path, format!("clean curve in {TRUTH_FILE}: {e}")))?,
                ),
                None => None,
            };
            items.push(Item {
                label: labels
                    .iter()
                    .find(|(f, _)| *f == name)
                    .map(|(_, l)| l.clone()),
                truth: entry.map(|e| e.breakpoints.clone()),
                clean,
                name,
                trajectory,
            });
        }
        // find_inputs found a file, so when none was read, one at least is unreadable.
        if let (true, Some(u)) = (items.is_empty(), unreadable.first()) {
            return Err(io_err(
                dir,
                format!(
                    "no readable demonstration ({} unreadable; {}: {})",
                    unreadable.len(),
                    u.file,
                    u.reason
                ),
            ));
        }
        // Without an index, files named LABEL_REST.csv (pbdlib's `A_demo01.csv`) carry their
        // label in the name, when every file is named so.
        if labels.is_empty() && truth.is_none() {
            let prefixes: Option<Vec<String>> = items
                .iter()
                .map(|i| {
                    i.name
                        .rsplit('/')
                        .next()
                        .unwrap_or(&i.name)
                        .split_once('_')
                        .filter(|(l, _)| !l.is_empty())
                        .map(|(l, _)| l.to_string())
                })
                .collect();
            if let Some(prefixes) = prefixes {
                for (item, label) in items.iter_mut().zip(prefixes) {
                    item.label = Some(label);
                }
            }
        }
        Ok(Dataset {
            name: dir.display().to_string(),
            items,
            unreadable,
            skipped,
            notes,
        })
    }
}

/// The trajectory of a dataset file and the notes of reading it, or why it is not one: a
/// demonstration of exactly one stroke, read with `options` as
/// [`decomp_io::read_demonstration`] reads it.
fn read_one_stroke(
    path: &Path,
    options: &decomp_io::ReadOptions,
) -> std::result::Result<(Trajectory, Vec<String>), String> {
    let reason = |e: decomp_io::Error| match e {
        decomp_io::Error::Io { message, .. } => message,
        other => other.to_string(),
    };
    let text = decomp_io::read_text(path).map_err(reason)?;
    let label = path.to_string_lossy();
    let demo = decomp_io::Demonstration::from_text(&text, &label, options).map_err(reason)?;
    match (demo.strokes.len(), demo.dots.len()) {
        (1, 0) => Ok((
            demo.strokes.into_iter().next().expect("one stroke"),
            demo.notes,
        )),
        (n, d) => Err(format!(
            "{n} strokes and {d} dots: a dataset item is one stroke"
        )),
    }
}

/// (file, label) pairs from an index CSV with a header naming `file` and `char` or `label`.
fn read_labels(path: &Path) -> Result<Vec<(String, String)>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = std::fs::read_to_string(path).map_err(|e| io_err(path, e))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines
        .next()
        .unwrap_or("")
        .split(',')
        .map(str::trim)
        .collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(f), Some(l)) = (col("file"), col("char").or(col("label"))) else {
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    for (i, line) in lines.enumerate() {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if line.trim().is_empty() {
            continue;
        }
        match (fields.get(f), fields.get(l)) {
            (Some(file), Some(label)) => out.push((file.to_string(), label.to_string())),
            _ => {
                return Err(io_err(
                    path,
                    format!("line {}: expected at least {} fields", i + 2, f.max(l) + 1),
                ));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_named_label_rest_are_labelled_and_splits_are_stable() {
        let dir = std::env::temp_dir().join(format!("decomp-eval-labels-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        for name in ["A_demo01.csv", "A_demo02.csv", "B_demo01.csv", "C_x.csv"] {
            std::fs::write(dir.join(name), "x,y\n0,0\n1,1\n2,0\n").unwrap();
        }
        let data = Dataset::load(&dir).unwrap();
        let labels: Vec<_> = data
            .items
            .iter()
            .map(|i| i.label.clone().unwrap())
            .collect();
        assert_eq!(labels, ["A", "A", "B", "C"]);
        let (train, test) = data.split(0.5, 7);
        assert_eq!((train.items.len(), test.items.len()), (2, 2));
        let again = data.split(0.5, 7);
        let names = |d: &Dataset| d.items.iter().map(|i| i.name.clone()).collect::<Vec<_>>();
        assert_eq!(names(&train), names(&again.0));
        assert!(names(&train).iter().all(|n| !names(&test).contains(n)));
        // One file without a prefix: no labels from names at all.
        std::fs::write(dir.join("plain.csv"), "x,y\n0,0\n1,1\n").unwrap();
        assert!(
            Dataset::load(&dir)
                .unwrap()
                .items
                .iter()
                .all(|i| i.label.is_none())
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_folder_is_read_as_batch_finds_it() {
        let dir = std::env::temp_dir().join(format!("decomp-eval-walk-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("more")).unwrap();
        std::fs::create_dir_all(dir.join(".hidden")).unwrap();
        let files = [
            ("A_1.csv", "x,y\n0,0\n1,1\n2,0\n"),
            ("more/B_1.json", "[[0, 0], [1, 1], [2, 0]]"),
            ("C_2.json", "[[[0, 0], [1, 1]], [[3, 0], [4, 1]]]"),
            (".hidden/D_1.csv", "x,y\n0,0\n1,1\n"),
            ("_notes.csv", "x,y\n0,0\n1,1\n"),
            (
                "E_summary.csv",
                "file,status,strokes,samples,segments,max_error\n",
            ),
        ];
        for (name, text) in files {
            std::fs::write(dir.join(name), text).unwrap();
        }
        let data = Dataset::load(&dir).unwrap();
        let named = |v: &[NotRead]| v.iter().map(|n| n.file.clone()).collect::<Vec<_>>();
        let items: Vec<_> = data
            .items
            .iter()
            .map(|i| (i.name.as_str(), i.label.as_deref(), i.trajectory.len()))
            .collect();
        assert_eq!(
            items,
            [("A_1.csv", Some("A"), 3), ("more/B_1.json", Some("B"), 3)]
        );
        assert_eq!(named(&data.unreadable), ["C_2.json"]);
        assert!(
            data.unreadable[0].reason.contains("2 strokes"),
            "{:?}",
            data.unreadable
        );
        assert_eq!(named(&data.skipped), ["E_summary.csv"]);
        // A file is not a dataset folder; a folder of nothing readable is an error naming it.
        assert!(Dataset::load(&dir.join("A_1.csv")).is_err());
        std::fs::create_dir_all(dir.join("empty")).unwrap();
        let e = Dataset::load(&dir.join("empty")).unwrap_err().to_string();
        assert!(e.contains("no input files found"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
