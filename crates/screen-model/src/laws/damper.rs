//! A linear viscous damper between the body and the frame, normal to the riddle: the force
//! `−c_y·ẏ` on the body at `c_o`, which dissipates `c_y·ẏ²`. The paper has none; this law is
//! the worked example of adding one (docs/model.md, "Adding a law") and is of the machine only
//! with the feature `damper`. Smooth, it has no modes and no switching functions.

use std::cell::Cell;

use super::Law;
use crate::assembly::{Assembly, Forces, Solved, Stage};
use crate::layout::{Coordinates, RATE, Y};
use crate::model::Model;

/// The damper has one mode, in which it always is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Damper;

thread_local! {
    /// `c_y`, N·s/m: a coefficient of this thread's machines, the damper having no parameter
    /// of the FMU.
    static C_Y: Cell<f64> = const { Cell::new(0.0) };
}

impl Damper {
    /// Sets `c_y` of the machines built and run on this thread.
    pub fn set_coefficient(c_y: f64) {
        C_Y.with(|c| c.set(c_y));
    }
}

impl Law for Damper {
    /// `c_y`.
    type Coefficients = f64;
    /// `ẏ`: the body's rate normal to the riddle.
    type Relation = f64;
    type Local = f64;
    type Entered = ();
    type Reaction = ();
    const FUNCTIONS: usize = 0;
    const REST: Self = Damper;
    const STAGE: Stage = Stage::Body;

    fn coefficients(_: &Model, _: usize) -> f64 {
        C_Y.with(Cell::get)
    }
    fn relation(_: &Model, y: &Coordinates) -> f64 {
        y[Y + RATE]
    }
    fn local(yd: &f64, _: usize) -> f64 {
        *yd
    }
    fn reaction(_: &f64, _: &Solved, _: usize) {}

    fn enter(model: &Model, yd: &f64, _: Option<&[Self]>, at: &mut Assembly) {
        at.b[1] += Self::literal(&Self::coefficients(model, 0), yd);
    }
    fn finish(model: &Model, yd: &f64, _: Option<&[Self]>, _: &(), _: &Solved, _: &mut Forces) -> f64 {
        Self::coefficients(model, 0) * yd * yd
    }

    fn code(self) -> u8 {
        0
    }
    fn from_code(code: u8) -> Option<Self> {
        (code == 0).then_some(Damper)
    }

    fn literal(c_y: &f64, yd: &f64) -> f64 {
        -c_y * yd
    }
    fn mode_force(self, c_y: &f64, yd: &f64) -> Option<f64> {
        Some(Self::literal(c_y, yd))
    }

    fn held(self) -> bool {
        false
    }
    fn switching_by_motion(self, _: &f64, _: &f64, _: &mut [f64]) {}
    fn switching_by_force(_: &f64, _: &f64, _: (), _: &mut [f64]) {}
    fn after(self, _: &f64, _: &[bool]) -> Self {
        self
    }
    fn implied(self, _: &f64, _: &f64) -> Self {
        self
    }
}
