//! Each library, linux64 and win64, exports the 34 FMI 2.0 Co-Simulation functions and nothing
//! else; the win64 DLL needs nothing but Windows' own DLLs.

mod common;

use common::{for_each_fmu, FUNCTIONS};
use fmi::traits::FmiImport;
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

/// The win64 DLL: its export table and the DLLs it imports, as MinGW-w64's objdump reads them.
fn win64_tables(fmu: &common::Fmu) -> (Vec<String>, Vec<String>) {
    let dll = fmu.import.archive_path().join(format!("binaries/win64/{}.dll", fmu.model_identifier));
    assert!(
        dll.exists(),
        "{} has no win64 binary: scripts/setup --test, then scripts/build-fmus",
        fmu.model_identifier
    );
    let objdump = Command::new("x86_64-w64-mingw32-objdump").arg("-p").arg(&dll).output().expect("objdump runs");
    assert!(objdump.status.success(), "{}", String::from_utf8_lossy(&objdump.stderr));
    let text = String::from_utf8(objdump.stdout).unwrap();
    let table = text.split("[Ordinal/Name Pointer] Table").nth(1).expect("an export table");
    let mut exported: Vec<String> = table
        .lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split(']').nth(1).map(|name| name.trim().to_string()))
        .collect();
    exported.sort();
    let imported = text.lines().filter_map(|l| l.trim().strip_prefix("DLL Name: ")).map(str::to_lowercase).collect();
    (exported, imported)
}

#[test]
fn the_win64_binary_exports_the_fmi2_functions_and_imports_system_dlls_only() {
    // Windows' own DLLs; no MinGW runtime (libgcc, libwinpthread) that a Windows machine lacks.
    // bcryptprimitives.dll exports ProcessPrng from Windows 10 on: the lowest version it runs on.
    const SYSTEM: [&str; 7] = [
        "api-ms-win-core-synch-l1-2-0.dll",
        "bcryptprimitives.dll",
        "kernel32.dll",
        "msvcrt.dll",
        "ntdll.dll",
        "userenv.dll",
        "ws2_32.dll",
    ];
    for_each_fmu(|fmu, _| {
        let (exported, imported) = win64_tables(fmu);
        let mut expected: Vec<String> = FUNCTIONS.iter().map(|f| f.to_string()).collect();
        expected.sort();
        assert_eq!(exported, expected);
        let foreign: Vec<&String> = imported.iter().filter(|d| !SYSTEM.contains(&d.as_str())).collect();
        assert!(foreign.is_empty(), "imports beyond Windows' own DLLs: {foreign:?}");
        assert!(imported.iter().any(|d| d == "kernel32.dll"));
    });
}
