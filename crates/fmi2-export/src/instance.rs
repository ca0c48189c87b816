//! One FMU instance: the state machine, the clock, the logger and the FMU states around a
//! model. Everything here is safe Rust; `ffi` turns the C arguments into these calls.

use crate::c_types::{Fmi2FmuState, FMI2_CO_SIMULATION, FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED};
use crate::clock::Clock;
use crate::error::CallError;
use crate::fmu_state::{self, FmuStates};
use crate::logger::{Category, Logger};
use crate::slave::Slave;
use crate::state::{Function, State};
use crate::status::Status;
use crate::variables::{Causality, Kind, Start, Variable};
use std::any::Any;
use std::ffi::{c_int, CStr};
use std::fmt;

type Error<M> = CallError<<M as Slave>::Error>;
pub type CallResult<M> = Result<Status, Error<M>>;

/// Why `fmi2Instantiate` returns NULL.
enum InstantiateError<E> {
    InstanceName,
    FmuType(c_int),
    Guid { given: String, expected: &'static str },
    Start(E),
}

impl<E: fmt::Display> fmt::Display for InstantiateError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InstantiateError::InstanceName => f.write_str("instanceName is NULL, empty or blank"),
            InstantiateError::FmuType(t) => write!(f, "fmuType {t} is not fmi2CoSimulation ({FMI2_CO_SIMULATION})"),
            InstantiateError::Guid { given, expected } => {
                write!(f, "GUID \"{given}\" does not match the modelDescription's \"{expected}\"")
            }
            InstantiateError::Start(e) => write!(f, "start values rejected: {e}"),
        }
    }
}

pub struct Instance<M: Slave> {
    model: M,
    state: State,
    clock: Clock,
    logger: Logger,
    fmu_states: FmuStates,
}

/// A model with every start value of its modelDescription applied, as `fmi2Instantiate` and
/// `fmi2Reset` make it.
pub fn started<M: Slave>() -> Result<M, M::Error> {
    let mut model = M::new();
    for v in M::DESCRIPTION.variables {
        match v.start {
            Start::None => Ok(()),
            Start::Real(x) => model.set_real(v.var, x),
            Start::Integer(i) => model.set_integer(v.var, i),
            Start::Boolean(b) => model.set_boolean(v.var, b),
            Start::String(s) => model.set_string(v.var, s),
        }?;
    }
    Ok(model)
}

impl<M: Slave> Instance<M> {
    /// `fmi2Instantiate` after its pointers were read: `None` (with the reason logged) when
    /// the arguments are not for this model.
    pub fn instantiate(
        mut logger: Logger,
        name: Option<&CStr>,
        fmu_type: c_int,
        guid: Option<&CStr>,
    ) -> Option<Box<Self>> {
        logger.log(Category::Calls, Status::Ok, format_args!("fmi2Instantiate"));
        let expected = M::DESCRIPTION.guid;
        let checked = if name.is_none_or(|n| n.to_bytes().iter().all(u8::is_ascii_whitespace)) {
            Err(InstantiateError::InstanceName)
        } else if fmu_type != FMI2_CO_SIMULATION {
            Err(InstantiateError::FmuType(fmu_type))
        } else if guid.is_none_or(|g| g.to_bytes() != expected.as_bytes()) {
            let given = guid.map_or("NULL".into(), |g| g.to_string_lossy().into_owned());
            Err(InstantiateError::Guid { given, expected })
        } else {
            started::<M>().map_err(InstantiateError::Start)
        };
        match checked {
            Ok(model) => {
                logger.log(
                    Category::Events,
                    Status::Ok,
                    format_args!("instantiated {}", M::DESCRIPTION.model_identifier),
                );
                let (state, clock, fmu_states) = (State::Instantiated, Clock::default(), FmuStates::default());
                Some(Box::new(Instance { model, state, clock, logger, fmu_states }))
            }
            Err(e) => {
                logger.log(Category::StatusError, Status::Error, format_args!("fmi2Instantiate: {e}"));
                None
            }
        }
    }

    /// Runs one call: logs it, checks the state table, and settles the outcome.
    pub fn call(&mut self, function: Function, body: impl FnOnce(&mut Self) -> CallResult<M>) -> Status {
        self.logger.log(Category::Calls, Status::Ok, format_args!("{function}"));
        let result = if function.allowed().contains(self.state) {
            body(self)
        } else {
            Err(CallError::IllegalCall { state: self.state })
        };
        match result {
            Ok(status) => status,
            Err(e) => {
                self.logger.log(Category::StatusError, Status::Error, format_args!("{function}: {e}"));
                if self.state != State::Fatal && !e.leaves_instance_as_it_was() {
                    self.state = State::Error;
                }
                Status::Error
            }
        }
    }

    /// A call that panicked: the instance can only be freed.
    pub fn panicked(&mut self, function: Function, payload: Box<dyn Any + Send>) -> Status {
        self.state = State::Fatal;
        let what = payload
            .downcast_ref::<&str>()
            .copied()
            .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
            .unwrap_or("a panic without a message");
        self.logger.log(Category::StatusFatal, Status::Fatal, format_args!("{function}: internal failure: {what}"));
        Status::Fatal
    }

    /// Never runs: no state allows `fmi2CancelStep`, as no step is ever left in progress.
    pub fn cancel_step(&mut self) -> CallResult<M> {
        Err(CallError::IllegalCall { state: self.state })
    }

    fn event(&mut self, message: fmt::Arguments) {
        self.logger.log(Category::Events, Status::Ok, message);
    }

    fn require(declared: bool, capability: &'static str) -> Result<(), Error<M>> {
        declared.then_some(()).ok_or(CallError::NotDeclared { capability })
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&CStr]) -> CallResult<M> {
        self.logger.set_debug_logging(on, categories)?;
        Ok(Status::Ok)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult<M> {
        let stop_ok = stop.is_none_or(|stop| stop.is_finite() && stop >= start);
        if !(start.is_finite() && stop_ok) {
            return Err(CallError::Experiment { start, stop: stop.unwrap_or(f64::INFINITY) });
        }
        self.clock = Clock::new(start, stop);
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult<M> {
        self.state = State::InitializationMode;
        self.event(format_args!("initialization mode at t = {}", self.clock.now()));
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult<M> {
        self.model.exit_initialization_mode().map_err(CallError::Model)?;
        self.state = State::StepComplete;
        self.event(format_args!("initialized at t = {}", self.clock.now()));
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> CallResult<M> {
        self.state = State::Terminated;
        self.event(format_args!("terminated at t = {}", self.clock.now()));
        Ok(Status::Ok)
    }

    /// Back to the instantiated state with the start values; handed-out FMU states stay valid.
    pub fn reset(&mut self) -> CallResult<M> {
        self.model = started::<M>().map_err(CallError::Model)?;
        self.clock = Clock::default();
        self.state = State::Instantiated;
        self.event(format_args!("reset"));
        Ok(Status::Ok)
    }

    fn variable(vr: u32, requested: Kind) -> Result<&'static Variable<M::Var>, Error<M>> {
        let v = M::DESCRIPTION.find(vr).ok_or(CallError::UnknownValueReference { vr })?;
        if v.kind == requested {
            Ok(v)
        } else {
            Err(CallError::WrongKind { name: v.name, kind: v.kind, requested })
        }
    }

    /// Reads each variable of `vrs` into `values` (both of one length).
    pub fn get_each<T>(
        &mut self,
        kind: Kind,
        vrs: &[u32],
        values: &mut [T],
        get: impl Fn(&mut M, M::Var) -> Result<T, M::Error>,
    ) -> CallResult<M> {
        for (&vr, value) in vrs.iter().zip(values) {
            let v = Self::variable(vr, kind)?;
            *value = get(&mut self.model, v.var).map_err(CallError::Model)?;
        }
        Ok(Status::Ok)
    }

    /// Sets each variable of `vrs` from `values` after the checks common to every kind.
    pub fn set_each<T: Copy>(
        &mut self,
        kind: Kind,
        vrs: &[u32],
        values: &[T],
        set: impl Fn(&mut M, &Variable<M::Var>, T) -> Result<(), Error<M>>,
    ) -> CallResult<M> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = Self::variable(vr, kind)?;
            if !v.settable.contains(self.state) {
                return Err(CallError::NotSettable { name: v.name, state: self.state });
            }
            set(&mut self.model, v, value)?;
            if let Some(message) = self.model.take_event() {
                self.event(format_args!("{message}"));
            }
        }
        Ok(Status::Ok)
    }

    /// A tunable parameter set after initialization goes to the model's `tune_real`, which may
    /// refuse it and leave the instance as it was.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult<M> {
        let initialized = self.state == State::StepComplete;
        self.set_each(Kind::Real, vrs, values, |model, v, x| {
            check_range(v, x)?;
            if initialized && v.is_tunable() {
                model.tune_real(v.var, x).map_err(CallError::Refused)
            } else {
                model.set_real(v.var, x).map_err(CallError::Model)
            }
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult<M> {
        self.set_each(Kind::Integer, vrs, values, |model, v, i| {
            check_range(v, f64::from(i))?;
            model.set_integer(v.var, i).map_err(CallError::Model)
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[c_int]) -> CallResult<M> {
        self.set_each(Kind::Boolean, vrs, values, |model, v, b| {
            model.set_boolean(v.var, b != 0).map_err(CallError::Model)
        })
    }

    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[c_int], values: &[f64]) -> CallResult<M> {
        let declared = M::DESCRIPTION.capabilities.can_interpolate_inputs;
        Self::require(declared, "canInterpolateInputs=\"false\"")?;
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = Self::variable(vr, Kind::Real)?;
            if v.causality != Causality::Input {
                return Err(CallError::NotAnInput { name: v.name });
            }
            if order < 1 {
                return Err(CallError::DerivativeOrder { name: v.name, order });
            }
            if !value.is_finite() {
                return Err(CallError::NotFinite { name: v.name, value });
            }
            self.model.set_real_input_derivative(v.var, order, value).map_err(CallError::Model)?;
        }
        Ok(Status::Ok)
    }

    pub fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[c_int], values: &mut [f64]) -> CallResult<M> {
        let max = M::DESCRIPTION.capabilities.max_output_derivative_order;
        Self::require(max > 0, "maxOutputDerivativeOrder=\"0\"")?;
        for ((&vr, &order), value) in vrs.iter().zip(orders).zip(values) {
            let v = Self::variable(vr, Kind::Real)?;
            if v.causality != Causality::Output {
                return Err(CallError::NotAnOutput { name: v.name });
            }
            if !(1..=max as c_int).contains(&order) {
                return Err(CallError::OutputDerivativeOrder { name: v.name, order, max });
            }
            *value = self.model.get_real_output_derivative(v.var, order).map_err(CallError::Model)?;
        }
        Ok(Status::Ok)
    }

    pub fn get_directional_derivative(&mut self) -> CallResult<M> {
        Err(CallError::NotDeclared { capability: "providesDirectionalDerivative=\"false\"" })
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult<M> {
        if !(h.is_finite() && h > 0.0) {
            return Err(CallError::StepSize { h });
        }
        let current = self.clock.now();
        if !self.clock.is_now(t) {
            return Err(CallError::CommunicationPoint { given: t, current });
        }
        let variable_step = M::DESCRIPTION.capabilities.can_handle_variable_communication_step_size;
        if let Some(previous) = self.clock.changed_step(h).filter(|_| !variable_step) {
            return Err(CallError::StepSizeChanged { h, previous });
        }
        let next = self.clock.after(h);
        if let Some(stop) = self.clock.stop().filter(|_| self.clock.is_past_stop(next.now())) {
            return Err(CallError::PastStopTime { end: next.now(), stop });
        }
        // The model steps to exactly the time the clock will show.
        self.model.do_step(current, next.now() - current).map_err(CallError::Model)?;
        self.clock = next;
        Ok(Status::Ok)
    }

    /// `fmi2GetStatus` and its typed variants: only the last successful time and the
    /// terminated flag exist here; every other kind is not available (`fmi2Discard`).
    pub fn real_status(&mut self, kind: c_int, value: &mut f64) -> CallResult<M> {
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return Ok(Status::Discard);
        }
        *value = self.clock.now();
        Ok(Status::Ok)
    }

    pub fn boolean_status(&mut self, kind: c_int, value: &mut c_int) -> CallResult<M> {
        if kind != FMI2_TERMINATED {
            return Ok(Status::Discard);
        }
        // The slave never asks to end the simulation: it does not return fmi2Discard from a step.
        *value = 0;
        Ok(Status::Ok)
    }

    fn fmu_states_declared(serialize: bool) -> Result<(), Error<M>> {
        let c = M::DESCRIPTION.capabilities;
        Self::require(c.can_get_and_set_fmu_state, "canGetAndSetFMUstate=\"false\"")?;
        Self::require(!serialize || c.can_serialize_fmu_state, "canSerializeFMUstate=\"false\"")
    }

    /// The model an FMU state's envelope names.
    const ENVELOPE: fmu_state::Model<'static> =
        fmu_state::Model { guid: M::DESCRIPTION.guid, identifier: M::DESCRIPTION.model_identifier };

    /// Records the FMU state into `handle` if it is one of ours, else into a new one.
    pub fn get_fmu_state(&mut self, handle: Fmi2FmuState) -> Result<Fmi2FmuState, Error<M>> {
        Self::fmu_states_declared(false)?;
        let Instance { model, state, clock, fmu_states, .. } = self;
        let (handle, bytes) = match fmu_states.get_mut(handle) {
            Some(bytes) => (handle, bytes),
            None => fmu_states.create(),
        };
        fmu_state::write(bytes, Self::ENVELOPE, *state, clock, |out| model.write_state(out));
        Ok(handle)
    }

    pub fn set_fmu_state(&mut self, handle: Fmi2FmuState) -> CallResult<M> {
        Self::fmu_states_declared(false)?;
        let bytes = self.fmu_states.get(handle).ok_or(CallError::UnknownFmuState)?;
        let envelope = fmu_state::read(bytes, Self::ENVELOPE)?;
        self.model.read_state(envelope.model).map_err(CallError::Model)?;
        let (state, clock) = (envelope.state, envelope.clock);
        (self.state, self.clock) = (state, clock);
        self.event(format_args!("FMU state restored: {state} at t = {}", clock.now()));
        Ok(Status::Ok)
    }

    /// Frees a state; NULL is ignored.
    pub fn free_fmu_state(&mut self, handle: Fmi2FmuState) -> CallResult<M> {
        Self::fmu_states_declared(false)?;
        if handle.is_null() || self.fmu_states.free(handle) {
            Ok(Status::Ok)
        } else {
            Err(CallError::UnknownFmuState)
        }
    }

    fn serialized(&self, handle: Fmi2FmuState) -> Result<&[u8], Error<M>> {
        Self::fmu_states_declared(true)?;
        self.fmu_states.get(handle).ok_or(CallError::UnknownFmuState)
    }

    pub fn serialized_fmu_state_size(&mut self, handle: Fmi2FmuState) -> Result<usize, Error<M>> {
        self.serialized(handle).map(<[u8]>::len)
    }

    /// Copies a state into `buffer`, which must have the size `fmi2SerializedFMUstateSize` gave.
    pub fn serialize_fmu_state(&mut self, handle: Fmi2FmuState, buffer: &mut [u8]) -> CallResult<M> {
        let bytes = self.serialized(handle)?;
        if buffer.len() != bytes.len() {
            return Err(CallError::BufferSize { given: buffer.len(), needed: bytes.len() });
        }
        buffer.copy_from_slice(bytes);
        Ok(Status::Ok)
    }

    /// Checks serialized bytes and stores them into `handle` if it is ours, else into a new state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], handle: Fmi2FmuState) -> Result<Fmi2FmuState, Error<M>> {
        Self::fmu_states_declared(true)?;
        fmu_state::read(bytes, Self::ENVELOPE)?;
        let (handle, stored) = match self.fmu_states.get_mut(handle) {
            Some(stored) => (handle, stored),
            None => self.fmu_states.create(),
        };
        stored.clear();
        stored.extend_from_slice(bytes);
        Ok(handle)
    }
}

fn check_range<V, E>(v: &Variable<V>, x: f64) -> Result<(), CallError<E>> {
    if !x.is_finite() {
        return Err(CallError::NotFinite { name: v.name, value: x });
    }
    if x < v.min || x > v.max {
        return Err(CallError::OutOfRange { name: v.name, value: x, min: v.min, max: v.max });
    }
    Ok(())
}
