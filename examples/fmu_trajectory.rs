//! Prints the run of `Fmu::trajectory` for a packaged FMU (`target/fmu/<MODEL>.fmu`) through
//! the binary of the platform it is built for: one line per step, each output as the shortest
//! decimal that reads back to the same f64. `tests/fmi_platforms.rs` runs its win64 build under
//! Wine against the linux64 binary.
//!
//! Usage: fmu_trajectory MODEL

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let model = std::env::args().nth(1).unwrap_or_default();
    let Some(subject) = common::SUBJECTS.iter().find(|s| s.model == model) else {
        eprintln!("usage: fmu_trajectory MODEL (one of {:?})", common::SUBJECTS.map(|s| s.model));
        std::process::exit(2);
    };
    for row in common::Fmu::load(&model).trajectory(subject) {
        println!("{}", row.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(" "));
    }
}
