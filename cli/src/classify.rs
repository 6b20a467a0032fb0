//! `decomp classify`: recognition from the decomposition. `train` decomposes labelled data and
//! keeps what its symbols draw; `predict` labels new inputs by the nearest of those
//! ([`decomp_recognition::Model`], docs/algorithm.md Section 16).

use std::path::PathBuf;

use clap::{Args, Subcommand};
use decomp_recognition::{Model, Reaches};
use rayon::prelude::*;

use crate::error::{CliError, CliResult, display};
use crate::input::{ReadArgs, read_demonstration};
use crate::io::{check_writable, outln, read_text, write_atomic};
use crate::result::decomposer;
use crate::sets::resolve;
use crate::solve_args::SolveArgs;
use primitives_learned::Registry;

/// `decomp classify` subcommands.
#[derive(Debug, Subcommand)]
pub enum ClassifyCommand {
    /// Decomposes labelled data (folders with `_index.csv`, or of files named `LABEL_...`, as
    /// `eval` reads them) into a model.
    #[command(after_help = "Examples:
  decomp classify train data/uci_chartraj --out uci.model.json
  decomp classify train data/uci_chartraj --set minjerk-7 --strategy optimal --out uci7.model.json")]
    Train(TrainArgs),
    /// Labels inputs (files, folders, globs) with a trained model.
    #[command(after_help = "Examples:
  decomp classify predict uci.model.json a.csv b.csv
  decomp classify predict uci.model.json letters/ --json predictions.json")]
    Predict(PredictArgs),
    /// Labels labelled data (folders as `train` reads them) with a trained model and reports
    /// the accuracy and the mistakes: a model judged on data it was not trained on.
    #[command(after_help = "Examples:
  decomp classify test uci.model.json data/uci_chartraj --json report.json")]
    Test(TestArgs),
}

/// A trained model and the set it decomposes with.
#[derive(Debug, Clone, Args)]
pub struct ModelArgs {
    /// The model `classify train` wrote.
    pub model: PathBuf,
    /// The model's set, when it is a set file (built-in sets are found by the model's name).
    #[arg(long, value_name = "NAME|PATH")]
    pub set: Option<String>,
}

impl ModelArgs {
    /// The model, read and checked, and its set.
    fn load(&self, registry: &Registry) -> CliResult<(Model, crate::sets::BoxedSet)> {
        let text = read_text(&self.model)?;
        let model = Model::from_json(&text).map_err(|e| CliError::in_file(&self.model, e))?;
        let set = resolve(registry, self.set.as_deref().unwrap_or(&model.set))?;
        Ok((model, set))
    }
}

/// `decomp classify test` arguments.
#[derive(Debug, Clone, Args)]
pub struct TestArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Labelled folders (each with an `_index.csv` of `file` and `label` or `char`, or of files
    /// all named `LABEL_...`).
    #[arg(required = true, value_name = "DATA")]
    pub data: Vec<PathBuf>,
    /// Writes `{"accuracy", "right", "total", "confusions", "predictions"}` to this path (`-`
    /// for stdout).
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Worker threads (default: one per core); the report is the same for any number.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    #[command(flatten)]
    pub read: ReadArgs,
}

/// `decomp classify train` arguments.
#[derive(Debug, Clone, Args)]
pub struct TrainArgs {
    /// Labelled folders (each with an `_index.csv` of `file` and `label` or `char`, or of files
    /// all named `LABEL_...`).
    #[arg(required = true, value_name = "DATA")]
    pub data: Vec<PathBuf>,
    /// Where to write the model (JSON).
    #[arg(long, value_name = "PATH")]
    pub out: PathBuf,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// Worker threads (default: one per core); the model is the same for any number.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    #[command(flatten)]
    pub read: ReadArgs,
}

/// `decomp classify predict` arguments.
#[derive(Debug, Clone, Args)]
pub struct PredictArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Inputs: files, folders (walked recursively) and glob patterns, as `batch` takes them.
    #[arg(required = true, value_name = "INPUTS")]
    pub inputs: Vec<String>,
    /// Writes `{"predictions": [...]}` to this path (`-` for stdout).
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    #[command(flatten)]
    pub read: ReadArgs,
    /// Worker threads (default: one per core); predictions are the same for any number.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Labels the first fraction F (0 < F <= 1) of each input's samples, against the
    /// beginnings of the references: how early a movement is recognised.
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub partial: Option<f64>,
    /// Labels `unknown` an input farther than this distance from every reference (a word or a
    /// scribble rather than a letter); the JSON then names its `nearest` label. Distances are
    /// those printed beside each label; `classify test --json` lists them for held-out data.
    #[arg(long, value_name = "DISTANCE", conflicts_with = "reject_score")]
    pub reject: Option<f64>,
    /// Labels `unknown` an input whose score is above S: its distance over the model's reach,
    /// the largest distance from one of a class's references to the nearest other (so 1
    /// means as far from the class as its farthest training member was; the model's reach is the
    /// median over its classes). Measured on held-out letters against word strokes, S = 2 kept
    /// 99 % of UCI and 91 % of pbdlib letters and turned away 94-99 % of the words (the guide's
    /// `classify` page).
    #[arg(long, value_name = "S")]
    pub reject_score: Option<f64>,
}

/// The label of an input that `--reject` finds near no class.
const UNKNOWN: &str = "unknown";

/// Runs `decomp classify`.
pub fn run(registry: &Registry, command: &ClassifyCommand) -> CliResult {
    match command {
        ClassifyCommand::Train(args) => train(registry, args),
        ClassifyCommand::Predict(args) => predict(registry, args),
        ClassifyCommand::Test(args) => test(registry, args),
    }
}

/// A labelled demonstration: its name in its folder, its path, its label and the trajectory.
type Labelled = (String, String, String, decomp_core::Trajectory);

/// The labelled demonstrations of `folders`; a file that cannot be read or has no label is an
/// error naming it.
fn labelled(folders: &[PathBuf], read: &ReadArgs) -> CliResult<Vec<Labelled>> {
    let read = read.options()?;
    let mut items = Vec::new();
    for folder in folders {
        let data = crate::eval::load(&folder.display().to_string(), &read)?;
        if let Some(u) = data.unreadable.first() {
            return Err(CliError::input(format!(
                "{}: {}",
                display(&folder.join(&u.file)),
                u.reason
            )));
        }
        for item in data.items {
            let label = item.label.ok_or_else(|| {
                CliError::input(format!(
                    "{}: {} has no label (the folder needs an _index.csv with a `label` or \
                     `char` column, or every file named LABEL_..., like A_demo01.csv)",
                    display(folder),
                    item.name
                ))
            })?;
            let path = display(&folder.join(&item.name));
            items.push((item.name, path, label, item.trajectory));
        }
    }
    Ok(items)
}

fn train(registry: &Registry, args: &TrainArgs) -> CliResult {
    check_writable(&args.out)?;
    crate::io::threads(args.jobs)?;
    let set = args.solve.set(registry)?;
    let options = args.solve.options()?;
    let items: Vec<(String, String, decomp_core::Trajectory)> = labelled(&args.data, &args.read)?
        .into_iter()
        .map(|(name, _, label, t)| (name, label, t))
        .collect();
    let model = Model::train(&set, &options, &items)
        .map_err(|e| CliError::input(format!("classify train: {e}")))?;
    let mut classes: Vec<&str> = model.references.iter().map(|r| r.label.as_str()).collect();
    classes.sort_unstable();
    classes.dedup();
    write_atomic(&args.out, (model.to_json() + "\n").as_bytes())?;
    outln!(
        "{} references of {} classes, set {}: model {}",
        model.references.len(),
        classes.len(),
        model.set,
        display(&args.out)
    );
    Ok(())
}

/// One line of `classify predict --json`, its fields in the order the file has always had.
#[derive(serde::Serialize)]
struct PredictionRow {
    /// Distance to the nearest reference.
    distance: f64,
    /// The input as named on the command line.
    file: String,
    /// The predicted label.
    label: String,
    /// The nearest other label, if the model has one.
    runner_up: Option<String>,
    /// Its distance.
    runner_up_distance: Option<f64>,
    /// With `--reject` or `--reject-score`, the nearest label of an input labelled `unknown`.
    #[serde(skip_serializing_if = "Option::is_none")]
    nearest: Option<String>,
    /// The distance over the nearest class's reach ([`Reaches`]), when the model has reaches.
    #[serde(skip_serializing_if = "Option::is_none")]
    score: Option<f64>,
}

/// The `classify predict --json` file.
#[derive(serde::Serialize)]
struct Predictions {
    predictions: Vec<PredictionRow>,
}

fn predict(registry: &Registry, args: &PredictArgs) -> CliResult {
    if let Some(path) = &args.json {
        check_writable(path)?;
    }
    crate::io::threads(args.jobs)?;
    if let Some(r) = args.reject
        && !(r.is_finite() && r >= 0.0)
    {
        return Err(CliError::input(format!(
            "--reject: a distance >= 0, got {r}"
        )));
    }
    if let Some(s) = args.reject_score
        && !(s.is_finite() && s >= 0.0)
    {
        return Err(CliError::input(format!(
            "--reject-score: a score >= 0, got {s}"
        )));
    }
    if let Some(f) = args.partial
        && !(f > 0.0 && f <= 1.0)
    {
        return Err(CliError::input(format!(
            "--partial: a fraction in (0, 1], got {f}"
        )));
    }
    let (model, set) = args.model.load(registry)?;
    // The classes' reaches: needed for --reject-score, reported as a score when they exist.
    let reaches = match Reaches::of(&model) {
        Ok(r) => Some(r),
        Err(e) if args.reject_score.is_some() => {
            return Err(CliError::input(format!(
                "--reject-score: {}: {e}",
                display(&args.model.model)
            )));
        }
        Err(_) => None,
    };
    let d = decomposer(&set)?;
    let read = args.read.options()?;
    let inputs = crate::batch::expand(&args.inputs, None)?;
    let said = crate::input::SaidOnce::default();
    let predictions: Vec<CliResult<PredictionRow>> = inputs
        .par_iter()
        .with_max_len(1) // one item per piece of work, so that no worker idles at the end
        .map(|input| {
            let demo = read_demonstration(input, &read)?;
            for note in demo.notes.iter().filter(|n| said.first_time(n)) {
                eprintln!("note: {}: {note} (said once)", demo.label);
            }
            let t = match demo.strokes.as_slice() {
                [t] => t,
                [] => {
                    return Err(CliError::in_file(
                        input,
                        "no stroke of two or more samples to classify",
                    ));
                }
                more => {
                    // Training reads one stroke per file; a part of a drawing would be
                    // labelled as if it were the whole.
                    return Err(CliError::in_file(
                        input,
                        format!(
                            "{} strokes; the classifier labels single-stroke demonstrations, as it is trained on",
                            more.len()
                        ),
                    ));
                }
            };
            let p = match args.partial {
                Some(f) => model.predict_partial_with(&d, t, f),
                None => model.predict_with(&d, t),
            }
            .map_err(|e| CliError::in_file(input, e))?;
            let score = reaches.as_ref().map(|r| r.score(&p));
            // Farther than --reject from every reference, or farther than --reject-score
            // times its class's reach: no class of the model.
            let rejected = args.reject.is_some_and(|r| p.distance > r)
                || args
                    .reject_score
                    .zip(score)
                    .is_some_and(|(limit, s)| s > limit);
            Ok(PredictionRow {
                distance: p.distance,
                file: display(input),
                runner_up_distance: p.runner_up.as_ref().map(|r| r.1),
                runner_up: p.runner_up.map(|r| r.0),
                label: if rejected {
                    UNKNOWN.to_string()
                } else {
                    p.label.clone()
                },
                nearest: rejected.then_some(p.label),
                score,
            })
        })
        .collect();
    let mut rows = Vec::new();
    let mut failed = 0;
    for p in predictions {
        match p {
            Ok(v) => {
                let line = match (&v.runner_up, v.runner_up_distance) {
                    _ if v.nearest.is_some() && args.reject_score.is_some() => format!(
                        "{}: {} (score {:.2} beyond --reject-score; nearest {} at distance {:.3})",
                        v.file,
                        v.label,
                        v.score.unwrap_or(f64::NAN),
                        v.nearest.as_deref().unwrap_or(""),
                        v.distance
                    ),
                    _ if v.nearest.is_some() => format!(
                        "{}: {} (distance {:.3} beyond --reject; nearest {})",
                        v.file,
                        v.label,
                        v.distance,
                        v.nearest.as_deref().unwrap_or("")
                    ),
                    (Some(r), Some(d)) => format!(
                        "{}: {} (distance {:.3}; next {r} at {d:.3})",
                        v.file, v.label, v.distance
                    ),
                    _ => format!("{}: {} (distance {:.3})", v.file, v.label, v.distance),
                };
                if args.json.as_deref() == Some(std::path::Path::new("-")) {
                    eprintln!("{line}");
                } else {
                    outln!("{line}");
                }
                rows.push(v);
            }
            Err(e) => {
                eprintln!("FAILED {}", e.message);
                failed += 1;
            }
        }
    }
    if let Some(path) = &args.json {
        let text = serde_json::to_string_pretty(&Predictions { predictions: rows })
            .map_err(|e| CliError::runtime(e.to_string()))?;
        write_atomic(path, (text + "\n").as_bytes())?;
    }
    if failed > 0 {
        return Err(CliError::input(format!(
            "{failed} of {} inputs could not be classified",
            inputs.len()
        )));
    }
    Ok(())
}

fn test(registry: &Registry, args: &TestArgs) -> CliResult {
    if let Some(path) = &args.json {
        check_writable(path)?;
    }
    crate::io::threads(args.jobs)?;
    let (model, set) = args.model.load(registry)?;
    let d = decomposer(&set)?;
    let items = labelled(&args.data, &args.read)?;
    if items.is_empty() {
        return Err(CliError::input("no labelled demonstration to test on"));
    }
    let reaches = Reaches::of(&model).ok();
    let found: Vec<CliResult<decomp_recognition::Prediction>> = items
        .par_iter()
        .with_max_len(1) // one item per piece of work, so that no worker idles at the end
        .map(|(_, file, _, t)| {
            model
                .predict_with(&d, t)
                .map_err(|e| CliError::input(format!("{file}: {e}")))
        })
        .collect();
    let mut given = Vec::with_capacity(items.len());
    let mut rows = Vec::with_capacity(items.len());
    for ((_, file, truth, _), p) in items.iter().zip(found) {
        let p = p?;
        given.push(Some(p.label.clone()));
        rows.push(serde_json::json!({
            "file": file,
            "truth": truth,
            "label": p.label,
            "distance": p.distance,
            "runner_up": p.runner_up.as_ref().map(|r| &r.0),
            "runner_up_distance": p.runner_up.as_ref().map(|r| r.1),
            "score": reaches.as_ref().map(|r| r.score(&p)),
        }));
    }
    let truth: Vec<String> = items.iter().map(|i| i.2.clone()).collect();
    let mistakes = decomp_eval::confusions(&given, &truth);
    let wrong: usize = mistakes.iter().map(|m| m.2).sum();
    let right = items.len() - wrong;
    let accuracy = right as f64 / items.len() as f64;
    let mut report = format!(
        "{right} of {} right ({:.1} %), model {} ({} references, set {})\n",
        items.len(),
        100.0 * accuracy,
        display(&args.model.model),
        model.references.len(),
        model.set
    );
    if !mistakes.is_empty() {
        report += "mistakes (true -> given):";
        for (t, g, n) in &mistakes {
            report += &format!(" {t} -> {g} x{n};");
        }
        report.pop();
        report.push('\n');
    }
    if args.json.as_deref() == Some(std::path::Path::new("-")) {
        eprint!("{report}");
    } else {
        crate::io::out!("{report}");
    }
    if let Some(path) = &args.json {
        let json = serde_json::json!({
            "accuracy": accuracy,
            "right": right,
            "total": items.len(),
            "confusions": mistakes,
            "predictions": rows,
        });
        let text =
            serde_json::to_string_pretty(&json).map_err(|e| CliError::runtime(e.to_string()))?;
        write_atomic(path, (text + "\n").as_bytes())?;
    }
    Ok(())
}
