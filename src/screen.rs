//! The screen model as an FMI model: its variables' values, and a simulator built from the
//! parameters when initialization ends (or earlier, when an output is read in
//! initialization mode).

use crate::error::ScreenError;
use crate::homes::{Source, Values};
use crate::presets;
use crate::variables::{Var, DESCRIPTION};
use fmi2_export::{Changed, Description, Got, HomeError, Reader, Slave, Table, Writer};
use screen_model::measure::running::Measured;
use screen_model::{ModelError, Outputs, Simulator, SNAPSHOT_LEN};

pub struct Screen {
    values: Values,
    /// `None` until built, and again after a parameter changes.
    simulator: Option<Simulator>,
    /// The outputs of the simulator's current state, computed when first read.
    outputs: Option<Outputs>,
    /// The running measures at the simulator's current time, read when first asked for.
    measured: Option<Measured>,
    /// What the last call did beyond setting its variable, for the log.
    event: Option<String>,
}

impl Screen {
    fn simulator(&mut self) -> Result<&mut Simulator, ScreenError> {
        let simulator = match self.simulator.take() {
            Some(s) => s,
            None => Simulator::new(self.values.params, self.values.settings)?,
        };
        Ok(self.simulator.insert(simulator))
    }

    fn outputs(&mut self) -> Result<Outputs, ScreenError> {
        if let Some(outputs) = self.outputs {
            return Ok(outputs);
        }
        let inputs = self.values.inputs;
        let simulator = self.simulator()?;
        // Outputs with the inputs as set now, not as they were at the last step's end.
        simulator.set_inputs(&inputs);
        let outputs = simulator.outputs();
        Ok(*self.outputs.insert(outputs))
    }

    fn measured(&mut self) -> Result<Measured, ScreenError> {
        if let Some(measured) = self.measured {
            return Ok(measured);
        }
        let measured = self.simulator()?.measures();
        Ok(*self.measured.insert(measured))
    }

    /// A parameter or setting changed: the simulator must be built anew.
    fn invalidate(&mut self) {
        self.simulator = None;
        self.outputs = None;
        self.measured = None;
    }
}

impl Slave for Screen {
    type Var = Var;
    type Error = ScreenError;
    const DESCRIPTION: &'static Description<Var> = &DESCRIPTION;

    fn new() -> Self {
        Screen { values: Values::default(), simulator: None, outputs: None, measured: None, event: None }
    }

    fn get_real(&mut self, var: Var) -> Result<f64, ScreenError> {
        match self.values.get_real(var)? {
            Got::Stored(x) => Ok(x),
            Got::Computed(Source::Output(field)) => self.outputs().map(|o| field(&o)),
            Got::Computed(Source::Measure(field)) => self.measured().map(|m| field(&m)),
        }
    }

    fn set_real(&mut self, var: Var, x: f64) -> Result<(), ScreenError> {
        match self.values.set_real(var, x)? {
            Changed::Parameter => self.invalidate(),
            Changed::Input => self.outputs = None,
        }
        Ok(())
    }

    /// `t_since`, the one tunable parameter, moved in place in the running measures.
    fn tune_real(&mut self, var: Var, x: f64) -> Result<(), ScreenError> {
        let simulator = self.simulator.as_mut().ok_or(ScreenError::NotInitialized)?;
        match var {
            Var::t_since => simulator.set_t_since(fmi2_export::ahead("t_since", x, simulator.time())?)?,
            _ => return Err(HomeError::NoSuchValue { var, kind: "tunable Real" }.into()),
        }
        self.values.set_real(var, x)?;
        self.measured = None;
        Ok(())
    }

    fn get_integer(&mut self, var: Var) -> Result<i32, ScreenError> {
        Ok(self.values.get_integer(var)?)
    }

    fn set_integer(&mut self, var: Var, i: i32) -> Result<(), ScreenError> {
        self.values.set_integer(var, i)?;
        if var == Var::preset {
            self.event = Some(presets::apply(i, &mut self.values)?);
        }
        self.invalidate();
        Ok(())
    }

    fn get_boolean(&mut self, var: Var) -> Result<bool, ScreenError> {
        Ok(self.values.get_boolean(var)?)
    }

    fn set_boolean(&mut self, var: Var, b: bool) -> Result<(), ScreenError> {
        self.values.set_boolean(var, b)?;
        self.invalidate();
        Ok(())
    }

    fn set_real_input_derivative(&mut self, var: Var, order: i32, x: f64) -> Result<(), ScreenError> {
        Ok(self.values.set_rate(var, order, x)?)
    }

    /// The rates of the coordinates: the states' own derivatives at the current time.
    fn get_real_output_derivative(&mut self, var: Var, _order: i32) -> Result<f64, ScreenError> {
        let o = self.outputs()?;
        match var {
            Var::x => Ok(o.x_dot),
            Var::y => Ok(o.y_dot),
            Var::alpha => Ok(o.alpha_dot),
            Var::phi => Ok(o.omega),
            Var::omega => Ok(o.omega_dot),
            _ => Err(HomeError::NoSuchValue { var, kind: "output derivative" }.into()),
        }
    }

    fn take_event(&mut self) -> Option<String> {
        self.event.take()
    }

    fn exit_initialization_mode(&mut self) -> Result<(), ScreenError> {
        self.values.params.validate_profile().map_err(|e| ScreenError::Model(ModelError::Param(e)))?;
        self.simulator().map(|_| ())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ScreenError> {
        let simulator = self.simulator.as_mut().ok_or(ScreenError::NotInitialized)?;
        simulator.step(h, &self.values.inputs)?;
        // The maxima bound the outputs at every communication point, not only on their grid.
        simulator.bound_maxima();
        // Interpolated inputs go on along their rates until set again (within their ranges).
        self.values.advance_inputs(h);
        self.outputs = None;
        self.measured = None;
        Ok(())
    }

    /// Every non-output variable (in value-reference order, the inputs with their rates): the
    /// parameters, settings and inputs, written once; then the simulator's snapshot, what the
    /// run changes, if there is one.
    fn write_state(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        self.values.write(&mut w);
        w.bool(self.simulator.is_some());
        if let Some(simulator) = &self.simulator {
            // The FMU state's envelope checks these bytes: the snapshot is its payload alone.
            simulator.write_snapshot(out);
        }
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ScreenError> {
        let mut r = Reader::new(bytes);
        let v = Values::read(&mut r)?;
        let snapshot = if r.bool()? { Some(r.take(SNAPSHOT_LEN)?) } else { None };
        r.finish()?;
        // The simulator is rebuilt from the state's values; changes only from here on, so that a
        // failure leaves the model as it was.
        let simulator =
            snapshot.map(|bytes| Simulator::from_snapshot(v.params, v.settings, v.inputs, bytes)).transpose()?;
        self.simulator = simulator;
        self.values = v;
        self.outputs = None;
        self.measured = None;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use screen_model::{Inputs, Params, Settings};

    fn started() -> Screen {
        let mut screen = Screen::new();
        for v in DESCRIPTION.variables {
            match v.start {
                fmi2_export::Start::Real(x) => screen.set_real(v.var, x),
                fmi2_export::Start::Integer(i) => screen.set_integer(v.var, i),
                fmi2_export::Start::Boolean(b) => screen.set_boolean(v.var, b),
                fmi2_export::Start::None => Ok(()),
                fmi2_export::Start::String(_) => panic!("no String variables"),
            }
            .unwrap();
        }
        screen
    }

    /// Setting `preset` sets the parameters it covers, says so once, and reads back.
    #[test]
    fn a_preset_sets_parameters_and_says_so() {
        let mut screen = started();
        screen.take_event();
        screen.set_integer(Var::preset, 1).unwrap();
        assert_ne!(screen.values.params, Params::throw_3_2());
        assert!(screen.take_event().is_some_and(|m| m.contains("paper_fit")));
        assert!(screen.take_event().is_none());
        assert_eq!(screen.get_integer(Var::preset).unwrap(), 1);
        screen.set_integer(Var::preset, 0).unwrap();
        assert_eq!(screen.values.params, Params::throw_3_2());
        assert!(screen.set_integer(Var::preset, 2).is_err());
    }

    #[test]
    fn start_values_are_the_models_defaults() {
        let screen = started();
        assert_eq!(screen.values.params, Params::throw_3_2());
        assert_eq!(screen.values.settings, Settings::default());
        assert_eq!(screen.values.inputs, Inputs::default());
    }

    #[test]
    fn every_named_parameter_has_its_variable() {
        let mut screen = started();
        for (symbol, value) in Params::throw_3_2().named() {
            let v = DESCRIPTION.variables.iter().find(|v| v.name == symbol).expect(symbol);
            assert_eq!(screen.get_real(v.var).unwrap(), value, "{symbol}");
        }
    }

    #[test]
    fn the_state_round_trips_before_and_after_initialization() {
        let mut screen = started();
        screen.set_real(Var::m_n, 20.0).unwrap();
        screen.set_real(Var::M, -3.0).unwrap();
        screen.set_real_input_derivative(Var::M, 1, 0.5).unwrap();
        let mut before = Vec::new();
        screen.write_state(&mut before);
        screen.exit_initialization_mode().unwrap();
        screen.do_step(0.0, 1e-3).unwrap();
        let mut after = Vec::new();
        screen.write_state(&mut after);

        let mut other = Screen::new();
        other.read_state(&after).unwrap();
        let mut again = Vec::new();
        other.write_state(&mut again);
        assert_eq!(after, again);
        other.read_state(&before).unwrap();
        assert!(other.simulator.is_none());
        assert_eq!(other.values.params.m_n, 20.0);
        assert_eq!(other.values.inputs.m_rate, 0.5);
    }

    #[test]
    fn bad_state_bytes_change_nothing() {
        let mut screen = started();
        screen.exit_initialization_mode().unwrap();
        let mut good = Vec::new();
        screen.write_state(&mut good);
        for n in [0, 8, good.len() - 1] {
            assert!(screen.read_state(&good[..n]).is_err(), "truncated to {n}");
        }
        // The snapshot's time made NaN: a state no simulator can have.
        let mut corrupt = good.clone();
        let snapshot = corrupt.len() - SNAPSHOT_LEN;
        corrupt[snapshot..snapshot + 8].copy_from_slice(&f64::NAN.to_le_bytes());
        assert!(matches!(screen.read_state(&corrupt), Err(ScreenError::Snapshot(_))));
        let mut now = Vec::new();
        screen.write_state(&mut now);
        assert_eq!(now, good);
    }

    #[test]
    fn an_unknown_integrator_is_named() {
        let mut screen = started();
        let e = screen.set_integer(Var::integrator, 3).unwrap_err();
        assert!(e.to_string().contains("integrator = 3"), "{e}");
    }
}
