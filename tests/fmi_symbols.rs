//! Each library exports the 34 FMI 2.0 Co-Simulation functions and nothing else.

mod common;

use common::{for_each_fmu, FUNCTIONS};
use std::process::Command;

#[test]
fn only_the_fmi2_functions_are_exported() {
    for_each_fmu(|fmu, _| {
        let nm = Command::new("nm").args(["-D", "--defined-only"]).arg(&fmu.library_path).output().expect("nm runs");
        assert!(nm.status.success(), "{}", String::from_utf8_lossy(&nm.stderr));
        let mut exported: Vec<String> = String::from_utf8(nm.stdout)
            .unwrap()
            .lines()
            .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
            .collect();
        exported.sort();
        let mut expected: Vec<String> = FUNCTIONS.iter().map(|f| f.to_string()).collect();
        expected.sort();
        assert_eq!(FUNCTIONS.len(), 34);
        assert_eq!(exported, expected);
    });
}

#[test]
fn version_and_platform_are_the_standards() {
    for_each_fmu(|fmu, _| {
        // SAFETY: functions without arguments returning static strings.
        let (version, platform) = unsafe { ((fmu.api.fmi2GetVersion)(), (fmu.api.fmi2GetTypesPlatform)()) };
        // SAFETY: NUL-terminated static strings.
        let (version, platform) = unsafe { (std::ffi::CStr::from_ptr(version), std::ffi::CStr::from_ptr(platform)) };
        assert_eq!(version, c"2.0");
        assert_eq!(platform, c"default");
    });
}
