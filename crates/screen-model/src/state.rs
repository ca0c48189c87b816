//! The state vector: the body's and the vibrator's 8 numbers, the feed's `2·C·L + 2·L`
//! (docs/model.md, "Frames, coordinates and state") and five energy accounts; the layout
//! (`C` columns, `L` layers) is this build's (`SCREEN_LAYOUT`, build.rs), 4 × 4 by default.

include!(concat!(env!("OUT_DIR"), "/layout.rs"));
/// Number of normal contacts: one under each element of each column.
pub const CONTACTS: usize = COLUMNS * LAYERS;

/// `x`: displacement of `c_o` along the riddle, m.
pub const X: usize = 0;
/// `y`: displacement of `c_o` normal to the riddle, m.
pub const Y: usize = 1;
/// `alpha`: rotation of the body, clockwise positive, rad.
pub const ALPHA: usize = 2;
/// `phi`: absolute angle of the vibrator, rad.
pub const PHI: usize = 3;
/// Offset of the rate of a coordinate: `X + RATE` is `xdot`.
pub const RATE: usize = 4;
/// The feed's blocks of the state, one after another: the elements' displacements and rates
/// (layer by layer), then the layers' displacements and rates.
const FEED_Y: usize = 8;
const FEED_YD: usize = FEED_Y + CONTACTS;
const LAYER_X: usize = FEED_YD + CONTACTS;
const LAYER_XD: usize = LAYER_X + LAYERS;

/// `y_ij`: normal displacement of feed element (i, j) from its resting place, m.
pub const fn y_elem(i: usize, j: usize) -> usize {
    FEED_Y + COLUMNS * i + j
}
/// `ydot_ij`, m/s.
pub const fn yd_elem(i: usize, j: usize) -> usize {
    FEED_YD + COLUMNS * i + j
}
/// `x_i`: displacement of layer i along the riddle, m.
pub const fn x_layer(i: usize) -> usize {
    LAYER_X + i
}
/// `xdot_i`, m/s.
pub const fn xd_layer(i: usize) -> usize {
    LAYER_XD + i
}
/// Number of physical states.
pub const PHYSICAL: usize = LAYER_XD + LAYERS;

/// Energy accounts, integrated with the motion (J): the work of the drive moment and
/// what the bearings, the rope hysteresis, the impacts and the friction dissipate.
pub const W_DRIVE: usize = PHYSICAL;
pub const D_BEARING: usize = PHYSICAL + 1;
pub const D_ROPE: usize = PHYSICAL + 2;
pub const D_IMPACT: usize = PHYSICAL + 3;
pub const D_FRICTION: usize = PHYSICAL + 4;

/// Length of the integrated vector.
pub const N: usize = PHYSICAL + 5;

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
