//! Why the motor refused a request; the export layer logs the message with the function.

use crate::variables::Var;
use drives::ParamError;
use fmi2_export::AdapterError;

#[derive(Debug, thiserror::Error)]
pub enum MotorError {
    /// A parameter that describes no drive (checked when initialization ends).
    #[error("the drive cannot be built: {0}")]
    Param(#[from] ParamError),
    /// What every FMU's adapter refuses (the home table, the FMU state's bytes, a call too early).
    #[error(transparent)]
    Adapter(#[from] AdapterError<Var>),
}

fmi2_export::adapter_error_from!(MotorError, Var);
