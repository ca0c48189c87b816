#![doc = include_str!("../README.md")]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

mod adapter;
mod bytes;
pub mod c_types;
mod clock;
#[cfg(feature = "codegen")]
pub mod codegen;
mod error;
mod export;
#[doc(hidden)]
pub mod ffi;
mod fmu_state;
mod hash;
mod homes;
mod instance;
mod logger;
mod slave;
mod state;
mod status;
mod variables;

pub use adapter::{Adapter, AdapterError, ComputedOf, Fmu, NotInitialized, Source, VarOf};
pub use bytes::{ReadError, Reader, Writer};
pub use clock::{ahead, communication_tolerance, NotAhead};
pub use error::CallError;
pub use homes::{Changed, Got, Home, HomeError, Table};
pub use instance::started;
pub use logger::Category;
pub use slave::{Slave, Unsupported};
pub use state::{Function, State, States};
pub use status::Status;
pub use variables::{Capabilities, Causality, Description, Kind, Start, Variable};
