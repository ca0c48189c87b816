//! The non-smooth laws of the paper, one module each: the literal law (its `sgn` taken from
//! the sign of a rate), the force of each mode the integrator holds fixed within a step, the
//! mode's switching functions (positive while it holds) and the transitions between modes.
//!
//! - [`contact`]: the impact law of eq. 12–16;
//! - [`friction`]: Coulomb friction, eq. 17;
//! - [`rope`]: the rope hysteresis, eq. 6;
//! - [`bearing`]: the bearing's resistance, eq. 2g.

pub mod bearing;
pub mod contact;
pub mod friction;
pub mod rope;

pub use bearing::{bearing_moment, Bearing};
pub use contact::{impact_branch, impact_force, Contact};
pub use friction::{friction_force, Friction};
pub use rope::{rope_branch, rope_tension, Rope};

/// The mode a rate implies where it rules the `present` one out: `positive` above `eps_v`,
/// `negative` below `−eps_v`; within the hysteresis the present mode stays.
pub fn by_rate<T>(present: T, rate: f64, eps_v: f64, positive: T, negative: T) -> T {
    if rate > eps_v {
        positive
    } else if rate < -eps_v {
        negative
    } else {
        present
    }
}

/// `sgn` with `sgn(0) = 0`, as the paper defines it.
pub fn sgn(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}
