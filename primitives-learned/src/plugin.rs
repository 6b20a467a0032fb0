//! Loading primitive sets from plugin libraries (libloading), validating all they hand back.
#![allow(unsafe_code)]

use std::path::Path;

use decomp_core::{PrimitiveSource, Vec3};
use decomp_plugin::{
    ABI_VERSION, CREATE_SYMBOL, CreateFn, DecompPluginTable, DestroyFn, STATUS_OK, VERSION_SYMBOL,
    VersionFn, read_str,
};

use crate::{BoxedSet, Error, Result, SampledSet};

/// Times at which each plugin primitive is sampled once, at load.
pub const PLUGIN_SAMPLES: usize = 1025;
/// Most primitives a plugin may declare (each is tabulated at load: 98 kB apiece).
const MAX_PRIMITIVES: u64 = decomp_core::MAX_PRIMITIVES as u64;

/// A set loaded from a plugin. Every primitive was sampled at [`PLUGIN_SAMPLES`] uniform times
/// when the plugin was loaded, each sample checked, and is evaluated from then on by the
/// not-a-knot spline through those samples (interpolation error below 1e-12 of the chord on
/// smooth curves): the plugin's code runs while loading and when the set is dropped, never during
/// a decomposition, so it cannot fail halfway through one. The library stays loaded as long as the
/// set lives, and the plugin's own `destroy` frees its table when the set is dropped.
#[derive(Debug)]
pub struct PluginSet {
    set: SampledSet,
    _handle: Handle,
}

/// The loaded library and the table it handed over; dropping it destroys the table, then unloads
/// the library (fields drop in order).
#[derive(Debug)]
struct Handle {
    table: Table,
    _library: libloading::Library,
}

#[derive(Debug)]
struct Table {
    ptr: *mut DecompPluginTable,
    destroy: Option<DestroyFn>,
}

impl Drop for Table {
    fn drop(&mut self) {
        if let Some(destroy) = self.destroy {
            // SAFETY: `ptr` came from this library's constructor, which is still loaded (the
            // library field drops after this one), and is destroyed once.
            unsafe { destroy(self.ptr) };
        }
    }
}

// SAFETY: the table is only touched by `destroy`, once, when the set is dropped; the set itself is
// plain data.
unsafe impl Send for Table {}
// SAFETY: as above; shared references never touch the table.
unsafe impl Sync for Table {}

fn refuse(library: &Path, message: impl Into<String>) -> Error {
    Error::Plugin {
        plugin: library.display().to_string(),
        message: message.into(),
    }
}

/// Loads the set of the plugin `library`, handing `config` to its constructor; `name`,
/// `precision` and `mirror` override what the plugin says when given.
pub fn load(
    library: &Path,
    config: &str,
    name: &str,
    precision: Option<f64>,
    mirror: Option<bool>,
) -> Result<BoxedSet> {
    // An absolute path, so that the loader opens this file rather than searching its own path
    // for a bare file name (which a set file in the working folder would give).
    let absolute = std::path::absolute(library).unwrap_or_else(|_| library.to_path_buf());
    let library = absolute.as_path();
    if !library.is_file() {
        return Err(refuse(library, "no such file"));
    }
    // SAFETY: loading a library runs its initialisers: the user allowed this plugin.
    let lib = unsafe { libloading::Library::new(library) }
        .map_err(|e| refuse(library, format!("cannot be loaded: {e}")))?;
    // The version first: nothing of a library of another version is called.
    // SAFETY: the symbol's type is the ABI's version function type.
    let version: VersionFn = unsafe { lib.get::<VersionFn>(VERSION_SYMBOL) }
        .map(|s| *s)
        .map_err(|_| {
            refuse(
                library,
                "has no symbol `decomp_plugin_abi_version`: not a decomp plugin, or one built \
                 before plugins declared their version (rebuild it against decomp-plugin)",
            )
        })?;
    // SAFETY: the version function takes nothing and returns a number (the ABI).
    let version = unsafe { version() };
    if version != ABI_VERSION {
        return Err(refuse(
            library,
            format!(
                "speaks plugin ABI version {version}; this decomp speaks version {ABI_VERSION} \
                 (nothing of the plugin was run)"
            ),
        ));
    }
    // SAFETY: the symbol's type is the ABI's constructor type.
    let create: CreateFn = unsafe { lib.get::<CreateFn>(CREATE_SYMBOL) }
        .map(|s| *s)
        .map_err(|_| {
            refuse(
                library,
                "has no symbol `decomp_plugin_create`: not a decomp plugin (see decomp-plugin)",
            )
        })?;
    // SAFETY: `config` is valid for its length during the call.
    let ptr = unsafe { create(config.as_ptr().cast(), config.len()) };
    if ptr.is_null() {
        return Err(refuse(library, "the constructor returned no table (null)"));
    }
    // SAFETY: a version-1 table, valid until destroyed.
    let t = unsafe { &*ptr };
    let table = Table {
        ptr,
        destroy: t.destroy,
    };
    let handle = Handle {
        table,
        _library: lib,
    };
    let bad = |m: String| refuse(library, m);
    // The library said version 1, so the table is laid out as version 1 and destroyed as such.
    if t.abi_version != ABI_VERSION {
        return Err(bad(format!(
            "its table says plugin ABI version {}, its library {ABI_VERSION}",
            t.abi_version
        )));
    }
    if handle.table.destroy.is_none() {
        return Err(bad("the table has no destroy function".into()));
    }
    // SAFETY: strings of the table are NUL-terminated or null (the ABI).
    if let Some(message) = unsafe { read_str(t.error) } {
        return Err(bad(format!("the constructor failed: {message}")));
    }
    if !t.error.is_null() {
        return Err(bad(
            "the constructor failed (its message is not UTF-8)".into()
        ));
    }
    let Some(eval) = t.eval else {
        return Err(bad("the table has no eval function".into()));
    };
    let dim = t.dim as usize;
    if dim != 2 && dim != 3 {
        return Err(bad(format!("dimension must be 2 or 3, got {dim}")));
    }
    if !(t.precision.is_finite() && t.precision > 0.0) {
        return Err(bad(format!(
            "precision must be finite and > 0, got {}",
            t.precision
        )));
    }
    if t.len == 0 || t.len > MAX_PRIMITIVES {
        return Err(bad(format!(
            "the set must have 1 to {MAX_PRIMITIVES} primitives, got {}",
            t.len
        )));
    }
    // SAFETY: as above.
    let plugin_name = unsafe { read_str(t.name) }
        .ok_or_else(|| bad("the set's name is null or not UTF-8".into()))?
        .to_string();
    if t.primitive_names.is_null() {
        return Err(bad("the primitive names are null".into()));
    }
    let len = t.len as usize;
    let s: Vec<f64> = (0..PLUGIN_SAMPLES)
        .map(|k| k as f64 / (PLUGIN_SAMPLES - 1) as f64)
        .collect();
    let mut raw = vec![0.0; 3 * PLUGIN_SAMPLES];
    let mut primitives = Vec::with_capacity(len);
    for i in 0..len {
        // SAFETY: `primitive_names` holds `len` pointers (the ABI).
        let name_ptr = unsafe { *t.primitive_names.add(i) };
        // SAFETY: as above.
        let pname = unsafe { read_str(name_ptr) }
            .ok_or_else(|| bad(format!("primitive {i}'s name is null or not UTF-8")))?
            .to_string();
        // SAFETY: `s` holds PLUGIN_SAMPLES times and `raw` room for 3 doubles each.
        let status = unsafe {
            eval(
                t.state,
                i as u64,
                s.as_ptr(),
                s.len() as u64,
                raw.as_mut_ptr(),
            )
        };
        if status != STATUS_OK {
            return Err(bad(format!(
                "evaluating primitive `{pname}` failed with status {status}"
            )));
        }
        if let Some(k) = raw.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!(
                "primitive `{pname}` is not finite at s = {}",
                s[k / 3]
            )));
        }
        let points: Vec<Vec3> = raw
            .chunks_exact(3)
            .map(|c| Vec3::new(c[0], c[1], c[2]))
            .collect();
        primitives.push((pname, points));
    }
    let set_name = if name.is_empty() {
        plugin_name
    } else {
        name.to_string()
    };
    let set = SampledSet::new(
        set_name,
        precision.unwrap_or(t.precision),
        dim,
        primitives,
        true,
    )
    .map_err(|e| bad(e.to_string()))?
    .with_mirror(mirror.unwrap_or(t.allows_mirror != 0));
    Ok(Box::new(PluginSet {
        set,
        _handle: handle,
    }))
}

impl PrimitiveSource for PluginSet {
    fn name(&self) -> &str {
        self.set.name()
    }
    fn precision(&self) -> f64 {
        self.set.precision()
    }
    fn len(&self) -> usize {
        self.set.len()
    }
    fn primitive_name(&self, index: usize) -> &str {
        self.set.primitive_name(index)
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        self.set.eval_into(index, s, out)
    }
    fn dim(&self) -> usize {
        self.set.dim()
    }
    fn allows_mirror(&self) -> bool {
        self.set.allows_mirror()
    }
}
