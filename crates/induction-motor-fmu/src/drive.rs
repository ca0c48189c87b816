//! The drive the parameters select, built when initialization ends: the Kloss law (no state)
//! or the dq machine (four flux linkages), both under the same supply program.

use crate::params::Params;
use drives::{InductionMotor, Kloss, Outputs, ParamError, Phase, Program};

/// The `drive_model` codes of the modelDescription.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriveModel {
    /// The static Kloss characteristic (code 1).
    Kloss,
    /// The fifth-order dq induction machine (code 2).
    Dq,
}

impl DriveModel {
    pub fn code(self) -> i32 {
        match self {
            DriveModel::Kloss => 1,
            DriveModel::Dq => 2,
        }
    }

    pub fn of(code: i32) -> Option<Self> {
        match code {
            1 => Some(DriveModel::Kloss),
            2 => Some(DriveModel::Dq),
            _ => None,
        }
    }
}

pub enum Drive {
    Kloss { law: Kloss, program: Program },
    Dq(InductionMotor),
}

impl Drive {
    /// The selected drive after checking every parameter it uses (the machine constants too
    /// for the Kloss law: its braking comes from them).
    pub fn new(p: &Params) -> Result<Drive, ParamError> {
        let program = p.program();
        match p.model {
            DriveModel::Kloss => {
                p.machine.validate()?;
                program.validate()?;
                let law = p.kloss_law();
                law.validate()?;
                Ok(Drive::Kloss { law, program })
            }
            DriveModel::Dq => InductionMotor::new(p.machine, p.supply(), program).map(Drive::Dq),
        }
    }

    /// Moment, current and power at time `t` and shaft speed `omega`.
    pub fn outputs(&self, t: f64, omega: f64) -> Outputs {
        match self {
            Drive::Kloss { law, program } => {
                let phase = program.phase(t);
                let m = law.moment_in(phase, omega);
                // A moment law has no current; its power is the air-gap power M·(field speed).
                let p_el = match phase {
                    Phase::Ac { ratio, .. } => m * ratio * law.synchronous_speed(),
                    Phase::Off | Phase::Dc { .. } => 0.0,
                };
                Outputs { m, i_s: 0.0, p_el }
            }
            Drive::Dq(motor) => motor.outputs(t),
        }
    }

    /// The supply program.
    pub fn program(&self) -> &Program {
        match self {
            Drive::Kloss { program, .. } => program,
            Drive::Dq(motor) => motor.program(),
        }
    }

    /// Advances from `t` by `h` while the speed goes linearly from `omega_start` to `omega_end`.
    pub fn advance(&mut self, t: f64, h: f64, omega_start: f64, omega_end: f64) {
        if let Drive::Dq(motor) = self {
            motor.advance(t, h, omega_start, omega_end);
        }
    }

    /// The flux linkages (zero for the Kloss law, which has none), V·s.
    pub fn state(&self) -> [f64; 4] {
        match self {
            Drive::Kloss { .. } => [0.0; 4],
            Drive::Dq(motor) => motor.state(),
        }
    }

    pub fn set_state(&mut self, psi: [f64; 4]) {
        if let Drive::Dq(motor) = self {
            motor.set_state(psi);
        }
    }
}
