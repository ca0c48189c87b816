//! Why a call failed: one enum carrying the offending values, turned into a log message and
//! `fmi2Error` in one place (`Instance::settle`).

use crate::bytes::ReadError;
use crate::fmu_state::EnvelopeError;
use crate::logger::UnknownCategory;
use crate::state::State;
use crate::variables::Kind;
use std::fmt;

#[derive(Debug)]
pub enum CallError<E> {
    IllegalCall {
        state: State,
    },
    NullPointer {
        argument: &'static str,
    },
    Misaligned {
        argument: &'static str,
    },
    InvalidString {
        argument: &'static str,
    },
    UnknownValueReference {
        vr: u32,
    },
    WrongKind {
        name: &'static str,
        kind: Kind,
        requested: Kind,
    },
    NotSettable {
        name: &'static str,
        state: State,
    },
    NotFinite {
        name: &'static str,
        value: f64,
    },
    OutOfRange {
        name: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
    NotAnInput {
        name: &'static str,
    },
    DerivativeOrder {
        name: &'static str,
        order: i32,
    },
    NotAnOutput {
        name: &'static str,
    },
    OutputDerivativeOrder {
        name: &'static str,
        order: i32,
        max: u32,
    },
    StepSize {
        h: f64,
    },
    StepSizeChanged {
        h: f64,
        previous: f64,
    },
    CommunicationPoint {
        given: f64,
        current: f64,
    },
    PastStopTime {
        end: f64,
        stop: f64,
    },
    Experiment {
        start: f64,
        stop: f64,
    },
    UnknownCategory(UnknownCategory),
    NotDeclared {
        capability: &'static str,
    },
    UnknownFmuState,
    BufferSize {
        given: usize,
        needed: usize,
    },
    FmuStateBytes(ReadError),
    /// A state of another GUID, of the model the bytes name, and this model's identifier.
    WrongModel {
        found: String,
        ours: String,
    },
    FmuStateVersion {
        found: u32,
    },
    Model(E),
    Refused(E),
}

impl<E> CallError<E> {
    /// A call that changed nothing and leaves the instance in its state, an `fmi2Error` all the
    /// same: `Refused`, a tunable parameter's new value the model does not take.
    pub fn leaves_instance_as_it_was(&self) -> bool {
        matches!(self, CallError::Refused(_))
    }
}

impl<E> From<UnknownCategory> for CallError<E> {
    fn from(e: UnknownCategory) -> Self {
        CallError::UnknownCategory(e)
    }
}

impl<E> From<EnvelopeError> for CallError<E> {
    fn from(e: EnvelopeError) -> Self {
        match e {
            EnvelopeError::Bytes(e) => CallError::FmuStateBytes(e),
            EnvelopeError::WrongModel { found, ours } => CallError::WrongModel { found, ours },
            EnvelopeError::Version(found) => CallError::FmuStateVersion { found },
        }
    }
}

impl<E: fmt::Display> fmt::Display for CallError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CallError::IllegalCall { state } => write!(f, "illegal call sequence: not allowed in state {state}"),
            CallError::NullPointer { argument } => write!(f, "{argument} is NULL"),
            CallError::Misaligned { argument } => write!(f, "{argument} is not aligned for its type"),
            CallError::InvalidString { argument } => write!(f, "{argument} is not UTF-8"),
            CallError::UnknownValueReference { vr } => write!(f, "unknown value reference {vr}"),
            CallError::WrongKind { name, kind, requested } => {
                write!(f, "variable {name} is a {kind}, not a {requested}")
            }
            CallError::NotSettable { name, state } => write!(f, "variable {name} cannot be set in state {state}"),
            CallError::NotFinite { name, value } => write!(f, "variable {name} = {value} is not finite"),
            CallError::OutOfRange { name, value, min, max } => {
                write!(f, "variable {name} = {value} is outside its range [{min}, {max}]")
            }
            CallError::NotAnInput { name } => write!(f, "variable {name} is not a Real input"),
            CallError::DerivativeOrder { name, order } => {
                write!(f, "derivative order {order} of {name}: orders start at 1")
            }
            CallError::NotAnOutput { name } => write!(f, "variable {name} is not a Real output"),
            CallError::OutputDerivativeOrder { name, order, max } => write!(
                f,
                "derivative order {order} of {name}: the modelDescription declares maxOutputDerivativeOrder=\"{max}\""
            ),
            CallError::StepSize { h } => write!(f, "communication step size {h} is not a positive finite number"),
            CallError::StepSizeChanged { h, previous } => write!(
                f,
                "communication step size {h} differs from {previous} and the FMU declares canHandleVariableCommunicationStepSize=\"false\""
            ),
            CallError::CommunicationPoint { given, current } => {
                write!(f, "communication point {given} is not the current time {current}")
            }
            CallError::PastStopTime { end, stop } => write!(f, "step to {end} goes past the stop time {stop}"),
            CallError::Experiment { start, stop } => write!(f, "start time {start}, stop time {stop}: not an experiment"),
            CallError::UnknownCategory(UnknownCategory(name)) => write!(f, "unknown log category \"{name}\""),
            CallError::NotDeclared { capability } => write!(f, "not provided: the modelDescription declares {capability}"),
            CallError::UnknownFmuState => f.write_str("the FMU state was not created by this instance or was freed"),
            CallError::BufferSize { given, needed } => {
                write!(f, "buffer of {given} bytes given, the serialized FMU state has {needed}")
            }
            CallError::FmuStateBytes(e) => write!(f, "serialized FMU state rejected: {e}"),
            CallError::WrongModel { found, ours } if found == ours => {
                write!(f, "serialized FMU state belongs to another version of {ours} (another GUID)")
            }
            CallError::WrongModel { found, ours } => {
                write!(f, "serialized FMU state belongs to {found}, not to this {ours} (another model or feed layout)")
            }
            CallError::FmuStateVersion { found } => write!(
                f,
                "serialized FMU state has format version {found}; this build reads format version {}",
                crate::fmu_state::FORMAT_VERSION
            ),
            CallError::Model(e) | CallError::Refused(e) => e.fmt(f),
        }
    }
}
