//! Set files naming a plugin: refused without `--allow-plugins`, used with it.

mod common;

use common::{decomp, scratch, stderr, stdout};

#[test]
fn a_plugin_runs_only_when_allowed() {
    let exe = std::env::current_exe().unwrap();
    let lib = exe.parent().unwrap().join(format!(
        "{}plugin_arcs{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    assert!(lib.is_file(), "cargo builds {}", lib.display());
    let dir = scratch("plugins");
    let set = dir.join("arcs.ron");
    std::fs::write(
        &set,
        format!(
            "(name: \"arcs\", source: Plugin(path: {:?}, config: \"0.2, -0.3\"))",
            lib.display().to_string()
        ),
    )
    .unwrap();
    let set_s = set.to_str().unwrap();
    // `sets sample` needs the flag too; with it, the plugin's arcs in the chord frame.
    let o = decomp(&["sets", "sample", set_s, "--samples", "101"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = decomp(&[
        "sets",
        "sample",
        set_s,
        "--samples",
        "101",
        "--allow-plugins",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let sampled: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // A drawing of the arc of height 0.2, turned and four units long.
    let csv = dir.join("arc.csv");
    let mut text = String::from("x,y\n");
    for p in sampled["primitives"][1]["points"].as_array().unwrap() {
        let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
        text += &format!("{},{}\n", 1.0 - 4.0 * y, 2.0 + 4.0 * x);
    }
    std::fs::write(&csv, text).unwrap();
    let (csv, set) = (csv.to_str().unwrap(), set.to_str().unwrap());
    let o = decomp(&["decompose", csv, "--set", set]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains("plugin_arcs") && err.contains("--allow-plugins"),
        "{err}"
    );
    let o = decomp(&[
        "decompose",
        csv,
        "--set",
        set,
        "--allow-plugins",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert_eq!(out.lines().count(), 2, "{out}");
    assert!(out.contains("arc+0.20"), "{out}");
}
