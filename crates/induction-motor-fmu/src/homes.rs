//! Where each variable of the modelDescription lives: a field of the drive's parameters, the
//! input, an output of the drive or a peak. The match in [`home`] is exhaustive: a variable
//! added to the XML without a home here does not compile.

use crate::variables::Var;
use drives::{DriveParams, Outputs, Peaks};

pub enum Home {
    Real(fn(&mut DriveParams) -> &mut f64),
    /// `drive_model`, an Integer code.
    Model,
    /// `sense`, an Integer code.
    Sense,
    /// `p` of a dq model, an Integer.
    PolePairs(fn(&mut DriveParams) -> &mut u32),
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
