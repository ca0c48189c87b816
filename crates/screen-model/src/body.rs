//! Body and vibrator: paper eq. 2a–2f with the interaction forces `P_x`, `P_y` eliminated
//! (docs/model.md, "Body and vibrator"), in the form `A·qdd = b` for `qdd = (xdd, ydd, alphadd, phidd)`,
//! and its solution under the constraints of held modes.

use nalgebra::{Matrix2, Matrix4, Matrix6, Vector2, Vector4, Vector6};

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

/// The vector `b` before the laws' loads: inertia and gravity of body and vibrator on
/// `(x, y, alpha)`, the drive moment `M` on the vibrator; [`finish_b`] completes it after the
/// laws have entered theirs (the sums keep this order: the trajectories depend on their last
/// bits). From `(sin(phi), cos(phi))`.
pub fn b_before_laws(model: &Model, (s, c): (f64, f64), phid: f64, drive_moment: f64) -> Vector4<f64> {
    let p = &model.p;
    let mt = p.m_o + p.m_n;
    let centrifugal = p.m_n * p.e * phid * phid;
    let gx = p.g * model.sin_beta;
    Vector4::new(
        mt * gx - centrifugal * c,
        -mt * p.g * model.cos_beta + centrifugal * s,
        p.h_o * (p.m_n * gx - centrifugal * c),
        drive_moment,
    )
}

/// Adds to `b` the feeding and discharge forces `Q_x`, `Q_y` and gravity's moment on the
/// vibrator; the feed's forces enter through the sieve's Jacobians after.
pub fn finish_b(model: &Model, (s, c): (f64, f64), q_x: f64, q_y: f64, b: &mut Vector4<f64>) {
    let p = &model.p;
    b[0] += q_x;
    b[1] += q_y;
    // cos(phi + beta), expanded to save a second cosine.
    b[3] -= p.m_n * p.g * p.e * (c * model.cos_beta - s * model.sin_beta);
}

/// The body's system takes at most this many rows of held constraints.
pub const ROWS: usize = 2;

/// A held constraint on the body's motion, `n·qdd = curvature`: `n` the generalized force of a
/// unit of its multiplier, `rate = −n·qd` the rate it holds at zero.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    pub n: [f64; 4],
    pub curvature: f64,
    pub rate: f64,
}

/// The constraints held modes put on the body: rows with multipliers, and the vibrator tied
/// to the body (`phid = alphad`, a moment between them holding it).
#[derive(Clone, Copy, Debug, Default)]
pub struct Held {
    pub rows: [Option<Row>; ROWS],
    pub tie: bool,
}

impl Held {
    fn any_row(&self) -> bool {
        self.rows.iter().any(Option::is_some)
    }
}

/// Solves the body's system `a·qdd = b` under the held constraints; writes the rows'
/// multipliers and returns the accelerations and the tie's moment.
#[inline(always)]
pub fn solve_held(
    mut a: Matrix4<f64>,
    mut b: Vector4<f64>,
    held: &Held,
    multipliers: &mut [f64; ROWS],
) -> (Vector4<f64>, f64) {
    let vibrator = held.tie.then(|| tie_vibrator(&mut a, &mut b));
    let mut qdd = if held.any_row() {
        solve_with_rows(&a, &b, &held.rows, multipliers)
    } else {
        solve_cofactors(&a, &b).or_else(|| a.lu().solve(&b)).unwrap_or_else(|| Vector4::repeat(f64::NAN))
    };
    let mut tie_moment = 0.0;
    if let Some((row, rhs)) = vibrator {
        qdd[3] = qdd[2];
        tie_moment = rhs - row.dot(&qdd);
    }
    (qdd, tie_moment)
}

/// Ties the vibrator to the body (`phidd = alphadd`) in `a·qdd = b`, whose rows 2 and 3 carry
/// the moment between them with `+` and `−`: in the coordinates `(x, y, alpha, phi − alpha)`
/// the moment drops out of the sum of those rows, and the relative acceleration is zero.
/// Returns the vibrator's row, from which the moment follows, `M = b_3 − a_3·qdd`.
pub fn tie_vibrator(a: &mut Matrix4<f64>, b: &mut Vector4<f64>) -> (Vector4<f64>, f64) {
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

/// Solves `A·qdd = b + Σ λ_i·n_i` with `n_i·qdd = curvature_i` for the held rows, whose
/// multipliers `λ_i` it writes.
fn solve_with_rows(
    a: &Matrix4<f64>,
    b: &Vector4<f64>,
    rows: &[Option<Row>; ROWS],
    multipliers: &mut [f64; ROWS],
) -> Vector4<f64> {
    let mut big = Matrix6::zeros();
    let mut rhs = Vector6::zeros();
    big.fixed_view_mut::<4, 4>(0, 0).copy_from(a);
    rhs.fixed_rows_mut::<4>(0).copy_from(b);
    for (i, held) in rows.iter().enumerate() {
        let r = 4 + i;
        let Some(row) = held else {
            big[(r, r)] = 1.0;
            continue;
        };
        for k in 0..4 {
            big[(k, r)] = -row.n[k];
            big[(r, k)] = row.n[k];
        }
        rhs[r] = row.curvature;
    }
    let z = big.lu().solve(&rhs).unwrap_or_else(|| Vector6::repeat(f64::NAN));
    for (i, held) in rows.iter().enumerate() {
        if held.is_some() {
            multipliers[i] = z[4 + i];
        }
    }
    z.fixed_rows::<4>(0).into_owned()
}

/// The change of the body's rates that holds the rates of the held rows at exactly zero with
/// the smallest change of its kinetic energy, `qd += A⁻¹·N·λ`, a tied vibrator going along;
/// `None` where the system is singular.
pub fn project_rates(model: &Model, phi: f64, held: &Held) -> Option<Vector4<f64>> {
    let mut a = mass_matrix(model, phi.sin_cos());
    if held.tie {
        tie_vibrator(&mut a, &mut Vector4::zeros());
    }
    let a_inv = a.try_inverse()?;
    // The held rows' directions; a row not held gets a unit row that leaves it alone.
    let mut n = [Vector4::zeros(); ROWS];
    let mut gram = Matrix2::identity();
    let mut rate = Vector2::zeros();
    for (i, row) in held.rows.iter().enumerate() {
        if let Some(row) = row {
            n[i] = Vector4::from(row.n);
            rate[i] = row.rate;
        }
    }
    for r in 0..ROWS {
        for c in 0..ROWS {
            if held.rows[r].is_some() && held.rows[c].is_some() {
                gram[(r, c)] = n[r].dot(&(a_inv * n[c]));
            }
        }
    }
    let s = gram.lu().solve(&rate)?;
    let mut dqd = a_inv * (n[0] * s[0] + n[1] * s[1]);
    if held.tie {
        dqd[3] = dqd[2];
    }
    Some(dqd)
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
