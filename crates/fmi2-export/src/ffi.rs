//! The C side of every export: pointers checked and turned into slices and strings, then one
//! call on the instance. `export_fmi2!` wraps each of these in a guard ([`guarded`] for the
//! functions of an instance, [`unwinding_stops`] for `fmi2Instantiate` and `fmi2FreeInstance`),
//! so no panic crosses the C boundary and no export can leave the guard out: a function of an
//! instance receives the instance from the guard only.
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
use crate::instance::CallResult;
pub use crate::instance::Instance;
use crate::logger::Logger;
use crate::slave::Slave;
use crate::state::Function;
use crate::status::Status;
use crate::variables::{Kind, Variable};
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// The guard of every export with an instance: the call runs through the state table and
/// inside `catch_unwind`; a panic leaves the instance fatal and is logged with the function.
///
/// # Safety
/// See the module documentation.
pub unsafe fn guarded<M: Slave>(
    c: Fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> CallResult<M>,
) -> Fmi2Status {
    // SAFETY: a non-NULL component is a live instance of M used by this thread only (contract).
    let Some(instance) = (unsafe { c.cast::<Instance<M>>().as_mut() }) else {
        return Status::Error.code();
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| instance.call(function, body)));
    outcome.unwrap_or_else(|payload| instance.panicked(function, payload)).code()
}

/// The guard of the exports without an instance to tell: a panic gives `fallback`.
pub fn unwinding_stops<T>(fallback: T, body: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(fallback)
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
pub unsafe fn instantiate<M: Slave>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    _resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    // SAFETY: functions is NULL or the importer's callback struct (contract); without a
    // logger there is no one to tell why, so NULL is returned silently.
    let Some(callback) = unsafe { functions.as_ref() }.and_then(|f| f.logger.map(|l| (l, f.component_environment)))
    else {
        return ptr::null_mut();
    };
    // SAFETY: string arguments (contract).
    let (name, guid) = unsafe { (c_str(instance_name), c_str(guid)) };
    let logger = Logger::new(callback.0, callback.1, name.unwrap_or_default(), logging_on != 0);
    Instance::<M>::instantiate(logger, name, fmu_type, guid).map_or(ptr::null_mut(), |i| Box::into_raw(i).cast())
}

/// # Safety
/// See the module documentation; `c` is not used after this call.
pub unsafe fn free_instance<M: Slave>(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: c is a live instance from fmi2Instantiate, given back for good (contract).
    let mut instance = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
    instance.call(Function::FreeInstance, |_| Ok(Status::Ok));
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Slave>(
    i: &mut Instance<M>,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> CallResult<M> {
    // SAFETY: categories[] holds n strings (contract).
    let pointers = unsafe { slice(categories, n, "categories[]") }?;
    // SAFETY: each element is a string argument (contract).
    let names: Option<Vec<&CStr>> = pointers.iter().map(|&p| unsafe { c_str(p) }).collect();
    let names = names.ok_or(CallError::NullPointer { argument: "an element of categories[]" })?;
    i.set_debug_logging(logging_on != 0, &names)
}

pub fn setup_experiment<M: Slave>(
    i: &mut Instance<M>,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> CallResult<M> {
    i.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
}

/// `fmi2Get*`: reads each variable of `vr[]` into `value[]` with `get`.
unsafe fn get<M: Slave, T>(
    i: &mut Instance<M>,
    kind: Kind,
    get: impl Fn(&mut M, M::Var) -> Result<T, M::Error>,
    (vr, n, value): (*const u32, usize, *mut T),
) -> CallResult<M> {
    // SAFETY: vr[] and value[] hold n elements (contract).
    let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?) };
    i.get_each(kind, vrs, values, get)
}

/// `fmi2Set*`: sets each variable of `vr[]` from `value[]` with `set`.
unsafe fn set<M: Slave, T>(
    i: &mut Instance<M>,
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> CallResult<M>,
    (vr, n, value): (*const u32, usize, *const T),
) -> CallResult<M> {
    // SAFETY: vr[] and value[] hold n elements (contract).
    let (vrs, values) = unsafe { (slice(vr, n, "vr[]")?, slice(value, n, "value[]")?) };
    set(i, vrs, values)
}

/// The `fmi2Get*` and `fmi2Set*` of one type each: the arrays checked, then `get` or `set`.
macro_rules! arrays {
    ($($name:ident($value:ty) => $call:ident($($how:expr),*);)*) => {$(
        /// # Safety
        /// See the module documentation; a string given out stays valid until the next call.
        pub unsafe fn $name<M: Slave>(i: &mut Instance<M>, vr: *const u32, n: usize, value: $value) -> CallResult<M> {
            // SAFETY: forwarded contract.
            unsafe { $call(i, $($how,)* (vr, n, value)) }
        }
    )*};
}

arrays! {
    get_real(*mut f64) => get(Kind::Real, M::get_real);
    get_integer(*mut c_int) => get(Kind::Integer, M::get_integer);
    get_boolean(*mut c_int) => get(Kind::Boolean, |m: &mut M, var| m.get_boolean(var).map(c_int::from));
    get_string(*mut Fmi2String) => get(Kind::String, |m: &mut M, var| m.get_string(var).map(CStr::as_ptr));
    set_real(*const f64) => set(Instance::set_real);
    set_integer(*const c_int) => set(Instance::set_integer);
    set_boolean(*const c_int) => set(Instance::set_boolean);
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_string<M: Slave>(
    i: &mut Instance<M>,
    vr: *const u32,
    n: usize,
    value: *const Fmi2String,
) -> CallResult<M> {
    let set_one = |model: &mut M, v: &Variable<M::Var>, p: Fmi2String| {
        // SAFETY: each element is a string argument (contract).
        let s = unsafe { c_str(p) }.ok_or(CallError::NullPointer { argument: "an element of value[]" })?;
        model.set_string(v.var, s).map_err(CallError::Model)
    };
    // SAFETY: forwarded contract.
    unsafe { set(i, |i, vrs, values| i.set_each(Kind::String, vrs, values, set_one), (vr, n, value)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: Slave>(i: &mut Instance<M>, state: *mut Fmi2FmuState) -> CallResult<M> {
    // SAFETY: an output argument (contract).
    let state = unsafe { out(state, "FMUstate") }?;
    *state = i.get_fmu_state(*state)?;
    Ok(Status::Ok)
}

/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: Slave>(i: &mut Instance<M>, state: *mut Fmi2FmuState) -> CallResult<M> {
    // SAFETY: an output argument (contract).
    let state = unsafe { out(state, "FMUstate") }?;
    i.free_fmu_state(*state)?;
    *state = ptr::null_mut();
    Ok(Status::Ok)
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: Slave>(
    i: &mut Instance<M>,
    state: Fmi2FmuState,
    size: *mut usize,
) -> CallResult<M> {
    // SAFETY: an output argument (contract).
    let size = unsafe { out(size, "size") }?;
    *size = i.serialized_fmu_state_size(state)?;
    Ok(Status::Ok)
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: Slave>(
    i: &mut Instance<M>,
    state: Fmi2FmuState,
    serialized: *mut Fmi2Byte,
    size: usize,
) -> CallResult<M> {
    // SAFETY: serializedState[] holds size bytes (contract).
    let buffer = unsafe { slice_mut(serialized.cast::<u8>(), size, "serializedState[]") }?;
    i.serialize_fmu_state(state, buffer)
}

/// # Safety
/// See the module documentation.
pub unsafe fn de_serialize_fmu_state<M: Slave>(
    i: &mut Instance<M>,
    serialized: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> CallResult<M> {
    // SAFETY: serializedState[] holds size bytes; FMUstate is an output argument (contract).
    let (bytes, state) =
        unsafe { (slice(serialized.cast::<u8>(), size, "serializedState[]")?, out(state, "FMUstate")?) };
    *state = i.deserialize_fmu_state(bytes, *state)?;
    Ok(Status::Ok)
}

/// No array is read: the call is refused.
pub fn get_directional_derivative<M: Slave>(
    i: &mut Instance<M>,
    _unknowns: *const u32,
    _n_unknowns: usize,
    _knowns: *const u32,
    _n_knowns: usize,
    _delta_knowns: *const f64,
    _delta_unknowns: *mut f64,
) -> CallResult<M> {
    i.get_directional_derivative()
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_real_input_derivatives<M: Slave>(
    i: &mut Instance<M>,
    vr: *const u32,
    n: usize,
    order: *const c_int,
    value: *const f64,
) -> CallResult<M> {
    // SAFETY: vr[], order[] and value[] hold n elements (contract).
    let (vrs, orders, values) =
        unsafe { (slice(vr, n, "vr[]")?, slice(order, n, "order[]")?, slice(value, n, "value[]")?) };
    i.set_real_input_derivatives(vrs, orders, values)
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_real_output_derivatives<M: Slave>(
    i: &mut Instance<M>,
    vr: *const u32,
    n: usize,
    order: *const c_int,
    value: *mut f64,
) -> CallResult<M> {
    // SAFETY: vr[], order[] and value[] hold n elements (contract).
    let (vrs, orders, values) =
        unsafe { (slice(vr, n, "vr[]")?, slice(order, n, "order[]")?, slice_mut(value, n, "value[]")?) };
    i.get_real_output_derivatives(vrs, orders, values)
}

pub fn do_step<M: Slave>(
    i: &mut Instance<M>,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> CallResult<M> {
    i.do_step(current_communication_point, communication_step_size)
}

/// One `fmi2Get*Status`: checks the output pointer, then asks the instance.
unsafe fn status<M: Slave, T>(
    i: &mut Instance<M>,
    value: *mut T,
    ask: impl FnOnce(&mut Instance<M>, &mut T) -> CallResult<M>,
) -> CallResult<M> {
    // SAFETY: an output argument (contract).
    let value = unsafe { out(value, "value") }?;
    ask(i, value)
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_status<M: Slave>(i: &mut Instance<M>, _kind: c_int, value: *mut c_int) -> CallResult<M> {
    // SAFETY: forwarded contract.
    unsafe { status(i, value, |_, _| Ok(Status::Discard)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_real_status<M: Slave>(i: &mut Instance<M>, kind: c_int, value: *mut f64) -> CallResult<M> {
    // SAFETY: forwarded contract.
    unsafe { status(i, value, |i, v| i.real_status(kind, v)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_integer_status<M: Slave>(i: &mut Instance<M>, _kind: c_int, value: *mut c_int) -> CallResult<M> {
    // SAFETY: forwarded contract.
    unsafe { status(i, value, |_, _| Ok(Status::Discard)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean_status<M: Slave>(i: &mut Instance<M>, kind: c_int, value: *mut c_int) -> CallResult<M> {
    // SAFETY: forwarded contract.
    unsafe { status(i, value, |i, v| i.boolean_status(kind, v)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_string_status<M: Slave>(i: &mut Instance<M>, _kind: c_int, value: *mut Fmi2String) -> CallResult<M> {
    // SAFETY: forwarded contract.
    unsafe { status(i, value, |_, _| Ok(Status::Discard)) }
}
