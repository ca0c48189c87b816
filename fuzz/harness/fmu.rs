//! The FMU under test, linked (so that libFuzzer sees its code): its exported functions, its
//! variables as the generated table gives them, and an instance whose logger records messages.

use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};

pub use fmi2_export::c_types::{Fmi2CallbackFunctions as Callbacks, Fmi2CallbackLogger};
pub use fmi2_export::{Causality, Kind};
pub use SuspendedScreen::fmi2 as f;
use SuspendedScreen::variables::DESCRIPTION;

pub type Component = *mut c_void;
pub type Status = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

pub fn guid() -> &'static str {
    DESCRIPTION.guid
}

/// One variable of the model, as the harness needs it.
#[derive(Clone, Copy, Debug)]
pub struct Var {
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    /// A tunable parameter: settable after initialization too, where the model may refuse it.
    pub tunable: bool,
    pub start: f64,
    pub min: f64,
    pub max: f64,
}

pub fn variables() -> Vec<Var> {
    DESCRIPTION
        .variables
        .iter()
        .map(|v| {
            let start = match v.start {
                fmi2_export::Start::Real(x) => x,
                fmi2_export::Start::Integer(i) => f64::from(i),
                fmi2_export::Start::Boolean(b) => f64::from(u8::from(b)),
                _ => 0.0,
            };
            let (name, vr, kind, causality, tunable) = (v.name, v.vr, v.kind, v.causality, v.is_tunable());
            Var { name, vr, kind, causality, tunable, start, min: v.min, max: v.max }
        })
        .collect()
}

/// A message the FMU logged: its status and its text.
pub type Message = (Status, String);

#[derive(Default)]
struct Log(RefCell<Vec<Message>>);

/// `fmi2CallbackLogger` is C-variadic, which stable Rust cannot define; the FMU passes its
/// message as the one argument of the format "%s", which on x86-64 System V arrives in the
/// register of a sixth fixed pointer argument.
unsafe extern "C" fn record(
    env: *mut c_void,
    _: *const c_char,
    status: Status,
    _: *const c_char,
    format: *const c_char,
    text: *const c_char,
) {
    // SAFETY: the environment is the Log of the instance; the strings live for the call.
    let (log, format) = unsafe { (&*env.cast::<Log>(), CStr::from_ptr(format)) };
    let text = if format == c"%s" && !text.is_null() {
        // SAFETY: "%s" says that the argument is a NUL-terminated string.
        unsafe { CStr::from_ptr(text) }.to_string_lossy().into_owned()
    } else {
        format!("<format {:?}>", format)
    };
    log.0.borrow_mut().push((status, text));
}

#[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
compile_error!("the recording logger relies on the x86-64 System V calling convention");

fn logger() -> Fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, *const c_char);
    // SAFETY: see `record`; both are C functions of pointer-class and int arguments.
    unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(record) }
}

/// An instance of the FMU with its logger; freed on drop.
pub struct Instance {
    pub c: Component,
    log: Box<Log>,
    _callbacks: Box<Callbacks>,
}

impl Instance {
    /// `fmi2Instantiate` for Co-Simulation; `None` when the FMU returns NULL.
    pub fn new(name: &str, guid: &str, logging_on: bool) -> Option<Instance> {
        let log = Box::<Log>::default();
        let callbacks = Box::new(Callbacks {
            logger: Some(logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: (&*log as *const Log).cast_mut().cast(),
        });
        let (name, guid) = (CString::new(name).ok()?, CString::new(guid).ok()?);
        // SAFETY: valid strings, and callbacks that outlive the instance.
        let c = unsafe {
            f::fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                c_int::from(logging_on),
            )
        };
        (!c.is_null()).then_some(Instance { c, log, _callbacks: callbacks })
    }

    /// The messages logged since the last call of this function.
    pub fn take_messages(&self) -> Vec<Message> {
        std::mem::take(&mut *self.log.0.borrow_mut())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used after this.
        unsafe { f::fmi2FreeInstance(self.c) }
    }
}
