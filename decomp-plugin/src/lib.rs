//! # decomp-plugin
//!
//! The C ABI through which a shared library hands decomp a primitive set, and the exporter that
//! lets a Rust author write only a [`PrimitiveSource`] and one macro line.
//!
//! A plugin exports two symbols, [`VERSION_SYMBOL`] and [`CREATE_SYMBOL`]:
//!
//! ```c
//! uint32_t decomp_plugin_abi_version(void);
//! DecompPluginTable *decomp_plugin_create(const char *config, size_t config_len);
//! ```
//!
//! The host asks the version first and constructs nothing from a library of another version;
//! then the constructor returns a [`DecompPluginTable`] (version [`ABI_VERSION`]) or null, and
//! the host calls the table's `destroy` once when it is done with it. `include/decomp_plugin.h`
//! is the same ABI, with the same names, for authors in C, C++ or anything that speaks C (a test
//! holds its sizes and offsets against this crate's struct; `examples/plugin-c` is a plugin
//! written from the header alone).
//!
//! ```no_run
//! use decomp_core::{PrimitiveSource, Vec3};
//!
//! /// A set of one arc of height `config`.
//! struct Arc(f64);
//! impl PrimitiveSource for Arc {
//!     fn name(&self) -> &str { "arc" }
//!     fn precision(&self) -> f64 { 0.025 }
//!     fn len(&self) -> usize { 1 }
//!     fn primitive_name(&self, _: usize) -> &str { "arc" }
//!     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
//!         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, self.0 * 4.0 * s * (1.0 - s), 0.0); }
//!     }
//! }
//!
//! fn make(config: &str) -> Result<Arc, String> {
//!     Ok(Arc(if config.is_empty() { 0.3 } else { config.parse().map_err(|_| "a height")? }))
//! }
//! decomp_plugin::export_set!(make);
//! ```
//!
//! What the exporter guarantees: a panic in the author's code never crosses the boundary (it is
//! caught and returned as [`STATUS_PANIC`]); names are NUL-terminated UTF-8 that live as long as
//! the table; `eval` checks the index and buffers it is given.

use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use decomp_core::{PrimitiveSource, Vec3};

/// The ABI version this crate speaks; a table with another version is refused.
pub const ABI_VERSION: u32 = 1;
/// The symbol of a plugin's constructor ([`CreateFn`]).
pub const CREATE_SYMBOL: &[u8] = b"decomp_plugin_create\0";
/// The symbol of a plugin's version function ([`VersionFn`]), called before anything else.
pub const VERSION_SYMBOL: &[u8] = b"decomp_plugin_abi_version\0";
/// `eval` succeeded.
pub const STATUS_OK: i32 = 0;
/// `eval` was given a primitive index out of range.
pub const STATUS_BAD_INDEX: i32 = 1;
/// `eval` was given a null buffer.
pub const STATUS_NULL: i32 = 2;
/// The plugin's code panicked.
pub const STATUS_PANIC: i32 = 3;

/// Evaluates primitive `index` at `count` times `s` into `out` (3 `count` doubles, x y z per
/// time, z = 0 in 2D). Returns a status code.
pub type EvalFn = unsafe extern "C" fn(
    state: *const c_void,
    index: u64,
    s: *const f64,
    count: u64,
    out: *mut f64,
) -> i32;
/// Frees the table and everything it points to.
pub type DestroyFn = unsafe extern "C" fn(table: *mut DecompPluginTable);
/// The version function a plugin exports as [`VERSION_SYMBOL`]: returns the ABI version the
/// library speaks, runs no other code of the plugin's.
pub type VersionFn = unsafe extern "C" fn() -> u32;
/// The constructor a plugin exports as [`CREATE_SYMBOL`].
pub type CreateFn =
    unsafe extern "C" fn(config: *const c_char, config_len: usize) -> *mut DecompPluginTable;

/// What a plugin hands over: version 1 of the table. Every pointer stays valid until `destroy`.
#[repr(C)]
#[derive(Debug)]
pub struct DecompPluginTable {
    /// [`ABI_VERSION`]; first, so that a host can read it from any version.
    pub abi_version: u32,
    /// Dimension of the primitives, 2 or 3.
    pub dim: u32,
    /// The set's name, NUL-terminated UTF-8.
    pub name: *const c_char,
    /// Brush width as a fraction of the drawing area (Section II-B of the paper).
    pub precision: f64,
    /// Whether mirror images about the chord are members too (0 or 1).
    pub allows_mirror: u32,
    /// Number of primitives.
    pub len: u64,
    /// `len` primitive names, each NUL-terminated UTF-8.
    pub primitive_names: *const *const c_char,
    /// The plugin's own state, passed back to `eval`.
    pub state: *mut c_void,
    /// Evaluation.
    pub eval: Option<EvalFn>,
    /// Destruction.
    pub destroy: Option<DestroyFn>,
    /// If the constructor failed: a NUL-terminated message (everything else may be null).
    pub error: *const c_char,
}

/// Owns what a table built by [`create`] points to.
struct Owned {
    source: Box<dyn PrimitiveSource + Send + Sync>,
    _name: CString,
    _names: Vec<CString>,
    names: Vec<*const c_char>,
    _error: Option<CString>,
}

fn cstring(s: &str) -> CString {
    // A NUL inside a name ends it early rather than failing the whole set.
    CString::new(s.split('\0').next().unwrap_or("")).unwrap_or_default()
}

unsafe extern "C" fn eval_trampoline(
    state: *const c_void,
    index: u64,
    s: *const f64,
    count: u64,
    out: *mut f64,
) -> i32 {
    if state.is_null() || (count > 0 && (s.is_null() || out.is_null())) {
        return STATUS_NULL;
    }
    // SAFETY: `state` is the `Owned` this crate boxed in `create`, alive until `destroy`.
    let owned = unsafe { &*(state as *const Owned) };
    let Ok(index) = usize::try_from(index) else {
        return STATUS_BAD_INDEX;
    };
    if index >= owned.source.len() {
        return STATUS_BAD_INDEX;
    }
    let count = count as usize;
    let (s, out) = if count == 0 {
        (&[][..], &mut [][..])
    } else {
        // SAFETY: the host passes `count` times and room for 3 `count` doubles (the ABI).
        unsafe {
            (
                std::slice::from_raw_parts(s, count),
                std::slice::from_raw_parts_mut(out, 3 * count),
            )
        }
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let mut points = vec![Vec3::zeros(); count];
        owned.source.eval_into(index, s, &mut points);
        for (o, p) in out.chunks_exact_mut(3).zip(&points) {
            o.copy_from_slice(p.as_slice());
        }
    }));
    if result.is_ok() {
        STATUS_OK
    } else {
        STATUS_PANIC
    }
}

unsafe extern "C" fn destroy_trampoline(table: *mut DecompPluginTable) {
    if table.is_null() {
        return;
    }
    // SAFETY: `table` and its state were boxed by `create` and are freed once, here.
    unsafe {
        let table = Box::from_raw(table);
        if !table.state.is_null() {
            drop(Box::from_raw(table.state as *mut Owned));
        }
    }
}

fn table_of(owned: Box<Owned>, error: *const c_char) -> *mut DecompPluginTable {
    let source = &owned.source;
    let table = DecompPluginTable {
        abi_version: ABI_VERSION,
        dim: source.dim() as u32,
        name: owned._name.as_ptr(),
        precision: source.precision(),
        allows_mirror: u32::from(source.allows_mirror()),
        len: source.len() as u64,
        primitive_names: owned.names.as_ptr(),
        eval: Some(eval_trampoline),
        destroy: Some(destroy_trampoline),
        error,
        state: Box::into_raw(owned) as *mut c_void,
    };
    Box::into_raw(Box::new(table))
}

/// What the [`export_set!`] macro calls: runs `make(config)` with panics caught and returns the
/// table (with `error` set if `make` failed or panicked). Not for direct use.
///
/// # Safety
/// `config` points to `config_len` readable bytes, or is null with `config_len` 0.
#[doc(hidden)]
pub unsafe fn create<S, F>(
    config: *const c_char,
    config_len: usize,
    make: F,
) -> *mut DecompPluginTable
where
    S: PrimitiveSource + Send + Sync + 'static,
    F: FnOnce(&str) -> Result<S, String>,
{
    let bytes: &[u8] = if config.is_null() || config_len == 0 {
        &[]
    } else {
        // SAFETY: the caller's contract.
        unsafe { std::slice::from_raw_parts(config as *const u8, config_len) }
    };
    let made = match std::str::from_utf8(bytes) {
        Err(_) => Err("the config string is not UTF-8".to_string()),
        Ok(text) => catch_unwind(AssertUnwindSafe(|| make(text)))
            .unwrap_or_else(|_| Err("the plugin's constructor panicked".into())),
    };
    let failed = |message: String| {
        let error = cstring(&message);
        let owned = Box::new(Owned {
            source: Box::new(Empty),
            _name: cstring("failed"),
            _names: vec![],
            names: vec![],
            _error: Some(error),
        });
        let ptr = owned
            ._error
            .as_ref()
            .map_or(std::ptr::null(), |e| e.as_ptr());
        table_of(owned, ptr)
    };
    match made {
        Err(message) => failed(message),
        Ok(source) => {
            let named = catch_unwind(AssertUnwindSafe(|| {
                let names: Vec<CString> = (0..source.len())
                    .map(|i| cstring(source.primitive_name(i)))
                    .collect();
                (cstring(source.name()), names)
            }));
            let Ok((name, names)) = named else {
                return failed("the plugin panicked while naming its set".into());
            };
            let pointers = names.iter().map(|n| n.as_ptr()).collect();
            table_of(
                Box::new(Owned {
                    source: Box::new(source),
                    _name: name,
                    _names: names,
                    names: pointers,
                    _error: None,
                }),
                std::ptr::null(),
            )
        }
    }
}

/// An empty set standing in for one whose constructor failed.
struct Empty;
impl PrimitiveSource for Empty {
    fn name(&self) -> &str {
        "failed"
    }
    fn precision(&self) -> f64 {
        0.0
    }
    fn len(&self) -> usize {
        0
    }
    fn primitive_name(&self, _: usize) -> &str {
        ""
    }
    fn eval_into(&self, _: usize, _: &[f64], _: &mut [Vec3]) {}
}

/// Reads a NUL-terminated string of a table. `None` for null or non-UTF-8.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string.
pub unsafe fn read_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// Exports a primitive set from a plugin library: `export_set!(make)` with
/// `fn make(config: &str) -> Result<impl PrimitiveSource + Send + Sync + 'static, String>`
/// defines `decomp_plugin_abi_version` and `decomp_plugin_create`. The library's crate type must
/// include `cdylib`.
#[macro_export]
macro_rules! export_set {
    ($make:path) => {
        /// The plugin ABI version this library speaks.
        #[allow(unsafe_code)]
        #[unsafe(no_mangle)]
        pub extern "C" fn decomp_plugin_abi_version() -> u32 {
            $crate::ABI_VERSION
        }

        /// The plugin's constructor (decomp plugin ABI version 1).
        ///
        /// # Safety
        /// `config` points to `config_len` readable bytes, or is null with `config_len` 0.
        #[allow(unsafe_code)]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn decomp_plugin_create(
            config: *const ::std::ffi::c_char,
            config_len: usize,
        ) -> *mut $crate::DecompPluginTable {
            // SAFETY: forwarded from the host, which keeps the ABI's contract.
            unsafe { $crate::create(config, config_len, $make) }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Boom;
    impl PrimitiveSource for Boom {
        fn name(&self) -> &str {
            "boom"
        }
        fn precision(&self) -> f64 {
            0.1
        }
        fn len(&self) -> usize {
            1
        }
        fn primitive_name(&self, _: usize) -> &str {
            "b"
        }
        fn eval_into(&self, _: usize, _: &[f64], _: &mut [Vec3]) {
            panic!("evaluation panics");
        }
    }

    #[test]
    fn panics_become_status_codes_and_errors() {
        let quiet = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        // SAFETY: a null config of length 0 is allowed; the table is destroyed once.
        unsafe {
            let t = create(std::ptr::null(), 0, |_| Ok::<_, String>(Boom));
            let table = &*t;
            assert_eq!(
                (table.abi_version, table.len, table.dim),
                (ABI_VERSION, 1, 2)
            );
            assert!(table.error.is_null());
            assert_eq!(read_str(table.name), Some("boom"));
            assert_eq!(read_str(*table.primitive_names), Some("b"));
            let eval = table.eval.unwrap();
            let s = [0.5];
            let mut out = [0.0; 3];
            assert_eq!(
                eval(table.state, 0, s.as_ptr(), 1, out.as_mut_ptr()),
                STATUS_PANIC
            );
            assert_eq!(
                eval(table.state, 7, s.as_ptr(), 1, out.as_mut_ptr()),
                STATUS_BAD_INDEX
            );
            assert_eq!(
                eval(table.state, 0, std::ptr::null(), 1, out.as_mut_ptr()),
                STATUS_NULL
            );
            (table.destroy.unwrap())(t);

            let t = create(std::ptr::null(), 0, |_| -> Result<Boom, String> {
                panic!("no")
            });
            assert_eq!(
                read_str((*t).error),
                Some("the plugin's constructor panicked")
            );
            ((*t).destroy.unwrap())(t);
            let config = "bad";
            let t = create(
                config.as_ptr().cast(),
                config.len(),
                |c| -> Result<Boom, String> { Err(format!("cannot use `{c}`")) },
            );
            assert_eq!(read_str((*t).error), Some("cannot use `bad`"));
            ((*t).destroy.unwrap())(t);
        }
        std::panic::set_hook(quiet);
    }
}
