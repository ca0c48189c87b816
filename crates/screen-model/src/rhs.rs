//! The right-hand side of the whole machine: body, vibrator, ropes and feed, in stages.
//!
//! The feed's blocks ([`crate::feed`]) that stand on the sieve move with the body, so their
//! constraint forces are affine in the body's accelerations and enter the body's 4×4 system
//! through the sieve's Jacobians; the system is solved once per evaluation. Every force of a
//! non-smooth law comes through [`Form::force`], in the literal form or the modes'.

use nalgebra::{Matrix4, Vector4};

use crate::body::{b_vector, mass_matrix, solve_cofactors, BodyLoads};
use crate::feed::{Column, Layers, Lin};
use crate::laws::contact::Gap;
use crate::laws::{bearing, rope};
use crate::model::Model;
use crate::modes::{contact, each_law, Bearing, Contact, EachLaw, Friction, Member, Modes, RopeMode, NG};
use crate::ropes;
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

    /// The mode of `element` of law `L`; `None` for the literal form.
    #[inline(always)]
    fn mode<L: Member>(self, element: usize) -> Option<L> {
        match self {
            Form::Literal => None,
            Form::Modal(modes) => Some(L::of(modes)[element]),
        }
    }

    /// The force of `element` of law `L`: the literal law's or its mode's; `None` where a mode
    /// holds and the force is the constraint's.
    #[inline(always)]
    pub fn force<L: Member>(self, model: &Model, motion: &Motion, element: usize) -> Option<f64> {
        let (k, at) = (L::coefficients(model, element), L::local(motion, element));
        match self.mode::<L>(element) {
            None => Some(L::literal(&k, &at)),
            Some(mode) => mode.mode_force(&k, &at),
        }
    }

    /// The force of the spring of `element` of law `L` where it is engaged ([`crate::laws::Law::spring`]).
    #[inline(always)]
    fn spring<L: Member>(self, model: &Model, motion: &Motion, element: usize) -> Option<f64> {
        L::spring(self.mode::<L>(element), &L::coefficients(model, element), &L::local(motion, element))
    }
}

/// Forces of one evaluation that the outputs need.
#[derive(Clone, Copy, Debug, Default)]
pub struct Forces {
    /// `(xdd, ydd, alphadd, phidd)`.
    pub qdd: Vector4<f64>,
    /// `S1`, `S2`: rope tensions, N.
    pub s: [f64; 2],
    /// `M_o`: bearing resistance moment, N·m.
    pub bearing_moment: f64,
    /// `ΣF0_j`: normal force of the feed on the sieve, N.
    pub sieve_normal: f64,
}

/// What moves, from the state alone: what every switching function that is not bounded by
/// a force needs.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    /// Penetration `d` of each contact ([`contact`]`(j, c)`), m, and its rate, m/s.
    pub gaps: [Gap; CONTACTS],
    /// Slip velocity of each layer against what is below it, m/s.
    pub slip: [f64; LAYERS],
    pub ropes: ropes::RopeKinematics,
    /// `phid`: the vibrator's speed, and `phid − alphad`: the bearing's relative speed, rad/s.
    pub phid: f64,
    pub rel: f64,
}

/// The reactions of the held modes, which their laws bound: a stuck contact's force, a
/// sticking interface's traction and normal load, a held rope's tension, a held bearing's
/// moment.
#[derive(Clone, Copy, Debug)]
pub struct Reactions {
    pub contact: [f64; CONTACTS],
    pub traction: [f64; LAYERS],
    pub normal: [f64; LAYERS],
    pub tension: [f64; 2],
    pub bearing: f64,
}

impl Motion {
    pub fn of(model: &Model, y: &State) -> Motion {
        let mut gaps = [Gap { d: 0.0, dd: 0.0 }; CONTACTS];
        for j in 0..COLUMNS {
            let lever = model.lever[j];
            let (mut below, mut below_rate) = (y[Y] + lever * y[ALPHA], y[Y + RATE] + lever * y[ALPHA + RATE]);
            for c in 0..LAYERS {
                let (pos, rate) = (y[y_elem(c, j)], y[yd_elem(c, j)]);
                gaps[contact(j, c)] = Gap { d: below - pos, dd: below_rate - rate };
                (below, below_rate) = (pos, rate);
            }
        }
        let mut slip = [0.0; LAYERS];
        let mut lower = y[X + RATE] - model.p.w * y[ALPHA + RATE];
        for (c, v) in slip.iter_mut().enumerate() {
            *v = y[xd_layer(c)] - lower;
            lower = y[xd_layer(c)];
        }
        let q = [y[X], y[Y], y[ALPHA]];
        let qd = [y[X + RATE], y[Y + RATE], y[ALPHA + RATE]];
        let phid = y[PHI + RATE];
        Motion { gaps, slip, ropes: ropes::kinematics(model, q, qd), phid, rel: phid - y[ALPHA + RATE] }
    }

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
                    mode.switching_by_motion(&L::coefficients(model, k), &L::local(motion, k), &mut g[L::functions(k)]);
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
fn switching_by_force(model: &Model, modes: &Modes, motion: &Motion, reactions: &Reactions, g: &mut [f64; NG]) {
    struct ByForce<'a>(&'a Model, &'a Motion, &'a Modes, &'a Reactions, &'a mut [f64; NG]);
    impl EachLaw for ByForce<'_> {
        #[inline(always)]
        fn law<L: Member>(&mut self) {
            let Self(model, motion, modes, reactions, g) = self;
            for (k, mode) in L::of(modes).iter().enumerate() {
                if mode.held() {
                    let (coefficients, at) = (L::coefficients(model, k), L::local(motion, k));
                    L::switching_by_force(&coefficients, &at, L::reaction(reactions, k), &mut g[L::functions(k)]);
                }
            }
        }
    }
    each_law(&mut ByForce(model, motion, modes, reactions, g));
}

/// Evaluates `dy = f(y)` under the given form of the laws and fills the switching functions
/// `g` of the modes (positive while a mode holds; with the literal form, `g` is left as it is).
pub fn evaluate(model: &Model, y: &State, form: Form<'_>, load: &Load, dy: &mut State, g: &mut [f64; NG]) -> Forces {
    let motion = Motion::of(model, y);
    let mut suspension = Suspension::of(model, &motion, form);
    let mut columns = [Column::default(); COLUMNS];
    solve_columns(model, &motion, form, &mut columns);
    let (normal, layers) = layers(model, &motion, form, &columns);
    let (a, b) = body_system(model, y, &motion, &suspension, load, &columns, &layers);
    let qdd = suspension.accelerations(model, &motion, a, b);

    for k in 0..4 {
        dy[k] = y[k + RATE];
        dy[k + RATE] = qdd[k];
    }
    let contacts = column_motion(model, y, &motion, form, &qdd, &columns, dy);
    let traction = layer_motion(y, &motion, &qdd, &layers, dy);
    suspension.energy(model, &motion, form, load, dy);

    if let Form::Modal(modes) = form {
        if motion.switching(model, modes, g) {
            let normal = normal.map(|n| n.at(qdd[0], qdd[1], qdd[2]));
            let (tension, bearing) = (suspension.s, suspension.bearing_moment);
            let reactions = Reactions { contact: contacts, traction, normal, tension, bearing };
            switching_by_force(model, modes, &motion, &reactions, g);
        }
    }
    let sieve_normal = (0..COLUMNS).map(|j| contacts[contact(j, 0)]).sum();
    Forces { qdd, s: suspension.s, bearing_moment: suspension.bearing_moment, sieve_normal }
}

/// The ropes' tensions (eq. 6–11) and the bearing's moment (eq. 2g); a held rope's tension and a
/// held bearing's moment are the constraints', found with the accelerations.
struct Suspension {
    s: [f64; 2],
    held_rope: [bool; 2],
    bearing_moment: f64,
    held_bearing: bool,
}

impl Suspension {
    #[inline(always)]
    fn of(model: &Model, motion: &Motion, form: Form<'_>) -> Suspension {
        let mut s = [0.0; 2];
        let mut held_rope = [false; 2];
        for i in 0..2 {
            match form.force::<RopeMode>(model, motion, i) {
                Some(tension) => s[i] = tension,
                None => held_rope[i] = true,
            }
        }
        let bearing = form.force::<Bearing>(model, motion, 0);
        Suspension { s, held_rope, bearing_moment: bearing.unwrap_or(0.0), held_bearing: bearing.is_none() }
    }

    /// Solves the body's system `a·qdd = b` with the rows of the held ropes and of a held
    /// bearing, whose tensions and moment it writes back.
    #[inline(always)]
    fn accelerations(
        &mut self,
        model: &Model,
        motion: &Motion,
        mut a: Matrix4<f64>,
        mut b: Vector4<f64>,
    ) -> Vector4<f64> {
        let vibrator = self.held_bearing.then(|| bearing::hold_vibrator(&mut a, &mut b));
        let mut qdd = if self.held_rope[0] || self.held_rope[1] {
            rope::solve_with_held_ropes(model, &a, &b, &motion.ropes, self.held_rope, &mut self.s)
        } else {
            solve_cofactors(&a, &b).or_else(|| a.lu().solve(&b)).unwrap_or_else(|| Vector4::repeat(f64::NAN))
        };
        if let Some((row, rhs)) = vibrator {
            qdd[3] = qdd[2];
            self.bearing_moment = rhs - row.dot(&qdd);
        }
        qdd
    }

    /// The drive's work and what the bearing and the ropes' hysteresis dissipate (docs/model.md,
    /// "Energy").
    #[inline(always)]
    fn energy(&self, model: &Model, motion: &Motion, form: Form<'_>, load: &Load, dy: &mut State) {
        dy[W_DRIVE] = load.m * motion.phid;
        dy[D_BEARING] = self.bearing_moment * motion.rel;
        let fd = motion.ropes.fd;
        let ropes = (0..2).filter_map(|i| form.spring::<RopeMode>(model, motion, i).map(|k| (self.s[i] - k) * fd[i]));
        dy[D_ROPE] = ropes.sum();
    }
}

/// The feed normal to the riddle (eq. 12–16, 18): each column's contact forces, solved in place
/// (returned by value, the columns were copied at every evaluation).
#[inline(always)]
fn solve_columns(model: &Model, motion: &Motion, form: Form<'_>, columns: &mut [Column; COLUMNS]) {
    let g_normal = model.p.g * model.cos_beta;
    for j in 0..COLUMNS {
        let mut held = [false; LAYERS];
        let mut free = [0.0; LAYERS];
        for c in 0..LAYERS {
            match form.force::<Contact>(model, motion, contact(j, c)) {
                Some(f) => free[c] = f,
                None => held[c] = true,
            }
        }
        columns[j].solve(&held, &free, &model.elements[j], g_normal);
    }
}

/// The feed along the riddle (eq. 17, 19): the normal load of each interface, affine in
/// `(ydd, alphadd)` through the columns on the sieve, and the layers' tractions, solved.
#[inline(always)]
fn layers(model: &Model, motion: &Motion, form: Form<'_>, columns: &[Column; COLUMNS]) -> ([Lin; LAYERS], Layers) {
    let p = &model.p;
    let mut normal = [Lin::ZERO; LAYERS];
    for (c, n) in normal.iter_mut().enumerate() {
        for (col, lever) in columns.iter().zip(model.lever) {
            n.c += col.offset[c];
            n.y += col.slope[c];
            n.alpha += col.slope[c] * lever;
        }
    }
    let mut held = [false; LAYERS];
    let mut free = [Lin::ZERO; LAYERS];
    for c in 0..LAYERS {
        match form.force::<Friction>(model, motion, c) {
            Some(per_load) => free[c] = normal[c] * per_load,
            None => held[c] = true,
        }
    }
    let sieve_along = Lin { x: 1.0, alpha: -p.w, ..Lin::ZERO };
    (normal, Layers::solve(&held, &free, sieve_along, &model.layers, p.g * model.sin_beta))
}

/// The body's 4 × 4 system `a·qdd = b` (eq. 2a–2f) with the ropes' and the bearing's loads and the
/// feed's: the body feels `−F0_j` at the sieve point under column j and `−T0` along the sieve.
#[inline(always)]
fn body_system(
    model: &Model,
    y: &State,
    motion: &Motion,
    suspension: &Suspension,
    load: &Load,
    columns: &[Column; COLUMNS],
    layers: &Layers,
) -> (Matrix4<f64>, Vector4<f64>) {
    let loads = BodyLoads {
        rope: ropes::generalized_force(model, suspension.s, motion.ropes.delta),
        bearing_moment: suspension.bearing_moment,
        drive_moment: load.m,
        q_x: load.q_x,
        q_y: load.q_y,
    };
    let trig = y[PHI].sin_cos();
    let mut a = mass_matrix(model, trig);
    let mut b = b_vector(model, trig, motion.phid, &loads);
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
    (a, b)
}

/// The feed elements' rates and accelerations for the body's `qdd`, and what the impacts
/// dissipate; returns each contact's force.
#[inline(always)]
fn column_motion(
    model: &Model,
    y: &State,
    motion: &Motion,
    form: Form<'_>,
    qdd: &Vector4<f64>,
    columns: &[Column; COLUMNS],
    dy: &mut State,
) -> [f64; CONTACTS] {
    let mut impact_loss = 0.0;
    let mut forces = [0.0; CONTACTS];
    for j in 0..COLUMNS {
        let sieve_acc = qdd[1] + model.lever[j] * qdd[2];
        for c in 0..LAYERS {
            let (acc, f) = columns[j].at(c, sieve_acc);
            dy[y_elem(c, j)] = y[yd_elem(c, j)];
            dy[yd_elem(c, j)] = acc;
            let k = contact(j, c);
            forces[k] = f;
            let spring = form.spring::<Contact>(model, motion, k).unwrap_or(0.0);
            impact_loss += (f - spring) * motion.gaps[k].dd;
        }
    }
    dy[D_IMPACT] = impact_loss;
    forces
}

/// The layers' rates and accelerations for the body's `qdd`, and what the friction dissipates;
/// returns each interface's traction.
#[inline(always)]
fn layer_motion(y: &State, motion: &Motion, qdd: &Vector4<f64>, layers: &Layers, dy: &mut State) -> [f64; LAYERS] {
    let (xdd, ydd, alphadd) = (qdd[0], qdd[1], qdd[2]);
    let mut tractions = [0.0; LAYERS];
    let mut friction_loss = 0.0;
    for c in 0..LAYERS {
        dy[x_layer(c)] = y[xd_layer(c)];
        dy[xd_layer(c)] = layers.acc[c].at(xdd, ydd, alphadd);
        tractions[c] = layers.traction[c].at(xdd, ydd, alphadd);
        friction_loss -= tractions[c] * motion.slip[c];
    }
    dy[D_FRICTION] = friction_loss;
    tractions
}
