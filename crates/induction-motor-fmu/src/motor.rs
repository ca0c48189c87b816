//! The motor as an FMI model: its parameter values, the shaft speed input, and the drive built
//! from the parameters when initialization ends (or earlier, when an output is read during
//! initialization).

use crate::error::MotorError;
use crate::homes::{home, Home};
use crate::variables::{Var, DESCRIPTION};
use drives::{Drive, DriveModel, DriveParams, Outputs, Peaks, Sense, MAX_FLUXES};
use fmi2_export::{communication_tolerance, Description, Reader, Slave, Unsupported, Writer};

pub struct Motor {
    params: DriveParams,
    /// `omega`: shaft speed as set, rad/s.
    omega: f64,
    /// `d omega/dt` over the next step as set by `fmi2SetRealInputDerivatives`, rad/s².
    omega_rate: f64,
    /// Time of the drive's state, s. The layer passes each step's start; before the first step
    /// the drive is at its initial state, evaluated at 0.
    t: f64,
    /// `None` until built, and again after a parameter changes.
    drive: Option<Drive>,
    peaks: Peaks,
}

fn sense_code(sense: Sense) -> i32 {
    sense.sign() as i32
}

fn sense_of(code: i32) -> Option<Sense> {
    match code {
        1 => Some(Sense::Positive),
        -1 => Some(Sense::Negative),
        _ => None,
    }
}

/// The parameter values as Integers, or `None` for a variable that is not one.
fn integer(p: &DriveParams, var: Var) -> Option<i32> {
    match home(var) {
        Home::Model => Some(p.model.code()),
        Home::Sense => Some(sense_code(p.sense)),
        Home::PolePairs(field) => {
            let mut copy = *p;
            Some(*field(&mut copy) as i32)
        }
        Home::Real(_) | Home::Input | Home::Output(_) | Home::Peak(_) => None,
    }
}

fn set_integer(p: &mut DriveParams, var: Var, value: i32) -> Result<(), MotorError> {
    let bad = MotorError::Code { var, value };
    match home(var) {
        Home::Model => p.model = DriveModel::of(value).ok_or(bad)?,
        Home::Sense => p.sense = sense_of(value).ok_or(bad)?,
        Home::PolePairs(field) => *field(p) = u32::try_from(value).ok().filter(|&n| n > 0).ok_or(bad)?,
        Home::Real(_) | Home::Input | Home::Output(_) | Home::Peak(_) => {
            return Err(MotorError::NoSuchValue { var, kind: "Integer" })
        }
    }
    Ok(())
}

impl Motor {
    fn drive(&mut self) -> Result<&mut Drive, MotorError> {
        let drive = match self.drive.take() {
            Some(d) => d,
            None => Drive::new(&self.params)?,
        };
        Ok(self.drive.insert(drive))
    }

    fn outputs(&mut self) -> Result<Outputs, MotorError> {
        let (t, omega) = (self.t, self.omega);
        Ok(self.drive()?.outputs(t, omega))
    }
}

impl Slave for Motor {
    type Var = Var;
    type Error = MotorError;
    const DESCRIPTION: &'static Description<Var> = &DESCRIPTION;

    fn new() -> Self {
        Motor {
            params: DriveParams::default(),
            omega: 0.0,
            omega_rate: 0.0,
            t: 0.0,
            drive: None,
            peaks: Peaks::default(),
        }
    }

    fn get_real(&mut self, var: Var) -> Result<f64, MotorError> {
        match home(var) {
            Home::Real(field) => Ok(*field(&mut self.params)),
            Home::Input => Ok(self.omega),
            Home::Output(field) => self.outputs().map(|o| field(&o)),
            Home::Peak(field) => Ok(field(&self.peaks)),
            Home::Model | Home::Sense | Home::PolePairs(_) => Err(MotorError::NoSuchValue { var, kind: "Real" }),
        }
    }

    fn set_real(&mut self, var: Var, x: f64) -> Result<(), MotorError> {
        match home(var) {
            Home::Real(field) => *field(&mut self.params) = x,
            Home::Input => {
                self.omega = x;
                return Ok(());
            }
            _ => return Err(MotorError::NoSuchValue { var, kind: "settable Real" }),
        }
        self.drive = None;
        self.peaks = Peaks::default();
        Ok(())
    }

    fn get_integer(&mut self, var: Var) -> Result<i32, MotorError> {
        integer(&self.params, var).ok_or(MotorError::NoSuchValue { var, kind: "Integer" })
    }

    fn set_integer(&mut self, var: Var, value: i32) -> Result<(), MotorError> {
        set_integer(&mut self.params, var, value)?;
        self.drive = None;
        self.peaks = Peaks::default();
        Ok(())
    }

    /// First derivatives of the speed only: it changes linearly over a step.
    fn set_real_input_derivative(&mut self, var: Var, order: i32, x: f64) -> Result<(), MotorError> {
        match home(var) {
            Home::Input if order == 1 => self.omega_rate = x,
            Home::Input => return Err(Unsupported("input derivatives of order 2 and above").into()),
            _ => return Err(MotorError::NoSuchValue { var, kind: "input derivative" }),
        }
        Ok(())
    }

    /// `dM/dt` with the speed's rate as set by `fmi2SetRealInputDerivatives`.
    fn get_real_output_derivative(&mut self, var: Var, _order: i32) -> Result<f64, MotorError> {
        let (t, omega, omega_rate) = (self.t, self.omega, self.omega_rate);
        match home(var) {
            Home::Output(_) if var == Var::M => Ok(self.drive()?.moment_rate(t, omega, omega_rate)),
            _ => Err(MotorError::NoSuchValue { var, kind: "output derivative" }),
        }
    }

    fn exit_initialization_mode(&mut self) -> Result<(), MotorError> {
        self.drive().map(|_| ())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), MotorError> {
        let (start, end) = (self.omega, self.omega + self.omega_rate * h);
        let drive = self.drive.as_mut().ok_or(MotorError::NotInitialized)?;
        // A communication point that the layer takes for the current time, if it is that close
        // to a supply instant, is the instant: every master switches at the same point.
        let [from, to] = [t, t + h].map(|s| drive.program().snap(s, communication_tolerance(s)));
        self.peaks.advance(drive, from, to - from, start, end);
        self.t = to;
        Ok(())
    }

    /// Every parameter (in value-reference order), the input and its rate, the time, then the
    /// flux linkages if the drive is built.
    fn write_state(&self, out: &mut Vec<u8>) {
        let mut p = self.params;
        let mut w = Writer(out);
        for variable in DESCRIPTION.variables {
            match home(variable.var) {
                Home::Real(field) => w.f64(*field(&mut p)),
                Home::Model | Home::Sense | Home::PolePairs(_) => w.u32(integer(&p, variable.var).unwrap_or(0) as u32),
                Home::Input | Home::Output(_) | Home::Peak(_) => {}
            }
        }
        for x in [self.omega, self.omega_rate, self.t, self.peaks.m, self.peaks.i_s] {
            w.f64(x);
        }
        w.u64(self.peaks.next);
        w.bool(self.drive.is_some());
        if let Some(drive) = &self.drive {
            drive.state().iter().for_each(|&x| w.f64(x));
        }
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), MotorError> {
        let mut p = DriveParams::default();
        let mut r = Reader::new(bytes);
        for variable in DESCRIPTION.variables {
            match home(variable.var) {
                Home::Real(field) => *field(&mut p) = r.f64()?,
                Home::Model | Home::Sense | Home::PolePairs(_) => set_integer(&mut p, variable.var, r.u32()? as i32)?,
                Home::Input | Home::Output(_) | Home::Peak(_) => {}
            }
        }
        let (omega, omega_rate, t) = (r.f64()?, r.f64()?, r.f64()?);
        let peaks = Peaks { m: r.f64()?, i_s: r.f64()?, next: r.u64()? };
        // The fallible part first: a failure leaves the model as it was.
        let drive = match r.bool()? {
            true => {
                let mut drive = Drive::new(&p)?;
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
        *self = Motor { params: p, omega, omega_rate, t, drive, peaks };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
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
        assert_eq!(started().params, DriveParams::default());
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
        assert_eq!(other.params.sense, Sense::Positive);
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
