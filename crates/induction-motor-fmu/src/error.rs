//! Why the motor refused a request; the export layer logs the message with the function.

use crate::variables::Var;
use drives::ParamError;
use fmi2_export::{HomeError, NotAhead, ReadError, Unsupported};

#[derive(Debug, thiserror::Error)]
pub enum MotorError {
    /// A parameter that describes no drive (checked when initialization ends).
    #[error("the drive cannot be built: {0}")]
    Param(#[from] ParamError),
    #[error("the model's part of the FMU state is invalid: {0}")]
    FmuState(#[from] ReadError),
    #[error(transparent)]
    Unsupported(#[from] Unsupported),
    /// A request the home table refuses (a wrong type, a code, a forged input).
    #[error(transparent)]
    Home(#[from] HomeError<Var>),
    /// A step before initialization built the drive.
    #[error("the model was not initialized")]
    NotInitialized,
    /// A tunable time moved to where the run has been already.
    #[error(transparent)]
    NotAhead(#[from] NotAhead),
}
