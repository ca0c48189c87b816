//! The right-hand side of the whole machine: body, vibrator, ropes and feed.
//!
//! Feed (MODEL.md, "Feed: layers and columns", eq. 12–19): elements joined by stuck
//! contacts move as one block, layers joined by sticking interfaces likewise; a block
//! standing on the sieve moves with it, so its constraint forces are affine in the body's
//! accelerations and enter the body's 4×4 system through the sieve's Jacobians. The
//! system is solved once per evaluation (cluster elimination).

use nalgebra::{Matrix4, Matrix6, Vector4, Vector6};

use crate::affine::Affine;
use crate::body::{b_vector, mass_matrix, solve_unpivoted, BodyLoads};
use crate::laws::{bearing_moment, friction_force, impact_branch, impact_force, rope_branch, rope_tension, sgn};
use crate::model::Model;
use crate::modes::{g_contact, g_friction, g_rope, Contact, Friction, Modes, Rope, G_BEARING, NG};
use crate::ropes;
use crate::state::*;

/// Which laws the evaluation applies.
#[derive(Clone, Copy, Debug)]
pub enum Law<'a> {
    /// The paper's `sgn` laws taken literally, branches from the signs of the rates.
    Literal,
    /// The branches and the stuck and stick modes held fixed.
    Modal(&'a Modes),
}

/// Forces of one evaluation that the outputs need.
#[derive(Clone, Copy, Debug, Default)]
pub struct Forces {
    /// `(xdd, ydd, alphadd, phidd)`.
    pub qdd: Vector4<f64>,
    /// `S1`, `S2`: rope tensions, N.
    pub s: [f64; 2],
    /// `M_o`: bearing resistance, N·m.
    pub m_o: f64,
    /// `ΣF0_j`: normal force of the feed on the sieve, N.
    pub sieve_normal: f64,
}

/// Four equal bodies stacked on a moving base (a feed column's elements normal to the riddle,
/// or the layers along it), each joint either held (stuck or sticking: its force is the
/// constraint's) or with a force of its own. Bodies joined by held joints move as one block; a
/// block held to the base moves with it.
struct Chain<'a> {
    /// `held[c]`: joint c (under body c; joint 0 on the base) is held.
    held: [bool; 4],
    /// The base's acceleration, affine in the body's.
    base: Affine,
    /// Mass of one body, and `1/(n·mass)` for blocks of n = 1..4.
    mass: f64,
    inv_mass: &'a [f64; 4],
    /// The field's acceleration along the chain (gravity's component).
    gravity: f64,
}

impl Chain<'_> {
    /// The force on each body from below (joint c) and each body's acceleration, given the
    /// force of a joint that is not held.
    fn solve(&self, mut free_force: impl FnMut(usize) -> Affine) -> ([Affine; 4], [Affine; 4]) {
        let mut force = [Affine::ZERO; 4];
        let mut acc = [Affine::ZERO; 4];
        let mut above = Affine::ZERO;
        let mut top = 4;
        while top > 0 {
            let hi = top - 1;
            let mut lo = hi;
            while lo > 0 && self.held[lo] {
                lo -= 1;
            }
            let on_base = lo == 0 && self.held[0];
            let block = if on_base {
                self.base
            } else {
                force[lo] = free_force(lo);
                (force[lo] - above) * self.inv_mass[hi - lo] + self.gravity
            };
            // A held joint carries what the bodies above it need.
            for c in (if on_base { lo } else { lo + 1 })..=hi {
                force[c] = (block + -self.gravity) * ((hi - c + 1) as f64 * self.mass) + above;
            }
            acc[lo..=hi].fill(block);
            above = force[lo];
            top = lo;
        }
        (force, acc)
    }
}

/// What moves: contact penetrations and rates, slip rates, ropes, bearing's relative rate.
#[derive(Clone, Copy)]
struct Motion<'a> {
    pen: &'a [[f64; LAYERS]; COLUMNS],
    pen_rate: &'a [[f64; LAYERS]; COLUMNS],
    slip: &'a [f64; LAYERS],
    rk: &'a ropes::RopeKinematics,
    rel: f64,
}

/// The forces the modes bound: contacts, normal loads of the interfaces, tractions, ropes.
#[derive(Clone, Copy)]
struct FeedLoads<'a> {
    forces: &'a [[f64; LAYERS]; COLUMNS],
    normal: &'a [Affine; LAYERS],
    qdd: &'a Vector4<f64>,
    tractions: &'a [f64; LAYERS],
    s: &'a [f64; 2],
}

/// Penetration of a contact beyond which a closing gap counts as touching, m.
pub const EPS_GAP: f64 = 1e-13;

/// Evaluates `dy = f(y)` under the given laws and fills the switching functions `g` of the
/// modes (positive while a mode holds; with the literal law, `g` is left as it is).
pub fn evaluate(m: &Model, y: &State, law: Law<'_>, load: &Load, dy: &mut State, g: &mut [f64; NG]) -> Forces {
    let p = &m.p;
    let modes = match law {
        Law::Modal(md) => Some(md),
        Law::Literal => None,
    };
    let q = [y[X], y[Y], y[ALPHA]];
    let qd = [y[X + RATE], y[Y + RATE], y[ALPHA + RATE]];
    let (phi, phid) = (y[PHI], y[PHI + RATE]);
    let g_normal = p.g * m.cos_beta;
    let g_along = p.g * m.sin_beta;

    // Ropes (eq. 6–11) and bearing (eq. 2g).
    let rk = ropes::kinematics(m, q, qd);
    let held = modes.map_or([false; 2], |md| md.rope.map(|r| r == Rope::Held));
    let mut s = [0.0; 2];
    for i in 0..2 {
        s[i] = match modes.map(|md| (md.rope[i], md.rope_taut[i])) {
            None => rope_tension(rk.f[i], m.s0, p.k, p.psi, sgn(rk.fd[i])),
            Some((_, false)) => 0.0,
            Some((Rope::Loading, true)) => rope_branch(rk.f[i], m.s0, p.k, p.psi, 1.0),
            Some((Rope::Unloading, true)) => rope_branch(rk.f[i], m.s0, p.k, p.psi, -1.0),
            // A held rope's tension is the constraint's, found with the accelerations.
            Some((Rope::Held, true)) => 0.0,
        };
    }
    let rel = phid - qd[2];
    let bearing_branch = modes.map_or(sgn(rel), |md| f64::from(md.bearing));
    let m_o = bearing_moment(p.c, p.m_r, phid, bearing_branch);
    let loads =
        BodyLoads { rope: ropes::generalized_force(m, s, rk.delta), m_o, m: load.m, q_x: load.q_x, q_y: load.q_y };
    let trig = phi.sin_cos();
    let mut a = mass_matrix(m, trig);
    let mut b = b_vector(m, trig, phid, &loads);

    // Feed normal to the riddle: contact forces and element accelerations per column.
    let mut pen = [[0.0; LAYERS]; COLUMNS];
    let mut pen_rate = [[0.0; LAYERS]; COLUMNS];
    let mut force = [[Affine::ZERO; LAYERS]; COLUMNS];
    let mut elem_acc = [[Affine::ZERO; LAYERS]; COLUMNS];
    for j in 0..COLUMNS {
        let lever = m.lever[j];
        for c in 0..LAYERS {
            let (below, below_rate) = if c == 0 {
                (q[1] + lever * q[2], qd[1] + lever * qd[2])
            } else {
                (y[y_elem(c - 1, j)], y[yd_elem(c - 1, j)])
            };
            pen[j][c] = below - y[y_elem(c, j)];
            pen_rate[j][c] = below_rate - y[yd_elem(c, j)];
        }
        let stuck = |c: usize| modes.is_some_and(|md| md.contact[j][c] == Contact::Stuck);
        let free_force = |c: usize| {
            let (d, kc) = (pen[j][c], m.contact_stiffness(c));
            match modes.map(|md| md.contact[j][c]) {
                None => impact_force(d, kc, p.r, sgn(pen_rate[j][c])),
                Some(Contact::Compressing) => impact_branch(d, kc, p.r, 1.0),
                Some(Contact::Restoring) => impact_branch(d, kc, p.r, -1.0),
                Some(_) => 0.0,
            }
        };
        let sieve = Affine::along([0.0, 1.0, lever, 0.0]);
        let chain = Chain {
            held: [0, 1, 2, 3].map(stuck),
            base: sieve,
            mass: m.m_elem,
            inv_mass: &m.inv_elem_mass,
            gravity: -g_normal,
        };
        (force[j], elem_acc[j]) = chain.solve(|c| Affine::constant(free_force(c)));
    }

    // Feed along the riddle: friction forces and layer accelerations.
    let mut normal = [Affine::ZERO; LAYERS];
    for (c, n) in normal.iter_mut().enumerate() {
        for column in &force {
            *n = *n + column[c];
        }
    }
    let sieve_rate = qd[0] - p.w * qd[2];
    let mut slip = [0.0; LAYERS];
    for (c, v) in slip.iter_mut().enumerate() {
        let lower = if c == 0 { sieve_rate } else { y[xd_layer(c - 1)] };
        *v = y[xd_layer(c)] - lower;
    }
    let stick = |c: usize| modes.is_some_and(|md| md.friction[c] == Friction::Stick);
    let slip_branch = |c: usize| match modes.map(|md| md.friction[c]) {
        None => sgn(slip[c]),
        Some(Friction::SlipPositive) => 1.0,
        Some(_) => -1.0,
    };
    let sieve_along = Affine::along([1.0, 0.0, -p.w, 0.0]);
    let chain = Chain {
        held: [0, 1, 2, 3].map(stick),
        base: sieve_along,
        mass: m.m_layer,
        inv_mass: &m.inv_layer_mass,
        gravity: g_along,
    };
    let (traction, layer_acc) = chain.solve(|c| normal[c] * friction_force(p.mu, 1.0, slip_branch(c)));

    // The body feels −F0_j at the sieve point under column j and −T0 along the sieve.
    let mut push = |jac: [f64; 4], f: &Affine| {
        for r in 0..4 {
            b[r] -= jac[r] * f.c;
            for k in 0..4 {
                a[(r, k)] += jac[r] * f.q[k];
            }
        }
    };
    for (j, column) in force.iter().enumerate() {
        push([0.0, 1.0, m.lever[j], 0.0], &column[0]);
    }
    push([1.0, 0.0, -p.w, 0.0], &traction[0]);
    let qdd = if held[0] || held[1] {
        solve_with_held_ropes(m, &a, &b, &rk, held, &mut s)
    } else {
        solve_unpivoted(&a, &b).or_else(|| a.lu().solve(&b)).unwrap_or_else(|| Vector4::repeat(f64::NAN))
    };

    // Derivatives.
    for k in 0..4 {
        dy[k] = y[k + RATE];
        dy[k + RATE] = qdd[k];
    }
    let mut impact_loss = 0.0;
    let mut forces = [[0.0; LAYERS]; COLUMNS];
    for j in 0..COLUMNS {
        for i in 0..LAYERS {
            dy[y_elem(i, j)] = y[yd_elem(i, j)];
            dy[yd_elem(i, j)] = elem_acc[j][i].at(&qdd);
            let f = force[j][i].at(&qdd);
            forces[j][i] = f;
            // The spring's own force: what the contact would store; none while it is free.
            let engaged = modes.map_or(pen[j][i] > 0.0, |md| md.contact[j][i] != Contact::Free);
            let spring = if engaged { m.contact_stiffness(i) * pen[j][i] } else { 0.0 };
            impact_loss += (f - spring) * pen_rate[j][i];
        }
    }
    let mut tractions = [0.0; LAYERS];
    let mut friction_loss = 0.0;
    for c in 0..LAYERS {
        dy[x_layer(c)] = y[xd_layer(c)];
        dy[xd_layer(c)] = layer_acc[c].at(&qdd);
        tractions[c] = traction[c].at(&qdd);
        friction_loss -= tractions[c] * slip[c];
    }
    dy[W_DRIVE] = load.m * phid;
    dy[D_BEARING] = m_o * rel;
    let taut = |i: usize| modes.map_or(m.s0 + rk.f[i] > 0.0, |md| md.rope_taut[i]);
    dy[D_ROPE] = (0..2).filter(|&i| taut(i)).map(|i| (s[i] - p.k * (m.s0 + rk.f[i])) * rk.fd[i]).sum();
    dy[D_IMPACT] = impact_loss;
    dy[D_FRICTION] = friction_loss;

    if let Some(md) = modes {
        let motion = Motion { pen: &pen, pen_rate: &pen_rate, slip: &slip, rk: &rk, rel };
        let loads = FeedLoads { forces: &forces, normal: &normal, qdd: &qdd, tractions: &tractions, s: &s };
        switching_functions(m, md, &motion, &loads, g);
    }
    Forces { qdd, s, m_o, sieve_normal: forces.iter().map(|c| c[0]).sum() }
}

/// Solves `A·qdd = b + Σ S_i·n_i` with `n_i·qdd = l_i·delta_i'²` (the elongation's
/// acceleration zero) for the held ropes, whose tensions `S_i` it writes into `s`.
fn solve_with_held_ropes(
    m: &Model,
    a: &Matrix4<f64>,
    b: &Vector4<f64>,
    rk: &ropes::RopeKinematics,
    held: [bool; 2],
    s: &mut [f64; 2],
) -> Vector4<f64> {
    let mut big = Matrix6::zeros();
    let mut rhs = Vector6::zeros();
    big.fixed_view_mut::<4, 4>(0, 0).copy_from(a);
    rhs.fixed_rows_mut::<4>(0).copy_from(b);
    for i in 0..2 {
        let row = 4 + i;
        if !held[i] {
            big[(row, row)] = 1.0;
            continue;
        }
        let n = ropes::direction(m, i, rk.delta[i]);
        for k in 0..4 {
            big[(k, row)] = -n[k];
            big[(row, k)] = n[k];
        }
        rhs[row] = rk.curvature[i];
    }
    let z = big.lu().solve(&rhs).unwrap_or_else(|| Vector6::repeat(f64::NAN));
    for i in 0..2 {
        if held[i] {
            s[i] = z[4 + i];
        }
    }
    z.fixed_rows::<4>(0).into_owned()
}

/// Fills the switching functions of the modes held (INTEGRATOR.md, "Events"), each with its
/// small hysteresis so that a just-switched mode does not switch back at once.
fn switching_functions(m: &Model, md: &Modes, motion: &Motion<'_>, loads: &FeedLoads<'_>, g: &mut [f64; NG]) {
    let Motion { pen, pen_rate, slip, rk, rel } = *motion;
    let FeedLoads { forces, normal, qdd, tractions, s } = *loads;
    let (ev, ef) = (m.eps_v, m.eps_f);
    let never = f64::MAX;
    let r2 = m.p.r * m.p.r;
    for j in 0..COLUMNS {
        for c in 0..LAYERS {
            let (d, dd) = (pen[j][c], pen_rate[j][c]);
            let spring = m.contact_stiffness(c) * d;
            let (ga, gb) = match md.contact[j][c] {
                Contact::Free => (EPS_GAP - d, never),
                Contact::Compressing if m.elastic_contacts() => (d + EPS_GAP, never),
                Contact::Compressing => (dd + ev, never),
                Contact::Restoring => (ev - dd, d + EPS_GAP),
                Contact::Stuck => (forces[j][c] - r2 * spring + ef, spring - forces[j][c] + ef),
            };
            g[g_contact(j, c, 0)] = ga;
            g[g_contact(j, c, 1)] = gb;
        }
    }
    for c in 0..LAYERS {
        let (ga, gb) = match md.friction[c] {
            Friction::Stick => {
                let bound = m.p.mu * normal[c].at(qdd);
                (bound - tractions[c] + ef, bound + tractions[c] + ef)
            }
            Friction::SlipPositive => (slip[c] + ev, never),
            Friction::SlipNegative => (ev - slip[c], never),
        };
        g[g_friction(c, 0)] = ga;
        g[g_friction(c, 1)] = gb;
    }
    for i in 0..2 {
        let loading = m.p.k * (m.s0 + rk.f[i]);
        let (ga, gb) = match md.rope[i] {
            Rope::Loading => (rk.fd[i] + ev, never),
            Rope::Unloading => (ev - rk.fd[i], never),
            Rope::Held => (s[i] - (1.0 - 0.5 * m.p.psi) * loading + m.eps_rope, loading - s[i] + m.eps_rope),
        };
        g[g_rope(i, 0)] = ga;
        g[g_rope(i, 1)] = gb;
        let stretch = m.s0 + rk.f[i];
        g[g_rope(i, 2)] = if md.rope_taut[i] { stretch + EPS_GAP } else { EPS_GAP - stretch };
    }
    g[G_BEARING] = match md.bearing {
        0 => ev - rel.abs(),
        s => f64::from(s) * rel + ev,
    };
}
