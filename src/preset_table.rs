//! The presets of `data/presets.csv` as `build.rs` checked and generated them: their names by
//! `preset` code and the screen's rows.

use crate::variables::Var;

/// A screen parameter a preset sets: the preset's code, the parameter, its value.
pub struct Row {
    pub code: i32,
    pub var: Var,
    pub value: f64,
}

include!(concat!(env!("OUT_DIR"), "/presets.rs"));

/// The name of the preset `code` selects ("the defaults" for 0), or `None` if it selects none.
pub fn name(code: i32) -> Option<&'static str> {
    match usize::try_from(code).ok()? {
        0 => Some(DEFAULTS),
        i => NAMES.get(i - 1).copied(),
    }
}
