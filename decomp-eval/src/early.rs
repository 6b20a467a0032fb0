//! Judging early recognition (`decomp eval --classify --partial F,...`): each query cut after
//! the first fraction F of its samples and labelled from the curve its symbols draw, against
//! the beginnings of the references ([`Model::predict_partial_with`]), beside raw-sample DTW
//! told the fraction (each reference cut at the same F).

use std::time::Instant;

use rayon::prelude::*;

use decomp_core::{Decomposer, Options, PrimitiveSource, Strategy, Trajectory};
use decomp_recognition::{Curve, DTW_BAND, Model, Progress, descriptor, drawn, dtw, first_part};

use crate::recognition::{both_labels, share_right};
use crate::{Dataset, Error, Method, RecognitionRow, Result, confusions, wilson};

/// Early-recognition rows for every fraction of `fractions` (each in (0, 1]): first
/// [`Method::RawDtwToldFraction`], then, for every set and strategy,
/// [`Method::SymbolsBeginnings`] through the model `decomp classify train` would make from
/// `references` (its clock chosen from them alone). With `queries` = None, leave-one-out over
/// `references`. A query whose beginning cannot be decomposed counts as wrong.
///
/// ```
/// use decomp_core::{Options, Strategy, Trajectory};
/// use decomp_eval::{Dataset, Item, Method, early_recognition};
/// let stroke = |points: &[[f64; 2]], label: &str| Item {
///     name: label.into(),
///     trajectory: Trajectory::from_xy(points).unwrap(),
///     truth: None,
///     clean: None,
///     label: Some(label.into()),
/// };
/// let data = Dataset {
///     name: "strokes".into(),
///     items: vec![
///         stroke(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]], "-"),
///         stroke(&[[0.0, 0.1], [1.0, 0.1], [2.1, 0.1], [3.0, 0.1]], "-"),
///         stroke(&[[0.0, 0.0], [0.0, 1.0], [0.0, 2.0], [0.0, 3.0]], "|"),
///         stroke(&[[0.2, 0.0], [0.2, 1.0], [0.2, 2.2], [0.2, 3.0]], "|"),
///     ],
///     unreadable: vec![],
///     skipped: vec![],
///     notes: vec![],
/// };
/// let set = primitives_minjerk::builtin("minjerk-7")?;
/// let rows = early_recognition(&data, None, &[&set], &[Strategy::Refined], &Options::default(), &[0.5])?;
/// assert_eq!(rows[1].method, Method::SymbolsBeginnings);
/// assert!(rows.iter().all(|r| r.fraction == Some(0.5) && r.accuracy == 1.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn early_recognition<S: PrimitiveSource + Sync + ?Sized>(
    references: &Dataset,
    queries: Option<&Dataset>,
    sets: &[&S],
    strategies: &[Strategy],
    base: &Options,
    fractions: &[f64],
) -> Result<Vec<RecognitionRow>> {
    if let Some(f) = fractions.iter().find(|f| !(**f > 0.0 && **f <= 1.0)) {
        return Err(Error::Recognition(format!(
            "a fraction of a demonstration is in (0, 1], got {f}"
        )));
    }
    let leave_one_out = queries.is_none();
    let queries = queries.unwrap_or(references);
    let (reference_labels, truth) = both_labels(references, queries, leave_one_out)?;
    let without_reference = truth
        .iter()
        .filter(|t| !reference_labels.contains(t))
        .count();
    let row = |method,
               set: Option<&str>,
               strategy: Option<Strategy>,
               fraction,
               given: &[Option<String>]| {
        let mistakes = confusions(given, &truth);
        let wrong: usize = mistakes.iter().map(|c| c.2).sum();
        RecognitionRow {
            dataset: queries.name.clone(),
            method,
            set: set.map(str::to_string),
            strategy: strategy.map(|s| s.as_str().to_string()),
            protocol: if leave_one_out {
                "leave-one-out"
            } else {
                "held out"
            }
            .to_string(),
            references: reference_labels.len(),
            queries: truth.len(),
            failures: given.iter().filter(|g| g.is_none()).count(),
            without_reference,
            fraction: Some(fraction),
            accuracy: share_right(given, &truth),
            accuracy_interval: wilson(truth.len() - wrong, truth.len()),
            noise: None,
            accuracy_noisy: None,
            confusions: mistakes,
            ms_per_query: 0.0,
        }
    };
    let mut rows = Vec::new();
    for &f in fractions {
        let cut = |d: &Dataset| -> Result<Vec<Curve>> {
            d.items
                .par_iter()
                .map(|i| {
                    Ok(descriptor(&Curve::of_trajectory(&first_part(
                        &i.trajectory,
                        f,
                    )?)))
                })
                .collect()
        };
        let (refs, qs) = (cut(references)?, cut(queries)?);
        let found: Vec<(Option<String>, f64)> = qs
            .par_iter()
            .enumerate()
            .map(|(i, q)| {
                let t0 = Instant::now();
                let label = refs
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| !(leave_one_out && *j == i))
                    .map(|(j, r)| (dtw(q, r, DTW_BAND), j))
                    .min_by(|a, b| a.0.total_cmp(&b.0))
                    .map(|(_, j)| reference_labels[j].clone());
                (label, t0.elapsed().as_secs_f64() * 1e3)
            })
            .collect();
        let ms = found.iter().map(|f| f.1).sum::<f64>() / found.len().max(1) as f64;
        let given: Vec<Option<String>> = found.into_iter().map(|f| f.0).collect();
        let mut r = row(Method::RawDtwToldFraction, None, None, f, &given);
        r.ms_per_query = ms;
        rows.push(r);
    }
    let items: Vec<(String, String, Trajectory)> = references
        .items
        .iter()
        .zip(&reference_labels)
        .map(|(i, l)| (i.name.clone(), l.clone(), i.trajectory.clone()))
        .collect();
    for set in sets {
        for &strategy in strategies {
            let mut o = *base;
            o.strategy = strategy;
            let d = Decomposer::new(*set)?.options(o);
            let model = Model::train_with(&d, &o, &items)
                .map_err(|e| Error::Recognition(format!("{}: {e}", references.name)))?;
            for &f in fractions {
                let found: Vec<(Option<String>, f64)> = queries
                    .items
                    .par_iter()
                    .with_max_len(1) // one item per piece of work, so that no worker idles at the end
                    .enumerate()
                    .map(|(i, q)| {
                        let Ok(r) =
                            first_part(&q.trajectory, f).and_then(|b| Ok((d.decompose(&b)?, b)))
                        else {
                            return (None, 0.0);
                        };
                        let (drawn, progress) = (drawn(*set, &r.0), Progress::of(&r.1));
                        let t0 = Instant::now();
                        let p = if leave_one_out {
                            model.nearest_partial_excluding(&drawn, &progress, i)
                        } else {
                            model.nearest_partial(&drawn, &progress)
                        };
                        (p.ok().map(|p| p.label), t0.elapsed().as_secs_f64() * 1e3)
                    })
                    .collect();
                let ms = found.iter().map(|f| f.1).sum::<f64>() / found.len().max(1) as f64;
                let given: Vec<Option<String>> = found.into_iter().map(|f| f.0).collect();
                let mut r = row(
                    Method::SymbolsBeginnings,
                    Some(set.name()),
                    Some(strategy),
                    f,
                    &given,
                );
                r.ms_per_query = ms;
                rows.push(r);
            }
        }
    }
    Ok(rows)
}
