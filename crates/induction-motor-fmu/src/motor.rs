//! The motor as an FMI model: its parameter values, the shaft speed input, and the drive built
//! from the parameters when initialization ends (or earlier, when an output is read during
//! initialization).

use crate::error::MotorError;
use crate::homes::{Source, Values};
use crate::variables::{Var, DESCRIPTION};
use drives::{Drive, Outputs, Peaks, MAX_FLUXES};
use fmi2_export::{communication_tolerance, Changed, Description, Got, HomeError, Reader, Slave, Table, Writer};

pub struct Motor {
    values: Values,
    /// Time of the drive's state, s. The layer passes each step's start; before the first step
    /// the drive is at its initial state, evaluated at 0.
    t: f64,
    /// `None` until built, and again after a parameter changes.
    drive: Option<Drive>,
    peaks: Peaks,
}

impl Motor {
    fn drive(&mut self) -> Result<&mut Drive, MotorError> {
        let drive = match self.drive.take() {
            Some(d) => d,
            None => Drive::new(&self.values.params)?,
        };
        Ok(self.drive.insert(drive))
    }

    fn outputs(&mut self) -> Result<Outputs, MotorError> {
        let (t, omega) = (self.t, self.values.omega);
        Ok(self.drive()?.outputs(t, omega))
    }

    /// A parameter changed: the drive must be built anew and its peaks start again.
    fn invalidate(&mut self) {
        self.drive = None;
        self.peaks = Peaks::default();
    }
}

impl Slave for Motor {
    type Var = Var;
    type Error = MotorError;
    const DESCRIPTION: &'static Description<Var> = &DESCRIPTION;

    fn new() -> Self {
        Motor { values: Values::default(), t: 0.0, drive: None, peaks: Peaks::default() }
    }

    fn get_real(&mut self, var: Var) -> Result<f64, MotorError> {
        match self.values.get_real(var)? {
            Got::Stored(x) => Ok(x),
            Got::Computed(Source::Output(field)) => self.outputs().map(|o| field(&o)),
            Got::Computed(Source::Peak(field)) => {
                let now = self.outputs()?;
                Ok(field(&self.peaks.with(&now)))
            }
        }
    }

    fn set_real(&mut self, var: Var, x: f64) -> Result<(), MotorError> {
        if self.values.set_real(var, x)? == Changed::Parameter {
            self.invalidate();
        }
        Ok(())
    }

    /// `t_off`, the one tunable parameter, moved in place in the drive's supply program.
    fn tune_real(&mut self, var: Var, x: f64) -> Result<(), MotorError> {
        let drive = self.drive.as_mut().ok_or(MotorError::NotInitialized)?;
        match var {
            Var::t_off => drive.program_mut().set_t_off(fmi2_export::ahead("t_off", x, self.t)?)?,
            _ => return Err(HomeError::NoSuchValue { var, kind: "tunable Real" }.into()),
        }
        self.values.set_real(var, x)?;
        Ok(())
    }

    fn get_integer(&mut self, var: Var) -> Result<i32, MotorError> {
        Ok(self.values.get_integer(var)?)
    }

    fn set_integer(&mut self, var: Var, value: i32) -> Result<(), MotorError> {
        self.values.set_integer(var, value)?;
        self.invalidate();
        Ok(())
    }

    /// First derivatives of the speed only: it changes linearly over a step.
    fn set_real_input_derivative(&mut self, var: Var, order: i32, x: f64) -> Result<(), MotorError> {
        Ok(self.values.set_rate(var, order, x)?)
    }

    /// `dM/dt` with the speed's rate as set by `fmi2SetRealInputDerivatives`.
    fn get_real_output_derivative(&mut self, var: Var, _order: i32) -> Result<f64, MotorError> {
        let (t, omega, omega_rate) = (self.t, self.values.omega, self.values.omega_rate);
        match var {
            Var::M => Ok(self.drive()?.moment_rate(t, omega, omega_rate)),
            _ => Err(HomeError::NoSuchValue { var, kind: "output derivative" }.into()),
        }
    }

    fn exit_initialization_mode(&mut self) -> Result<(), MotorError> {
        self.drive().map(|_| ())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), MotorError> {
        let (start, end) = (self.values.omega, self.values.omega + self.values.omega_rate * h);
        let drive = self.drive.as_mut().ok_or(MotorError::NotInitialized)?;
        // A communication point that the layer takes for the current time, if it is that close
        // to a supply instant, is the instant: every master switches at the same point.
        let [from, to] = [t, t + h].map(|s| drive.program().snap(s, communication_tolerance(s)));
        self.peaks.advance(drive, from, to - from, start, end);
        self.t = to;
        Ok(())
    }

    /// Every parameter and the input with its rate (in value-reference order), the time, the
    /// peaks, then the flux linkages if the drive is built.
    fn write_state(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        self.values.write(&mut w);
        for x in [self.t, self.peaks.m, self.peaks.i_s] {
            w.f64(x);
        }
        w.u64(self.peaks.next);
        w.bool(self.drive.is_some());
        if let Some(drive) = &self.drive {
            drive.state().iter().for_each(|&x| w.f64(x));
        }
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), MotorError> {
        let mut r = Reader::new(bytes);
        let values = Values::read(&mut r)?;
        let t = r.f64()?;
        let peaks = Peaks { m: r.f64()?, i_s: r.f64()?, next: r.u64()? };
        // The fallible part first: a failure leaves the model as it was.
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
        r.finish()?;
        *self = Motor { values, t, drive, peaks };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use drives::{DriveModel, DriveParams, Sense};
    use fmi2_export::Start;

    /// A model with the modelDescription's start values applied, as the layer does.
    fn started() -> Motor {
        let mut motor = Motor::new();
        for v in DESCRIPTION.variables {
            match v.start {
                Start::Real(x) => motor.set_real(v.var, x),
                Start::Integer(i) => motor.set_integer(v.var, i),
                Start::None => Ok(()),
                Start::Boolean(_) | Start::String(_) => panic!("no Boolean or String variables"),
            }
            .unwrap();
        }
        motor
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
        assert!(other.drive.is_none());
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
