//! The checks of a modelDescription against the FMI 2.0 rules and what this layer provides,
//! and the values derived from it. Every message names the variable or attribute at fault.

use super::parse::{Attributes, ModelDescription, ScalarVariable};
use crate::logger::Category;
use crate::state::State;
use crate::variables::{Capabilities, Causality, Kind};

/// A start value, typed.
pub enum StartValue {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// A variable as the checks read it.
pub struct CheckedVariable {
    pub name: String,
    /// Its description (its name if it has none), the unit appended in brackets.
    pub description: String,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub settable: Vec<State>,
    pub start: StartValue,
    pub min: f64,
    pub max: f64,
    /// Belongs to ModelStructure/InitialUnknowns.
    pub initial_unknown: bool,
}

/// A modelDescription as the checks read it.
pub struct Checked {
    pub model_identifier: String,
    pub capabilities: Capabilities,
    /// In the order of the modelDescription.
    pub variables: Vec<CheckedVariable>,
}

const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern", "false", "fn",
    "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self",
    "Self", "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where", "while", "yield",
];

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && name != "_"
        && !KEYWORDS.contains(&name)
}

fn flag(attrs: &Attributes, name: &str) -> Result<bool, String> {
    match attrs.get(name).map(String::as_str) {
        None | Some("false") => Ok(false),
        Some("true") => Ok(true),
        Some(v) => Err(format!("CoSimulation attribute {name}=\"{v}\" is not a boolean")),
    }
}

fn capabilities(md: &ModelDescription) -> Result<(String, Capabilities), String> {
    if md.has_model_exchange {
        return Err("ModelExchange is declared, but the layer exports Co-Simulation only".into());
    }
    let cs = md.co_simulation.as_ref().ok_or("no CoSimulation element")?;
    let model_identifier = cs.get("modelIdentifier").ok_or("CoSimulation has no modelIdentifier")?.clone();
    for absent in ["needsExecutionTool", "canRunAsynchronuously", "providesDirectionalDerivative"] {
        if flag(cs, absent)? {
            return Err(format!("CoSimulation declares {absent}=\"true\", which the layer does not provide"));
        }
    }
    let order = cs.get("maxOutputDerivativeOrder").map_or("0", String::as_str);
    let max_output_derivative_order = order.parse().map_err(|_| {
        format!("CoSimulation attribute maxOutputDerivativeOrder=\"{order}\" is not an unsigned integer")
    })?;
    let capabilities = Capabilities {
        can_handle_variable_communication_step_size: flag(cs, "canHandleVariableCommunicationStepSize")?,
        can_interpolate_inputs: flag(cs, "canInterpolateInputs")?,
        can_get_and_set_fmu_state: flag(cs, "canGetAndSetFMUstate")?,
        can_serialize_fmu_state: flag(cs, "canSerializeFMUstate")?,
        max_output_derivative_order,
    };
    Ok((model_identifier, capabilities))
}

fn log_categories(md: &ModelDescription) -> Result<(), String> {
    let mut declared: Vec<&str> = md.log_categories.iter().map(String::as_str).collect();
    let mut provided: Vec<&str> = Category::ALL.iter().map(|c| c.name().to_str().expect("ASCII")).collect();
    declared.sort_unstable();
    provided.sort_unstable();
    if declared == provided {
        Ok(())
    } else {
        Err(format!("LogCategories declares {declared:?}; the layer logs exactly {provided:?}"))
    }
}

fn causality(name: &str, v: Option<&str>) -> Result<Causality, String> {
    Ok(match v.unwrap_or("local") {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        other => return Err(format!("variable {name}: unknown causality \"{other}\"")),
    })
}

/// The `initial` of a variable: declared, or the standard's default, checked against the
/// combinations the standard allows (section 2.2.7, tables).
fn initial<'a>(
    name: &str,
    causality: Causality,
    variability: &str,
    declared: Option<&'a str>,
) -> Result<Option<&'a str>, String> {
    use Causality::*;
    let (default, allowed): (Option<&str>, &[&str]) = match (causality, variability) {
        (Parameter, "fixed" | "tunable") => (Some("exact"), &["exact"]),
        (CalculatedParameter | Local, "fixed" | "tunable") => (Some("calculated"), &["approx", "calculated"]),
        (Input, "discrete" | "continuous") | (Independent, "continuous") => (None, &[]),
        (Output | Local, "constant") => (Some("exact"), &["exact"]),
        (Output | Local, "discrete" | "continuous") => (Some("calculated"), &["exact", "approx", "calculated"]),
        _ => {
            return Err(format!(
                "variable {name}: causality {causality:?} with variability \"{variability}\" is not allowed"
            ));
        }
    };
    match declared {
        None => Ok(default),
        Some(i) if allowed.contains(&i) => Ok(Some(i)),
        Some(i) => Err(format!("variable {name}: initial=\"{i}\" is not allowed for {causality:?} {variability}")),
    }
}

/// The states in which `fmi2Set*` may change a variable (section 4.2.4, footnotes of the table).
fn settable(causality: Causality, variability: &str, initial: Option<&str>) -> Vec<State> {
    if variability == "constant" {
        return Vec::new();
    }
    let input = causality == Causality::Input;
    let mut states = Vec::new();
    if input || matches!(initial, Some("exact" | "approx")) {
        states.push(State::Instantiated);
    }
    if input || initial == Some("exact") {
        states.push(State::InitializationMode);
    }
    if input || (causality == Causality::Parameter && variability == "tunable") {
        states.push(State::StepComplete);
    }
    states
}

fn number(name: &str, attribute: &str, attrs: &Attributes, default: f64) -> Result<f64, String> {
    match attrs.get(attribute) {
        None => Ok(default),
        Some(v) => v.trim().parse().map_err(|_| format!("variable {name}: {attribute}=\"{v}\" is not a number")),
    }
}

fn variable(md: &ModelDescription, sv: &ScalarVariable) -> Result<CheckedVariable, String> {
    let attr = |key: &str| sv.attributes.get(key).map(String::as_str);
    let name = attr("name").ok_or("a ScalarVariable without a name")?.to_string();
    if !is_identifier(&name) {
        return Err(format!("variable {name}: the name is not a Rust identifier, so it cannot name its variant"));
    }
    let vr = attr("valueReference").ok_or_else(|| format!("variable {name} has no valueReference"))?;
    let vr = vr.parse().map_err(|_| format!("variable {name}: valueReference \"{vr}\" is not an unsigned integer"))?;
    let causality = causality(&name, attr("causality"))?;
    let variability = attr("variability").unwrap_or("continuous");
    let initial = initial(&name, causality, variability, attr("initial"))?;
    let (element, attrs) = sv.kind.as_ref().ok_or_else(|| format!("variable {name} has no type element"))?;
    if variability == "continuous" && element != "Real" {
        return Err(format!("variable {name}: only a Real can be continuous"));
    }
    let start_text = attrs.get("start");
    let needs_start =
        matches!(causality, Causality::Parameter | Causality::Input) || matches!(initial, Some("exact" | "approx"));
    match (needs_start, start_text) {
        (true, None) => return Err(format!("variable {name} needs a start value")),
        (false, Some(_)) => return Err(format!("variable {name} must not have a start value (initial is calculated)")),
        _ => {}
    }
    let (kind, start, min, max) = typed_value(md, &name, element, attrs, start_text)?;
    check_start(&name, &start, min, max)?;
    let unit = attrs.get("unit").map(|u| format!(" [{u}]")).unwrap_or_default();
    let description = format!("{}{unit}", attr("description").unwrap_or(&name));
    let settable = settable(causality, variability, initial);
    let initial_unknown = causality == Causality::CalculatedParameter
        || (causality == Causality::Output && matches!(initial, Some("approx" | "calculated")));
    Ok(CheckedVariable { name, description, vr, kind, causality, settable, start, min, max, initial_unknown })
}

/// The kind of a variable's type element, its start value (if any) and its range.
fn typed_value(
    md: &ModelDescription,
    name: &str,
    element: &str,
    attrs: &Attributes,
    start_text: Option<&String>,
) -> Result<(Kind, StartValue, f64, f64), String> {
    let bad_start = |s: &String| format!("variable {name}: start=\"{s}\" is not a {element}");
    Ok(match element {
        "Real" => {
            let start = start_text.map(|s| s.trim().parse::<f64>().map_err(|_| bad_start(s))).transpose()?;
            let (min, max) =
                (number(name, "min", attrs, f64::NEG_INFINITY)?, number(name, "max", attrs, f64::INFINITY)?);
            (Kind::Real, start.map_or(StartValue::None, StartValue::Real), min, max)
        }
        "Integer" | "Enumeration" => {
            let (mut min, mut max) = (f64::from(i32::MIN), f64::from(i32::MAX));
            if element == "Enumeration" {
                (min, max) = enumeration_range(md, name, attrs)?;
            }
            let (min, max) = (number(name, "min", attrs, min)?, number(name, "max", attrs, max)?);
            let start = start_text.map(|s| s.trim().parse::<i32>().map_err(|_| bad_start(s))).transpose()?;
            (Kind::Integer, start.map_or(StartValue::None, StartValue::Integer), min, max)
        }
        "Boolean" => {
            let start = start_text.map(|s| match s.as_str() {
                "true" | "1" => Ok(true),
                "false" | "0" => Ok(false),
                _ => Err(bad_start(s)),
            });
            let start = start.transpose()?;
            (Kind::Boolean, start.map_or(StartValue::None, StartValue::Boolean), f64::NEG_INFINITY, f64::INFINITY)
        }
        _ => {
            let start = start_text.cloned().map_or(StartValue::None, StartValue::String);
            (Kind::String, start, f64::NEG_INFINITY, f64::INFINITY)
        }
    })
}

/// The range of an Enumeration variable: its declared type's smallest and largest item values.
fn enumeration_range(md: &ModelDescription, name: &str, attrs: &Attributes) -> Result<(f64, f64), String> {
    let declared =
        attrs.get("declaredType").ok_or_else(|| format!("variable {name}: an Enumeration needs a declaredType"))?;
    let items =
        md.enumerations.get(declared).ok_or_else(|| format!("variable {name}: no Enumeration type {declared}"))?;
    let values: Result<Vec<i32>, _> = items.iter().map(|v| v.parse::<i32>()).collect();
    let values = values.map_err(|_| format!("Enumeration type {declared} has an item value that is not an integer"))?;
    let min = f64::from(*values.iter().min().ok_or_else(|| format!("Enumeration type {declared} has no items"))?);
    let max = f64::from(*values.iter().max().expect("not empty"));
    Ok((min, max))
}

/// A range that is one (min not above max) and holds the start value.
fn check_start(name: &str, start: &StartValue, min: f64, max: f64) -> Result<(), String> {
    if min > max {
        return Err(format!("variable {name}: min {min} exceeds max {max}"));
    }
    let start_number = match start {
        StartValue::Real(x) => Some(*x),
        StartValue::Integer(i) => Some(f64::from(*i)),
        _ => None,
    };
    if let Some(x) = start_number.filter(|x| !(min..=max).contains(x)) {
        return Err(format!("variable {name}: start {x} lies outside [{min}, {max}]"));
    }
    Ok(())
}

/// The values `dependenciesKind` may take (section 2.2.8).
const DEPENDENCY_KINDS: &[&str] = &["dependent", "constant", "fixed", "tunable", "discrete"];

/// What an unknown of one ModelStructure list may depend on.
struct Knowns {
    list: &'static str,
    /// Their description in messages.
    what: &'static str,
    admits: fn(&CheckedVariable) -> bool,
}

/// The `dependencies` of one unknown: present (without it the unknown would depend on every
/// known, and an importer sees algebraic loops that are not there), indices of admitted knowns
/// in ascending order; `dependenciesKind`, if given, one valid kind per index.
fn dependencies(knowns: &Knowns, unknown: &Attributes, of: &str, variables: &[CheckedVariable]) -> Result<(), String> {
    let at = format!("ModelStructure/{}: variable {of}", knowns.list);
    let listed = unknown.get("dependencies").ok_or_else(|| {
        format!("{at} declares no dependencies: list the {} it depends on directly (\"\" for none)", knowns.what)
    })?;
    let tokens: Vec<&str> = listed.split_whitespace().collect();
    if tokens.join(" ") != *listed {
        return Err(format!("{at}: separate the dependencies by single spaces (some importers split on one)"));
    }
    let mut previous = 0;
    for &token in &tokens {
        let j = token.parse::<usize>().ok().filter(|j| (1..=variables.len()).contains(j));
        let j = j.ok_or_else(|| format!("{at} depends on \"{token}\", which is no variable index"))?;
        let known = &variables[j - 1];
        if !(knowns.admits)(known) {
            return Err(format!("{at} depends on {} (index {j}), which is not one of the {}", known.name, knowns.what));
        }
        if j <= previous {
            return Err(format!("{at}: the dependencies must be ascending, each index once"));
        }
        previous = j;
    }
    if let Some(kinds) = unknown.get("dependenciesKind") {
        let kinds: Vec<&str> = kinds.split_whitespace().collect();
        if kinds.len() != tokens.len() || kinds.iter().any(|k| !DEPENDENCY_KINDS.contains(k)) {
            return Err(format!("{at}: dependenciesKind needs one of {DEPENDENCY_KINDS:?} per dependency"));
        }
    }
    Ok(())
}

/// ModelStructure lists exactly `expected` (1-based indices, in order), each with its
/// dependencies.
fn structure(
    knowns: &Knowns,
    listed: &[Attributes],
    expected: &[usize],
    variables: &[CheckedVariable],
) -> Result<(), String> {
    let list = knowns.list;
    let mut indices = Vec::new();
    for unknown in listed {
        let index = unknown.get("index").map(String::as_str).unwrap_or_default();
        let i = index.parse::<usize>().ok().filter(|i| (1..=variables.len()).contains(i));
        let i = i.ok_or_else(|| format!("ModelStructure/{list} lists index \"{index}\", which is no variable"))?;
        dependencies(knowns, unknown, &variables[i - 1].name, variables)?;
        indices.push(i);
    }
    if let Some(i) = expected.iter().find(|i| !indices.contains(i)) {
        return Err(format!("variable {} (index {i}) is missing from ModelStructure/{list}", variables[i - 1].name));
    }
    if let Some(i) = indices.iter().find(|i| !expected.contains(i)) {
        return Err(format!(
            "ModelStructure/{list} lists variable {} (index {i}), which does not belong there",
            variables[i - 1].name
        ));
    }
    if indices != expected {
        return Err(format!("ModelStructure/{list} must list each index once, in ascending order"));
    }
    Ok(())
}

/// After initialization an output depends on inputs only (there are no continuous-time states
/// in Co-Simulation); during initialization also on the parameters (section 2.2.8).
const OUTPUTS: Knowns = Knowns { list: "Outputs", what: "inputs", admits: |v| v.causality == Causality::Input };
const INITIAL_UNKNOWNS: Knowns = Knowns {
    list: "InitialUnknowns",
    what: "inputs and parameters",
    admits: |v| matches!(v.causality, Causality::Input | Causality::Parameter),
};

pub fn check(md: &ModelDescription) -> Result<Checked, String> {
    if md.root.get("fmiVersion").map(String::as_str) != Some("2.0") {
        return Err("fmiVersion must be \"2.0\"".into());
    }
    let (model_identifier, capabilities) = capabilities(md)?;
    log_categories(md)?;
    let variables = md.variables.iter().map(|sv| variable(md, sv)).collect::<Result<Vec<_>, _>>()?;
    for (i, v) in variables.iter().enumerate() {
        if let Some(other) = variables[..i].iter().find(|o| o.name == v.name) {
            return Err(format!("variable {} is declared twice (value references {} and {})", v.name, other.vr, v.vr));
        }
        if let Some(other) = variables[..i].iter().find(|o| o.vr == v.vr) {
            return Err(format!("variable {} reuses value reference {} of variable {}", v.name, v.vr, other.name));
        }
    }
    let indices = |keep: fn(&CheckedVariable) -> bool| -> Vec<usize> {
        variables.iter().enumerate().filter(|(_, v)| keep(v)).map(|(i, _)| i + 1).collect()
    };
    structure(&OUTPUTS, &md.outputs, &indices(|v| v.causality == Causality::Output), &variables)?;
    structure(&INITIAL_UNKNOWNS, &md.initial_unknowns, &indices(|v| v.initial_unknown), &variables)?;
    Ok(Checked { model_identifier, capabilities, variables })
}
