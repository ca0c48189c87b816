//! The contract between the layer and a model: what an FMU crate implements.

use crate::variables::Description;
use std::ffi::CStr;
use std::fmt;

/// A request the model does not serve: a default of [`Slave`] that a model may override.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0} not supported by this model")]
pub struct Unsupported(pub &'static str);

/// A model behind the FMI 2.0 Co-Simulation interface: a slave, in the standard's word.
///
/// The layer has checked every call before it reaches the model: the state allows it, the value
/// reference exists and has the method's type, the variable may be set in this state, a Real is
/// finite and inside its declared range. A model only maps variables to its fields and steps.
pub trait Slave: Sized {
    /// The generated enum with one variant per variable of the modelDescription.
    type Var: Copy + 'static;
    type Error: fmt::Display + From<Unsupported>;

    /// The generated interface table.
    const DESCRIPTION: &'static Description<Self::Var>;

    /// A model in the instantiated state; the layer then applies the start values.
    fn new() -> Self;

    fn get_real(&mut self, var: Self::Var) -> Result<f64, Self::Error>;
    fn set_real(&mut self, var: Self::Var, value: f64) -> Result<(), Self::Error>;

    fn get_integer(&mut self, _var: Self::Var) -> Result<i32, Self::Error> {
        Err(Unsupported("Integer variables").into())
    }
    fn set_integer(&mut self, _var: Self::Var, _value: i32) -> Result<(), Self::Error> {
        Err(Unsupported("Integer variables").into())
    }
    fn get_boolean(&mut self, _var: Self::Var) -> Result<bool, Self::Error> {
        Err(Unsupported("Boolean variables").into())
    }
    fn set_boolean(&mut self, _var: Self::Var, _value: bool) -> Result<(), Self::Error> {
        Err(Unsupported("Boolean variables").into())
    }
    /// The string stays valid until the next call on the instance.
    fn get_string(&mut self, _var: Self::Var) -> Result<&CStr, Self::Error> {
        Err(Unsupported("String variables").into())
    }
    fn set_string(&mut self, _var: Self::Var, _value: &CStr) -> Result<(), Self::Error> {
        Err(Unsupported("String variables").into())
    }

    /// A tunable parameter set after initialization: applied to the running model in place, or
    /// refused with the reason (the value must lie ahead of the model's time, say), the model
    /// unchanged. Before initialization a tunable parameter is set as any other, by `set_real`.
    fn tune_real(&mut self, _var: Self::Var, _value: f64) -> Result<(), Self::Error> {
        Err(Unsupported("tunable parameters").into())
    }

    /// The `order`-th time derivative (1 or more) of a Real input over the next steps.
    fn set_real_input_derivative(&mut self, _var: Self::Var, _order: i32, _value: f64) -> Result<(), Self::Error> {
        Err(Unsupported("input derivatives").into())
    }

    /// The `order`-th time derivative (1 to the declared maximum) of a Real output at the
    /// current time.
    fn get_real_output_derivative(&mut self, _var: Self::Var, _order: i32) -> Result<f64, Self::Error> {
        Err(Unsupported("output derivatives").into())
    }

    /// A message of what the last call did beyond setting its variable, for the `logEvents`
    /// category (taken: the next call asks afresh).
    fn take_event(&mut self) -> Option<String> {
        None
    }

    /// Leaves initialization mode with the parameters set so far.
    fn exit_initialization_mode(&mut self) -> Result<(), Self::Error>;

    /// Advances from time `t` by `h > 0`. On error the model must be as before the call.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Self::Error>;

    /// Appends everything `read_state` needs to continue bit-identically.
    fn write_state(&self, out: &mut Vec<u8>);
    /// Restores what `write_state` wrote; on error the model must be unchanged.
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), Self::Error>;
}
