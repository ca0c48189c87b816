//! The home table: where each variable of the modelDescription lives in a model's values
//! (parameter and setting fields, inputs with their rates) or which of its computed values it
//! reads (outputs). A model writes its table as one exhaustive `match` over the generated
//! `Var`; reading, setting and saving the stored values are written here once.

use crate::bytes::{ReadError, Reader, Writer};
use crate::slave::Unsupported;
use crate::variables::{Causality, Description};
use std::fmt;

/// Where one variable lives. `V` is the model's stored values, `C` names its computed values.
pub enum Home<V, C> {
    /// A Real parameter or setting: a change rebuilds what depends on it.
    Real(fn(&mut V) -> &mut f64),
    /// A calculated parameter: a function of the stored values, read only, not stored.
    Calculated(fn(&V) -> f64),
    /// An Integer (or a code of an enumeration): `set` refuses a code that means nothing.
    Integer {
        get: fn(&V) -> i32,
        set: fn(&mut V, i32) -> bool,
    },
    Boolean {
        get: fn(&V) -> bool,
        set: fn(&mut V, bool),
    },
    /// A Real input and its first time derivative: a change keeps the built model.
    Input {
        value: fn(&mut V) -> &mut f64,
        rate: fn(&mut V) -> &mut f64,
    },
    /// A value the model computes (an output).
    Computed(C),
}

/// What a Real variable reads: a stored value, or which value the model must compute.
pub enum Got<C> {
    Stored(f64),
    Computed(C),
}

/// What a successful `set_real` changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Changed {
    /// A parameter or setting: the model built from the values is stale.
    Parameter,
    Input,
}

/// `: its values are 1, 2` for the codes a variable takes; nothing where none are listed.
fn listed(valid: &[i32]) -> String {
    let codes: Vec<String> = valid.iter().map(i32::to_string).collect();
    if codes.is_empty() {
        String::new()
    } else {
        format!(": its values are {}", codes.join(", "))
    }
}

/// Why the table refused a request.
#[derive(Debug, thiserror::Error)]
pub enum HomeError<V> {
    /// A variable asked for through a function of another type.
    #[error("variable {var:?} has no {kind} value")]
    NoSuchValue { var: V, kind: &'static str },
    /// An Integer value outside what the variable means, with the values it takes.
    #[error("{var:?} = {value} names no value of the variable{}", listed(.valid))]
    Code { var: V, value: i32, valid: Vec<i32> },
    /// An FMU state whose input value or rate is not finite or outside the input's range.
    #[error("the FMU state sets input {var:?} to {value} (rate {rate}): not finite or out of range")]
    InputOutOfRange { var: V, value: f64, rate: f64 },
    #[error(transparent)]
    Unsupported(Unsupported),
    #[error("the model's part of the FMU state is invalid: {0}")]
    FmuState(#[from] ReadError),
}

/// A model's stored values with their home table; the provided methods serve every FMU.
pub trait Table: Copy + Default {
    /// The generated enum with one variant per variable of the modelDescription.
    type Var: Copy + fmt::Debug + 'static;
    /// Names a value the model computes.
    type Computed: Copy;

    /// The generated interface table.
    const DESCRIPTION: &'static Description<Self::Var>;

    /// The home of each variable: one exhaustive `match`.
    fn home(var: Self::Var) -> Home<Self, Self::Computed>;

    fn get_real(&mut self, var: Self::Var) -> Result<Got<Self::Computed>, HomeError<Self::Var>> {
        match Self::home(var) {
            Home::Real(field) => Ok(Got::Stored(*field(self))),
            Home::Calculated(of) => Ok(Got::Stored(of(self))),
            Home::Input { value, .. } => Ok(Got::Stored(*value(self))),
            Home::Computed(c) => Ok(Got::Computed(c)),
            Home::Integer { .. } | Home::Boolean { .. } => Err(HomeError::NoSuchValue { var, kind: "Real" }),
        }
    }

    fn set_real(&mut self, var: Self::Var, x: f64) -> Result<Changed, HomeError<Self::Var>> {
        match Self::home(var) {
            Home::Real(field) => *field(self) = x,
            Home::Input { value, .. } => {
                *value(self) = x;
                return Ok(Changed::Input);
            }
            _ => return Err(HomeError::NoSuchValue { var, kind: "settable Real" }),
        }
        Ok(Changed::Parameter)
    }

    fn get_integer(&self, var: Self::Var) -> Result<i32, HomeError<Self::Var>> {
        match Self::home(var) {
            Home::Integer { get, .. } => Ok(get(self)),
            _ => Err(HomeError::NoSuchValue { var, kind: "Integer" }),
        }
    }

    fn set_integer(&mut self, var: Self::Var, value: i32) -> Result<(), HomeError<Self::Var>> {
        match Self::home(var) {
            Home::Integer { set, .. } if set(self, value) => Ok(()),
            Home::Integer { set, .. } => Err(HomeError::Code { var, value, valid: Self::codes(*self, var, set) }),
            _ => Err(HomeError::NoSuchValue { var, kind: "Integer" }),
        }
    }

    /// The values of an Integer's declared range that its setter takes (on a copy), for the
    /// message of one it refuses; none listed for a range of more than 64 values.
    fn codes(probe: Self, var: Self::Var, set: fn(&mut Self, i32) -> bool) -> Vec<i32> {
        let name = format!("{var:?}");
        let declared = Self::DESCRIPTION.variables.iter().find(|v| format!("{:?}", v.var) == name);
        let Some(v) = declared.filter(|v| v.max - v.min <= 64.0) else { return Vec::new() };
        let takes = |code: &i32| {
            let mut copy = probe;
            set(&mut copy, *code)
        };
        (v.min as i32..=v.max as i32).filter(takes).collect()
    }

    fn get_boolean(&self, var: Self::Var) -> Result<bool, HomeError<Self::Var>> {
        match Self::home(var) {
            Home::Boolean { get, .. } => Ok(get(self)),
            _ => Err(HomeError::NoSuchValue { var, kind: "Boolean" }),
        }
    }

    fn set_boolean(&mut self, var: Self::Var, b: bool) -> Result<(), HomeError<Self::Var>> {
        match Self::home(var) {
            Home::Boolean { set, .. } => set(self, b),
            _ => return Err(HomeError::NoSuchValue { var, kind: "Boolean" }),
        }
        Ok(())
    }

    /// First derivatives only: an input changes linearly over a step.
    fn set_rate(&mut self, var: Self::Var, order: i32, x: f64) -> Result<(), HomeError<Self::Var>> {
        match Self::home(var) {
            Home::Input { rate, .. } if order == 1 => *rate(self) = x,
            Home::Input { .. } => {
                return Err(HomeError::Unsupported(Unsupported("input derivatives of order 2 and above")))
            }
            _ => return Err(HomeError::NoSuchValue { var, kind: "input derivative" }),
        }
        Ok(())
    }

    /// Each input goes on along its rate over `h` (within its range) until set again.
    fn advance_inputs(&mut self, h: f64) {
        for variable in Self::DESCRIPTION.variables.iter().filter(|v| v.causality == Causality::Input) {
            if let Home::Input { value, rate } = Self::home(variable.var) {
                let x = *value(self) + h * *rate(self);
                *value(self) = x.clamp(variable.min, variable.max);
            }
        }
    }

    /// Every stored value in value-reference order (an input with its rate).
    fn write(&self, w: &mut Writer) {
        let mut v = *self;
        for variable in Self::DESCRIPTION.variables {
            match Self::home(variable.var) {
                Home::Real(field) => w.f64(*field(&mut v)),
                Home::Integer { get, .. } => w.u32(get(&v) as u32),
                Home::Boolean { get, .. } => w.bool(get(&v)),
                Home::Input { value, rate } => {
                    w.f64(*value(&mut v));
                    w.f64(*rate(&mut v));
                }
                Home::Calculated(_) | Home::Computed(_) => {}
            }
        }
    }

    /// What [`write`](Self::write) wrote, with the checks a setter makes on codes and inputs: a
    /// forged state must not slip past them.
    fn read(r: &mut Reader) -> Result<Self, HomeError<Self::Var>> {
        let mut v = Self::default();
        for variable in Self::DESCRIPTION.variables {
            match Self::home(variable.var) {
                Home::Real(field) => *field(&mut v) = r.f64()?,
                Home::Integer { .. } => v.set_integer(variable.var, r.u32()? as i32)?,
                Home::Boolean { set, .. } => set(&mut v, r.bool()?),
                Home::Input { value, rate } => {
                    let (x, dx) = (r.f64()?, r.f64()?);
                    if !(x.is_finite() && dx.is_finite() && variable.min <= x && x <= variable.max) {
                        return Err(HomeError::InputOutOfRange { var: variable.var, value: x, rate: dx });
                    }
                    *value(&mut v) = x;
                    *rate(&mut v) = dx;
                }
                Home::Calculated(_) | Home::Computed(_) => {}
            }
        }
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{State, States};
    use crate::variables::{Capabilities, Kind, Start, Variable};

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Var {
        Gain,
        Mode,
        U,
        Y,
        Twice,
    }

    /// A gain, a mode code of 1 or 2, an input `u` in [-1, 1] with its rate; `y` is computed.
    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    struct Values {
        gain: f64,
        mode: i32,
        u: f64,
        u_rate: f64,
    }

    const fn variable(var: Var, vr: u32, kind: Kind, causality: Causality, min: f64, max: f64) -> Variable<Var> {
        let settable = States::of(&[State::Instantiated]);
        Variable { var, name: "v", vr, kind, causality, settable, start: Start::None, min, max }
    }

    const DESCRIPTION: Description<Var> = Description {
        model_identifier: "Table",
        guid: "{table}",
        capabilities: Capabilities {
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            max_output_derivative_order: 0,
        },
        variables: &[
            variable(Var::Gain, 1, Kind::Real, Causality::Parameter, f64::NEG_INFINITY, f64::INFINITY),
            variable(Var::Mode, 2, Kind::Integer, Causality::Parameter, 1.0, 2.0),
            variable(Var::U, 3, Kind::Real, Causality::Input, -1.0, 1.0),
            variable(Var::Y, 4, Kind::Real, Causality::Output, f64::NEG_INFINITY, f64::INFINITY),
            variable(Var::Twice, 5, Kind::Real, Causality::CalculatedParameter, f64::NEG_INFINITY, f64::INFINITY),
        ],
    };

    fn set_mode(v: &mut Values, code: i32) -> bool {
        let known = (1..=2).contains(&code);
        if known {
            v.mode = code;
        }
        known
    }

    impl Table for Values {
        type Var = Var;
        type Computed = ();
        const DESCRIPTION: &'static Description<Var> = &DESCRIPTION;

        fn home(var: Var) -> Home<Values, ()> {
            match var {
                Var::Gain => Home::Real(|v| &mut v.gain),
                Var::Mode => Home::Integer { get: |v| v.mode, set: set_mode },
                Var::U => Home::Input { value: |v| &mut v.u, rate: |v| &mut v.u_rate },
                Var::Y => Home::Computed(()),
                Var::Twice => Home::Calculated(|v| 2.0 * v.gain),
            }
        }
    }

    #[test]
    fn a_setter_says_what_changed_and_refuses_what_means_nothing() {
        let mut v = Values::default();
        assert_eq!(v.set_real(Var::Gain, 2.0).unwrap(), Changed::Parameter);
        assert_eq!(v.set_real(Var::U, 0.5).unwrap(), Changed::Input);
        assert!(matches!(v.get_real(Var::Y).unwrap(), Got::Computed(())));
        assert!(matches!(v.get_real(Var::Twice).unwrap(), Got::Stored(4.0)), "twice the gain");
        assert!(matches!(v.set_real(Var::Twice, 1.0), Err(HomeError::NoSuchValue { var: Var::Twice, .. })));
        assert!(matches!(v.set_real(Var::Y, 1.0), Err(HomeError::NoSuchValue { var: Var::Y, .. })));
        let refused = v.set_integer(Var::Mode, 3).unwrap_err();
        assert_eq!(refused.to_string(), "Mode = 3 names no value of the variable: its values are 1, 2");
        assert!(matches!(v.set_rate(Var::U, 2, 1.0), Err(HomeError::Unsupported(_))));
    }

    #[test]
    fn inputs_follow_their_rates_within_their_range() {
        let mut v = Values { u: 0.5, u_rate: 2.0, ..Values::default() };
        v.advance_inputs(0.1);
        assert_eq!(v.u, 0.7);
        v.advance_inputs(1.0);
        assert_eq!(v.u, 1.0, "clamped to max");
    }

    #[test]
    fn the_stored_values_round_trip_and_a_forged_input_is_refused() {
        let v = Values { gain: -3.5, mode: 2, u: 0.25, u_rate: -1.0 };
        let mut bytes = Vec::new();
        v.write(&mut Writer(&mut bytes));
        assert_eq!(bytes.len(), 8 + 4 + 16, "gain, the mode's code, u and its rate; y is not stored");
        assert_eq!(Values::read(&mut Reader::new(&bytes)).unwrap(), v);
        let mut forged = bytes.clone();
        forged[12..20].copy_from_slice(&1.5f64.to_le_bytes());
        assert!(matches!(Values::read(&mut Reader::new(&forged)), Err(HomeError::InputOutOfRange { var: Var::U, .. })));
        forged[8..12].copy_from_slice(&7u32.to_le_bytes());
        assert!(matches!(
            Values::read(&mut Reader::new(&forged)),
            Err(HomeError::Code { var: Var::Mode, value: 7, .. })
        ));
    }
}
