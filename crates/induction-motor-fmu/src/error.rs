//! Why the motor refused a request; the export layer logs the message with the function.

use crate::variables::Var;
use drives::ParamError;
use fmi2_export::{HomeError, NotAhead, ReadError, Unsupported};
use std::fmt;

#[derive(Debug)]
pub enum MotorError {
    /// A parameter that describes no drive (checked when initialization ends).
    Param(ParamError),
    FmuState(ReadError),
    Unsupported(Unsupported),
    /// A request the home table refuses (a wrong type, a code, a forged input).
    Home(HomeError<Var>),
    /// A step before initialization built the drive.
    NotInitialized,
    /// A tunable time moved to where the run has been already.
    NotAhead(NotAhead),
}

impl fmt::Display for MotorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotorError::Param(e) => write!(f, "the drive cannot be built: {e}"),
            MotorError::FmuState(e) => write!(f, "the model's part of the FMU state is invalid: {e}"),
            MotorError::Unsupported(e) => e.fmt(f),
            MotorError::Home(e) => e.fmt(f),
            MotorError::NotInitialized => f.write_str("the model was not initialized"),
            MotorError::NotAhead(e) => e.fmt(f),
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

impl From<NotAhead> for MotorError {
    fn from(e: NotAhead) -> Self {
        MotorError::NotAhead(e)
    }
}

impl From<HomeError<Var>> for MotorError {
    fn from(e: HomeError<Var>) -> Self {
        MotorError::Home(e)
    }
}
