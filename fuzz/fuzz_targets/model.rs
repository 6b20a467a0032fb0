//! The classifier's model reader on arbitrary text, and a prediction from whatever it accepts:
//! a model that reads must predict without panicking or hanging.
#![no_main]

use decomp_core::Vec3;
use decomp_recognition::{Curve, Model, descriptor};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(model) = Model::from_json(&text) {
        let curve: Vec<Vec3> = (0..40)
            .map(|k| {
                let a = k as f64 * 0.2;
                Vec3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        if let Ok(p) = model.nearest(&descriptor(&Curve::from_points(&curve))) {
            assert!(model.references.iter().any(|r| r.label == p.label));
        }
    }
});
