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

/// Solves `a·x = b` by cofactors: `a` is the mass matrix (symmetric, positive definite) plus
/// the feed's smaller added-mass and friction terms, so its determinant is clearly positive and
/// the solution needs one division, not a chain of pivots each waiting on the last. `None`
/// when the determinant is not clearly positive (below 1e-12 of the product of the diagonal,
/// its bound for a positive definite matrix), for the caller to fall back on a pivoting solver.
#[inline]
pub fn solve_cofactors(a: &Matrix4<f64>, b: &Vector4<f64>) -> Option<Vector4<f64>> {
    // Of rows r, r + 1.
    let minors = |r: usize| {
        let mut out: Minors = [[0.0; 4]; 4];
        for c0 in 0..4 {
            for c1 in c0 + 1..4 {
                out[c0][c1] = a[(r, c0)] * a[(r + 1, c1)] - a[(r + 1, c0)] * a[(r, c1)];
            }
        }
        out
    };
    let (top, bottom) = (minors(0), minors(2));
    let det = top[0][1] * bottom[2][3] - top[0][2] * bottom[1][3] + top[0][3] * bottom[1][2] + top[1][2] * bottom[0][3]
        - top[1][3] * bottom[0][2]
        + top[2][3] * bottom[0][1];
    let bound = a[(0, 0)] * a[(1, 1)] * a[(2, 2)] * a[(3, 3)];
    if det.is_nan() || det <= 1e-12 * bound.abs() {
        return None;
    }
    let inv_det = 1.0 / det;
    let x = [component::<0>, component::<1>, component::<2>, component::<3>].map(|f| f(a, b, &top, &bottom));
    Some(Vector4::from(x).map(|v| v * inv_det))
}

/// Component `I` of `adj(a)·b`: rows 1 and 0 expanded against the minors of rows 2, 3, rows 3
/// and 2 against those of rows 0, 1, each over the columns other than `I`.
#[inline(always)]
fn component<const I: usize>(a: &Matrix4<f64>, b: &Vector4<f64>, top: &Minors, bottom: &Minors) -> f64 {
    let [c1, c2, c3] = [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]][I];
    let expand = |r: usize, m: &Minors| a[(r, c1)] * m[c2][c3] - a[(r, c2)] * m[c1][c3] + a[(r, c3)] * m[c1][c2];
    let sign = if I.is_multiple_of(2) { 1.0 } else { -1.0 };
    sign * (expand(1, bottom) * b[0] - expand(0, bottom) * b[1] + expand(3, top) * b[2] - expand(2, top) * b[3])
}

/// 2×2 minors of two rows, by column pair `[c0][c1]`, c0 < c1.
type Minors = [[f64; 4]; 4];

/// `P_x`, `P_y`: the vibrator's interaction force on the body, recovered from eq. 2d, 2e.
pub fn interaction_force(model: &Model, (s, c): (f64, f64), phid: f64, qdd: &Vector4<f64>) -> [f64; 2] {
    let p = &model.p;
    let e = p.e;
    [
        p.m_n * p.g * model.sin_beta - p.m_n * (qdd[0] + qdd[2] * p.h_o + qdd[3] * e * s + phid * phid * e * c),
        -p.m_n * p.g * model.cos_beta - p.m_n * (qdd[1] + qdd[3] * e * c - phid * phid * e * s),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;

    #[test]
    fn cofactors_solve_the_loaded_mass_matrix_as_a_pivoting_solver_does() {
        let model = Model::new(Params::throw_5_4()).unwrap();
        let b = Vector4::new(3.0, -2000.0, 40.0, -25.0);
        for phi in [0.0, 0.7, 2.0, 4.4] {
            let mut a = mass_matrix(&model, f64::sin_cos(phi));
            // The feed's added mass under two columns and a slipping layer's friction.
            a[(1, 1)] += 20.0;
            a[(1, 2)] += 9.0;
            a[(2, 1)] += 9.0;
            a[(0, 1)] += 6.0;
            a[(2, 1)] -= 0.9;
            let x = solve_cofactors(&a, &b).unwrap();
            let reference = a.lu().solve(&b).unwrap();
            assert!((x - reference).norm() < 1e-12 * reference.norm(), "phi {phi}: {x} against {reference}");
        }
        let mut singular = mass_matrix(&model, (0.0, 1.0));
        singular.set_row(3, &singular.row(0).clone_owned());
        assert_eq!(solve_cofactors(&singular, &b), None);
    }
}
