//! Generates the variable table of the SuspendedScreen FMU from its modelDescription, the one
//! source of truth, and the modelDescription.xml to package (with its GUID): both into OUT_DIR.

use std::path::{Path, PathBuf};

fn main() {
    let xml = Path::new("modelDescription/SuspendedScreen.xml");
    println!("cargo:rerun-if-changed={}", xml.display());
    let out_dir = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    if let Err(e) = fmi2_export::codegen::generate(xml, &out_dir) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
