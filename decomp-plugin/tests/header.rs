//! The C header `include/decomp_plugin.h` against this crate: the table's size and every field's
//! offset, the version and the status codes, compiled by the machine's C compiler (`$CC`, else
//! `cc`). Without a C compiler the test says so and checks nothing.

use std::mem::{offset_of, size_of};
use std::path::Path;
use std::process::Command;

use decomp_plugin::{
    ABI_VERSION, DecompPluginTable, DestroyFn, EvalFn, STATUS_BAD_INDEX, STATUS_NULL, STATUS_OK,
    STATUS_PANIC,
};

/// Compiles and runs a C program that prints, per line, a key and numbers.
fn c_facts(program: &str) -> Option<String> {
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let include = Path::new(env!("CARGO_MANIFEST_DIR")).join("include");
    let dir = std::env::temp_dir().join(format!("decomp-header-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let source = dir.join("layout.c");
    let binary = dir.join("layout");
    std::fs::write(&source, program).unwrap();
    let built = Command::new(&compiler)
        .args(["-Wall", "-Werror", "-I"])
        .arg(&include)
        .arg(&source)
        .arg("-o")
        .arg(&binary)
        .output();
    let built = match built {
        Ok(o) => o,
        Err(e) => {
            eprintln!("no C compiler `{compiler}` ({e}): the header's layout is not checked");
            return None;
        }
    };
    assert!(
        built.status.success(),
        "{compiler} failed on the header:\n{}",
        String::from_utf8_lossy(&built.stderr)
    );
    let run = Command::new(&binary).output().unwrap();
    std::fs::remove_dir_all(&dir).ok();
    Some(String::from_utf8(run.stdout).unwrap())
}

#[test]
fn the_header_lays_the_table_out_as_this_crate_does() {
    type T = DecompPluginTable;
    // Field, Rust offset, Rust size.
    let rust: [(&str, usize, usize); 11] = [
        ("abi_version", offset_of!(T, abi_version), size_of::<u32>()),
        ("dim", offset_of!(T, dim), size_of::<u32>()),
        ("name", offset_of!(T, name), size_of::<*const u8>()),
        ("precision", offset_of!(T, precision), size_of::<f64>()),
        (
            "allows_mirror",
            offset_of!(T, allows_mirror),
            size_of::<u32>(),
        ),
        ("len", offset_of!(T, len), size_of::<u64>()),
        (
            "primitive_names",
            offset_of!(T, primitive_names),
            size_of::<*const u8>(),
        ),
        ("state", offset_of!(T, state), size_of::<*mut u8>()),
        ("eval", offset_of!(T, eval), size_of::<Option<EvalFn>>()),
        (
            "destroy",
            offset_of!(T, destroy),
            size_of::<Option<DestroyFn>>(),
        ),
        ("error", offset_of!(T, error), size_of::<*const u8>()),
    ];
    let mut program = String::from(
        "#include <stdio.h>\n#include <stddef.h>\n#include \"decomp_plugin.h\"\nint main(void) {\n",
    );
    program += "  printf(\"size %zu\\n\", sizeof(DecompPluginTable));\n";
    for (f, _, _) in rust {
        program += &format!(
            "  printf(\"{f} %zu %zu\\n\", offsetof(DecompPluginTable, {f}), sizeof(((DecompPluginTable *)0)->{f}));\n"
        );
    }
    program += "  printf(\"version %u\\n\", (unsigned)DECOMP_PLUGIN_ABI_VERSION);\n";
    for s in ["OK", "BAD_INDEX", "NULL", "PANIC"] {
        program += &format!("  printf(\"{s} %d\\n\", (int)DECOMP_STATUS_{s});\n");
    }
    program += "  return 0;\n}\n";
    let Some(printed) = c_facts(&program) else {
        return;
    };
    let value = |key: &str| -> Vec<i64> {
        let line = printed
            .lines()
            .find(|l| l.split(' ').next() == Some(key))
            .unwrap_or_else(|| panic!("{key} missing in {printed}"));
        line.split(' ')
            .skip(1)
            .map(|v| v.parse().unwrap())
            .collect()
    };
    for (field, offset, size) in rust {
        assert_eq!(
            value(field),
            vec![offset as i64, size as i64],
            "field `{field}`: (offset, size) in C against Rust"
        );
    }
    assert_eq!(value("size"), vec![size_of::<T>() as i64]);
    assert_eq!(value("version"), vec![i64::from(ABI_VERSION)]);
    for (name, code) in [
        ("OK", STATUS_OK),
        ("BAD_INDEX", STATUS_BAD_INDEX),
        ("NULL", STATUS_NULL),
        ("PANIC", STATUS_PANIC),
    ] {
        assert_eq!(value(name), vec![i64::from(code)], "DECOMP_STATUS_{name}");
    }
}
