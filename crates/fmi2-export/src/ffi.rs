//! The C side of every export: pointers checked and turned into slices and strings, then one
//! call on the instance inside the guard. The macro `export_fmi2!` forwards to these.
//!
//! # Safety
//!
//! Every function here is `unsafe` with one contract: the caller keeps the FMI 2.0 standard's
//! rules for the arguments. A component is NULL or a live pointer from `fmi2Instantiate` of this
//! model, used by one thread at a time; an array argument is NULL or holds its stated number of
//! elements; a string argument is NULL or NUL-terminated. Everything else (NULL, misaligned
//! arrays, foreign FMU states, values, call order) is checked.

use crate::c_types::*;
use crate::error::CallError;
use crate::instance::{CallResult, Instance};
use crate::logger::Logger;
use crate::model::Model;
use crate::state::Function;
use crate::status::Status;
use crate::variables::Kind;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// The instance behind a component.
unsafe fn instance<'a, M: Model>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    // SAFETY: a non-NULL component is a live instance of M used by this thread only (contract).
    unsafe { c.cast::<Instance<M>>().as_mut() }
}

/// The guard of every export with an instance: no panic crosses the C boundary.
fn guarded<M: Model>(
    instance: Option<&mut Instance<M>>,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> CallResult<M>,
) -> Fmi2Status {
    let Some(instance) = instance else {
        return Status::Error.code();
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| instance.call(function, body)));
    outcome.unwrap_or_else(|payload| instance.panicked(function, payload)).code()
}

/// `n` elements at `ptr`; NULL is allowed only for none.
unsafe fn slice<'a, T, E>(ptr: *const T, n: usize, argument: &'static str) -> Result<&'a [T], CallError<E>> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(CallError::NullPointer { argument });
    }
    if !ptr.is_aligned() {
        return Err(CallError::Misaligned { argument });
    }
    // SAFETY: non-NULL and aligned; the array holds n elements (contract).
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// `n` writable elements at `ptr`; NULL is allowed only for none.
unsafe fn slice_mut<'a, T, E>(ptr: *mut T, n: usize, argument: &'static str) -> Result<&'a mut [T], CallError<E>> {
    // SAFETY: the same contract as for reading; the importer gives the array for writing.
    let elements = unsafe { slice(ptr.cast_const(), n, argument) }?;
    // SAFETY: the elements were given as writable and nothing else refers to them during the call.
    Ok(unsafe { std::slice::from_raw_parts_mut(elements.as_ptr().cast_mut(), elements.len()) })
}

/// The single value an output argument points to.
unsafe fn out<'a, T, E>(ptr: *mut T, argument: &'static str) -> Result<&'a mut T, CallError<E>> {
    // SAFETY: an output argument points to one writable element (contract).
    unsafe { slice_mut(ptr, 1, argument) }.map(|s| &mut s[0])
}

unsafe fn c_str<'a>(s: Fmi2String) -> Option<&'a CStr> {
    // SAFETY: a non-NULL string argument is NUL-terminated (contract).
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) })
}

pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// See the module documentation.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    _resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let created = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: functions is NULL or the importer's callback struct (contract); without a
        // logger there is no one to tell why, so NULL is returned silently.
        let functions = unsafe { functions.as_ref() }?;
        let callback = functions.logger?;
        // SAFETY: string arguments (contract).
        let (name, guid) = unsafe { (c_str(instance_name), c_str(guid)) };
        let logger = Logger::new(callback, functions.component_environment, name.unwrap_or_default(), logging_on != 0);
        Instance::<M>::instantiate(logger, name, fmu_type, guid)
    }));
    created.ok().flatten().map_or(ptr::null_mut(), |instance| Box::into_raw(instance).cast())
}

/// # Safety
/// See the module documentation; `c` is not used after this call.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: c is a live instance from fmi2Instantiate, given back for good (contract).
    let mut instance = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
    let _ = catch_unwind(AssertUnwindSafe(move || {
        instance.call(Function::FreeInstance, |_| Ok(Status::Ok));
        drop(instance);
    }));
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetDebugLogging, |i| {
        // SAFETY: categories[] holds n strings (contract).
        let pointers = unsafe { slice(categories, n, "categories[]") }?;
        // SAFETY: each element is a string argument (contract).
        let names: Option<Vec<&CStr>> = pointers.iter().map(|&p| unsafe { c_str(p) }).collect();
        let names = names.ok_or(CallError::NullPointer { argument: "an element of categories[]" })?;
        i.set_debug_logging(logging_on != 0, &names)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    let stop = (stop_time_defined != 0).then_some(stop_time);
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetupExperiment, |i| i.setup_experiment(start_time, stop))
}

macro_rules! without_arguments {
    ($($name:ident => $function:ident, $method:ident;)*) => {$(
        /// # Safety
        /// See the module documentation.
        pub unsafe fn $name<M: Model>(c: Fmi2Component) -> Fmi2Status {
            // SAFETY: forwarded contract.
            let instance = unsafe { instance::<M>(c) };
            guarded(instance, Function::$function, Instance::$method)
        }
    )*};
}

without_arguments! {
    enter_initialization_mode => EnterInitializationMode, enter_initialization_mode;
    exit_initialization_mode => ExitInitializationMode, exit_initialization_mode;
    terminate => Terminate, terminate;
    reset => Reset, reset;
    cancel_step => CancelStep, cancel_step;
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_real<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *mut f64) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::GetReal, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?) };
        i.get_each(Kind::Real, vrs, values, M::get_real)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_integer<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *mut c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::GetInteger, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?) };
        i.get_each(Kind::Integer, vrs, values, M::get_integer)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *mut c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::GetBoolean, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?) };
        i.get_each(Kind::Boolean, vrs, values, |m, var| m.get_boolean(var).map(c_int::from))
    })
}

/// # Safety
/// See the module documentation. A returned string is valid until the next call on `c`.
pub unsafe fn get_string<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *mut Fmi2String) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::GetString, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?) };
        i.get_each(Kind::String, vrs, values, |m, var| m.get_string(var).map(CStr::as_ptr))
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_real<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *const f64) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetReal, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice(value, n, "value[]")?) };
        i.set_real(vrs, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_integer<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *const c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetInteger, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice(value, n, "value[]")?) };
        i.set_integer(vrs, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_boolean<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *const c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetBoolean, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice(value, n, "value[]")?) };
        i.set_boolean(vrs, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_string<M: Model>(c: Fmi2Component, vr: *const u32, n: usize, value: *const Fmi2String) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetString, |i| {
        // SAFETY: vr[] and value[] hold n elements (contract).
        let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice(value, n, "value[]")?) };
        i.set_each(Kind::String, vrs, values, |model, v, p| {
            // SAFETY: each element is a string argument (contract).
            let s = unsafe { c_str(p) }.ok_or(CallError::NullPointer { argument: "an element of value[]" })?;
            model.set_string(v.var, s).map_err(CallError::Model)
        })
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::GetFmuState, |i| {
        // SAFETY: an output argument (contract).
        let state = unsafe { out(state, "FMUstate") }?;
        *state = i.get_fmu_state(*state)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contract; the state handle is looked up, never followed.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetFmuState, |i| i.set_fmu_state(state))
}

/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::FreeFmuState, |i| {
        // SAFETY: an output argument (contract).
        let state = unsafe { out(state, "FMUstate") }?;
        i.free_fmu_state(*state)?;
        *state = ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SerializedFmuStateSize, |i| {
        // SAFETY: an output argument (contract).
        let size = unsafe { out(size, "size") }?;
        *size = i.serialized_fmu_state_size(state)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    serialized: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SerializeFmuState, |i| {
        // SAFETY: serializedState[] holds size bytes (contract).
        let buffer = unsafe { slice_mut(serialized.cast::<u8>(), size, "serializedState[]") }?;
        i.serialize_fmu_state(state, buffer)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn de_serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    serialized: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::DeSerializeFmuState, |i| {
        // SAFETY: serializedState[] holds size bytes; FMUstate is an output argument (contract).
        let (bytes, state) =
            unsafe { (slice(serialized.cast::<u8>(), size, "serializedState[]")?, out(state, "FMUstate")?) };
        *state = i.deserialize_fmu_state(bytes, *state)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_directional_derivative<M: Model>(
    c: Fmi2Component,
    _unknowns: *const u32,
    _n_unknowns: usize,
    _knowns: *const u32,
    _n_knowns: usize,
    _delta_knowns: *const f64,
    _delta_unknowns: *mut f64,
) -> Fmi2Status {
    // SAFETY: forwarded contract; no array is read.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::GetDirectionalDerivative, Instance::get_directional_derivative)
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    order: *const c_int,
    value: *const f64,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::SetRealInputDerivatives, |i| {
        // SAFETY: vr[], order[] and value[] hold n elements (contract).
        let (vrs, orders, values) =
            unsafe { (slice(vr, n, "vr[]")?, slice(order, n, "order[]")?, slice(value, n, "value[]")?) };
        i.set_real_input_derivatives(vrs, orders, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    order: *const c_int,
    value: *mut f64,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::GetRealOutputDerivatives, |i| {
        // SAFETY: vr[], order[] and value[] hold n elements (contract).
        let (vrs, orders, values) =
            unsafe { (slice(vr, n, "vr[]")?, slice(order, n, "order[]")?, slice_mut(value, n, "value[]")?) };
        i.get_real_output_derivatives(vrs, orders, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, Function::DoStep, |i| i.do_step(current_communication_point, communication_step_size))
}

/// One `fmi2Get*Status`: checks the output pointer, then asks the instance.
unsafe fn status<M: Model, T>(
    c: Fmi2Component,
    function: Function,
    value: *mut T,
    ask: impl FnOnce(&mut Instance<M>, &mut T) -> CallResult<M>,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let instance = unsafe { instance::<M>(c) };
    guarded(instance, function, |i| {
        // SAFETY: an output argument (contract).
        let value = unsafe { out(value, "value") }?;
        ask(i, value)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_status<M: Model>(c: Fmi2Component, _kind: c_int, value: *mut c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status::<M, _>(c, Function::GetStatus, value, |_, _| Ok(Status::Discard)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_real_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut f64) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status::<M, _>(c, Function::GetRealStatus, value, |i, v| i.real_status(kind, v)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_integer_status<M: Model>(c: Fmi2Component, _kind: c_int, value: *mut c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status::<M, _>(c, Function::GetIntegerStatus, value, |_, _| Ok(Status::Discard)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut c_int) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status::<M, _>(c, Function::GetBooleanStatus, value, |i, v| i.boolean_status(kind, v)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_string_status<M: Model>(c: Fmi2Component, _kind: c_int, value: *mut Fmi2String) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { status::<M, _>(c, Function::GetStringStatus, value, |_, _| Ok(Status::Discard)) }
}
