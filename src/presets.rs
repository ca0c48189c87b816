//! The named presets of `data/presets.csv` (columns `preset,fmu,parameter,value`): sets of
//! parameter values beside the defaults. The screen applies its own rows; the rows of the motor
//! FMU are applied by the master (`scripts/main.py --scenario paper_fit`).

use crate::error::ScreenError;
use crate::homes::Values;
use crate::variables::DESCRIPTION;
use fmi2_export::{Home, Table};

const TABLE: &str = include_str!("../data/presets.csv");

/// The presets by their `preset` code less one (0 is the defaults).
pub const NAMES: [&str; 1] = ["paper_fit"];

/// A screen parameter's field and the preset's value for it.
type Row = (fn(&mut Values) -> &mut f64, f64);

/// The screen's rows of every preset, each with its preset's name.
fn screen_rows() -> Result<Vec<(&'static str, Row)>, ScreenError> {
    let bad = |line: &str| ScreenError::Preset(format!("data/presets.csv: bad row \"{line}\""));
    let mut rows = Vec::new();
    for line in TABLE.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let [preset, fmu, parameter, value] = line.split(',').collect::<Vec<_>>()[..] else {
            return Err(bad(line));
        };
        if fmu != "screen" {
            continue;
        }
        let field = DESCRIPTION.variables.iter().find(|v| v.name == parameter).map(|v| Values::home(v.var));
        let (Some(Home::Real(field)), Ok(value)) = (field, value.trim().parse::<f64>()) else {
            return Err(bad(line));
        };
        rows.push((preset, (field, value)));
    }
    Ok(rows)
}

/// Whether `code` names a preset (0: the defaults).
pub fn known(code: i32) -> bool {
    usize::try_from(code).is_ok_and(|i| i <= NAMES.len())
}

/// Sets the parameters the presets cover to preset `code`'s values (0: to the defaults), and
/// says what it set.
pub fn apply(code: i32, values: &mut Values) -> Result<String, ScreenError> {
    if !known(code) {
        return Err(ScreenError::Preset(format!("preset = {code} names no preset (0: the defaults, 1: paper_fit)")));
    }
    let name = if code == 0 { "the defaults" } else { NAMES[code as usize - 1] };
    let rows = screen_rows()?;
    let mut defaults = Values::default();
    for (_, (field, _)) in &rows {
        *field(values) = *field(&mut defaults);
    }
    let mut set = 0;
    for (_, (field, value)) in rows.iter().filter(|(preset, _)| *preset == name) {
        *field(values) = *value;
        set += 1;
    }
    Ok(format!("preset {code} ({name}): {set} of the {} preset parameters set from data/presets.csv", rows.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every row of the table names a screen parameter (or another FMU), and each preset
    /// moves the parameters away from the defaults, which 0 restores.
    #[test]
    fn presets_set_and_restore_parameters() {
        let rows = screen_rows().unwrap();
        for (code, name) in (1..).zip(NAMES) {
            assert!(rows.iter().any(|(preset, _)| *preset == name), "{name} has no screen rows");
            let mut v = Values::default();
            apply(code, &mut v).unwrap();
            assert_ne!(v, Values::default(), "{name}");
            apply(0, &mut v).unwrap();
            assert_eq!(v, Values::default(), "{name}");
        }
        assert!(!known(NAMES.len() as i32 + 1));
        assert!(!known(-1));
        assert!(apply(NAMES.len() as i32 + 1, &mut Values::default()).is_err());
    }
}
