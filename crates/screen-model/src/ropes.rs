//! The two ropes with springs (paper eq. 6–11).
//!
//! The elongation `f_i` carries, beside the paper's linear terms (eq. 7), the second-order
//! geometric term `l_i·delta_i²/2` of a rope swung out by `delta_i`. The paper's force
//! components (eq. 9) are exactly `−S_i·∂f_i/∂q` with this term, so the rope forces derive
//! from a potential and the suspension conserves energy; with the linear `f_i` alone they
//! do work around a closed orbit. The term changes the tension by about 1e-4 of its value.

use crate::model::Model;

/// Kinematics of both ropes: elongation `f_i` (eq. 7), its rate (eq. 8), swing angle `delta_i`
/// (eq. 10, 11).
#[derive(Clone, Copy, Debug, Default)]
pub struct RopeKinematics {
    pub f: [f64; 2],
    pub fd: [f64; 2],
    pub delta: [f64; 2],
    /// `l_i·delta_i'²`: the part of the elongation's acceleration not from `qdd`.
    pub curvature: [f64; 2],
}

/// Attachment of rope i: `(−a, +h)` for rope 1, `(+a, +h)` for rope 2; `sign_a` is +1 for
/// rope 1 (its normal displacement is `y + alpha·a`), −1 for rope 2.
const SIGN_A: [f64; 2] = [1.0, -1.0];

pub fn kinematics(model: &Model, q: [f64; 3], qd: [f64; 3]) -> RopeKinematics {
    let p = &model.p;
    let (sb, cb) = (model.sin_beta, model.cos_beta);
    let lengths = [p.l1, p.l2];
    let mut out = RopeKinematics::default();
    for i in 0..2 {
        // Displacement of the attachment along and normal to the riddle, and its rate.
        let u = q[0] + q[2] * p.h;
        let v = q[1] + SIGN_A[i] * q[2] * p.a;
        let ud = qd[0] + qd[2] * p.h;
        let vd = qd[1] + SIGN_A[i] * qd[2] * p.a;
        let l = lengths[i];
        let swing = u * cb + v * sb;
        let delta = swing / l;
        out.delta[i] = delta;
        out.f[i] = -v * cb + u * sb + 0.5 * l * delta * delta;
        let swing_rate = (ud * cb + vd * sb) / l;
        out.fd[i] = -vd * cb + ud * sb + delta * swing_rate * l;
        out.curvature[i] = l * swing_rate * swing_rate;
    }
    out
}

/// `n_i`: the generalized force on `(x, y, alpha, phi)` of a unit tension in rope i (eq. 9
/// with the rope terms of eq. 2a–2c). It is `−∂f_i/∂q`, so the elongation rate is
/// `fd_i = −n_i·qd`.
pub fn direction(model: &Model, i: usize, delta: f64) -> [f64; 4] {
    let (sb, cb) = (model.sin_beta, model.cos_beta);
    let sx = -(sb + delta * cb);
    let sy = cb - delta * sb;
    [sx, sy, model.p.h * sx + SIGN_A[i] * model.p.a * sy, 0.0]
}

/// Generalized force of the two tensions on `(x, y, alpha)`:
/// `(S1x + S2x, S1y + S2y, h·(S1x + S2x) + a·(S1y − S2y))`.
pub fn generalized_force(model: &Model, s: [f64; 2], delta: [f64; 2]) -> [f64; 3] {
    let (n1, n2) = (direction(model, 0, delta[0]), direction(model, 1, delta[1]));
    [0, 1, 2].map(|k| s[0] * n1[k] + s[1] * n2[k])
}

/// Potential energy of a taut rope spring, `½·k·(s0 + f)²`, relative to the unstretched rope.
pub fn potential(model: &Model, f: f64) -> f64 {
    let e = (model.s0 + f).max(0.0);
    0.5 * model.p.k * e * e
}
