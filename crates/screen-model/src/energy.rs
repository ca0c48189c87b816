//! Mechanical energy of the machine: kinetic, gravity, ropes and contact springs.

use nalgebra::Vector4;

use crate::body::mass_matrix;
use crate::model::Model;
use crate::ropes;
use crate::state::*;

/// Total mechanical energy, J, up to a constant.
pub fn mechanical(model: &Model, y: &State) -> f64 {
    let p = &model.p;
    let (sb, cb) = (model.sin_beta, model.cos_beta);
    let qd = Vector4::new(y[X + RATE], y[Y + RATE], y[ALPHA + RATE], y[PHI + RATE]);
    let mut kinetic = 0.5 * qd.dot(&(mass_matrix(model, y[PHI].sin_cos()) * qd));
    let height = |x: f64, yn: f64| yn * cb - x * sb;
    let (x_n, y_n) = (y[X] + y[ALPHA] * p.h_o - p.e * y[PHI].cos(), y[Y] + p.e * y[PHI].sin());
    let mut gravity = p.g * (p.m_o * height(y[X], y[Y]) + p.m_n * height(x_n, y_n));
    for i in 0..LAYERS {
        kinetic += 0.5 * model.m_layer * y[xd_layer(i)].powi(2);
        for j in 0..COLUMNS {
            kinetic += 0.5 * model.m_elem[j] * y[yd_elem(i, j)].powi(2);
            gravity += p.g * model.m_elem[j] * height(y[x_layer(i)], y[y_elem(i, j)]);
        }
    }
    let rk = ropes::kinematics(model, [y[X], y[Y], y[ALPHA]], [0.0; 3]);
    let ropes_energy: f64 = rk.f.iter().map(|&f| ropes::potential(model, f)).sum();
    let mut contacts = 0.0;
    for j in 0..COLUMNS {
        for c in 0..LAYERS {
            let below = if c == 0 { y[Y] + model.lever[j] * y[ALPHA] } else { y[y_elem(c - 1, j)] };
            let d = (below - y[y_elem(c, j)]).max(0.0);
            contacts += 0.5 * model.contact_stiffness(c) * d * d;
        }
    }
    kinetic + gravity + ropes_energy + contacts
}

/// Energy put in minus energy dissipated so far: the mechanical energy must change by this.
pub fn net_input(y: &State) -> f64 {
    y[W_DRIVE] - y[D_BEARING] - y[D_ROPE] - y[D_IMPACT] - y[D_FRICTION]
}
