//! A plugin written against the raw ABI that breaks it in the way its config string names, so
//! that the loader's refusals can be tested: `version` (a table that says ABI version 99), `null` (no table),
//! `error` (the constructor fails), `no-eval`, `nan` (non-finite samples), `status` (eval fails),
//! `unanchored` (a primitive that does not end at (1, 0)), `utf8` (a name that is not UTF-8),
//! `zero` (no primitives). Anything else gives a valid set of one straight line.

use std::ffi::{c_char, c_void};

use decomp_plugin::{ABI_VERSION, DecompPluginTable, STATUS_OK, STATUS_PANIC};

static SET_NAME: &[u8] = b"faulty\0";
static LINE: &[u8] = b"line\0";
static NOT_UTF8: &[u8] = b"\xff\xfe\0";
static FAILED: &[u8] = b"asked to fail\0";

struct Names([*const c_char; 1]);
// SAFETY: the pointers are to immutable statics.
unsafe impl Sync for Names {}
static GOOD_NAMES: Names = Names([LINE.as_ptr() as *const c_char]);
static BAD_NAMES: Names = Names([NOT_UTF8.as_ptr() as *const c_char]);

/// Which fault the table carries, kept in its state.
#[derive(Clone, Copy, PartialEq)]
enum Fault {
    None,
    Nan,
    Status,
    Unanchored,
}

unsafe extern "C" fn eval(
    state: *const c_void,
    _index: u64,
    s: *const f64,
    count: u64,
    out: *mut f64,
) -> i32 {
    // SAFETY: `state` is the boxed Fault of `decomp_plugin_create`; buffers follow the ABI.
    let fault = unsafe { *(state as *const Fault) };
    if fault == Fault::Status {
        return STATUS_PANIC;
    }
    for k in 0..count as usize {
        // SAFETY: the ABI: `count` times in, 3 `count` doubles out.
        unsafe {
            let t = *s.add(k);
            let x = match fault {
                Fault::Nan if k == 3 => f64::NAN,
                Fault::Unanchored => 0.9 * t,
                _ => t,
            };
            *out.add(3 * k) = x;
            *out.add(3 * k + 1) = 0.0;
            *out.add(3 * k + 2) = 0.0;
        }
    }
    STATUS_OK
}

unsafe extern "C" fn destroy(table: *mut DecompPluginTable) {
    // SAFETY: both were boxed by `decomp_plugin_create` and are freed once.
    unsafe {
        let table = Box::from_raw(table);
        drop(Box::from_raw(table.state as *mut Fault));
    }
}

/// The ABI version the library speaks (its tables may still say otherwise: `version`).
#[unsafe(no_mangle)]
pub extern "C" fn decomp_plugin_abi_version() -> u32 {
    ABI_VERSION
}

/// The constructor (ABI version 1, or the fault asked for).
///
/// # Safety
/// `config` points to `config_len` readable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decomp_plugin_create(
    config: *const c_char,
    config_len: usize,
) -> *mut DecompPluginTable {
    // SAFETY: the caller's contract.
    let config = unsafe { std::slice::from_raw_parts(config as *const u8, config_len) };
    let fault = match config {
        b"nan" => Fault::Nan,
        b"status" => Fault::Status,
        b"unanchored" => Fault::Unanchored,
        _ => Fault::None,
    };
    if config == b"null" {
        return std::ptr::null_mut();
    }
    let table = DecompPluginTable {
        abi_version: if config == b"version" {
            99
        } else {
            ABI_VERSION
        },
        dim: 2,
        name: SET_NAME.as_ptr() as *const c_char,
        precision: 0.05,
        allows_mirror: 0,
        len: if config == b"zero" { 0 } else { 1 },
        primitive_names: if config == b"utf8" {
            BAD_NAMES.0.as_ptr()
        } else {
            GOOD_NAMES.0.as_ptr()
        },
        state: Box::into_raw(Box::new(fault)) as *mut c_void,
        eval: if config == b"no-eval" {
            None
        } else {
            Some(eval)
        },
        destroy: Some(destroy),
        error: if config == b"error" {
            FAILED.as_ptr() as *const c_char
        } else {
            std::ptr::null()
        },
    };
    Box::into_raw(Box::new(table))
}
