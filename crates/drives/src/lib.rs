#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

pub mod circuit;
pub mod double_cage;
pub mod dq;
pub mod drive;
pub mod drive_params;
pub mod kloss;
pub mod machine;
pub mod peaks;
pub mod rk4;
pub mod run_up;
pub mod steady;
pub mod supply;

pub use circuit::Circuit;
pub use double_cage::DoubleCage;
pub use dq::{DoubleCageMotor, InductionMotor, Outputs};
pub use drive::{Drive, MAX_FLUXES};
pub use drive_params::{DriveModel, DriveParams};
pub use kloss::{kloss_moment, kloss_slope, Kloss};
pub use machine::{Catalogue, Machine};
pub use peaks::Peaks;
pub use run_up::RunUp;
pub use steady::BrakeCurve;
pub use supply::{DcBraking, Mains, Phase, Program, Start};

/// A parameter that cannot describe a drive: its name, value and why.
pub use param_error::ParamError;

/// Drive sense: the sign of the synchronous speed, of the driving moment and of the run-up speed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Sense {
    /// `omega_s > 0`: the drive turns `phi` increasing.
    Positive,
    /// `omega_s < 0`: the drive turns `phi` decreasing (docs/model.md's default).
    #[default]
    Negative,
}

impl Sense {
    /// `+1` or `−1`.
    pub fn sign(self) -> f64 {
        match self {
            Sense::Positive => 1.0,
            Sense::Negative => -1.0,
        }
    }

    /// The other sense.
    pub fn reversed(self) -> Self {
        match self {
            Sense::Positive => Sense::Negative,
            Sense::Negative => Sense::Positive,
        }
    }
}

/// Checks that each named value is finite and positive; the first offender is named.
pub(crate) fn require_positive(values: &[(&'static str, f64)]) -> Result<(), ParamError> {
    for &(name, value) in values {
        if !(value.is_finite() && value > 0.0) {
            return Err(ParamError { name, value, reason: "must be finite and positive".into() });
        }
    }
    Ok(())
}
