//! The check of `data/presets.csv` (columns `preset,fmu,parameter,value`) against the
//! modelDescriptions of the FMUs its rows name, and the table of presets generated from it:
//! the names by `preset` code (1, 2, … in the order of the file's first rows of each) and the
//! screen's rows. The build fails on any row that is malformed, names no settable Real
//! parameter of its FMU or sets it outside its range, and on a `preset` variable whose `max` or
//! description does not list exactly these presets.

use std::fmt::Write;

const HEADER: &str = "preset,fmu,parameter,value";

/// A parameter a row may set: a settable Real parameter of an FMU, with its range.
pub struct Parameter<'a> {
    pub name: &'a str,
    pub min: f64,
    pub max: f64,
}

/// An FMU rows may name: its name in the column `fmu` and the parameters they may set.
pub struct Fmu<'a> {
    pub name: &'a str,
    pub parameters: Vec<Parameter<'a>>,
}

/// The Integer variable `preset` of the screen's modelDescription that selects a preset.
pub struct Selector<'a> {
    pub min: f64,
    pub max: f64,
    pub description: &'a str,
}

/// One row of the file, checked.
struct Row<'a> {
    preset: &'a str,
    fmu: &'a str,
    parameter: &'a str,
    value: f64,
}

fn is_name(s: &str) -> bool {
    s.starts_with(|c: char| c.is_ascii_alphabetic()) && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Checks line `number` of the file against the FMUs.
fn row<'a>(number: usize, line: &'a str, fmus: &[&Fmu]) -> Result<Row<'a>, String> {
    let fail = |why: String| format!("line {number} \"{line}\": {why}");
    let [preset, fmu, parameter, value] = line.split(',').collect::<Vec<_>>()[..] else {
        return Err(fail(format!("not the four columns {HEADER}")));
    };
    if !is_name(preset) {
        return Err(fail(format!("preset \"{preset}\" is not a name (a letter, then letters, digits or _)")));
    }
    let names: Vec<&str> = fmus.iter().map(|f| f.name).collect();
    let Some(of) = fmus.iter().find(|f| f.name == fmu) else {
        return Err(fail(format!("fmu \"{fmu}\" is none of {}", names.join(", "))));
    };
    let Some(p) = of.parameters.iter().find(|p| p.name == parameter) else {
        return Err(fail(format!("{parameter} is no settable Real parameter of the {fmu} FMU")));
    };
    let value = value.parse::<f64>().map_err(|_| fail(format!("value \"{value}\" is not a number")))?;
    if !(value.is_finite() && p.min <= value && value <= p.max) {
        return Err(fail(format!("{parameter} = {value} lies outside its range [{}, {}]", p.min, p.max)));
    }
    Ok(Row { preset, fmu, parameter, value })
}

/// Rows, each with its preset's code.
type Coded<'a> = Vec<(usize, Row<'a>)>;

/// The rows of `csv`, checked, each with its preset's code, and the presets' names in the order
/// of their first rows.
fn rows<'a>(csv: &'a str, fmus: &[&Fmu]) -> Result<(Coded<'a>, Vec<&'a str>), String> {
    let mut lines = csv.lines().enumerate().map(|(i, line)| (i + 1, line));
    if lines.next().map(|(_, header)| header) != Some(HEADER) {
        return Err(format!("the first line must be the header {HEADER}"));
    }
    let (mut rows, mut names) = (Coded::new(), Vec::new());
    for (number, line) in lines.filter(|(_, line)| !line.is_empty()) {
        let r = row(number, line, fmus)?;
        if rows.iter().any(|(_, o)| (o.preset, o.fmu, o.parameter) == (r.preset, r.fmu, r.parameter)) {
            return Err(format!("line {number}: preset {} sets {} of the {} FMU twice", r.preset, r.parameter, r.fmu));
        }
        let code = match names.iter().position(|n| *n == r.preset) {
            Some(i) => i + 1,
            None => {
                names.push(r.preset);
                names.len()
            }
        };
        rows.push((code, r));
    }
    Ok((rows, names))
}

/// What code 0 selects.
const DEFAULTS: &str = "the defaults";

/// Each code with its name: `(0, "the defaults")`, then the presets from 1.
fn coded<'a>(names: &'a [&'a str]) -> impl Iterator<Item = (usize, &'a str)> {
    (0..).zip(std::iter::once(DEFAULTS).chain(names.iter().copied()))
}

/// Checks that the `preset` variable offers codes 0 (the defaults) to the number of presets
/// and that its description lists each as `code: name` (`0: the defaults`), and no code beyond.
fn check_selector(selector: &Selector, names: &[&str]) -> Result<(), String> {
    let count = names.len();
    if (selector.min, selector.max) != (0.0, count as f64) {
        return Err(format!(
            "the preset variable's range [{}, {}] must be [0, {count}]: 0 the defaults, then the {count} presets",
            selector.min, selector.max
        ));
    }
    let listed = |code: usize, name: &str| selector.description.contains(&format!("{code}: {name}"));
    if let Some((code, name)) = coded(names).find(|&(code, name)| !listed(code, name)) {
        return Err(format!("the preset variable's description must list preset {code} as \"{code}: {name}\""));
    }
    let beyond = format!("{}: ", count + 1);
    if selector.description.contains(&beyond) {
        return Err(format!("the preset variable's description lists a code \"{beyond}\" beyond the {count} presets"));
    }
    Ok(())
}

/// Checks `csv` against `own`, the FMU the code is for, and the `others` its rows may also
/// name, and `own`'s `selector`; returns the Rust source of the table of presets: `NAMES`,
/// `DEFAULTS` (what code 0 selects), the `LISTING` of codes and names for messages, and the
/// `ROWS` of `own` as `Row { code, var, value }` (the includer defines `Row` and `Var`).
pub fn generate(csv: &str, own: &Fmu, others: &[&Fmu], selector: &Selector) -> Result<String, String> {
    let fmus: Vec<&Fmu> = std::iter::once(own).chain(others.iter().copied()).collect();
    let (rows, names) = rows(csv, &fmus)?;
    check_selector(selector, &names)?;
    let mut out = String::from("// Generated by build.rs from data/presets.csv: edit that file, not this one.\n\n");
    out.push_str("/// The presets by their `preset` code less one (0 is the defaults).\n");
    let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    let _ = writeln!(out, "pub const NAMES: [&str; {}] = [{}];\n", names.len(), quoted.join(", "));
    let _ = writeln!(out, "/// What code 0 selects.\npub const DEFAULTS: &str = {DEFAULTS:?};\n");
    let listing: Vec<String> = coded(&names).map(|(code, name)| format!("{code}: {name}")).collect();
    let _ = writeln!(
        out,
        "/// The codes and their names, for messages.\npub const LISTING: &str = {:?};\n",
        listing.join(", ")
    );
    let _ = writeln!(out, "/// The rows of the {} FMU, each with its preset's code.", own.name);
    out.push_str("pub const ROWS: &[Row] = &[\n");
    for (code, r) in rows.iter().filter(|(_, r)| r.fmu == own.name) {
        let _ = writeln!(out, "    Row {{ code: {code}, var: Var::{}, value: {:?} }},", r.parameter, r.value);
    }
    out.push_str("];\n");
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmu(name: &'static str, parameters: &[&'static str]) -> Fmu<'static> {
        Fmu { name, parameters: parameters.iter().map(|&name| Parameter { name, min: 0.0, max: 1.0 }).collect() }
    }

    const SELECTOR: Selector<'static> =
        Selector { min: 0.0, max: 2.0, description: "0: the defaults; 1: a, fitted; 2: b" };

    fn generated(csv: &str) -> Result<String, String> {
        generate(csv, &fmu("screen", &["d0", "c"]), &[&fmu("motor", &["M_k"])], &SELECTOR)
    }

    #[test]
    fn a_valid_table_gives_the_names_in_order_and_the_own_rows() {
        let code =
            generated("preset,fmu,parameter,value\na,screen,d0,0.5\na,motor,M_k,1\n\nb,screen,c,0.25\n").unwrap();
        assert!(code.contains("pub const NAMES: [&str; 2] = [\"a\", \"b\"];"), "{code}");
        assert!(code.contains("Row { code: 1, var: Var::d0, value: 0.5 },"), "{code}");
        assert!(code.contains("Row { code: 2, var: Var::c, value: 0.25 },"), "{code}");
        assert!(!code.contains("M_k"), "{code}");
    }

    /// Each malformed table fails with a message that says what is wrong.
    #[test]
    fn malformed_tables_are_refused_with_their_fault() {
        let header = "preset,fmu,parameter,value\n";
        let two = "a,screen,d0,0.5\nb,screen,c,0.5\n";
        for (csv, fault) in [
            ("preset;fmu;parameter;value\n".to_string(), "header"),
            (format!("{header}a,screen,d0\n"), "four columns"),
            (format!("{header}a,screen,d0,0.5,1\n"), "four columns"),
            (format!("{header}a b,screen,d0,0.5\n"), "not a name"),
            (format!("{header}a,pump,d0,0.5\n"), "none of screen, motor"),
            (format!("{header}a,motor,d0,0.5\n"), "d0 is no settable Real parameter of the motor FMU"),
            (format!("{header}a,motor,M_k,fast\n"), "not a number"),
            (format!("{header}a,motor,M_k,2\n"), "outside its range"),
            (format!("{header}a,motor,M_k,NaN\n"), "outside its range"),
            (format!("{header}{two}a,screen,d0,0.5\n"), "twice"),
            (format!("{header}a,screen,d0,0.5\n"), "range [0, 2] must be [0, 1]"),
            (format!("{header}{two}c,screen,d0,0.5\n"), "range [0, 2] must be [0, 3]"),
            (format!("{header}b,screen,c,0.5\na,screen,d0,0.5\n"), "list preset 1 as \"1: b\""),
        ] {
            let e = generated(&csv).expect_err(&csv);
            assert!(e.contains(fault), "{csv}: {e}");
        }
    }

    /// The description must list the defaults and each preset, and no code beyond.
    #[test]
    fn a_description_that_misses_or_adds_a_code_is_refused() {
        let csv = "preset,fmu,parameter,value\na,screen,d0,0\nb,screen,c,0\n";
        for (description, fault) in [
            ("1: a; 2: b", "\"0: the defaults\""),
            ("0: the defaults; 1: a; 2: b; 3: c", "\"3: \" beyond the 2 presets"),
        ] {
            let e =
                generate(csv, &fmu("screen", &["d0", "c"]), &[], &Selector { description, ..SELECTOR }).unwrap_err();
            assert!(e.contains(fault), "{description}: {e}");
        }
    }
}
