//! libFuzzer target: arbitrary FMI call sequences on one instance (see `harness::sequence`).
#![no_main]

#[path = "../harness/mod.rs"]
mod harness;

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

fuzz_target!(|data: &[u8]| {
    static VARS: OnceLock<Vec<harness::fmu::Var>> = OnceLock::new();
    let vars = VARS.get_or_init(harness::fmu::variables);
    if let Err(e) = harness::sequence::run(data, vars) {
        panic!("{e}");
    }
});
