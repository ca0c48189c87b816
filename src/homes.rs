//! Where each variable of the modelDescription lives in the model. The match is exhaustive:
//! a variable added to the XML without a home here does not compile.

use crate::variables::Var;
use screen_model::{Inputs, Outputs, Params, Settings};

pub enum Home {
    Param(fn(&mut Params) -> &mut f64),
    Setting(fn(&mut Settings) -> &mut f64),
    /// An input and its first time derivative.
    Input {
        value: fn(&mut Inputs) -> &mut f64,
        rate: fn(&mut Inputs) -> &mut f64,
    },
    Output(fn(&Outputs) -> f64),
    /// `Settings::method`, an Integer enumeration.
    Method,
    /// `Settings::friction`, a Boolean.
    LiteralFriction,
}

pub fn home(var: Var) -> Home {
    use Home::*;
    match var {
        Var::M => Input { value: |u| &mut u.m, rate: |u| &mut u.m_rate },
        Var::Q_x => Input { value: |u| &mut u.q_x, rate: |u| &mut u.q_x_rate },
        Var::Q_y => Input { value: |u| &mut u.q_y, rate: |u| &mut u.q_y_rate },
        Var::x => Output(|o| o.x),
        Var::y => Output(|o| o.y),
        Var::alpha => Output(|o| o.alpha),
        Var::phi => Output(|o| o.phi),
        Var::omega => Output(|o| o.omega),
        Var::x_dot => Output(|o| o.x_dot),
        Var::y_dot => Output(|o| o.y_dot),
        Var::alpha_dot => Output(|o| o.alpha_dot),
        Var::S1 => Output(|o| o.s1),
        Var::S2 => Output(|o| o.s2),
        Var::P => Output(|o| o.bearing_load),
        Var::F_sieve => Output(|o| o.sieve_force),
        Var::v_transport => Output(|o| o.transport_velocity),
        Var::x_layer1 => Output(|o| o.layer_x[0]),
        Var::x_layer2 => Output(|o| o.layer_x[1]),
        Var::x_layer3 => Output(|o| o.layer_x[2]),
        Var::x_layer4 => Output(|o| o.layer_x[3]),
        Var::E_mech => Output(|o| o.energy),
        Var::W_drive => Output(|o| o.drive_work),
        Var::D_bearing => Output(|o| o.bearing_loss),
        Var::D_rope => Output(|o| o.rope_loss),
        Var::D_impact => Output(|o| o.impact_loss),
        Var::D_friction => Output(|o| o.friction_loss),
        Var::m_o => Param(|p| &mut p.m_o),
        Var::J_co => Param(|p| &mut p.j_co),
        Var::m_n => Param(|p| &mut p.m_n),
        Var::e => Param(|p| &mut p.e),
        Var::J_cn => Param(|p| &mut p.j_cn),
        Var::H_o => Param(|p| &mut p.h_o),
        Var::h => Param(|p| &mut p.h),
        Var::a => Param(|p| &mut p.a),
        Var::k => Param(|p| &mut p.k),
        Var::l1 => Param(|p| &mut p.l1),
        Var::l2 => Param(|p| &mut p.l2),
        Var::beta => Param(|p| &mut p.beta),
        Var::psi => Param(|p| &mut p.psi),
        Var::c => Param(|p| &mut p.c),
        Var::M_r => Param(|p| &mut p.m_r),
        Var::feed_ratio => Param(|p| &mut p.feed_ratio),
        Var::k0 => Param(|p| &mut p.k0),
        Var::k1 => Param(|p| &mut p.k1),
        Var::R => Param(|p| &mut p.r),
        Var::mu => Param(|p| &mut p.mu),
        Var::d1 => Param(|p| &mut p.d1),
        Var::d2 => Param(|p| &mut p.d2),
        Var::w => Param(|p| &mut p.w),
        Var::g => Param(|p| &mut p.g),
        Var::integrator => Method,
        Var::tolerance => Setting(|s| &mut s.tolerance),
        Var::max_step => Setting(|s| &mut s.max_step),
        Var::rk4_step => Setting(|s| &mut s.rk4_step),
        Var::literal_friction => LiteralFriction,
    }
}
