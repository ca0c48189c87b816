// The library is named after the modelIdentifier: FMI requires binaries/linux64/InductionMotor.so.
#![allow(non_snake_case)]
#![doc = include_str!("../README.md")]

mod error;
mod homes;
mod motor;

/// The table generated from the modelDescription by `build.rs`.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/variables.rs"));
}

/// The parameters behind the FMU's variables (`drives::DriveParams`).
pub use drives::DriveParams as Params;
pub use error::MotorError;
pub use motor::Motor;

fmi2_export::export_fmi2!(Motor);
