//! For build scripts: reads a modelDescription.xml, checks it, and writes into a directory
//! (the build script's `OUT_DIR`):
//!
//! - `variables.rs`: the enum `Var` with one variant per variable and the constant
//!   `DESCRIPTION` (value references, kinds, causalities, settable states, start values,
//!   ranges), for `include!` in the FMU crate;
//! - `modelDescription.xml`: the file to package, with its GUID filled in.
//!
//! [`generate`] returns what the checks read ([`Checked`]), for a build script that checks more
//! files against the modelDescription; [`read`] reads another FMU's without writing anything.
//!
//! The GUID scheme: the modelDescription in the repository carries `guid="@GUID@"`; the GUID is
//! the FNV-1a 128 hash of that file's bytes, placeholder included. A change anywhere in the
//! file gives a new GUID, the library accepts only that GUID, and the packaged XML carries it.

mod parse;
mod rules;

use crate::hash::fnv1a_128;
pub use rules::{Checked, CheckedVariable, StartValue};
use std::fmt::Write;
use std::path::Path;

pub const GUID_PLACEHOLDER: &str = "@GUID@";

/// The GUID of a modelDescription's text.
pub fn guid(xml: &str) -> String {
    let h = fnv1a_128(xml.as_bytes());
    let hex = format!("{h:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..])
}

/// Checks `xml`.
fn check(xml: &str) -> Result<Checked, String> {
    let md = parse::parse(xml)?;
    if md.root.get("guid").map(String::as_str) != Some(GUID_PLACEHOLDER) {
        return Err(format!("the guid attribute must be \"{GUID_PLACEHOLDER}\": the build derives the GUID"));
    }
    rules::check(&md)
}

/// The generated Rust source and the XML to package of a checked `xml`.
fn package(xml: &str, checked: &Checked, source: &str) -> (String, String) {
    let guid = guid(xml);
    let packaged = xml.replacen(&format!("guid=\"{GUID_PLACEHOLDER}\""), &format!("guid=\"{guid}\""), 1);
    (emit(checked, &guid, source), packaged)
}

/// Checks `xml` and returns the generated Rust source and the XML to package.
pub fn generate_from(xml: &str, source: &str) -> Result<(String, String), String> {
    Ok(package(xml, &check(xml)?, source))
}

/// Reads `xml_path`; errors name the file.
fn read_checked(xml_path: &Path) -> Result<(String, Checked), String> {
    let fail = |e: String| format!("{}: {e}", xml_path.display());
    let xml = std::fs::read_to_string(xml_path).map_err(|e| fail(e.to_string()))?;
    let checked = check(&xml).map_err(fail)?;
    Ok((xml, checked))
}

/// Reads and checks the modelDescription at `xml_path`, writing nothing.
pub fn read(xml_path: &Path) -> Result<Checked, String> {
    read_checked(xml_path).map(|(_, checked)| checked)
}

/// Reads `xml_path`, writes `variables.rs` and `modelDescription.xml` into `out_dir`, and
/// returns what the checks read.
pub fn generate(xml_path: &Path, out_dir: &Path) -> Result<Checked, String> {
    let (xml, checked) = read_checked(xml_path)?;
    write(&xml, &checked, &xml_path.display().to_string(), out_dir)?;
    Ok(checked)
}

/// Checks the modelDescription `xml` generated from `source`, writes `variables.rs` and
/// `modelDescription.xml` into `out_dir`, and returns what the checks read; errors name
/// `source`.
pub fn generate_text(xml: &str, source: &str, out_dir: &Path) -> Result<Checked, String> {
    let checked = check(xml).map_err(|e| format!("{source}: {e}"))?;
    write(xml, &checked, source, out_dir)?;
    Ok(checked)
}

fn write(xml: &str, checked: &Checked, source: &str, out_dir: &Path) -> Result<(), String> {
    let (code, packaged) = package(xml, checked, source);
    for (name, text) in [("variables.rs", code), ("modelDescription.xml", packaged)] {
        std::fs::write(out_dir.join(name), text).map_err(|e| format!("{}: {e}", out_dir.join(name).display()))?;
    }
    Ok(())
}

fn number(x: f64) -> String {
    match x {
        f64::INFINITY => "f64::INFINITY".into(),
        f64::NEG_INFINITY => "f64::NEG_INFINITY".into(),
        x => format!("{x:?}"),
    }
}

fn start(s: &StartValue) -> String {
    match s {
        StartValue::None => "None".into(),
        StartValue::Real(x) => format!("Real({})", number(*x)),
        StartValue::Integer(i) => format!("Integer({i})"),
        StartValue::Boolean(b) => format!("Boolean({b})"),
        StartValue::String(s) => format!("String(c{s:?})"),
    }
}

fn entry(out: &mut String, v: &CheckedVariable) {
    let states: Vec<String> = v.settable.iter().map(|s| format!("State::{s:?}")).collect();
    let _ = writeln!(
        out,
        "            Variable {{ var: Var::{name}, name: {name:?}, vr: {vr}, kind: Kind::{kind:?}, \
         causality: Causality::{causality:?}, settable: States::of(&[{states}]), start: Start::{start}, \
         min: {min}, max: {max} }},",
        name = v.name,
        vr = v.vr,
        kind = v.kind,
        causality = v.causality,
        states = states.join(", "),
        start = start(&v.start),
        min = number(v.min),
        max = number(v.max),
    );
}

fn emit(checked: &Checked, guid: &str, source: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "// Generated by fmi2_export::codegen from {source}: edit that file, not this one.\n");
    out.push_str("/// The variables of the modelDescription, one variant each.\n");
    out.push_str("#[allow(non_camel_case_types)]\n#[derive(Clone, Copy, Debug, PartialEq, Eq)]\npub enum Var {\n");
    for v in &checked.variables {
        let _ = writeln!(out, "    /// {}\n    {},", v.description.replace('\n', " "), v.name);
    }
    out.push_str("}\n\n");
    out.push_str("/// The interface of the model as the export layer checks it; variables by value reference.\n");
    out.push_str("pub const DESCRIPTION: ::fmi2_export::Description<Var> = {\n");
    out.push_str(
        "    use ::fmi2_export::{Capabilities, Causality, Description, Kind, Start, State, States, Variable};\n",
    );
    let c = &checked.capabilities;
    let _ = writeln!(
        out,
        "    Description {{\n        model_identifier: {:?},\n        guid: {guid:?},\n        capabilities: Capabilities {{\n            \
         can_handle_variable_communication_step_size: {},\n            can_interpolate_inputs: {},\n            \
         can_get_and_set_fmu_state: {},\n            can_serialize_fmu_state: {},\n            \
         max_output_derivative_order: {},\n        }},\n        variables: &[",
        checked.model_identifier,
        c.can_handle_variable_communication_step_size,
        c.can_interpolate_inputs,
        c.can_get_and_set_fmu_state,
        c.can_serialize_fmu_state,
        c.max_output_derivative_order,
    );
    let mut by_vr: Vec<&CheckedVariable> = checked.variables.iter().collect();
    by_vr.sort_by_key(|v| v.vr);
    for v in by_vr {
        entry(&mut out, v);
    }
    out.push_str("        ],\n    }\n};\n");
    out
}

#[cfg(test)]
mod tests;
