//! Each inconsistency of a modelDescription fails generation with a message naming its cause.

use super::*;

const VALID: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="T" guid="@GUID@">
  <CoSimulation modelIdentifier="T" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="3"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents"/><Category name="logStatusError"/><Category name="logStatusFatal"/><Category name="logCalls"/>
  </LogCategories>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous" description="input u">
      <Real start="0" min="-1" max="1" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="k" valueReference="3" causality="parameter" variability="fixed"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="4" causality="parameter" variability="tunable"><Enumeration declaredType="Mode" start="3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="1"/></Outputs>
    <InitialUnknowns><Unknown index="2" dependencies="1 3"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

fn error_of(xml: &str) -> String {
    generate_from(xml, "test.xml").expect_err("the description should be rejected")
}

#[test]
fn a_valid_description_generates_its_table() {
    let (code, packaged) = generate_from(VALID, "test.xml").unwrap();
    assert!(code.contains("pub enum Var {"));
    assert!(code.contains("/// input u [N]"));
    assert!(code.contains("name: \"u\", vr: 1, kind: Kind::Real, causality: Causality::Input"));
    assert!(code.contains("States::of(&[State::Instantiated, State::InitializationMode, State::StepComplete])"));
    assert!(code.contains("start: Start::Real(0.0), min: -1.0, max: 1.0"));
    // An Enumeration is an Integer ranging over its items; a tunable parameter is settable after initialization.
    assert!(code.contains("start: Start::Integer(3), min: 1.0, max: 3.0"));
    assert!(code.contains("name: \"mode\", vr: 4, kind: Kind::Integer, causality: Causality::Parameter, settable: States::of(&[State::Instantiated, State::InitializationMode, State::StepComplete])"));
    assert!(code.contains("name: \"k\", vr: 3, kind: Kind::Real, causality: Causality::Parameter, settable: States::of(&[State::Instantiated, State::InitializationMode])"));
    assert!(code.contains("name: \"y\", vr: 2, kind: Kind::Real, causality: Causality::Output, settable: States::of(&[]), start: Start::None"));
    let guid = guid(VALID);
    assert!(packaged.contains(&format!("guid=\"{guid}\"")));
    assert_eq!(guid.len(), 38);
    assert!(code.contains("max_output_derivative_order: 0,"), "not declared: none");
    let (code, _) = generate_from(
        &VALID.replace("canSerializeFMUstate", "maxOutputDerivativeOrder=\"1\" canSerializeFMUstate"),
        "t",
    )
    .unwrap();
    assert!(code.contains("max_output_derivative_order: 1,"));
}

#[test]
fn the_guid_follows_the_content() {
    assert_ne!(guid(VALID), guid(&VALID.replace("input u", "input v")));
}

#[test]
fn inconsistencies_name_their_variable() {
    let cases = [
        (
            VALID.replace("valueReference=\"3\"", "valueReference=\"2\""),
            "variable k reuses value reference 2 of variable y",
        ),
        (VALID.replace("<Real start=\"2\"/>", "<Real/>"), "variable k needs a start value"),
        (
            VALID.replace("<Outputs><Unknown index=\"2\" dependencies=\"1\"/></Outputs>", "<Outputs/>"),
            "variable y (index 2) is missing from ModelStructure/Outputs",
        ),
        (VALID.replace("<Outputs>", "<Outputs><Unknown index=\"3\" dependencies=\"\"/>"), "lists variable k (index 3)"),
        (
            VALID.replace("index=\"2\" dependencies=\"1\"/></Outputs>", "index=\"7\"/></Outputs>"),
            "lists index \"7\", which is no variable",
        ),
        (VALID.replace("name=\"k\"", "name=\"u\""), "variable u is declared twice"),
        (VALID.replace("name=\"k\"", "name=\"der(u)\""), "variable der(u): the name is not a Rust identifier"),
        (VALID.replace("<Real/>", "<Real start=\"1\"/>"), "variable y must not have a start value"),
        (VALID.replace("start=\"0\" min", "start=\"5\" min"), "variable u: start 5 lies outside [-1, 1]"),
        (VALID.replace("start=\"3\"/>", "start=\"x\"/>"), "variable mode: start=\"x\" is not a Enumeration"),
        (
            VALID.replace("variability=\"fixed\"", "variability=\"continuous\""),
            "variable k: causality Parameter with variability \"continuous\"",
        ),
        (
            VALID.replace(" dependencies=\"1\"/></Outputs>", "/></Outputs>"),
            "ModelStructure/Outputs: variable y declares no dependencies",
        ),
        (
            VALID.replace("dependencies=\"1\"/></Outputs>", "dependencies=\"3\"/></Outputs>"),
            "ModelStructure/Outputs: variable y depends on k (index 3), which is not one of the inputs",
        ),
        (VALID.replace("dependencies=\"1 3\"", "dependencies=\"3 1\""), "must be ascending"),
        (VALID.replace("dependencies=\"1 3\"", "dependencies=\"1  3\""), "by single spaces"),
        (VALID.replace("dependencies=\"1 3\"", "dependencies=\"1 9\""), "depends on \"9\", which is no variable index"),
        (
            VALID.replace("dependencies=\"1 3\"", "dependencies=\"1 3\" dependenciesKind=\"dependent\""),
            "ModelStructure/InitialUnknowns: variable y: dependenciesKind needs one of",
        ),
        (VALID.replace("guid=\"@GUID@\"", "guid=\"{1}\""), "the guid attribute must be"),
        (VALID.replace("<Category name=\"logCalls\"/>", ""), "LogCategories declares"),
        (
            VALID.replace("canSerializeFMUstate=\"true\"", "providesDirectionalDerivative=\"true\""),
            "providesDirectionalDerivative",
        ),
        (
            VALID.replace("canSerializeFMUstate=\"true\"", "maxOutputDerivativeOrder=\"one\""),
            "maxOutputDerivativeOrder=\"one\" is not an unsigned integer",
        ),
    ];
    for (xml, expected) in cases {
        let error = error_of(&xml);
        assert!(error.contains(expected), "expected {expected:?} in {error:?}");
    }
}

#[test]
fn dependencies_may_carry_their_kinds() {
    let xml = VALID.replace("dependencies=\"1 3\"", "dependencies=\"1 3\" dependenciesKind=\"dependent fixed\"");
    assert!(generate_from(&xml, "test.xml").is_ok());
    assert!(generate_from(&VALID.replace("dependencies=\"1\"", "dependencies=\"\""), "test.xml").is_ok());
}
