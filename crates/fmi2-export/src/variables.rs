//! The model's interface as the generated table describes it: variables, their kinds,
//! causalities, start values, ranges and the states in which each may be set.

use crate::state::{State, States};
use std::ffi::CStr;
use std::fmt;

/// The base type of a variable (an `Enumeration` is read and set as an `Integer`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// The start value of a variable, applied at instantiation and by `fmi2Reset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static CStr),
}

/// One `ScalarVariable`. `V` is the model's generated variable enum.
#[derive(Clone, Copy, Debug)]
pub struct Variable<V: 'static> {
    pub var: V,
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    /// The states in which `fmi2Set*` may change it (standard, section 4.2.4, footnotes).
    pub settable: States,
    pub start: Start,
    /// The declared range of a Real or Integer (infinite when not declared).
    pub min: f64,
    pub max: f64,
}

/// The capabilities of `<CoSimulation>` that change what the layer accepts.
#[derive(Clone, Copy, Debug)]
pub struct Capabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    /// The highest order of `fmi2GetRealOutputDerivatives` (0: none).
    pub max_output_derivative_order: u32,
}

/// What the layer knows of a model: generated from its modelDescription.xml.
#[derive(Clone, Copy, Debug)]
pub struct Description<V: 'static> {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub capabilities: Capabilities,
    /// Sorted by value reference, each value reference once.
    pub variables: &'static [Variable<V>],
}

impl<V> Variable<V> {
    /// A parameter of variability "tunable": settable after initialization.
    pub fn is_tunable(&self) -> bool {
        self.causality == Causality::Parameter && self.settable.contains(State::StepComplete)
    }
}

impl<V> Description<V> {
    /// The variable with value reference `vr`.
    pub fn find(&self, vr: u32) -> Option<&'static Variable<V>> {
        let variables = self.variables;
        variables.binary_search_by_key(&vr, |v| v.vr).ok().map(|i| &variables[i])
    }
}
