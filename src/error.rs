//! Why the model refused a request; the export layer logs the message with the function.

use crate::variables::Var;
use fmi2_export::{ReadError, Unsupported};
use screen_model::{ModelError, SnapshotError, StepError};
use std::fmt;

#[derive(Debug)]
pub enum ScreenError {
    /// Parameters or settings that cannot be simulated (from `Simulator::new`).
    Model(ModelError),
    Step(StepError),
    Snapshot(SnapshotError),
    FmuState(ReadError),
    Unsupported(Unsupported),
    /// An `integrator` value that names no method.
    Integrator(i32),
    /// A `preset` that names no preset, or a row of data/presets.csv that names no parameter.
    Preset(String),
    /// A variable asked for through a function of another type.
    NoSuchValue {
        var: Var,
        kind: &'static str,
    },
    /// A step without a simulator: the instance was never initialized.
    NotInitialized,
    /// An FMU state whose input value or rate is not finite or outside the input's range.
    InputOutOfRange {
        var: Var,
        value: f64,
        rate: f64,
    },
}

impl fmt::Display for ScreenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScreenError::Model(e) => write!(f, "the model cannot be built: {e}"),
            ScreenError::Step(e) => e.fmt(f),
            ScreenError::Snapshot(e) => e.fmt(f),
            ScreenError::FmuState(e) => write!(f, "the model's part of the FMU state is invalid: {e}"),
            ScreenError::Unsupported(e) => e.fmt(f),
            ScreenError::Integrator(i) => write!(f, "integrator = {i} names no method (1: events, 2: rk4)"),
            ScreenError::Preset(message) => f.write_str(message),
            ScreenError::NoSuchValue { var, kind } => write!(f, "variable {var:?} has no {kind} value"),
            ScreenError::NotInitialized => f.write_str("the model was not initialized"),
            ScreenError::InputOutOfRange { var, value, rate } => {
                write!(f, "the FMU state sets input {var:?} to {value} (rate {rate}): not finite or out of range")
            }
        }
    }
}

impl std::error::Error for ScreenError {}

macro_rules! from {
    ($($source:ty => $variant:ident),*) => {$(
        impl From<$source> for ScreenError {
            fn from(e: $source) -> Self {
                ScreenError::$variant(e)
            }
        }
    )*};
}

from!(ModelError => Model, StepError => Step, SnapshotError => Snapshot, ReadError => FmuState, Unsupported => Unsupported);
