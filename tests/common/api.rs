//! The FMI 2.0 C API as the standard's headers declare it, resolved from a loaded library.

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Status = c_int;
pub type Str = *const c_char;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

pub const MODEL_EXCHANGE: c_int = 0;
pub const CO_SIMULATION: c_int = 1;

pub const DO_STEP_STATUS: c_int = 0;
pub const PENDING_STATUS: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

/// `fmi2CallbackLogger` is variadic in C; see `logger` for how it is received.
pub type LoggerFn = unsafe extern "C" fn(*mut c_void, Str, Status, Str, Str, ...);

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub component_environment: *mut c_void,
}

macro_rules! api {
    ($($name:ident: fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The 34 functions, by their C names.
        pub struct Api {
            $(pub $name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        /// The C names of the functions, for the symbol-table test.
        pub const FUNCTIONS: &[&str] = &[$(stringify!($name)),*];

        impl Api {
            pub fn resolve(library: &libloading::Library) -> Api {
                Api {$(
                    // SAFETY: the symbol is declared with the type of the FMI 2.0 header.
                    $name: *unsafe { library.get(concat!(stringify!($name), "\0").as_bytes()) }
                        .unwrap_or_else(|e| panic!("{} is not exported: {e}", stringify!($name))),
                )*}
            }
        }
    };
}

api! {
    fmi2GetTypesPlatform: fn() -> Str;
    fmi2GetVersion: fn() -> Str;
    fmi2SetDebugLogging: fn(Component, c_int, usize, *const Str) -> Status;
    fmi2Instantiate: fn(Str, c_int, Str, Str, *const CallbackFunctions, c_int, c_int) -> Component;
    fmi2FreeInstance: fn(Component);
    fmi2SetupExperiment: fn(Component, c_int, f64, f64, c_int, f64) -> Status;
    fmi2EnterInitializationMode: fn(Component) -> Status;
    fmi2ExitInitializationMode: fn(Component) -> Status;
    fmi2Terminate: fn(Component) -> Status;
    fmi2Reset: fn(Component) -> Status;
    fmi2GetReal: fn(Component, *const c_uint, usize, *mut f64) -> Status;
    fmi2GetInteger: fn(Component, *const c_uint, usize, *mut c_int) -> Status;
    fmi2GetBoolean: fn(Component, *const c_uint, usize, *mut c_int) -> Status;
    fmi2GetString: fn(Component, *const c_uint, usize, *mut Str) -> Status;
    fmi2SetReal: fn(Component, *const c_uint, usize, *const f64) -> Status;
    fmi2SetInteger: fn(Component, *const c_uint, usize, *const c_int) -> Status;
    fmi2SetBoolean: fn(Component, *const c_uint, usize, *const c_int) -> Status;
    fmi2SetString: fn(Component, *const c_uint, usize, *const Str) -> Status;
    fmi2GetFMUstate: fn(Component, *mut FmuState) -> Status;
    fmi2SetFMUstate: fn(Component, FmuState) -> Status;
    fmi2FreeFMUstate: fn(Component, *mut FmuState) -> Status;
    fmi2SerializedFMUstateSize: fn(Component, FmuState, *mut usize) -> Status;
    fmi2SerializeFMUstate: fn(Component, FmuState, *mut c_char, usize) -> Status;
    fmi2DeSerializeFMUstate: fn(Component, *const c_char, usize, *mut FmuState) -> Status;
    fmi2GetDirectionalDerivative: fn(Component, *const c_uint, usize, *const c_uint, usize, *const f64, *mut f64) -> Status;
    fmi2SetRealInputDerivatives: fn(Component, *const c_uint, usize, *const c_int, *const f64) -> Status;
    fmi2GetRealOutputDerivatives: fn(Component, *const c_uint, usize, *const c_int, *mut f64) -> Status;
    fmi2DoStep: fn(Component, f64, f64, c_int) -> Status;
    fmi2CancelStep: fn(Component) -> Status;
    fmi2GetStatus: fn(Component, c_int, *mut Status) -> Status;
    fmi2GetRealStatus: fn(Component, c_int, *mut f64) -> Status;
    fmi2GetIntegerStatus: fn(Component, c_int, *mut c_int) -> Status;
    fmi2GetBooleanStatus: fn(Component, c_int, *mut c_int) -> Status;
    fmi2GetStringStatus: fn(Component, c_int, *mut Str) -> Status;
}
