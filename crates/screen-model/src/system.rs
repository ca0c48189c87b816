//! The screen as a hybrid system for the integrators: the model, the laws, and the inputs
//! over the current step.

use crate::integrate::{Failure, Hybrid};
use crate::model::Model;
use crate::modes::{Modes, NG};
use crate::rhs::{evaluate, Form, Motion};
use crate::settings::LawForm;
use crate::state::*;
use crate::switching::resolve;

/// What drives the machine over a step: the loads at an instant of it.
pub trait Excitation {
    fn load(&self, t: f64, y: &State) -> Load;
}

/// Inputs from outside, held or changing at their rates from `t0` on.
pub struct Given {
    pub inputs: Inputs,
    pub t0: f64,
}

impl Excitation for Given {
    fn load(&self, t: f64, _: &State) -> Load {
        self.inputs.at(t - self.t0)
    }
}

/// A drive moment that depends on time and the vibrator speed, `M(t, phid)`, evaluated
/// within the integrator (no communication step between drive and machine).
pub struct Driven<F>(pub F);

impl<F: Fn(f64, f64) -> f64> Excitation for Driven<F> {
    fn load(&self, t: f64, y: &State) -> Load {
        Load { m: (self.0)(t, y[PHI + RATE]), q_x: 0.0, q_y: 0.0 }
    }
}

pub struct ScreenSystem<'a, E> {
    pub model: &'a Model,
    pub law_form: LawForm,
    pub excitation: E,
    pub scale: &'a State,
}

/// Absolute error per unit of tolerance: 1 mm and 1 mrad on positions, 0.1 m/s on rates,
/// 1 rad and 10 rad/s on the vibrator; the energy accounts ride along uncontrolled.
pub fn error_scale() -> State {
    let mut s = [0.0; N];
    s[..3].fill(1e-3);
    s[PHI] = 1.0;
    s[RATE..RATE + 3].fill(0.1);
    s[PHI + RATE] = 10.0;
    for i in 0..LAYERS {
        s[x_layer(i)] = 1e-3;
        s[xd_layer(i)] = 0.1;
        for j in 0..COLUMNS {
            s[y_elem(i, j)] = 1e-3;
            s[yd_elem(i, j)] = 0.1;
        }
    }
    s
}

impl<E: Excitation> Hybrid<N, NG> for ScreenSystem<'_, E> {
    type Modes = Modes;

    fn eval(&self, t: f64, y: &State, modes: &Modes, dy: &mut State, g: &mut [f64; NG]) {
        let load = self.excitation.load(t, y);
        evaluate(self.model, y, Form::of(self.law_form, modes), &load, dy, g);
        if self.law_form == LawForm::Literal {
            g.fill(f64::MAX);
        }
    }

    fn resolve(
        &self,
        t: f64,
        y: &mut State,
        modes: &mut Modes,
        dy: &mut State,
        g: &mut [f64; NG],
        known: Option<&[f64; NG]>,
    ) -> Result<u64, Failure> {
        if self.law_form == LawForm::Literal {
            self.eval(t, y, modes, dy, g);
            return Ok(1);
        }
        let load = self.excitation.load(t, y);
        resolve(self.model, t, y, modes, &load, dy, g, known)
            .map(|r| r.evaluations)
            .map_err(|e| Failure::Inconsistent { t: e.t })
    }

    fn switching_of_state(&self, _: f64, y: &State, modes: &Modes, g: &mut [f64; NG]) {
        if self.law_form == LawForm::Literal {
            g.fill(f64::MAX);
        } else {
            Motion::of(self.model, coordinates(y)).switching(self.model, modes, g);
        }
    }

    fn bounded_by_force(&self, modes: &Modes, mask: &mut [bool; NG]) {
        mask.fill(false);
        if self.law_form == LawForm::Modal {
            modes.mark_bounded_by_force(mask);
        }
    }

    fn error_scale(&self) -> &State {
        self.scale
    }
}
