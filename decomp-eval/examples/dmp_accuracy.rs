//! How well DMPs learned by each method reproduce real demonstrations and the minjerk-51 set, for
//! several basis counts. Prints two markdown tables: on demonstrations, the median, 90th
//! percentile and largest max error in % of the chord (demonstrations without a chord are
//! counted and left out) and the mean time to learn one with a learner built once; on
//! minjerk-51, the largest max error over its 51 primitives.
//!
//! ```text
//! cargo run --release -p decomp-eval --example dmp_accuracy -- [OPTIONS] [DIR...]
//!   --basis 10,20,30,50       basis functions per dimension
//!   --methods positions,ridge,lwr
//!   --overlap 0.7788          height where neighbouring basis functions cross (list)
//!   --regularization L        lambda of G + lambda diag(G) (default per method)
//!   --from-rest               DMPs start at rest
//!   --keep-rest               identical samples at the ends are part of the movement
//!   DIR...                    default ../shared/data/pbdlib_2dletters data/uci_chartraj
//! ```

use std::path::Path;
use std::time::Instant;

use decomp_core::PrimitiveSource;
use primitives_dmp::{DmpConfig, DmpSet, Error, LearnOptions, Learner, Method};

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn list<T: std::str::FromStr>(s: &str) -> Result<Vec<T>, String> {
    s.split(',')
        .map(|v| v.parse().map_err(|_| format!("bad list item `{v}`")))
        .collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut bases = vec![10, 20, 30, 50];
    let mut methods = Method::ALL.to_vec();
    let mut overlaps = vec![primitives_dmp::DEFAULT_OVERLAP];
    let mut options = LearnOptions::default();
    let mut dirs = vec![];
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--basis" => bases = list(&value()?)?,
            "--methods" => methods = list(&value()?)?,
            "--overlap" => overlaps = list(&value()?)?,
            "--regularization" => options.regularization = Some(value()?.parse()?),
            "--from-rest" => options.start_velocity = false,
            "--keep-rest" => options.keep_rest = true,
            _ => dirs.push(a),
        }
    }
    if dirs.is_empty() {
        dirs = vec![
            "../shared/data/pbdlib_2dletters".into(),
            "data/uci_chartraj".into(),
        ];
    }
    let mut demos = Vec::new();
    for dir in &dirs {
        let Ok(entries) = std::fs::read_dir(dir) else {
            eprintln!("skipping {dir}: not readable");
            continue;
        };
        let mut files: Vec<_> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.extension().is_some_and(|e| e == "csv")
                    && !p
                        .file_name()
                        .is_some_and(|n| n.to_string_lossy().starts_with('_'))
            })
            .collect();
        files.sort();
        for f in files {
            demos.push(decomp_io::read_trajectory(&std::fs::read_to_string(
                Path::new(&f),
            )?)?);
        }
    }
    let learner = |method, basis, overlap| {
        let config = DmpConfig {
            overlap,
            ..DmpConfig::with_basis(basis)
        };
        Learner::with_options(config, LearnOptions { method, ..options })
    };
    println!("{} demonstrations from {}\n", demos.len(), dirs.join(", "));
    println!(
        "| method | basis | overlap | learned | no chord | median max error | 90th pct | largest | learn time |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for &method in &methods {
        for &basis in &bases {
            for &overlap in &overlaps {
                let learner = learner(method, basis, overlap)?;
                let mut errors = Vec::new();
                let mut no_chord = 0;
                let start = Instant::now();
                for d in &demos {
                    match learner.learn(d) {
                        Ok(l) => errors.push(100.0 * l.fit.max),
                        Err(Error::NoChord { .. }) => no_chord += 1,
                        Err(e) => return Err(e.into()),
                    }
                }
                let per = start.elapsed().as_secs_f64() / demos.len().max(1) as f64;
                errors.sort_by(f64::total_cmp);
                if errors.is_empty() {
                    continue;
                }
                println!(
                    "| {method} | {basis} | {overlap:.4} | {} | {no_chord} | {:.3} % | {:.3} % | {:.2} % | {:.3} ms |",
                    errors.len(),
                    percentile(&errors, 0.5),
                    percentile(&errors, 0.9),
                    errors[errors.len() - 1],
                    1e3 * per
                );
            }
        }
    }
    let set = primitives_minjerk::builtin("minjerk-51")?;
    println!("\n| method | basis | minjerk-51: largest max error over the primitives |");
    println!("|---|---|---|");
    let n = 2001;
    for &method in &methods {
        for &basis in &bases {
            let dmps = DmpSet::imitate(&set, &learner(method, basis, overlaps[0])?)?;
            let worst = (0..set.len())
                .map(|i| {
                    set.sample(i, n)
                        .iter()
                        .zip(dmps.sample(i, n))
                        .map(|(a, b)| (a - b).norm())
                        .fold(0.0, f64::max)
                })
                .fold(0.0, f64::max);
            println!("| {method} | {basis} | {:.4} % |", 100.0 * worst);
        }
    }
    Ok(())
}
