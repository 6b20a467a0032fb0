//! A first measurement for recognition from the decomposition (issue 16): leave-one-out
//! 1-nearest-neighbour over labelled demonstrations, on the raw samples and on the curve drawn
//! from the decomposition's symbols alone ([`decomp_recognition::drawn`]: each segment's primitive
//! placed by the segment's transform, the raw samples never used). Both curves are
//! compared as shape descriptors (64 points at uniform arc length, centred, unit RMS), by
//! Euclidean distance and by dynamic time warping (band of 10 points; squared point distances
//! summed along the path).
//!
//! ```text
//! cargo run --release -p decomp-eval --example classify_probe -- data/uci_chartraj minjerk-51 refined
//! ```

use decomp_core::{Decomposer, Options, PrimitiveSource, Strategy};
use decomp_eval::Dataset;
use decomp_recognition::{
    Curve, DTW_BAND, MODEL_VERSION, Model, Reference, descriptor, drawn, dtw,
};

fn euclid(a: &Curve, b: &Curve) -> f64 {
    a.squared_distance(b)
}

/// Leave-one-out 1-NN accuracy under `distance`.
fn accuracy(x: &[Curve], labels: &[String], distance: impl Fn(&Curve, &Curve) -> f64) -> f64 {
    let right = (0..x.len())
        .filter(|&i| {
            let nearest = (0..x.len())
                .filter(|&j| j != i)
                .min_by(|&j, &k| distance(&x[i], &x[j]).total_cmp(&distance(&x[i], &x[k])));
            nearest.is_some_and(|j| labels[j] == labels[i])
        })
        .count();
    right as f64 / x.len().max(1) as f64
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let folder = args
        .first()
        .ok_or("usage: classify_probe FOLDER [SET] [STRATEGY]")?;
    let set = primitives_minjerk::builtin(args.get(1).map_or("minjerk-51", String::as_str))?;
    let strategy: Strategy = args.get(2).map_or("refined", String::as_str).parse()?;
    let data = Dataset::load(std::path::Path::new(folder))?;
    let d = Decomposer::new(&set)?.strategy(strategy);
    let (mut raw, mut symbols, mut labels) = (vec![], vec![], vec![]);
    for item in &data.items {
        let label = item
            .label
            .clone()
            .ok_or("every demonstration needs a label (_index.csv)")?;
        let r = d.decompose(&item.trajectory)?;
        let drawn = drawn(&set, &r);
        raw.push(descriptor(&Curve::of_trajectory(&item.trajectory)));
        symbols.push(descriptor(&drawn));
        labels.push(label);
    }
    let band = |a: &Curve, b: &Curve| dtw(a, b, DTW_BAND);
    // What classifying one demonstration costs once it is decomposed: the model's search of
    // the other references (`Model::nearest`, fastest of 5 passes over all queries).
    let model = Model {
        version: MODEL_VERSION,
        set: set.name().to_string(),
        options: Options::default(),
        band: DTW_BAND,
        references: symbols
            .iter()
            .zip(&labels)
            .enumerate()
            .map(|(k, (d, l))| Reference {
                name: k.to_string(),
                label: l.clone(),
                descriptor: d.clone(),
                elapsed: Vec::new(),
                path_length: 0.0,
                pace: Vec::new(),
            })
            .collect(),
        time_weight: 0.0,
        length_weight: 0.0,
        pace_weight: 0.0,
    };
    let mut fastest = f64::INFINITY;
    for _ in 0..5 {
        let mut spent = 0.0;
        for (k, query) in symbols.iter().enumerate() {
            let mut others = model.clone();
            others.references.remove(k);
            let t0 = std::time::Instant::now();
            std::hint::black_box(others.nearest(query)?);
            spent += t0.elapsed().as_secs_f64();
        }
        fastest = fastest.min(spent / symbols.len().max(1) as f64);
    }
    println!(
        "{} demonstrations, {} {}: raw samples: Euclidean {:.1} %, DTW {:.1} % | drawn from the symbols: Euclidean {:.1} %, DTW {:.1} % | {:.3} ms per classification against the other {}",
        labels.len(),
        set.name(),
        strategy,
        100.0 * accuracy(&raw, &labels, euclid),
        100.0 * accuracy(&raw, &labels, band),
        100.0 * accuracy(&symbols, &labels, euclid),
        100.0 * accuracy(&symbols, &labels, band),
        fastest * 1e3,
        symbols.len().saturating_sub(1),
    );
    Ok(())
}
