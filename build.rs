//! Generates into OUT_DIR, each from its one source of truth: the variable table of the
//! SuspendedScreen FMU and the modelDescription.xml to package (with its GUID), from
//! modelDescription/SuspendedScreen.xml and the build's feed layout (`SCREEN_LAYOUT`,
//! `build/layout_xml.rs`), with the homes of the layout's variables (`layout_homes.rs`); the
//! table of presets, from data/presets.csv, checked against that modelDescription and the
//! InductionMotor FMU's (`build/presets.rs`).

#[path = "crates/screen-model/build/layout.rs"]
mod layout;
#[path = "build/layout_homes.rs"]
mod layout_homes;
#[path = "build/layout_xml.rs"]
mod layout_xml;
#[path = "build/presets.rs"]
mod presets;

use fmi2_export::codegen::{self, Checked};
use fmi2_export::{Causality, Kind};
use presets::{Fmu, Parameter, Selector};
use std::path::{Path, PathBuf};

const SCREEN: &str = "modelDescription/SuspendedScreen.xml";
const MOTOR: &str = "crates/induction-motor-fmu/modelDescription/InductionMotor.xml";
const PRESETS: &str = "data/presets.csv";

fn main() {
    for source in [SCREEN, MOTOR, PRESETS] {
        println!("cargo:rerun-if-changed={source}");
    }
    let out_dir = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    if let Err(e) = generate(&out_dir) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

/// The parameters a preset row may set: the settable Real parameters.
fn fmu<'a>(name: &'a str, checked: &'a Checked) -> Fmu<'a> {
    let settable = checked
        .variables
        .iter()
        .filter(|v| v.kind == Kind::Real && v.causality == Causality::Parameter && !v.settable.is_empty());
    Fmu { name, parameters: settable.map(|v| Parameter { name: &v.name, min: v.min, max: v.max }).collect() }
}

fn generate(out_dir: &Path) -> Result<(), String> {
    let layout = layout::Layout::of_build()?;
    let paper = std::fs::read_to_string(SCREEN).map_err(|e| format!("{SCREEN}: {e}"))?;
    let xml = layout_xml::generate(&paper, layout);
    let source = format!("{SCREEN} for the {} layout", layout.name());
    let screen = codegen::generate_text(&xml, &source, out_dir)?;
    let homes = out_dir.join("layout_homes.rs");
    std::fs::write(&homes, layout_homes::generate(layout)).map_err(|e| format!("{}: {e}", homes.display()))?;
    let motor = codegen::read(Path::new(MOTOR))?;
    let preset =
        screen.variables.iter().find(|v| v.name == "preset").ok_or_else(|| format!("{SCREEN}: no variable preset"))?;
    let selector = Selector { min: preset.min, max: preset.max, description: &preset.description };
    let csv = std::fs::read_to_string(PRESETS).map_err(|e| format!("{PRESETS}: {e}"))?;
    let code = presets::generate(&csv, &fmu("screen", &screen), &[&fmu("motor", &motor)], &selector)
        .map_err(|e| format!("{PRESETS}: {e} (checked against {SCREEN} and {MOTOR})"))?;
    std::fs::write(out_dir.join("presets.rs"), code).map_err(|e| format!("{}: {e}", out_dir.display()))
}
