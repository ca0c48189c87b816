//! Why a call failed: one enum carrying the offending values, turned into a log message and
//! `fmi2Error` in one place (`Instance::settle`).

use crate::bytes::ReadError;
use crate::fmu_state::EnvelopeError;
use crate::logger::UnknownCategory;
use crate::state::State;
use crate::variables::Kind;

#[derive(Debug, thiserror::Error)]
pub enum CallError<E> {
    #[error("illegal call sequence: not allowed in state {state}")]
    IllegalCall { state: State },
    #[error("{argument} is NULL")]
    NullPointer { argument: &'static str },
    #[error("{argument} is not aligned for its type")]
    Misaligned { argument: &'static str },
    #[error("{argument} is not UTF-8")]
    InvalidString { argument: &'static str },
    #[error("unknown value reference {vr}")]
    UnknownValueReference { vr: u32 },
    #[error("variable {name} is a {kind}, not a {requested}")]
    WrongKind { name: &'static str, kind: Kind, requested: Kind },
    #[error("variable {name} cannot be set in state {state}")]
    NotSettable { name: &'static str, state: State },
    #[error("variable {name} = {value} is not finite")]
    NotFinite { name: &'static str, value: f64 },
    #[error("variable {name} = {value} is outside its range [{min}, {max}]")]
    OutOfRange { name: &'static str, value: f64, min: f64, max: f64 },
    #[error("variable {name} is not a Real input")]
    NotAnInput { name: &'static str },
    #[error("derivative order {order} of {name}: orders start at 1")]
    DerivativeOrder { name: &'static str, order: i32 },
    #[error("variable {name} is not a Real output")]
    NotAnOutput { name: &'static str },
    #[error("derivative order {order} of {name}: the modelDescription declares maxOutputDerivativeOrder=\"{max}\"")]
    OutputDerivativeOrder { name: &'static str, order: i32, max: u32 },
    #[error("communication step size {h} is not a positive finite number")]
    StepSize { h: f64 },
    #[error("communication step size {h} differs from {previous} and the FMU declares canHandleVariableCommunicationStepSize=\"false\"")]
    StepSizeChanged { h: f64, previous: f64 },
    #[error("communication point {given} is not the current time {current}")]
    CommunicationPoint { given: f64, current: f64 },
    #[error("step to {end} goes past the stop time {stop}")]
    PastStopTime { end: f64, stop: f64 },
    #[error("start time {start}, stop time {stop}: not an experiment")]
    Experiment { start: f64, stop: f64 },
    #[error("unknown log category \"{}\"", category_name(.0))]
    UnknownCategory(UnknownCategory),
    #[error("not provided: the modelDescription declares {capability}")]
    NotDeclared { capability: &'static str },
    #[error("the FMU state was not created by this instance or was freed")]
    UnknownFmuState,
    #[error("buffer of {given} bytes given, the serialized FMU state has {needed}")]
    BufferSize { given: usize, needed: usize },
    #[error("serialized FMU state rejected: {0}")]
    FmuStateBytes(ReadError),
    /// A state of another GUID, of the model the bytes name, and this model's identifier.
    #[error("{}", wrong_model(found, ours))]
    WrongModel { found: String, ours: String },
    #[error(
        "serialized FMU state has format version {found}; this build reads format version {}",
        crate::fmu_state::FORMAT_VERSION
    )]
    FmuStateVersion { found: u32 },
    #[error("{0}")]
    Model(E),
    #[error("{0}")]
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

fn category_name(category: &UnknownCategory) -> &str {
    &category.0
}

/// The message of a state of another model, or of another version of this one (same name).
fn wrong_model(found: &str, ours: &str) -> String {
    if found == ours {
        format!("serialized FMU state belongs to another version of {ours} (another GUID)")
    } else {
        format!("serialized FMU state belongs to {found}, not to this {ours} (another model or feed layout)")
    }
}
