//! The parameters of the FMU, under the symbols of docs/model.md, and where each variable of the
//! modelDescription lives. The match in [`home`] is exhaustive: a variable added to the XML
//! without a home here does not compile.

use crate::drive::DriveModel;
use crate::peaks::Peaks;
use crate::variables::Var;
use drives::{BrakeCurve, DcBraking, DoubleCage, Kloss, Machine, Mains, Outputs, Program, Sense, Start};

/// Every parameter of the FMU; the defaults are the start values of the modelDescription.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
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

impl Default for Params {
    fn default() -> Self {
        Params {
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

impl Params {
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

    /// The Kloss law in the FMU's sense, braking as the machine constants do at `U_dc`, so
    /// that both models brake alike.
    pub fn kloss_law(&self) -> Kloss {
        Kloss { sense: self.sense, brake: BrakeCurve::dc_injection(&self.machine, self.u_dc), ..self.kloss }
    }

    /// The supply of the dq model in the FMU's sense.
    pub fn supply(&self) -> Mains {
        Mains { sense: self.sense, ..self.mains }
    }
}

pub enum Home {
    Real(fn(&mut Params) -> &mut f64),
    /// `drive_model`, an Integer code.
    Model,
    /// `sense`, an Integer code.
    Sense,
    /// `p` of a dq model, an Integer.
    PolePairs(fn(&mut Params) -> &mut u32),
    /// `omega`, the shaft speed.
    Input,
    Output(fn(&Outputs) -> f64),
    /// A peak since the start.
    Peak(fn(&Peaks) -> f64),
}

pub fn home(var: Var) -> Home {
    use Home::*;
    match var {
        Var::omega => Input,
        Var::M => Output(|o| o.m),
        Var::I_s => Output(|o| o.i_s),
        Var::P_el => Output(|o| o.p_el),
        Var::drive_model => Model,
        Var::sense => Sense,
        Var::t_on => Real(|p| &mut p.t_on),
        Var::t_off => Real(|p| &mut p.t_off),
        Var::t_ramp => Real(|p| &mut p.t_ramp),
        Var::boost => Real(|p| &mut p.boost),
        Var::U_dc => Real(|p| &mut p.u_dc),
        Var::t_dc => Real(|p| &mut p.t_dc),
        Var::omega_s => Real(|p| &mut p.kloss.omega_s),
        Var::M_k => Real(|p| &mut p.kloss.m_k),
        Var::s_k => Real(|p| &mut p.kloss.s_k),
        Var::R_s => Real(|p| &mut p.machine.r_s),
        Var::R_r => Real(|p| &mut p.machine.r_r),
        Var::L_ls => Real(|p| &mut p.machine.l_ls),
        Var::L_lr => Real(|p| &mut p.machine.l_lr),
        Var::L_m => Real(|p| &mut p.machine.l_m),
        Var::p => PolePairs(|p| &mut p.machine.p),
        Var::U => Real(|p| &mut p.mains.u_line),
        Var::f => Real(|p| &mut p.mains.f),
        Var::double_R_s => Real(|p| &mut p.double_cage.r_s),
        Var::double_L_ls => Real(|p| &mut p.double_cage.l_ls),
        Var::double_L_m => Real(|p| &mut p.double_cage.l_m),
        Var::double_R_r1 => Real(|p| &mut p.double_cage.r_r1),
        Var::double_L_lr1 => Real(|p| &mut p.double_cage.l_lr1),
        Var::double_R_r2 => Real(|p| &mut p.double_cage.r_r2),
        Var::double_L_lr2 => Real(|p| &mut p.double_cage.l_lr2),
        Var::double_p => PolePairs(|p| &mut p.double_cage.p),
        Var::M_peak => Peak(|p| p.m),
        Var::I_s_peak => Peak(|p| p.i_s),
    }
}
