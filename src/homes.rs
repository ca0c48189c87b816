//! Where each variable of the modelDescription lives in the model. The match is exhaustive:
//! a variable added to the XML without a home here does not compile. The feed's variables,
//! which the build's layout sets, have homes generated with them (`build/layout_homes.rs`).

use crate::preset_table;
use crate::variables::{Var, DESCRIPTION};
use fmi2_export::{Description, Home, Table};
use screen_model::measure::running::Measured;
use screen_model::{Inputs, LawForm, Method, Outputs, Params, Settings};

include!(concat!(env!("OUT_DIR"), "/layout_homes.rs"));

/// The values of the variables that are not outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Values {
    pub params: Params,
    pub settings: Settings,
    pub inputs: Inputs,
    /// The `preset` code last applied (`presets.rs`).
    pub preset: i32,
}

/// What the outputs are computed from: an output of the simulator's current state, or a running
/// measure (step-independent, sampled inside the simulator).
pub type Source = fmi2_export::Source<Outputs, Measured>;

/// The `integrator` enumeration of the modelDescription.
pub fn method_code(method: Method) -> i32 {
    match method {
        Method::Events => 1,
        Method::Rk4 => 2,
    }
}

fn set_method(v: &mut Values, code: i32) -> bool {
    let method = match code {
        1 => Method::Events,
        2 => Method::Rk4,
        _ => return false,
    };
    v.settings.method = method;
    true
}

/// Takes a `preset` code that names a preset; `Screen` then applies its parameters.
fn set_preset(v: &mut Values, code: i32) -> bool {
    let known = preset_table::name(code).is_some();
    if known {
        v.preset = code;
    }
    known
}

/// `literal_friction` keeps its name (a settable parameter has no alias in FMI 2.0): it selects
/// the literal form of every law.
fn literal_laws(v: &Values) -> bool {
    v.settings.law_form == LawForm::Literal
}

fn law_form(literal: bool) -> LawForm {
    if literal {
        LawForm::Literal
    } else {
        LawForm::Modal
    }
}

impl Table for Values {
    type Var = Var;
    type Computed = Source;
    const DESCRIPTION: &'static Description<Var> = &DESCRIPTION;

    /// The homes by kind: the inputs, the simulator's outputs, the parameters, the settings and
    /// the running measures (each kind's own match below), then the layout's feed variables.
    fn home(var: Var) -> Home<Values, Source> {
        with_layout_homes! { var,
            Var::M | Var::Q_x | Var::Q_y => input(var),
            Var::x | Var::y | Var::alpha | Var::phi | Var::omega | Var::x_dot | Var::y_dot | Var::alpha_dot | Var::S1 |
            Var::S2 | Var::P | Var::F_sieve | Var::v_transport | Var::E_mech | Var::W_drive | Var::D_bearing |
            Var::D_rope | Var::D_impact | Var::D_friction => Home::Computed(Source::Output(output(var))),
            Var::m_o | Var::J_co | Var::m_n | Var::e | Var::J_cn | Var::H_o | Var::h | Var::a | Var::k | Var::l1 |
            Var::l2 | Var::beta | Var::psi | Var::c | Var::M_r | Var::feed_ratio | Var::k0 | Var::k1 | Var::R |
            Var::mu | Var::w | Var::g | Var::J_rotor | Var::d0 => parameter(var),
            Var::preset | Var::integrator | Var::tolerance | Var::max_step | Var::rk4_step | Var::literal_friction |
            Var::t_since => setting(var),
            Var::A_x | Var::A_y | Var::A_x_rev | Var::A_y_rev | Var::omega_mean | Var::v_transport_mean | Var::x_max |
            Var::y_max | Var::alpha_max | Var::x_max_since | Var::y_max_since | Var::alpha_max_since
                => Home::Computed(Source::Record(measure(var))),
        }
    }
}

/// An input: its value and its rate in the inputs.
fn input(var: Var) -> Home<Values, Source> {
    use Home::*;
    match var {
        Var::M => Input { value: |v| &mut v.inputs.m, rate: |v| &mut v.inputs.m_rate },
        Var::Q_x => Input { value: |v| &mut v.inputs.q_x, rate: |v| &mut v.inputs.q_x_rate },
        Var::Q_y => Input { value: |v| &mut v.inputs.q_y, rate: |v| &mut v.inputs.q_y_rate },
        _ => unreachable!("{var:?} is not an input"),
    }
}

/// An output of the simulator's current state: its field of the outputs.
fn output(var: Var) -> fn(&Outputs) -> f64 {
    match var {
        Var::x => |o| o.x,
        Var::y => |o| o.y,
        Var::alpha => |o| o.alpha,
        Var::phi => |o| o.phi,
        Var::omega => |o| o.omega,
        Var::x_dot => |o| o.x_dot,
        Var::y_dot => |o| o.y_dot,
        Var::alpha_dot => |o| o.alpha_dot,
        Var::S1 => |o| o.s1,
        Var::S2 => |o| o.s2,
        Var::P => |o| o.bearing_load,
        Var::F_sieve => |o| o.sieve_force,
        Var::v_transport => |o| o.transport_velocity,
        Var::E_mech => |o| o.energy,
        Var::W_drive => |o| o.drive_work,
        Var::D_bearing => |o| o.losses.bearing,
        Var::D_rope => |o| o.losses.rope,
        Var::D_impact => |o| o.losses.contact,
        Var::D_friction => |o| o.losses.friction,
        _ => unreachable!("{var:?} is not an output of the simulator's current state"),
    }
}

/// A parameter of the screen: its field of the parameters (`J_cn` calculated from them).
fn parameter(var: Var) -> Home<Values, Source> {
    use Home::*;
    match var {
        Var::m_o => Real(|v| &mut v.params.m_o),
        Var::J_co => Real(|v| &mut v.params.j_co),
        Var::m_n => Real(|v| &mut v.params.m_n),
        Var::e => Real(|v| &mut v.params.e),
        Var::J_cn => Calculated(|v| v.params.j_cn()),
        Var::H_o => Real(|v| &mut v.params.h_o),
        Var::h => Real(|v| &mut v.params.h),
        Var::a => Real(|v| &mut v.params.a),
        Var::k => Real(|v| &mut v.params.k),
        Var::l1 => Real(|v| &mut v.params.l1),
        Var::l2 => Real(|v| &mut v.params.l2),
        Var::beta => Real(|v| &mut v.params.beta),
        Var::psi => Real(|v| &mut v.params.psi),
        Var::c => Real(|v| &mut v.params.c),
        Var::M_r => Real(|v| &mut v.params.m_r),
        Var::feed_ratio => Real(|v| &mut v.params.feed_ratio),
        Var::k0 => Real(|v| &mut v.params.k0),
        Var::k1 => Real(|v| &mut v.params.k1),
        Var::R => Real(|v| &mut v.params.r),
        Var::mu => Real(|v| &mut v.params.mu),
        Var::w => Real(|v| &mut v.params.w),
        Var::g => Real(|v| &mut v.params.g),
        Var::J_rotor => Real(|v| &mut v.params.j_rotor),
        Var::d0 => Real(|v| &mut v.params.d0),
        _ => unreachable!("{var:?} is not a parameter of the screen"),
    }
}

/// A setting of the simulator, or the preset: its field or its code.
fn setting(var: Var) -> Home<Values, Source> {
    use Home::*;
    match var {
        Var::preset => Integer { get: |v| v.preset, set: set_preset },
        Var::integrator => Integer { get: |v| method_code(v.settings.method), set: set_method },
        Var::tolerance => Real(|v| &mut v.settings.tolerance),
        Var::max_step => Real(|v| &mut v.settings.max_step),
        Var::rk4_step => Real(|v| &mut v.settings.rk4_step),
        Var::literal_friction => Boolean { get: literal_laws, set: |v, b| v.settings.law_form = law_form(b) },
        Var::t_since => Real(|v| &mut v.settings.t_since),
        _ => unreachable!("{var:?} is not a setting of the simulator, or the preset"),
    }
}

/// A running measure: its field of the measures.
fn measure(var: Var) -> fn(&Measured) -> f64 {
    match var {
        Var::A_x => |m| m.a_x,
        Var::A_y => |m| m.a_y,
        Var::A_x_rev => |m| m.a_x_revolution,
        Var::A_y_rev => |m| m.a_y_revolution,
        Var::omega_mean => |m| m.omega,
        Var::v_transport_mean => |m| m.v_transport,
        Var::x_max => |m| m.max[0],
        Var::y_max => |m| m.max[1],
        Var::alpha_max => |m| m.max[2],
        Var::x_max_since => |m| m.max_since[0],
        Var::y_max_since => |m| m.max_since[1],
        Var::alpha_max_since => |m| m.max_since[2],
        _ => unreachable!("{var:?} is not a running measure"),
    }
}
