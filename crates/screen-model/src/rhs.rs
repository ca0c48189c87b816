//! The right-hand side of the whole machine, in stages (docs/model.md, "Adding a law").
//!
//! Each law enters its forces where they act ([`Stage`]): the feed's columns normal to the
//! riddle are solved first, then its layers along it, whose tractions depend on the normal
//! loads, then the body's 4×4 system. The feed's blocks that stand on the sieve move with the
//! body, so their constraint forces are affine in the body's accelerations and enter the body's
//! system through the sieve's Jacobians; the system is solved once per evaluation, under the
//! constraints of the held modes. Each law then reads its forces back: its reactions, what it
//! dissipates. No law is named here: they come from the machine's list ([`crate::modes`]).

use nalgebra::Vector4;

pub use crate::assembly::Forces;
use crate::assembly::{Assembly, Solved, Stage};
use crate::body::{b_before_laws, finish_b, mass_matrix, solve_held, Held};
use crate::feed::{Column, Layers, Lin};
use crate::model::Model;
pub use crate::modes::Motion;
use crate::modes::{each_law, each_law_from_last, EachLaw, Entered, Member, Modes, NG};
use crate::settings::LawForm;
use crate::state::*;

/// The form of the non-smooth laws an evaluation applies.
#[derive(Clone, Copy, Debug)]
pub enum Form<'a> {
    /// The paper's `sgn` laws taken literally, branches from the signs of the rates.
    Literal,
    /// The modes held fixed: the branches and the stuck, stick and held modes.
    Modal(&'a Modes),
}

impl<'a> Form<'a> {
    /// The form a setting selects, over the modes the run holds: the one place where the
    /// setting becomes the evaluation's form.
    pub fn of(setting: LawForm, modes: &'a Modes) -> Form<'a> {
        match setting {
            LawForm::Literal => Form::Literal,
            LawForm::Modal => Form::Modal(modes),
        }
    }

    /// The modes of law `L`; `None` for the literal form.
    #[inline(always)]
    fn modes<L: Member>(self) -> Option<&'a [L]> {
        match self {
            Form::Literal => None,
            Form::Modal(modes) => Some(L::of(modes)),
        }
    }
}

impl Motion {
    /// Fills the switching functions of the modes that the motion alone bounds (docs/model.md,
    /// "Switching functions"); those of the held modes are left as they are. True if any mode
    /// is held.
    #[inline]
    pub fn switching(&self, model: &Model, modes: &Modes, g: &mut [f64; NG]) -> bool {
        struct ByMotion<'a>(&'a Model, &'a Motion, &'a Modes, &'a mut [f64; NG], bool);
        impl EachLaw for ByMotion<'_> {
            #[inline(always)]
            fn law<L: Member>(&mut self) {
                let Self(model, motion, modes, g, held) = self;
                for (k, mode) in L::of(modes).iter().enumerate() {
                    let at = L::local(L::relation_of(motion), k);
                    mode.switching_by_motion(&L::coefficients(model, k), &at, &mut g[L::functions(k)]);
                    *held |= mode.held();
                }
            }
        }
        let mut by_motion = ByMotion(model, self, modes, g, false);
        each_law(&mut by_motion);
        by_motion.4
    }
}

/// Fills the switching functions of the held modes: their reactions stay within their laws'
/// bounds.
fn switching_by_force(model: &Model, modes: &Modes, motion: &Motion, solved: &Solved, g: &mut [f64; NG]) {
    struct ByForce<'a>(&'a Model, &'a Motion, &'a Modes, &'a Solved<'a>, &'a mut [f64; NG]);
    impl EachLaw for ByForce<'_> {
        #[inline(always)]
        fn law<L: Member>(&mut self) {
            let Self(model, motion, modes, solved, g) = self;
            let relation = L::relation_of(motion);
            for (k, mode) in L::of(modes).iter().enumerate() {
                if mode.held() {
                    let (coefficients, at) = (L::coefficients(model, k), L::local(relation, k));
                    L::switching_by_force(
                        &coefficients,
                        &at,
                        L::reaction(relation, solved, k),
                        &mut g[L::functions(k)],
                    );
                }
            }
        }
    }
    each_law(&mut ByForce(model, motion, modes, solved, g));
}

/// What the evaluation's stages share: the model, what the laws read, the form of the laws,
/// and what they entered.
struct Stages<'a, 'f> {
    model: &'a Model,
    motion: &'a Motion,
    form: Form<'f>,
    entered: Entered,
}

/// Has every law acting at `stage` enter its forces, in the list's order or, for the body's
/// loads, from the last law to the first.
#[inline(always)]
fn enter(stages: &mut Stages<'_, '_>, stage: Stage, at: &mut Assembly) {
    struct Enter<'a, 'b, 'f>(&'a mut Stages<'b, 'f>, Stage, &'a mut Assembly);
    impl EachLaw for Enter<'_, '_, '_> {
        #[inline(always)]
        fn law<L: Member>(&mut self) {
            let Self(stages, stage, at) = self;
            if L::STAGE == *stage {
                let entered = L::enter(stages.model, L::relation_of(stages.motion), stages.form.modes::<L>(), at);
                *L::entered_of(&mut stages.entered) = entered;
            }
        }
    }
    let mut each = Enter(stages, stage, at);
    match stage {
        Stage::Body => each_law_from_last(&mut each),
        _ => each_law(&mut each),
    }
}

/// The constraints the held modes put on the body, for its accelerations here and for its
/// rates in a hold ([`crate::switching`]).
#[inline(always)]
pub(crate) fn constrain(model: &Model, motion: &Motion, modes: &Modes, held: &mut Held) {
    struct Constrain<'a>(&'a Model, &'a Motion, &'a Modes, &'a mut Held);
    impl EachLaw for Constrain<'_> {
        #[inline(always)]
        fn law<L: Member>(&mut self) {
            let Self(model, motion, modes, held) = self;
            L::constrain(model, L::relation_of(motion), L::of(modes), held);
        }
    }
    each_law(&mut Constrain(model, motion, modes, held));
}

/// Each law reads its forces back: what the outputs show of them, and its account's rate.
#[inline(always)]
fn finish(stages: &mut Stages<'_, '_>, solved: &Solved, dy: &mut State) -> Forces {
    struct Finish<'a, 'b, 'f>(&'a mut Stages<'b, 'f>, &'a Solved<'a>, &'a mut State, Forces);
    impl EachLaw for Finish<'_, '_, '_> {
        #[inline(always)]
        fn law<L: Member>(&mut self) {
            let Self(stages, solved, dy, forces) = self;
            let (relation, modes) = (L::relation_of(stages.motion), stages.form.modes::<L>());
            let entered = *L::entered_of(&mut stages.entered);
            dy[L::ACCOUNT] = L::finish(stages.model, relation, modes, &entered, solved, forces);
        }
    }
    let mut each = Finish(stages, solved, dy, Forces { qdd: solved.qdd, ..Forces::default() });
    each_law(&mut each);
    each.3
}

/// Evaluates `dy = f(y)` under the given form of the laws and fills the switching functions
/// `g` of the modes (positive while a mode holds; with the literal form, `g` is left as it is).
pub fn evaluate(model: &Model, y: &State, form: Form<'_>, load: &Load, dy: &mut State, g: &mut [f64; NG]) -> Forces {
    let motion = Motion::of(model, coordinates(y));
    let trig = y[PHI].sin_cos();
    let mut at = Assembly::new(mass_matrix(model, trig), b_before_laws(model, trig, y[PHI + RATE], load.m));
    let mut stages = Stages { model, motion: &motion, form, entered: Entered::default() };
    let mut columns = [Column::default(); COLUMNS];
    solve_columns(&mut stages, &mut at, &mut columns);
    let layers = solve_layers(&mut stages, &columns, &mut at);
    body_system(&mut stages, trig, load, &columns, &layers, &mut at);
    if let Form::Modal(modes) = form {
        constrain(model, &motion, modes, &mut at.held);
    }
    let mut multipliers = [0.0; crate::body::ROWS];
    let (qdd, tie_moment) = solve_held(at.a, at.b, &at.held, &mut multipliers);

    for k in 0..4 {
        dy[k] = y[k + RATE];
        dy[k + RATE] = qdd[k];
    }
    let normal_force = column_motion(model, y, &qdd, &columns, dy);
    let traction = layer_motion(y, &qdd, &layers, dy);
    let solved = Solved { qdd, normal_force, normal: &at.normal, traction, multipliers, tie_moment };
    dy[W_DRIVE] = load.m * y[PHI + RATE];
    let forces = finish(&mut stages, &solved, dy);

    if let Form::Modal(modes) = form {
        if motion.switching(model, modes, g) {
            switching_by_force(model, modes, &motion, &solved, g);
        }
    }
    forces
}

/// The feed normal to the riddle (eq. 12–16, 18): each column's forces, solved from what the
/// laws acting on it entered.
#[inline(always)]
fn solve_columns(stages: &mut Stages<'_, '_>, at: &mut Assembly, columns: &mut [Column; COLUMNS]) {
    enter(stages, Stage::Normal, at);
    let model = stages.model;
    let g_normal = model.p.g * model.cos_beta;
    for j in 0..COLUMNS {
        columns[j].solve(&at.columns[j].held, &at.columns[j].free, &model.elements[j], g_normal);
    }
}

/// The feed along the riddle (eq. 17, 19): the normal load of each interface, affine in
/// `(ydd, alphadd)` through the columns on the sieve, then the layers' tractions, solved from
/// what the laws acting along the riddle entered.
#[inline(always)]
fn solve_layers(stages: &mut Stages<'_, '_>, columns: &[Column; COLUMNS], at: &mut Assembly) -> Layers {
    let (model, p) = (stages.model, &stages.model.p);
    for (c, n) in at.normal.iter_mut().enumerate() {
        for (col, lever) in columns.iter().zip(model.lever) {
            n.c += col.offset[c];
            n.y += col.slope[c];
            n.alpha += col.slope[c] * lever;
        }
    }
    enter(stages, Stage::Along, at);
    let sieve_along = Lin { x: 1.0, alpha: -p.w, ..Lin::ZERO };
    Layers::solve(&at.interfaces.held, &at.interfaces.free, sieve_along, &model.layers, p.g * model.sin_beta)
}

/// The body's 4 × 4 system `a·qdd = b` (eq. 2a–2f), begun with the body's and the vibrator's
/// own terms, completed with the laws' loads and the feed's: the body feels `−F0_j` at the
/// sieve point under column j and `−T0` along the sieve.
#[inline(always)]
fn body_system(
    stages: &mut Stages<'_, '_>,
    trig: (f64, f64),
    load: &Load,
    columns: &[Column; COLUMNS],
    layers: &Layers,
    at: &mut Assembly,
) {
    enter(stages, Stage::Body, at);
    let model = stages.model;
    finish_b(model, trig, load.q_x, load.q_y, &mut at.b);
    let (a, b) = (&mut at.a, &mut at.b);
    for (col, lever) in columns.iter().zip(model.lever) {
        let (k, f) = (col.slope[0], col.offset[0]);
        a[(1, 1)] += k;
        a[(1, 2)] += k * lever;
        a[(2, 1)] += k * lever;
        a[(2, 2)] += k * lever * lever;
        b[1] -= f;
        b[2] -= f * lever;
    }
    let t0 = layers.traction[0];
    for (r, jac) in [(0, 1.0), (2, -model.p.w)] {
        a[(r, 0)] += jac * t0.x;
        a[(r, 1)] += jac * t0.y;
        a[(r, 2)] += jac * t0.alpha;
        b[r] -= jac * t0.c;
    }
}

/// The feed elements' rates and accelerations for the body's `qdd`; returns the force at each
/// level of each column.
#[inline(always)]
fn column_motion(
    model: &Model,
    y: &State,
    qdd: &Vector4<f64>,
    columns: &[Column; COLUMNS],
    dy: &mut State,
) -> [[f64; LAYERS]; COLUMNS] {
    let mut forces = [[0.0; LAYERS]; COLUMNS];
    for j in 0..COLUMNS {
        let sieve_acc = qdd[1] + model.lever[j] * qdd[2];
        for c in 0..LAYERS {
            let (acc, f) = columns[j].at(c, sieve_acc);
            dy[y_elem(c, j)] = y[yd_elem(c, j)];
            dy[yd_elem(c, j)] = acc;
            forces[j][c] = f;
        }
    }
    forces
}

/// The layers' rates and accelerations for the body's `qdd`; returns each interface's
/// traction.
#[inline(always)]
fn layer_motion(y: &State, qdd: &Vector4<f64>, layers: &Layers, dy: &mut State) -> [f64; LAYERS] {
    let (xdd, ydd, alphadd) = (qdd[0], qdd[1], qdd[2]);
    let mut tractions = [0.0; LAYERS];
    for c in 0..LAYERS {
        dy[x_layer(c)] = y[xd_layer(c)];
        dy[xd_layer(c)] = layers.acc[c].at(xdd, ydd, alphadd);
        tractions[c] = layers.traction[c].at(xdd, ydd, alphadd);
    }
    tractions
}
