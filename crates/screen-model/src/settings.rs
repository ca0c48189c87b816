//! How the simulator integrates: the method and its accuracy settings.

use crate::params::ParamError;

/// The integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Dormand–Prince 5(4) with located events and the stuck and stick modes.
    Events,
    /// Fixed-step classical Runge–Kutta, modes switched at step ends.
    Rk4,
}

/// Which form of the non-smooth laws (contacts, friction, ropes, bearing) the right-hand side
/// applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LawForm {
    /// The laws' modes, held within a step: contacts that hold their penetration at rest,
    /// friction that sticks, ropes and a bearing that hold (docs/model.md, "Modes").
    Modal,
    /// The paper's `sgn` laws taken literally (`sgn(0) = 0`): friction, ropes and bearing
    /// chatter instead of holding. For comparison, with [`Method::Rk4`] only.
    Literal,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub method: Method,
    /// Local error tolerance of [`Method::Events`], relative to 1 mm, 0.1 m/s, 1 rad, 10 rad/s.
    pub tolerance: f64,
    /// Largest step of [`Method::Events`], s.
    pub max_step: f64,
    /// Step of [`Method::Rk4`], s.
    pub rk4_step: f64,
    pub law_form: LawForm,
    /// From when the second maxima of the running measures count (e.g. the switch-off), s.
    pub t_since: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            method: Method::Events,
            tolerance: 1e-6,
            max_step: 2e-3,
            rk4_step: 1e-5,
            law_form: LawForm::Modal,
            t_since: 0.0,
        }
    }
}

impl Settings {
    pub fn rk4(step: f64) -> Self {
        Settings { method: Method::Rk4, rk4_step: step, ..Default::default() }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |name, value, reason: &'static str| Err(ParamError { name, value, reason: reason.into() });
        if !(self.tolerance > 0.0 && self.tolerance <= 1e-2) {
            return err("tolerance", self.tolerance, "must lie in (0, 1e-2]");
        }
        if !(self.max_step > 0.0 && self.max_step <= 1.0) {
            return err("max_step", self.max_step, "must lie in (0, 1] s");
        }
        if !(self.rk4_step >= 1e-8 && self.rk4_step <= 1e-3) {
            return err("rk4_step", self.rk4_step, "must lie in [1e-8, 1e-3] s");
        }
        if !(self.t_since >= 0.0 && self.t_since.is_finite()) {
            return err("t_since", self.t_since, "must be finite and not negative");
        }
        if self.law_form == LawForm::Literal && self.method == Method::Events {
            return err("literal_friction", 1.0, "needs the rk4 method: the literal laws chatter");
        }
        Ok(())
    }
}
