//! The one RON format: every source kind, the issue's literal sampled form, every error with its
//! line and column, and every file of the repository's `sets/` folder.

use std::path::Path;

use decomp_core::{PrimitiveSource, Vec3};
use primitives_learned::{Error, Registry, SetSpec, load};

fn build(text: &str) -> primitives_learned::Result<primitives_learned::BoxedSet> {
    Registry::new().from_ron_str(text, Path::new("."))
}

#[test]
fn the_literal_sampled_form_loads() {
    let set = build(
        r#"(
    name: "arcs",
    precision: 0.025,
    source: Sampled(
        primitives: [
            (name: "arc-a", points: [(0.0, 0.0), (0.25, 0.1), (0.5, 0.13), (0.75, 0.1), (1.0, 0.0)]),
        ],
    ),
)"#,
    )
    .unwrap();
    assert_eq!((set.name(), set.precision(), set.len()), ("arcs", 0.025, 1));
    // The spline passes through the points (here already from (0, 0) to (1, 0)).
    assert!((set.eval(0, 0.5) - Vec3::new(0.5, 0.13, 0.0)).norm() < 1e-12);
    assert!((set.eval(0, 0.25) - Vec3::new(0.25, 0.1, 0.0)).norm() < 1e-12);
    set.validate().unwrap();
}

#[test]
fn every_source_kind_builds() {
    let minjerk = build(
        "(name: \"m\", precision: 0.04, mirror: true, source: MinJerk(via_points: [(x: 0.5, y: 0.2)], grid: (x: [0.3], y: [0.1, -0.1])))",
    )
    .unwrap();
    assert_eq!(
        (minjerk.len(), minjerk.allows_mirror(), minjerk.precision()),
        (4, true, 0.04)
    );
    // A minimum-jerk set in the new format is the same set as in the old one.
    let old = build(
        "MinJerkSpec(name: \"m\", precision: 0.04, mirror: true, via_points: [(x: 0.5, y: 0.2)], grid: Some((x: [0.3], y: [0.1, -0.1])))",
    )
    .unwrap();
    assert_eq!(minjerk.sample(2, 50), old.sample(2, 50));
    let dmp = build("(source: Dmp(Imitate(set: \"minjerk-7\", basis: 20)))").unwrap();
    assert_eq!(
        (dmp.name(), dmp.len(), dmp.precision()),
        ("dmp-minjerk-7", 7, 0.05)
    );
    assert!((dmp.eval(3, 0.5) - load("minjerk-7").unwrap().eval(3, 0.5)).norm() < 1e-3);
    // Integers are numbers too.
    let ints = build(
        "(name: \"i\", source: Sampled(primitives: [(name: \"h\", points: [(0, 0), (1, 1), (2, 1), (3, 0)])]))",
    )
    .unwrap();
    assert!((ints.eval(0, 1.0 / 3.0) - Vec3::new(1.0 / 3.0, 1.0 / 3.0, 0.0)).norm() < 1e-12);
    let three_d = build(
        "(name: \"s3\", source: Sampled(primitives: [(name: \"h\", points: [(0.0, 0.0, 0.0), (1.0, 1.0, 1.0), (2.0, 1.0, 0.5), (3.0, 0.0, 0.0)])]))",
    )
    .unwrap();
    assert_eq!(three_d.dim(), 3);
    three_d.validate().unwrap();
    // Old files keep loading: unnamed and named minimum-jerk descriptions, DMP sets.
    assert_eq!(
        build("(name: \"o\", precision: 0.1, via_points: [(x: 0.5, y: 0.2)])")
            .unwrap()
            .len(),
        2
    );
    assert_eq!(
        build("DmpSet(source: Imitate(set: \"minjerk-7\", basis: 10))")
            .unwrap()
            .len(),
        7
    );
}

#[test]
fn bad_values_name_line_column_and_field() {
    let pts = "[(0.0, 0.0), (0.3, 0.2), (0.6, 0.2), (1.0, 0.0)]";
    let cases = [
        ("(name: \"x\",\n precision: -0.5,\n source: Sampled(primitives: []))".to_string(), 2, "precision"),
        ("(name: \"x\",\n colour: 3,\n source: Sampled(primitives: []))".to_string(), 2, "colour"),
        ("(name: \"x\",\n precision: \"big\",\n source: MinJerk())".to_string(), 2, "precision"),
        (
            "(source: Sampled(primitives: [\n(name: \"a\", points: [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)])]))".to_string(),
            2,
            "at least 4 points",
        ),
        (
            "(source: Sampled(primitives: [\n(name: \"a\", points: [(0.0, 0.0), (1.0, NaN), (2.0, 0.0), (3.0, 0.0)])]))".to_string(),
            2,
            "not finite",
        ),
        (
            "(source: Sampled(primitives: [\n(name: \"a\", points: [(0.0, 0.0), (1.0, 1.0), (2.0, 0.0), (0.0, 0.0)])]))".to_string(),
            2,
            "start and end coincide",
        ),
        (
            format!("(source: Sampled(primitives: [(name: \"a\", points: {pts}),\n(name: \"a\", points: {pts})]))"),
            2,
            "two primitives are called `a`",
        ),
        (
            "(source: Sampled(primitives: [(name: \"a\",\n points: [(0.0, 0.0), (1.0, 1.0, 1.0), (2.0, 0.0), (3.0, 0.0)])]))".to_string(),
            2,
            "point 1 has 3 coordinates",
        ),
        ("(source: Teleport())".to_string(), 1, "Teleport"),
        ("(source: MinJerk(\n  straight: 3))".to_string(), 2, "straight: "),
        ("(name: 7, source: MinJerk())".to_string(), 1, "name: "),
        ("(source: MinJerk(via_points: [(x: 0.5)]\n))".to_string(), 1, "y"),
    ];
    for (text, line, needle) in cases {
        match SetSpec::from_ron_str(&text) {
            Err(decomp_core::RonError {
                line: l,
                column,
                message,
            }) => {
                assert_eq!(l, line, "{text}: {message}");
                assert!(column >= 1);
                assert!(message.contains(needle), "{text}: {message}");
            }
            other => panic!("{text}: {other:?}"),
        }
    }
    // In a file, the error names the file too.
    let dir = std::env::temp_dir().join(format!("decomp-learned-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.ron");
    std::fs::write(
        &file,
        "(name: \"x\",\n precision: 0.0,\n source: MinJerk())",
    )
    .unwrap();
    let e = Registry::new().load_file(&file).err().unwrap().to_string();
    assert!(e.contains("bad.ron: line 2, column"), "{e}");
    // A CSV primitive that is missing is named.
    std::fs::write(
        &file,
        "(source: Sampled(primitives: [(name: \"a\", file: \"nope.csv\")]))",
    )
    .unwrap();
    let e = Registry::new().load_file(&file).err().unwrap().to_string();
    assert!(e.contains("nope.csv"), "{e}");
    // A description with no name is named after its file.
    std::fs::write(&file, "(source: MinJerk())").unwrap();
    assert_eq!(Registry::new().load_file(&file).unwrap().name(), "bad");
}

/// Every file in the repository's `sets/` folder loads; the plugin example is refused unless
/// plugins are allowed.
#[test]
fn every_file_in_sets_loads() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../sets");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "ron") {
            continue;
        }
        n += 1;
        match Registry::new().load_file(&path) {
            Ok(set) => set.validate().unwrap(),
            Err(Error::InFile { source, .. }) if matches!(*source, Error::Plugin { .. }) => {
                assert!(std::fs::read_to_string(&path).unwrap().contains("Plugin("));
            }
            Err(e) => panic!("{}: {e}", path.display()),
        }
    }
    assert!(n >= 6, "{n} files");
}

#[test]
fn built_in_names_resolve_through_the_registry() {
    for name in primitives_learned::builtin_names() {
        let set = load(&name).unwrap();
        assert_eq!(set.name(), name);
        set.validate().unwrap();
    }
    let e = load("nope").err().unwrap();
    assert!(matches!(e, Error::UnknownSet { .. }), "{e}");
}

/// Every source kind written back as RON reads as the same description, and builds the same set.
#[test]
fn descriptions_round_trip() {
    let texts = [
        "(name: \"m\", precision: 0.04, mirror: true, source: MinJerk(via_points: [(x: 0.5, y: 0.2, t: 0.4)], grid: (x: [0.3], y: [0.1, -0.1])))",
        "(name: \"d\", source: Dmp(Imitate(set: \"minjerk-7\", basis: 12, learn: (method: Ridge))))",
        "(source: Dmp(Weights(primitives: [(name: \"w\", weights: [[0.0, 1.5], [-2.0, 0.25]])])))",
        "(name: \"s\", source: Sampled(normalized: true, primitives: [(name: \"a\", points: [(0.0, 0.0), (0.3, 0.1), (0.6, 0.15), (1.0, 0.0)]), (name: \"b\", points: [(0.0, 0.0, 0.0), (0.5, 0.1, 0.2), (0.7, 0.0, 0.1), (1.0, 0.0, 0.0)])]))",
        "(name: \"p\", precision: 0.03, source: Plugin(path: \"lib.so\", config: \"1, 2\"))",
    ];
    for text in texts {
        let spec = SetSpec::from_ron_str(text).unwrap_or_else(|e| panic!("{text}: {e}"));
        let written = spec.to_ron();
        let again = SetSpec::from_ron_str(&written).unwrap_or_else(|e| panic!("{written}: {e}"));
        assert_eq!(again, spec, "{written}");
    }
    // Built, a round-tripped sampled set gives identical samples.
    let spec = SetSpec::from_ron_str(texts[0]).unwrap();
    let a = Registry::new().build(&spec, Path::new("."), "x").unwrap();
    let b = Registry::new()
        .from_ron_str(&spec.to_ron(), Path::new("."))
        .unwrap();
    assert_eq!(a.sample(3, 101), b.sample(3, 101));
}

/// The older dialects read as they did, through the conversion, and each file read in one is
/// reported once, naming the file and the command that rewrites it.
#[test]
fn older_dialects_read_alike_and_are_noted() {
    let dir = std::env::temp_dir().join(format!("decomp-dialects-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        (
            "MinJerkSpec(name: \"m\", precision: 0.04, mirror: true, via_points: [(x: 0.5, y: 0.2)], grid: Some((x: [0.3], y: [0.1, -0.1])))",
            "(name: \"m\", precision: 0.04, mirror: true, source: MinJerk(via_points: [(x: 0.5, y: 0.2)], grid: (x: [0.3], y: [0.1, -0.1])))",
        ),
        // The same fields without the top-level name.
        (
            "(name: \"m\", precision: 0.05, straight: false, via_points: [(x: 0.4, y: -0.2, t: 0.45)])",
            "(name: \"m\", precision: 0.05, mirror: false, source: MinJerk(straight: false, via_points: [(x: 0.4, y: -0.2, t: 0.45)]))",
        ),
        // Unnamed weights were called `dmp`.
        (
            "DmpSet(precision: 0.03, source: Weights(primitives: [(name: \"w\", weights: [[0.0, 1.5], [-2.0, 0.25]])]))",
            "(name: \"dmp\", precision: 0.03, source: Dmp(Weights(primitives: [(name: \"w\", weights: [[0.0, 1.5], [-2.0, 0.25]])])))",
        ),
        (
            "DmpSet(source: Imitate(set: \"minjerk-7\", basis: 12))",
            "(source: Dmp(Imitate(set: \"minjerk-7\", basis: 12)))",
        ),
    ];
    for (k, (old, new)) in cases.iter().enumerate() {
        let file = dir.join(format!("old{k}.ron"));
        std::fs::write(&file, old).unwrap();
        let notes = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        let sink = notes.clone();
        let registry = Registry::new().on_note(move |n| sink.lock().unwrap().push(n.to_string()));
        let a = registry.load_file(&file).unwrap();
        let b = build(new).unwrap();
        assert_eq!(
            (a.name(), a.precision(), a.len()),
            (b.name(), b.precision(), b.len()),
            "{old}"
        );
        assert_eq!(a.allows_mirror(), b.allows_mirror(), "{old}");
        for i in 0..a.len() {
            assert_eq!(a.primitive_name(i), b.primitive_name(i));
            assert_eq!(a.sample(i, 64), b.sample(i, 64), "{old}: primitive {i}");
        }
        let notes = notes.lock().unwrap();
        assert_eq!(notes.len(), 1, "{notes:?}");
        assert!(
            notes[0].contains(&file.display().to_string())
                && notes[0].contains("decomp sets convert"),
            "{}",
            notes[0]
        );
        // The conversion is the description in the one format.
        let (spec, dialect) = primitives_learned::read_description(old).unwrap();
        assert!(dialect.is_some());
        assert_eq!(spec, SetSpec::from_ron_str(new).unwrap(), "{old}");
    }
    // A file in the one format is not noted.
    let file = dir.join("new.ron");
    std::fs::write(&file, cases[0].1).unwrap();
    let noted = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let flag = noted.clone();
    Registry::new()
        .on_note(move |_| flag.store(true, std::sync::atomic::Ordering::SeqCst))
        .load_file(&file)
        .unwrap();
    assert!(!noted.load(std::sync::atomic::Ordering::SeqCst));
    std::fs::remove_dir_all(&dir).ok();
}

/// Files that imitate each other in a cycle are refused by their resolved paths, however they
/// are spelled, and the error names the files; a long chain without a cycle is refused too.
#[test]
fn cycles_are_found_by_resolved_path() {
    let dir = std::env::temp_dir().join(format!("decomp-cycles-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    std::fs::write(
        dir.join("a.ron"),
        "(source: Dmp(Imitate(set: \"sub/../sub/b.ron\")))",
    )
    .unwrap();
    std::fs::write(
        dir.join("sub/b.ron"),
        "(source: Dmp(Imitate(set: \"./../a.ron\")))",
    )
    .unwrap();
    let e = Registry::new().load_file(&dir.join("a.ron")).err().unwrap();
    match &e {
        Error::Cycle { files } => {
            assert_eq!(files.len(), 3, "{e}");
            assert!(
                files[0].ends_with("a.ron") && files[1].ends_with("b.ron"),
                "{e}"
            );
            assert_eq!(files[0], files[2]);
        }
        other => panic!("{other}"),
    }
    // A file imitating itself.
    std::fs::write(
        dir.join("self.ron"),
        "(source: Dmp(Imitate(set: \"self.ron\")))",
    )
    .unwrap();
    let e = Registry::new()
        .load_file(&dir.join("self.ron"))
        .err()
        .unwrap();
    assert!(
        matches!(e, Error::Cycle { ref files } if files.len() == 2),
        "{e}"
    );
    // Ten files in a row, each imitating the next: no cycle, but deeper than allowed.
    for k in 0..10 {
        let next = if k == 9 {
            "minjerk-7".to_string()
        } else {
            format!("c{}.ron", k + 1)
        };
        std::fs::write(
            dir.join(format!("c{k}.ron")),
            format!("(source: Dmp(Imitate(set: \"{next}\", basis: 5)))"),
        )
        .unwrap();
    }
    let e = Registry::new()
        .load_file(&dir.join("c0.ron"))
        .err()
        .unwrap();
    assert!(e.to_string().contains("more than 8 deep"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
