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

/// Compiles `source` with the machine's C compiler (`$CC`, else `cc`) into the shared library
/// `lib`, against `decomp-plugin/include` alone; `None` (with a note) when there is no compiler.
fn build_c_plugin(source: &std::path::Path, lib: &std::path::Path) -> Option<()> {
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let include = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../decomp-plugin/include");
    let built = std::process::Command::new(&compiler)
        .args(["-shared", "-fPIC", "-O2", "-Wall", "-Werror", "-I"])
        .arg(&include)
        .arg("-o")
        .arg(lib)
        .arg(source)
        .output();
    match built {
        Ok(o) => {
            assert!(
                o.status.success(),
                "{compiler}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            Some(())
        }
        Err(e) => {
            eprintln!("no C compiler `{compiler}` ({e}): the C plugin is not tried");
            None
        }
    }
}

/// A plugin written in C from the header alone, named by a set file beside it and used from
/// that folder (a bare library name, which the loader must not look for on the system's path),
/// reads a curve drawn by one of its arcs exactly.
#[test]
fn a_c_plugin_beside_its_set_file_works_from_that_folder() {
    let dir = scratch("plugin-c");
    let example =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/plugin-c/arcs.c");
    let lib = dir.join(format!("libmine{}", std::env::consts::DLL_SUFFIX));
    if build_c_plugin(&example, &lib).is_none() {
        return;
    }
    let name = lib.file_name().unwrap().to_str().unwrap();
    std::fs::write(
        dir.join("mine.ron"),
        format!("(name: \"mine\", source: Plugin(path: \"{name}\", config: \"0.3, -0.15\"))"),
    )
    .unwrap();
    // An arc of height 0.3 from (1, 1) to (1, 4): 3 units long, turned a quarter.
    let mut text = String::from("x,y\n");
    for k in 0..=100 {
        let s = f64::from(k) / 100.0;
        let (cx, cy) = (s, 4.0 * 0.3 * s * (1.0 - s));
        text += &format!("{},{}\n", 1.0 - 3.0 * cy, 1.0 + 3.0 * cx);
    }
    std::fs::write(dir.join("arc.csv"), text).unwrap();
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_decomp"))
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let o = run(&["sets", "show", "mine.ron", "--allow-plugins"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).starts_with("mine: 3 primitives, precision 0.025"),
        "{}",
        stdout(&o)
    );
    let o = run(&[
        "decompose",
        "arc.csv",
        "--set",
        "mine.ron",
        "--allow-plugins",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let segments = r["segments"].as_array().unwrap();
    assert_eq!(segments.len(), 1, "{r}");
    assert_eq!(segments[0]["primitive"], "arc+0.30", "{r}");

    // A missing library is named by the absolute path tried.
    std::fs::write(
        dir.join("gone.ron"),
        "(source: Plugin(path: \"libgone.so\"))",
    )
    .unwrap();
    let o = run(&["sets", "show", "gone.ron", "--allow-plugins"]);
    assert_eq!(o.status.code(), Some(2));
    let tried = dir.canonicalize().unwrap().join("libgone.so");
    assert!(
        stderr(&o).contains(&tried.display().to_string())
            || stderr(&o).contains(&dir.join("libgone.so").display().to_string()),
        "{}",
        stderr(&o)
    );
    // A file that is no library: the loader's own message, and the path.
    std::fs::write(dir.join("libjunk.so"), "not a library").unwrap();
    std::fs::write(
        dir.join("junk.ron"),
        "(source: Plugin(path: \"libjunk.so\"))",
    )
    .unwrap();
    let o = run(&["sets", "show", "junk.ron", "--allow-plugins"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cannot be loaded") && stderr(&o).contains("libjunk.so"),
        "{}",
        stderr(&o)
    );
}

/// A library that says it speaks another ABI version is refused before its constructor runs
/// (the constructor of this one would abort the process).
#[test]
fn a_plugin_of_another_version_is_refused_before_it_constructs() {
    let dir = scratch("plugin-c-version");
    let source = dir.join("v99.c");
    std::fs::write(
        &source,
        "#include <stdlib.h>\n#include \"decomp_plugin.h\"\n\
         uint32_t decomp_plugin_abi_version(void) { return 99; }\n\
         DecompPluginTable *decomp_plugin_create(const char *c, size_t n) { (void)c; (void)n; abort(); }\n",
    )
    .unwrap();
    let lib = dir.join(format!("libv99{}", std::env::consts::DLL_SUFFIX));
    if build_c_plugin(&source, &lib).is_none() {
        return;
    }
    let set = dir.join("v99.ron");
    std::fs::write(
        &set,
        format!("(source: Plugin(path: {:?}))", lib.display().to_string()),
    )
    .unwrap();
    let o = decomp(&["sets", "show", set.to_str().unwrap(), "--allow-plugins"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("speaks plugin ABI version 99")
            && stderr(&o).contains("nothing of the plugin was run"),
        "{}",
        stderr(&o)
    );
}
