//! The right-hand side of the whole machine: body, vibrator, ropes and feed.
//!
//! The feed's blocks ([`crate::feed`]) that stand on the sieve move with the body, so their
//! constraint forces are affine in the body's accelerations and enter the body's 4×4 system
//! through the sieve's Jacobians; the system is solved once per evaluation.

use nalgebra::{Matrix4, Matrix6, Vector4, Vector6};

use crate::body::{b_vector, mass_matrix, solve_cofactors, BodyLoads};
use crate::feed::{Column, Layers, Lin};
use crate::laws::contact::EPS_GAP;
use crate::laws::{bearing, impact_force, rope, rope_tension, sgn, Bearing, Contact, Friction, Rope};
use crate::model::Model;
use crate::modes::{g_bearing, g_contact, g_friction, g_rope, Modes, NG};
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
    /// `M_o`: bearing resistance moment, N·m.
    pub bearing_moment: f64,
    /// `ΣF0_j`: normal force of the feed on the sieve, N.
    pub sieve_normal: f64,
}

/// What moves, from the state alone: what every switching function that is not bounded by
/// a force needs.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    /// Penetration `d` of each contact, `[column][level]`, m, and its rate, m/s.
    pub pen: [[f64; LAYERS]; COLUMNS],
    pub pen_rate: [[f64; LAYERS]; COLUMNS],
    /// Slip velocity of each layer against what is below it, m/s.
    pub slip: [f64; LAYERS],
    pub ropes: ropes::RopeKinematics,
    /// `phid − alphad`: the bearing's relative speed, rad/s.
    pub rel: f64,
}

impl Motion {
    pub fn of(model: &Model, y: &State) -> Motion {
        let mut pen = [[0.0; LAYERS]; COLUMNS];
        let mut pen_rate = [[0.0; LAYERS]; COLUMNS];
        for j in 0..COLUMNS {
            let lever = model.lever[j];
            let (mut below, mut below_rate) = (y[Y] + lever * y[ALPHA], y[Y + RATE] + lever * y[ALPHA + RATE]);
            for c in 0..LAYERS {
                let (pos, rate) = (y[y_elem(c, j)], y[yd_elem(c, j)]);
                pen[j][c] = below - pos;
                pen_rate[j][c] = below_rate - rate;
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
        Motion { pen, pen_rate, slip, ropes: ropes::kinematics(model, q, qd), rel: y[PHI + RATE] - y[ALPHA + RATE] }
    }

    /// Fills the switching functions of the modes that the motion alone bounds (docs/model.md,
    /// "Switching functions"); those of stuck contacts, sticking interfaces, held ropes and a
    /// held bearing are left as they are. True if any of those is in force.
    pub fn switching(&self, model: &Model, md: &Modes, g: &mut [f64; NG]) -> bool {
        let (ev, elastic) = (model.eps_v, model.elastic_contacts());
        let mut by_force = false;
        for j in 0..COLUMNS {
            for c in 0..LAYERS {
                match md.contact[j][c].switching_by_motion(self.pen[j][c], self.pen_rate[j][c], elastic, ev) {
                    Some((a, b)) => (g[g_contact(j, c, 0)], g[g_contact(j, c, 1)]) = (a, b),
                    None => by_force = true,
                }
            }
        }
        for c in 0..LAYERS {
            match md.friction[c].switching_by_motion(self.slip[c], ev) {
                Some((a, b)) => (g[g_friction(c, 0)], g[g_friction(c, 1)]) = (a, b),
                None => by_force = true,
            }
        }
        for i in 0..2 {
            match md.rope[i].switching_by_motion(self.ropes.fd[i], ev) {
                Some((a, b)) => (g[g_rope(i, 0)], g[g_rope(i, 1)]) = (a, b),
                None => by_force = true,
            }
            g[g_rope(i, 2)] = rope::switching_taut(md.rope_taut[i], model.s0 + self.ropes.f[i], EPS_GAP);
        }
        match md.bearing.switching_by_motion(self.rel, ev) {
            Some((a, b)) => (g[g_bearing(0)], g[g_bearing(1)]) = (a, b),
            None => by_force = true,
        }
        by_force
    }
}

/// Evaluates `dy = f(y)` under the given laws and fills the switching functions `g` of the
/// modes (positive while a mode holds; with the literal law, `g` is left as it is).
pub fn evaluate(model: &Model, y: &State, law: Law<'_>, load: &Load, dy: &mut State, g: &mut [f64; NG]) -> Forces {
    let p = &model.p;
    let motion = Motion::of(model, y);
    let Motion { pen, pen_rate, slip, ropes: rk, rel } = &motion;
    let rel = *rel;
    let (phi, phid) = (y[PHI], y[PHI + RATE]);

    // Ropes (eq. 6–11) and bearing (eq. 2g).
    let mut s = [0.0; 2];
    let mut held_rope = [false; 2];
    for i in 0..2 {
        s[i] = match law {
            Law::Literal => rope_tension(rk.f[i], model.s0, p.k, p.psi, sgn(rk.fd[i])),
            Law::Modal(md) if !md.rope_taut[i] => 0.0,
            // A held rope's tension is the constraint's, found with the accelerations.
            Law::Modal(md) => md.rope[i].tension(rk.f[i], model.s0, p.k, p.psi).unwrap_or_else(|| {
                held_rope[i] = true;
                0.0
            }),
        };
    }
    let bearing_branch = match law {
        Law::Literal => Some(sgn(rel)),
        Law::Modal(md) => md.bearing.branch(),
    };
    // `c·phid² + M_r`; a held bearing's moment is the constraint's, found with the accelerations.
    let resistance = bearing::bearing_moment(p.c, p.m_r, phid, 1.0);
    let mut bearing_moment = resistance * bearing_branch.unwrap_or(0.0);
    let loads = BodyLoads {
        rope: ropes::generalized_force(model, s, rk.delta),
        bearing_moment,
        drive_moment: load.m,
        q_x: load.q_x,
        q_y: load.q_y,
    };
    let trig = phi.sin_cos();
    let mut a = mass_matrix(model, trig);
    let mut b = b_vector(model, trig, phid, &loads);

    // Feed normal to the riddle (eq. 18): each column's contact forces.
    let g_normal = p.g * model.cos_beta;
    let mut columns = [Column::default(); COLUMNS];
    for j in 0..COLUMNS {
        let mut held = [false; LAYERS];
        let mut free = [0.0; LAYERS];
        for c in 0..LAYERS {
            let (d, kc) = (pen[j][c], model.kc[c]);
            free[c] = match law {
                Law::Literal => impact_force(d, kc, p.r, sgn(pen_rate[j][c])),
                Law::Modal(md) => md.contact[j][c].force(d, kc, p.r).unwrap_or_else(|| {
                    held[c] = true;
                    0.0
                }),
            };
        }
        columns[j].solve(&held, &free, &model.elements, g_normal);
    }

    // Feed along the riddle (eq. 19): the normal load of each interface, affine in
    // (ydd, alphadd) through the columns on the sieve, and the layers' tractions.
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
        let branch = match law {
            Law::Literal => Some(sgn(slip[c])),
            Law::Modal(md) => md.friction[c].branch(),
        };
        match branch {
            Some(branch) => free[c] = normal[c] * (-p.mu * branch),
            None => held[c] = true,
        }
    }
    let sieve_along = Lin { x: 1.0, alpha: -p.w, ..Lin::ZERO };
    let layers = Layers::solve(&held, &free, sieve_along, &model.layers, p.g * model.sin_beta);

    // The body feels −F0_j at the sieve point under column j and −T0 along the sieve.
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
    for (r, jac) in [(0, 1.0), (2, -p.w)] {
        a[(r, 0)] += jac * t0.x;
        a[(r, 1)] += jac * t0.y;
        a[(r, 2)] += jac * t0.alpha;
        b[r] -= jac * t0.c;
    }
    let vibrator = bearing_branch.is_none().then(|| hold_vibrator(&mut a, &mut b));
    let mut qdd = if held_rope[0] || held_rope[1] {
        solve_with_held_ropes(model, &a, &b, rk, held_rope, &mut s)
    } else {
        solve_cofactors(&a, &b).or_else(|| a.lu().solve(&b)).unwrap_or_else(|| Vector4::repeat(f64::NAN))
    };
    if let Some((row, rhs)) = vibrator {
        qdd[3] = qdd[2];
        bearing_moment = rhs - row.dot(&qdd);
    }

    // Derivatives.
    for k in 0..4 {
        dy[k] = y[k + RATE];
        dy[k + RATE] = qdd[k];
    }
    let (xdd, ydd, alphadd) = (qdd[0], qdd[1], qdd[2]);
    let mut impact_loss = 0.0;
    let mut forces = [[0.0; LAYERS]; COLUMNS];
    for j in 0..COLUMNS {
        let sieve_acc = ydd + model.lever[j] * alphadd;
        for c in 0..LAYERS {
            let (acc, f) = columns[j].at(c, sieve_acc);
            dy[y_elem(c, j)] = y[yd_elem(c, j)];
            dy[yd_elem(c, j)] = acc;
            forces[j][c] = f;
            // The spring's own force: what the contact would store; none while it is free.
            let engaged = match law {
                Law::Literal => pen[j][c] > 0.0,
                Law::Modal(md) => md.contact[j][c] != Contact::Free,
            };
            let spring = if engaged { model.kc[c] * pen[j][c] } else { 0.0 };
            impact_loss += (f - spring) * pen_rate[j][c];
        }
    }
    let mut tractions = [0.0; LAYERS];
    let mut friction_loss = 0.0;
    for c in 0..LAYERS {
        dy[x_layer(c)] = y[xd_layer(c)];
        dy[xd_layer(c)] = layers.acc[c].at(xdd, ydd, alphadd);
        tractions[c] = layers.traction[c].at(xdd, ydd, alphadd);
        friction_loss -= tractions[c] * slip[c];
    }
    dy[W_DRIVE] = load.m * phid;
    dy[D_BEARING] = bearing_moment * rel;
    let taut = |i: usize| match law {
        Law::Literal => model.s0 + rk.f[i] > 0.0,
        Law::Modal(md) => md.rope_taut[i],
    };
    dy[D_ROPE] = (0..2).filter(|&i| taut(i)).map(|i| (s[i] - p.k * (model.s0 + rk.f[i])) * rk.fd[i]).sum();
    dy[D_IMPACT] = impact_loss;
    dy[D_FRICTION] = friction_loss;

    if let Law::Modal(md) = law {
        if motion.switching(model, md, g) {
            let normal_at = normal.map(|n| n.at(xdd, ydd, alphadd));
            let bearing = (bearing_moment, resistance);
            switching_by_force(model, md, &motion, &forces, &normal_at, &tractions, &s, bearing, g);
        }
    }
    Forces { qdd, s, bearing_moment, sieve_normal: forces.iter().map(|c| c[0]).sum() }
}

/// Fills the switching functions of the stuck contacts, sticking interfaces, held ropes and a
/// held bearing: their constraint forces stay within the laws' bounds. `bearing`: the
/// bearing's moment and its resistance `c·phid² + M_r`.
#[allow(clippy::too_many_arguments)]
fn switching_by_force(
    model: &Model,
    md: &Modes,
    motion: &Motion,
    forces: &[[f64; LAYERS]; COLUMNS],
    normal: &[f64; LAYERS],
    tractions: &[f64; LAYERS],
    s: &[f64; 2],
    bearing: (f64, f64),
    g: &mut [f64; NG],
) {
    let p = &model.p;
    for j in 0..COLUMNS {
        for c in 0..LAYERS {
            if md.contact[j][c] == Contact::Stuck {
                let spring = model.kc[c] * motion.pen[j][c];
                (g[g_contact(j, c, 0)], g[g_contact(j, c, 1)]) =
                    Contact::switching_by_force(forces[j][c], spring, p.r, model.eps_f);
            }
        }
    }
    for c in 0..LAYERS {
        if md.friction[c] == Friction::Stick {
            (g[g_friction(c, 0)], g[g_friction(c, 1)]) =
                Friction::switching_by_force(tractions[c], normal[c], p.mu, model.eps_f);
        }
    }
    for i in 0..2 {
        if md.rope[i] == Rope::Held {
            let loading = p.k * (model.s0 + motion.ropes.f[i]);
            (g[g_rope(i, 0)], g[g_rope(i, 1)]) = Rope::switching_by_force(s[i], loading, p.psi, model.eps_rope);
        }
    }
    if md.bearing == Bearing::Held {
        let (bearing_moment, resistance) = bearing;
        (g[g_bearing(0)], g[g_bearing(1)]) = Bearing::switching_by_force(bearing_moment, resistance, model.eps_moment);
    }
}

/// Holds the vibrator to the body (`phidd = alphadd`) in `a·qdd = b`, whose rows 2 and 3 carry
/// the bearing's moment with `+` and `−` (here zero): in the coordinates `(x, y, alpha,
/// phi − alpha)` the moment drops out of the sum of those rows, and the relative acceleration
/// is zero. Returns the vibrator's row, from which the moment follows,
/// `M_o = b_3 − a_3·qdd`.
pub(crate) fn hold_vibrator(a: &mut Matrix4<f64>, b: &mut Vector4<f64>) -> (Vector4<f64>, f64) {
    let (row, rhs) = (a.row(3).transpose(), b[3]);
    for c in 0..4 {
        a[(2, c)] += row[c];
    }
    for r in 0..3 {
        a[(r, 2)] += a[(r, 3)];
    }
    a.row_mut(3).fill(0.0);
    a.column_mut(3).fill(0.0);
    a[(3, 3)] = 1.0;
    (b[2], b[3]) = (b[2] + rhs, 0.0);
    (row, rhs)
}

/// Solves `A·qdd = b + Σ S_i·n_i` with `n_i·qdd = l_i·delta_i'²` (the elongation's
/// acceleration zero) for the held ropes, whose tensions `S_i` it writes into `s`.
fn solve_with_held_ropes(
    model: &Model,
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
        let n = ropes::direction(model, i, rk.delta[i]);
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
