//! The state vector: the machine's coordinates ([`crate::layout`]) and the energy accounts, the
//! drive's work and one for what each law of the machine dissipates ([`crate::modes`]).

pub use crate::layout::*;
use crate::modes::LAWS;

/// The work of the drive moment, J; the laws' accounts follow it, in the order of their list.
pub const W_DRIVE: usize = PHYSICAL;

/// Length of the integrated vector.
pub const N: usize = PHYSICAL + 1 + LAWS;

/// The integrated vector.
pub type State = [f64; N];

/// The inputs over a step: a value at the step's start and a rate (for interpolated inputs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// `M`: drive moment on the vibrator, N·m.
    pub m: f64,
    /// `Q_x`: feeding/discharge force on the body along the riddle, N.
    pub q_x: f64,
    /// `Q_y`: feeding/discharge force on the body normal to the riddle, N.
    pub q_y: f64,
    /// `dM/dt`, N·m/s.
    pub m_rate: f64,
    /// `dQ_x/dt`, N/s.
    pub q_x_rate: f64,
    /// `dQ_y/dt`, N/s.
    pub q_y_rate: f64,
}

/// The inputs at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Load {
    pub m: f64,
    pub q_x: f64,
    pub q_y: f64,
}

impl Inputs {
    /// Constant inputs.
    pub fn held(m: f64) -> Self {
        Inputs { m, ..Default::default() }
    }

    /// The inputs `dt` after the step's start.
    pub fn at(&self, dt: f64) -> Load {
        Load { m: self.m + self.m_rate * dt, q_x: self.q_x + self.q_x_rate * dt, q_y: self.q_y + self.q_y_rate * dt }
    }

    pub fn is_finite(&self) -> bool {
        [self.m, self.q_x, self.q_y, self.m_rate, self.q_x_rate, self.q_y_rate].iter().all(|v| v.is_finite())
    }
}

/// The coordinates and their rates in the state `y`.
#[inline(always)]
pub fn coordinates(y: &State) -> &Coordinates {
    y[..PHYSICAL].try_into().expect("the coordinates lead the state")
}

/// The coordinates and their rates in the state `y`, to change.
#[inline(always)]
pub fn coordinates_mut(y: &mut State) -> &mut Coordinates {
    (&mut y[..PHYSICAL]).try_into().expect("the coordinates lead the state")
}
