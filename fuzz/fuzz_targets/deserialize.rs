//! libFuzzer target: arbitrary bytes for fmi2DeSerializeFMUstate (see `harness::state_bytes`).
#![no_main]

#[path = "../harness/mod.rs"]
mod harness;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = harness::state_bytes::run(data) {
        panic!("{e}");
    }
});
