//! Mechanical energy of the machine: kinetic, gravity, and what the laws' springs store.

use nalgebra::Vector4;

use crate::body::mass_matrix;
use crate::model::Model;
use crate::modes::{each_law, EachLaw, Losses, Member, Motion};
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
    kinetic + gravity + stored(model, y)
}

/// The energy the laws' springs store, J.
fn stored(model: &Model, y: &State) -> f64 {
    struct Stored<'a>(&'a Model, Motion, f64);
    impl EachLaw for Stored<'_> {
        fn law<L: Member>(&mut self) {
            self.2 += L::stored(self.0, L::relation_of(&self.1));
        }
    }
    let mut stored = Stored(model, Motion::of(model, coordinates(y)), 0.0);
    each_law(&mut stored);
    stored.2
}

/// Energy put in minus energy dissipated so far: the mechanical energy must change by this.
pub fn net_input(y: &State) -> f64 {
    y[W_DRIVE] - Losses::of(y).total()
}
