//! Running sets x strategies over a dataset and summarising the results.

use std::time::Instant;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use decomp_core::{Decomposer, Options, PrimitiveSource, Strategy};

use crate::{Dataset, exact_recovery, relative_rmse, retention};
use decomp_core::Trajectory;
use decomp_recognition::Curve;

/// The summary of one set and strategy on one dataset. Shares are fractions in [0, 1].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The dataset.
    pub dataset: String,
    /// The primitive set.
    pub set: String,
    /// The strategy.
    pub strategy: String,
    /// The stop test, as results name it.
    pub stop_rule: String,
    /// The alignment.
    pub alignment: String,
    /// Trajectories in the dataset.
    pub trajectories: usize,
    /// Trajectories the solver returned an error for.
    pub failures: usize,
    /// Mean number of segments.
    pub mean_segments: f64,
    /// Median number of segments.
    pub median_segments: f64,
    /// Share recovering the generating decomposition (see [`exact_recovery`]), with truth only.
    pub exact_recovery: Option<f64>,
    /// With truth: mean of max_error / brush of the generating decomposition itself, each true
    /// segment fitted by its best primitive (what the stop test has to accept).
    pub truth_error_per_brush: Option<f64>,
    /// With truth: share whose generating decomposition passes the stop test in every segment.
    pub truth_accepted: Option<f64>,
    /// Share whose maximum error is within the brush width.
    pub within_brush: f64,
    /// Mean of max_error / brush.
    pub mean_error_per_brush: f64,
    /// Largest max_error / brush.
    pub max_error_per_brush: f64,
    /// Mean RMSE relative to the bounding box's longest side.
    pub mean_relative_rmse: f64,
    /// Mean wall time per trajectory, milliseconds (one thread per trajectory).
    pub ms_per_trajectory: f64,
    /// Mean measurement noise the stop test allowed for, in brush widths.
    pub mean_noise_per_brush: f64,
    /// Noisy data: share whose reproduction is closer (RMSE) to the clean curve than the input is.
    pub closer_to_clean: Option<f64>,
    /// Noisy data: share whose segment count is within 1 of the clean curve's.
    pub segments_near_clean: Option<f64>,
    /// Labelled data: nearest-neighbour accuracy of the original demonstrations.
    pub accuracy_original: Option<f64>,
    /// Labelled data: nearest-neighbour accuracy of the reproductions.
    pub accuracy_reproduction: Option<f64>,
    /// Labelled data: accuracy_reproduction / accuracy_original.
    pub retention: Option<f64>,
    /// Trajectories whose run stopped on the time limit (`Options::time_limit`), kept with
    /// the decomposition they had.
    #[serde(default)]
    pub timeouts: usize,
}

/// All rows of one evaluation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// One row per dataset, set and strategy.
    pub rows: Vec<Row>,
}

struct Outcome {
    segments: usize,
    exact: Option<bool>,
    error_per_brush: f64,
    relative_rmse: f64,
    ms: f64,
    noise_per_brush: f64,
    closer: Option<bool>,
    near_clean: Option<bool>,
    truth_error: Option<f64>,
    truth_ok: Option<bool>,
    reproduction: Curve,
    labels: (String, String),
    timed_out: bool,
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 { 0.0 } else { s / n as f64 }
}

fn share(v: &[bool]) -> f64 {
    mean(v.iter().map(|&b| f64::from(u8::from(b))))
}

/// Decomposes every item of `dataset` with each set and strategy (other options from `base`)
/// and summarises each combination as a [`Row`]. Items run in parallel on rayon's pool; results
/// do not depend on the number of threads (timings aside).
pub fn evaluate<S: PrimitiveSource + Sync + ?Sized>(
    dataset: &Dataset,
    sets: &[&S],
    strategies: &[Strategy],
    base: &Options,
) -> decomp_core::Result<Report> {
    let mut rows = Vec::new();
    for set in sets {
        for &strategy in strategies {
            let mut o = *base;
            o.strategy = strategy;
            let d = Decomposer::new(*set)?.options(o);
            let outcomes: Vec<Option<Outcome>> = dataset
                .items
                .par_iter()
                .with_max_len(1) // one item per piece of work, so that no worker idles at the end
                .map(|item| {
                    let t0 = Instant::now();
                    let r = d.decompose(&item.trajectory).ok()?;
                    let ms = t0.elapsed().as_secs_f64() * 1e3;
                    let clean_run = item.clean.as_ref().and_then(|c| d.decompose(c).ok());
                    let truth_run = item
                        .truth
                        .as_ref()
                        .and_then(|t| d.decompose_at(&item.trajectory, t).ok());
                    Some(Outcome {
                        segments: r.fitted_segments(),
                        exact: item.truth.as_ref().map(|t| exact_recovery(&r, t)),
                        error_per_brush: if r.brush > 0.0 {
                            r.max_error / r.brush
                        } else {
                            0.0
                        },
                        relative_rmse: relative_rmse(&r, &item.trajectory),
                        ms,
                        noise_per_brush: if r.brush > 0.0 {
                            r.noise / r.brush
                        } else {
                            0.0
                        },
                        closer: item.clean.as_ref().map(|c| {
                            let reproduction = (0..r.samples()).map(|k| r.reproduced(k));
                            let samples = (0..c.len()).map(|k| item.trajectory.sample(k));
                            rmse_of(reproduction, c) < rmse_of(samples, c)
                        }),
                        near_clean: clean_run
                            .map(|c| c.fitted_segments().abs_diff(r.fitted_segments()) <= 1),
                        truth_error: truth_run.as_ref().map(|t| {
                            if t.brush > 0.0 {
                                t.max_error / t.brush
                            } else {
                                0.0
                            }
                        }),
                        truth_ok: truth_run
                            .as_ref()
                            .map(|t| t.segments.iter().all(|s| s.accepted)),
                        labels: (r.stop_rule.clone(), r.alignment.to_string()),
                        timed_out: r.termination == decomp_core::Termination::Timeout,
                        reproduction: Curve::of_reproduction(&r),
                    })
                })
                .collect();
            let ok: Vec<&Outcome> = outcomes.iter().flatten().collect();
            let mut segs: Vec<usize> = ok.iter().map(|o| o.segments).collect();
            segs.sort_unstable();
            let median = match segs.len() {
                0 => 0.0,
                n if n % 2 == 1 => segs[n / 2] as f64,
                n => (segs[n / 2 - 1] + segs[n / 2]) as f64 / 2.0,
            };
            let opt_share = |f: &dyn Fn(&Outcome) -> Option<bool>| {
                let v: Vec<bool> = ok.iter().filter_map(|o| f(o)).collect();
                (!v.is_empty()).then(|| share(&v))
            };
            // Retention compares curves of one width: 2D and 3D, or D.
            let labelled =
                dataset.items.iter().all(|i| i.label.is_some()) && ok.len() == dataset.items.len();
            let (a0, a1, ret) = if labelled && !ok.is_empty() {
                let originals: Vec<Curve> = dataset
                    .items
                    .iter()
                    .map(|i| Curve::of_trajectory(&i.trajectory))
                    .collect();
                let reps: Vec<Curve> = ok.iter().map(|o| o.reproduction.clone()).collect();
                let labels: Vec<String> = dataset
                    .items
                    .iter()
                    .map(|i| i.label.clone().unwrap_or_default())
                    .collect();
                let (a0, a1, r) = retention(&originals, &reps, &labels);
                (Some(a0), Some(a1), Some(r))
            } else {
                (None, None, None)
            };
            let (stop_rule, alignment) = ok.first().map(|o| o.labels.clone()).unwrap_or_default();
            rows.push(Row {
                dataset: dataset.name.clone(),
                set: set.name().to_string(),
                strategy: strategy.as_str().to_string(),
                stop_rule,
                alignment,
                trajectories: dataset.items.len() + dataset.unreadable.len(),
                failures: dataset.items.len() - ok.len() + dataset.unreadable.len(),
                mean_segments: mean(segs.iter().map(|&s| s as f64)),
                median_segments: median,
                exact_recovery: opt_share(&|o| o.exact),
                truth_error_per_brush: {
                    let v: Vec<f64> = ok.iter().filter_map(|o| o.truth_error).collect();
                    (!v.is_empty()).then(|| mean(v.into_iter()))
                },
                truth_accepted: opt_share(&|o| o.truth_ok),
                within_brush: share(
                    &ok.iter()
                        .map(|o| o.error_per_brush <= 1.0)
                        .collect::<Vec<_>>(),
                ),
                mean_error_per_brush: mean(ok.iter().map(|o| o.error_per_brush)),
                max_error_per_brush: ok.iter().map(|o| o.error_per_brush).fold(0.0, f64::max),
                mean_relative_rmse: mean(ok.iter().map(|o| o.relative_rmse)),
                ms_per_trajectory: mean(ok.iter().map(|o| o.ms)),
                mean_noise_per_brush: mean(ok.iter().map(|o| o.noise_per_brush)),
                closer_to_clean: opt_share(&|o| o.closer),
                segments_near_clean: opt_share(&|o| o.near_clean),
                accuracy_original: a0,
                accuracy_reproduction: a1,
                retention: ret,
                timeouts: ok.iter().filter(|o| o.timed_out).count(),
            });
        }
    }
    Ok(Report { rows })
}

impl Report {
    /// The rows as a markdown table; columns without data in any row are left out.
    pub fn markdown(&self) -> String {
        type Col = (&'static str, fn(&Row) -> Option<String>);
        let cols: Vec<Col> = vec![
            ("dataset", |r| Some(r.dataset.clone())),
            ("set", |r| Some(r.set.clone())),
            ("strategy", |r| Some(r.strategy.clone())),
            ("stop rule", |r| Some(r.stop_rule.clone())),
            ("n", |r| Some(r.trajectories.to_string())),
            ("failed", |r| Some(r.failures.to_string())),
            ("segments mean / median", |r| {
                Some(format!("{:.2} / {}", r.mean_segments, r.median_segments))
            }),
            ("exact recovery", |r| {
                r.exact_recovery.map(|v| format!("{:.1} %", 100.0 * v))
            }),
            ("truth: error / brush, accepted", |r| {
                r.truth_error_per_brush
                    .map(|e| format!("{e:.2}, {:.0} %", 100.0 * r.truth_accepted.unwrap_or(0.0)))
            }),
            ("within brush", |r| {
                Some(format!("{:.1} %", 100.0 * r.within_brush))
            }),
            ("error / brush mean / max", |r| {
                Some(format!(
                    "{:.2} / {:.2}",
                    r.mean_error_per_brush, r.max_error_per_brush
                ))
            }),
            ("RMSE / extent", |r| {
                Some(format!("{:.4}", r.mean_relative_rmse))
            }),
            ("closer to clean", |r| {
                r.closer_to_clean.map(|v| format!("{:.1} %", 100.0 * v))
            }),
            ("segments within 1 of clean", |r| {
                r.segments_near_clean.map(|v| format!("{:.1} %", 100.0 * v))
            }),
            ("retention (accuracy)", |r| {
                r.retention.map(|v| {
                    format!(
                        "{v:.3} ({:.1} % / {:.1} %)",
                        100.0 * r.accuracy_reproduction.unwrap_or(0.0),
                        100.0 * r.accuracy_original.unwrap_or(0.0)
                    )
                })
            }),
            ("noise / brush", |r| {
                Some(format!("{:.2}", r.mean_noise_per_brush))
            }),
            ("ms / trajectory", |r| {
                Some(format!("{:.2}", r.ms_per_trajectory))
            }),
        ];
        let used: Vec<&Col> = cols
            .iter()
            .filter(|(_, f)| self.rows.iter().any(|r| f(r).is_some()))
            .collect();
        let mut s = String::new();
        s += &format!(
            "| {} |\n",
            used.iter().map(|(h, _)| *h).collect::<Vec<_>>().join(" | ")
        );
        s += &format!("|{}\n", used.iter().map(|_| "---|").collect::<String>());
        for r in &self.rows {
            s += &format!(
                "| {} |\n",
                used.iter()
                    .map(|(_, f)| f(r).unwrap_or_else(|| "-".into()))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
        }
        s
    }
}

/// The RMS distance between `points` (D coordinates each) and the samples of `clean`.
fn rmse_of<'a>(points: impl Iterator<Item = &'a [f64]>, clean: &Trajectory) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for (k, p) in points.enumerate().take(clean.len()) {
        sum += p
            .iter()
            .zip(clean.sample(k))
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>();
        n += 1;
    }
    (sum / n.max(1) as f64).sqrt()
}
