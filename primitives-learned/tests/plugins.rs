#![cfg(feature = "plugins")]
//! Plugins: built by cargo as cdylibs next to this test binary, loaded, validated, used, refused.

use std::path::{Path, PathBuf};

use decomp_core::{Decomposer, PrimitiveSource, Trajectory, Vec3};
use primitives_learned::{Error, Registry};

/// `target/<profile>/deps/lib<name>.so` (or the platform's spelling), beside this test binary.
fn library(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    let deps = exe.parent().expect("a folder");
    let file = format!(
        "{}{name}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    let path = deps.join(&file);
    assert!(
        path.is_file(),
        "cargo builds {file} into {}",
        deps.display()
    );
    path
}

fn description(lib: &Path, config: &str) -> String {
    format!(
        "(name: \"plugged\", source: Plugin(path: {:?}, config: {config:?}))",
        lib.display().to_string()
    )
}

#[test]
fn a_plugin_set_is_loaded_validated_and_used() {
    let lib = library("plugin_arcs");
    let registry = Registry::new().allow_plugins(true);
    let set = registry
        .from_ron_str(&description(&lib, "0.2, -0.3"), Path::new("."))
        .unwrap();
    assert_eq!(
        (set.name(), set.len(), set.precision()),
        ("plugged", 3, 0.025)
    );
    assert_eq!(set.primitive_name(2), "arc-0.30");
    set.validate().unwrap();
    assert!((set.eval(1, 0.5).y - 0.2).abs() < 1e-12);
    // Between its samples the set is the spline through them: off every sample it stays on
    // the plugin's own arcs to far below any brush.
    let arcs = plugin_arcs::make("0.2, -0.3").unwrap();
    let worst = (0..1000)
        .map(|k| (k as f64 + 0.37) / 1000.0)
        .flat_map(|s| (0..3).map(move |i| (i, s)))
        .map(|(i, s)| (set.eval(i, s) - arcs.eval(i, s)).norm())
        .fold(0.0, f64::max);
    assert!(worst < 1e-11, "{worst:e}");
    // A drawing of two arcs, turned and scaled, reads as those two.
    let place = |i: usize, a: Vec3, b: Vec3| -> Vec<Vec3> {
        let f = decomp_core::ChordFrame::between(2, a, b).unwrap();
        set.sample(i, 120)
            .into_iter()
            .map(|c| f.to_world(c))
            .collect()
    };
    let mut pts = place(1, Vec3::zeros(), Vec3::new(2.0, 1.0, 0.0));
    pts.extend(
        place(2, Vec3::new(2.0, 1.0, 0.0), Vec3::new(2.5, -1.0, 0.0))
            .into_iter()
            .skip(1),
    );
    let r = Decomposer::new(&set)
        .unwrap()
        .decompose(&Trajectory::new(2, pts).unwrap())
        .unwrap();
    let names: Vec<&str> = r.segments.iter().map(|s| s.name()).collect();
    assert_eq!(names, ["arc+0.20", "arc-0.30"]);
    // Loaded twice, dropped in any order: each set keeps its library.
    let other = registry
        .from_ron_str(&description(&lib, ""), Path::new("."))
        .unwrap();
    drop(set);
    assert_eq!(other.len(), 9);
    assert!((other.eval(4, 0.5).y - 0.4).abs() < 1e-12);
}

#[test]
fn plugins_are_refused_unless_allowed() {
    let lib = library("plugin_arcs");
    let e = Registry::new()
        .from_ron_str(&description(&lib, ""), Path::new("."))
        .err()
        .expect("refused");
    let text = e.to_string();
    assert!(matches!(e, Error::Plugin { .. }), "{text}");
    assert!(
        text.contains("plugin_arcs") && text.contains("--allow-plugins"),
        "{text}"
    );
}

#[test]
fn broken_plugins_are_refused_with_the_reason() {
    let allowed = Registry::new().allow_plugins(true);
    let load = |lib: &Path, config: &str| {
        allowed
            .from_ron_str(&description(lib, config), Path::new("."))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_else(|| panic!("{config}: loaded"))
    };
    let faulty = library("plugin_faulty");
    // The faulty plugin is a valid set when asked for nothing in particular.
    assert!(
        allowed
            .from_ron_str(&description(&faulty, "ok"), Path::new("."))
            .is_ok()
    );
    for (config, needle) in [
        ("version", "its table says plugin ABI version 99"),
        ("null", "returned no table"),
        ("error", "constructor failed: asked to fail"),
        ("no-eval", "no eval function"),
        ("nan", "not finite"),
        ("status", "failed with status 3"),
        ("unanchored", "must start at (0, 0) and end at (1, 0)"),
        ("utf8", "not UTF-8"),
        ("zero", "1 to 1000 primitives"),
    ] {
        let e = load(&faulty, config);
        assert!(e.contains(needle), "{config}: {e}");
    }
    let e = load(Path::new("/no/such/libplugin.so"), "");
    assert!(e.contains("no such file"), "{e}");
    // A real library that is no plugin: this test binary's own arcs crate as an rlib would not
    // load; the C library loads but lacks the symbol.
    let libc = [
        "/lib/x86_64-linux-gnu/libc.so.6",
        "/usr/lib/x86_64-linux-gnu/libc.so.6",
        "/lib64/libc.so.6",
    ]
    .into_iter()
    .map(Path::new)
    .find(|p| p.is_file());
    if let Some(libc) = libc {
        let e = load(libc, "");
        assert!(e.contains("no symbol `decomp_plugin_abi_version`"), "{e}");
    }
}
