//! Why the model refused a request; the export layer logs the message with the function.

use crate::variables::Var;
use fmi2_export::AdapterError;
use screen_model::{ModelError, ParamError, SnapshotError, StepError};

#[derive(Debug, thiserror::Error)]
pub enum ScreenError {
    /// Parameters or settings that cannot be simulated (from `Simulator::new`).
    #[error("the model cannot be built: {0}")]
    Model(#[from] ModelError),
    #[error(transparent)]
    Step(#[from] StepError),
    #[error(transparent)]
    Snapshot(#[from] SnapshotError),
    /// A `preset` code that names no preset, or a preset's parameter without a Real home.
    #[error("{0}")]
    Preset(String),
    /// A tunable value the running simulator refuses.
    #[error(transparent)]
    Tuned(#[from] ParamError),
    /// What every FMU's adapter refuses (the home table, the FMU state's bytes, a call too early).
    #[error(transparent)]
    Adapter(#[from] AdapterError<Var>),
}

fmi2_export::adapter_error_from!(ScreenError, Var);
