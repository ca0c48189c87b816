//! The drive the parameters select ([`DriveParams`]): the Kloss law (no state),
//! the single-cage dq machine (four flux linkages) or the double-cage one (six), all under the
//! same supply program.

use crate::drive_params::{DriveModel, DriveParams};
use crate::{DoubleCageMotor, InductionMotor, Kloss, Outputs, ParamError, Phase, Program, Start};

/// The most flux linkages a drive has (the double cage's six).
pub const MAX_FLUXES: usize = 6;

/// The selected drive, built from its parameters.
pub enum Drive {
    Kloss { law: Kloss, program: Program },
    Dq(InductionMotor),
    DoubleCage(DoubleCageMotor),
}

impl Drive {
    /// The selected drive after checking every parameter it uses (the single cage's machine
    /// constants too for the Kloss law: its braking comes from them).
    pub fn new(p: &DriveParams) -> Result<Drive, ParamError> {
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
            DriveModel::DoubleCage => DoubleCageMotor::new(p.double_cage, p.supply(), program).map(Drive::DoubleCage),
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
            Drive::DoubleCage(motor) => motor.outputs(t),
        }
    }

    /// The supply program.
    pub fn program(&self) -> &Program {
        match self {
            Drive::Kloss { program, .. } => program,
            Drive::Dq(motor) => motor.program(),
            Drive::DoubleCage(motor) => motor.program(),
        }
    }

    /// The supply program, to move its tunable switch-off.
    pub fn program_mut(&mut self) -> &mut Program {
        match self {
            Drive::Kloss { program, .. } => program,
            Drive::Dq(motor) => motor.program_mut(),
            Drive::DoubleCage(motor) => motor.program_mut(),
        }
    }

    /// `dM/dt` at time `t`, shaft speed `omega` and its rate `omega_rate` (rad/s²): the law's
    /// own derivative (the Kloss curve's slope along the speed and the V/f ramp, the dq
    /// model's from its state derivatives), N·m/s.
    pub fn moment_rate(&self, t: f64, omega: f64, omega_rate: f64) -> f64 {
        match self {
            Drive::Kloss { law, program } => {
                let phase = program.phase(t);
                let ratio_rate = match (phase, program.start) {
                    (Phase::Ac { ratio, .. }, Start::Ramp { t_ramp, .. }) if ratio < 1.0 => 1.0 / t_ramp,
                    _ => 0.0,
                };
                law.moment_rate_in(phase, ratio_rate, omega, omega_rate)
            }
            Drive::Dq(motor) => motor.moment_rate(t, omega),
            Drive::DoubleCage(motor) => motor.moment_rate(t, omega),
        }
    }

    /// Advances from `t` by `h` while the speed goes linearly from `omega_start` to `omega_end`.
    pub fn advance(&mut self, t: f64, h: f64, omega_start: f64, omega_end: f64) {
        match self {
            Drive::Kloss { .. } => {}
            Drive::Dq(motor) => motor.advance(t, h, omega_start, omega_end),
            Drive::DoubleCage(motor) => motor.advance(t, h, omega_start, omega_end),
        }
    }

    /// The flux linkages (none for the Kloss law), V·s.
    pub fn state(&self) -> &[f64] {
        match self {
            Drive::Kloss { .. } => &[],
            Drive::Dq(motor) => motor.fluxes(),
            Drive::DoubleCage(motor) => motor.fluxes(),
        }
    }

    /// Restores fluxes taken by [`state`](Self::state) (as many as it gave).
    pub fn set_state(&mut self, psi: &[f64]) {
        match self {
            Drive::Kloss { .. } => {}
            Drive::Dq(motor) => psi.try_into().into_iter().for_each(|x| motor.set_state(x)),
            Drive::DoubleCage(motor) => psi.try_into().into_iter().for_each(|x| motor.set_state(x)),
        }
    }
}
