//! What the simulator reports of the machine at one instant.

use crate::body::interaction_force;
use crate::energy;
use crate::model::Model;
use crate::modes::Losses;
use crate::rhs::Forces;
use crate::state::*;

/// Derived outputs (SI units).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub x: f64,
    pub y: f64,
    pub alpha: f64,
    pub phi: f64,
    /// `phid`: the vibrator speed, rad/s.
    pub omega: f64,
    /// `d omega/dt`, rad/s².
    pub omega_dot: f64,
    pub x_dot: f64,
    pub y_dot: f64,
    pub alpha_dot: f64,
    /// `S1`, `S2`: rope tensions, N.
    pub s1: f64,
    pub s2: f64,
    /// `|P|`: the bearing load, N.
    pub bearing_load: f64,
    /// `ΣF0_j`: normal force of the feed on the sieve, N.
    pub sieve_force: f64,
    /// Mass-weighted mean of the layer rates along the riddle, m/s.
    pub transport_velocity: f64,
    /// `x_i`: layer displacements along the riddle, m.
    pub layer_x: [f64; LAYERS],
    /// `y_ij`: normal displacements of the feed elements, `[layer][column]`, m.
    pub feed_y: [[f64; COLUMNS]; LAYERS],
    /// `y + p_j·alpha`: normal displacement of the sieve under each column, m.
    pub sieve_y: [f64; COLUMNS],
    /// Mechanical energy (kinetic, gravity, ropes, contacts), J.
    pub energy: f64,
    /// Work of the drive moment, J.
    pub drive_work: f64,
    /// Energy each law has dissipated, J.
    pub losses: Losses,
}

impl Outputs {
    pub fn new(model: &Model, y: &State, dy: &State, f: &Forces) -> Self {
        let p = interaction_force(model, y[PHI].sin_cos(), y[PHI + RATE], &f.qdd);
        Outputs {
            x: y[X],
            y: y[Y],
            alpha: y[ALPHA],
            phi: y[PHI],
            omega: y[PHI + RATE],
            omega_dot: dy[PHI + RATE],
            x_dot: y[X + RATE],
            y_dot: y[Y + RATE],
            alpha_dot: y[ALPHA + RATE],
            s1: f.s[0],
            s2: f.s[1],
            bearing_load: p[0].hypot(p[1]),
            sieve_force: f.sieve_normal,
            transport_velocity: (0..LAYERS).map(|i| y[xd_layer(i)]).sum::<f64>() / LAYERS as f64,
            layer_x: std::array::from_fn(|i| y[x_layer(i)]),
            feed_y: std::array::from_fn(|i| std::array::from_fn(|j| y[y_elem(i, j)])),
            sieve_y: std::array::from_fn(|j| y[Y] + model.lever[j] * y[ALPHA]),
            energy: energy::mechanical(model, y),
            drive_work: y[W_DRIVE],
            losses: Losses::of(y),
        }
    }
}
