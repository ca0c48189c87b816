//! Why the model refused a request; the export layer logs the message with the function.

use crate::variables::Var;
use fmi2_export::{HomeError, NotAhead, ReadError, Unsupported};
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
    #[error("the model's part of the FMU state is invalid: {0}")]
    FmuState(#[from] ReadError),
    #[error(transparent)]
    Unsupported(#[from] Unsupported),
    /// A request the home table refuses (a wrong type, a code, a forged input).
    #[error(transparent)]
    Home(#[from] HomeError<Var>),
    /// A `preset` code that names no preset, or a preset's parameter without a Real home.
    #[error("{0}")]
    Preset(String),
    /// A step without a simulator: the instance was never initialized.
    #[error("the model was not initialized")]
    NotInitialized,
    /// A tunable time moved to where the run has been already.
    #[error(transparent)]
    NotAhead(#[from] NotAhead),
    /// A tunable value the running simulator refuses.
    #[error(transparent)]
    Tuned(#[from] ParamError),
}
