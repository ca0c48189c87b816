//! The rest state of the loaded machine (docs/model.md, "Rest state"): rates zero, the
//! unbalance hanging, the feed columns statically compressed and held by static friction,
//! the body where ropes, feed and gravity balance.

use nalgebra::{Matrix3, Vector3};

use crate::model::Model;
use crate::modes::{Bearing, Modes, Rope, RopeMode, NG};
use crate::rhs::{evaluate, Form};
use crate::state::*;

/// Newton iterations allowed for the body's balance.
const MAX_ITERATIONS: usize = 50;

/// Computes the rest state: the body's balance by Newton's method on the accelerations that
/// the right-hand side gives, with the feed stuck and sticking.
pub fn rest_state(model: &Model) -> (State, Modes) {
    // The balance is sought on the ropes' loading branch; at rest they then hold still.
    let modes = Modes { rope: [RopeMode { branch: Rope::Loading, taut: true }; 2], ..Modes::rest() };
    let mut q = Vector3::zeros();
    let accelerations = |q: &Vector3<f64>| {
        let y = place(model, q);
        let (mut dy, mut g) = ([0.0; N], [0.0; NG]);
        evaluate(model, &y, Form::Modal(&modes), &Load::default(), &mut dy, &mut g);
        Vector3::new(dy[X + RATE], dy[Y + RATE], dy[ALPHA + RATE])
    };
    for _ in 0..MAX_ITERATIONS {
        let r = accelerations(&q);
        if r.amax() < 1e-14 {
            break;
        }
        let mut jac = Matrix3::zeros();
        for k in 0..3 {
            let mut dq = q;
            let step = 1e-7;
            dq[k] += step;
            jac.set_column(k, &((accelerations(&dq) - r) / step));
        }
        match jac.lu().solve(&r) {
            Some(delta) => q -= delta,
            None => break,
        }
    }
    // A bearing with a constant resistance holds the vibrator at rest.
    let bearing = if model.p.m_r > 0.0 { Bearing::Held } else { Bearing::Rest };
    (place(model, &q), Modes { bearing: [bearing], ..Modes::rest() })
}

/// The machine at rest with the body at `q = (x, y, alpha)`: the unbalance hanging at
/// `phi + beta = −pi/2`, each feed column compressed by the weight it carries.
fn place(model: &Model, q: &Vector3<f64>) -> State {
    let mut y = [0.0; N];
    y[X] = q[0];
    y[Y] = q[1];
    y[ALPHA] = q[2];
    y[PHI] = -std::f64::consts::FRAC_PI_2 - model.p.beta;
    for j in 0..COLUMNS {
        let weight = model.m_elem[j] * model.p.g * model.cos_beta;
        let mut level = q[1] + model.lever[j] * q[2];
        for c in 0..LAYERS {
            level -= (LAYERS - c) as f64 * weight / model.contact_stiffness(c);
            y[y_elem(c, j)] = level;
        }
    }
    y
}
