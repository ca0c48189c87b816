//! Mode changes: what each mode becomes when one of its switching functions reaches zero,
//! and the search for a consistent set of modes after an event.

use nalgebra::{Matrix2, Vector2, Vector4};

use crate::body::mass_matrix;
use crate::model::Model;
use crate::modes::{g_bearing, g_contact, g_friction, g_rope, Bearing, Contact, Friction, Modes, Rope, NG};
use crate::rhs::{evaluate, hold_vibrator, Forces, Law, Motion};
use crate::ropes;
use crate::state::*;

/// Switches every mode whose switching function is not positive; true if any changed.
/// A contact that becomes stuck, an interface that begins to stick or a bearing that begins to
/// hold has its relative rate
/// (below the velocity hysteresis, since its function just crossed) set to exactly zero, so
/// that the hystereses of the modes it may switch to next start from zero.
pub fn switch_violated(m: &Model, y: &mut State, modes: &mut Modes, g: &[f64; NG]) -> bool {
    let hit = |k: usize| g[k] <= 0.0;
    let elastic = m.elastic_contacts();
    let mut changed = false;
    for j in 0..COLUMNS {
        for c in 0..LAYERS {
            let (a, b) = (hit(g_contact(j, c, 0)), hit(g_contact(j, c, 1)));
            if !(a || b) {
                continue;
            }
            let was = modes.contact[j][c];
            modes.contact[j][c] = was.next(a, elastic);
            if modes.contact[j][c] == Contact::Stuck && was != Contact::Stuck {
                hold_contact(m, y, modes, j, c);
            }
            changed = true;
        }
    }
    for c in 0..LAYERS {
        let (a, b) = (hit(g_friction(c, 0)), hit(g_friction(c, 1)));
        if !(a || b) {
            continue;
        }
        modes.friction[c] = modes.friction[c].next(a);
        if modes.friction[c] == Friction::Stick {
            hold_friction(m, y, modes, c);
        }
        changed = true;
    }
    let mut newly_held = false;
    for i in 0..2 {
        let (a, b) = (hit(g_rope(i, 0)), hit(g_rope(i, 1)));
        if a || b {
            let can_hold = m.p.psi > 0.0 && modes.rope_taut[i];
            modes.rope[i] = modes.rope[i].next(a, can_hold);
            newly_held |= modes.rope[i] == Rope::Held;
            changed = true;
        }
        if hit(g_rope(i, 2)) {
            modes.rope_taut[i] = !modes.rope_taut[i];
            changed = true;
        }
    }
    if newly_held {
        hold_ropes(m, y, modes);
    }
    let (a, b) = (hit(g_bearing(0)), hit(g_bearing(1)));
    if a || b {
        modes.bearing = modes.bearing.next(a, m.p.m_r > 0.0);
        if modes.bearing == Bearing::Held {
            // The vibrator takes the body's rate: the relative speed is held from zero.
            y[PHI + RATE] = y[ALPHA + RATE];
        }
        changed = true;
    }
    changed
}

/// Sets the elongation rates of the held ropes to exactly zero by the smallest change of the
/// body's kinetic energy, `qd += A⁻¹·N·s`; the feed standing on the sieve goes along, and the
/// vibrator of a held bearing.
fn hold_ropes(m: &Model, y: &mut State, modes: &Modes) {
    let q = [y[X], y[Y], y[ALPHA]];
    let qd = [y[X + RATE], y[Y + RATE], y[ALPHA + RATE]];
    let rk = ropes::kinematics(m, q, qd);
    // A held bearing takes the vibrator along: its relative speed stays zero.
    let held_bearing = modes.bearing == Bearing::Held;
    let mut a = mass_matrix(m, y[PHI].sin_cos());
    if held_bearing {
        hold_vibrator(&mut a, &mut Vector4::zeros());
    }
    let Some(a_inv) = a.try_inverse() else { return };
    // The held ropes' directions; a rope not held gets a unit row that leaves it alone.
    let mut n = [Vector4::zeros(); 2];
    let mut gram = Matrix2::identity();
    let mut fd = Vector2::zeros();
    for i in 0..2 {
        if modes.rope[i] == Rope::Held {
            n[i] = Vector4::from(ropes::direction(m, i, rk.delta[i]));
            fd[i] = rk.fd[i];
        }
    }
    for r in 0..2 {
        for c in 0..2 {
            if modes.rope[r] == Rope::Held && modes.rope[c] == Rope::Held {
                gram[(r, c)] = n[r].dot(&(a_inv * n[c]));
            }
        }
    }
    let Some(s) = gram.lu().solve(&fd) else { return };
    let mut dqd = a_inv * (n[0] * s[0] + n[1] * s[1]);
    if held_bearing {
        dqd[3] = dqd[2];
    }
    for k in 0..4 {
        y[k + RATE] += dqd[k];
    }
    for j in 0..COLUMNS {
        for c in 0..LAYERS {
            if modes.contact[j][c] != Contact::Stuck {
                break;
            }
            y[yd_elem(c, j)] += dqd[1] + m.lever[j] * dqd[2];
        }
    }
    for c in 0..LAYERS {
        if modes.friction[c] != Friction::Stick {
            break;
        }
        y[xd_layer(c)] += dqd[0] - m.p.w * dqd[2];
    }
}

/// Gives the block above contact (j, c) the normal rate of what is below it.
fn hold_contact(m: &Model, y: &mut State, modes: &Modes, j: usize, c: usize) {
    let below = if c == 0 { y[Y + RATE] + m.lever[j] * y[ALPHA + RATE] } else { y[yd_elem(c - 1, j)] };
    let delta = below - y[yd_elem(c, j)];
    for i in c..LAYERS {
        if i > c && modes.contact[j][i] != Contact::Stuck {
            break;
        }
        y[yd_elem(i, j)] += delta;
    }
}

/// Gives the layers above interface c the rate along the riddle of what is below them.
fn hold_friction(m: &Model, y: &mut State, modes: &Modes, c: usize) {
    let below = if c == 0 { y[X + RATE] - m.p.w * y[ALPHA + RATE] } else { y[xd_layer(c - 1)] };
    let delta = below - y[xd_layer(c)];
    for i in c..LAYERS {
        if i > c && modes.friction[i] != Friction::Stick {
            break;
        }
        y[xd_layer(i)] += delta;
    }
}

/// Modes that a state's rates rule out are replaced by the ones its rates imply: a closed
/// contact with a penetration rate compresses or restores, a slipping interface slips, a
/// stretching rope loads. Modes that hold a rate at zero stay where the rate is zero; the
/// next [`resolve`] checks their forces.
pub fn modes_from_rates(m: &Model, y: &State, modes: &mut Modes) {
    let ev = m.eps_v;
    let motion = Motion::of(m, y);
    for j in 0..COLUMNS {
        for c in 0..LAYERS {
            modes.contact[j][c] = modes.contact[j][c].from_rates(motion.pen[j][c], motion.pen_rate[j][c], ev);
        }
    }
    for c in 0..LAYERS {
        modes.friction[c] = modes.friction[c].from_rates(motion.slip[c], ev);
    }
    for i in 0..2 {
        modes.rope_taut[i] = m.s0 + motion.ropes.f[i] > 0.0;
        modes.rope[i] = modes.rope[i].from_rates(motion.ropes.fd[i], ev);
    }
    modes.bearing = modes.bearing.from_rates(motion.rel, ev);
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
        let forces = evaluate(m, y, Law::Modal(modes), load, dy, g);
        if !switch_violated(m, y, modes, g) {
            return Ok(Resolved { forces, evaluations: round as u64 });
        }
    }
    Err(Inconsistent { t })
}
