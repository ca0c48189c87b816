//! Where each variable of the modelDescription lives: a field of the drive's parameters, the
//! input, an output of the drive or a peak. The match in `home` is exhaustive: a variable
//! added to the XML without a home here does not compile.

use crate::variables::{Var, DESCRIPTION};
use drives::{DriveModel, DriveParams, Outputs, Peaks, Sense};
use fmi2_export::{Description, Home, Table};

/// The values of the variables that are not outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Values {
    pub params: DriveParams,
    /// `omega`: shaft speed as set, rad/s.
    pub omega: f64,
    /// `d omega/dt` over the next step as set by `fmi2SetRealInputDerivatives`, rad/s².
    pub omega_rate: f64,
}

/// What the outputs are computed from: the drive's outputs at the current time and speed, or a
/// peak since the start.
pub type Source = fmi2_export::Source<Outputs, Peaks>;

fn set_model(v: &mut Values, code: i32) -> bool {
    DriveModel::of(code).map(|m| v.params.model = m).is_some()
}

fn set_sense(v: &mut Values, code: i32) -> bool {
    let sense = match code {
        1 => Sense::Positive,
        -1 => Sense::Negative,
        _ => return false,
    };
    v.params.sense = sense;
    true
}

/// A number of pole pairs: at least one.
fn set_pole_pairs(p: &mut u32, n: i32) -> bool {
    u32::try_from(n).ok().filter(|&n| n > 0).map(|n| *p = n).is_some()
}

impl Table for Values {
    type Var = Var;
    type Computed = Source;
    const DESCRIPTION: &'static Description<Var> = &DESCRIPTION;

    fn home(var: Var) -> Home<Values, Source> {
        use Home::*;
        match var {
            Var::omega => Input { value: |v| &mut v.omega, rate: |v| &mut v.omega_rate },
            Var::M => Computed(Source::Output(|o| o.m)),
            Var::I_s => Computed(Source::Output(|o| o.i_s)),
            Var::P_el => Computed(Source::Output(|o| o.p_el)),
            Var::drive_model => Integer { get: |v| v.params.model.code(), set: set_model },
            Var::sense => Integer { get: |v| v.params.sense.sign() as i32, set: set_sense },
            Var::t_on => Real(|v| &mut v.params.t_on),
            Var::t_off => Real(|v| &mut v.params.t_off),
            Var::t_ramp => Real(|v| &mut v.params.t_ramp),
            Var::boost => Real(|v| &mut v.params.boost),
            Var::U_dc => Real(|v| &mut v.params.u_dc),
            Var::t_dc => Real(|v| &mut v.params.t_dc),
            Var::omega_s => Real(|v| &mut v.params.kloss.omega_s),
            Var::M_k => Real(|v| &mut v.params.kloss.m_k),
            Var::s_k => Real(|v| &mut v.params.kloss.s_k),
            Var::R_s => Real(|v| &mut v.params.machine.r_s),
            Var::R_r => Real(|v| &mut v.params.machine.r_r),
            Var::L_ls => Real(|v| &mut v.params.machine.l_ls),
            Var::L_lr => Real(|v| &mut v.params.machine.l_lr),
            Var::L_m => Real(|v| &mut v.params.machine.l_m),
            Var::p => {
                Integer { get: |v| v.params.machine.p as i32, set: |v, n| set_pole_pairs(&mut v.params.machine.p, n) }
            }
            Var::U => Real(|v| &mut v.params.mains.u_line),
            Var::f => Real(|v| &mut v.params.mains.f),
            Var::double_R_s => Real(|v| &mut v.params.double_cage.r_s),
            Var::double_L_ls => Real(|v| &mut v.params.double_cage.l_ls),
            Var::double_L_m => Real(|v| &mut v.params.double_cage.l_m),
            Var::double_R_r1 => Real(|v| &mut v.params.double_cage.r_r1),
            Var::double_L_lr1 => Real(|v| &mut v.params.double_cage.l_lr1),
            Var::double_R_r2 => Real(|v| &mut v.params.double_cage.r_r2),
            Var::double_L_lr2 => Real(|v| &mut v.params.double_cage.l_lr2),
            Var::double_p => Integer {
                get: |v| v.params.double_cage.p as i32,
                set: |v, n| set_pole_pairs(&mut v.params.double_cage.p, n),
            },
            Var::M_peak => Computed(Source::Record(|p| p.m)),
            Var::I_s_peak => Computed(Source::Record(|p| p.i_s)),
        }
    }
}
