//! Why the motor refused a request; the export layer logs the message with the function.

use crate::variables::Var;
use drives::ParamError;
use fmi2_export::{ReadError, Unsupported};
use std::fmt;

#[derive(Debug)]
pub enum MotorError {
    /// A parameter that describes no drive (checked when initialization ends).
    Param(ParamError),
    FmuState(ReadError),
    Unsupported(Unsupported),
    /// An Integer or Enumeration value outside what the variable means.
    Code {
        var: Var,
        value: i32,
    },
    /// A variable asked for through a function of another type.
    NoSuchValue {
        var: Var,
        kind: &'static str,
    },
    /// A step before initialization built the drive.
    NotInitialized,
}

impl fmt::Display for MotorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotorError::Param(e) => write!(f, "the drive cannot be built: {e}"),
            MotorError::FmuState(e) => write!(f, "the model's part of the FMU state is invalid: {e}"),
            MotorError::Unsupported(e) => e.fmt(f),
            MotorError::Code { var, value } => write!(f, "{var:?} = {value} names no value of the variable"),
            MotorError::NoSuchValue { var, kind } => write!(f, "variable {var:?} has no {kind} value"),
            MotorError::NotInitialized => f.write_str("the model was not initialized"),
        }
    }
}

impl std::error::Error for MotorError {}

impl From<ParamError> for MotorError {
    fn from(e: ParamError) -> Self {
        MotorError::Param(e)
    }
}

impl From<ReadError> for MotorError {
    fn from(e: ReadError) -> Self {
        MotorError::FmuState(e)
    }
}

impl From<Unsupported> for MotorError {
    fn from(e: Unsupported) -> Self {
        MotorError::Unsupported(e)
    }
}
