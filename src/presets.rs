//! The named presets of `data/presets.csv` (columns `preset,fmu,parameter,value`): sets of
//! parameter values beside the defaults. The screen applies its own rows (`preset_table.rs`,
//! generated and checked by `build.rs`); the rows of the motor FMU are applied by the master
//! (`scripts/main.py --scenario paper_fit`).

use crate::error::ScreenError;
use crate::homes::Values;
use crate::preset_table::{self, ROWS};
use crate::variables::Var;
use fmi2_export::{Home, Table};

/// Where the value of a preset's parameter lives.
fn field(var: Var) -> Result<fn(&mut Values) -> &mut f64, ScreenError> {
    match Values::home(var) {
        Home::Real(field) => Ok(field),
        _ => Err(ScreenError::Preset(format!("data/presets.csv: {var:?} is not a Real parameter of the screen"))),
    }
}

/// Sets the parameters the presets cover to preset `code`'s values (0: to the defaults), and
/// says what it set.
pub fn apply(code: i32, values: &mut Values) -> Result<String, ScreenError> {
    let Some(name) = preset_table::name(code) else {
        let codes = preset_table::LISTING;
        return Err(ScreenError::Preset(format!("preset = {code} names no preset ({codes})")));
    };
    let mut defaults = Values::default();
    for row in ROWS {
        let home = field(row.var)?;
        *home(values) = *home(&mut defaults);
    }
    let mut set = 0;
    for row in ROWS.iter().filter(|row| row.code == code) {
        *field(row.var)?(values) = row.value;
        set += 1;
    }
    Ok(format!("preset {code} ({name}): {set} of the {} preset parameters set from data/presets.csv", ROWS.len()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::preset_table::NAMES;

    /// Each preset moves the parameters away from the defaults, which 0 restores; a code
    /// beyond the presets is refused.
    #[test]
    fn presets_set_and_restore_parameters() {
        for (code, name) in (1..).zip(NAMES) {
            assert!(ROWS.iter().any(|row| row.code == code), "{name} has no screen rows");
            let mut v = Values::default();
            apply(code, &mut v).unwrap();
            assert_ne!(v, Values::default(), "{name}");
            apply(0, &mut v).unwrap();
            assert_eq!(v, Values::default(), "{name}");
        }
        for code in [-1, NAMES.len() as i32 + 1] {
            assert_eq!(preset_table::name(code), None);
            assert!(apply(code, &mut Values::default()).is_err());
        }
    }
}
