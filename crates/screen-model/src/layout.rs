//! The machine's coordinates: the body's and the vibrator's 8 numbers and the feed's `2·C·L +
//! 2·L` (docs/model.md, "Frames, coordinates and state"), placed in the state vector; the
//! layout (`C` columns, `L` layers) is this build's (`SCREEN_LAYOUT`, build.rs), 4 × 4 by
//! default.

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

/// The machine's coordinates and their rates: the first `PHYSICAL` numbers of the state.
pub type Coordinates = [f64; PHYSICAL];
