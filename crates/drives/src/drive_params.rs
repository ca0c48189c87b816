//! The parameters of a selectable drive, under the symbols of docs/model.md: which law, its
//! sense, the supply program and the constants of every law.

use crate::{BrakeCurve, DcBraking, DoubleCage, Kloss, Machine, Mains, Program, Sense, Start};

/// Which drive law turns the shaft, with its code (the InductionMotor FMU's `drive_model`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriveModel {
    /// The static Kloss characteristic (code 1).
    Kloss,
    /// The fifth-order dq induction machine with a single cage (code 2).
    Dq,
    /// The dq induction machine with a double-cage rotor (code 3, the default).
    DoubleCage,
}

impl DriveModel {
    pub fn code(self) -> i32 {
        match self {
            DriveModel::Kloss => 1,
            DriveModel::Dq => 2,
            DriveModel::DoubleCage => 3,
        }
    }

    pub fn of(code: i32) -> Option<Self> {
        match code {
            1 => Some(DriveModel::Kloss),
            2 => Some(DriveModel::Dq),
            3 => Some(DriveModel::DoubleCage),
            _ => None,
        }
    }
}

/// Everything that selects and describes a drive under its supply program; the defaults are
/// the InductionMotor FMU's start values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveParams {
    /// Which drive law turns the shaft.
    pub model: DriveModel,
    /// Drive sense of both laws (the Kloss curve's sign, the dq model's phase sequence).
    pub sense: Sense,
    /// `t_on`: switch-on time, s.
    pub t_on: f64,
    /// `t_off`: switch-off time, s.
    pub t_off: f64,
    /// `t_ramp`: V/f ramp duration, s; 0 is a direct-on-line start.
    pub t_ramp: f64,
    /// `boost`: ramp voltage at zero frequency as a fraction of rated, 1.
    pub boost: f64,
    /// `U_dc`: DC-injection braking voltage, V.
    pub u_dc: f64,
    /// `t_dc`: DC-injection duration after `t_off`, s; 0 is free coasting.
    pub t_dc: f64,
    /// `|omega_s|`, `|M_k|`, `s_k` of the Kloss law (its sense and brake come from the fields here).
    pub kloss: Kloss,
    /// `R_s`, `R_r`, `L_ls`, `L_lr`, `L_m`, `p` of the single-cage dq model (also the Kloss
    /// law's braking).
    pub machine: Machine,
    /// The double-cage dq model's own constants (`double_*`).
    pub double_cage: DoubleCage,
    /// `U`, `f` of the supply (its sense comes from `sense`).
    pub mains: Mains,
}

impl Default for DriveParams {
    fn default() -> Self {
        DriveParams {
            model: DriveModel::DoubleCage,
            sense: Sense::Negative,
            t_on: 0.0,
            t_off: 15.0,
            t_ramp: 0.0,
            // About the stator-resistance drop at rated current, relative to the rated voltage.
            boost: 0.05,
            u_dc: DcBraking::default().u_dc,
            t_dc: 0.0,
            kloss: Kloss::default(),
            machine: Machine::default(),
            double_cage: DoubleCage::default(),
            mains: Mains::default(),
        }
    }
}

impl DriveParams {
    /// The supply program the start, stop and braking parameters describe.
    pub fn program(&self) -> Program {
        let start = if self.t_ramp > 0.0 {
            Start::Ramp { t_ramp: self.t_ramp, boost: self.boost }
        } else {
            Start::DirectOnLine
        };
        let braking = (self.t_dc > 0.0).then_some(DcBraking { u_dc: self.u_dc, duration: self.t_dc });
        Program { t_on: self.t_on, t_off: self.t_off, start, braking }
    }

    /// The Kloss law in the selected sense, braking as the machine constants do at `U_dc`, so
    /// that both models brake alike.
    pub fn kloss_law(&self) -> Kloss {
        Kloss { sense: self.sense, brake: BrakeCurve::dc_injection(&self.machine, self.u_dc), ..self.kloss }
    }

    /// The supply of the dq model in the selected sense.
    pub fn supply(&self) -> Mains {
        Mains { sense: self.sense, ..self.mains }
    }
}
