//! Mode changes: what each mode becomes when one of its switching functions reaches zero,
//! and the search for a consistent set of modes after an event, for every law of the machine
//! alike ([`crate::modes::each_law`]).

use nalgebra::Vector4;

use crate::body::{project_rates, Held};
use crate::laws::MAX_FUNCTIONS;
use crate::model::Model;
use crate::modes::{each_law, EachLaw, Member, Modes, NG};
use crate::rhs::{constrain, evaluate, Forces, Form, Motion};
use crate::state::*;

/// Switches every mode whose switching function is not positive; true if any changed. A
/// switch into a held mode (a contact that becomes stuck, an interface that begins to stick, a
/// rope or a bearing that begins to hold) holds its relative rate, below the velocity
/// hysteresis since its function just crossed, at exactly zero ([`crate::laws::Law::hold`]), so that the
/// hystereses of the modes it may switch to next start from zero.
pub fn switch_violated(m: &Model, y: &mut State, modes: &mut Modes, g: &[f64; NG]) -> bool {
    struct Switch<'a>(&'a Model, &'a mut State, &'a mut Modes, &'a [f64; NG], bool);
    impl EachLaw for Switch<'_> {
        fn law<L: Member>(&mut self) {
            let Self(m, y, modes, g, changed) = self;
            let mut newly_held = false;
            for k in 0..L::ELEMENTS {
                let mut hit = [false; MAX_FUNCTIONS];
                let hit = &mut hit[..L::FUNCTIONS];
                for (h, &v) in hit.iter_mut().zip(&g[L::functions(k)]) {
                    *h = v <= 0.0;
                }
                if !hit.contains(&true) {
                    continue;
                }
                let was = L::of(modes)[k];
                let now = was.after(&L::coefficients(m, k), hit);
                L::of_mut(modes)[k] = now;
                *changed = true;
                if now.held() && !was.held() {
                    newly_held = true;
                    if L::HOLDS_EACH {
                        L::hold(m, coordinates_mut(y), L::of(modes), k);
                    }
                }
            }
            if newly_held && !L::HOLDS_EACH {
                hold_through_body(m, y, modes);
            }
        }
    }
    let mut switch = Switch(m, y, modes, g, false);
    each_law(&mut switch);
    switch.4
}

/// Sets the rates that the held constraints on the body hold to exactly zero, by the smallest
/// change of the body's kinetic energy; the elements that held modes join to the body go along.
fn hold_through_body(m: &Model, y: &mut State, modes: &Modes) {
    struct Carry<'a>(&'a Model, &'a mut Coordinates, &'a Modes, Vector4<f64>);
    impl EachLaw for Carry<'_> {
        fn law<L: Member>(&mut self) {
            L::carry(self.0, self.1, L::of(self.2), &self.3);
        }
    }
    let mut held = Held::default();
    constrain(m, &Motion::of(m, coordinates(y)), modes, &mut held);
    let Some(dqd) = project_rates(m, y[PHI], &held) else { return };
    for k in 0..4 {
        y[k + RATE] += dqd[k];
    }
    each_law(&mut Carry(m, coordinates_mut(y), modes, dqd));
}

/// Modes that a state's rates rule out are replaced by the ones its rates imply: a closed
/// contact with a penetration rate compresses or restores, a slipping interface slips, a
/// stretching rope loads. Modes that hold a rate at zero stay where the rate is zero; the
/// next [`resolve`] checks their forces.
pub fn modes_from_rates(m: &Model, y: &State, modes: &mut Modes) {
    struct Implied<'a>(&'a Model, Motion, &'a mut Modes);
    impl EachLaw for Implied<'_> {
        fn law<L: Member>(&mut self) {
            let Self(m, motion, modes) = self;
            for (k, mode) in L::of_mut(modes).iter_mut().enumerate() {
                *mode = mode.implied(&L::coefficients(m, k), &L::local(L::relation_of(motion), k));
            }
        }
    }
    each_law(&mut Implied(m, Motion::of(m, coordinates(y)), modes));
}

/// The modes could not be made consistent: they keep switching at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inconsistent {
    pub t: f64,
}

/// Switching rounds tried at one instant before giving up.
const MAX_ROUNDS: usize = 64;

/// What [`resolve`] found: the forces under the consistent modes and the right-hand sides it
/// evaluated.
pub struct Resolved {
    pub forces: Forces,
    pub evaluations: u64,
}

/// Switches modes until every switching function is positive at `y`; leaves `dy` and `g`
/// evaluated under the final modes. `known`: switching functions already evaluated at `y`
/// (a located event's), whose violated modes are switched before the first evaluation.
#[allow(clippy::too_many_arguments)]
pub fn resolve(
    m: &Model,
    t: f64,
    y: &mut State,
    modes: &mut Modes,
    load: &Load,
    dy: &mut State,
    g: &mut [f64; NG],
    known: Option<&[f64; NG]>,
) -> Result<Resolved, Inconsistent> {
    if let Some(known) = known {
        switch_violated(m, y, modes, known);
    }
    for round in 1..=MAX_ROUNDS {
        let forces = evaluate(m, y, Form::Modal(modes), load, dy, g);
        if !switch_violated(m, y, modes, g) {
            return Ok(Resolved { forces, evaluations: round as u64 });
        }
    }
    Err(Inconsistent { t })
}
