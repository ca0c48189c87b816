//! The parts of a modelDescription.xml the layer needs, read as text.

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::BTreeMap;

pub type Attributes = BTreeMap<String, String>;

pub struct ScalarVariable {
    pub attributes: Attributes,
    /// The type element (`Real`, `Integer`, `Boolean`, `String`, `Enumeration`) and its attributes.
    pub kind: Option<(String, Attributes)>,
}

#[derive(Default)]
pub struct ModelDescription {
    pub root: Attributes,
    pub co_simulation: Option<Attributes>,
    pub has_model_exchange: bool,
    pub log_categories: Vec<String>,
    /// Enumeration types by name, with their item values.
    pub enumerations: BTreeMap<String, Vec<String>>,
    pub variables: Vec<ScalarVariable>,
    /// The `Unknown` elements of ModelStructure/Outputs and /InitialUnknowns, their attributes.
    pub outputs: Vec<Attributes>,
    pub initial_unknowns: Vec<Attributes>,
}

fn attributes(e: &BytesStart) -> Result<Attributes, String> {
    let mut map = Attributes::new();
    for a in e.attributes() {
        let a = a.map_err(|e| e.to_string())?;
        let key = a.key.as_ref().to_string();
        let value = a.normalized_value(XmlVersion::Implicit1_0).map_err(|e| e.to_string())?;
        map.insert(key, value.into_owned());
    }
    Ok(map)
}

pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let mut reader = Reader::from_str(xml);
    let mut md = ModelDescription::default();
    let mut path: Vec<String> = Vec::new();
    let mut enumeration: Option<String> = None;
    loop {
        let event = reader.read_event().map_err(|e| format!("at byte {}: {e}", reader.error_position()))?;
        let (element, is_empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = element.name().as_ref().to_string();
        let parent = path.last().map(String::as_str).unwrap_or("");
        let attrs = attributes(element)?;
        match (parent, name.as_str()) {
            ("", "fmiModelDescription") => md.root = attrs,
            ("fmiModelDescription", "CoSimulation") => md.co_simulation = Some(attrs),
            ("fmiModelDescription", "ModelExchange") => md.has_model_exchange = true,
            ("LogCategories", "Category") => md.log_categories.push(attrs.get("name").cloned().unwrap_or_default()),
            ("TypeDefinitions", "SimpleType") => enumeration = attrs.get("name").cloned(),
            ("SimpleType", "Enumeration") => {
                md.enumerations.insert(enumeration.clone().unwrap_or_default(), Vec::new());
            }
            ("Enumeration", "Item") => {
                let items = md.enumerations.get_mut(enumeration.as_deref().unwrap_or_default());
                items.ok_or("Item outside an Enumeration type")?.push(attrs.get("value").cloned().unwrap_or_default());
            }
            ("ModelVariables", "ScalarVariable") => md.variables.push(ScalarVariable { attributes: attrs, kind: None }),
            ("ScalarVariable", kind @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration")) => {
                let variable = md.variables.last_mut().ok_or("type element outside a ScalarVariable")?;
                if variable.kind.replace((kind.to_string(), attrs)).is_some() {
                    let name = variable.attributes.get("name").cloned().unwrap_or_default();
                    return Err(format!("variable {name} has more than one type element"));
                }
            }
            ("Outputs", "Unknown") => md.outputs.push(attrs),
            ("InitialUnknowns", "Unknown") => md.initial_unknowns.push(attrs),
            _ => {}
        }
        if !is_empty {
            path.push(name);
        }
    }
    Ok(md)
}
