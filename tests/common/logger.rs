//! A logger callback that records each message with its instance, status and category.
//!
//! `fmi2CallbackLogger` is C-variadic, which stable Rust cannot define. The FMU under test
//! passes its message as the one argument of the format "%s", so the callback here takes that
//! argument as a sixth fixed parameter: on x86-64 System V a variadic caller fills the same
//! registers for these six pointer-class arguments, and under the Windows x64 convention it
//! passes them where a fixed-argument caller does (four registers, then the stack). The
//! recorded format lets tests check that messages travel as data.

use super::api::{LoggerFn, Status, Str};
use std::ffi::{c_void, CStr};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

#[cfg(not(all(target_arch = "x86_64", any(target_os = "linux", target_os = "windows"))))]
compile_error!("the test logger relies on the x86-64 System V or Windows x64 calling convention");

#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub format: String,
    pub text: String,
}

/// The messages of one instance (its component environment).
#[derive(Default)]
pub struct Log(pub Mutex<Vec<Message>>);

fn text(s: Str) -> String {
    if s.is_null() {
        return "<NULL>".into();
    }
    // SAFETY: the FMU passes NUL-terminated strings that live for the call.
    unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
}

unsafe extern "C" fn record(
    environment: *mut c_void,
    instance: Str,
    status: Status,
    category: Str,
    format: Str,
    argument: Str,
) {
    // SAFETY: the environment is the Log the instance was created with; it outlives the instance.
    let log = unsafe { &*environment.cast::<Log>() };
    let format = text(format);
    // Only "%s" says what the sixth argument is; anything else is recorded unread.
    let message = if format == "%s" { text(argument) } else { String::new() };
    let message = Message { instance: text(instance), status, category: text(category), format, text: message };
    log.0.lock().unwrap().push(message);
}

/// Counts the messages into the `AtomicUsize` of the environment, without allocating.
unsafe extern "C" fn count(environment: *mut c_void, _: Str, _: Status, _: Str, _: Str, _: Str) {
    // SAFETY: the environment is an AtomicUsize that outlives the instance.
    unsafe { &*environment.cast::<AtomicUsize>() }.fetch_add(1, Ordering::Relaxed);
}

type Fixed = unsafe extern "C" fn(*mut c_void, Str, Status, Str, Str, Str);

fn as_logger(f: Fixed) -> LoggerFn {
    // SAFETY: see the module documentation; both types are C functions of pointer-class arguments.
    unsafe { std::mem::transmute::<Fixed, LoggerFn>(f) }
}

/// The callback that records into a [`Log`], typed as the variadic logger of the C API.
pub fn callback() -> LoggerFn {
    as_logger(record)
}

/// The callback that counts into an `AtomicUsize`.
pub fn counter() -> LoggerFn {
    as_logger(count)
}
