//! The variable table of the InductionMotor FMU and its packaged modelDescription.xml, both
//! generated into OUT_DIR from modelDescription/InductionMotor.xml by the export layer.

fn main() {
    let source = std::path::Path::new("modelDescription/InductionMotor.xml");
    println!("cargo:rerun-if-changed={}", source.display());
    let out_dir = std::env::var_os("OUT_DIR").map(std::path::PathBuf::from).expect("cargo sets OUT_DIR");
    fmi2_export::codegen::generate(source, &out_dir).unwrap_or_else(|e| {
        eprintln!("error: {}: {e}", source.display());
        std::process::exit(1)
    });
}
