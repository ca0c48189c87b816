// The library is named after the modelIdentifier: FMI requires binaries/linux64/InductionMotor.so.
#![allow(non_snake_case)]
#![doc = include_str!("../README.md")]

mod drive;
mod error;
mod motor;
mod params;
mod peaks;

/// The table generated from the modelDescription by `build.rs`.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/variables.rs"));
}

pub use drive::{Drive, DriveModel};
pub use error::MotorError;
pub use motor::Motor;
pub use params::Params;

fmi2_export::export_fmi2!(Motor);
