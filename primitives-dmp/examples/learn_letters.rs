//! Learns a DMP from each of a few handwritten letters, saves the set as RON, reloads it, reads a
//! drawing made of two of the letters with it, and rolls one DMP out on a new chord at another
//! speed - what a robot would execute.
//!
//! ```text
//! cargo run --release -p primitives-dmp --example learn_letters
//! ```

use std::path::Path;

use decomp_core::{ChordFrame, PrimitiveSource, Trajectory, Vec3, decompose};
use primitives_dmp::{DmpConfig, DmpSet, Learner, Method};

/// A one-stroke CSV demonstration (read by decomp-io), named after its file.
fn read_demonstration(path: &Path) -> Result<(String, Trajectory), Box<dyn std::error::Error>> {
    let t = decomp_io::read_trajectory(&std::fs::read_to_string(path)?)?;
    let name = path
        .file_stem()
        .unwrap_or_default()
        .to_string_lossy()
        .into_owned();
    Ok((name, t))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/pbdlib");
    let demos = ["C", "S", "U", "V"]
        .iter()
        .map(|l| read_demonstration(&fixtures.join(format!("{l}_demo01.csv"))))
        .collect::<Result<Vec<_>, _>>()?;
    let learner = Learner::new(DmpConfig::with_basis(30), Method::Positions)?;
    let (set, fits) = DmpSet::from_demonstrations("letters", 0.025, &demos, &learner)?;
    for ((name, demo), fit) in demos.iter().zip(&fits) {
        println!(
            "{name}: {} samples, reproduced within {:.3} % of its chord (rms {:.3} %)",
            demo.len(),
            100.0 * fit.max,
            100.0 * fit.rms
        );
    }

    // Saved and reloaded bit for bit.
    let text = set.to_ron();
    let again = DmpSet::from_ron_str(&text, Path::new("."))?;
    assert_eq!(again.sample(1, 500), set.sample(1, 500));
    println!("RON: {} bytes, reloads to identical samples", text.len());

    // A drawing: a C followed by a V, each turned and scaled; read back with the learned set.
    let place = |i: usize, a: Vec3, b: Vec3| -> Vec<Vec3> {
        let frame = ChordFrame::between(2, a, b).expect("a chord");
        set.sample(i, 150)
            .into_iter()
            .map(|c| frame.to_world(c))
            .collect()
    };
    let mut drawing = place(0, Vec3::zeros(), Vec3::new(0.0, -3.0, 0.0));
    drawing.extend(
        place(3, Vec3::new(0.0, -3.0, 0.0), Vec3::new(4.0, -2.0, 0.0))
            .into_iter()
            .skip(1),
    );
    let result = decompose(&set, &Trajectory::new(2, drawing)?, &Default::default())?;
    let names: Vec<&str> = result.segments.iter().map(|s| s.name()).collect();
    println!(
        "the drawing reads as {names:?} (decomposition points {:?})",
        result.decomposition_points()
    );

    // The S rolled out from (0, 0) to (0, 5) over 2 s, sampled at 100 Hz.
    let frame = ChordFrame::between(2, Vec3::zeros(), Vec3::new(0.0, 5.0, 0.0)).expect("a chord");
    let run = set.dmp(1).rollout(&frame, 2.0, 0.01, 2.0)?;
    let peak = run.velocities.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let end = run.positions[run.positions.len() - 1];
    println!(
        "S on a 5-unit chord in 2 s: {} samples, peak speed {peak:.2} units/s, ends at ({:.4}, {:.4})",
        run.times.len(),
        end.x,
        end.y
    );
    Ok(())
}
