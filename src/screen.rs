//! The screen model as an FMI model: its variables' values, and a simulator built from the
//! parameters when initialization ends (or earlier, when an output is read in
//! initialization mode).

use crate::error::ScreenError;
use crate::homes::{Source, Values};
use crate::presets;
use crate::variables::Var;
use fmi2_export::{Adapter, Changed, Fmu, HomeError, Reader, Table, Writer};
use screen_model::measure::running::Measured;
use screen_model::{ModelError, Outputs, Simulator, SNAPSHOT_LEN};

/// The SuspendedScreen FMU's instance: the values, the simulator built from them, and what the
/// adapter keeps beside it.
pub type Screen = Fmu<ScreenAdapter>;

#[derive(Default)]
pub struct ScreenAdapter {
    /// The outputs of the simulator's current state, computed when first read.
    outputs: Option<Outputs>,
    /// The running measures at the simulator's current time, read when first asked for.
    measured: Option<Measured>,
    /// What the last call did beyond setting its variable, for the log.
    event: Option<String>,
}

fn outputs(screen: &mut Screen) -> Result<Outputs, ScreenError> {
    if let Some(outputs) = screen.own.outputs {
        return Ok(outputs);
    }
    let inputs = screen.values.inputs;
    let simulator = screen.built()?;
    // Outputs with the inputs as set now, not as they were at the last step's end.
    simulator.set_inputs(&inputs);
    let outputs = simulator.outputs();
    Ok(*screen.own.outputs.insert(outputs))
}

fn measured(screen: &mut Screen) -> Result<Measured, ScreenError> {
    if let Some(measured) = screen.own.measured {
        return Ok(measured);
    }
    let measured = screen.built()?.measures();
    Ok(*screen.own.measured.insert(measured))
}

impl Adapter for ScreenAdapter {
    type Values = Values;
    type Run = Simulator;
    /// The snapshot's bytes, if the state has a simulator.
    type Saved<'a> = Option<&'a [u8]>;
    type Error = ScreenError;

    fn build(values: &Values) -> Result<Simulator, ScreenError> {
        Ok(Simulator::new(values.params, values.settings)?)
    }

    /// A parameter or setting changed: the simulator is built anew, its measures read anew; an
    /// input: the outputs.
    fn stale(screen: &mut Screen, changed: Changed) {
        if changed == Changed::Parameter {
            screen.own.measured = None;
        }
        screen.own.outputs = None;
    }

    fn compute(screen: &mut Screen, source: Source) -> Result<f64, ScreenError> {
        match source {
            Source::Output(field) => outputs(screen).map(|o| field(&o)),
            Source::Record(field) => measured(screen).map(|m| field(&m)),
        }
    }

    /// `preset` sets the parameters it covers, and says so.
    fn integer_set(screen: &mut Screen, var: Var, i: i32) -> Result<(), ScreenError> {
        if var == Var::preset {
            screen.own.event = Some(presets::apply(i, &mut screen.values)?);
        }
        Ok(())
    }

    /// `t_since`, the one tunable parameter, moved in place in the running measures.
    fn tune(screen: &mut Screen, var: Var, x: f64) -> Result<(), ScreenError> {
        let simulator = screen.running()?;
        match var {
            Var::t_since => simulator.set_t_since(fmi2_export::ahead("t_since", x, simulator.time())?)?,
            _ => return Err(HomeError::NoSuchValue { var, kind: "tunable Real" }.into()),
        }
        screen.values.set_real(var, x)?;
        screen.own.measured = None;
        Ok(())
    }

    /// The rates of the coordinates: the states' own derivatives at the current time.
    fn output_derivative(screen: &mut Screen, var: Var, _order: i32) -> Result<f64, ScreenError> {
        let o = outputs(screen)?;
        match var {
            Var::x => Ok(o.x_dot),
            Var::y => Ok(o.y_dot),
            Var::alpha => Ok(o.alpha_dot),
            Var::phi => Ok(o.omega),
            Var::omega => Ok(o.omega_dot),
            _ => Err(HomeError::NoSuchValue { var, kind: "output derivative" }.into()),
        }
    }

    fn event(screen: &mut Screen) -> Option<String> {
        screen.own.event.take()
    }

    fn initialize(screen: &mut Screen) -> Result<(), ScreenError> {
        screen.values.params.validate_profile().map_err(|e| ScreenError::Model(ModelError::Param(e)))?;
        screen.built().map(|_| ())
    }

    fn step(screen: &mut Screen, _t: f64, h: f64) -> Result<(), ScreenError> {
        let inputs = screen.values.inputs;
        let simulator = screen.running()?;
        simulator.step(h, &inputs)?;
        // The maxima bound the outputs at every communication point, not only on their grid.
        simulator.bound_maxima();
        // Interpolated inputs go on along their rates until set again (within their ranges).
        screen.values.advance_inputs(h);
        screen.own.outputs = None;
        screen.own.measured = None;
        Ok(())
    }

    /// After the values, the parameters, settings and inputs written once: the simulator's
    /// snapshot, what the run changes, if there is one.
    fn write_run(screen: &Screen, out: &mut Vec<u8>) {
        Writer(out).bool(screen.run.is_some());
        if let Some(simulator) = &screen.run {
            // The FMU state's envelope checks these bytes: the snapshot is its payload alone.
            simulator.write_snapshot(out);
        }
    }

    fn read_run<'a>(_values: &Values, r: &mut Reader<'a>) -> Result<Option<&'a [u8]>, ScreenError> {
        Ok(if r.bool()? { Some(r.take(SNAPSHOT_LEN)?) } else { None })
    }

    /// The simulator is rebuilt from the state's values; changes only from here on, so that a
    /// failure leaves the model as it was.
    fn restore(screen: &mut Screen, v: Values, snapshot: Option<&[u8]>) -> Result<(), ScreenError> {
        let simulator =
            snapshot.map(|bytes| Simulator::from_snapshot(v.params, v.settings, v.inputs, bytes)).transpose()?;
        screen.run = simulator;
        screen.values = v;
        screen.own.outputs = None;
        screen.own.measured = None;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::DESCRIPTION;
    use fmi2_export::Slave;
    use screen_model::{Inputs, Params, Settings};

    fn started() -> Screen {
        fmi2_export::started().unwrap()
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
        assert!(other.run.is_none());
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
