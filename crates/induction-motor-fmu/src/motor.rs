//! The motor as an FMI model: its parameter values, the shaft speed input, and the drive built
//! from the parameters when initialization ends (or earlier, when an output is read during
//! initialization).

use crate::error::MotorError;
use crate::homes::{Source, Values};
use crate::variables::Var;
use drives::{Drive, Outputs, Peaks, MAX_FLUXES};
use fmi2_export::{communication_tolerance, Adapter, Changed, Fmu, HomeError, NotInitialized, Reader, Table, Writer};

/// The InductionMotor FMU's instance: the values, the drive built from them, and what the
/// adapter keeps beside it.
pub type Motor = Fmu<MotorAdapter>;

#[derive(Default)]
pub struct MotorAdapter {
    /// Time of the drive's state, s. The layer passes each step's start; before the first step
    /// the drive is at its initial state, evaluated at 0.
    t: f64,
    peaks: Peaks,
}

/// The drive's outputs at the current time and speed.
fn outputs(motor: &mut Motor) -> Result<Outputs, MotorError> {
    let (t, omega) = (motor.own.t, motor.values.omega);
    Ok(motor.built()?.outputs(t, omega))
}

impl Adapter for MotorAdapter {
    type Values = Values;
    type Run = Drive;
    /// The time, the peaks and the drive with its fluxes, if built.
    type Saved<'a> = (f64, Peaks, Option<Drive>);
    type Error = MotorError;

    fn build(values: &Values) -> Result<Drive, MotorError> {
        Ok(Drive::new(&values.params)?)
    }

    /// A parameter changed: the drive is built anew and its peaks start again.
    fn stale(motor: &mut Motor, changed: Changed) {
        if changed == Changed::Parameter {
            motor.own.peaks = Peaks::default();
        }
    }

    fn compute(motor: &mut Motor, source: Source) -> Result<f64, MotorError> {
        match source {
            Source::Output(field) => Ok(field(&outputs(motor)?)),
            // The peaks include the value as read now.
            Source::Record(field) => {
                let now = outputs(motor)?;
                Ok(field(&motor.own.peaks.with(&now)))
            }
        }
    }

    /// `t_off`, the one tunable parameter, moved in place in the drive's supply program.
    fn tune(motor: &mut Motor, var: Var, x: f64) -> Result<(), MotorError> {
        let t = motor.own.t;
        let drive = motor.running()?;
        match var {
            Var::t_off => drive.program_mut().set_t_off(fmi2_export::ahead("t_off", x, t)?)?,
            _ => return Err(HomeError::NoSuchValue { var, kind: "tunable Real" }.into()),
        }
        motor.values.set_real(var, x)?;
        Ok(())
    }

    /// `dM/dt` with the speed's rate as set by `fmi2SetRealInputDerivatives`.
    fn output_derivative(motor: &mut Motor, var: Var, _order: i32) -> Result<f64, MotorError> {
        let (t, omega, omega_rate) = (motor.own.t, motor.values.omega, motor.values.omega_rate);
        match var {
            Var::M => Ok(motor.built()?.moment_rate(t, omega, omega_rate)),
            _ => Err(HomeError::NoSuchValue { var, kind: "output derivative" }.into()),
        }
    }

    fn step(motor: &mut Motor, t: f64, h: f64) -> Result<(), MotorError> {
        let (start, end) = (motor.values.omega, motor.values.omega + motor.values.omega_rate * h);
        let drive = motor.run.as_mut().ok_or(NotInitialized)?;
        // A communication point that the layer takes for the current time, if it is that close
        // to a supply instant, is the instant: every master switches at the same point.
        let [from, to] = [t, t + h].map(|s| drive.program().snap(s, communication_tolerance(s)));
        motor.own.peaks.advance(drive, from, to - from, start, end);
        motor.own.t = to;
        Ok(())
    }

    /// After the parameters and the input with its rate: the time, the peaks, then the flux
    /// linkages if the drive is built.
    fn write_run(motor: &Motor, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        for x in [motor.own.t, motor.own.peaks.m, motor.own.peaks.i_s] {
            w.f64(x);
        }
        w.u64(motor.own.peaks.next);
        w.bool(motor.run.is_some());
        if let Some(drive) = &motor.run {
            drive.state().iter().for_each(|&x| w.f64(x));
        }
    }

    /// The fallible part first: a failure leaves the model as it was.
    fn read_run<'a>(values: &Values, r: &mut Reader<'a>) -> Result<(f64, Peaks, Option<Drive>), MotorError> {
        let t = r.f64()?;
        let peaks = Peaks { m: r.f64()?, i_s: r.f64()?, next: r.u64()? };
        let drive = match r.bool()? {
            true => {
                let mut drive = Drive::new(&values.params)?;
                // As many fluxes as the selected drive has.
                let mut psi = [0.0; MAX_FLUXES];
                let n = drive.state().len();
                for x in &mut psi[..n] {
                    *x = r.f64()?;
                }
                drive.set_state(&psi[..n]);
                Some(drive)
            }
            false => None,
        };
        Ok((t, peaks, drive))
    }

    fn restore(motor: &mut Motor, values: Values, (t, peaks, drive): Self::Saved<'_>) -> Result<(), MotorError> {
        *motor = Fmu { values, run: drive, own: MotorAdapter { t, peaks } };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use drives::{DriveModel, DriveParams, Sense};
    use fmi2_export::Slave;

    /// A model with the modelDescription's start values applied, as the layer does.
    fn started() -> Motor {
        fmi2_export::started().unwrap()
    }

    #[test]
    fn start_values_are_the_drive_crates_defaults() {
        assert_eq!(started().values.params, DriveParams::default());
        let p = DriveParams::default();
        assert_eq!(p.kloss_law(), drives::Kloss::default(), "docs/model.md's Kloss law, braking at the default U_dc");
        assert_eq!(p.supply(), drives::Mains::default());
        assert_eq!(p.machine, drives::Machine::default());
        assert_eq!(p.double_cage, drives::DoubleCage::default());
        assert_eq!(p.model, DriveModel::DoubleCage);
    }

    #[test]
    fn the_state_carries_each_drives_own_fluxes() {
        let bytes = |model: DriveModel| {
            let mut motor = started();
            motor.set_integer(Var::drive_model, model.code()).unwrap();
            motor.set_real(Var::omega, -60.0).unwrap();
            motor.exit_initialization_mode().unwrap();
            motor.do_step(0.0, 0.05).unwrap();
            let mut out = Vec::new();
            motor.write_state(&mut out);
            (motor, out)
        };
        let (_, single) = bytes(DriveModel::Dq);
        let (mut double, state) = bytes(DriveModel::DoubleCage);
        assert_eq!(state.len(), single.len() + 2 * 8, "two more flux linkages");
        let mut other = Motor::new();
        other.read_state(&state).unwrap();
        for motor in [&mut double, &mut other] {
            motor.do_step(0.05, 0.05).unwrap();
        }
        assert_eq!(other.get_real(Var::M).unwrap(), double.get_real(Var::M).unwrap());
        assert_eq!(other.get_real(Var::I_s).unwrap(), double.get_real(Var::I_s).unwrap());
    }

    #[test]
    fn the_state_round_trips_before_and_after_initialization() {
        let mut motor = started();
        motor.set_integer(Var::sense, 1).unwrap();
        motor.set_real(Var::omega, 30.0).unwrap();
        let mut before = Vec::new();
        motor.write_state(&mut before);
        motor.exit_initialization_mode().unwrap();
        motor.do_step(0.0, 0.01).unwrap();
        let mut after = Vec::new();
        motor.write_state(&mut after);

        let mut other = Motor::new();
        other.read_state(&after).unwrap();
        let mut again = Vec::new();
        other.write_state(&mut again);
        assert_eq!(after, again);
        assert_eq!(other.get_real(Var::M).unwrap(), motor.get_real(Var::M).unwrap());
        other.read_state(&before).unwrap();
        assert!(other.run.is_none());
        assert_eq!(other.values.params.sense, Sense::Positive);
    }

    #[test]
    fn bad_bytes_and_bad_codes_change_nothing() {
        let mut motor = started();
        motor.exit_initialization_mode().unwrap();
        let mut good = Vec::new();
        motor.write_state(&mut good);
        for n in [0, 8, good.len() - 1] {
            assert!(motor.read_state(&good[..n]).is_err(), "truncated to {n}");
        }
        let e = motor.set_integer(Var::sense, 0).unwrap_err();
        assert!(e.to_string().contains("sense = 0"), "{e}");
        let mut now = Vec::new();
        motor.write_state(&mut now);
        assert_eq!(now, good);
    }

    #[test]
    fn the_kloss_law_follows_the_speed_as_set_and_stops_at_t_off() {
        let mut motor = started();
        motor.set_integer(Var::drive_model, DriveModel::Kloss.code()).unwrap();
        motor.exit_initialization_mode().unwrap();
        let law = drives::Kloss::default();
        motor.set_real(Var::omega, -80.0).unwrap();
        assert_eq!(motor.get_real(Var::M).unwrap(), law.moment(-80.0));
        motor.do_step(0.0, 15.0).unwrap();
        assert_eq!(motor.get_real(Var::M).unwrap(), 0.0, "off at t_off = 15 s");
    }
}
