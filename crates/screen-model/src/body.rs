//! Body and vibrator: paper eq. 2a–2f with the interaction forces `P_x`, `P_y` eliminated
//! (docs/model.md, "Body and vibrator"), in the form `A·qdd = b` for `qdd = (xdd, ydd, alphadd, phidd)`.

use nalgebra::{Matrix4, Vector4};

use crate::model::Model;

/// The symmetric mass matrix `A(phi)`, from `(sin(phi), cos(phi))`.
pub fn mass_matrix(model: &Model, (s, c): (f64, f64)) -> Matrix4<f64> {
    let p = &model.p;
    let mt = p.m_o + p.m_n;
    let (mne_s, mne_c) = (p.m_n * p.e * s, p.m_n * p.e * c);
    let mnh = p.m_n * p.h_o;
    Matrix4::new(
        mt,
        0.0,
        mnh,
        mne_s, //
        0.0,
        mt,
        0.0,
        mne_c, //
        mnh,
        0.0,
        p.j_co + mnh * p.h_o,
        p.h_o * mne_s, //
        mne_s,
        mne_c,
        p.h_o * mne_s,
        p.j_cn() + p.m_n * p.e * p.e,
    )
}

/// Generalized forces on the body from everything but the feed.
pub struct BodyLoads {
    /// `S1x + S2x`, `S1y + S2y`, and the ropes' moment `h·(S1x + S2x) + a·(S1y − S2y)`.
    pub rope: [f64; 3],
    /// `M_o`: bearing resistance moment (eq. 2g).
    pub bearing_moment: f64,
    /// `M`: drive moment.
    pub drive_moment: f64,
    /// `Q_x`, `Q_y`: feeding and discharge forces.
    pub q_x: f64,
    pub q_y: f64,
}

/// The vector `b` without the feed's forces (those enter through the sieve's Jacobians),
/// from `(sin(phi), cos(phi))`.
pub fn b_vector(model: &Model, (s, c): (f64, f64), phid: f64, loads: &BodyLoads) -> Vector4<f64> {
    let p = &model.p;
    let mt = p.m_o + p.m_n;
    let centrifugal = p.m_n * p.e * phid * phid;
    let gx = p.g * model.sin_beta;
    Vector4::new(
        mt * gx - centrifugal * c + loads.rope[0] + loads.q_x,
        -mt * p.g * model.cos_beta + centrifugal * s + loads.rope[1] + loads.q_y,
        p.h_o * (p.m_n * gx - centrifugal * c) + loads.bearing_moment + loads.rope[2],
        // cos(phi + beta), expanded to save a second cosine.
        loads.drive_moment - loads.bearing_moment - p.m_n * p.g * p.e * (c * model.cos_beta - s * model.sin_beta),
    )
}

/// Solves `a·x = b` by elimination without pivoting: `a` is the mass matrix (symmetric,
/// positive definite) plus the feed's smaller added-mass and friction terms. `None` when a
/// pivot is not clearly positive, for the caller to fall back on a pivoting solver.
pub fn solve_unpivoted(a: &Matrix4<f64>, b: &Vector4<f64>) -> Option<Vector4<f64>> {
    let mut u = *a;
    let mut x = *b;
    for k in 0..4 {
        let pivot = u[(k, k)];
        if pivot.is_nan() || pivot <= 1e-12 * a[(k, k)].abs().max(1e-300) {
            return None;
        }
        let inv = 1.0 / pivot;
        for r in k + 1..4 {
            let f = u[(r, k)] * inv;
            for c in k + 1..4 {
                u[(r, c)] -= f * u[(k, c)];
            }
            x[r] -= f * x[k];
        }
    }
    for k in (0..4).rev() {
        let mut v = x[k];
        for c in k + 1..4 {
            v -= u[(k, c)] * x[c];
        }
        x[k] = v / u[(k, k)];
    }
    Some(x)
}

/// `P_x`, `P_y`: the vibrator's interaction force on the body, recovered from eq. 2d, 2e.
pub fn interaction_force(model: &Model, (s, c): (f64, f64), phid: f64, qdd: &Vector4<f64>) -> [f64; 2] {
    let p = &model.p;
    let e = p.e;
    [
        p.m_n * p.g * model.sin_beta - p.m_n * (qdd[0] + qdd[2] * p.h_o + qdd[3] * e * s + phid * phid * e * c),
        -p.m_n * p.g * model.cos_beta - p.m_n * (qdd[1] + qdd[3] * e * c - phid * phid * e * s),
    ]
}
